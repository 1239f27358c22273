#pragma once
/// @file What happens when the gripper executes a top-down grasp in a world::Scene.
///
/// The outcome follows from the scene's geometry and the parts' physical properties:
///  1. the fingers descend at the commanded opening onto the finger-tip height; a surface
///     higher than the tips under a finger (or under the palm) stops them: FingerCollision,
///     or TooNarrow when what is under the finger is the part being grasped;
///  2. the fingers close along the grasp line; the first material each finger meets at tip
///     height is its contact (nothing: Missed; two different objects: TwoObjects);
///  3. a fragile part at a contact is crushed: Damaged;
///  4. the object is lifted: each pad presses the flank it touches at tip height; where that
///     flank slopes inwards going up (a dome, a lying cylinder above its widest section) the
///     squeeze pushes the part down, and a pad holds only P * tan(atan(mu) - tilt) upwards
///     (none when the tilt exceeds the friction angle: Slipped). The weight, acting at the
///     centre of mass, twists it about the closing axis; if that torque exceeds what pad
///     friction holds (or the weight exceeds the pads' friction force) it slips: Slipped.
///     Otherwise Held.
#include <string>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::execution {

/// Outcome of one grasp attempt.
enum class GraspStatus {
  Held,             ///< the object is lifted firmly
  OpeningOutOfRange,///< the commanded opening is not in (0, stroke]
  FingerCollision,  ///< a finger or the palm hit another object (or the table) on the way down
  TooNarrow,        ///< the opening is narrower than the part at the grasp line
  Missed,           ///< the fingers closed on nothing
  TwoObjects,       ///< the fingers closed on two different objects at once
  Damaged,          ///< a fragile part (feathers, glass) was squeezed
  Slipped,          ///< the weight's torque about the grasp exceeded what friction holds
};
/// "held", "opening_out_of_range", "finger_collision", "too_narrow", "missed",
/// "two_objects", "damaged", "slipped".
std::string toString(GraspStatus status);

/// The result of evaluateGrasp: status, the objects involved, the physics, and why.
struct GraspOutcome {
  GraspStatus status = GraspStatus::Missed;
  int object = -1;        ///< scene index of the object grasped (or that was too wide / damaged)
  int obstacle = -1;      ///< scene index of what a finger hit (-1: the table or none)
  std::string part;       ///< the grasped part's name
  double part_width_m = 0;      ///< the grasped part's extent along the grasp line at tip height
  /// Where the middle of the grasped part lay along the closing direction, relative to the
  /// TCP: closing both fingers symmetrically pushes the object by minus this, centring it.
  double centring_offset_m = 0;
  double weight_torque_nm = 0;  ///< torque of the weight about the closing axis
  double friction_torque_nm = 0;///< torque the pads' friction holds
  /// The steeper tilt of the two flanks the pads press, above the squeeze direction (degrees;
  /// 0 on vertical walls).
  double flank_deg = 0;
  std::string reason;     ///< one line for a person
  bool held() const { return status == GraspStatus::Held; }
};

/// Evaluates a top-down grasp without changing the scene. `grasp.position` is the TCP (the
/// centre of the finger tips) at the bottom of the descent, `grasp.yaw_rad` the closing
/// direction and `grasp.width_m` the opening. Deterministic. Throws UsageError if the gripper
/// is invalid.
GraspOutcome evaluateGrasp(const world::Scene& scene, const GripperModel& gripper, const InstanceGrasp& grasp);

/// Finger-tip height for a grasp whose point has its top surface at `surface_z` (m above the
/// table): half-way down the part, at most `finger_depth` below its top and never lower than
/// `min_tip_z` above the table. This is what an executor commands from a depth reading.
double graspTipHeight(double surface_z, double finger_depth, double min_tip_z = 0.003);

}  // namespace fewgrasp::execution
