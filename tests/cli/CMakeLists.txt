fewgrasp_add_test(test_cli SOURCES cli_test.cpp
  ENVIRONMENT "FEWGRASP_PLUGIN_PATH=${FEWGRASP_FIXTURE_DIR}/good")
add_dependencies(test_cli fewgrasp_cli fixture_colour_world fixture_no_entry fixture_entry_throws_foreign)

# The shipped examples against the real plugins (all of them are built by the default target).
fewgrasp_add_test(test_examples SOURCES examples_test.cpp)
add_dependencies(test_examples fewgrasp_cli)

# The real program killed with SIGKILL while it writes a run's report or a dataset (real plugins).
fewgrasp_add_test(test_kill SOURCES kill_test.cpp)
add_dependencies(test_kill fewgrasp_cli)
