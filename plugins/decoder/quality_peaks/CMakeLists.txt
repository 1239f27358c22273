fewgrasp_add_plugin(quality_peaks SOURCES quality_peaks_decoder.cpp quality_peaks_plugin.cpp
  LIBRARIES opencv::imgproc)
