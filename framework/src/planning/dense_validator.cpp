#include "fewgrasp/planning/dense_validator.h"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "fewgrasp/planning/time_parameterization.h"

namespace fewgrasp::planning {

namespace {

struct BroadphaseData {
  const collision::CollisionWorld* world = nullptr;
  const fcl::CollisionObjectd* robot = nullptr;
  std::size_t shape = 0;
  bool hit = false;
  std::size_t obstacle = 0;
};

/// Called by the broadphase for each obstacle whose AABB overlaps the robot shape's.
bool narrowPhase(fcl::CollisionObjectd* robot_obj, fcl::CollisionObjectd* obstacle_obj, void* raw) {
  auto* d = static_cast<BroadphaseData*>(raw);
  // The manager holds the obstacles; which argument is the query is not promised.
  fcl::CollisionObjectd* robot = robot_obj == d->robot ? robot_obj : obstacle_obj;
  fcl::CollisionObjectd* obstacle = robot == robot_obj ? obstacle_obj : robot_obj;
  const std::size_t o = reinterpret_cast<std::size_t>(obstacle->getUserData()) - 1;
  if (d->world->allowedContact(d->shape, o)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(robot, obstacle, request, result) > 0) {
    d->hit = true;
    d->obstacle = o;
    return true;  // stop
  }
  return false;
}

}  // namespace

DenseValidator::DenseValidator(const collision::CollisionWorld& world, DenseValidatorOptions options)
    : options_(std::move(options)), model_(world.modelPtr()) {}

DenseValidator::~DenseValidator() = default;

/// The obstacles of one world in a broadphase tree, built once per validated leg.
struct DenseValidator::Scene {
  explicit Scene(const collision::CollisionWorld& w) : world(w) {
    const auto& obstacles = w.obstacles();
    for (std::size_t o = 0; o < obstacles.size(); ++o) {
      auto box = std::make_shared<fcl::Boxd>(obstacles[o].size);
      objects.push_back(std::make_unique<fcl::CollisionObjectd>(box, obstacles[o].pose));
      objects.back()->computeAABB();
      objects.back()->setUserData(reinterpret_cast<void*>(o + 1));
      manager.registerObject(objects.back().get());
    }
    manager.setup();
  }
  const collision::CollisionWorld& world;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
};

bool DenseValidator::stateValid(const ArmJoints& q, double opening, const collision::CollisionWorld& world,
                                std::string* why) const {
  const Scene scene(world);
  return stateValid(q, opening, scene, why);
}

bool DenseValidator::stateValid(const ArmJoints& q, double opening, const Scene& scene, std::string* why) const {
  const collision::CollisionWorld& world = scene.world;
  const robot::RobotModel& model = *model_;
  if (!model.withinLimits(q, 1e-9)) {
    if (why) *why = "outside the joint limits";
    return false;
  }
  robot::RobotData data(model);
  robot::forwardKinematics(model, data, q, opening);
  const auto& shapes = world.robotShapes();
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> robot_objs;
  robot_objs.reserve(shapes.size());
  for (const auto& s : shapes) {
    auto geometry = std::const_pointer_cast<fcl::CollisionGeometryd>(s.geometry);
    const Eigen::Isometry3d pose = data.link_poses[s.link] * s.origin;
    robot_objs.push_back(std::make_unique<fcl::CollisionObjectd>(geometry, pose));
    robot_objs.back()->computeAABB();  // setTransform alone leaves a stale AABB (REFERENCE 7)
  }
  const auto& obstacles = world.obstacles();
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    BroadphaseData d;
    d.world = &world;
    d.shape = s;
    d.robot = robot_objs[s].get();
    // collide() on a const manager is not offered by FCL; the tree is not modified by it.
    const_cast<fcl::DynamicAABBTreeCollisionManagerd&>(scene.manager).collide(robot_objs[s].get(), &d, narrowPhase);
    if (d.hit) {
      if (why) *why = world.shapeName(s) + " hits " + obstacles[d.obstacle].name;
      return false;
    }
  }
  for (const auto& [i, j] : world.selfShapePairs()) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(robot_objs[i].get(), robot_objs[j].get(), request, result) > 0) {
      if (why) *why = world.shapeName(std::size_t(i)) + " hits " + world.shapeName(std::size_t(j));
      return false;
    }
  }
  return true;
}

