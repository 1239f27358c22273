fewgrasp_add_plugin(two_point SOURCES two_point_decoder.cpp two_point_plugin.cpp)
# The pixel-to-robot conversion is shared with the quality_peaks decoder (header only).
target_include_directories(two_point PRIVATE ${PROJECT_SOURCE_DIR}/plugins/decoder/quality_peaks)
