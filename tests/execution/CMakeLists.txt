fewgrasp_add_test(test_execution SOURCES container_locator_test.cpp container_free_spot_test.cpp grasp_outcome_test.cpp held_footprint_test.cpp grasp_command_test.cpp good_grasps_test.cpp
                                        simulated_arm_test.cpp
                                        pose_refinement_test.cpp head_end_test.cpp)
