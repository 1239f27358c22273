#include "fewgrasp/execution/in_hand_estimate.h"

#include <cmath>

#include "fewgrasp/execution/simulated_arm.h"

namespace fewgrasp::execution {

InHandEstimate estimateTurnedSecondPoint(const RefinedPose& pose, const InstanceGrasp& cmd, int turn) {
  InHandEstimate e;
  const Eigen::Vector2d d(std::cos(cmd.yaw_rad), std::sin(cmd.yaw_rad));
  const Eigen::Vector2d tcp = cmd.position.head<2>();
  // Where the closing line T + l d meets the midline c + t a: the middle of the grasped
  // section, which the fingers push onto the TCP.
  const Eigen::Vector2d n(-pose.axis.y(), pose.axis.x());
  const double along = d.dot(n);
  if (std::abs(along) > 1e-6) e.centring_shift_m = -(pose.centre - tcp).dot(n) / along;
  const Eigen::Vector2d p2 = pose.p2.head<2>() + e.centring_shift_m * d;
  const Eigen::Vector3d v(p2.x() - tcp.x(), p2.y() - tcp.y(), 0.5 * pose.p2.z() - cmd.position.z());
  e.turned_offset = turnAboutClosingAxis(v, cmd.yaw_rad, turn);
  return e;
}

}  // namespace fewgrasp::execution
