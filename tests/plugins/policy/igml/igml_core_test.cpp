// IGML internals: loss values, labels, network shapes, inner-loop gradients, MAML meta-gradients.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/autograd.h>
#include <torch/utils.h>

#include "labels.h"
#include "loss.h"
#include "maml.h"
#include "network.h"

using namespace fewgrasp;
using namespace fewgrasp::igml;

namespace {

/// A tiny compact network: 32 x 32 input gives 2 x 2 maps.
NetworkConfig tinyConfig() {
  NetworkConfig c;
  c.compact_channels = {2, 3, 3, 4};
  c.head_channels = 3;
  return c;
}

std::vector<torch::Tensor> toDouble(const std::vector<torch::Tensor>& w) {
  std::vector<torch::Tensor> out;
  for (const auto& t : w) out.push_back(t.to(torch::kFloat64).detach().requires_grad_(true));
  return out;
}

}  // namespace

TEST(FocalLoss, MatchesHandComputedValuesAtHalfConfidence) {
  // z = 0 gives ŷ = 1/2: every term is weight * (1/2)^2 * log 2.
  const LossWeights w{1.0, 9.0, 3.0};
  const double l2 = std::log(2.0);
  const torch::Tensor z = torch::zeros({3}, torch::kFloat64);
  const torch::Tensor y = torch::tensor({1.0, 0.0, -1.0}, torch::kFloat64);
  const double expected = (9.0 * 0.25 * l2 + 1.0 * 0.25 * l2 + 3.0 * 0.25 * l2) / 3.0;
  EXPECT_NEAR(focalLoss(z, y, w).item<double>(), expected, 1e-12);
}

TEST(FocalLoss, MatchesHandComputedValuesAtOtherConfidences) {
  // z = ln 3 gives ŷ = 3/4. Positive: 9 (1/4)^2 (-log 3/4); background: (3/4)^2 (-log 1/4).
  const LossWeights w{1.0, 9.0, 9.0};
  const torch::Tensor z = torch::full({2}, std::log(3.0), torch::kFloat64);
  const double pos = 9.0 * 0.0625 * -std::log(0.75), bg = 0.5625 * -std::log(0.25);
  EXPECT_NEAR(focalLoss(z, torch::tensor({1.0, 0.0}, torch::kFloat64), w).item<double>(), (pos + bg) / 2, 1e-12);
}

TEST(FocalLoss, ZeroWeightIgnoresThatLabel) {
  const LossWeights p_only{0.0, 9.0, 0.0};  // IGML-P's adaptive loss
  const torch::Tensor z = torch::tensor({2.0, -1.0, 3.0}, torch::kFloat64);
  const torch::Tensor y = torch::tensor({0.0, 0.0, -1.0}, torch::kFloat64);
  EXPECT_EQ(focalLoss(z, y, p_only).item<double>(), 0.0);
}

TEST(FocalLoss, StaysFiniteForExtremeLogitsInFloat32) {
  const torch::Tensor z = torch::tensor({-200.0f, 200.0f, -200.0f, 200.0f});
  const torch::Tensor y = torch::tensor({1.0f, 0.0f, 0.0f, 1.0f});
  const torch::Tensor zz = z.clone().requires_grad_(true);
  const torch::Tensor l = focalLoss(zz, y, {});
  EXPECT_TRUE(std::isfinite(l.item<float>()));
  // Confidently wrong: loss ~ weight * |z| per element; confidently right: ~0.
  EXPECT_NEAR(l.item<float>(), (9.0f * 200.0f + 1.0f * 200.0f) / 4.0f, 1.0f);
  l.backward();
  EXPECT_TRUE(torch::isfinite(zz.grad()).all().item<bool>());
}

TEST(Labels, OrientationBinsWidthClassesAndCells) {
  LabelGeometry g;
  EXPECT_EQ(orientationBins(61, g), (std::vector<int>{2}));
  EXPECT_EQ(orientationBins(15, g), (std::vector<int>{0, 1}));   // midway: both
  EXPECT_EQ(orientationBins(178, g), (std::vector<int>{0}));     // wraps to 0 degrees
  EXPECT_EQ(widthClass(30, g), 0);
  EXPECT_EQ(widthClass(70, g), 1);
  EXPECT_EQ(widthClass(140, g), 2);
  EXPECT_EQ(widthClass(5, g), 0);
  // Point at the centre of cell (row 2, col 3): only that cell.
  EXPECT_EQ(labelCells(3.5 * 16, 2.5 * 16, 28, 28, g).size(), 1u);
  // Point near the edge shared with the cell to the right: that neighbour too.
  const auto cells = labelCells(3.95 * 16, 2.5 * 16, 28, 28, g);
  EXPECT_EQ(cells.size(), 2u);
}

