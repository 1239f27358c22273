// IGML speed on this machine (issue 4 targets: compact 5-shot adaptation <= 1 s, prediction
// <= 50 ms per 448 x 448 image, one pass and with the eight-view test-time augmentation; ResNet-50-40 forward and one adaptation step measured).
// Threads: FEWGRASP_BENCH_THREADS (default 1, the setting used while others share the machine).
#include <cstdlib>

#include <benchmark/benchmark.h>
#include <torch/autograd.h>
#include <torch/utils.h>

#include "fewgrasp/learning/seed.h"
#include "appearance_match.h"
#include "dihedral_average.h"
#include "labels.h"
#include "maml.h"
#include "network.h"

using namespace fewgrasp;
using namespace fewgrasp::igml;

namespace {

int threads() {
  const char* t = std::getenv("FEWGRASP_BENCH_THREADS");
  return t ? std::atoi(t) : 1;
}

NetworkConfig config(const std::string& backbone) {
  NetworkConfig c;
  c.backbone = backbone;
  if (backbone == "resnet50_40") {
    c.norm = Norm::Batch;
    c.head_channels = 256;
  }
  return c;
}

torch::Tensor supportLabels(int shots) {
  std::vector<torch::Tensor> ys;
  for (int i = 0; i < shots; ++i) {
    PlanarGrasp a, b;
    a.x = 100 + 10 * i; a.y = 200; a.angle_deg = 30; a.width_px = 40;
    b.x = 300; b.y = 120 + 10 * i; b.angle_deg = 120; b.width_px = 80;
    ys.push_back(makeLabels({BranchLabel{{a}}, BranchLabel{{b}}}, cv::Size(448, 448), LabelGeometry{}));
  }
  return torch::stack(ys);
}

void Predict(benchmark::State& state, const std::string& backbone) {
  learning::setTorchThreads(threads());
  torch::manual_seed(0);
  Network net(config(backbone));
  const auto w = net.initialWeights();
  const torch::Tensor x = torch::rand({1, 4, 448, 448});
  torch::NoGradGuard g;
  for (auto _ : state) benchmark::DoNotOptimize(torch::sigmoid(net.forward(x, w)).sum().item<float>());
  state.counters["params_M"] = double(net.parameterCount()) / 1e6;
}

// Prediction with the policy's default test-time augmentation: eight turned and mirrored passes.
void PredictDihedral(benchmark::State& state, const std::string& backbone) {
  learning::setTorchThreads(threads());
  torch::manual_seed(0);
  Network net(config(backbone));
  const auto w = net.initialWeights();
  const torch::Tensor x = torch::rand({1, 4, 448, 448});
  const PrimitiveLayout l = LabelGeometry{}.layout;
  const PrimitiveChannels layout{net.config().branches, l.orientations, l.widths};
  torch::NoGradGuard g;
  const auto once = [&](const torch::Tensor& in) { return torch::sigmoid(net.forward(in, w)); };
  const bool one_batch = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(dihedralAverage(x, layout, once, one_batch).sum().item<float>());
}

void Adapt(benchmark::State& state, const std::string& backbone) {
  learning::setTorchThreads(threads());
  const int shots = int(state.range(0));
  torch::manual_seed(0);
  Network net(config(backbone));
  const auto w = net.initialWeights();
  const torch::Tensor x = torch::rand({shots, 4, 448, 448});
  const torch::Tensor y = supportLabels(shots);
  InnerLoop inner;
  for (auto _ : state) benchmark::DoNotOptimize(adapt(net, w, x, y, inner, false).weights.back().sum().item<float>());
}

// What appearance matching (appearance_gamma > 0, the default) adds to adaptation: the backbone
// features of the support's eight turned and mirrored views and their target cells.
void AppearanceExemplars(benchmark::State& state, const std::string& backbone) {
  learning::setTorchThreads(threads());
  const int shots = int(state.range(0));
  torch::manual_seed(0);
  Network net(config(backbone));
  const auto w = net.initialWeights();
  const PrimitiveLayout l = LabelGeometry{}.layout;
  const PrimitiveChannels layout{net.config().branches, l.orientations, l.widths};
  const torch::Tensor x = torch::rand({shots, 4, 448, 448});
  const torch::Tensor y = supportLabels(shots);
  torch::NoGradGuard g;
  for (auto _ : state) {
    const auto [vx, vy] = dihedralViews(x, y, layout);
    benchmark::DoNotOptimize(targetExemplars(net.features(vx, w), vy, layout).back().sum().item<float>());
  }
}

// The eight-view prediction with each view's maps weighted by appearance matching against the
// exemplars of five support images (the policy's default).
void PredictDihedralAppearance(benchmark::State& state, const std::string& backbone) {
  learning::setTorchThreads(threads());
  torch::manual_seed(0);
  Network net(config(backbone));
  const auto w = net.initialWeights();
  const PrimitiveLayout l = LabelGeometry{}.layout;
  const PrimitiveChannels layout{net.config().branches, l.orientations, l.widths};
  torch::NoGradGuard g;
  const auto [vx, vy] = dihedralViews(torch::rand({5, 4, 448, 448}), supportLabels(5), layout);
  const auto exemplars = targetExemplars(net.features(vx, w), vy, layout);
  const torch::Tensor x = torch::rand({1, 4, 448, 448});
  const auto once = [&](const torch::Tensor& in) {
    const torch::Tensor f = net.features(in, w);
    const torch::Tensor p = torch::sigmoid(net.head(f, w));
    const torch::Tensor weights = appearanceWeights(f, exemplars, 32.0);
    return (p.view({p.size(0), layout.branches, -1, p.size(2), p.size(3)}) * weights.unsqueeze(2)).view(p.sizes());
  };
  for (auto _ : state) benchmark::DoNotOptimize(dihedralAverage(x, layout, once, true).sum().item<float>());
}

void MetaStep(benchmark::State& state, const std::string& backbone, bool second_order) {
  learning::setTorchThreads(threads());
  torch::manual_seed(0);
  Network net(config(backbone));
  auto w = net.initialWeights();
  for (auto& t : w) t.requires_grad_(true);
  const torch::Tensor sx = torch::rand({1, 4, 448, 448}), qx = torch::rand({4, 4, 448, 448});
  const torch::Tensor sy = supportLabels(1), qy = supportLabels(4);
  InnerLoop inner;
  for (auto _ : state) {
    const TaskLoss tl = taskLoss(net, w, sx, sy, qx, qy, inner, LossWeights{}, second_order);
    const auto g = torch::autograd::grad({tl.meta_loss}, w, {}, false, false, true);
    benchmark::DoNotOptimize(g.back().sum().item<float>());
  }
}

}  // namespace

BENCHMARK_CAPTURE(Predict, compact, std::string("compact"))->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(PredictDihedral, compact, std::string("compact"))->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(Adapt, compact, std::string("compact"))->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(AppearanceExemplars, compact, std::string("compact"))->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(PredictDihedralAppearance, compact, std::string("compact"))->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(MetaStep, compact_second_order, std::string("compact"), true)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(MetaStep, compact_first_order, std::string("compact"), false)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(Predict, resnet50_40, std::string("resnet50_40"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(Adapt, resnet50_40, std::string("resnet50_40"))->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
