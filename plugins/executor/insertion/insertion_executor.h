#pragma once
/// @file `insertion`: grasp a peg and insert it into a hole (paper §IV-F, insertion task).
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/grasp_evaluator.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/execution/pose_refinement.h"
#include "fewgrasp/execution/pose_run_log.h"
#include "fewgrasp/execution/simulated_arm.h"
#include "fewgrasp/executor/executor.h"

namespace fewgrasp::insertion {

/// Adapts, decodes the peg's grasp p1 and tip p2, refines the peg's pose in depth (refusing a
/// pose the depth contradicts), finds the hole in the depth image and fits its rim, grasps
/// the peg across its refined axis (another grasp along the shaft when the planner refuses),
/// predicts where the tip sits in the hand, brings the predicted tip over the hole, and
/// pushes it in with a compliant spiral search on contact. Success: the tip found the hole
/// within the position tolerance, the axis within the angle tolerance of vertical, and a
/// peg that fits.
class InsertionExecutor : public Executor {
 public:
  explicit InsertionExecutor(const plugin::Params& params);
  static plugin::ParamSchema schema();
  EpisodeResult run(ExecutionContext& context) override;

 private:
  EpisodeResult attempt(ExecutionContext& context);
  int shots_, branch_, frames_, grasp_candidates_;
  bool adapt_, refine_pose_;
  double threshold_, max_hole_radius_m_, candidate_step_m_;
  execution::InsertTolerance tolerance_;
  execution::InsertSearch search_;
  execution::PoseRefinementOptions pose_options_;
  execution::GripperModel gripper_;
  std::shared_ptr<execution::GraspEvaluator> physics_;  ///< decides grasp outcomes (the `physics` parameter)
  execution::CommandOptions command_;
  execution::PoseRunLog log_{"insertion"};
};

}  // namespace fewgrasp::insertion
