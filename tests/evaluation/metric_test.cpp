// The paper's success metric: 2 cells of position and width, 24 degrees, both branches, no confusion.
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/metric.h"

using namespace fewgrasp;
using namespace fewgrasp::evaluation;

namespace {
PlanarGrasp grasp(double x, double y, double angle, double width) {
  PlanarGrasp g;
  g.x = x; g.y = y; g.angle_deg = angle; g.width_px = width;
  return g;
}
constexpr double kCell = 16.0;
}  // namespace

TEST(Metric, PositionWithinTwoCellsPassesBeyondFails) {
  const auto truth = grasp(100, 100, 30, 64);
  EXPECT_TRUE(judgeBranch(grasp(132, 100, 30, 64), {truth}, {}, kCell).correct());  // exactly 2 cells
  const auto far = judgeBranch(grasp(133, 100, 30, 64), {truth}, {}, kCell);
  EXPECT_EQ(far.status, BranchStatus::PositionError);
  EXPECT_NEAR(far.position_error_cells, 33.0 / 16.0, 1e-12);
  // Euclidean: 1.5 cells along each axis is 2.12 cells.
  EXPECT_FALSE(judgeBranch(grasp(124, 124, 30, 64), {truth}, {}, kCell).correct());
}

TEST(Metric, RotationToleranceIs24DegreesWithHalfTurnSymmetry) {
  const auto truth = grasp(100, 100, 170, 64);
  EXPECT_TRUE(judgeBranch(grasp(100, 100, 14, 64), {truth}, {}, kCell).correct());   // 24 degrees across 180
  const auto j = judgeBranch(grasp(100, 100, 15, 64), {truth}, {}, kCell);
  EXPECT_EQ(j.status, BranchStatus::AngleError);
  EXPECT_NEAR(j.angle_error_deg, 25, 1e-9);
}

TEST(Metric, WidthWithinTwoCells) {
  const auto truth = grasp(100, 100, 0, 40);
  EXPECT_TRUE(judgeBranch(grasp(100, 100, 0, 72), {truth}, {}, kCell).correct());
  EXPECT_EQ(judgeBranch(grasp(100, 100, 0, 73), {truth}, {}, kCell).status, BranchStatus::WidthError);
}

TEST(Metric, AnyOfSeveralEquivalentTruthsCounts) {
  const std::vector<PlanarGrasp> truths = {grasp(100, 100, 0, 64), grasp(100, 100, 90, 64)};
  EXPECT_TRUE(judgeBranch(grasp(100, 100, 95, 64), truths, {}, kCell).correct());
}

TEST(Metric, PredictionNearerToTheOtherTargetIsConfused) {
  const auto own = grasp(100, 100, 0, 64), other = grasp(120, 100, 0, 64);
  // Within 2 cells of its own truth, but nearer to the other target.
  EXPECT_EQ(judgeBranch(grasp(115, 100, 0, 64), {own}, {other}, kCell).status, BranchStatus::Confused);
  EXPECT_TRUE(judgeBranch(grasp(105, 100, 0, 64), {own}, {other}, kCell).correct());
}

TEST(Metric, ExampleSucceedsOnlyWhenBothBranchesAreRight) {
  const std::vector<std::vector<PlanarGrasp>> truths = {{grasp(100, 100, 0, 64)}, {grasp(300, 300, 60, 32)}};
  EXPECT_TRUE(judgeExample({grasp(100, 100, 0, 64), grasp(300, 300, 60, 32)}, truths, kCell).success());
  EXPECT_FALSE(judgeExample({grasp(100, 100, 0, 64), std::nullopt}, truths, kCell).success());
  // Swapped predictions: each is at the other target, confused.
  const auto swapped = judgeExample({grasp(300, 300, 60, 32), grasp(100, 100, 0, 64)}, truths, kCell);
  EXPECT_FALSE(swapped.success());
  EXPECT_EQ(swapped.branches[0].status, BranchStatus::Confused);
  EXPECT_THROW(judgeExample({std::nullopt}, truths, kCell), UsageError);
}

TEST(Metric, MisuseIsAUsageError) {
  EXPECT_THROW(judgeBranch(grasp(0, 0, 0, 0), {}, {}, kCell), UsageError);
  EXPECT_THROW(judgeBranch(grasp(0, 0, 0, 0), {grasp(0, 0, 0, 0)}, {}, 0.0), UsageError);
  GraspTolerance t;
  t.angle_deg = -1;
  EXPECT_THROW(t.validate(), InputError);
}
