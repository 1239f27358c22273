// `fewgrasp plan`: plan one UR5 pick and place and draw it, or benchmark planning over many
// generated cluttered scenes (table, OMPL benchmark log, picture).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/planning/box_scene.h"
#include "fewgrasp/planning/dense_validator.h"
#include "fewgrasp/planning/ompl_planners.h"
#include "fewgrasp/planning/pick_place_planner.h"
#include "fewgrasp/planning/plan_benchmark.h"
#include "fewgrasp/planning/plan_picture.h"
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/held_footprint.h"
#include "fewgrasp/world/renderer.h"
#include "fewgrasp/world/task_plan.h"

namespace fewgrasp::cli {
namespace {

using planning::PickPlacePlan;
using planning::PickPlacePlanner;
using planning::PickPlaceRequest;
using planning::PlanningStatus;

struct PlanOptions {
  std::string robot = robot::RobotConfig::defaultUr5File().string();
  std::string planner = "RRTConnect";
  double timeout = 1.0;
  double resolution = 0.01;
  bool no_simplify = false;
  double approach_height = 0.10;
  double padding = 0.0;
  std::uint64_t seed = 1;
  std::vector<double> grasp;  // x y z yaw_deg width
  bool empty_scene = false;
  int benchmark = 0;
  bool world = false;         // scenes from the synthetic world instead of boxes
  std::string world_config;   // world YAML; default: the paper's world
  bool arm_only = false;      // benchmark: carry no held object (only arm and gripper checked)
  std::string out = "plan_out";
};

/// Queries from the synthetic world: the first example of task i % tasks (targets and
/// distractors at the task's clutter level), grasping o1 at its demonstrated grasp, turned
/// into a TCP command the way executors do (tips below the surface seen in depth).
class WorldQueries {
 public:
  WorldQueries(const std::string& config_file, const CameraModel& camera)
      : plan_(world::WorldPlan::make(config_file.empty() ? world::WorldConfig::paperDefaults()
                                                         : world::WorldConfig::load(config_file))),
        renderer_(camera) {
    if (plan_.tasks.empty()) throw InputError("world has no tasks to draw scenes from");
  }
  std::optional<planning::BenchmarkQuery> query(int i) const {
    const world::TaskPlan& task = plan_.tasks[std::size_t(i) % plan_.tasks.size()];
    const world::RenderedTask rendered = world::renderTask(plan_, task, renderer_, 1);
    if (rendered.examples.empty()) return std::nullopt;
    const world::RenderedExample& ex = rendered.examples.front();
    for (const auto& obj : ex.objects) {
      if (obj.branch != 0 || obj.target_grasps.empty()) continue;
      const PlanarGrasp& g = obj.target_grasps.front().grasp;
      DecodedGrasp d;
      d.pixel = g;
      const RgbdImage& view = ex.render.image;
      const double z = view.depthAt(g.x, g.y);
      if (!(z > 0)) return std::nullopt;
      d.robot.position = view.camera.pixelToRobot(g.x, g.y, z);
      d.robot.yaw_rad = view.camera.imageAngleToRobotYaw(g.angle_deg, g.x, g.y, z);
      d.robot.width_m = view.camera.pixelsToMetres(g.width_px, z);
      const auto command = execution::graspCommand(d, view, execution::GripperModel{}, execution::CommandOptions{});
      if (!command) return std::nullopt;
      planning::BenchmarkQuery q;
      q.image = view;
      q.grasp = *command;
      q.held_object = execution::heldObject(view, g, *command);  // what an executor would carry
      q.objects = ex.scene.objects.size();
      return q;
    }
    return std::nullopt;
  }
  std::size_t tasks() const { return plan_.tasks.size(); }

