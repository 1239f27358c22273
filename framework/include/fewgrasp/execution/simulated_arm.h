#pragma once
/// @file The simulated arm: grasps, carries and releases objects of a world::Scene.
///
/// What the arm does to the scene is the consequence of the outcome model: a held object is
/// removed from the table and moves rigidly with the gripper; released, it drops onto what is
/// under it. Reorienting the held object (turning it 90 degrees about the closing axis) gives
/// the paper's upright placement and peg insertion; their success follows from how the object
/// really sits in the gripper, not from what the perception believed.
#include <memory>
#include <optional>
#include <string>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/execution/grasp_evaluator.h"
#include "fewgrasp/execution/grasp_outcome.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/execution/placement.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::execution {

/// The object in the gripper: its model, where it lay (after the closing fingers centred it
/// between them), and the grasp that lifted it.
struct HeldObject {
  std::shared_ptr<const world::ObjectModel> model;
  world::Pose2 pose_at_grasp;
  InstanceGrasp grasp;
  std::string part;
};

/// Outcome of standing the held object on its end.
enum class UprightStatus {
  Standing,   ///< head up within the tolerance
  UpsideDown, ///< it stands, but on its head
  Toppled,    ///< too tilted to stand: it fell over and lies on the table
};
/// "standing", "upside_down", "toppled".
std::string toString(UprightStatus status);

/// Result of SimulatedArm::placeUpright.
struct UprightResult {
  UprightStatus status = UprightStatus::Toppled;
  double tilt_deg = 0;   ///< angle between the object's head axis and straight up
  PlaceResult placed;
  std::string reason;
  bool ok() const { return status == UprightStatus::Standing; }
};

/// Outcome of inserting the held peg into a hole.
enum class InsertStatus {
  Inserted, ///< within the position and angle tolerances and the peg fits
  Jammed,   ///< the tip found the hole but the peg does not go in: it is as wide as the hole or wider
  Offset,   ///< off the hole: the tip came down, and the search ended, too far from the hole's centre
  Tilted,   ///< the peg's axis is too far from vertical to enter
  Dropped,  ///< the contact force pushed the peg out of the fingers
};
/// "inserted", "jammed", "off_hole", "tilted", "dropped".
std::string toString(InsertStatus status);

/// How precise an insertion has to be (the 2 mm and 5 degrees by default). The hole's
/// chamfered mouth guides a tip that comes within `position_m` of its centre into the hole.
struct InsertTolerance {
  double position_m = 0.002;
  double angle_deg = 5.0;
};

/// A compliant search on contact, as a force-controlled arm inserts. The peg is pushed down
/// until the contact force reaches `contact_force_n`; a tip resting on the surface beside the
/// hole then slides, pressed at that force, along an Archimedean spiral round the point where
/// it came down (`spiral_pitch_m` further out each turn, at `speed_m_s`) until it drops into
/// the hole's mouth, or until `max_time_s` or `max_radius_m` is reached. `max_time_s` = 0 is a
/// single push without a search.
struct InsertSearch {
  double contact_force_n = 10.0;
  double spiral_pitch_m = 0.0015;
  double speed_m_s = 0.005;
  double max_time_s = 15.0;
  double max_radius_m = 0.006;
  /// Throws UsageError naming the field that is negative or not finite (or a pitch, speed or
  /// force that is not positive).
  void validate() const;
};

/// Result of SimulatedArm::insert.
struct InsertResult {
  InsertStatus status = InsertStatus::Offset;
  double contact_error_m = 0;   ///< tip to hole centre in the table plane where it first came down
  double position_error_m = 0;  ///< tip to hole centre at the end (in the hole: within its clearance)
  double tilt_deg = 0;          ///< peg axis to straight down
  double peg_radius_m = 0, hole_radius_m = 0;
  double search_time_s = 0;     ///< time spent sliding on the surface
  double search_path_m = 0;     ///< distance slid
  double axial_hold_n = 0;      ///< axial force the pads' friction holds
  PlaceResult placed;
  std::string reason;
  bool ok() const { return status == InsertStatus::Inserted; }
};

