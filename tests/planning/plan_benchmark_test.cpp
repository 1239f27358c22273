// The planning benchmark as a library: same seed, same runs; skipped scenes are not failures;
// percentiles interpolate; its log is OMPL's format, checked by grammar and by OMPL's script.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "fewgrasp/planning/plan_benchmark.h"
#include "ompl_log_grammar.h"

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

// --- OMPL's benchmark log, read as ompl_benchmark_statistics.py reads it ---

TEST(OmplLogGrammar, RejectsAnExperimentPropertyWithoutAType) {
  const std::string log =
      "OMPL version 1.5.2\nExperiment e\n1 experiment properties\nrobot = ur5.yaml\nRunning on h\n"
      "Starting at 2026-12-18 10:00:00\n<<<|\nsetup\n|>>>\n<<<|\n|>>>\n1 is the random seed\n1 seconds per run\n"
      "0 MB per run\n1 runs per planner\n0.1 seconds spent to collect the data\n0 planners\n";
  const test::OmplLogSummary s = test::parseOmplBenchmarkLog(log);
  EXPECT_NE(s.problem.find("without a type"), std::string::npos) << s.problem;
  std::string typed = log;
  typed.replace(typed.find("robot = "), 8, "robot TEXT = ");
  EXPECT_EQ(test::parseOmplBenchmarkLog(typed).problem, "");
}

TEST(OmplLogGrammar, RejectsARunLineWithTooFewValues) {
  const std::string log =
      "Experiment e\nRunning on h\nStarting at now\n<<<|\nsetup\n|>>>\n1 is the random seed\n1 seconds per run\n"
      "0 MB per run\n0.1 seconds spent to collect the data\n1 planners\ngeometric_X\n0 common properties\n"
      "2 properties for each run\ntime REAL\nsolved BOOLEAN\n1 runs\n0.5; \n.\n";
  EXPECT_NE(test::parseOmplBenchmarkLog(log).problem.find("1 values for 2 properties"), std::string::npos);
}

TEST(PlanBenchmark, LogFollowsTheGrammarOfOmplsStatisticsScript) {
  const PlanBenchmarkResult result = runPlanBenchmark(planner(), smallRequest(2));
  const test::OmplLogSummary s = test::parseOmplBenchmarkLog(result.ompl_log);
  ASSERT_EQ(s.problem, "") << result.ompl_log;
  EXPECT_EQ(s.planners, 1u);
  EXPECT_EQ(s.runs, 2u);
  EXPECT_EQ(s.version, "OMPL 1.5.2");
  EXPECT_NE(std::find(s.experiment_columns.begin(), s.experiment_columns.end(), "robot"), s.experiment_columns.end());
  EXPECT_NE(std::find(s.run_columns.begin(), s.run_columns.end(), "full_pick_place_time"), s.run_columns.end());
}

// Runs OMPL's own script when CMake found it (FEWGRASP_OMPL_STATISTICS_SCRIPT, see
// tests/planning/CMakeLists.txt) and python3 is on PATH: the log must become a database
// with one row per run.
TEST(PlanBenchmark, OmplStatisticsScriptTurnsTheLogIntoADatabase) {
  const char* script = std::getenv("FEWGRASP_OMPL_STATISTICS_SCRIPT");
  if (!script || !*script || !std::filesystem::exists(script)) GTEST_SKIP() << "ompl_benchmark_statistics.py not found";
  if (std::system("python3 -c 'import sqlite3' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3 with sqlite3";
  const PlanBenchmarkResult result = runPlanBenchmark(planner(), smallRequest(2));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fewgrasp_ompl_log_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "planning_benchmark.log") << result.ompl_log; }
  const std::string db = (dir / "benchmark.db").string();
  const std::string run = "cd '" + dir.string() + "' && timeout 60 python3 '" + script + "' -d '" + db +
                          "' planning_benchmark.log > script.out 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << std::ifstream(dir / "script.out").rdbuf();
  const std::string count = "timeout 30 python3 -c \"import sqlite3; c = sqlite3.connect('" + db +
                            "'); print(c.execute('SELECT COUNT(*), SUM(full_pick_place_solved) FROM runs').fetchone()[0],"
                            " c.execute('SELECT robot FROM experiments').fetchone()[0])\" > '" + (dir / "count.out").string() + "'";
  ASSERT_EQ(std::system(count.c_str()), 0);
  std::string rows, robot_file;
  std::ifstream(dir / "count.out") >> rows >> robot_file;
  EXPECT_EQ(rows, "2");
  EXPECT_EQ(robot_file, robot::RobotConfig::defaultUr5File().string());
  std::filesystem::remove_all(dir);
}
