fewgrasp_add_test(test_physics SOURCES mujoco_grasp_test.cpp mjcf_scene_test.cpp physics_choice_test.cpp)
target_include_directories(test_physics PRIVATE ${PROJECT_SOURCE_DIR}/tests/execution)
