#pragma once
/// @file The executors' `physics` parameter: which grasp physics a pipeline runs with.
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/execution/grasp_evaluator.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::physics {

/// The names `physics` accepts: "rules" (the hand-written outcome model, the default) and "mujoco".
const std::vector<std::string>& physicsNames();

/// Adds `physics` (one of physicsNames(), default "rules") to an executor's schema.
void addPhysicsParam(plugin::ParamSchema& schema);

/// The evaluator named `name`, with its default settings. Throws InputError naming the value
/// and the accepted names when it is none of them.
std::shared_ptr<execution::GraspEvaluator> makeGraspEvaluator(const std::string& name);

/// The evaluator the `physics` parameter of `params` names.
std::shared_ptr<execution::GraspEvaluator> graspEvaluatorFrom(const plugin::Params& params);

}  // namespace fewgrasp::physics