TEST(Labels, OwnTargetIsOneOtherTargetIsMinusOneInEachBranch) {
  LabelGeometry g;
  PlanarGrasp a;  // o1 at cell (1, 1), 90 degrees, 64 px
  a.x = 24; a.y = 24; a.angle_deg = 90; a.width_px = 64;
  PlanarGrasp b;  // o2 at cell (0, 3), 0 degrees, 32 px
  b.x = 56; b.y = 8; b.angle_deg = 0; b.width_px = 32;
  const torch::Tensor y = makeLabels({BranchLabel{{a}}, BranchLabel{{b}}}, cv::Size(64, 64), g);
  ASSERT_EQ(y.sizes(), (std::vector<int64_t>{18, 4, 4}));
  // o1 branch: bin 3 (90°) and width class 1 are 1 at o1; other channels there 0; o2 is -1.
  EXPECT_EQ(y[3][1][1].item<float>(), 1.0f);
  EXPECT_EQ(y[6 + 1][1][1].item<float>(), 1.0f);
  EXPECT_EQ(y[0][1][1].item<float>(), 0.0f);
  for (int c = 0; c < 9; ++c) EXPECT_EQ(y[c][0][3].item<float>(), -1.0f);
  // o2 branch: bin 0 and width class 0 at o2; o1 is -1.
  EXPECT_EQ(y[9 + 0][0][3].item<float>(), 1.0f);
  EXPECT_EQ(y[9 + 6][0][3].item<float>(), 1.0f);
  EXPECT_EQ(y[9 + 3][1][1].item<float>(), -1.0f);
  EXPECT_EQ(y.abs().sum().item<float>(), 2 + 9 + 2 + 9);
}

TEST(Labels, LocationOnlyDemonstrationMarksEveryChannel) {
  PlanarGrasp a;
  a.x = 8; a.y = 8;
  const torch::Tensor y = makeLabels({BranchLabel{{a}, false}, std::nullopt}, cv::Size(32, 32), LabelGeometry{});
  for (int c = 0; c < 9; ++c) EXPECT_EQ(y[c][0][0].item<float>(), 1.0f);
  EXPECT_EQ(y.slice(0, 0, 9).sum().item<float>(), 9.0f);    // nothing else in o1's branch
  // o2 is absent; its branch still marks o1 as the other object (-1 in every channel).
  EXPECT_EQ(y.slice(0, 9).sum().item<float>(), -9.0f);
}

TEST(Network, CompactGives18MapsAtStride16) {
  NetworkConfig c;  // default compact, RGB-D, two branches
  torch::manual_seed(0);
  Network net(c);
  const auto w = net.initialWeights();
  torch::NoGradGuard g;
  const torch::Tensor out = net.forward(torch::rand({1, 4, 448, 448}), w);
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{1, 18, 28, 28}));
  c.branches = 1;
  EXPECT_EQ(Network(c).forward(torch::rand({1, 4, 64, 64}), Network(c).initialWeights()).size(1), 9);
}

TEST(Network, ResNet50Has40MainConvolutionsAndStride16) {
  NetworkConfig c;
  c.backbone = "resnet50_40";
  c.norm = Norm::Batch;
  c.head_channels = 256;
  Network net(c);
  int main_convs = 0, projections = 0;
  for (const auto& p : net.params()) {
    const bool weight = p.name.size() > 7 && p.name.substr(p.name.size() - 7) == ".weight";
    if (!weight || p.head) continue;
    (p.name.find(".proj.") != std::string::npos ? projections : main_convs) += 1;
  }
  EXPECT_EQ(main_convs, 40);
  EXPECT_EQ(projections, 13);
  // About 2.4 M parameters in the head (3x3 1024->256 and 1x1 256->18), as the authors had.
  EXPECT_NEAR(double(net.parameterCount(true)), 2.364e6, 0.01e6);
  torch::manual_seed(0);
  torch::NoGradGuard g;
  EXPECT_EQ(net.forward(torch::rand({2, 4, 64, 64}), net.initialWeights()).sizes(),
            (std::vector<int64_t>{2, 18, 4, 4}));
}

TEST(Network, RejectsBadConfigurationWithTheField) {
  NetworkConfig c;
  c.compact_channels = {8, 8};
  try {
    Network n(c);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("compact_channels"));
  }
}

