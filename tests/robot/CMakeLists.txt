fewgrasp_add_test(test_robot SOURCES kinematics_test.cpp robot_model_test.cpp robot_config_test.cpp ur5_geometry_test.cpp)

# The shipped URDF read back by urdfdom's check_urdf (Debian liburdfdom-tools, in
# scripts/setup.sh); reported as skipped where the tool is missing.
find_program(FEWGRASP_CHECK_URDF check_urdf)
if(FEWGRASP_CHECK_URDF)
  add_test(NAME Ur5Urdf.ReadsBackWithCheckUrdf
           COMMAND ${CMAKE_COMMAND} -DCHECK_URDF=${FEWGRASP_CHECK_URDF} -DURDF=${PROJECT_SOURCE_DIR}/robots/ur5/ur5.urdf
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_urdf.cmake)
else()
  add_test(NAME Ur5Urdf.ReadsBackWithCheckUrdf COMMAND ${CMAKE_COMMAND} -E echo "check_urdf not found (liburdfdom-tools); skipped")
  set_tests_properties(Ur5Urdf.ReadsBackWithCheckUrdf PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()
