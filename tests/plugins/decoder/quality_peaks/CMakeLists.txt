set(_src ${PROJECT_SOURCE_DIR}/plugins/decoder/quality_peaks)
fewgrasp_add_test(test_quality_peaks SOURCES quality_peaks_test.cpp ${_src}/quality_peaks_decoder.cpp
  LIBRARIES opencv::imgproc)
target_include_directories(test_quality_peaks PRIVATE ${_src})