TEST(InnerLoop, GradientMatchesFiniteDifferences) {
  torch::manual_seed(3);
  Network net(tinyConfig());
  auto theta = toDouble(net.initialWeights());
  const torch::Tensor x = torch::rand({2, 4, 32, 32}, torch::kFloat64);
  const torch::Tensor y = torch::randint(-1, 2, {2, 18, 2, 2}, torch::kFloat64);
  const LossWeights lw{0.5, 9.0, 2.0};
  const auto head = net.headIndices();
  const torch::Tensor loss = focalLoss(net.forward(x, theta), y, lw);
  // The two head convolutions' weights (head[1] and head[3] are their biases).
  const std::size_t probes[2] = {head[0], head[2]};
  const auto grads = torch::autograd::grad({loss}, {theta[probes[0]], theta[probes[1]]});
  const double h = 1e-6;
  for (int k = 0; k < 2; ++k)
    for (int64_t e : {int64_t(0), int64_t(5)}) {
      const std::size_t i = probes[k];
      auto plus = theta, minus = theta;
      plus[i] = theta[i].detach().clone();
      minus[i] = theta[i].detach().clone();
      plus[i].view(-1)[e] += h;
      minus[i].view(-1)[e] -= h;
      torch::NoGradGuard g;
      const double fd =
          (focalLoss(net.forward(x, plus), y, lw).item<double>() - focalLoss(net.forward(x, minus), y, lw).item<double>()) /
          (2 * h);
      EXPECT_NEAR(grads[k].view(-1)[e].item<double>(), fd, 1e-7 + 1e-5 * std::abs(fd));
    }
}

TEST(Maml, SecondOrderMetaGradientMatchesFiniteDifferencesAndDiffersFromFirstOrder) {
  torch::manual_seed(5);
  Network net(tinyConfig());
  auto theta = toDouble(net.initialWeights());
  const torch::Tensor sx = torch::rand({1, 4, 32, 32}, torch::kFloat64), qx = torch::rand({2, 4, 32, 32}, torch::kFloat64);
  const torch::Tensor sy = torch::randint(0, 2, {1, 18, 2, 2}, torch::kFloat64);
  const torch::Tensor qy = torch::randint(-1, 2, {2, 18, 2, 2}, torch::kFloat64);
  InnerLoop inner;
  inner.lr = 0.5;
  inner.loss = {0.3, 9.0, 0.0};
  const LossWeights meta{1, 9, 9};
  const auto head = net.headIndices();
  const std::size_t probe = head[0];   // first head convolution's weight
  auto metaGrad = [&](bool second) {
    const TaskLoss tl = taskLoss(net, theta, sx, sy, qx, qy, inner, meta, second);
    return torch::autograd::grad({tl.meta_loss}, {theta[probe], theta[0]})[0].detach();
  };
  const torch::Tensor g2 = metaGrad(true), g1 = metaGrad(false);
  // The objective L_q(θ - η ∇L_s(θ)) by finite differences, element 0 of the probe tensor.
  auto objective = [&](const std::vector<torch::Tensor>& t) {
    const Adaptation a = adapt(net, t, sx, sy, inner, /*create_graph=*/false);
    torch::NoGradGuard g;
    return focalLoss(net.forward(qx, a.weights), qy, meta).item<double>();
  };
  const double h = 1e-6;
  for (int64_t e : {int64_t(0), int64_t(7)}) {
    auto plus = theta, minus = theta;
    plus[probe] = theta[probe].detach().clone();
    minus[probe] = theta[probe].detach().clone();
    plus[probe].view(-1)[e] += h;
    minus[probe].view(-1)[e] -= h;
    const double fd = (objective(plus) - objective(minus)) / (2 * h);
    EXPECT_NEAR(g2.view(-1)[e].item<double>(), fd, 1e-7 + 1e-4 * std::abs(fd));
  }
  // First order drops the Hessian term: the gradients differ clearly.
  EXPECT_GT((g2 - g1).norm().item<double>(), 1e-3 * g2.norm().item<double>());
  // ...and first order is the query gradient at φ.
  const Adaptation a = adapt(net, theta, sx, sy, inner, false);
  auto phi = a.weights;
  phi[probe] = phi[probe].detach().requires_grad_(true);
  const torch::Tensor lq = focalLoss(net.forward(qx, phi), qy, meta);
  const torch::Tensor gq = torch::autograd::grad({lq}, {phi[probe]})[0];
  EXPECT_TRUE(torch::allclose(g1, gq, 1e-9, 1e-12));
}

