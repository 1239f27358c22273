// Speed of the pieces planning is made of: analytic IK, FK from the URDF tree, full-robot
// collision checks in a cluttered scene (self + table, bin, camera and heightmap boxes).
#include <benchmark/benchmark.h>

#include "fewgrasp/collision/collision_world.h"
#include "fewgrasp/collision/heightmap.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/planning/box_scene.h"
#include "fewgrasp/planning/pick_place_planner.h"
#include "fewgrasp/robot/ur5_kinematics.h"

using namespace fewgrasp;

namespace {

const robot::RobotConfig& cell() {
  static const robot::RobotConfig c = robot::RobotConfig::load(robot::RobotConfig::defaultUr5File());
  return c;
}

std::vector<robot::JointVector> randomConfigurations(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<robot::JointVector> qs(n);
  for (auto& q : qs)
    for (int j = 0; j < 6; ++j) q[j] = rng.uniform(cell().model->lowerLimits()[j], cell().model->upperLimits()[j]);
  return qs;
}

/// All 8 analytic solutions of reachable poses (from random configurations).
void BM_IkAllSolutions(benchmark::State& state) {
  const robot::Ur5Kinematics k(robot::DhParameters::ur5(), cell().model->lowerLimits(), cell().model->upperLimits());
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& q : randomConfigurations(1024, 1)) poses.push_back(k.forward(q));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(k.solveAll(poses[i++ & 1023]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IkAllSolutions);

/// The planner's call: solutions within limits, nearest to a seed configuration.
void BM_IkNearest(benchmark::State& state) {
  const robot::Ur5Kinematics k(robot::DhParameters::ur5(), cell().model->lowerLimits(), cell().model->upperLimits());
  const auto qs = randomConfigurations(1024, 2);
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& q : qs) poses.push_back(k.forward(q));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(k.nearest(poses[i & 1023], qs[(i + 1) & 1023]));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IkNearest);

void BM_ForwardKinematicsUrdfTree(benchmark::State& state) {
  const auto qs = randomConfigurations(1024, 3);
  robot::RobotData data(*cell().model);
  std::size_t i = 0;
  for (auto _ : state) {
    robot::forwardKinematics(*cell().model, data, qs[i++ & 1023], 0.05);
    benchmark::DoNotOptimize(data.link_poses.back());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematicsUrdfTree);

/// A cluttered scene as the planner sees it: boxes rendered to depth, back to heightmap boxes.
collision::CollisionWorld clutteredWorld() {
  Rng rng(4);
  const auto boxes = planning::generateBoxScene(rng, cell());
  const RgbdImage img = planning::renderBoxes(boxes, cell().camera);
  collision::HeightmapOptions o;
  return collision::CollisionWorld::fromConfig(cell(), collision::heightmapBoxes(collision::buildHeightmap(img, o), o));
}

/// Full-robot checks (FK + self + every obstacle) at uniformly random configurations.
void BM_CollisionCheckRandom(benchmark::State& state) {
  const collision::CollisionWorld world = clutteredWorld();
  const auto qs = randomConfigurations(4096, 5);
  collision::CollisionData data(world.model());
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += world.inCollision(data, qs[i++ & 4095], 0.06);
  state.SetItemsProcessed(state.iterations());
  state.counters["obstacles"] = double(world.obstacles().size());
  state.counters["colliding_%"] = 100.0 * double(hits) / double(state.iterations());
}
BENCHMARK(BM_CollisionCheckRandom);

/// Full-robot checks along planning-like motions: top-down poses over the cluttered table,
/// where the gripper is near the clutter and most checks reach FCL's narrow phase.
void BM_CollisionCheckNearClutter(benchmark::State& state) {
  const collision::CollisionWorld world = clutteredWorld();
  const robot::Ur5Kinematics k(robot::DhParameters::ur5(), cell().model->lowerLimits(), cell().model->upperLimits());
  Rng rng(6);
  std::vector<robot::JointVector> qs;
  while (qs.size() < 1024) {
    const Eigen::Vector3d p(rng.uniform(0.25, 0.65), rng.uniform(-0.2, 0.2), rng.uniform(0.02, 0.2));
    const Eigen::Isometry3d tcp = planning::PickPlacePlanner::topDownTcp(p, rng.uniform(-M_PI, M_PI));
    if (auto q = k.nearest(tcp * cell().model->tipToTcp().inverse(), cell().home)) qs.push_back(*q);
  }
  collision::CollisionData data(world.model());
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += world.inCollision(data, qs[i++ & 1023], 0.06);
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding_%"] = 100.0 * double(hits) / double(state.iterations());
}
BENCHMARK(BM_CollisionCheckNearClutter);

/// As BM_CollisionCheckRandom, carrying an object (transport and place): a cylinder 8 cm
/// across and 10 cm long hanging below the TCP, one more shape against every obstacle and arm link.
void BM_CollisionCheckRandomCarrying(benchmark::State& state) {
  collision::AttachedCylinder held;
  held.name = "held object";
  held.link = "tcp";
  held.origin.translation() = Eigen::Vector3d(0, 0, 0.03);
  held.radius = 0.04;
  held.length = 0.10;
  const collision::CollisionWorld world = clutteredWorld().withAttached(held);
  const auto qs = randomConfigurations(4096, 5);
  collision::CollisionData data(world.model());
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += world.inCollision(data, qs[i++ & 4095], 0.06);
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding_%"] = 100.0 * double(hits) / double(state.iterations());
}
BENCHMARK(BM_CollisionCheckRandomCarrying);

}  // namespace

BENCHMARK_MAIN();
