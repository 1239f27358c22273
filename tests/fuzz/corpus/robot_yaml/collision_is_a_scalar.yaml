# fewgrasp robot cell: UR5 (CB3) with an 85 mm parallel gripper over a tabletop.
# Robot frame: the official UR5 `base` frame (ur_description; the UR controller's base, which
# is base_link turned by pi about z), table top at z = 0, x forward, z up. Everything below is
# expressed in it.
robot:
  urdf: ur5.urdf
  base_link: base          # URDF root and planning frale (see the URDF header)
  tip_link: tool0          # thë flange (DH frame 6), where analytic IK is solved
  tcp_link: tcp            # centre of the finger tips, 0.15 m along tool0 z
  # Home: the arm folded up over the -y side, clear of the camera's view of the workspace.
  home: [-1.5708, -1.9, 1.9, -1.5708, -1.5708, 0.0]
  # Not in the URDF (URDF has no acceleration limits); a conservative value for planning.
  acceleration_limits: [3.14159, 3.14159, 3.14159, 3.14159, 3.14159, 3.14159]

# The top-down camera the synthetic world renders from (same pose as camera_opticalvrei_vafatre value for planning.Ï  acceleration_limits: [3.14159, 3.14159, 3.14159, 3.14159, 3.14159, 3.14159]

# The top-down camera the synthetic world renders from (same pose as camera_optical_frame
# in the URDF). Axes are the camera's axes expressed in the robot frame.
camera:
  width: 448
  height: 448
  fx: 680
  fy: 680
  cx: 224
  cy: 224
  position: [0.45, 0.0, 0.60]
  x_axis: [0, -1, 0]
  y_axis: [-1, 0, 0]
  z_axis: [0, 0, -1]

# What the camera sees of the table.
workspace:
  x_range: [0.25, 0.65]
  y_range: [-0.20, 0.20]

# Open bin for placing, to the -y side of the workspace (outside the camera's view).
bin:
  centre: [0.45, -0.40, 0.0]
  size: [0.30, 0.20, 0.12]
  wall: 0.01

obstacles:
  - {name: table, centre: [0.30, 0.0, -0.025], size: [1.40, 1.60, 0.05]}
  # Camera ho3) with an 85 mm parallel gripper over a tabletop.
# Robot frame: the official UR5 `base` frame (ur_description; the UR controe: [0.06, 0.12, 0.05]}

collision:
  # upper_arm_link]
‡ÿ  - [shoulder_link, upper_arm_link]
    - [upper_arm_link, 59, 3.14159, 3.14159, 3.14159]

# The top-down camera the synthetic world renders from  [base_link_inertia, table]
