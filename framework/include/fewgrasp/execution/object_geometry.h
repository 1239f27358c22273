#pragma once
/// @file Geometric queries on placed objects that the grasp physics needs (beyond world::Scene).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fewgrasp/world/scene.h"

namespace fewgrasp::execution {

/// Whether object `o` has material at robot-frame point xy and height z above the table:
/// some part's outline covers xy and z lies between the part's bottom and its top there.
/// Returns the part index, or nullopt.
std::optional<int> partAt(const world::PlacedObject& o, const Eigen::Vector2d& xy, double z);

/// Length of the run of material of object `o` along unit direction `d` through the point
/// c + s * d (which must have material at height z), scanning at most `limit` each way in
/// 0.5 mm steps: the part's extent along a grasp line at tip height.
double materialRun(const world::PlacedObject& o, const Eigen::Vector2d& c, const Eigen::Vector2d& d, double z,
                   double s, double limit = 0.3);

/// Height of the top of object `o` at robot-frame xy above the table, or nullopt outside it.
std::optional<double> topOf(const world::PlacedObject& o, const Eigen::Vector2d& xy);

/// Robot-frame points covering the object's footprint: a grid of `step_m` over its outline
/// (at least every outline vertex pulled slightly inwards).
std::vector<Eigen::Vector2d> footprintSamples(const world::PlacedObject& o, double step_m = 0.004);

/// Samples of a rectangle centred at `centre`, `length` along unit direction `along` and
/// `width` across it, `nu` x `nv` points including the edges.
std::vector<Eigen::Vector2d> rectangleSamples(const Eigen::Vector2d& centre, const Eigen::Vector2d& along,
                                              double length, double width, int nu, int nv);

}  // namespace fewgrasp::execution
