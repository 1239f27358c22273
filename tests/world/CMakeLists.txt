fewgrasp_add_test(test_world SOURCES
  families_test.cpp labels_test.cpp renderer_test.cpp arrangement_test.cpp task_plan_test.cpp environment_test.cpp
  held_out_families_test.cpp camera_jitter_test.cpp)
