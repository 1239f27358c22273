#include "fewgrasp/planning/pick_place_planner.h"

#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <Eigen/Geometry>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/planning/ompl_planners.h"
#include "fewgrasp/planning/time_parameterization.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace fewgrasp::planning {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Uniform sampling from a fewgrasp::Rng, so that the same request seed gives the same
/// samples whatever else the process planned before (OMPL's own RNGs are seeded from one
/// process-wide sequence).
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), rng_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < b.low.size(); ++i) v->values[i] = rng_.uniform(b.low[i], b.high[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* c = near->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < b.low.size(); ++i)
      v->values[i] = std::clamp(rng_.uniform(c->values[i] - distance, c->values[i] + distance), b.low[i], b.high[i]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* c = mean->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < b.low.size(); ++i)
      v->values[i] = std::clamp(rng_.normal(c->values[i], stddev), b.low[i], b.high[i]);
  }

 private:
  Rng rng_;
};

/// PathSimplifier with its random choices seeded from the request.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(std::uint_fast32_t(seed % 4294967291ULL) + 1);
  }
};

/// SimpleSetup whose simplifier is seeded (SimpleSetup keeps it in a protected member).
class SeededSetup : public og::SimpleSetup {
 public:
  SeededSetup(const ob::StateSpacePtr& space, std::uint64_t seed) : og::SimpleSetup(space) {
    psk_ = std::make_shared<SeededSimplifier>(si_, seed);
  }
};

/// Thread-safe validity: each call uses its own collision workspace.
class ArmValidityChecker : public ob::StateValidityChecker {
 public:
  ArmValidityChecker(const ob::SpaceInformationPtr& si, const collision::CollisionWorld& world, double opening,
                     std::atomic<std::size_t>& counter)
      : ob::StateValidityChecker(si), world_(world), opening_(opening), counter_(counter) {}
  bool isValid(const ob::State* state) const override {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    ArmJoints q;
    for (int i = 0; i < 6; ++i) q[i] = v->values[i];
    if (!si_->satisfiesBounds(state)) return false;
    collision::CollisionData data(world_.model());
    counter_.fetch_add(1, std::memory_order_relaxed);
    return !world_.inCollision(data, q, opening_);
  }

 private:
  const collision::CollisionWorld& world_;
  double opening_;
  std::atomic<std::size_t>& counter_;
};

void quietOmpl() {
  // OMPL logs every solve at INFO; keep warnings and errors.
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

double yawOf(const Eigen::Isometry3d& tcp) {
  return std::atan2(tcp.linear()(1, 0), tcp.linear()(0, 0));
}

void addLengths(const robot::RobotModel& model, const LegTrajectory& leg, PickPlacePlan& plan) {
  for (std::size_t k = 1; k < leg.points.size(); ++k) {
    plan.joint_path_length += (leg.points[k].q - leg.points[k - 1].q).norm();
    plan.tcp_path_length += (robot::tcpPose(model, leg.points[k].q).translation() -
                             robot::tcpPose(model, leg.points[k - 1].q).translation()).norm();
  }
}

}  // namespace

void PlannerSettings::validate() const {
  auto fail = [](const std::string& key, double value, const std::string& constraint) {
    std::ostringstream s;
    s << "planner setting " << key << " = " << value << "; expected " << constraint;
    throw InputError(s.str());
  };
  checkPlannerName(planner);
  if (!(timeout > 0)) fail("timeout", timeout, "> 0 s");
  if (!(validity_resolution > 0 && validity_resolution <= 1)) fail("validity_resolution", validity_resolution, "in (0, 1]");
  if (!(simplify_time >= 0)) fail("simplify_time", simplify_time, ">= 0 s");
  if (max_attempts < 1) fail("max_attempts", max_attempts, ">= 1");
  if (!(approach_height > 0)) fail("approach_height", approach_height, "> 0 m");
  if (!(lift_height > 0)) fail("lift_height", lift_height, "> 0 m");
  if (!(place_height >= 0)) fail("place_height", place_height, ">= 0 m");
  if (!(opening_margin >= 0)) fail("opening_margin", opening_margin, ">= 0 m");
  if (!(cartesian_step > 0 && cartesian_step <= 0.05)) fail("cartesian_step", cartesian_step, "in (0, 0.05] m");
  if (!(max_joint_jump > 0)) fail("max_joint_jump", max_joint_jump, "> 0 rad");
  if (!(close_time > 0)) fail("close_time", close_time, "> 0 s");
  if (!(dense_joint_step > 0)) fail("dense_joint_step", dense_joint_step, "> 0 rad");
  if (!(dense_tcp_step > 0)) fail("dense_tcp_step", dense_tcp_step, "> 0 m");
  if (!(timing_step > 0)) fail("timing_step", timing_step, "> 0 rad");
  if (!(padding >= 0)) fail("padding", padding, ">= 0 m");
  heightmap.validate();
}

