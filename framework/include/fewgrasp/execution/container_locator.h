#pragma once
/// @file Finding the inside of a container (a box) from one grasp on its wall and the depth image.
///
/// A person teaching "the box" demonstrates a grasp across one of its walls (fingers on
/// either side of it). Along the closing direction the depth image then shows, on the inner
/// side, a low floor bounded by the opposite wall; on the outer side the bare table with no
/// wall. The place point is the middle between the two walls and, where both end walls are in
/// sight along the walls, between those too.
#include <optional>

#include <Eigen/Core>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::execution {

/// The inside of a container as seen from above.
struct ContainerInterior {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< robot frame: on the floor, between the walls
  double across_yaw_rad = 0;   ///< robot-frame direction from the grasped wall to the opposite one
  double inner_length_m = 0;   ///< distance between the walls' inner faces along that direction
  double inner_along_m = 0;    ///< distance between the end walls' inner faces; 0 when not both in sight
  double wall_height_m = 0;    ///< height of the grasped wall
};

/// Looks for the opposite wall within `max_length_m` on both sides of the wall grasp; a side
/// counts when the surface first drops below half the wall's height, then rises above it
/// again with no unknown depth between, and the floor between (its median height) lies at
/// least `min_floor_m` above the table, so that the gap between two objects standing on the
/// bare table is not taken for a box (a negative `min_floor_m` drops this rule). Returns the
/// nearer interior, or nullopt if neither side has one.
std::optional<ContainerInterior> locateContainerInterior(const RgbdImage& view, const PlanarGrasp& wall_grasp,
                                                         double max_length_m = 0.20, double min_floor_m = 0.002);

}  // namespace fewgrasp::execution
