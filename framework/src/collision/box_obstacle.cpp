#include "fewgrasp/collision/box_obstacle.h"

namespace fewgrasp::collision {

Eigen::AlignedBox3d BoxObstacle::bounds() const {
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * (0.5 * size);
  return {pose.translation() - half, pose.translation() + half};
}

BoxObstacle makeBox(std::string name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw) {
  BoxObstacle b;
  b.name = std::move(name);
  b.pose.setIdentity();
  b.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.pose.translation() = centre;
  b.size = size;
  return b;
}

}  // namespace fewgrasp::collision