PickPlacePlanner::PickPlacePlanner(std::shared_ptr<const robot::RobotConfig> config, PlannerSettings settings)
    : config_(std::move(config)),
      settings_(std::move(settings)),
      ik_(robot::DhParameters::ur5(), config_->model->lowerLimits(), config_->model->upperLimits()),
      fixed_world_(collision::CollisionWorld::fromConfig(*config_, {}, settings_.padding)) {
  settings_.validate();
  quietOmpl();
}

std::string PickPlacePlanner::describe() const {
  std::ostringstream s;
  s << "ompl_ur5 (" << settings_.planner << ", timeout " << settings_.timeout << " s, resolution "
    << settings_.validity_resolution << (settings_.simplify ? ", simplified" : "") << ", approach "
    << settings_.approach_height << " m)";
  return s.str();
}

Eigen::Isometry3d PickPlacePlanner::topDownTcp(const Eigen::Vector3d& position, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << c, s, 0,
                s, -c, 0,
                0, 0, -1;
  t.translation() = position;
  return t;
}

Eigen::Isometry3d PickPlacePlanner::flangeFor(const Eigen::Isometry3d& tcp) const {
  return tcp * config_->model->tipToTcp().inverse();
}

collision::CollisionWorld PickPlacePlanner::sceneWorld(const RgbdImage* image, const InstanceGrasp* held) const {
  return sceneWorld(image, held, nullptr);
}

collision::CollisionWorld PickPlacePlanner::sceneWorld(const RgbdImage* image, const InstanceGrasp* held,
                                                       const HeldObject* object) const {
  if (!image) return fixed_world_;
  collision::Heightmap map = collision::buildHeightmap(*image, settings_.heightmap);
  if (held) map.clearRectangle(held->position.head<2>(), held->yaw_rad, settings_.held_clear_half);
  if (held && object) {
    // The footprint's square, one cell wider (a cell is cleared when its centre is inside).
    const Eigen::Vector2d centre = held->position.head<2>() + Eigen::Rotation2Dd(held->yaw_rad) * object->centre_xy;
    const double half = object->radius + settings_.heightmap.cell;
    map.clearRectangle(centre, 0.0, Eigen::Vector2d(half, half));
  }
  return fixed_world_.withScene(collision::heightmapBoxes(map, settings_.heightmap));
}

collision::CollisionWorld PickPlacePlanner::carryingWorld(const collision::CollisionWorld& world,
                                                          const HeldObject& object, const InstanceGrasp& request_grasp,
                                                          double tcp_yaw) const {
  // The footprint centre in the robot frame's directions, then in the TCP frame of
  // topDownTcp(tcp_yaw): x = (cos, sin), y = (sin, -cos), z down.
  const Eigen::Vector2d d = Eigen::Rotation2Dd(request_grasp.yaw_rad) * object.centre_xy;
  const double c = std::cos(tcp_yaw), s = std::sin(tcp_yaw);
  collision::AttachedCylinder cyl;
  cyl.name = "held object";
  cyl.link = config_->model->links()[std::size_t(config_->model->tcpIndex())].name;
  cyl.origin = Eigen::Isometry3d::Identity();
  cyl.origin.translation() = Eigen::Vector3d(d.x() * c + d.y() * s, d.x() * s - d.y() * c,
                                             -0.5 * (object.bottom_z + object.top_z));
  cyl.radius = object.radius;
  cyl.length = object.length();
  return world.withAttached(cyl);
}

