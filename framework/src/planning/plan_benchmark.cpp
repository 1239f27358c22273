// The planning benchmark: queries in, runs, figures, a table and OMPL's benchmark log out.
#include "fewgrasp/planning/plan_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <spdlog/spdlog.h>

#include "fewgrasp/core/random.h"
#include "fewgrasp/planning/box_scene.h"
#include "fewgrasp/planning/dense_validator.h"
#include "fewgrasp/planning/ompl_planners.h"

namespace fewgrasp::planning {
namespace {

/// OMPL's benchmark log, written by OMPL's own Benchmark::saveResultsToStream so that
/// ompl_benchmark_statistics.py and Planner Arena read it; the experiment data is filled here
/// because each run is a whole pick approach, not one SimpleSetup::solve.
class PlanningBenchmarkLog : public ompl::tools::Benchmark {
 public:
  PlanningBenchmarkLog(ompl::geometric::SimpleSetup& setup, const std::string& name) : Benchmark(setup, name) {}
  CompleteExperiment& experiment() { return exp_; }
};

int mapStatus(PlanningStatus s) {
  using ompl::base::PlannerStatus;
  switch (s) {
    case PlanningStatus::Success: return PlannerStatus::EXACT_SOLUTION;
    case PlanningStatus::Timeout: return PlannerStatus::TIMEOUT;
    case PlanningStatus::StartInCollision: return PlannerStatus::INVALID_START;
    case PlanningStatus::NoIk:
    case PlanningStatus::GoalInCollision: return PlannerStatus::INVALID_GOAL;
    default: return PlannerStatus::ABORT;
  }
}

/// The statistics script reads a multi-line block up to a line that starts with "|>>>" and
/// loops for ever if that line is missing: end the text with a newline, and never let one of
/// its lines start the terminator.
std::string multilineBlock(std::string text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|>>>", 0) == 0) line = " " + line;
    out += line + "\n";
  }
  return out;
}

/// Run values are separated by "; " in the log; a value holding it would shift every column.
std::string logValue(std::string v) {
  std::replace(v.begin(), v.end(), ';', ',');
  std::replace(v.begin(), v.end(), '\n', ' ');
  return v;
}

std::string omplLog(const PickPlacePlanner& planner, const PlanBenchmarkRequest& request,
                    const PlanBenchmarkResult& result, ompl::time::point start) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(6);
  space->setBounds(-2 * M_PI, 2 * M_PI);
  ompl::geometric::SimpleSetup dummy(space);
  PlanningBenchmarkLog log(dummy, "fewgrasp_ur5_pick_approach");
  auto& exp = log.experiment();
  exp.startTime = start;
  exp.maxTime = planner.settings().timeout;
  exp.maxMem = 0;
  exp.runCount = unsigned(request.runs);
  exp.seed = std::uint_fast32_t(request.seed);
  exp.host = logValue(ompl::machine::getHostname());
  exp.cpuInfo = multilineBlock(ompl::machine::getCPUInfo());
  exp.totalDuration = result.total_seconds;
  exp.setupInfo = multilineBlock(planner.describe() + "\nqueries: " + request.query_description +
                                 "\ntime = home -> pre-grasp -> descend; full = the whole pick and place\n");
  // `name TYPE = value`: the script adds a column `name` of SQLite type TYPE.
  exp.parameters["robot TEXT"] = logValue(request.robot_file.empty() ? "unnamed" : request.robot_file);
  exp.parameters["skipped_scenes INTEGER"] = std::to_string(result.skipped);

  ompl::tools::Benchmark::PlannerExperiment pe;
  pe.name = "geometric_" + planner.settings().planner;
  {
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    allocateGeometricPlanner(planner.settings().planner, si)->params().getParams(pe.common);
    pe.common["longest_valid_segment_fraction"] = std::to_string(planner.settings().validity_resolution);
  }
  for (const PlanBenchmarkRun& r : result.runs) {
    ompl::tools::Benchmark::RunProperties run;
    const bool approach_ok = r.approach_status == PlanningStatus::Success;
    run["time REAL"] = std::to_string(r.approach_seconds);
    run["solved BOOLEAN"] = approach_ok ? "1" : "0";
    run["status ENUM"] = std::to_string(mapStatus(r.approach_status));
    run["full_pick_place_time REAL"] = std::to_string(r.full_seconds);
    run["full_pick_place_solved BOOLEAN"] = r.full_status == PlanningStatus::Success ? "1" : "0";
    run["ik_feasible BOOLEAN"] = r.ik_feasible ? "1" : "0";
    run["validator_rejected BOOLEAN"] = r.validator_rejected ? "1" : "0";
    run["approach_tcp_path_length REAL"] = std::to_string(r.approach_tcp_path_length);
    run["approach_joint_path_length REAL"] = std::to_string(r.approach_joint_path_length);
    run["collision_checks INTEGER"] = std::to_string(r.collision_checks);
    run["replans INTEGER"] = std::to_string(r.replans);
    run["fewgrasp_status INTEGER"] = std::to_string(int(r.approach_status));
    pe.runs.push_back(run);
  }
  exp.planners.push_back(pe);
  std::ostringstream text;
  log.saveResultsToStream(text);
  // Debian's OMPL 1.5.2 is built with an empty OMPL_VERSION, so its first line would read
  // "OMPL version " and the script would record the version as "version".
  std::string out = text.str();
  const std::string unversioned = "OMPL version \n";
  if (out.rfind(unversioned, 0) == 0)
    out.replace(0, unversioned.size(), "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                                           std::to_string(OMPL_MINOR_VERSION) + "." +
                                           std::to_string(OMPL_PATCH_VERSION) + "\n");
  return out;
}