/// `v` (robot frame, relative to the TCP) turned by `turn` * 90 degrees about the horizontal
/// closing axis of yaw `closing_yaw_rad`: with turn = +1 the direction left of the closing
/// direction goes up. The turn placeUpright and insert give the held object.
Eigen::Vector3d turnAboutClosingAxis(const Eigen::Vector3d& v, double closing_yaw_rad, int turn);

/// A gripper that acts on a scene. The gripper description is immutable; the held object is
/// the per-episode state.
class SimulatedArm {
 public:
  /// Throws UsageError if the gripper is invalid. Grasps follow the hand-written outcome model.
  explicit SimulatedArm(GripperModel gripper = {});
  /// The same with the grasp physics `evaluator` (null: the hand-written outcome model).
  SimulatedArm(GripperModel gripper, std::shared_ptr<GraspEvaluator> evaluator);
  const GripperModel& gripper() const { return gripper_; }
  bool holding() const { return held_.has_value(); }
  /// The held object; throws UsageError when holding nothing.
  const HeldObject& held() const;

  /// Executes a grasp. When the object is held it leaves the table (the scene loses it);
  /// otherwise the scene is unchanged. Throws UsageError if already holding something.
  GraspOutcome grasp(world::Scene& scene, const InstanceGrasp& grasp);
  /// What grasp() would do, by the same physics, without changing the scene or the arm.
  GraspOutcome preview(const world::Scene& scene, const InstanceGrasp& grasp) const;

  /// Carries the held object rigidly to a TCP at (x, y) with closing direction `yaw_rad` and
  /// opens: it drops onto the highest surface under it. Throws UsageError if holding nothing.
  PlaceResult place(world::Scene& scene, const Eigen::Vector2d& tcp_xy, double yaw_rad);

  /// Turns the held object 90 degrees about the closing axis and stands it on the table
  /// below a TCP at `tcp_xy` (closing direction unchanged). `turn` is +1 to turn the side
  /// left of the closing direction up, -1 for the other way: the executor picks it from the
  /// head direction it perceived. `tolerance_deg` is the largest tilt that still stands.
  UprightResult placeUpright(world::Scene& scene, const Eigen::Vector2d& tcp_xy, int turn, double tolerance_deg);

  /// Turns the held peg 90 degrees (as placeUpright, `turn` chosen to point its tip, p2,
  /// down), moves the TCP over `tcp_xy` and pushes it into the hole of scene object `hole`
  /// (the p2 of its designated point). The peg stays in the hole when inserted; otherwise it
  /// is released lying where it came down.
  InsertResult insert(world::Scene& scene, std::size_t hole, const Eigen::Vector2d& tcp_xy, int turn,
                      const InsertTolerance& tolerance);
  /// The same with a compliant search on contact (InsertSearch). Checked in this order:
  /// `dropped` (the contact force and the peg's weight exceed what the pads' friction holds
  /// along the axis, 2 * friction * grip force), `tilted`, then the search: a tip that never
  /// comes within the position tolerance of the hole's centre is `off_hole`; one that does
  /// but whose peg is as wide as the hole or wider is `jammed`; else `inserted`.
  InsertResult insert(world::Scene& scene, std::size_t hole, const Eigen::Vector2d& tcp_xy, int turn,
                      const InsertTolerance& tolerance, const InsertSearch& search);

  /// Where the tip (p2) of the held object would be, relative to the TCP, after the turn:
  /// robot-frame offset (x, y, z). What a calibrated robot would know only approximately.
  Eigen::Vector3d turnedOffset(const Eigen::Vector2d& object_point, int turn) const;

 private:
  GripperModel gripper_;
  std::shared_ptr<GraspEvaluator> evaluator_;  ///< never null
  std::optional<HeldObject> held_;
};

}  // namespace fewgrasp::execution
