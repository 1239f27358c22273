#pragma once
/// @file Planning-quality benchmark: many pick queries planned and densely re-checked, with
/// success rates, time percentiles, a Markdown table and OMPL's benchmark log.
///
/// The log follows the grammar that OMPL's `ompl_benchmark_statistics.py` (1.5.2 and later)
/// parses into the SQLite database Planner Arena reads: every experiment property and every
/// run property is `name TYPE` (an SQLite column type), values never contain "; ".
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/planning/pick_place_planner.h"

namespace fewgrasp::planning {

/// One benchmark query: a depth view of the scene and a grasp in it.
struct BenchmarkQuery {
  RgbdImage image;
  InstanceGrasp grasp;
  std::size_t objects = 0;  ///< objects in the scene, for reports
  /// What the grasp lifts; the full pick and place carries it (see PickPlaceRequest).
  std::optional<HeldObject> held_object;
};

/// Query `index` of a benchmark, whose scene is seeded by `scene_seed`; nullopt: this scene
/// has no query (counted as skipped, not as a failure).
using QuerySource = std::function<std::optional<BenchmarkQuery>(int index, std::uint64_t scene_seed)>;

/// Top-down grasps across one random box of a generated cluttered box scene (box_scene.h).
QuerySource boxSceneQueries(const robot::RobotConfig& config);

/// What to run.
struct PlanBenchmarkRequest {
  int runs = 0;                ///< queries to draw
  std::uint64_t seed = 1;      ///< seeds every scene: same seed, same benchmark
  QuerySource queries;         ///< empty: boxSceneQueries of the planner's robot
  std::string query_description = "top-down grasps across random boxes in generated cluttered scenes";
  std::string robot_file;      ///< recorded in the log as the experiment property `robot TEXT`
  /// Called after each query with (queries done, a short note); may be empty.
  std::function<void(int, const std::string&)> progress;
};

/// Measurements of one query (the approach is home -> pre-grasp -> descend; full is the
/// whole pick and place).
struct PlanBenchmarkRun {
  bool ik_feasible = false;  ///< some collision-free IK solution for grasp and pre-grasp exists
  PlanningStatus approach_status = PlanningStatus::InvalidRequest;
  PlanningStatus full_status = PlanningStatus::InvalidRequest;
  std::string full_failed_leg;
  double approach_seconds = 0, full_seconds = 0;
  double approach_tcp_path_length = 0, approach_joint_path_length = 0;
  bool validator_rejected = false;  ///< the dense validator refused the full plan
  std::size_t collision_checks = 0;
  int replans = 0;
};

/// The first query whose full plan succeeded, to draw it.
struct BenchmarkExample {
  BenchmarkQuery query;
  std::uint64_t seed = 0;
  PickPlacePlan plan;
};

/// Every run plus the summary figures, the table and OMPL's log text.
struct PlanBenchmarkResult {
  std::vector<PlanBenchmarkRun> runs;  ///< queries that were drawn (skipped ones are not here)
  int skipped = 0;
  std::optional<BenchmarkExample> example;
  std::string ompl_log;   ///< OMPL benchmark log (ompl_benchmark_statistics.py input)
  std::string table;      ///< Markdown table of the figures with their targets
  double total_seconds = 0;

  int feasible() const;
  int approachSolved(bool feasible_only) const;
  int fullSolved(bool feasible_only) const;
  int rejected() const;
  /// Planning times (ms) of solved approaches / solved full plans.
  std::vector<double> approachMs() const;
  std::vector<double> fullMs() const;
};

/// Runs the benchmark: for each query, IK feasibility, the approach and the full plan (same
/// seed), and the dense validator on every full plan. Deterministic for a seed.
PlanBenchmarkResult runPlanBenchmark(const PickPlacePlanner& planner, const PlanBenchmarkRequest& request);

/// Whether some IK solution of grasp and pre-grasp (either of the two equivalent yaws) is
/// within limits and collision free in `world`: the queries a planner can be asked to solve.
bool ikFeasible(const PickPlacePlanner& planner, const collision::CollisionWorld& world, const InstanceGrasp& grasp);

/// Linear-interpolated percentile p in [0, 1] of v; NaN when v is empty.
double percentile(std::vector<double> v, double p);

}  // namespace fewgrasp::planning