std::string table(const PickPlacePlanner& planner, const PlanBenchmarkRequest& request, const PlanBenchmarkResult& r) {
  auto pct = [](double a, double b) { return b > 0 ? 100.0 * a / b : std::nan(""); };
  std::vector<double> lengths;
  std::size_t checks = 0;
  int replans = 0;
  std::map<std::string, int> failures;
  for (const PlanBenchmarkRun& run : r.runs) {
    if (run.approach_status == PlanningStatus::Success) lengths.push_back(run.approach_tcp_path_length);
    else ++failures["approach: " + toString(run.approach_status)];
    if (run.full_status != PlanningStatus::Success)
      ++failures["full: " + toString(run.full_status) + (run.full_failed_leg.empty() ? "" : " (" + run.full_failed_leg + ")")];
    checks += run.collision_checks;
    replans += run.replans;
  }
  const int feasible = r.feasible();
  std::ostringstream t;
  t << std::fixed << std::setprecision(1);
  t << "| metric | value | target |\n|---|---|---|\n";
  t << "| queries (" << request.query_description << ", " << planner.settings().planner << ") | " << r.runs.size()
    << " | |\n";
  if (r.skipped) t << "| scenes skipped (no query in the scene) | " << r.skipped << " | |\n";
  t << "| IK-feasible queries | " << feasible << " | |\n";
  t << "| approach success, IK-feasible | " << r.approachSolved(true) << "/" << feasible << " = "
    << pct(r.approachSolved(true), feasible) << " % | >= 99 % |\n";
  t << "| approach planning time median | " << percentile(r.approachMs(), 0.5) << " ms | <= 20 ms |\n";
  t << "| approach planning time p95 | " << percentile(r.approachMs(), 0.95) << " ms | <= 250 ms |\n";
  t << "| approach TCP path length median | " << std::setprecision(3) << percentile(lengths, 0.5) << " m | |\n"
    << std::setprecision(1);
  t << "| full pick and place success, IK-feasible | " << r.fullSolved(true) << "/" << feasible << " = "
    << pct(r.fullSolved(true), feasible) << " % | |\n";
  t << "| full pick and place time median / p95 | " << percentile(r.fullMs(), 0.5) << " / "
    << percentile(r.fullMs(), 0.95) << " ms | |\n";
  t << "| plans rejected by the dense validator | " << r.rejected() << "/" << r.fullSolved(false) << " | 0 |\n";
  t << "| joint legs re-planned after the planner's own dense check | " << replans << " | |\n";
  t << "| OMPL state validity checks (approach legs, all queries) | " << checks << " | |\n";
  for (const auto& [why, count] : failures) t << "| failure: " << why << " | " << count << " | |\n";
  return t.str();
}

}  // namespace

QuerySource boxSceneQueries(const robot::RobotConfig& config) {
  return [&config](int, std::uint64_t scene_seed) -> std::optional<BenchmarkQuery> {
    Rng rng(scene_seed);
    const std::vector<collision::BoxObstacle> boxes = generateBoxScene(rng, config);
    if (boxes.empty()) return std::nullopt;
    Rng pick(scene_seed ^ 0x9E3779B97F4A7C15ULL);
    BenchmarkQuery q;
    q.image = renderBoxes(boxes, config.camera);
    q.objects = boxes.size();
    const collision::BoxObstacle& box = boxes[std::size_t(pick.integer(0, std::int64_t(boxes.size()) - 1))];
    q.grasp = graspAcross(box);
    q.held_object = heldBox(box, q.grasp);
    return q;
  };
}

