fewgrasp_add_plugin(template_match SOURCES template_match_policy.cpp template_match_plugin.cpp
  LIBRARIES opencv::imgproc)
