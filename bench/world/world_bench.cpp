// Scenes per second of the synthetic world at 448x448, one thread. The counters report
// scenes/s directly ("scenes_per_s"); the target is at least 50.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "fewgrasp/dataset/generator.h"
#include "fewgrasp/world/arrangement.h"
#include "fewgrasp/world/renderer.h"
#include "fewgrasp/world/task_plan.h"

namespace fs = std::filesystem;
using namespace fewgrasp;

namespace {

const world::WorldPlan& plan() {
  static const world::WorldPlan p = world::WorldPlan::make(world::WorldConfig::paperDefaults());
  return p;
}

world::ArrangementRequest request(world::Clutter c) {
  const auto& cat = *plan().catalogue;
  world::ArrangementRequest r;
  const auto pool = cat.pool(world::Pool::Train);
  r.targets = {cat.at(pool[0]).model, cat.at(pool[1]).model};
  r.target_points = {0, 0};
  for (std::size_t i = 2; i < pool.size(); ++i) r.distractor_pool.push_back(cat.at(pool[i]).model);
  r.clutter = c;
  return r;
}

void BM_Arrange(benchmark::State& state) {
  const auto c = world::Clutter(state.range(0));
  const auto req = request(c);
  const auto cam = world::defaultCamera();
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(world::arrange(req, plan().config.arrangement, cam, rng));
  state.counters["scenes_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Render(benchmark::State& state) {
  const auto c = world::Clutter(state.range(0));
  const bool noisy = state.range(1) != 0;
  const world::Renderer renderer(world::defaultCamera());
  Rng rng(2);
  const auto a = world::arrange(request(c), plan().config.arrangement, renderer.camera(), rng);
  world::NoiseOptions noise = noisy ? plan().config.noise : world::NoiseOptions{};
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(a.scene, noise, rng));
  state.counters["scenes_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["objects"] = double(a.scene.objects.size());
}

// One dataset example end to end, as `dataset generate` makes it, for each clutter level.
void BM_DatasetExample(benchmark::State& state) {
  const auto c = world::Clutter(state.range(0));
  const world::Renderer renderer(world::defaultCamera());
  const fs::path dir = fs::temp_directory_path() / ("fewgrasp_bench_world_" + std::to_string(::getpid()));
  world::TaskPlan task = plan().tasks.front();
  task.clutter = c;
  task.examples.resize(1);
  std::uint64_t seed = 10;
  for (auto _ : state) {
    task.examples[0].seed = seed++;
    const auto rt = world::renderTask(plan(), task, renderer);
    for (const auto& ex : rt.examples) dataset::writeExample(dataset::toExampleData(ex), dir, "x", 1);
  }
  fs::remove_all(dir);
  state.counters["scenes_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_Arrange)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render)->Args({0, 0})->Args({1, 0})->Args({2, 0})->Args({2, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DatasetExample)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