TEST(Maml, LearnedRatesReceiveAMetaGradient) {
  torch::manual_seed(6);
  Network net(tinyConfig());
  auto theta = toDouble(net.initialWeights());
  std::vector<torch::Tensor> rates;
  for (std::size_t k = 0; k < net.headIndices().size(); ++k)
    rates.push_back(torch::full({}, 0.1, torch::kFloat64).requires_grad_(true));
  const torch::Tensor x = torch::rand({1, 4, 32, 32}, torch::kFloat64);
  const torch::Tensor y = torch::randint(0, 2, {1, 18, 2, 2}, torch::kFloat64);
  for (bool second : {true, false}) {
    const TaskLoss tl = taskLoss(net, theta, x, y, x, y, InnerLoop{}, LossWeights{}, second, rates);
    const auto g = torch::autograd::grad({tl.meta_loss}, rates);
    EXPECT_NE(g[0].item<double>(), 0.0) << (second ? "second" : "first") << " order";
  }
}

TEST(Adaptation, OneStepRaisesTheDemonstratedCellAndBackgroundWeightLowersTheRest) {
  torch::manual_seed(11);
  NetworkConfig c = tinyConfig();
  c.compact_channels = {4, 8, 8, 8};
  c.head_channels = 8;
  Network net(c);
  auto theta = net.initialWeights();
  theta.back().zero_();  // start undecided (ŷ = 1/2) so that background has room to fall
  // An empty scene with one object: a bright square over the demonstrated cell (1, 2).
  torch::Tensor x = torch::zeros({1, 4, 64, 64});
  x.slice(2, 16, 32).slice(3, 32, 48).fill_(1.0);
  PlanarGrasp demo;
  demo.x = 40; demo.y = 24; demo.angle_deg = 60; demo.width_px = 32;
  const torch::Tensor y = makeLabels({BranchLabel{{demo}}, std::nullopt}, cv::Size(64, 64), LabelGeometry{})
                              .unsqueeze(0);
  const torch::Tensor background = (y[0][2] == 0);
  torch::NoGradGuard no_grad;
  const torch::Tensor before = torch::sigmoid(net.forward(x, theta))[0];
  auto adapted = [&](LossWeights w) {
    torch::AutoGradMode grad_on(true);
    InnerLoop inner;
    inner.lr = 30.0;  // as the shipped configs: the loss is a mean over all cells, so a step needs a large rate
    inner.loss = w;
    const Adaptation a = adapt(net, theta, x, y, inner, false);
    torch::NoGradGuard g;
    return torch::sigmoid(net.forward(x, a.weights))[0];
  };
  // IGML-P (positives only) and IGML-PN (negatives at 1/100) weights: the demonstrated
  // channels (bin 2 and width class 0 of branch o1) rise at the demonstrated cell. (On random
  // features a step moves every cell of a channel alike, mostly through the bias; telling the
  // demonstrated object from others is what meta-training gives the features.)
  for (const LossWeights w : {LossWeights{0.0, 9.0, 0.0}, LossWeights{0.09, 9.0, 0.0}}) {
    const torch::Tensor p = adapted(w);
    for (int ch : {2, 6})
      EXPECT_GT((p[ch][1][2] - before[ch][1][2]).item<float>(), 0.05f) << "channel " << ch << " kappa " << w.kappa;
  }
  // With background weighted as much as positives, the background of those channels falls.
  const torch::Tensor pn = adapted({9.0, 9.0, 0.0});
  for (int ch : {2, 6})
    EXPECT_LT((pn[ch] - before[ch]).masked_select(background).mean().item<float>(), -0.05f) << "channel " << ch;
}

TEST(Adam, FirstStepMovesEachParameterByTheLearningRate) {
  std::vector<torch::Tensor> p = {torch::tensor({1.0, -2.0}, torch::kFloat64)};
  Adam adam(0.1);
  adam.step(p, {torch::tensor({3.0, -0.5}, torch::kFloat64)});
  EXPECT_NEAR(p[0][0].item<double>(), 0.9, 1e-7);
  EXPECT_NEAR(p[0][1].item<double>(), -1.9, 1e-7);
  EXPECT_EQ(adam.steps(), 1);
}

TEST(Adam, GradientClippingBoundsTheJointNorm) {
  std::vector<torch::Tensor> g = {torch::tensor({3.0}), torch::tensor({4.0})};
  EXPECT_NEAR(clipGradients(g, 1.0), 5.0, 1e-6);
  EXPECT_NEAR(std::hypot(g[0].item<double>(), g[1].item<double>()), 1.0, 1e-6);
}