LegTrajectory PickPlacePlanner::timed(const std::string& name, const std::vector<ArmJoints>& path,
                                      const std::vector<double>& openings) const {
  return timeParameterize(name, path, openings, config_->model->velocityLimits(), config_->acceleration_limits);
}

std::string PickPlacePlanner::denseCheck(const collision::CollisionWorld& world, const std::vector<ArmJoints>& path,
                                         double opening) const {
  collision::CollisionData data(world.model());
  collision::CollisionReport report;
  const robot::RobotModel& model = world.model();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const ArmJoints d = path[k] - path[k - 1];
    const double tcp_move = (robot::tcpPose(model, path[k]).translation() - robot::tcpPose(model, path[k - 1]).translation()).norm();
    // The TCP can move more than the straight line between the ends: use the joint bound too
    // (1.2 m is more than the arm's reach from any joint axis to the TCP).
    const int n = std::max({1, int(std::ceil(d.cwiseAbs().maxCoeff() / settings_.dense_joint_step)),
                            int(std::ceil(tcp_move / settings_.dense_tcp_step)),
                            int(std::ceil(d.cwiseAbs().maxCoeff() * 1.2 / settings_.dense_tcp_step))});
    for (int s = 1; s <= n; ++s) {
      if (world.inCollision(data, path[k - 1] + d * (double(s) / n), opening, &report)) {
        return "segment " + std::to_string(k - 1) + ": " + report.describe();
      }
    }
  }
  return {};
}

PickPlacePlanner::LegOutcome PickPlacePlanner::planJointLeg(const std::string& name,
                                                            const collision::CollisionWorld& world,
                                                            const ArmJoints& start, const ArmJoints& goal,
                                                            double opening, std::uint64_t seed,
                                                            PlanStats* stats) const {
  LegOutcome out;
  const robot::RobotModel& model = world.model();
  collision::CollisionData data(model);
  collision::CollisionReport report;
  if (!model.withinLimits(start, 1e-9)) {
    out.status = PlanningStatus::InvalidRequest;
    out.reason = name + ": start is outside the joint limits";
    return out;
  }
  if (world.inCollision(data, start, opening, &report)) {
    out.status = PlanningStatus::StartInCollision;
    out.reason = name + ": start in collision (" + report.describe() + ")";
    return out;
  }
  if (world.inCollision(data, goal, opening, &report)) {
    out.status = PlanningStatus::GoalInCollision;
    out.reason = name + ": goal in collision (" + report.describe() + ")";
    return out;
  }
  std::atomic<std::size_t> checks{0};
  double resolution = settings_.validity_resolution;
  std::string last_rejection;
  for (int attempt = 0; attempt < settings_.max_attempts; ++attempt, resolution /= 4) {
    if (stats) ++stats->joint_legs;
    const std::uint64_t leg_seed = Rng(seed).fork(std::uint64_t(attempt)).next();
    auto space = std::make_shared<ob::RealVectorStateSpace>(6);
    ob::RealVectorBounds bounds(6);
    for (int j = 0; j < 6; ++j) {
      bounds.setLow(j, model.lowerLimits()[j]);
      bounds.setHigh(j, model.upperLimits()[j]);
    }
    space->setBounds(bounds);
    auto sampler_count = std::make_shared<std::atomic<std::uint64_t>>(0);
    space->setStateSamplerAllocator([leg_seed, sampler_count](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<SeededSampler>(s, Rng(leg_seed).fork(sampler_count->fetch_add(1)).next());
    });
    SeededSetup ss(space, leg_seed);
    const ob::SpaceInformationPtr si = ss.getSpaceInformation();
    ss.setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, world, opening, checks));
    si->setStateValidityCheckingResolution(resolution);
    // Explicitly: OMPL's default for this space would be LBKPIECE1 (REFERENCE 7).
    ss.setPlanner(allocateGeometricPlanner(settings_.planner, si));
    ob::ScopedState<> s(space), g(space);
    for (int j = 0; j < 6; ++j) {
      s[j] = start[j];
      g[j] = goal[j];
    }
    ss.setStartAndGoalStates(s, g);
    ss.setup();
    const ob::PlannerStatus status = ss.solve(settings_.timeout);
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath()) {
      out.status = PlanningStatus::Timeout;
      std::ostringstream m;
      m << name << ": " << settings_.planner << " found no path within " << settings_.timeout << " s (" << status.asString() << ")";
      out.reason = m.str();
      if (stats) stats->collision_checks += checks.load();
      return out;
    }
    if (settings_.simplify) ss.simplifySolution(settings_.simplify_time);
    const og::PathGeometric& path = ss.getSolutionPath();
    std::vector<ArmJoints> waypoints;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      const auto* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
      ArmJoints q;
      for (int j = 0; j < 6; ++j) q[j] = v->values[j];
      waypoints.push_back(q);
    }
    // Exact ends (the planner may stop within a tolerance of the goal).
    waypoints.front() = start;
    waypoints.back() = goal;
    // OMPL checked motions at `resolution` of the space's extent (0.01 * ~29 rad here is
    // 0.29 rad, up to ~25 cm at the TCP): check densely before accepting the path.
    const std::string rejected = denseCheck(world, waypoints, opening);
    if (!rejected.empty()) {
      last_rejection = rejected;
      if (stats) ++stats->replans;
      continue;
    }
    if (stats) stats->collision_checks += checks.load();
    out.status = PlanningStatus::Success;
    out.trajectory = timed(name, densify(waypoints, settings_.timing_step), {opening});
    return out;
  }
  if (stats) stats->collision_checks += checks.load();
  out.status = PlanningStatus::ValidationFailed;
  out.reason = name + ": every path collided when checked densely (last: " + last_rejection + ")";
  return out;
}

