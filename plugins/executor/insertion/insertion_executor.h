#pragma once
/// @file `insertion`: grasp a peg and insert it into a hole (paper §IV-F, insertion task).
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/execution/simulated_arm.h"
#include "fewgrasp/executor/executor.h"

namespace fewgrasp::insertion {

/// Adapts, decodes the peg's grasp p1 and tip p2, finds the hole in the depth image, grasps
/// the peg, turns it tip down about the closing axis, moves the TCP over the hole and pushes
/// it in. Success: tip within the position tolerance of the hole's centre, axis within the
/// angle tolerance of vertical, and a peg that fits.
class InsertionExecutor : public Executor {
 public:
  explicit InsertionExecutor(const plugin::Params& params);
  static plugin::ParamSchema schema();
  EpisodeResult run(ExecutionContext& context) override;

 private:
  int shots_, branch_, frames_;
  bool adapt_;
  double threshold_, max_hole_radius_m_;
  execution::InsertTolerance tolerance_;
  execution::GripperModel gripper_;
  execution::CommandOptions command_;
};

}  // namespace fewgrasp::insertion
