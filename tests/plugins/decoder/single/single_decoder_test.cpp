// The `single` decoder: three-step inference, threshold, several instances with suppression.
#include <gtest/gtest.h>

#include <filesystem>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/score_calibration.h"
#include "single_decoder.h"
#include "flat_image.h"

using namespace fewgrasp;

namespace {

GraspMaps emptyMaps(int branches = 2) {
  GraspMaps m;
  m.image_size = cv::Size(448, 448);
  for (int b = 0; b < branches; ++b) {
    std::vector<cv::Mat> ch;
    for (int c = 0; c < 9; ++c) ch.push_back(cv::Mat(28, 28, CV_32FC1, cv::Scalar(0.05f)));
    m.branches.push_back(ch);
  }
  return m;
}

/// Puts a grasp primitive at a cell: orientation bin and width class at `value`.
void put(GraspMaps& m, int b, int row, int col, int bin, int width_class, float value) {
  m.branches[b][bin].at<float>(row, col) = value;
  m.branches[b][6 + width_class].at<float>(row, col) = value;
}

RgbdImage scene() { return test::flatImage(448, 560, 0.5f, cv::Scalar(100, 100, 100)); }

decoders::SingleDecoder make(double threshold, int max_instances, double nms = 3.0) {
  plugin::Params p = plugin::Params::defaults(decoders::SingleDecoder::schema());
  p.set("threshold", threshold);
  p.set("max_instances", std::int64_t(max_instances));
  p.set("min_distance_cells", nms);
  return decoders::SingleDecoder(p);
}

}  // namespace

TEST(SingleDecoder, ReadsLocationOrientationWidthAndScoreOfTheBestCell) {
  GraspMaps m = emptyMaps();
  put(m, 0, 10, 20, 3, 1, 0.9f);   // o1: 90 degrees, 64 px at cell (10, 20)
  put(m, 1, 5, 6, 1, 2, 0.7f);     // o2: 30 degrees, 96 px
  const auto grasps = make(0.0, 1).decode(m, scene());
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_EQ(grasps[0].branch, 0);
  EXPECT_DOUBLE_EQ(grasps[0].pixel.x, 20.5 * 16);
  EXPECT_DOUBLE_EQ(grasps[0].pixel.y, 10.5 * 16);
  EXPECT_DOUBLE_EQ(grasps[0].pixel.angle_deg, 90);
  EXPECT_DOUBLE_EQ(grasps[0].pixel.width_px, 64);
  EXPECT_NEAR(grasps[0].pixel.score, 0.9, 1e-6);
  EXPECT_EQ(grasps[1].branch, 1);
  EXPECT_DOUBLE_EQ(grasps[1].pixel.angle_deg, 30);
  EXPECT_DOUBLE_EQ(grasps[1].pixel.width_px, 96);
  // Robot frame through the camera: identity pose, so z is the depth and x follows u.
  EXPECT_NEAR(grasps[0].robot.position.z(), 0.5, 1e-9);
  EXPECT_NEAR(grasps[0].robot.position.x(), (20.5 * 16 - 224) / 560.0 * 0.5, 1e-9);
  EXPECT_NEAR(grasps[0].robot.width_m, 64 / 560.0 * 0.5, 1e-9);
}

TEST(SingleDecoder, ConfidenceAveragesTheOrientationAndWidthMaxima) {
  GraspMaps m = emptyMaps(1);
  m.branches[0][2].at<float>(3, 3) = 1.0f;  // strong orientation, weak width
  m.branches[0][7].at<float>(3, 3) = 0.2f;
  m.branches[0][4].at<float>(8, 8) = 0.65f; // both moderate: 0.65 > (1.0 + 0.2) / 2
  m.branches[0][6].at<float>(8, 8) = 0.65f;
  const auto g = make(0.0, 1).decode(m, scene());
  ASSERT_EQ(g.size(), 1u);
  EXPECT_DOUBLE_EQ(g[0].pixel.x, 8.5 * 16);
  EXPECT_DOUBLE_EQ(g[0].pixel.angle_deg, 120);
}

TEST(SingleDecoder, ThresholdSkipsBranchesBelowIt) {
  GraspMaps m = emptyMaps();
  put(m, 0, 10, 20, 3, 1, 0.85f);
  put(m, 1, 5, 6, 1, 2, 0.6f);
  const auto grasps = make(0.8, 1).decode(m, scene());
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_EQ(grasps[0].branch, 0);
}

