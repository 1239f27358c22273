#pragma once
/// @file A box in the world: the one obstacle primitive of table, bins and scene clutter.
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace fewgrasp::collision {

/// An oriented box obstacle in the robot base frame.
struct BoxObstacle {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< centre and orientation
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< full side lengths
  /// Axis-aligned bounds in the base frame.
  Eigen::AlignedBox3d bounds() const;
};

/// A box of `size` centred at `centre`, turned by `yaw` about z.
BoxObstacle makeBox(std::string name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw = 0);

}  // namespace fewgrasp::collision
