#pragma once
/// @file A picture of a plan: top and side views of the TCP path and the arm over the scene.
#include <opencv2/core.hpp>

#include "fewgrasp/collision/collision_world.h"
#include "fewgrasp/planning/planning_types.h"

namespace fewgrasp::planning {

/// Top view (x-y, x up the image as seen from above with y to the left) and side view (x-z)
/// side by side: obstacles, the workspace, the arm's links at the start, grasp and release,
/// and the TCP path coloured by leg. RGB, CV_8UC3.
cv::Mat drawPlan(const collision::CollisionWorld& world, const PickPlacePlan& plan,
                 const Eigen::Vector2d& workspace_x, const Eigen::Vector2d& workspace_y);

}  // namespace fewgrasp::planning
