set(_src ${PROJECT_SOURCE_DIR}/plugins/policy/grconvnet)
set(_peaks ${PROJECT_SOURCE_DIR}/plugins/decoder/quality_peaks)
fewgrasp_add_test(test_grconvnet SOURCES
  grconvnet_test.cpp grconvnet_training_test.cpp
  ${_src}/grconvnet_network.cpp ${_src}/grconvnet_input.cpp ${_src}/grconvnet_policy.cpp
  ${_src}/grconvnet_training.cpp ${_src}/grconvnet_train_loop.cpp ${_peaks}/quality_peaks_decoder.cpp
  LIBRARIES fewgrasp_learning opencv::imgproc)
target_include_directories(test_grconvnet PRIVATE ${_src} ${_peaks})
# Several worker processes of `fewgrasp train` on localhost (c10d Gloo): the program and the
# plugin must be built.
fewgrasp_add_test(test_grconvnet_distributed SOURCES grconvnet_distributed_test.cpp LIBRARIES fewgrasp_learning)
add_dependencies(test_grconvnet_distributed fewgrasp_cli grconvnet)