bool ikFeasible(const PickPlacePlanner& planner, const collision::CollisionWorld& world, const InstanceGrasp& g) {
  collision::CollisionData data(world.model());
  const double open = std::min(world.model().maxOpening(), g.width_m + planner.settings().opening_margin);
  for (double yaw : {g.yaw_rad, g.yaw_rad + M_PI}) {
    bool grasp_ok = false, pre_ok = false;
    for (const auto& q : planner.kinematics().solve(planner.flangeFor(PickPlacePlanner::topDownTcp(g.position, yaw)),
                                                    planner.config().home))
      grasp_ok = grasp_ok || !world.inCollision(data, q, open);
    const Eigen::Vector3d pre = g.position + Eigen::Vector3d(0, 0, planner.settings().approach_height);
    for (const auto& q : planner.kinematics().solve(planner.flangeFor(PickPlacePlanner::topDownTcp(pre, yaw)),
                                                    planner.config().home))
      pre_ok = pre_ok || !world.inCollision(data, q, open);
    if (grasp_ok && pre_ok) return true;
  }
  return false;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double idx = p * double(v.size() - 1);
  const std::size_t lo = std::size_t(std::floor(idx)), hi = std::size_t(std::ceil(idx));
  return v[lo] + (v[hi] - v[lo]) * (idx - double(lo));
}

int PlanBenchmarkResult::feasible() const {
  return int(std::count_if(runs.begin(), runs.end(), [](const PlanBenchmarkRun& r) { return r.ik_feasible; }));
}
int PlanBenchmarkResult::approachSolved(bool feasible_only) const {
  return int(std::count_if(runs.begin(), runs.end(), [&](const PlanBenchmarkRun& r) {
    return r.approach_status == PlanningStatus::Success && (!feasible_only || r.ik_feasible);
  }));
}
int PlanBenchmarkResult::fullSolved(bool feasible_only) const {
  return int(std::count_if(runs.begin(), runs.end(), [&](const PlanBenchmarkRun& r) {
    return r.full_status == PlanningStatus::Success && (!feasible_only || r.ik_feasible);
  }));
}
int PlanBenchmarkResult::rejected() const {
  return int(std::count_if(runs.begin(), runs.end(), [](const PlanBenchmarkRun& r) { return r.validator_rejected; }));
}
std::vector<double> PlanBenchmarkResult::approachMs() const {
  std::vector<double> ms;
  for (const auto& r : runs)
    if (r.approach_status == PlanningStatus::Success) ms.push_back(r.approach_seconds * 1000);
  return ms;
}
std::vector<double> PlanBenchmarkResult::fullMs() const {
  std::vector<double> ms;
  for (const auto& r : runs)
    if (r.full_status == PlanningStatus::Success) ms.push_back(r.full_seconds * 1000);
  return ms;
}

PlanBenchmarkResult runPlanBenchmark(const PickPlacePlanner& planner, const PlanBenchmarkRequest& request) {
  const QuerySource queries = request.queries ? request.queries : boxSceneQueries(planner.config());
  const DenseValidator validator(planner.fixedWorld());
  PlanBenchmarkResult result;
  const ompl::time::point start = ompl::time::now();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < request.runs; ++i) {
    const std::uint64_t scene_seed = Rng(request.seed).fork(std::uint64_t(i)).next();
    std::optional<BenchmarkQuery> query = queries(i, scene_seed);
    if (!query) {
      ++result.skipped;
      if (request.progress) request.progress(i + 1, "no query in this scene");
      continue;
    }
    PickPlaceRequest req;
    req.scene = &query->image;
    req.seed = scene_seed;
    req.grasp = query->grasp;
    req.held_object = query->held_object;
    PlanBenchmarkRun run;
    run.ik_feasible = ikFeasible(planner, planner.sceneWorld(&query->image), req.grasp);

    PlanStats stats;
    req.approach_only = true;
    const PickPlacePlan approach = planner.plan(req, &stats);
    req.approach_only = false;
    PickPlacePlan full = planner.plan(req);
    run.approach_status = approach.status;
    run.approach_seconds = approach.planning_seconds;
    run.approach_tcp_path_length = approach.tcp_path_length;
    run.approach_joint_path_length = approach.joint_path_length;
    run.collision_checks = stats.collision_checks;
    run.replans = stats.replans;
    run.full_status = full.status;
    run.full_failed_leg = full.failed_leg;
    run.full_seconds = full.planning_seconds;
    if (full.ok()) {
      const ValidationResult v = validatePlan(planner, req, full, validator);
      if (!v.valid) {
        run.validator_rejected = true;
        spdlog::warn("query {}: dense validator rejected the plan: {}", i, v.reason);
      }
      if (!result.example) result.example = BenchmarkExample{*query, scene_seed, std::move(full)};
    }
    result.runs.push_back(run);
    if (request.progress)
      request.progress(i + 1, "approach ok " + std::to_string(result.approachSolved(false)) + "/" +
                                  std::to_string(result.runs.size()));
  }
  result.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.ompl_log = omplLog(planner, request, result, start);
  result.table = table(planner, request, result);
  return result;
}

}  // namespace fewgrasp::planning
