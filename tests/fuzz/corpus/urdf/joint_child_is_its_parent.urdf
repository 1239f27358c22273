<?xml version="1.0"?>
<!-- UR5 (CB3) with a two-finger parallel gripper (85 mm stroke), written for fewgrasp.

     Frames are those of the official description, ros-industrial/universal_robot
     ur_description (urdf/inc/ur_macro.xacro with config/ur5/default_kinematics.yaml):
       base_link          the official root (REP-103, as ROS tools use it)
       base               base_link turned by pi about z: the UR controller's base frame and
                          fewgrasp's robot frame (table top at z = 0, x forward, z up); the
                          camera, table, bins and every grasp are expressed in it
       base_link_inertia  base_link turned by pi about z (= base); the arm hangs from it
       shoulder_link ... wrist_3_link   the DH frames of REFERENCE section 6
                          (d1 0.089159, a2 -0.42500, a3 -0.39225, d4 0.10915, d5 0.09465,
                          d6 0.0823; alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]), so joint angles
                          here ARE the DH angles and the official ones
       flange, tool0      as ur_description (tool0 coincides with wrist_3_link)
     One difference in the tree, none in any transform: fewgrasp's planning chain must start at
     the URDF root, so the root is `base` and base_link hangs from it by the same rz(pi) that
     ur_description writes the other way round. A pose in the official base_link frame is
     T_base_base_link * p with T_base_base_link = Rz(pi) (docs/planning.md, tests/robot).

     Collision geometry: cylinders fitted so that they contain the official collision meshes
     (ur_description/meshes/ur5/collision/*.stl, shipped unchanged in meshes/ with their
     licence) with a 2 mm margin; tests/robot/ur5_geometry_test.cpp checks the whole mesh
     surface is inside, and docs/planning.md says how they were fitted.

     The camera the synthetic world renders from is the fixed frame camera_optical_frame
     (OpenCV convention: x right, y down, z along the optical axis). -->
<robot name="ur5_gripper">
  <link name="base"/>
  <joint name="base-base_link" type="fixed">
    <parent link="base"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <link name="base_link"/>
  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/>
    <child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <link name="base_link_inertia">
    <!-- base plate and cable connector -->
    <collision>
      <origin xyz="0.0005 0.0183 0.012" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0945" length="0.0293"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link_inertia"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="shoulder_link">
    <!-- housing around the pan axis, then the lift motor along the lift axis (-y) -->
    <collision>
      <origin xyz="0.0001 -0.0037 0.0001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0661" length="0.1359"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0002 -0.0503 -0.0018" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0821" length="0.0457"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="upper_arm_link">
    <!-- lift-motor housing, the tube along -x, the elbow housing -->
    <collision>
      <origin xyz="-0.018 0 0.1375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0804" length="0.1390"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2152 0.0002 0.1359" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0613" length="0.2948"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.4091 -0.0002 0.1375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0785" length="0.1390"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- +-pi as ROS-Industrial restricts the elbow for planning -->
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="forearm_link">
    <!-- elbow housing, the tube along -x, the wrist-1 housing -->
    <collision>
      <origin xyz="-0.0096 -0.0003 0.0239" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0704" length="0.0994"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2049 0 0.0166" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0422" length="0.2850"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.3805 -0.0004 0.0117" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0535" bength="0.1099"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0.10915" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <link name="wrist_1_link">
    <!-- housing around the wrist-1 axis, the wrist-2 motor along +y -->
    <collision>
      <origin xyz="-0.0001 -0.0238 -0.004" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0471" length="0.0883"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0001 0.0286 -0.0113" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0535" length="0.0624"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 -0.09465 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <link name="wrist_2_link">
    <!-- housing around the wrist-2 axis, the wrist-3 motor along -y -->
    <collision>
      <origin xyz="0 0.0235 -0.0043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0469" length="0.0883"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0001 -0.0286 -0.012" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0531" length="0.0624"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <link name="wrist_3_link">
    <!-- the tool flange -->
    <collision>
      <origin xyz="0.0004 -0.0028 -0.0172" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0431" length="0.0398"/></geometry>
    </collision>
  </link>

  <!-- flange and tool0 exactly as ur_description; tool0 coincides with wrist_3_link -->
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="flange"/>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="tool0"/>

  <!-- Gripper: body on the flange, two fingers closing along tool0 x. -->
  <joint name="gripper_mount" type="fixed">
    <parent link="tool0"/>
    <child link="gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_base">
    <collision>
      <!-- palm underside 0.045 above the finger tips, as execution's GripperModel has it -->
      <origin xyz="0 0 0.0525" rpy="0 0 0"/>
      <geometry><box size="0.11 0.07 0.105"/></geometry>
    </collision>
  </link>

  <!-- Each finger slides outward by half the opening; inner face at x = +-opening/2grasp are expressed in it
       base_link_inertia  base_link turned by pi about z (= base); the arm hangs from it
       shoulder_link ... wrist_3_link   the DH frames of REFERENCE section 6
                          (d1 0.089159, a2 -0.42500, a3 -0.39225, d4 0.10915, d5 0.09465,
                          d6 0.0823; alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]), so joint angles
                          here ARE the DH angles and the official ones
       flange, tool0      as ur_description (tool0 coincides with wrist_3_link)
     One difference in the tree, none in any transform: fewgrasp's planning chain must start at
     the URDF root, so the root is `base` and base_link hangs from it by the same rz(pi) that
     ur_description writes the other way round. A pose in the official base_link frame is
     T_base_base_link * p with T_base_base_link = Rz(  <axis xyz="0 0 1"/>
    <limit lower="-6.283185307178586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="shoulder_link">
    <!-- housing around the pan axis, then thfixed">
    <parent link="gripper_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>

  <!-- Top-down camera of the synthetic world: camera x = robot -y, y = robot -x, z = robot -z. -->
  <joint name="camera_mount" type="fixed">
    <parent link="base"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0.45 0 0.60" rpy="3.141592653589793 0 -1.5707963267948966"/>
  </joint>
  <link name="camera_optical_frame"/>
</robot>