ValidationResult DenseValidator::validateLeg(const LegTrajectory& leg, const collision::CollisionWorld& world) const {
  ValidationResult r;
  auto fail = [&](const std::string& why) {
    r.valid = false;
    r.reason = leg.name + ": " + why;
    return r;
  };
  if (leg.points.empty()) return fail("no waypoints");
  const std::string dyn = checkDynamics(leg, options_.max_velocity, options_.max_acceleration);
  if (!dyn.empty()) {
    r.valid = false;
    r.reason = dyn;
    return r;
  }
  const robot::RobotModel& model = *model_;
  // Returns a vector, not the expression: translation() of the temporary pose would be a view
  // into it, dangling once the lambda returns (GCC's -Wdangling-pointer found this).
  auto tcp = [&](const ArmJoints& q) -> Eigen::Vector3d { return robot::tcpPose(model, q).translation(); };
  const Scene scene(world);
  std::string why;
  if (!stateValid(leg.points[0].q, leg.points[0].opening, scene, &why)) return fail("waypoint 0 " + why);
  ++r.states_checked;
  for (std::size_t k = 1; k < leg.points.size(); ++k) {
    const TrajectoryPoint& a = leg.points[k - 1];
    const TrajectoryPoint& b = leg.points[k];
    int n = std::max(1, int(std::ceil((b.q - a.q).cwiseAbs().maxCoeff() / options_.joint_step)));
    // Halve the step until consecutive TCP positions are within tcp_step as well.
    for (;;) {
      bool ok = true;
      Eigen::Vector3d prev = tcp(a.q);
      for (int s = 1; s <= n && ok; ++s) {
        const Eigen::Vector3d cur = tcp(a.q + (b.q - a.q) * (double(s) / n));
        ok = (cur - prev).norm() <= options_.tcp_step;
        prev = cur;
      }
      if (ok || n > (1 << 16)) break;
      n *= 2;
    }
    for (int s = 1; s <= n; ++s) {
      const double t = double(s) / n;
      const ArmJoints q = a.q + (b.q - a.q) * t;
      const double opening = a.opening + (b.opening - a.opening) * t;
      ++r.states_checked;
      if (!stateValid(q, opening, scene, &why)) {
        std::ostringstream s2;
        s2 << "segment " << k - 1 << " at " << t << ": " << why;
        return fail(s2.str());
      }
    }
  }
  return r;
}

}  // namespace fewgrasp::planning

#include "fewgrasp/planning/pick_place_planner.h"

namespace fewgrasp::planning {

ValidationResult validatePlan(const PickPlacePlanner& planner, const PickPlaceRequest& request,
                              const PickPlacePlan& plan, const DenseValidator& validator) {
  ValidationResult total;
  if (!plan.ok()) {
    total.valid = false;
    total.reason = "plan failed: " + plan.reason;
    return total;
  }
  const robot::RobotModel& model = *planner.config().model;
  const collision::CollisionWorld before = planner.sceneWorld(request.scene);
  std::optional<collision::CollisionWorld> after, carrying;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const LegTrajectory& leg = plan.legs[i];
    if (leg.name == "close" && !leg.points.empty()) {
      // The grasp as executed: the planner may have turned it by pi.
      InstanceGrasp held = request.grasp;
      const Eigen::Isometry3d tcp = robot::tcpPose(model, leg.points.front().q);
      held.yaw_rad = std::atan2(tcp.linear()(1, 0), tcp.linear()(0, 0));
      // The held object relative to the grasp as executed.
      std::optional<HeldObject> object = request.held_object;
      if (object) object->centre_xy = Eigen::Rotation2Dd(request.grasp.yaw_rad - held.yaw_rad) * object->centre_xy;
      after = planner.sceneWorld(request.scene, &held, object ? &*object : nullptr);
      if (object) carrying = planner.carryingWorld(*after, *object, held, held.yaw_rad);
    }
    if (i > 0 && !leg.points.empty() && !plan.legs[i - 1].points.empty()) {
      const TrajectoryPoint& a = plan.legs[i - 1].points.back();
      const TrajectoryPoint& b = leg.points.front();
      if ((a.q - b.q).cwiseAbs().maxCoeff() > 1e-9 || std::abs(a.opening - b.opening) > 1e-12) {
        total.valid = false;
        total.reason = leg.name + ": does not start where " + plan.legs[i - 1].name + " ended";
        return total;
      }
    }
    const collision::CollisionWorld& world =
        carrying && PickPlacePlanner::carriesObject(leg.name) ? *carrying : after ? *after : before;
    const ValidationResult r = validator.validateLeg(leg, world);
    total.states_checked += r.states_checked;
    if (!r.valid) {
      total.valid = false;
      total.reason = r.reason;
      return total;
    }
  }
  return total;
}

}  // namespace fewgrasp::planning