TEST(SingleDecoder, SeveralInstancesArePeaksBestFirstWithSuppression) {
  GraspMaps m = emptyMaps(1);
  put(m, 0, 5, 5, 0, 0, 0.95f);
  put(m, 0, 5, 6, 0, 0, 0.9f);    // neighbour of the first: not a local maximum
  put(m, 0, 5, 7, 0, 0, 0.92f);   // local max but within 3 cells of the best: suppressed
  put(m, 0, 20, 20, 2, 1, 0.85f);
  put(m, 0, 12, 3, 2, 1, 0.82f);
  put(m, 0, 25, 3, 2, 1, 0.5f);   // below threshold
  const auto grasps = make(0.8, 10, 3.0).decode(m, scene());
  ASSERT_EQ(grasps.size(), 3u);
  EXPECT_NEAR(grasps[0].pixel.score, 0.95, 1e-6);
  EXPECT_NEAR(grasps[1].pixel.score, 0.85, 1e-6);
  EXPECT_NEAR(grasps[2].pixel.score, 0.82, 1e-6);
  // Without suppression the 0.92 peak two cells away is kept.
  EXPECT_EQ(make(0.8, 10, 0.0).decode(m, scene()).size(), 4u);
  // max_instances caps the count.
  EXPECT_EQ(make(0.8, 2, 3.0).decode(m, scene()).size(), 2u);
}

TEST(SingleDecoder, RefusesQualityAngleWidthMaps) {
  GraspMaps m = emptyMaps(1);
  m.encoding = MapEncoding::QualityAngleWidth;
  EXPECT_THROW(make(0.0, 1).decode(m, scene()), UsageError);
}

TEST(SingleDecoder, BranchSeparationKeepsTheTwoTargetsOnDifferentObjects) {
  GraspMaps m = emptyMaps();
  put(m, 0, 10, 10, 0, 0, 0.9f);   // o1 sure of the object at (10, 10)
  put(m, 1, 11, 10, 0, 0, 0.6f);   // o2 likes it too, less
  put(m, 1, 20, 20, 2, 1, 0.4f);   // and has a second object in mind
  plugin::Params p = plugin::Params::defaults(decoders::SingleDecoder::schema());
  EXPECT_DOUBLE_EQ(p.get<double>("branch_separation_cells"), 4.0);
  p.set("branch_separation_cells", 0.0);  // the paper's independent branches
  auto grasps = decoders::SingleDecoder(p).decode(m, scene());
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_DOUBLE_EQ(grasps[1].pixel.y, 11.5 * 16) << "independent: o2 on o1's object";
  p.set("branch_separation_cells", 5.0);
  grasps = decoders::SingleDecoder(p).decode(m, scene());
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_DOUBLE_EQ(grasps[0].pixel.y, 10.5 * 16);
  EXPECT_DOUBLE_EQ(grasps[1].pixel.x, 20.5 * 16);
  EXPECT_DOUBLE_EQ(grasps[1].pixel.y, 20.5 * 16);
  EXPECT_DOUBLE_EQ(grasps[1].pixel.angle_deg, 60);
}

TEST(SingleDecoder, BranchSeparationDropsPeaksOnTheObjectAnotherBranchHolds) {
  GraspMaps m = emptyMaps();
  put(m, 0, 10, 10, 0, 0, 0.9f);   // o1's object
  put(m, 1, 10, 11, 0, 0, 0.85f);  // o2 peaks on it too (1 cell away) and 2.2 cells away
  put(m, 1, 12, 10, 0, 0, 0.8f);
  put(m, 1, 20, 20, 1, 1, 0.7f);   // and on another object
  put(m, 1, 3, 25, 1, 1, 0.6f);
  plugin::Params p = plugin::Params::defaults(decoders::SingleDecoder::schema());
  p.set("max_instances", std::int64_t(5));
  p.set("min_distance_cells", 1.0);
  p.set("threshold", 0.1);  // above the 0.05 background
  auto o2 = [&](double separation) {
    p.set("branch_separation_cells", separation);
    std::vector<DecodedGrasp> out;
    for (const auto& g : decoders::SingleDecoder(p).decode(m, scene()))
      if (g.branch == 1) out.push_back(g);
    return out;
  };
  ASSERT_EQ(o2(0.0).size(), 4u) << "independent: every peak of o2";
  const auto separated = o2(4.0);
  ASSERT_EQ(separated.size(), 2u) << "the two peaks on o1's object are dropped";
  EXPECT_DOUBLE_EQ(separated[0].pixel.x, 20.5 * 16);
  EXPECT_DOUBLE_EQ(separated[1].pixel.x, 25.5 * 16);
}

