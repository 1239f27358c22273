#pragma once
/// @file Objects standing on one end: what an upright placement or an insertion leaves behind.
///
/// The world's objects are modelled lying down (outlines seen from above, extruded). An
/// object stood on its end is drawn as what the camera sees of it then: a cylinder as wide as
/// the object and as tall as it is long, its top end coloured like the part that is up.
#include <memory>

#include <Eigen/Core>

#include "fewgrasp/world/object_model.h"

namespace fewgrasp::execution {

/// The unit direction, in the object frame, from a designated point to its second point p2
/// (the bottle's head, the mug's opening, the peg's tip): the first point that has one.
/// Throws UsageError naming the object if no point has a p2.
Eigen::Vector2d headAxis(const world::ObjectModel& model);

/// The model of `model` standing with object-frame direction `up` (unit) pointing up. Same id
/// and family, same mass; one designated any-angle point at its centre.
std::shared_ptr<const world::ObjectModel> standingModel(const world::ObjectModel& model, const Eigen::Vector2d& up);

/// Half the object's extent across `axis` (unit, object frame) and half its height, whichever
/// is larger: the radius of its footprint when standing on that axis.
double standingRadius(const world::ObjectModel& model, const Eigen::Vector2d& axis);

}  // namespace fewgrasp::execution
