#include "fewgrasp/physics/physics_choice.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/physics/mujoco_grasp.h"

namespace fewgrasp::physics {

const std::vector<std::string>& physicsNames() {
  static const std::vector<std::string> names{"rules", "mujoco"};
  return names;
}

void addPhysicsParam(plugin::ParamSchema& s) {
  s.text("physics", std::string("rules"),
         "what decides a grasp's outcome: rules (the hand-written outcome model) or mujoco (MuJoCo contact "
         "simulation of approach, descent, closing, lift and hold; docs/physics.md)")
      .oneOf(physicsNames());
}

std::shared_ptr<execution::GraspEvaluator> makeGraspEvaluator(const std::string& name) {
  if (name == "rules") return std::make_shared<execution::RuleGraspEvaluator>();
  if (name == "mujoco") return std::make_shared<MujocoGraspEvaluator>();
  throw InputError(fmt::format("physics = '{}'; expected one of {}", name, fmt::join(physicsNames(), ", ")));
}

std::shared_ptr<execution::GraspEvaluator> graspEvaluatorFrom(const plugin::Params& params) {
  return makeGraspEvaluator(params.get<std::string>("physics"));
}

}  // namespace fewgrasp::physics
