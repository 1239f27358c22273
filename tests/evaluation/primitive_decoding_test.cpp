// The three-step inference on hand-made grasp-primitive maps.
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/primitive_decoding.h"

using namespace fewgrasp;
using namespace fewgrasp::evaluation;

namespace {
GraspMaps maps(float background) {
  GraspMaps m;
  m.image_size = cv::Size(448, 448);
  std::vector<cv::Mat> ch;
  for (int c = 0; c < 9; ++c) ch.push_back(cv::Mat(28, 28, CV_32FC1, cv::Scalar(background)));
  m.branches.push_back(ch);
  return m;
}
}  // namespace

TEST(PrimitiveDecoding, ConfidenceIsTheMeanOfOrientationAndWidthMaxima) {
  GraspMaps m = maps(0.1f);
  m.branches[0][4].at<float>(2, 3) = 0.8f;
  m.branches[0][8].at<float>(2, 3) = 0.4f;
  const cv::Mat conf = primitiveConfidence(m, 0);
  EXPECT_FLOAT_EQ(conf.at<float>(2, 3), 0.6f);
  EXPECT_FLOAT_EQ(conf.at<float>(0, 0), 0.1f);
}

TEST(PrimitiveDecoding, BestGraspReadsBinAndWidthClassAtTheArgmax) {
  GraspMaps m = maps(0.0f);
  m.branches[0][5].at<float>(27, 0) = 0.9f;   // 150 degrees
  m.branches[0][6].at<float>(27, 0) = 0.7f;   // 32 px
  m.branches[0][7].at<float>(27, 0) = 0.6f;
  const PlanarGrasp g = bestPrimitiveGrasp(m, 0);
  EXPECT_DOUBLE_EQ(g.x, 8.0);
  EXPECT_DOUBLE_EQ(g.y, 27.5 * 16);
  EXPECT_DOUBLE_EQ(g.angle_deg, 150.0);
  EXPECT_DOUBLE_EQ(g.width_px, 32.0);
  EXPECT_NEAR(g.score, 0.8, 1e-6);
}

TEST(PrimitiveDecoding, UnknownBranchIsMisuse) {
  EXPECT_THROW(bestPrimitiveGrasp(maps(0), 1), UsageError);
}

TEST(PrimitiveDecoding, SeparatedBranchesGiveTheContestedCellToTheBetterScoreAndMoveTheOther) {
  GraspMaps m = maps(0.0f);
  m.branches.push_back(m.branches[0]);
  for (auto& c : m.branches[1]) c = c.clone();
  // Both branches peak on cell (10, 10); o2 more strongly. o1 has a weaker peak at (10, 20).
  m.branches[0][0].at<float>(10, 10) = 0.8f, m.branches[0][6].at<float>(10, 10) = 0.8f;
  m.branches[0][1].at<float>(10, 20) = 0.5f, m.branches[0][7].at<float>(10, 20) = 0.5f;
  m.branches[1][2].at<float>(10, 11) = 0.9f, m.branches[1][8].at<float>(10, 11) = 0.9f;
  const auto independent = separatedBestPrimitiveGrasps(m, 0.0);
  ASSERT_EQ(independent.size(), 2u);
  EXPECT_DOUBLE_EQ(independent[0].x, 10.5 * 16) << "0 = independent argmax per branch";
  const auto separated = separatedBestPrimitiveGrasps(m, 4.0);
  ASSERT_EQ(separated.size(), 2u);
  EXPECT_DOUBLE_EQ(separated[1].x, 11.5 * 16) << "o2 scores higher on the contested object and keeps it";
  EXPECT_DOUBLE_EQ(separated[0].x, 20.5 * 16) << "o1 takes its best cell 4 cells away";
  EXPECT_DOUBLE_EQ(separated[0].angle_deg, 30.0);
  EXPECT_NEAR(separated[0].score, 0.5, 1e-6);
  // Peaks already far apart are left alone.
  const auto far = separatedBestPrimitiveGrasps(m, 0.5);
  EXPECT_DOUBLE_EQ(far[0].x, 10.5 * 16);
  EXPECT_THROW(separatedBestPrimitiveGrasps(m, -1.0), UsageError);
}
