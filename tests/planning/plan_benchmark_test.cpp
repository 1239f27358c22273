// The planning benchmark as a library: same seed, same runs; skipped scenes are not failures;
// percentiles interpolate.
#include <cmath>

#include <gtest/gtest.h>

#include "fewgrasp/planning/plan_benchmark.h"

using namespace fewgrasp;
using namespace fewgrasp::planning;

namespace {

std::shared_ptr<const robot::RobotConfig> cell() {
  static const auto c = std::make_shared<const robot::RobotConfig>(
      robot::RobotConfig::load(robot::RobotConfig::defaultUr5File()));
  return c;
}

const PickPlacePlanner& planner() {
  static const PickPlacePlanner p(cell(), PlannerSettings{});
  return p;
}

PlanBenchmarkRequest smallRequest(int runs) {
  PlanBenchmarkRequest r;
  r.runs = runs;
  r.seed = 7;
  r.robot_file = robot::RobotConfig::defaultUr5File().string();
  return r;
}

}  // namespace

TEST(Percentile, InterpolatesBetweenSortedValues) {
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2}, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}

TEST(PlanBenchmark, SameSeedGivesTheSameRuns) {
  const PlanBenchmarkResult a = runPlanBenchmark(planner(), smallRequest(2));
  const PlanBenchmarkResult b = runPlanBenchmark(planner(), smallRequest(2));
  ASSERT_EQ(a.runs.size(), 2u);
  ASSERT_EQ(b.runs.size(), 2u);
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].approach_status, b.runs[i].approach_status);
    EXPECT_EQ(a.runs[i].full_status, b.runs[i].full_status);
    EXPECT_DOUBLE_EQ(a.runs[i].approach_joint_path_length, b.runs[i].approach_joint_path_length);
  }
  EXPECT_GE(a.approachSolved(false), 1) << a.table;
  EXPECT_EQ(a.rejected(), 0) << a.table;
  EXPECT_TRUE(a.example.has_value());
  EXPECT_NE(a.table.find("approach success, IK-feasible"), std::string::npos);
}

TEST(PlanBenchmark, SceneWithoutAQueryIsSkippedNotFailed) {
  PlanBenchmarkRequest r = smallRequest(3);
  const QuerySource boxes = boxSceneQueries(*cell());
  r.queries = [&boxes](int i, std::uint64_t seed) -> std::optional<BenchmarkQuery> {
    if (i != 1) return std::nullopt;
    return boxes(i, seed);
  };
  const PlanBenchmarkResult result = runPlanBenchmark(planner(), r);
  EXPECT_EQ(result.skipped, 2);
  EXPECT_EQ(result.runs.size(), 1u);
  EXPECT_NE(result.table.find("scenes skipped"), std::string::npos);
}
