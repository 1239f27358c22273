// Augmentation: labels follow the image through every geometric change; colour and swaps.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/augmentation.h"
#include "test_dataset_fixture.h"

using namespace fewgrasp;
using namespace fewgrasp::dataset;

namespace {

// A 448x448 example with one bright square object and a grasp at its centre.
ExampleData squareExample(cv::Point centre, double angle) {
  ExampleData e;
  e.id = "square";
  e.image.rgb = cv::Mat(448, 448, CV_8UC3, cv::Scalar(10, 10, 10));
  e.image.depth = cv::Mat(448, 448, CV_32FC1, cv::Scalar(0.6f));
  const cv::Rect box(centre.x - 8, centre.y - 8, 17, 17);
  e.image.rgb(box).setTo(cv::Scalar(250, 250, 250));
  ObjectLabel o;
  o.object_id = "sq";
  o.branch = 0;
  o.instance = 1;
  o.mask = cv::Mat(448, 448, CV_8UC1, cv::Scalar(0));
  o.mask(box).setTo(255);
  GraspLabel g;
  g.grasp = {double(centre.x), double(centre.y), angle, 30.0, 1.0};
  o.target_grasps = {g};
  o.grasps = {g};
  e.objects = {o};
  return e;
}

cv::Point2d brightCentroid(const cv::Mat& rgb) {
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  const cv::Moments m = cv::moments(grey > 128, true);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

}  // namespace

TEST(PixelTransform, FlipMirrorsPositionAndAngle) {
  const auto t = PixelTransform::compose({448, 448}, 0, 0, 0, 1, 0, true, false);
  const PlanarGrasp g = t.apply(PlanarGrasp{100, 50, 30, 40, 1});
  EXPECT_NEAR(g.x, 447 - 100, 1e-9);
  EXPECT_NEAR(g.y, 50, 1e-9);
  EXPECT_NEAR(g.angle_deg, 150, 1e-9);
  EXPECT_NEAR(g.width_px, 40, 1e-9);
}

TEST(PixelTransform, QuarterTurnIsCounterClockwiseAsSeen) {
  const auto t = PixelTransform::compose({448, 448}, 0, 0, 0, 1, 1, false, false);
  // A point right of the centre goes above it; an angle grows by 90 degrees.
  const PlanarGrasp g = t.apply(PlanarGrasp{323.5, 223.5, 10, 40, 1});
  EXPECT_NEAR(g.x, 223.5, 1e-9);
  EXPECT_NEAR(g.y, 123.5, 1e-9);
  EXPECT_NEAR(g.angle_deg, 100, 1e-9);
}

TEST(PixelTransform, ZoomScalesWidthAndTranslationShifts) {
  const auto t = PixelTransform::compose({448, 448}, 12, -7, 0, 1.25, 0, false, false);
  const PlanarGrasp g = t.apply(PlanarGrasp{223.5, 223.5, 45, 40, 1});
  EXPECT_NEAR(g.x, 235.5, 1e-9);
  EXPECT_NEAR(g.y, 216.5, 1e-9);
  EXPECT_NEAR(g.width_px, 50, 1e-9);
  EXPECT_NEAR(g.angle_deg, 45, 1e-9);
}

TEST(WarpExample, TheLabelMovesExactlyWithTheImage) {
  const ExampleData e = squareExample({300, 120}, 20);
  for (int q = 0; q < 4; ++q) {
    for (bool flip : {false, true}) {
      const auto t = PixelTransform::compose({448, 448}, 17, -23, 13, 1.1, q, flip, !flip);
      const ExampleData w = warpExample(e, t);
      const auto& g = w.objects[0].target_grasps[0].grasp;
      const cv::Point2d c = brightCentroid(w.image.rgb);
      EXPECT_NEAR(g.x, c.x, 1.0) << "quarter " << q << " flip " << flip;
      EXPECT_NEAR(g.y, c.y, 1.0) << "quarter " << q << " flip " << flip;
      EXPECT_GT(w.objects[0].mask.at<std::uint8_t>(int(std::lround(g.y)), int(std::lround(g.x))), 0);
    }
  }
}

TEST(WarpExample, ClosingDirectionFollowsAnElongatedObject) {
  // A bar along image +u; the grasp closes across it (90 degrees).
  ExampleData e = squareExample({224, 224}, 90);
  e.image.rgb.setTo(cv::Scalar(10, 10, 10));
  e.image.rgb(cv::Rect(184, 220, 81, 9)).setTo(cv::Scalar(250, 250, 250));
  const auto t = PixelTransform::compose({448, 448}, 0, 0, 30, 1, 0, false, false);
  const ExampleData w = warpExample(e, t);
  cv::Mat grey;
  cv::cvtColor(w.image.rgb, grey, cv::COLOR_RGB2GRAY);
  const cv::Moments m = cv::moments(grey > 128, true);
  // Orientation of the bar, counter-clockwise as seen (image v points down).
  const double bar = -0.5 * std::atan2(2 * m.mu11, m.mu20 - m.mu02) * 180 / M_PI;
  EXPECT_NEAR(wrapGraspAngleDeg(bar), 30, 1.5);
  EXPECT_NEAR(w.objects[0].target_grasps[0].grasp.angle_deg, 120, 1e-6) << "still across the bar";
}

TEST(AdjustColour, PermutesAndScalesChannels) {
  cv::Mat rgb(2, 2, CV_8UC3, cv::Scalar(10, 100, 200));
  adjustColour(rgb, 1.0, {1, 1, 1}, {2, 0, 1});
  EXPECT_EQ(rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(200, 10, 100));
  adjustColour(rgb, 2.0, {1, 1, 1}, {0, 1, 2});
  EXPECT_EQ(rgb.at<cv::Vec3b>(1, 1), cv::Vec3b(255, 20, 200));
}

TEST(SwapTargets, ExchangesTheBranches) {
  ExampleData e = squareExample({100, 100}, 0);
  e.objects.push_back(e.objects[0]);
  e.objects[1].branch = 1;
  e.objects[1].object_id = "other";
  e.objects.push_back(e.objects[0]);
  e.objects[2].branch = -1;
  swapTargets(e);
  EXPECT_EQ(e.target(0)->object_id, "other");
  EXPECT_EQ(e.target(1)->object_id, "sq");
  EXPECT_EQ(e.objects[2].branch, -1);
}

TEST(Augmenter, AugmentedLabelsStillLandOnTheirObjects) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  AugmentationOptions o;
  o.max_zoom = 0.1;
  const Augmenter aug(o);
  int swaps = 0, n = 0;
  for (const auto& t : d.tasks("train")) {
    const ExampleData e = t.training[0].load(d.camera());
    for (std::uint64_t seed = 0; seed < 40; ++seed, ++n) {
      Rng rng(seed);
      const ExampleData a = aug.apply(e, rng);
      EXPECT_EQ(a.image.rgb.size(), e.image.rgb.size());
      for (int b = 0; b < 2; ++b) {
        const ObjectLabel* obj = a.target(b);
        ASSERT_NE(obj, nullptr);
        const auto& g = obj->target_grasps[0].grasp;
        ASSERT_TRUE(insideImage({g.x, g.y}, a.image.rgb.size(), o.keep_inside_margin_px));
        EXPECT_GT(obj->mask.at<std::uint8_t>(int(std::lround(g.y)), int(std::lround(g.x))), 0)
            << "seed " << seed << " branch " << b;
        EXPECT_GE(g.angle_deg, 0);
        EXPECT_LT(g.angle_deg, 180);
      }
      swaps += a.target(0)->object_id != e.target(0)->object_id;
    }
  }
  EXPECT_GT(swaps, 0);
  EXPECT_LT(swaps, n);
}

