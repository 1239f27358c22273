fewgrasp_add_plugin(grconvnet SOURCES
  grconvnet_network.cpp grconvnet_input.cpp grconvnet_policy.cpp grconvnet_plugin.cpp
  LIBRARIES ${TORCH_LIBRARIES} opencv::imgproc)
target_compile_options(grconvnet PRIVATE -Wno-unused-parameter)
