#pragma once
/// @file Acting on clutter: when no candidate of the target is feasible, find the neighbour that
/// blocks the best one in the depth image and a grasp on it, so that it can be set down
/// elsewhere and the target looked at again. Geometry only: no policy, no ground truth.
#include <optional>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/gripper.h"

namespace fewgrasp::execution {

/// A neighbour in the way and how to take it.
struct Blocker {
  DecodedGrasp grasp;               ///< across the neighbour's narrow side, at its centroid (score 0)
  Eigen::Vector2d centre_xy = Eigen::Vector2d::Zero();  ///< its footprint centroid (robot frame)
  double radius_m = 0;              ///< farthest footprint point from the centroid
};

/// The neighbour nearest the tool centre point whose surface, seen in `view`, lies under a
/// finger of `command` (the target grasp `target` made into a command) higher than the finger
/// tips plus `options.finger_clearance_m`, and is not the target's own raised surface; with a
/// grasp closing across its footprint's minor axis, opening its extent there. nullopt when no
/// such surface is found or it is wider than the stroke across both axes.
std::optional<Blocker> findBlocker(const RgbdImage& view, const DecodedGrasp& target, const InstanceGrasp& command,
                                   const GripperModel& gripper, const CommandOptions& options);

}  // namespace fewgrasp::execution
