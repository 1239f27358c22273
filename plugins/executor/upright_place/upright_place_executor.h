#pragma once
/// @file `upright_place`: two-point grasping and placing the object upright (paper §IV-F).
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/grasp_evaluator.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/execution/pose_refinement.h"
#include "fewgrasp/execution/pose_run_log.h"
#include "fewgrasp/executor/executor.h"

namespace fewgrasp::upright_place {

/// Adapts, decodes p1 and p2, refines them and the object's axis in depth (refusing, before
/// the arm moves, a pose the depth contradicts), grasps across the refined axis (another
/// grasp along the body when the planner refuses one: a neighbour or a handle in a finger's
/// way), turns the object 90 degrees about the closing axis so that the perceived head goes
/// up and stands it on a free spot; an object that falls over is looked at and grasped again.
class UprightPlaceExecutor : public Executor {
 public:
  explicit UprightPlaceExecutor(const plugin::Params& params);
  static plugin::ParamSchema schema();
  EpisodeResult run(ExecutionContext& context) override;

 private:
  EpisodeResult attempts(ExecutionContext& context);
  int shots_, branch_, frames_, max_attempts_, grasp_candidates_;
  bool adapt_, refine_pose_;
  double threshold_, tolerance_deg_, candidate_step_m_, raise_tips_m_;
  Eigen::Vector2d place_xy_;
  execution::PoseRefinementOptions pose_options_;
  execution::GripperModel gripper_;
  std::shared_ptr<execution::GraspEvaluator> physics_;  ///< decides grasp outcomes (the `physics` parameter)
  execution::CommandOptions command_;
  execution::PoseRunLog log_{"upright"};
};

}  // namespace fewgrasp::upright_place
