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
  /// Open wider where the depth image shows surface under a finger's footprint higher than the
  /// finger tips (the finger would come down on the object): up to the stroke, else unchanged.
  bool widen_to_clear = true;
  double finger_clearance_m = 0.002;  ///< surface at most this much above the tips counts as clear
  /// The footprint checked is the finger's grown by this on every side: a planner that models
  /// the scene from the same depth image in cells (ompl_ur5: 5 mm) sees surface that far off.
  double finger_margin_m = 0.005;
  /// Where no opening within the stroke clears the fingers at the tip height, raise the tips
  /// (in 3 mm steps) until one does, keeping them at least `min_grip_depth_m` below the
  /// surface at the grasp point: a part lying on another object is held above what it lies
  /// on, as a person would pinch it, instead of the grasp being refused (or, unchecked,
  /// closing on nothing under an overhang).
  bool raise_to_clear = true;
  double min_grip_depth_m = 0.008;
};

/// The smallest opening, at least `cmd.width_m`, at which neither finger's footprint (its
/// thickness along the closing direction, its width across, both grown by `margin_m` on each
/// side) covers surface seen in `view` higher than `clearance_m` above the tips
/// (`cmd.position.z()`). The TCP stays where it is. nullopt when no opening within the stroke
/// clears both fingers.
std::optional<double> clearOpening(const RgbdImage& view, const InstanceGrasp& cmd, const GripperModel& gripper,
                                   double clearance_m, double margin_m = 0);

/// Height above the table (robot z) of the surface seen at pixel (u, v): from the depth
/// reading there, or the nearest valid one within `search_px`; nullopt if there is none.
std::optional<double> surfaceHeight(const RgbdImage& view, double u, double v, double search_px);

/// The TCP command for a decoded grasp: the decoded robot position and yaw, the finger tips
/// at graspTipHeight() of the surface seen at the grasp pixel, the opening widened by the
/// margin and clamped to the stroke, then (with `widen_to_clear`) to clearOpening() where that
/// exists, the tips raised first where that needs it (`raise_to_clear`). nullopt if the depth image has no reading near it.
std::optional<InstanceGrasp> graspCommand(const DecodedGrasp& grasp, const RgbdImage& view,
                                          const GripperModel& gripper, const CommandOptions& options);

}  // namespace fewgrasp::execution
