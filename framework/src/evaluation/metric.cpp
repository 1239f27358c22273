#include "fewgrasp/evaluation/metric.h"

#include <cmath>
#include <limits>

#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {
namespace {
double distancePx(const PlanarGrasp& a, const PlanarGrasp& b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

void GraspTolerance::validate() const {
  auto check = [](const char* name, double v) {
    if (!(v >= 0)) throw InputError(std::string(name) + " = " + std::to_string(v) + ": expected a number >= 0");
  };
  check("position_cells", position_cells);
  check("width_cells", width_cells);
  check("angle_deg", angle_deg);
}

std::string toString(BranchStatus status) {
  switch (status) {
    case BranchStatus::Correct: return "correct";
    case BranchStatus::NoPrediction: return "no prediction";
    case BranchStatus::PositionError: return "position error";
    case BranchStatus::AngleError: return "angle error";
    case BranchStatus::WidthError: return "width error";
    case BranchStatus::Confused: return "confused";
  }
  return "unknown";
}

BranchJudgement judgeBranch(const std::optional<PlanarGrasp>& prediction, const std::vector<PlanarGrasp>& truths,
                            const std::vector<PlanarGrasp>& others, double cell_px, const GraspTolerance& tolerance) {
  if (!(cell_px > 0)) throw UsageError("judgeBranch: cell size " + std::to_string(cell_px) + " px, expected > 0");
  if (truths.empty()) throw UsageError("judgeBranch: no true grasp for the branch");
  BranchJudgement j;
  if (!prediction) return j;
  const PlanarGrasp& p = *prediction;
  // The truth that the prediction satisfies best: first any that passes all three tests,
  // otherwise the nearest one, whose errors explain the failure.
  const PlanarGrasp* best = nullptr;
  double nearest_own = std::numeric_limits<double>::infinity();
  for (const PlanarGrasp& t : truths) {
    const double d = distancePx(p, t);
    nearest_own = std::min(nearest_own, d);
    const bool ok = d <= tolerance.position_cells * cell_px &&
                    graspAngleDistanceDeg(p.angle_deg, t.angle_deg) <= tolerance.angle_deg &&
                    std::abs(p.width_px - t.width_px) <= tolerance.width_cells * cell_px;
    if (ok && (!best || d < distancePx(p, *best))) best = &t;
  }
  bool passed = best != nullptr;
  if (!best)
    for (const PlanarGrasp& t : truths)
      if (!best || distancePx(p, t) < distancePx(p, *best)) best = &t;
  j.position_error_cells = distancePx(p, *best) / cell_px;
  j.angle_error_deg = graspAngleDistanceDeg(p.angle_deg, best->angle_deg);
  j.width_error_cells = std::abs(p.width_px - best->width_px) / cell_px;
  for (const PlanarGrasp& o : others)
    if (distancePx(p, o) < nearest_own) {
      j.status = BranchStatus::Confused;
      return j;
    }
  if (passed) j.status = BranchStatus::Correct;
  else if (j.position_error_cells > tolerance.position_cells) j.status = BranchStatus::PositionError;
  else if (j.angle_error_deg > tolerance.angle_deg) j.status = BranchStatus::AngleError;
  else j.status = BranchStatus::WidthError;
  return j;
}

bool ExampleJudgement::success() const {
  if (branches.empty()) return false;
  for (const auto& b : branches)
    if (!b.correct()) return false;
  return true;
}

ExampleJudgement judgeExample(const std::vector<std::optional<PlanarGrasp>>& predictions,
                              const std::vector<std::vector<PlanarGrasp>>& truths, double cell_px,
                              const GraspTolerance& tolerance) {
  if (predictions.size() != truths.size())
    throw UsageError("judgeExample: " + std::to_string(predictions.size()) + " predictions for " +
                     std::to_string(truths.size()) + " branches");
  ExampleJudgement e;
  for (std::size_t b = 0; b < truths.size(); ++b) {
    std::vector<PlanarGrasp> others;
    for (std::size_t o = 0; o < truths.size(); ++o)
      if (o != b) others.insert(others.end(), truths[o].begin(), truths[o].end());
    e.branches.push_back(judgeBranch(predictions[b], truths[b], others, cell_px, tolerance));
  }
  return e;
}

}  // namespace fewgrasp::evaluation
