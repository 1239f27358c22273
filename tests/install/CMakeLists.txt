# Installs fewgrasp into a scratch prefix, builds examples/plugins/inspect_executor against it
# with find_package(fewgrasp), and runs a pipeline that loads the plugin through
# FEWGRASP_PLUGIN_PATH. Needs the whole project built first (ctest after a full build).
add_test(NAME Install.OutOfTreeExecutorPluginBuildsLoadsAndRuns
  COMMAND ${CMAKE_COMMAND}
    -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DFIXTURE_DIR=${FEWGRASP_FIXTURE_DIR}/good
    -DPIPELINE_TEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/inspect_pipeline.yaml.in
    -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.cmake)
set_tests_properties(Install.OutOfTreeExecutorPluginBuildsLoadsAndRuns PROPERTIES TIMEOUT 600)
