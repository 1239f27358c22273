#pragma once
/// @file An independent re-check of returned trajectories, densely and by another code path.
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/collision/collision_world.h"
#include "fewgrasp/planning/planning_types.h"

namespace fewgrasp::planning {

/// Step sizes and limits of the dense validator.
struct DenseValidatorOptions {
  double tcp_step = 0.005;                    ///< m between checked states, at the TCP
  double joint_step = 0.5 * 3.14159265358979323846 / 180.0;  ///< rad between checked states
  ArmJoints max_velocity = ArmJoints::Constant(3.14159265358979323846);
  ArmJoints max_acceleration = ArmJoints::Constant(3.14159265358979323846);
};

/// What the validator found for one trajectory or plan.
struct ValidationResult {
  bool valid = true;
  std::string reason;           ///< first problem, one line
  std::size_t states_checked = 0;
};

/// Re-checks trajectories independently of the planner's own checks: every segment is
/// interpolated so that no joint moves more than joint_step and the TCP no more than
/// tcp_step between checked states, and each state is checked with FCL's dynamic AABB tree
/// broadphase (not the planner's bounding-sphere culling); joint limits, continuity of
/// consecutive legs, speeds and accelerations are checked too. Per call state only: one
/// validator may serve several threads.
class DenseValidator {
 public:
  DenseValidator(const collision::CollisionWorld& world, DenseValidatorOptions options = {});
  ~DenseValidator();
  /// One leg; `world` is what the leg was planned against (e.g. with the held object cleared).
  ValidationResult validateLeg(const LegTrajectory& leg, const collision::CollisionWorld& world) const;
  /// A single state.
  bool stateValid(const ArmJoints& q, double opening, const collision::CollisionWorld& world, std::string* why) const;
  const DenseValidatorOptions& options() const { return options_; }

 private:
  struct Scene;
  bool stateValid(const ArmJoints& q, double opening, const Scene& scene, std::string* why) const;
  DenseValidatorOptions options_;
  std::shared_ptr<const robot::RobotModel> model_;
};

}  // namespace fewgrasp::planning

namespace fewgrasp::planning {
class PickPlacePlanner;
/// Validates every leg of a successful plan against the world it was planned in (the scene
/// before the grasp; after "close", the scene with the held object cleared, and for transport
/// and place the request's held object attached to the tool when it gives one), and that each
/// leg starts where the previous one ended. States checked are summed.
ValidationResult validatePlan(const PickPlacePlanner& planner, const PickPlaceRequest& request,
                              const PickPlacePlan& plan, const DenseValidator& validator);
}  // namespace fewgrasp::planning
