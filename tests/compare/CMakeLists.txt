fewgrasp_add_test(test_compare SOURCES compare_config_test.cpp compare_run_test.cpp LIBRARIES opencv::imgproc)
# The config and end-to-end tests load these plugins from the build tree.
add_dependencies(test_compare quality_peaks template_match two_point)
