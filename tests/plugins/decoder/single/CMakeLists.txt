fewgrasp_add_test(test_single_decoder
  SOURCES single_decoder_test.cpp ${PROJECT_SOURCE_DIR}/plugins/decoder/single/single_decoder.cpp
          ${PROJECT_SOURCE_DIR}/plugins/decoder/single/primitive_candidates.cpp)
target_include_directories(test_single_decoder PRIVATE ${PROJECT_SOURCE_DIR}/plugins/decoder/single)