PickPlacePlanner::LegOutcome PickPlacePlanner::planCartesianLeg(const std::string& name,
                                                                const collision::CollisionWorld& world,
                                                                const ArmJoints& start, const Eigen::Isometry3d& to,
                                                                double opening) const {
  LegOutcome out;
  const robot::RobotModel& model = world.model();
  const Eigen::Isometry3d from = robot::tcpPose(model, start);
  const double length = (to.translation() - from.translation()).norm();
  const int n = std::max(1, int(std::ceil(length / settings_.cartesian_step)));
  const Eigen::Quaterniond qa(from.linear()), qb(to.linear());
  collision::CollisionData data(model);
  collision::CollisionReport report;
  std::vector<ArmJoints> path{start};
  ArmJoints q = start;
  for (int i = 1; i <= n; ++i) {
    const double t = double(i) / n;
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = qa.slerp(t, qb).toRotationMatrix();
    tcp.translation() = from.translation() + t * (to.translation() - from.translation());
    const std::optional<ArmJoints> next = ik_.nearest(flangeFor(tcp), q);
    std::ostringstream m;
    if (!next) {
      m << name << ": no IK within limits at " << tcp.translation().transpose() << " (step " << i << "/" << n << ")";
      out.status = PlanningStatus::CartesianPathFailed;
      out.reason = m.str();
      return out;
    }
    const double jump = (*next - q).cwiseAbs().maxCoeff();
    if (jump > settings_.max_joint_jump) {
      m << name << ": IK jumps " << jump << " rad at step " << i << "/" << n << " (limit " << settings_.max_joint_jump
        << "): the line crosses a singularity";
      out.status = PlanningStatus::CartesianPathFailed;
      out.reason = m.str();
      return out;
    }
    q = *next;
    path.push_back(q);
  }
  const std::string rejected = denseCheck(world, path, opening);
  if (!rejected.empty()) {
    out.status = PlanningStatus::CartesianPathFailed;
    out.reason = name + ": collides (" + rejected + ")";
    return out;
  }
  out.status = PlanningStatus::Success;
  out.trajectory = timed(name, path, {opening});
  return out;
}

