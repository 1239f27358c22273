// quality_peaks: GR-ConvNet post-processing recovers hand-made grasps and keeps peaks apart.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "quality_peaks_decoder.h"
#include "flat_image.h"

namespace fewgrasp::quality_peaks {
namespace {

RgbdImage topDownImage(int size, float depth_m) {
  return test::flatImage(size, 500, depth_m, cv::Scalar::all(128), test::CameraPose::LookingDown);
}

/// Maps of `cells` x `cells` over a 448 image with one Gaussian quality blob per grasp.
GraspMaps handMade(int cells, const std::vector<PlanarGrasp>& grasps_in_cells) {
  GraspMaps m;
  m.encoding = MapEncoding::QualityAngleWidth;
  m.width_scale_px = 150;
  m.image_size = cv::Size(448, 448);
  cv::Mat q = cv::Mat::zeros(cells, cells, CV_32FC1), c = q.clone(), s = q.clone(), w = q.clone();
  for (const PlanarGrasp& g : grasps_in_cells) {
    for (int y = 0; y < cells; ++y)
      for (int x = 0; x < cells; ++x) {
        const double r2 = (x - g.x) * (x - g.x) + (y - g.y) * (y - g.y);
        const float v = float(g.score * std::exp(-r2 / (2 * 3.0 * 3.0)));
        if (v > q.at<float>(y, x)) {
          q.at<float>(y, x) = v;
          c.at<float>(y, x) = float(std::cos(2 * g.angle_deg * M_PI / 180));
          s.at<float>(y, x) = float(std::sin(2 * g.angle_deg * M_PI / 180));
          w.at<float>(y, x) = float(g.width_px / 150.0);
        }
      }
  }
  m.branches = {{q, c, s, w}};
  return m;
}

TEST(QualityPeaks, RecoversPositionAngleAndWidthOverTheHalfTurn) {
  const QualityPeaksDecoder decoder{PeakOptions{}};
  const RgbdImage im = topDownImage(448, 0.65f);
  for (double angle = 0; angle < 180; angle += 7.5) {
    const GraspMaps maps = handMade(224, {{100, 60, angle, 60, 0.9}});
    const auto out = decoder.decode(maps, im);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR(out[0].pixel.x, 100 * 2 + 0.5, 1e-9);
    EXPECT_NEAR(out[0].pixel.y, 60 * 2 + 0.5, 1e-9);
    EXPECT_LT(graspAngleDistanceDeg(out[0].pixel.angle_deg, angle), 0.5) << angle;
    EXPECT_NEAR(out[0].pixel.width_px, 60, 0.5);
    // A sigma-3 blob filtered with sigma 2 keeps 9 / 13 of its peak.
    EXPECT_NEAR(out[0].pixel.score, 0.9 * 9.0 / 13.0, 0.01);
  }
}

TEST(QualityPeaks, AnglesNearTheWrapAreNotSmearedTowardsNinetyDegrees) {
  // Half of the blob says 178 deg, half says 2 deg: the same grasp either side of the wrap.
  GraspMaps maps = handMade(64, {{32, 32, 178, 40, 1.0}});
  for (int y = 0; y < 64; ++y)
    for (int x = 32; x < 64; ++x) {
      maps.branches[0][1].at<float>(y, x) = float(std::cos(2 * 2 * M_PI / 180));
      maps.branches[0][2].at<float>(y, x) = float(std::sin(2 * 2 * M_PI / 180));
    }
  const auto out = QualityPeaksDecoder{PeakOptions{}}.decode(maps, topDownImage(448, 0.6f));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LT(graspAngleDistanceDeg(out[0].pixel.angle_deg, 0.0), 3.0) << out[0].pixel.angle_deg;
}

TEST(QualityPeaks, ConvertsToTheRobotFrameThroughTheCamera) {
  const RgbdImage im = topDownImage(448, 0.65f);
  const auto out = QualityPeaksDecoder{PeakOptions{}}.decode(handMade(224, {{150, 80, 0, 75, 0.9}}), im);
  ASSERT_EQ(out.size(), 1u);
  const Eigen::Vector3d expect = im.camera.pixelToRobot(out[0].pixel.x, out[0].pixel.y, 0.65);
  EXPECT_LT((out[0].robot.position - expect).norm(), 1e-6);  // depth is float
  EXPECT_NEAR(out[0].robot.position.z(), 0.05, 1e-6);
  EXPECT_NEAR(out[0].robot.width_m, 75 * 0.65 / 500, 1e-3);
  // Closing along image +u is robot +x for this camera.
  EXPECT_NEAR(std::cos(out[0].robot.yaw_rad), 1.0, 1e-6);
}

TEST(QualityPeaks, KeepsPeaksApartAndDropsWeakOnes) {
  PeakOptions o;
  o.max_grasps = 5;
  o.min_distance = 20;
  o.threshold = 0.3;
  const RgbdImage im = topDownImage(448, 0.6f);
  // 40 cells apart: both kept, best first; the weak third (0.2) is below threshold.
  auto out = QualityPeaksDecoder(o).decode(
      handMade(224, {{50, 50, 0, 50, 0.6}, {90, 50, 45, 50, 0.9}, {180, 180, 0, 50, 0.2}}), im);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].pixel.x, 180.5, 1e-9);
  EXPECT_NEAR(out[1].pixel.x, 100.5, 1e-9);
  EXPECT_GT(out[0].pixel.score, out[1].pixel.score);
  // 12 cells apart: the weaker is within min_distance of the stronger and is suppressed.
  out = QualityPeaksDecoder(o).decode(handMade(224, {{50, 50, 0, 50, 0.6}, {62, 50, 45, 50, 0.9}}), im);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].pixel.x, 124.5, 1e-9);
}

TEST(QualityPeaks, PlateauNarrowerThanTheMinimumDistanceGivesOnePeak) {
  cv::Mat q = cv::Mat::zeros(50, 50, CV_32FC1);
  q(cv::Rect(10, 10, 4, 4)).setTo(1.0f);  // every cell is a local maximum
  const auto peaks = findPeaks(q, 3, 0.5, 10);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0], cv::Point(10, 10));  // ties resolve in reading order
}

TEST(QualityPeaks, RefusesGraspPrimitiveMaps) {
  GraspMaps maps;
  maps.encoding = MapEncoding::GraspPrimitives;
  maps.image_size = cv::Size(448, 448);
  maps.branches = {std::vector<cv::Mat>(9, cv::Mat::zeros(28, 28, CV_32FC1))};
  EXPECT_THROW(QualityPeaksDecoder{PeakOptions{}}.decode(maps, topDownImage(448, 0.6f)), UsageError);
}

}  // namespace
}  // namespace fewgrasp::quality_peaks
