#pragma once
/// @file The choice of grasp physics: what decides the outcome of a grasp the simulated arm
/// executes (the hand-written outcome model of grasp_outcome.h, or a physics engine).
#include <memory>
#include <string>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/execution/grasp_outcome.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::execution {

/// Decides what a top-down grasp does in a scene, with the contract of evaluateGrasp: the
/// scene is not changed, `grasp.position` is the TCP at the bottom of the descent, the result
/// is deterministic. An evaluator may keep caches between calls (a compiled physics model), so
/// one instance is used by one thread at a time; episodes run one at a time, in order.
class GraspEvaluator {
 public:
  virtual ~GraspEvaluator();
  /// The name a pipeline selects it by ("rules", "mujoco").
  virtual std::string name() const = 0;
  virtual GraspOutcome evaluate(const world::Scene& scene, const GripperModel& gripper, const InstanceGrasp& grasp) = 0;
};

/// The hand-written outcome model (evaluateGrasp) behind the GraspEvaluator interface.
class RuleGraspEvaluator final : public GraspEvaluator {
 public:
  std::string name() const override { return "rules"; }
  GraspOutcome evaluate(const world::Scene& scene, const GripperModel& gripper, const InstanceGrasp& grasp) override {
    return evaluateGrasp(scene, gripper, grasp);
  }
};

}  // namespace fewgrasp::execution
