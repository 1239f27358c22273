// Appearance matching: the unit features of each branch's target cells, the weights
// ((1 + best cosine) / 2)^gamma they give a query's cells, and the policy's use of them.
#include "appearance_match.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <tuple>

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include "fewgrasp/core/error.h"
#include "flat_image.h"
#include "igml_policy.h"

namespace fewgrasp::igml {
namespace {

const PrimitiveChannels kLayout{2, 6, 3};  // 18 label channels: o1 0-8, o2 9-17

TEST(AppearanceMatch, ExemplarsAreTheUnitFeaturesOfEachBranchsTargetCells) {
  torch::Tensor f = torch::zeros({1, 3, 4, 4});
  f[0][0][0][0] = 5.0;   // o1's target cell
  f[0][1][3][3] = 0.5;   // o2's first target cell
  f[0][2][3][2] = 2.0;   // o2's second
  f[0][2][1][1] = 9.0;   // not a target cell of either branch
  torch::Tensor y = torch::zeros({1, 18, 4, 4});
  y[0][2][0][0] = 1.0;
  y[0][9 + 0][3][3] = 1.0;
  y[0][9 + 5][3][2] = 1.0;
  y[0][9 + 6][1][1] = 1.0;  // a width map alone does not make a target cell
  y[0][3][1][1] = -1.0;     // nor does the other target's -1
  const auto e = targetExemplars(f, y, kLayout);
  ASSERT_EQ(e.size(), 2u);
  ASSERT_EQ(e[0].sizes(), (torch::IntArrayRef{1, 3}));
  ASSERT_EQ(e[1].sizes(), (torch::IntArrayRef{2, 3}));
  EXPECT_TRUE(torch::allclose(e[0][0], torch::tensor({1.0f, 0.0f, 0.0f})));
  // Row-major order of the cells: (3, 2) before (3, 3).
  EXPECT_TRUE(torch::allclose(e[1][0], torch::tensor({0.0f, 0.0f, 1.0f})));
  EXPECT_TRUE(torch::allclose(e[1][1], torch::tensor({0.0f, 1.0f, 0.0f})));
}

TEST(AppearanceMatch, WeightIsTheBestMatchNotTheMean) {
  torch::Tensor q = torch::zeros({1, 2, 1, 3});
  q[0][0][0][0] = 3.0;   // along the first exemplar: cos 1 (0.71 to the exemplars' mean)
  q[0][1][0][1] = 0.1;   // along the second: cos 1
  q[0][0][0][2] = -2.0;  // opposite the first, orthogonal to the second: best cos 0
  const std::vector<torch::Tensor> e{torch::tensor({{1.0f, 0.0f}, {0.0f, 1.0f}})};
  const torch::Tensor w = appearanceWeights(q, e, 3.0);
  ASSERT_EQ(w.sizes(), (torch::IntArrayRef{1, 1, 1, 3}));
  EXPECT_NEAR(w[0][0][0][0].item<float>(), 1.0f, 1e-6);
  EXPECT_NEAR(w[0][0][0][1].item<float>(), 1.0f, 1e-6);
  EXPECT_NEAR(w[0][0][0][2].item<float>(), 0.125f, 1e-6);  // (1/2)^3
  EXPECT_TRUE(torch::all(appearanceWeights(q, e, 0.0) == 1.0).item<bool>());
}

TEST(AppearanceMatch, OtherPartsAreTheTargetsMaskCellsTwoOrMoreCellsFromThePoint) {
  torch::Tensor f = torch::rand({1, 3, 6, 6}) + 0.1;
  torch::Tensor y = torch::zeros({1, 18, 6, 6});
  y[0][1][2][2] = 1.0;  // o1's target cell at (2, 2)
  torch::Tensor masks = torch::zeros({1, 2, 6, 6});
  masks[0][0].narrow(0, 1, 4).narrow(1, 1, 5).fill_(1.0);  // o1 covers rows 1-4, columns 1-5
  const auto other = otherPartExemplars(f, y, masks, kLayout);
  ASSERT_EQ(other.size(), 2u);
  // 20 mask cells, of which rows 1-4 x columns 1-4 (the 5 x 5 around (2, 2)) are near: 4 left.
  EXPECT_EQ(other[0].size(0), 4);
  EXPECT_EQ(other[1].size(0), 0) << "o2 has no mask";
  EXPECT_THROW(otherPartExemplars(f, y, masks.narrow(1, 0, 1), kLayout), UsageError);
}

TEST(AppearanceMatch, PartContrastPrefersTheDemonstratedPartOverTheObjectsOtherParts) {
  // Two cells equally close to the demonstrated part's feature (cos 0.8); the second is also
  // close to another part of the object (cos 0.99), so part contrast ranks the first higher.
  const float s = std::sqrt(1.0f - 0.64f);
  torch::Tensor q = torch::zeros({1, 3, 1, 2});
  q[0][0][0][0] = 0.8f;
  q[0][1][0][0] = s;
  q[0][0][0][1] = 0.8f;
  q[0][2][0][1] = s;
  const std::vector<torch::Tensor> e{torch::tensor({{1.0f, 0.0f, 0.0f}})};
  const std::vector<torch::Tensor> other{torch::tensor({{0.7f, 0.0f, 0.71414f}})};
  const torch::Tensor plain = appearanceWeights(q, e, AppearanceMatching{8.0, 0.0}, other);
  EXPECT_NEAR(plain[0][0][0][0].item<float>(), plain[0][0][0][1].item<float>(), 1e-6) << "no contrast: a tie";
  const torch::Tensor w = appearanceWeights(q, e, AppearanceMatching{8.0, 20.0}, other);
  EXPECT_NEAR(w[0][0][0][0].item<float>(), 1.0f, 1e-6) << "the best cell still weighs 1";
  EXPECT_LT(w[0][0][0][1].item<float>(), 0.5f * w[0][0][0][0].item<float>());
  EXPECT_THROW(appearanceWeights(q, e, AppearanceMatching{8.0, 20.0}, {other[0], other[0]}), UsageError);
}

TEST(AppearanceMatch, EachImagesBestMatchingCellWeighsOne) {
  // Two query images: the first has a cell along the exemplar (cos 1), the second's best cell
  // is at 60 degrees (cos 0.5) and its other cell orthogonal (cos 0).
  torch::Tensor q = torch::zeros({2, 2, 1, 2});
  q[0][0][0][0] = 1.0;
  q[0][1][0][1] = 1.0;
  q[1][0][0][0] = 0.5;
  q[1][1][0][0] = float(std::sqrt(0.75));
  q[1][1][0][1] = 2.0;
  const std::vector<torch::Tensor> e{torch::tensor({{1.0f, 0.0f}})};
  const torch::Tensor w = appearanceWeights(q, e, 2.0);
  EXPECT_NEAR(w[0][0][0][0].item<float>(), 1.0f, 1e-6);
  EXPECT_NEAR(w[0][0][0][1].item<float>(), 0.25f, 1e-6);          // ((1 + 0) / (1 + 1))^2
  EXPECT_NEAR(w[1][0][0][0].item<float>(), 1.0f, 1e-6);           // the second image's best
  EXPECT_NEAR(w[1][0][0][1].item<float>(), 1.0f / 2.25f, 1e-6);   // ((1 + 0) / (1 + 0.5))^2
}

TEST(AppearanceMatch, BranchWithoutTargetCellsWeighsOne) {
  torch::Tensor f = torch::rand({2, 3, 4, 4}) + 0.1;
  torch::Tensor y = torch::zeros({2, 18, 4, 4});
  y[1][4][2][2] = 1.0;  // o1 in the second image only; o2 nowhere
  const auto e = targetExemplars(f, y, kLayout);
  EXPECT_EQ(e[1].size(0), 0);
  const torch::Tensor w = appearanceWeights(f, e, 8.0);
  ASSERT_EQ(w.sizes(), (torch::IntArrayRef{2, 2, 4, 4}));
  EXPECT_TRUE(torch::all(w.select(1, 1) == 1.0).item<bool>());
  EXPECT_LT(w.select(1, 0).min().item<float>(), 1.0f);
}

TEST(AppearanceMatch, RejectsShapesThatDisagree) {
  EXPECT_THROW(targetExemplars(torch::zeros({1, 3, 4, 4}), torch::zeros({1, 9, 4, 4}), kLayout), UsageError);
  EXPECT_THROW(appearanceWeights(torch::zeros({1, 3, 4, 4}), {torch::zeros({2, 4})}, 1.0), UsageError);
}

// A textured picture, so that cells differ in their features.
RgbdImage texturedImage(std::uint64_t seed = 7) {
  RgbdImage im = test::flatImage(448, 500, 0.6f, cv::Scalar::all(0));
  cv::RNG rng(seed);
  rng.fill(im.rgb, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
  rng.fill(im.depth, cv::RNG::UNIFORM, cv::Scalar(0.5), cv::Scalar(0.7));
  return im;
}

// One textured support image whose o1 target is at the centre of cell (row 14, column 6); no o2.
SupportSet oneTargetSupport() {
  SupportExample ex;
  ex.image = texturedImage();
  DemonstratedGrasp g;
  g.grasp.x = 104;
  g.grasp.y = 232;
  g.grasp.angle_deg = 30;
  g.grasp.width_px = 40;
  ex.targets = {g, std::nullopt};
  SupportSet support;
  support.examples.push_back(ex);
  return support;
}

plugin::Params tinyPolicy(double gamma) {
  plugin::Params p = plugin::Params::defaults(IgmlPolicy::schema(Variant::P));
  p.set("compact_channels", std::vector<std::int64_t>{4, 4, 8, 8});
  p.set("head_channels", std::int64_t(4));
  p.set("appearance_gamma", gamma);
  return p;
}

// Predicting the support image itself, with the eight views: each view's target cell is one of
// the exemplars, so the map there is left as it is; elsewhere it can only fall.
TEST(AppearanceMatch, PolicyKeepsTheDemonstratedCellAndLowersTheRest) {
  const SupportSet support = oneTargetSupport();
  const SupportExample& ex = support.examples[0];

  IgmlPolicy plain(tinyPolicy(0.0), Variant::P), matched(tinyPolicy(16.0), Variant::P);
  plain.adapt(support);
  matched.adapt(support);
  const GraspMaps a = plain.predict(ex.image), b = matched.predict(ex.image);
  ASSERT_EQ(a.branches.size(), 2u);
  bool lowered = false;
  for (std::size_t c = 0; c < a.branches[0].size(); ++c) {
    const cv::Mat& pa = a.branches[0][c];
    const cv::Mat& pb = b.branches[0][c];
    EXPECT_NEAR(pb.at<float>(14, 6), pa.at<float>(14, 6), 1e-4 * pa.at<float>(14, 6) + 1e-7) << "channel " << c;
    for (int r = 0; r < pa.rows; ++r)
      for (int col = 0; col < pa.cols; ++col) {
        EXPECT_LE(pb.at<float>(r, col), pa.at<float>(r, col) * (1 + 1e-4f) + 1e-7f);
        lowered = lowered || pb.at<float>(r, col) < 0.9f * pa.at<float>(r, col);
      }
  }
  EXPECT_TRUE(lowered) << "no cell was down-weighted";
  // o2 has no target in the support set: its maps are not weighted.
  EXPECT_LT(cv::norm(a.branches[1][0], b.branches[1][0], cv::NORM_INF), 1e-6);
}

// A head that says 0.5 everywhere (its last convolution zeroed, no adaptation step), and a
// query that shares nothing with the support: each view's best-matching cell lies elsewhere, so
// the views' mean weight stays below 1 everywhere. Dividing by its largest value gives that cell
// the confidence one view gives (0.5) and leaves every other cell below it.
// A batch of queries gives each the maps it gets alone: with the eight views and matching (one
// batch of 8N views), without either, and with batch statistics (then image by image).
TEST(AppearanceMatch, PredictingABatchGivesEachImageItsOwnMaps) {
  const SupportSet support = oneTargetSupport();
  const RgbdImage q1 = texturedImage(11), q2 = texturedImage(12), q3 = support.examples[0].image;
  for (const auto& [gamma, tta, norm] : {std::tuple<double, const char*, const char*>{16.0, "dihedral", "none"},
                                         {0.0, "none", "none"},
                                         {16.0, "dihedral", "batch"}}) {
    plugin::Params p = tinyPolicy(gamma);
    p.set("test_time_augmentation", std::string(tta));
    p.set("norm", std::string(norm));
    IgmlPolicy policy(p, Variant::P);
    policy.adapt(support);
    const std::vector<GraspMaps> batch = policy.predictBatch({&q1, &q2, &q3});
    ASSERT_EQ(batch.size(), 3u);
    const RgbdImage* alone[] = {&q1, &q2, &q3};
    for (std::size_t i = 0; i < 3; ++i) {
      const GraspMaps one = policy.predict(*alone[i]);
      ASSERT_EQ(batch[i].branches.size(), one.branches.size());
      for (std::size_t b = 0; b < one.branches.size(); ++b)
        for (std::size_t c = 0; c < one.branches[b].size(); ++c)
          EXPECT_LT(cv::norm(batch[i].branches[b][c], one.branches[b][c], cv::NORM_INF), 1e-5)
              << "gamma " << gamma << ", " << tta << ", norm " << norm << ": image " << i << " branch " << b
              << " channel " << c;
    }
    // The images differ, so a batch that mixed them up would show.
    EXPECT_GT(cv::norm(batch[0].branches[0][0], batch[1].branches[0][0], cv::NORM_INF), 1e-6);
  }
}

TEST(AppearanceMatch, PolicyGivesTheBestMeanMatchTheConfidenceOfOneView) {
  const SupportSet support = oneTargetSupport();

  plugin::Params p = tinyPolicy(16.0);
  p.set("inner_steps", std::int64_t(0));
  IgmlPolicy policy(p, Variant::P);
  auto& theta = policy.metaWeights();
  const auto& info = policy.network().params();
  ASSERT_EQ(info.back().name, "head.conv2.bias");
  ASSERT_EQ(info[info.size() - 2].name, "head.conv2.weight");
  theta.back().zero_();
  theta[theta.size() - 2].zero_();
  policy.adapt(support);

  const GraspMaps maps = policy.predict(texturedImage(11));
  for (std::size_t c = 0; c < maps.branches[0].size(); ++c) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(maps.branches[0][c], &lo, &hi);
    EXPECT_NEAR(hi, 0.5, 1e-5) << "channel " << c;
    EXPECT_LT(lo, 0.45) << "channel " << c << ": no cell was down-weighted";
  }
  // o2 has no target in the support set: 0.5 everywhere, unweighted.
  double lo = 0, hi = 0;
  cv::minMaxLoc(maps.branches[1][0], &lo, &hi);
  EXPECT_NEAR(lo, 0.5, 1e-6);
  EXPECT_NEAR(hi, 0.5, 1e-6);
}

}  // namespace
}  // namespace fewgrasp::igml
