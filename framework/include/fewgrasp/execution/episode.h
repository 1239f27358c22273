#pragma once
/// @file Steps every executor of a synthetic world shares: look, decode, choose, plan.
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/planning/motion_planner.h"
#include "fewgrasp/policy/policy.h"
#include "fewgrasp/world/synthetic_environment.h"

namespace fewgrasp::execution {

/// The synthetic world behind an episode's Environment; throws UsageError naming the
/// executor when the scene plugin gives none (grasp physics needs the live scene).
world::SyntheticEnvironment& syntheticWorld(Environment& environment, const std::string& executor);

/// One look at the scene: the observation and every decoded grasp.
struct Perception {
  RgbdImage view;
  std::vector<DecodedGrasp> grasps;
};
/// Observes, predicts with the policy's current weights and decodes.
Perception perceive(Environment& environment, Policy& policy, const Decoder& decoder);

/// The most confident grasp of `branch` with score >= threshold, skipping grasps closer than
/// `exclusion_px` to any of `excluded` (pixels where an attempt already failed); null if none.
const DecodedGrasp* bestGrasp(const std::vector<DecodedGrasp>& grasps, int branch, double threshold,
                              const std::vector<Eigen::Vector2d>& excluded = {}, double exclusion_px = 0);

/// Plans the pick and place with the pipeline's planner, when it has one. Returns nullopt
/// without a planner (the simulated arm then executes the grasp directly).
std::optional<planning::PickPlacePlan> planPick(const MotionPlanner* planner, const InstanceGrasp& grasp,
                                                const RgbdImage& view, const std::optional<Eigen::Vector3d>& place,
                                                std::uint64_t seed, bool approach_only = false);

}  // namespace fewgrasp::execution
