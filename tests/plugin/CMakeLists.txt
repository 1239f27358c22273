add_subdirectory(fixtures)
fewgrasp_add_test(test_plugin SOURCES registry_test.cpp params_test.cpp)
target_compile_definitions(test_plugin PRIVATE FEWGRASP_FIXTURE_DIR="${FEWGRASP_FIXTURE_DIR}")
add_dependencies(test_plugin fixture_colour_world fixture_duplicate fixture_wrong_version
                 fixture_no_entry fixture_unresolved fixture_data_symbol fixture_null_symbol
                 fixture_null_registrations fixture_entry_throws fixture_entry_throws_foreign
                 fixture_constructor_throws)
