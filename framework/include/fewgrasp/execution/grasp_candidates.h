#pragma once
/// @file Other grasps along a refined object's axis, to try when the planner refuses the
/// decoded one: a finger that would come down on a neighbour, or on a mug's handle beside the
/// grasp, clears it a centimetre further along the body.
#include <vector>

#include "fewgrasp/execution/pose_refinement.h"

namespace fewgrasp::execution {

/// Up to `count` along-axis offsets (m) from the refined p1: 0 first, then +step, -step,
/// +2 step, ... keeping those whose cross-section is as wide as the object's typical one
/// (within 25 % of the median section: the body, not a neck, knob or handle) and that stay
/// `end_margin_m` inside the outline's ends (a grasp beside a mug's handle may have to be
/// near its rim).
std::vector<double> graspOffsetsAlongAxis(const RefinedPose& pose, int count, double step_m,
                                          double end_margin_m = 0.005);

}  // namespace fewgrasp::execution
