#pragma once
/// @file Grasp execution in MuJoCo: the executors' grasp (approach, descend, close, lift, hold)
/// simulated with contacts, behind the same interface as the hand-written outcome model.
///
/// The verdict follows what the simulation shows, with the causes of grasp_outcome.h:
///  - the commanded opening outside the stroke, or tips below the table: as the outcome model
///    (nothing to simulate);
///  - the hand stops more than `blocked_tolerance_m` above the commanded tip height on the way
///    down: FingerCollision, or TooNarrow when what it rests on is the object at the grasp line;
///  - after closing, no finger presses anything or the fingers met: Missed; the two fingers press
///    different objects: TwoObjects;
///  - a finger presses a fragile part harder than `fragile_break_force_n` at any time: Damaged;
///  - after the lift and the hold the object rose less than `min_lift_fraction` of the hand's
///    rise or turned more than `max_tilt_deg` in the hand: Slipped. Otherwise Held.
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/execution/grasp_evaluator.h"
#include "fewgrasp/physics/contact_settings.h"

namespace fewgrasp::physics {

/// The grasp sequence and the thresholds of the verdict.
struct GraspSequence {
  double approach_clearance_m = 0.01;  ///< tips start this far above the highest object (or the target)
  double descend_speed_m_s = 0.2;
  double settle_s = 0.06;              ///< dwell at the bottom before closing
  double close_speed_m_s = 0.15;       ///< closing speed of each finger's servo target
  double close_s = 0.1;                ///< dwell after the targets passed the centre
  double lift_m = 0.10;
  double lift_speed_m_s = 0.2;
  double hold_s = 0.3;
  double blocked_tolerance_m = 0.0025; ///< hand further above its goal than this after the descent: blocked
  double min_lift_fraction = 0.8;
  double max_tilt_deg = 10.0;
  double fragile_break_force_n = 15.0; ///< contact force at which a fragile part gives way
  /// Only objects whose outline circle comes within this of the hand's reach (half the stroke
  /// plus a finger, round the TCP) are simulated, with whatever they rest on; the rest of the
  /// table cannot touch the hand in one grasp and would only cost time.
  double neighbourhood_m = 0.05;
  /// Throws UsageError naming the field whose value is out of range.
  void validate() const;
};

/// What the simulation measured in one grasp (beyond the verdict).
struct MujocoTrial {
  execution::GraspOutcome outcome;
  double tip_height_error_m = 0;   ///< hand above its commanded tip height at the end of the descent
  double opening_after_close_m = 0;///< distance between the pads after closing
  double lift_fraction = 0;        ///< object rise over hand rise (0 when nothing was lifted)
  double tilt_deg = 0;             ///< the object's turn in the hand from closed to end of hold
  double max_fragile_force_n = 0;  ///< largest normal force of a finger on a fragile part
  int steps = 0;                   ///< simulation steps run
};

/// MuJoCo as the grasp physics. One compiled model serves a scene: every object a free body
/// placed per grasp through its joint (objects out of the hand's reach, or gone from the scene,
/// parked far off with collisions off), the hand's place, yaw and grip force set per grasp. It
/// is reused while the objects of the scene are among those it was compiled with (the same
/// scene after a pick or a push) and the gripper geometry is the same. Deterministic: the same scene and grasp give the same trial. One thread at a time.
class MujocoGraspEvaluator final : public execution::GraspEvaluator {
 public:
  /// Throws UsageError if a setting is out of range.
  explicit MujocoGraspEvaluator(ContactSettings contact = {}, GraspSequence sequence = {});
  ~MujocoGraspEvaluator() override;
  MujocoGraspEvaluator(const MujocoGraspEvaluator&) = delete;
  MujocoGraspEvaluator& operator=(const MujocoGraspEvaluator&) = delete;

  std::string name() const override { return "mujoco"; }
  execution::GraspOutcome evaluate(const world::Scene& scene, const execution::GripperModel& gripper,
                                   const InstanceGrasp& grasp) override;
  /// The same, with what the simulation measured. Throws UsageError if the gripper is invalid,
  /// InputError if MuJoCo refuses the scene's model (the message names MuJoCo's reason).
  MujocoTrial simulate(const world::Scene& scene, const execution::GripperModel& gripper, const InstanceGrasp& grasp);

  /// Scene indices of the objects simulated for `grasp` (see GraspSequence::neighbourhood_m).
  std::vector<int> simulatedObjects(const world::Scene& scene, const execution::GripperModel& gripper,
                                    const InstanceGrasp& grasp) const;

  const ContactSettings& contact() const { return contact_; }
  const GraspSequence& sequence() const { return sequence_; }
  /// How many times a model was compiled (a new scene or gripper geometry).
  int compilations() const;

 private:
  struct Compiled;
  // Compiles a model with a slot per object of `full` unless the current one (of the same room)
  // has a slot for each; returns each object's slot.
  std::vector<int> prepare(const world::Scene& full, const execution::GripperModel& gripper, int room);
  // One trial among the objects of `near`, object i in slot slots[i] of the current model.
  MujocoTrial simulateNear(const world::Scene& near, const execution::GripperModel& gripper, const InstanceGrasp& grasp,
                           const std::vector<int>& slots);
  ContactSettings contact_;
  GraspSequence sequence_;
  std::unique_ptr<Compiled> compiled_;
  int compilations_ = 0;
};

}  // namespace fewgrasp::physics
