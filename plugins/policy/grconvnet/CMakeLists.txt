# The quality_peaks post-processing is compiled in as well: validation during training
# decodes the maps the way the decoder plugin does.
set(_peaks ${PROJECT_SOURCE_DIR}/plugins/decoder/quality_peaks)
fewgrasp_add_plugin(grconvnet SOURCES
  grconvnet_network.cpp grconvnet_input.cpp grconvnet_policy.cpp grconvnet_training.cpp
  grconvnet_train_loop.cpp grconvnet_plugin.cpp ${_peaks}/quality_peaks_decoder.cpp
  LIBRARIES fewgrasp_learning opencv::imgproc)
target_include_directories(grconvnet PRIVATE ${_peaks})
