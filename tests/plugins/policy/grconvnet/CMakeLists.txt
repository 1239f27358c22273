set(_src ${PROJECT_SOURCE_DIR}/plugins/policy/grconvnet)
fewgrasp_add_test(test_grconvnet SOURCES
  grconvnet_test.cpp
  ${_src}/grconvnet_network.cpp ${_src}/grconvnet_input.cpp ${_src}/grconvnet_policy.cpp
  LIBRARIES ${TORCH_LIBRARIES} opencv::imgproc)
target_include_directories(test_grconvnet PRIVATE ${_src})
target_compile_options(test_grconvnet PRIVATE -Wno-unused-parameter)
