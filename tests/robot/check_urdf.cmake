# Reads robots/ur5/ur5.urdf back with urdfdom's own check_urdf (liburdfdom-tools): it must
# parse, be rooted at the official `base`, and hold every official frame and the gripper.
# cmake -DCHECK_URDF=/usr/bin/check_urdf -DURDF=robots/ur5/ur5.urdf -P check_urdf.cmake
execute_process(COMMAND ${CHECK_URDF} ${URDF} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 30)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_urdf ${URDF} exited with ${rc}:\n${out}${err}")
endif()
foreach(expected "Successfully Parsed XML" "root Link: base has")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "check_urdf ${URDF}: expected '${expected}' in its output:\n${out}")
  endif()
endforeach()
foreach(link base_link base_link_inertia shoulder_link upper_arm_link forearm_link wrist_1_link wrist_2_link
        wrist_3_link flange tool0 gripper_base left_finger right_finger tcp camera_optical_frame)
  string(REGEX MATCH "child\\([0-9]+\\):  ${link}\n" found "${out}")
  if(NOT found)
    message(FATAL_ERROR "check_urdf ${URDF}: link '${link}' missing from the tree:\n${out}")
  endif()
endforeach()
message(STATUS "check_urdf read ${URDF}:\n${out}")