 private:
  world::WorldPlan plan_;
  world::Renderer renderer_;
};

/// A scene of boxes from a seed, and its rendered depth image.
struct Scene {
  std::vector<collision::BoxObstacle> boxes;
  RgbdImage image;
};

Scene makeScene(const robot::RobotConfig& config, std::uint64_t seed, bool empty) {
  Scene s;
  Rng rng(seed);
  if (!empty) s.boxes = planning::generateBoxScene(rng, config);
  s.image = planning::renderBoxes(s.boxes, config.camera);
  return s;
}

planning::PlannerSettings settingsFrom(const PlanOptions& o, const robot::RobotConfig& config) {
  planning::PlannerSettings s;
  s.planner = o.planner;
  s.timeout = o.timeout;
  s.validity_resolution = o.resolution;
  s.simplify = !o.no_simplify;
  s.approach_height = o.approach_height;
  s.padding = o.padding;
  s.heightmap.x_range = config.workspace_x;
  s.heightmap.y_range = config.workspace_y;
  return s;
}

std::string legTable(const PickPlacePlan& plan, const robot::RobotModel& model) {
  std::ostringstream s;
  s << std::left << std::setw(11) << "leg" << std::right << std::setw(8) << "points" << std::setw(12) << "duration s"
    << std::setw(12) << "TCP path m" << std::setw(14) << "joint path rad" << std::setw(11) << "opening m\n";
  for (const auto& leg : plan.legs) {
    double tcp = 0, joint = 0;
    for (std::size_t k = 1; k < leg.points.size(); ++k) {
      tcp += (robot::tcpPose(model, leg.points[k].q).translation() - robot::tcpPose(model, leg.points[k - 1].q).translation()).norm();
      joint += (leg.points[k].q - leg.points[k - 1].q).norm();
    }
    s << std::left << std::setw(11) << leg.name << std::right << std::setw(8) << leg.points.size() << std::setw(12)
      << std::fixed << std::setprecision(3) << leg.duration() << std::setw(12) << tcp << std::setw(14) << joint
      << std::setw(11) << leg.points.back().opening << "\n";
  }
  return s.str();
}

std::string trajectoryCsv(const PickPlacePlan& plan) {
  std::ostringstream s;
  s << "leg,time_s,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,opening_m\n" << std::setprecision(10);
  for (const auto& leg : plan.legs)
    for (const auto& p : leg.points) {
      s << leg.name << "," << p.time;
      for (int j = 0; j < 6; ++j) s << "," << p.q[j];
      for (int j = 0; j < 6; ++j) s << "," << p.qd[j];
      s << "," << p.opening << "\n";
    }
  return s.str();
}

void writePicture(const std::filesystem::path& file, const PickPlacePlanner& planner, const PickPlaceRequest& req,
                  const PickPlacePlan& plan) {
  const cv::Mat img = planning::drawPlan(planner.sceneWorld(req.scene), plan, planner.config().workspace_x,
                                         planner.config().workspace_y);
  writePngAtomically(file, img);
}

void runSingle(const PlanOptions& o) {
  auto config = std::make_shared<const robot::RobotConfig>(robot::RobotConfig::load(o.robot));
  const PickPlacePlanner planner(config, settingsFrom(o, *config));
  const Scene scene = makeScene(*config, o.seed, o.empty_scene);
  PickPlaceRequest req;
  req.scene = &scene.image;
  req.seed = o.seed;
  if (!o.grasp.empty()) {
    if (o.grasp.size() != 5) throw InputError("--grasp: expected 5 numbers x,y,z,yaw_deg,width; got " + std::to_string(o.grasp.size()));
    req.grasp.position = {o.grasp[0], o.grasp[1], o.grasp[2]};
    req.grasp.yaw_rad = o.grasp[3] * M_PI / 180.0;
    req.grasp.width_m = o.grasp[4];
    if (!(req.grasp.width_m > 0))
      throw InputError("--grasp: width " + std::to_string(req.grasp.width_m) +
                       " m; expected > 0 m (the object's width between the fingers)");
  } else if (!scene.boxes.empty()) {
    req.grasp = planning::graspAcross(scene.boxes[0]);
  } else {
    throw InputError("--grasp is required with --empty-scene (no box to grasp)");
  }
  const PickPlacePlan plan = planner.plan(req);
  std::cout << planner.describe() << "\nscene seed " << o.seed << ": " << scene.boxes.size() << " boxes; grasp at "
            << req.grasp.position.transpose() << " yaw " << req.grasp.yaw_rad * 180 / M_PI << " deg width "
            << req.grasp.width_m << " m\n";
  const std::filesystem::path out(o.out);
  writePicture(out / "plan.png", planner, req, plan);
  if (!plan.ok()) {
    std::cout << "plan failed: " << planning::toString(plan.status) << (plan.failed_leg.empty() ? "" : " in " + plan.failed_leg)
              << ": " << plan.reason << "\npicture: " << (out / "plan.png").string() << "\n";
    throw InputError("planning failed (" + planning::toString(plan.status) + ")");
  }
  const planning::DenseValidator validator(planner.fixedWorld());
  const planning::ValidationResult v = planning::validatePlan(planner, req, plan, validator);
  writeTextAtomically(out / "trajectory.csv", trajectoryCsv(plan));
  std::cout << legTable(plan, *config->model) << "planned in " << std::setprecision(1) << std::fixed
            << plan.planning_seconds * 1000 << " ms; dense validator: " << (v.valid ? "valid" : "REJECTED: " + v.reason)
            << " (" << v.states_checked << " states)\npicture:    " << (out / "plan.png").string()
            << "\ntrajectory: " << (out / "trajectory.csv").string() << "\n";
}

void runBenchmark(const PlanOptions& o) {
  auto config = std::make_shared<const robot::RobotConfig>(robot::RobotConfig::load(o.robot));
  const PickPlacePlanner planner(config, settingsFrom(o, *config));
  const std::filesystem::path out(o.out);

  planning::PlanBenchmarkRequest request;
  request.runs = o.benchmark;
  request.seed = o.seed;
  request.robot_file = o.robot;
  std::optional<WorldQueries> world_queries;
  if (o.world) {
    world_queries.emplace(o.world_config, config->camera);
    request.queries = [&world_queries](int i, std::uint64_t) { return world_queries->query(i); };
    request.query_description = "o1's demonstrated grasp in synthetic-world scenes";
  }
  if (o.arm_only) {
    // The same queries with nothing carried: the figures before the held object was checked.
    planning::QuerySource inner = request.queries ? request.queries : planning::boxSceneQueries(*config);
    request.queries = [inner](int i, std::uint64_t seed) {
      std::optional<planning::BenchmarkQuery> q = inner(i, seed);
      if (q) q->held_object.reset();
      return q;
    };
    request.query_description += " (arm and gripper only: no held object)";
  }
  Progress progress("plan benchmark", std::size_t(o.benchmark));
  request.progress = [&progress](int done, const std::string& note) { progress.update(std::size_t(done), note); };
  const planning::PlanBenchmarkResult result = planning::runPlanBenchmark(planner, request);
  progress.finish();

  writeTextAtomically(out / "planning_benchmark.log", result.ompl_log);
  if (result.example) {
    PickPlaceRequest req;
    req.scene = &result.example->query.image;
    req.grasp = result.example->query.grasp;
    req.held_object = result.example->query.held_object;
    req.seed = result.example->seed;
    writePicture(out / "benchmark_example.png", planner, req, result.example->plan);
  }
  std::cout << result.table << "OMPL benchmark log: " << (out / "planning_benchmark.log").string()
            << "\nexample picture:    " << (out / "benchmark_example.png").string() << "\n";
  writeTextAtomically(out / "planning_benchmark.md", result.table);
}

/// Refuses NaN and infinity: CLI11 reads both as doubles, and NaN passes every range check.
const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end != text.c_str() && *end == '\0' && !std::isfinite(v)) return "value " + text + " is not a finite number";
      return "";
    },
    "FINITE");

