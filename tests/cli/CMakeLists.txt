fewgrasp_add_test(test_cli SOURCES cli_test.cpp
  ENVIRONMENT "FEWGRASP_PLUGIN_PATH=${FEWGRASP_FIXTURE_DIR}/good")
add_dependencies(test_cli fewgrasp_cli fixture_colour_world fixture_no_entry fixture_entry_throws_foreign)

# The shipped examples against the real plugins (all of them are built by the default target).
fewgrasp_add_test(test_examples SOURCES examples_test.cpp)
add_dependencies(test_examples fewgrasp_cli)

# The real program killed with SIGKILL while it writes a run's report or a dataset (real plugins).
fewgrasp_add_test(test_kill SOURCES kill_test.cpp)
add_dependencies(test_kill fewgrasp_cli)

# The real program on inputs that once gave a plausible wrong result (issue 28): eval on labels
# dataset check refuses, NaN in any shipped plugin's numbers, the other IGML variant's checkpoint.
fewgrasp_add_test(test_refusals SOURCES refusals_test.cpp)
add_dependencies(test_refusals fewgrasp_cli template_match quality_peaks igml_policy)
