#pragma once
/// @file `pick`: instance pick and place in a synthetic world (paper §IV-C, §IV-D, Table III).
#include <optional>
#include <string>

#include "fewgrasp/execution/candidate_search.h"
#include "fewgrasp/execution/grasp_evaluator.h"
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/execution/simulated_arm.h"
#include "fewgrasp/executor/executor.h"
#include "fewgrasp/world/synthetic_environment.h"

namespace fewgrasp::pick {

/// Where picked objects go.
enum class PlaceMode {
  Container,  ///< into the container the o2 branch finds (pick and place 1)
  Bin,        ///< into the bin beside the table at place_xy (clearing, indiscriminate grasping)
};

/// Which lifted objects count as correct picks.
enum class TargetRule {
  Instance,  ///< the task's o1 object only
  Family,    ///< any object of o1's family (several instances of a kind of target)
  Any,       ///< every object (indiscriminate grasping)
};

/// Adapts on the support set, then repeatedly: observe, decode, test the o1 candidates at or
/// above the threshold in order of confidence for feasibility before the arm moves (depth, then
/// the planner; refined locally where blocked), execute the first feasible one with the grasp
/// outcome model, place what was lifted and look again, until every target is placed, no
/// grasp reaches the threshold, grasps fail `max_failures` times in a row or the attempts run
/// out. Counts precision and recall per lift: identical copies of a target share one object
/// id and each counts; lifting something back out of the container is a repick. When the
/// episode holds a sequence of targets (Environment::sequenceLength() > 1), it does all of this
/// for each target in turn, adapting anew, and a target lifted out of its turn is a false pick.
class PickExecutor : public Executor {
 public:
  explicit PickExecutor(const plugin::Params& params);
  static plugin::ParamSchema schema();
  EpisodeResult run(ExecutionContext& context) override;

 private:
  struct EpisodeTally;
  /// Adapts to target `turn` of the episode's sequence and picks until it is placed or given up.
  void pickTurn(ExecutionContext& context, world::SyntheticEnvironment& world, execution::SimulatedArm& arm, int turn,
                EpisodeTally& tally) const;

  /// Sets the neighbour blocking `target` (the best refused candidate) down elsewhere: true when
  /// it was moved, false when the arm moved but did not hold it, nullopt when nothing was done
  /// (no blocker seen, no free spot, no feasible grasp on it).
  std::optional<bool> moveBlocker(ExecutionContext& context, world::SyntheticEnvironment& world,
                                  execution::SimulatedArm& arm, const RgbdImage& view, const DecodedGrasp& target,
                                  EpisodeTally& tally) const;

  int shots_, branch_, container_branch_, max_attempts_, max_failures_, frames_, max_moves_ = 0;
  bool adapt_, move_blockers_ = true;
  double threshold_, container_threshold_, exclusion_px_;
  PlaceMode place_;
  TargetRule rule_;
  Eigen::Vector2d bin_xy_;
  execution::GripperModel gripper_;
  std::shared_ptr<execution::GraspEvaluator> physics_;  ///< decides grasp outcomes (the `physics` parameter)
  execution::CommandOptions command_;
  execution::FeasibilityOptions feasibility_;
  // Totals over the episodes of a run, for the running precision and recall.
  double total_true_ = 0, total_false_ = 0, total_targets_ = 0, total_placed_ = 0;
  double total_attempts_ = 0, total_held_ = 0, total_refusals_ = 0;
  std::size_t total_episodes_ = 0, total_successes_ = 0;
};

}  // namespace fewgrasp::pick