TEST(Augmenter, SameRngStateSameResult) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const ExampleData e = d.tasks("train")[0].training[1].load(d.camera());
  const Augmenter aug(AugmentationOptions{});
  Rng a(42), b(42);
  const ExampleData x = aug.apply(e, a), y = aug.apply(e, b);
  EXPECT_EQ(cv::norm(x.image.rgb, y.image.rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(x.target(0)->target_grasps[0].grasp.x, y.target(0)->target_grasps[0].grasp.x);
  EXPECT_EQ(cv::norm(e.image.rgb, x.image.rgb, cv::NORM_L1) > 0, true) << "the augmented image differs";
}

// The IGML trainer releases the distractors' masks before augmenting (nothing it labels reads
// them); that is only safe while the augmentation's image and target labels do not depend on them.
TEST(Augmenter, DistractorMasksDoNotChangeTheImageOrTheTargets) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  AugmentationOptions o;
  o.max_zoom = 0.1;
  const Augmenter aug(o);
  int compared = 0, with_distractors = 0;
  for (const auto& t : d.tasks("train"))
    for (std::size_t i = 0; i < 3 && i < t.training.size(); ++i) {
      const ExampleData full = t.training[i].load(d.camera());
      ExampleData released = full;
      for (auto& object : released.objects)
        if (object.branch < 0) object.mask.release();
      with_distractors += !released.distractorIds().empty();
      for (std::uint64_t seed = 0; seed < 10; ++seed, ++compared) {
        Rng ra(seed), rb(seed);
        const ExampleData a = aug.apply(full, ra), b = aug.apply(released, rb);
        EXPECT_EQ(cv::norm(a.image.rgb, b.image.rgb, cv::NORM_INF), 0.0) << t.id << " seed " << seed;
        EXPECT_EQ(cv::norm(a.image.depth, b.image.depth, cv::NORM_INF), 0.0) << t.id << " seed " << seed;
        for (int br = 0; br < 2; ++br) {
          const auto& ga = a.target(br)->target_grasps.front().grasp;
          const auto& gb = b.target(br)->target_grasps.front().grasp;
          EXPECT_EQ(ga.x, gb.x);
          EXPECT_EQ(ga.y, gb.y);
          EXPECT_EQ(ga.angle_deg, gb.angle_deg);
          EXPECT_EQ(ga.width_px, gb.width_px);
          EXPECT_EQ(cv::norm(a.target(br)->mask, b.target(br)->mask, cv::NORM_INF), 0.0);
        }
        // The next draw from each stream is the same too: neither apply() drew more.
        EXPECT_EQ(ra.integer(0, 1 << 30), rb.integer(0, 1 << 30));
      }
    }
  EXPECT_GT(compared, 0);
  EXPECT_GT(with_distractors, 0) << "no example had a distractor to release";
}

TEST(AugmentationOptions, ValidationNamesOptionValueAndRange) {
  AugmentationOptions o;
  o.swap_probability = 1.5;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("augmentation.swap_probability = 1.5; expected a value in [0, 1]"),
              std::string::npos)
        << e.what();
  }
}
