set(_src ${PROJECT_SOURCE_DIR}/plugins/policy/template_match)
fewgrasp_add_test(test_template_match SOURCES template_match_test.cpp ${_src}/template_match_policy.cpp
  LIBRARIES opencv::imgproc)
target_include_directories(test_template_match PRIVATE ${_src})
