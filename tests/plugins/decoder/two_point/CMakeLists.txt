set(_src ${PROJECT_SOURCE_DIR}/plugins/decoder/two_point)
fewgrasp_add_test(test_two_point SOURCES two_point_test.cpp ${_src}/two_point_decoder.cpp
  LIBRARIES opencv::imgproc)
target_include_directories(test_two_point PRIVATE ${_src} ${PROJECT_SOURCE_DIR}/plugins/decoder/quality_peaks)
