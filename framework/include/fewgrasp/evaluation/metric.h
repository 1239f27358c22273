#pragma once
/// @file The paper's success metric for instance grasping (§IV-A).
///
/// A predicted grasp of one object is right when its position is within 2 grid cells of the
/// labelled grasp point, its opening width within 2 cells of the labelled width, and its
/// rotation within 24 degrees (180-degree symmetry). A task example counts only when every
/// target branch (o1 and o2) is right and no branch is confused with another object, i.e. a
/// branch's prediction is nearer to its own target than to any other branch's target.
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/grasp.h"

namespace fewgrasp::evaluation {

/// Tolerances of the metric; grid cells are the policy's map cells (16 px for 28 x 28 over 448).
struct GraspTolerance {
  double position_cells = 2.0;
  double width_cells = 2.0;
  double angle_deg = 24.0;
  /// Throws InputError naming the field if any tolerance is negative.
  void validate() const;
};

/// Why a branch was judged as it was.
enum class BranchStatus { Correct, NoPrediction, PositionError, AngleError, WidthError, Confused };
/// "correct", "no prediction", "position error", ...
std::string toString(BranchStatus status);

/// The judgement of one branch, with the errors measured.
struct BranchJudgement {
  BranchStatus status = BranchStatus::NoPrediction;
  double position_error_cells = 0;
  double angle_error_deg = 0;
  double width_error_cells = 0;
  bool correct() const { return status == BranchStatus::Correct; }
};

/// Judges one predicted grasp against the true grasps of its branch (any one of them may be
/// matched, e.g. the equivalent angles of a symmetric part; at least one, else UsageError).
/// `others` are the other branches' true grasps: a prediction nearer to one of them than to
/// every grasp of its own is Confused. Errors reported are those of the best-matching truth.
/// `cell_px` is the size of a grid cell in pixels (> 0, else UsageError).
BranchJudgement judgeBranch(const std::optional<PlanarGrasp>& prediction,
                            const std::vector<PlanarGrasp>& truths,
                            const std::vector<PlanarGrasp>& others, double cell_px,
                            const GraspTolerance& tolerance = {});

/// The judgement of a whole task example (all branches).
struct ExampleJudgement {
  std::vector<BranchJudgement> branches;
  bool success() const;
};

/// Judges predictions[b] against truths[b] for every branch; sizes must agree (UsageError).
ExampleJudgement judgeExample(const std::vector<std::optional<PlanarGrasp>>& predictions,
                              const std::vector<std::vector<PlanarGrasp>>& truths, double cell_px,
                              const GraspTolerance& tolerance = {});

}  // namespace fewgrasp::evaluation
