fewgrasp_add_test(test_cli SOURCES cli_test.cpp
  ENVIRONMENT "FEWGRASP_PLUGIN_PATH=${FEWGRASP_FIXTURE_DIR}/good")
add_dependencies(test_cli fewgrasp_cli fixture_colour_world)