PickPlacePlan PickPlacePlanner::plan(const PickPlaceRequest& request, PlanStats* stats) const {
  const auto t0 = std::chrono::steady_clock::now();
  PickPlacePlan plan;
  auto finish = [&](PlanningStatus status, std::string reason, std::string leg) {
    plan.status = status;
    plan.reason = std::move(reason);
    plan.failed_leg = std::move(leg);
    if (status != PlanningStatus::Success) plan.legs.clear();
    plan.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return plan;
  };
  const robot::RobotModel& model = *config_->model;
  const InstanceGrasp& grasp = request.grasp;
  if (!grasp.position.allFinite() || !std::isfinite(grasp.yaw_rad) || !std::isfinite(grasp.width_m)) {
    return finish(PlanningStatus::InvalidRequest, "grasp has a non-finite position, yaw or width", "");
  }
  if (grasp.width_m < 0 || grasp.width_m > model.maxOpening()) {
    std::ostringstream m;
    m << "grasp width " << grasp.width_m << " m is outside the gripper's stroke [0, " << model.maxOpening() << "] m";
    return finish(PlanningStatus::InvalidRequest, m.str(), "");
  }
  const double open = std::min(model.maxOpening(), grasp.width_m + settings_.opening_margin);
  const double closed = grasp.width_m;
  const ArmJoints start = request.start ? *request.start : config_->home;

  collision::CollisionWorld world = sceneWorld(request.scene, nullptr);
  {
    collision::CollisionData data(model);
    collision::CollisionReport report;
    if (!model.withinLimits(start, 1e-9)) return finish(PlanningStatus::InvalidRequest, "start is outside the joint limits", "approach");
    if (world.inCollision(data, start, open, &report))
      return finish(PlanningStatus::StartInCollision, "start in collision (" + report.describe() + ")", "approach");
  }

  // Pre-grasp: the gripper is symmetric, so yaw and yaw + pi are the same grasp; try the IK
  // solutions of both, nearest the start first, until one descends cleanly.
  struct Candidate {
    ArmJoints q;
    double yaw;
  };
  std::vector<Candidate> candidates;
  bool any_grasp_ik = false;
  for (double yaw : {grasp.yaw_rad, grasp.yaw_rad + kPi}) {
    const Eigen::Isometry3d pre = topDownTcp(grasp.position + Eigen::Vector3d(0, 0, settings_.approach_height), yaw);
    if (ik_.nearest(flangeFor(topDownTcp(grasp.position, yaw)), start)) any_grasp_ik = true;
    for (const ArmJoints& q : ik_.solve(flangeFor(pre), start)) candidates.push_back({q, yaw});
  }
  if (candidates.empty() || !any_grasp_ik) {
    std::ostringstream m;
    m << "no IK within the joint limits for the " << (candidates.empty() ? "pre-grasp" : "grasp") << " pose at "
      << grasp.position.transpose();
    return finish(PlanningStatus::NoIk, m.str(), "approach");
  }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    return (a.q - start).squaredNorm() < (b.q - start).squaredNorm();
  });
  collision::CollisionData data(model);
  collision::CollisionReport report;
  std::string goal_collision, descent_failure;
  std::optional<Candidate> chosen;
  LegOutcome descend;
  for (const Candidate& c : candidates) {
    if (world.inCollision(data, c.q, open, &report)) {
      if (goal_collision.empty()) goal_collision = report.describe();
      continue;
    }
    descend = planCartesianLeg("descend", world, c.q, topDownTcp(grasp.position, c.yaw), open);
    if (descend.status == PlanningStatus::Success) {
      chosen = c;
      break;
    }
    if (descent_failure.empty()) descent_failure = descend.reason;
  }
  if (!chosen) {
    if (descent_failure.empty())
      return finish(PlanningStatus::GoalInCollision, "every pre-grasp IK solution collides (" + goal_collision + ")", "approach");
    return finish(PlanningStatus::CartesianPathFailed, descent_failure, "descend");
  }
  std::uint64_t seed_counter = 0;
  auto legSeed = [&] { return Rng(request.seed).fork(seed_counter++).next(); };
  LegOutcome approach = planJointLeg("approach", world, start, chosen->q, open, legSeed(), stats);
  if (approach.status != PlanningStatus::Success) return finish(approach.status, approach.reason, "approach");
  plan.legs.push_back(approach.trajectory);
  plan.legs.push_back(descend.trajectory);
  if (request.approach_only) {
    for (const auto& leg : plan.legs) addLengths(model, leg, plan);
    return finish(PlanningStatus::Success, "", "");
  }

  // Close on the object; from now on the held object is no obstacle to its own gripper.
  const ArmJoints q_grasp = descend.trajectory.points.back().q;
  InstanceGrasp held = grasp;
  held.yaw_rad = chosen->yaw;
  // The object relative to the grasp as held (the planner may have turned it by pi).
  std::optional<HeldObject> as_held = request.held_object;
  if (as_held) as_held->centre_xy = Eigen::Rotation2Dd(grasp.yaw_rad - held.yaw_rad) * as_held->centre_xy;
  const HeldObject* object = as_held ? &*as_held : nullptr;
  const collision::CollisionWorld held_world = sceneWorld(request.scene, &held, object);
  // Transport and place carry the object: it must clear the bin, the clutter and the arm too.
  const collision::CollisionWorld carry_world =
      object ? carryingWorld(held_world, *object, held, held.yaw_rad) : held_world;
  LegTrajectory close;
  close.name = "close";
  close.points = {TrajectoryPoint{0.0, q_grasp, ArmJoints::Zero(), open},
                  TrajectoryPoint{settings_.close_time, q_grasp, ArmJoints::Zero(), closed}};
  plan.legs.push_back(close);

  LegOutcome lift = planCartesianLeg("lift", held_world, q_grasp,
                                     topDownTcp(grasp.position + Eigen::Vector3d(0, 0, settings_.lift_height), chosen->yaw),
                                     closed);
  if (lift.status != PlanningStatus::Success) return finish(lift.status, lift.reason, "lift");
  plan.legs.push_back(lift.trajectory);
  const ArmJoints q_lift = lift.trajectory.points.back().q;

  // Transport to above the bin, keeping the gripper's yaw if possible (least wrist motion).
  const Eigen::Vector3d place =
      request.place ? *request.place
                    : Eigen::Vector3d(config_->bin.centre.x(), config_->bin.centre.y(),
                                      config_->bin.centre.z() + config_->bin.size.z() + settings_.place_height);
  const double yaw_now = yawOf(robot::tcpPose(model, q_lift));
  std::string place_failure;
  PlanningStatus place_status = PlanningStatus::NoIk;
  for (double dyaw : {0.0, kPi / 2, -kPi / 2, kPi}) {
    const double yaw = yaw_now + dyaw;
    const Eigen::Isometry3d pre_place = topDownTcp(place + Eigen::Vector3d(0, 0, settings_.approach_height), yaw);
    const std::optional<ArmJoints> q_pre = ik_.nearest(flangeFor(pre_place), q_lift);
    if (!q_pre) {
      if (place_failure.empty()) place_failure = "no IK within the joint limits above the place point";
      continue;
    }
    if (carry_world.inCollision(data, *q_pre, closed, &report)) {
      place_status = PlanningStatus::GoalInCollision;
      place_failure = "pre-place pose collides (" + report.describe() + ")";
      continue;
    }
    LegOutcome down = planCartesianLeg("place", carry_world, *q_pre, topDownTcp(place, yaw), closed);
    if (down.status != PlanningStatus::Success) {
      place_status = down.status;
      place_failure = down.reason;
      continue;
    }
    LegOutcome transport = planJointLeg("transport", carry_world, q_lift, *q_pre, closed, legSeed(), stats);
    if (transport.status != PlanningStatus::Success) return finish(transport.status, transport.reason, "transport");
    plan.legs.push_back(transport.trajectory);
    plan.legs.push_back(down.trajectory);
    const ArmJoints q_place = down.trajectory.points.back().q;
    LegTrajectory release;
    release.name = "release";
    release.points = {TrajectoryPoint{0.0, q_place, ArmJoints::Zero(), closed},
                      TrajectoryPoint{settings_.close_time, q_place, ArmJoints::Zero(), open}};
    plan.legs.push_back(release);
    for (const auto& leg : plan.legs) addLengths(model, leg, plan);
    return finish(PlanningStatus::Success, "", "");
  }
  return finish(place_status, place_failure, "transport");
}

}  // namespace fewgrasp::planning
