// IGML speed on this machine (issue 4 targets: compact 5-shot adaptation <= 1 s, prediction
// <= 50 ms per 448 x 448 image, one pass and with the eight-view test-time augmentation; ResNet-50-40 forward and one adaptation step measured).
// PolicyAdapt / PolicyPredict time IgmlPolicy itself, as pipelines call it (appearance matching included).
// Threads: FEWGRASP_BENCH_THREADS (default 1, the setting used while others share the machine).
#include <cstdlib>

#include <benchmark/benchmark.h>
#include <torch/autograd.h>
#include <torch/utils.h>

#include "fewgrasp/learning/seed.h"
#include "dihedral_average.h"
#include "igml_policy.h"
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

// A random 448 x 448 RGB-D picture through a centred pinhole camera.
RgbdImage randomImage(int seed) {
  PinholeIntrinsics k;
  k.fx = k.fy = 500;
  k.cx = k.cy = 224;
  k.width = k.height = 448;
  RgbdImage im;
  im.camera = CameraModel(k, Eigen::Isometry3d::Identity());
  im.rgb = cv::Mat(448, 448, CV_8UC3);
  im.depth = cv::Mat(448, 448, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(im.rgb, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
  rng.fill(im.depth, cv::RNG::UNIFORM, cv::Scalar(0.5), cv::Scalar(0.7));
  return im;
}

// The policy as pipelines use it (compact, untrained weights, eight views): adapt() on a
// k-shot support set, then predict() on a query, with appearance matching at its default
// gamma of 32 (matching = 1) or off (matching = 0).
plugin::Params policyParams(bool matching) {
  plugin::Params p = plugin::Params::defaults(IgmlPolicy::schema(Variant::P));
  p.set("threads", std::int64_t(threads()));
  p.set("appearance_gamma", matching ? 32.0 : 0.0);
  return p;
}

SupportSet supportSet(int shots) {
  SupportSet s;
  for (int i = 0; i < shots; ++i) {
    SupportExample ex;
    ex.image = randomImage(i);
    DemonstratedGrasp a, b;
    a.grasp.x = 100 + 10 * i; a.grasp.y = 200; a.grasp.angle_deg = 30; a.grasp.width_px = 40;
    b.grasp.x = 300; b.grasp.y = 120 + 10 * i; b.grasp.angle_deg = 120; b.grasp.width_px = 80;
    ex.targets = {a, b};
    s.examples.push_back(ex);
  }
  return s;
}

void PolicyAdapt(benchmark::State& state) {
  IgmlPolicy policy(policyParams(state.range(1) != 0), Variant::P);
  const SupportSet support = supportSet(int(state.range(0)));
  for (auto _ : state) policy.adapt(support);
}

void PolicyPredict(benchmark::State& state) {
  IgmlPolicy policy(policyParams(state.range(0) != 0), Variant::P);
  policy.adapt(supportSet(5));
  const RgbdImage query = randomImage(99);
  for (auto _ : state) benchmark::DoNotOptimize(policy.predict(query).branches.size());
}

// predictBatch on `batch` queries at once (eight views each, matching on); the time is per image,
// so batch 1 reads as PolicyPredict/matching:1 and larger batches show what one pass saves.
void PolicyPredictBatch(benchmark::State& state) {
  IgmlPolicy policy(policyParams(true), Variant::P);
  policy.adapt(supportSet(5));
  std::vector<RgbdImage> queries;
  for (int i = 0; i < state.range(0); ++i) queries.push_back(randomImage(99 + i));
  std::vector<const RgbdImage*> batch;
  for (const auto& q : queries) batch.push_back(&q);
  for (auto _ : state) benchmark::DoNotOptimize(policy.predictBatch(batch).size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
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
// Policy level (compact): shots x appearance matching off / on; prediction after 5-shot adaptation.
BENCHMARK(PolicyAdapt)->ArgNames({"shots", "matching"})->Args({1, 0})->Args({1, 1})->Args({5, 0})->Args({5, 1})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(PolicyPredict)->ArgName("matching")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(PolicyPredictBatch)->ArgName("batch")->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(MetaStep, compact_second_order, std::string("compact"), true)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(MetaStep, compact_first_order, std::string("compact"), false)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(Predict, resnet50_40, std::string("resnet50_40"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(Adapt, resnet50_40, std::string("resnet50_40"))->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
