#pragma once
/// @file Agreement of two grasp physics (the hand-written outcome model and MuJoCo) on grasps
/// drawn in arranged tabletop scenes: the confusion matrix by failure cause.
///
/// The grasps are drawn the way a policy errs: around a designated grasp of an object of the
/// scene (position, angle and opening disturbed by Gaussian errors), or, for a share of them,
/// at a random point of an object's footprint with a random closing angle. Tip height and
/// opening follow the executors' grasp command (graspTipHeight below the surface there, the
/// opening margin on top of the width).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/execution/grasp_evaluator.h"
#include "fewgrasp/world/clutter.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::physics {

/// How the trial scenes and their grasps are drawn.
struct TrialDrawOptions {
  int scenes = 100;               ///< N, C and D arrangements in turn
  int grasps_per_scene = 20;
  double position_sigma_m = 0.006;///< error of a grasp around a designated point, each axis
  double angle_sigma_deg = 12.0;
  double width_sigma_m = 0.006;
  double random_share = 0.3;      ///< grasps at a random footprint point and angle instead
  double opening_margin_m = 0.01; ///< as the executors' opening_margin_m
  double finger_depth_m = 0.03;   ///< as the executors' finger_depth_m
  std::uint64_t seed = 1;
  /// Throws InputError naming the option whose value is out of range.
  void validate() const;
};

/// One arranged scene and the grasps tried in it (each on the unchanged scene).
struct TrialScene {
  world::Clutter clutter = world::Clutter::NonCluttered;
  world::Scene scene;
  std::vector<InstanceGrasp> grasps;
};

/// Scenes over the default catalogue's objects of every pool (seen, assemblies, held-out),
/// arranged as the dataset arranges them. Deterministic in the options.
std::vector<TrialScene> drawTrialScenes(const TrialDrawOptions& options);

/// Counts of (first evaluator's status, second's status) over every grasp.
struct AgreementMatrix {
  static constexpr int kStatuses = 8;  ///< the GraspStatus values, in declaration order
  std::array<std::array<int, kStatuses>, kStatuses> counts{};  ///< [first][second]
  std::string first, second;           ///< the evaluators' names
  int total() const;
  int agreed() const;                  ///< same status
  /// Both held or both failed, whatever the cause.
  int agreedOnSuccess() const;
  /// The matrix as a Markdown table (rows: first, columns: second), with the totals.
  std::string markdown() const;
};

/// One grasp of the study and both verdicts (for a per-grasp table).
struct GraspVerdicts {
  int scene = 0;                      ///< index into the scenes evaluated
  const TrialScene* trial = nullptr;
  const InstanceGrasp* grasp = nullptr;
  execution::GraspOutcome first, second;
};

/// Evaluates every grasp of `scenes` with both evaluators. `progress`, if given, is called
/// after each scene with the scenes done; `each`, if given, with every grasp's verdicts.
AgreementMatrix compareEvaluators(const std::vector<TrialScene>& scenes, const execution::GripperModel& gripper,
                                  execution::GraspEvaluator& first, execution::GraspEvaluator& second,
                                  const std::function<void(int)>& progress = {},
                                  const std::function<void(const GraspVerdicts&)>& each = {});

/// A CSV header and one row of a grasp's verdicts: scene, clutter, the object and part the first
/// evaluator names (else the second's), the part's profile, the tip height over the part's top
/// there, both statuses and both reasons.
std::string verdictsCsvHeader();
std::string verdictsCsvRow(const GraspVerdicts& v);

}  // namespace fewgrasp::physics
