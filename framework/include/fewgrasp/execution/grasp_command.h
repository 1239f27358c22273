#pragma once
/// @file From a decoded grasp to the command the arm executes: where the finger tips go down
/// to, and how wide the gripper opens, read from the depth image the grasp was found in.
#include <optional>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/execution/gripper.h"

namespace fewgrasp::execution {

/// How a decoded grasp becomes a command.
struct CommandOptions {
  double finger_depth_m = 0.03;    ///< the tips go at most this far below the surface at the grasp point
  double min_tip_m = 0.003;        ///< ... and never closer to the table than this
  double opening_margin_m = 0.01;  ///< open this much wider than the decoded width (within the stroke)
  double depth_search_px = 6.0;    ///< where depth has no reading, use the nearest one within this radius
};

/// Height above the table (robot z) of the surface seen at pixel (u, v): from the depth
/// reading there, or the nearest valid one within `search_px`; nullopt if there is none.
std::optional<double> surfaceHeight(const RgbdImage& view, double u, double v, double search_px);

/// The TCP command for a decoded grasp: the decoded robot position and yaw, the finger tips
/// at graspTipHeight() of the surface seen at the grasp pixel, the opening widened by the
/// margin and clamped to the stroke. nullopt if the depth image has no reading near it.
std::optional<InstanceGrasp> graspCommand(const DecodedGrasp& grasp, const RgbdImage& view,
                                          const GripperModel& gripper, const CommandOptions& options);

}  // namespace fewgrasp::execution