/// CLI11 reads "-1" into an unsigned seed as 2^64-1; a seed is refused rather than wrapped.
const CLI::Validator kNoMinusSign(
    [](std::string& text) -> std::string {
      const auto first = text.find_first_not_of(" \t");
      if (first != std::string::npos && text[first] == '-') return "value " + text + " is negative; expected an integer >= 0";
      return "";
    },
    "UINT");

void addPlanCommand(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<PlanOptions>();
  auto* cmd = app.add_subcommand(
      "plan",
      "Plan a UR5 pick and place (home, pre-grasp, descend, close, lift, transport, place) in a generated "
      "cluttered scene and draw it, or benchmark planning with --benchmark N");
  cmd->add_option("--robot", o->robot, "Robot YAML")->capture_default_str();
  cmd->add_option("--planner", o->planner, "OMPL geometric planner by class name")->capture_default_str();
  cmd->add_option("--timeout", o->timeout, "Seconds per joint-space leg")->capture_default_str()->check(kFinite)->check(CLI::PositiveNumber);
  cmd->add_option("--resolution", o->resolution, "OMPL validity checking resolution (fraction of the space extent)")
      ->capture_default_str()->check(kFinite)->check(CLI::Range(1e-6, 1.0));
  cmd->add_flag("--no-simplify", o->no_simplify, "Skip simplifySolution");
  cmd->add_option("--approach-height", o->approach_height, "Pre-grasp height above the grasp (m)")->capture_default_str()->check(kFinite);
  cmd->add_option("--padding", o->padding, "Inflate robot shapes by this (m)")->capture_default_str()->check(kFinite);
  cmd->add_option("--seed", o->seed, "Scene seed (benchmark: seed of all scenes)")->capture_default_str()->check(kNoMinusSign);
  cmd->add_option("--grasp", o->grasp, "Grasp x y z yaw_deg width (m, deg); default: across the scene's first box")
      ->expected(5)->delimiter(',')->check(kFinite);
  cmd->add_flag("--empty-scene", o->empty_scene, "No boxes on the table");
  cmd->add_option("--benchmark", o->benchmark, "Benchmark N queries: success, time median and p95, dense validation")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--world", o->world, "Benchmark on synthetic-world scenes (o1's demonstrated grasp) instead of boxes");
  cmd->add_option("--world-config", o->world_config, "World YAML for --world (default: the paper's world)");
  cmd->add_flag("--arm-only", o->arm_only,
                "Benchmark: plan transport and place without the grasped object attached (only arm and gripper "
                "checked, as before the held object was modelled)");
  cmd->add_option("--out", o->out, "Output folder (picture, trajectory CSV, benchmark log and table)")->capture_default_str();
  cmd->callback([o] {
    planning::checkPlannerName(o->planner);
    if (o->benchmark > 0) runBenchmark(*o);
    else runSingle(*o);
  });
}

}  // namespace

FEWGRASP_COMMAND(70, addPlanCommand);

}  // namespace fewgrasp::cli
