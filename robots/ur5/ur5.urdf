<?xml version="1.0"?>
<!-- UR5 (CB3) with a two-finger parallel gripper (85 mm stroke), written for fewgrasp.

     Link frames follow the UR5 Denavit-Hartenberg parameters of REFERENCE section 6
     (d1 0.089159, a2 -0.42500, a3 -0.39225, d4 0.10915, d5 0.09465, d6 0.0823;
     alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]) so that joint angles here ARE the DH angles:
     T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) is regrouped as
     joint_i origin = Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i), i.e.
     xyz = (a_{i-1}, -d_i sin(alpha_{i-1}), d_i cos(alpha_{i-1})), rpy = (alpha_{i-1}, 0, 0),
     with every joint rotating about its local z. tool0 is the DH frame 6 (the flange).

     The robot frame is the DH base frame: base at the origin, table top at z = 0, x forward,
     z up. Collision geometry is primitive only (boxes and cylinders), placed at the physical
     lateral offsets of the housings (upper arm 0.13585, forearm 0.01615 from the DH line).

     The camera the synthetic world renders from is the fixed frame camera_optical_frame
     (OpenCV convention: x right, y down, z along the optical axis). -->
<robot name="ur5_gripper">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.086"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <link name="shoulder_link">
    <!-- shoulder housing around the pan axis and the lift motor along the lift axis (-y) -->
    <collision>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.1 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.20"/></geometry>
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
    <!-- the upper arm tube runs along -x to the elbow, 0.13585 to the side of the DH line -->
    <collision>
      <origin xyz="-0.2125 0 0.13585" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.054" length="0.50"/></geometry>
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
    <!-- elbow housing around the elbow axis, then the forearm tube 0.01615 to the side -->
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2 0 0.01615" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.043" length="0.30"/></geometry>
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
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.09465 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <link name="wrist_2_link">
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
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
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>

  <joint name="flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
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

  <!-- Each finger slides outward by half the opening; inner face at x = +-opening/2. -->
  <joint name="left_finger_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
  </joint>
  <link name="left_finger">
    <collision>
      <origin xyz="0.0045 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.009 0.022 0.06"/></geometry>
    </collision>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_finger">
    <collision>
      <origin xyz="-0.0045 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.009 0.022 0.06"/></geometry>
    </collision>
  </link>

  <!-- TCP: centre of the finger tips; the fingers (0.09 to 0.15 along tool0 z) end there. -->
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>

  <!-- Top-down camera of the synthetic world: camera x = robot -y, y = robot -x, z = robot -z. -->
  <joint name="camera_mount" type="fixed">
    <parent link="base_link"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0.45 0 0.60" rpy="3.141592653589793 0 -1.5707963267948966"/>
  </joint>
  <link name="camera_optical_frame"/>
</robot>
