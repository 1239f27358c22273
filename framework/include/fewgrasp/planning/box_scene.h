#pragma once
/// @file Cluttered tabletop scenes of boxes, rendered to depth: the planning benchmark's
/// scenes until the synthetic world supplies its own images.
#include <vector>

#include "fewgrasp/collision/box_obstacle.h"
#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/planning/planning_types.h"
#include "fewgrasp/robot/robot_config.h"

namespace fewgrasp::planning {

/// Sizes and counts of generated boxes.
struct BoxSceneOptions {
  int min_boxes = 4, max_boxes = 10;
  double min_short_side = 0.02, max_short_side = 0.06;  ///< graspable across the short side
  double min_long_side = 0.03, max_long_side = 0.10;
  double min_height = 0.02, max_height = 0.10;
  double min_gap = 0.03;  ///< least distance between boxes' bounding circles (m)
};

/// Boxes standing on the table inside the workspace, not overlapping; same seed, same scene.
std::vector<collision::BoxObstacle> generateBoxScene(Rng& rng, const robot::RobotConfig& config,
                                                     const BoxSceneOptions& options = {});

/// Ray-cast depth (and a flat-shaded RGB) of boxes on the table z = 0 seen by `camera`.
RgbdImage renderBoxes(const std::vector<collision::BoxObstacle>& boxes, const CameraModel& camera);

/// A top-down grasp across the box's short horizontal side, `depth` below its top (at most
/// half its height), 1 cm above the table at least.
InstanceGrasp graspAcross(const collision::BoxObstacle& box, double depth = 0.02);

/// The box as a held object (planning_types.h) for a grasp of it: the circle around its
/// footprint, from its bottom to its top, relative to the grasp.
HeldObject heldBox(const collision::BoxObstacle& box, const InstanceGrasp& grasp);

}  // namespace fewgrasp::planning
