#pragma once
/// @file Releasing objects onto the table and judging whether they ended up in a container.
#include <memory>

#include "fewgrasp/world/scene.h"

namespace fewgrasp::execution {

/// Where a released object came to rest.
struct PlaceResult {
  std::size_t index = 0;  ///< scene index of the placed object
  world::Pose2 pose;      ///< its pose after the drop
  int support = -1;       ///< scene index of what it rests on (-1: the table)
};

/// Drops `model` at (x, y, yaw): it comes to rest on the highest surface under its footprint
/// (2.5-D: no tipping, no sliding) and is appended to the scene.
PlaceResult dropObject(world::Scene& scene, std::shared_ptr<const world::ObjectModel> model, double x, double y,
                       double yaw_rad);

/// How an object lies relative to a container (a box).
enum class Containment {
  Inside,  ///< its whole footprint is within the container's and it rests below the rim
  OnRim,   ///< it rests on the container's walls (or hangs over them)
  Outside, ///< it is not on the container at all
};
/// "inside", "on_rim", "outside".
std::string toString(Containment c);

/// Judges object `object` against container `container` (scene indices). Throws UsageError
/// for indices out of range or equal.
Containment containment(const world::Scene& scene, std::size_t container, std::size_t object);

}  // namespace fewgrasp::execution
