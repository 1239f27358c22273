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
  /// Set by refineHoleRim: the inner edge points of the top face the centre was fitted to,
  /// and their RMS distance from the fitted circle (a square hole's corners give a few mm).
  int rim_points = 0;
  double rim_residual_m = 0;
};

/// Finds a hole: low pixels (below a third of the surroundings) enclosed on every side by
/// material at least `min_rim_m` high within `max_radius_m`. Of several, the one with the
/// largest area. nullopt if there is none.
std::optional<HoleEstimate> locateHole(const RgbdImage& view, double max_radius_m = 0.025, double min_rim_m = 0.01);

/// Refines a hole's centre by fitting its rim: the inner edge of the top face around it (top
/// face pixels, placed in 3-D by their depth, next to a pixel more than 3 mm below the top), the
/// nearest such point in each of 72 directions from the current centre, and a least-squares
/// circle through them (Kasa's fit), four times from the better centre. A square mouth is
/// fitted as well as a round one: the circle through points spread evenly round a square is
/// centred on it. nullopt when fewer than half the directions show an edge within
/// `max_radius_m` (the hole is not enclosed by the top face).
std::optional<HoleEstimate> refineHoleRim(const RgbdImage& view, const HoleEstimate& coarse,
                                          double max_radius_m = 0.025);

}  // namespace fewgrasp::execution
