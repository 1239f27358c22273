// GR-ConvNet3: architecture size, input and target tensors, checkpoints, predicted maps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "fewgrasp/core/error.h"
#include "grconvnet_input.h"
#include "grconvnet_network.h"
#include "grconvnet_policy.h"
#include "flat_image.h"

namespace fewgrasp::grconvnet {
namespace {

RgbdImage syntheticImage(int size) {
  RgbdImage im = test::flatImage(size, 600, 0.6f, cv::Scalar(90, 120, 150));
  cv::Mat roi = im.depth(cv::Rect(size / 3, size / 3, size / 4, size / 6));
  roi.setTo(0.55f);  // a box standing 5 cm proud of the table
  im.rgb(cv::Rect(size / 3, size / 3, size / 4, size / 6)).setTo(cv::Scalar(200, 30, 30));
  return im;
}

TEST(GrConvNetNetwork, HasThePublishedParameterCounts) {
  Network rgbd32(NetworkOptions{4, 32, 0.1});
  EXPECT_EQ(parameterCount(*rgbd32), 1900900);
  Network rgbd16(NetworkOptions{4, 16, 0.1});
  EXPECT_EQ(parameterCount(*rgbd16), 479156);
}

TEST(GrConvNetNetwork, MapsHaveTheInputSize) {
  torch::manual_seed(1);
  Network net(NetworkOptions{4, 8, 0.1});
  net->eval();
  torch::NoGradGuard g;
  const NetworkOutput out = net->forward(torch::randn({2, 4, 224, 224}));
  for (const torch::Tensor* t : {&out.quality, &out.cos2, &out.sin2, &out.width}) {
    EXPECT_EQ(t->sizes(), (std::vector<std::int64_t>{2, 1, 224, 224}));
  }
}

TEST(GrConvNetInput, PutsDepthFirstThenRgbWithMeansRemoved) {
  const RgbdImage im = syntheticImage(448);
  const torch::Tensor t = inputTensor(im, 224);
  ASSERT_EQ(t.sizes(), (std::vector<std::int64_t>{4, 224, 224}));
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(t[c].mean().item<float>(), 0.0f, 1e-4) << "channel " << c;
  // The box is nearer than the table: lower depth; and redder than the background.
  const int bu = 448 / 3 / 2 + 10, bv = 448 / 3 / 2 + 5;
  EXPECT_LT(t[0][bv][bu].item<float>(), t[0][5][5].item<float>());
  EXPECT_GT(t[1][bv][bu].item<float>(), t[1][5][5].item<float>());
  EXPECT_LT(t[2][bv][bu].item<float>(), t[2][5][5].item<float>());
}

TEST(GrConvNetInput, FillsMissingDepthWithTheMean) {
  RgbdImage im = syntheticImage(224);
  im.depth.setTo(0.6f);
  im.depth(cv::Rect(0, 0, 20, 20)).setTo(0.0f);
  const torch::Tensor t = inputTensor(im, 224);
  EXPECT_NEAR(t[0].abs().max().item<float>(), 0.0f, 1e-5);
}

TEST(GrConvNetTargets, DrawTheMiddleThirdWithAngleAndWidth) {
  PlanarGrasp g;
  g.x = 200;
  g.y = 240;
  g.angle_deg = 30;
  g.width_px = 90;  // middle third: +-15 image px along the closing direction
  TargetOptions o;
  const torch::Tensor t = targetTensor({g}, cv::Size(448, 448), o);
  const auto at = [&](int c, double u, double v) {  // image pixel -> map cell
    return t[c][int(std::lround((v + 0.5) * 0.5 - 0.5))][int(std::lround((u + 0.5) * 0.5 - 0.5))]
        .item<float>();
  };
  EXPECT_FLOAT_EQ(at(0, 200, 240), 1.0f);
  EXPECT_NEAR(at(1, 200, 240), std::cos(M_PI / 3), 1e-6);
  EXPECT_NEAR(at(2, 200, 240), std::sin(M_PI / 3), 1e-6);
  EXPECT_NEAR(at(3, 200, 240), 90.0 / 150.0, 1e-6);
  // 10 px along the closing direction (counter-clockwise as seen: -v) is inside,
  // 30 px along it is outside the middle third; 20 px across (jaw half 22.5) is inside.
  const double a = M_PI / 6;
  EXPECT_FLOAT_EQ(at(0, 200 + 10 * std::cos(a), 240 - 10 * std::sin(a)), 1.0f);
  EXPECT_FLOAT_EQ(at(0, 200 + 30 * std::cos(a), 240 - 30 * std::sin(a)), 0.0f);
  EXPECT_FLOAT_EQ(at(0, 200 + 18 * std::sin(a), 240 + 18 * std::cos(a)), 1.0f);
  EXPECT_FLOAT_EQ(at(0, 20, 20), 0.0f);
  EXPECT_FLOAT_EQ(at(3, 20, 20), 0.0f);
}

plugin::Params smallParams() {
  plugin::Params p = plugin::Params::defaults(GrConvNetPolicy::schema());
  p.set("channels", std::int64_t(8));
  p.set("input_size", std::int64_t(64));
  p.set("seed", std::int64_t(3));
  return p;
}

TEST(GrConvNetPolicy, PredictsOneIndiscriminateBranchCoveringTheImage) {
  GrConvNetPolicy policy(smallParams());
  EXPECT_FALSE(policy.info().needs_support);
  EXPECT_EQ(policy.info().encoding, MapEncoding::QualityAngleWidth);
  const GraspMaps maps = policy.predict(syntheticImage(128));
  EXPECT_NO_THROW(maps.validate());
  ASSERT_EQ(maps.branches.size(), 1u);
  EXPECT_EQ(maps.rows(), 64);
  EXPECT_EQ(maps.image_size, cv::Size(128, 128));
  EXPECT_DOUBLE_EQ(maps.cellWidthPx(), 2.0);
}

TEST(GrConvNetPolicy, CheckpointRoundTripGivesIdenticalMaps) {
  const auto dir = std::filesystem::temp_directory_path() / "fewgrasp_grconvnet_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "net.pt";
  GrConvNetPolicy a(smallParams());
  a.saveCheckpoint(file);
  plugin::Params p = smallParams();
  p.set("seed", std::int64_t(99));  // different initial weights, overwritten by the file
  p.set("checkpoint", file.string());
  GrConvNetPolicy b(p);
  const RgbdImage im = syntheticImage(64);
  const GraspMaps ma = a.predict(im), mb = b.predict(im);
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(cv::norm(ma.branches[0][c], mb.branches[0][c], cv::NORM_INF), 0.0) << "channel " << c;

  p.set("channels", std::int64_t(16));
  try {
    GrConvNetPolicy wrong(p);
    FAIL() << "a checkpoint for another channel count must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("channels = '8'"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(GrConvNetPolicy, MissingCheckpointNamesTheFile) {
  plugin::Params p = smallParams();
  p.set("checkpoint", std::string("/nonexistent/grconvnet.pt"));
  try {
    GrConvNetPolicy policy(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/grconvnet.pt"), std::string::npos);
  }
}

}  // namespace
}  // namespace fewgrasp::grconvnet
