# fewgrasp_add_plugin(NAME SOURCES ... [LIBRARIES ...])
# Builds a plugin as a CMake MODULE into the build tree's plugin folder and installs it
# into the install prefix's plugin folder, the two places the registry searches first.
function(fewgrasp_add_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE fewgrasp::fewgrasp fewgrasp_warnings ${P_LIBRARIES})
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${FEWGRASP_BUILD_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    # Installed plugins sit in <libdir>/fewgrasp/plugins and find libfewgrasp* two levels up.
    INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${name} LIBRARY DESTINATION ${FEWGRASP_INSTALL_PLUGIN_DIR})
endfunction()