namespace {
decoders::SingleDecoder withCandidates(int candidates, double threshold = 0.1) {
  plugin::Params p = plugin::Params::defaults(decoders::SingleDecoder::schema());
  p.set("threshold", threshold);
  p.set("candidates", std::int64_t(candidates));
  p.set("branch_separation_cells", 0.0);
  return decoders::SingleDecoder(p);
}
}  // namespace

TEST(SingleDecoder, CandidatesFollowTheBestGraspRankedAndSuppressedInPositionAndAngle) {
  GraspMaps m = emptyMaps(1);
  put(m, 0, 10, 10, 0, 1, 0.9f);                  // the best: 0 degrees at (10, 10)
  m.branches[0][3].at<float>(10, 10) = 0.7f;      // the same cell closing at 90 degrees: a turn
  m.branches[0][1].at<float>(10, 10) = 0.85f;     // 30 degrees there: too close in angle, suppressed
  put(m, 0, 10, 11, 0, 1, 0.88f);                 // next cell, same angle: suppressed in position
  put(m, 0, 20, 5, 2, 0, 0.6f);                   // another spot
  const auto grasps = withCandidates(4, 0.4).decode(m, scene());
  ASSERT_EQ(grasps.size(), 3u);
  EXPECT_NEAR(grasps[0].pixel.score, 0.9, 1e-6);
  EXPECT_DOUBLE_EQ(grasps[0].pixel.angle_deg, 0);
  EXPECT_NEAR(grasps[1].pixel.score, 0.5 * (0.7 + 0.9), 1e-6);  // orientation 90 with the cell's best width
  EXPECT_DOUBLE_EQ(grasps[1].pixel.angle_deg, 90);
  EXPECT_DOUBLE_EQ(grasps[1].pixel.x, grasps[0].pixel.x);
  EXPECT_NEAR(grasps[2].pixel.score, 0.6, 1e-6);
  EXPECT_DOUBLE_EQ(grasps[2].pixel.x, 5.5 * 16);
  for (const auto& g : grasps) EXPECT_GT(g.robot.score, 0) << "each candidate carries its confidence";
  // Without candidates the output is the one best grasp, as before.
  EXPECT_EQ(withCandidates(0).decode(m, scene()).size(), 1u);
  // The count caps them.
  EXPECT_EQ(withCandidates(2, 0.4).decode(m, scene()).size(), 2u);
}

TEST(SingleDecoder, CandidatesOfEachBranchComeAfterItsBestGrasp) {
  GraspMaps m = emptyMaps(2);
  put(m, 0, 10, 10, 0, 1, 0.9f);
  put(m, 0, 20, 20, 3, 1, 0.5f);
  put(m, 1, 5, 5, 1, 1, 0.8f);
  const auto grasps = withCandidates(2, 0.3).decode(m, scene());
  ASSERT_EQ(grasps.size(), 4u);
  EXPECT_EQ(grasps[0].branch, 0);
  EXPECT_EQ(grasps[1].branch, 0);
  EXPECT_NEAR(grasps[1].pixel.score, 0.5, 1e-6);
  EXPECT_EQ(grasps[2].branch, 1);
  EXPECT_NEAR(grasps[2].pixel.score, 0.8, 1e-6);
  EXPECT_EQ(grasps[3].branch, 1);
}

TEST(SingleDecoder, ACalibrationFileMapsTheReturnedScoresAndKeepsTheirOrder) {
  const auto dir = std::filesystem::path(FEWGRASP_BINARY_DIR) / "test-out" / "single_decoder";
  std::filesystem::create_directories(dir);
  ScoreCalibration c;
  c.a = 2;
  c.b = -1;
  writeCalibration(dir / "m.calibration.yaml", c);
  GraspMaps m = emptyMaps(1);
  put(m, 0, 10, 10, 0, 1, 0.9f);
  put(m, 0, 20, 20, 2, 1, 0.6f);
  plugin::Params p = plugin::Params::defaults(decoders::SingleDecoder::schema());
  p.set("max_instances", std::int64_t(2));
  p.set("threshold", 0.3);
  p.set("calibration", (dir / "m.calibration.yaml").string());
  const auto grasps = decoders::SingleDecoder(p).decode(m, scene());
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_NEAR(grasps[0].pixel.score, c.apply(0.9), 1e-6);
  EXPECT_NEAR(grasps[0].robot.score, c.apply(0.9), 1e-6);
  EXPECT_NEAR(grasps[1].pixel.score, c.apply(0.6), 1e-6);
  EXPECT_GT(grasps[0].pixel.score, grasps[1].pixel.score);
  // A missing file is an error at construction, not a silent raw score.
  p.set("calibration", (dir / "missing.calibration.yaml").string());
  EXPECT_ANY_THROW(decoders::SingleDecoder{p});
}
