#pragma once
/// @file Places found in the depth image: a free spot on the table, a hole to insert into.
#include <optional>

#include <Eigen/Core>

#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::execution {

/// The point of the table nearest `preferred_xy` (robot frame, searched on a 5 mm grid within
/// the workspace x in [0.25, 0.65], y in [-0.20, 0.20]) around which a disc of `radius_m`
/// shows bare table (surface below `max_height_m`) in the view; nullopt if none is free.
std::optional<Eigen::Vector2d> freeSpot(const RgbdImage& view, const Eigen::Vector2d& preferred_xy, double radius_m,
                                        double max_height_m = 0.003);

/// A hole seen from above.
struct HoleEstimate {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< robot frame, at the bottom of the hole
  double radius_m = 0;       ///< radius of a disc of the hole's area
  double rim_height_m = 0;   ///< median height of the material around it
};

/// Finds a hole: low pixels (below a third of the surroundings) enclosed on every side by
/// material at least `min_rim_m` high within `max_radius_m`. Of several, the one with the
/// largest area. nullopt if there is none.
std::optional<HoleEstimate> locateHole(const RgbdImage& view, double max_radius_m = 0.025, double min_rim_m = 0.01);

}  // namespace fewgrasp::execution
