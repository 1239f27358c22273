#pragma once
/// @file `upright_place`: two-point grasping (p1 grasp, p2 head) and standing the object up
/// (paper §IV-F, bottle placement).
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/executor/executor.h"

namespace fewgrasp::upright_place {

/// Adapts, decodes p1 and p2 of the target, grasps at p1, turns the object 90 degrees about
/// the closing axis so that the head (the perceived p1 -> p2 direction) goes up, and stands
/// it on a free spot of the table. Success: it stands head up within the tolerance.
class UprightPlaceExecutor : public Executor {
 public:
  explicit UprightPlaceExecutor(const plugin::Params& params);
  static plugin::ParamSchema schema();
  EpisodeResult run(ExecutionContext& context) override;

 private:
  int shots_, branch_, frames_;
  bool adapt_;
  double threshold_, tolerance_deg_;
  Eigen::Vector2d place_xy_;
  execution::GripperModel gripper_;
  execution::CommandOptions command_;
};

}  // namespace fewgrasp::upright_place
