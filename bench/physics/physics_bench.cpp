// MuJoCo grasp trials per second, one thread ("trials_per_s"; the target is at least
// 50). BM_TrialCachedModel: one block, the compiled model reused (the cost of the simulation
// itself). BM_TrialArranged/<clutter>: grasps drawn as the agreement study draws them in N, C
// and D scenes, several per scene (compiling counted once per scene, as in the study).
// BM_TrialEpisode: each scene's objects grasped in turn and removed, as an episode's picks.
// BM_TrialNewScene: every trial in a new scene, so each compiles its model (an executor's
// grasp after the previous lift changed the table).
#include <benchmark/benchmark.h>

#include "fewgrasp/execution/grasp_outcome.h"
#include "fewgrasp/physics/agreement.h"
#include "fewgrasp/physics/mujoco_grasp.h"

using namespace fewgrasp;

namespace {

std::shared_ptr<const world::ObjectModel> block() {
  world::ObjectModel m{"block", "block", {}, {}};
  world::Part p;
  p.name = "body";
  p.outline = {{-0.04, -0.015}, {0.04, -0.015}, {0.04, 0.015}, {-0.04, 0.015}};
  p.profile = {world::ProfileKind::Prism, 0.0, 0.02};
  m.parts.push_back(p);
  world::DesignatedPoint d;
  d.part = "body";
  d.closing_angle_rad = M_PI / 2;
  m.points.push_back(d);
  return std::make_shared<const world::ObjectModel>(m);
}

const std::vector<physics::TrialScene>& scenes() {
  static const std::vector<physics::TrialScene> s = [] {
    physics::TrialDrawOptions o;
    o.scenes = 30;
    o.grasps_per_scene = 10;
    o.seed = 7;
    return physics::drawTrialScenes(o);
  }();
  return s;
}

void BM_TrialCachedModel(benchmark::State& state) {
  world::Scene s;
  s.add(block(), {0.45, 0.0, 0.0, 0.0});
  InstanceGrasp g;
  g.position = {0.45, 0.0, 0.01};
  g.yaw_rad = M_PI / 2;
  g.width_m = 0.045;
  physics::MujocoGraspEvaluator mujoco;
  int steps = 0;
  for (auto _ : state) steps = mujoco.simulate(s, execution::GripperModel{}, g).steps;
  state.counters["trials_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["steps"] = steps;
}

void BM_TrialArranged(benchmark::State& state) {
  const auto clutter = world::Clutter(state.range(0));
  physics::MujocoGraspEvaluator mujoco;
  std::size_t k = 0, objects = 0, trials = 0;
  for (auto _ : state) {
    for (const auto& t : scenes()) {
      if (t.clutter != clutter) continue;
      for (const auto& g : t.grasps) benchmark::DoNotOptimize(mujoco.evaluate(t.scene, execution::GripperModel{}, g));
      objects += t.scene.objects.size();
      trials += t.grasps.size();
      ++k;
    }
  }
  state.counters["trials_per_s"] = benchmark::Counter(double(trials), benchmark::Counter::kIsRate);
  state.counters["objects"] = k ? double(objects) / double(k) : 0.0;
}

// An episode's picks: in each arranged scene the objects are grasped in turn at a designated
// point and each is removed after its grasp (held or not), as an executor's table changes; one
// model per scene serves them all.
void BM_TrialEpisode(benchmark::State& state) {
  physics::MujocoGraspEvaluator mujoco;
  std::size_t trials = 0;
  for (auto _ : state) {
    for (const auto& t : scenes()) {
      world::Scene s = t.scene;
      while (!s.objects.empty()) {
        const auto& o = s.objects.front();
        if (!o.model->points.empty()) {
          const auto& p = o.model->points.front();
          InstanceGrasp g;
          const Eigen::Vector3d at = o.pose.toRobot(p.position);
          g.position = {at.x(), at.y(), execution::graspTipHeight(s.surfaceHeightAt(at.head<2>()), 0.03)};
          g.yaw_rad = o.pose.yaw_rad + p.closing_angle_rad;
          g.width_m = std::min(p.width_m + 0.01, execution::GripperModel{}.stroke_m);
          benchmark::DoNotOptimize(mujoco.evaluate(s, execution::GripperModel{}, g));
          ++trials;
        }
        s.remove(0);
      }
    }
  }
  state.counters["trials_per_s"] = benchmark::Counter(double(trials), benchmark::Counter::kIsRate);
  state.counters["compilations"] = double(mujoco.compilations());
}

void BM_TrialNewScene(benchmark::State& state) {
  physics::MujocoGraspEvaluator mujoco;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& t = scenes()[k % scenes().size()];
    benchmark::DoNotOptimize(mujoco.evaluate(t.scene, execution::GripperModel{}, t.grasps[k % t.grasps.size()]));
    ++k;
  }
  state.counters["trials_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_TrialCachedModel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrialArranged)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrialEpisode)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_TrialNewScene)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
