#pragma once
/// @file Joint vectors of the 6-axis arm.
#include <Eigen/Core>

namespace fewgrasp::robot {

/// Number of arm joints (the UR5 is a 6-axis arm; the gripper opening is separate).
inline constexpr int kArmDof = 6;
/// Arm joint angles (rad) or per-joint quantities (limits, speeds).
using JointVector = Eigen::Matrix<double, kArmDof, 1>;

}  // namespace fewgrasp::robot
