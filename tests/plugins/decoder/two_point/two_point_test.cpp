// two_point: the object orientation over the full turn from hand-made IGML maps.
#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/core/error.h"
#include "two_point_decoder.h"
#include "flat_image.h"

namespace fewgrasp::two_point {
namespace {

RgbdImage image448() { return test::flatImage(448, 500, 0.68f, cv::Scalar::all(100), test::CameraPose::LookingDown); }

/// Adds to branch `b` a Gaussian blob (sigma 1 cell) at fractional cell (cx, cy) whose strongest
/// primitives are orientation bin `bin` and width class `wclass`.
void addBlob(GraspMaps& m, int b, double cx, double cy, double peak, int bin, int wclass) {
  for (int c = 0; c < m.layout.channels(); ++c) {
    const bool strong = c == bin || c == m.layout.orientations + wclass;
    for (int y = 0; y < m.rows(); ++y)
      for (int x = 0; x < m.cols(); ++x) {
        const double g = peak * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / 2.0);
        float& v = m.branches[b][c].at<float>(y, x);
        v = std::max(v, float(strong ? g : 0.3 * g));
      }
  }
}

GraspMaps emptyMaps(int branches) {
  GraspMaps m;
  m.encoding = MapEncoding::GraspPrimitives;
  m.image_size = cv::Size(448, 448);
  m.branches.assign(branches, {});
  for (auto& b : m.branches)
    for (int c = 0; c < m.layout.channels(); ++c) b.push_back(cv::Mat::zeros(28, 28, CV_32FC1));
  return m;
}

TEST(TwoPoint, RecoversTheObjectOrientationOverTheFullTurn) {
  const TwoPointDecoder decoder{TwoPointOptions{}};
  const RgbdImage im = image448();
  double worst = 0;
  for (int deg = 0; deg < 360; ++deg) {
    const double a = deg * M_PI / 180.0;
    // p1 off the cell centres; p2 seven cells away in direction `deg` (counter-clockwise as seen).
    const double x1 = 13.3, y1 = 14.6, x2 = x1 + 7 * std::cos(a), y2 = y1 - 7 * std::sin(a);
    GraspMaps maps = emptyMaps(2);
    addBlob(maps, 0, x1, y1, 0.95, 2, 1);
    addBlob(maps, 1, x2, y2, 0.9, 4, 0);
    const auto out = decoder.decode(maps, im);
    ASSERT_EQ(out.size(), 2u) << deg;
    ASSERT_TRUE(out[0].object_angle_deg.has_value());
    double err = std::fabs(*out[0].object_angle_deg - deg);
    err = std::min(err, 360.0 - err);
    worst = std::max(worst, err);
    EXPECT_LT(err, 2.0) << "true " << deg << " decoded " << *out[0].object_angle_deg;
    EXPECT_GE(*out[0].object_angle_deg, 0.0);
    EXPECT_LT(*out[0].object_angle_deg, 360.0);
    // p1 and p2 in image pixels within a quarter cell (4 px).
    EXPECT_NEAR(out[0].pixel.x, (x1 + 0.5) * 16 - 0.5, 4.0);
    EXPECT_NEAR(out[0].pixel.y, (y1 + 0.5) * 16 - 0.5, 4.0);
    ASSERT_TRUE(out[0].second_point_px.has_value());
    EXPECT_NEAR(out[0].second_point_px->x(), (x2 + 0.5) * 16 - 0.5, 4.0);
    EXPECT_NEAR(out[0].second_point_px->y(), (y2 + 0.5) * 16 - 0.5, 4.0);
    // The grasp itself comes from the primitives at p1 (bin 2 = 60 deg, class 1 = 64 px).
    EXPECT_EQ(out[0].branch, 0);
    EXPECT_DOUBLE_EQ(out[0].pixel.angle_deg, 60.0);
    EXPECT_DOUBLE_EQ(out[0].pixel.width_px, 64.0);
    EXPECT_EQ(out[1].branch, 1);
    EXPECT_DOUBLE_EQ(out[1].pixel.angle_deg, 120.0);
    EXPECT_DOUBLE_EQ(out[1].pixel.width_px, 32.0);
  }
  RecordProperty("worst_error_deg", std::to_string(worst));
}

TEST(TwoPoint, ObjectAngleFollowsTheImageConvention) {
  const Eigen::Vector2d c(100, 100);
  EXPECT_DOUBLE_EQ(objectAngleDeg(c, {110, 100}), 0.0);    // +u
  EXPECT_DOUBLE_EQ(objectAngleDeg(c, {100, 90}), 90.0);    // up in the picture (-v)
  EXPECT_DOUBLE_EQ(objectAngleDeg(c, {90, 100}), 180.0);
  EXPECT_DOUBLE_EQ(objectAngleDeg(c, {100, 110}), 270.0);  // down in the picture
}

TEST(TwoPoint, ClosingAcrossTheObjectAxisWhenAsked) {
  TwoPointOptions o;
  o.closing = ClosingSource::Perpendicular;
  GraspMaps maps = emptyMaps(2);
  addBlob(maps, 0, 10, 14, 0.9, 0, 0);
  addBlob(maps, 1, 10, 6, 0.9, 0, 0);  // p2 straight up: object angle 90
  const auto out = TwoPointDecoder(o).decode(maps, image448());
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(*out[0].object_angle_deg, 90.0, 1e-6);
  EXPECT_NEAR(out[0].pixel.angle_deg, 0.0, 1e-6);
  // Robot yaw of that closing direction: image +u is robot +x for this camera.
  EXPECT_NEAR(std::cos(out[0].robot.yaw_rad), 1.0, 1e-6);
  EXPECT_NEAR(out[0].robot.position.z(), 0.02, 1e-5);
}

TEST(TwoPoint, BelowThresholdGivesNoGrasp) {
  TwoPointOptions o;
  o.threshold = 0.8;
  GraspMaps maps = emptyMaps(2);
  addBlob(maps, 0, 10, 10, 0.95, 0, 0);
  addBlob(maps, 1, 20, 10, 0.6, 0, 0);  // p2 not confident enough
  EXPECT_TRUE(TwoPointDecoder(o).decode(maps, image448()).empty());
  o.threshold = 0.5;
  EXPECT_EQ(TwoPointDecoder(o).decode(maps, image448()).size(), 2u);
}

TEST(TwoPoint, TheSecondPointIsSoughtNearTheFirstWhenAsked) {
  GraspMaps maps = emptyMaps(2);
  addBlob(maps, 0, 10, 10, 0.95, 0, 0);
  addBlob(maps, 1, 22, 10, 0.9, 0, 0);  // on another object, 12 cells (192 px, 0.26 m) away
  addBlob(maps, 1, 13, 10, 0.6, 0, 0);  // the tip, 3 cells (48 px, 0.065 m) away
  const auto x_of = [](double cell) { return (cell + 0.5) * 16 - 0.5; };
  const auto anywhere = TwoPointDecoder(TwoPointOptions{}).decode(maps, image448());
  ASSERT_EQ(anywhere.size(), 2u);
  EXPECT_NEAR(anywhere[0].second_point_px->x(), x_of(22), 4.0);
  TwoPointOptions near;
  near.second_point_within_m = 0.10;  // 74 px at the test image's 0.68 m and 500 px focal length
  const auto within = TwoPointDecoder(near).decode(maps, image448());
  ASSERT_EQ(within.size(), 2u);
  EXPECT_NEAR(within[0].second_point_px->x(), x_of(13), 4.0);
  EXPECT_NEAR(within[1].pixel.score, 0.6, 0.02);
  EXPECT_NEAR(*within[0].object_angle_deg, 0.0, 1.0);
}

TEST(TwoPoint, TheSecondPointIsSoughtOnTheFirstPointsObjectWhenAsked) {
  // Table 0.70 m below the camera (robot z = 0); two 30 mm high objects, not touching:
  // A under cells x 8..14 (p1 at 10 and its tip at 13), B under cells x 18..24.
  RgbdImage im = test::flatImage(448, 500, 0.70f, cv::Scalar::all(100), test::CameraPose::LookingDown);
  im.depth(cv::Rect(8 * 16, 8 * 16, 7 * 16, 4 * 16)).setTo(0.67f);
  im.depth(cv::Rect(18 * 16, 8 * 16, 7 * 16, 4 * 16)).setTo(0.67f);
  GraspMaps maps = emptyMaps(2);
  addBlob(maps, 0, 10, 10, 0.95, 0, 0);
  addBlob(maps, 1, 21, 10, 0.9, 0, 0);  // on B
  addBlob(maps, 1, 13, 10, 0.6, 0, 0);  // A's tip
  const auto x_of = [](double cell) { return (cell + 0.5) * 16 - 0.5; };
  EXPECT_NEAR(TwoPointDecoder(TwoPointOptions{}).decode(maps, im)[0].second_point_px->x(), x_of(21), 4.0);
  TwoPointOptions on_object;
  on_object.second_point_on_object = true;
  const auto out = TwoPointDecoder(on_object).decode(maps, im);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].second_point_px->x(), x_of(13), 4.0);
  // p1 on bare table: no object, no grasp.
  GraspMaps off = emptyMaps(2);
  addBlob(off, 0, 4, 20, 0.95, 0, 0);
  addBlob(off, 1, 21, 10, 0.9, 0, 0);
  EXPECT_TRUE(TwoPointDecoder(on_object).decode(off, im).empty());
  // Without depth it is misuse, not a silent fallback.
  RgbdImage no_depth = im;
  no_depth.depth = cv::Mat();
  EXPECT_THROW(TwoPointDecoder(on_object).decode(maps, no_depth), UsageError);
}

TEST(TwoPoint, TheClosingAngleIsRefinedBetweenOrientationBins) {
  // Orientation scores at p1 shaped as a Gaussian over the angle (sigma 20 degrees) centred at
  // `true_deg`, which the log-parabola fit recovers exactly; 180-degree wrap included.
  for (const double true_deg : {70.0, 175.0, 3.0}) {
    GraspMaps maps = emptyMaps(2);
    for (int i = 0; i < maps.layout.orientations; ++i) {
      const double d = graspAngleDistanceDeg(maps.layout.orientationDeg(i), true_deg);
      maps.branches[0][i].at<float>(10, 10) = float(0.9 * std::exp(-d * d / (2 * 20.0 * 20.0)));
    }
    maps.branches[0][maps.layout.orientations].at<float>(10, 10) = 0.9f;
    addBlob(maps, 1, 14, 10, 0.8, 0, 0);
    const auto refined = TwoPointDecoder(TwoPointOptions{}).decode(maps, image448());
    ASSERT_EQ(refined.size(), 2u);
    EXPECT_NEAR(graspAngleDistanceDeg(refined[0].pixel.angle_deg, true_deg), 0.0, 0.5) << true_deg;
    TwoPointOptions binned;
    binned.refine_angle = false;
    const double bin_deg = TwoPointDecoder(binned).decode(maps, image448())[0].pixel.angle_deg;
    EXPECT_DOUBLE_EQ(std::fmod(bin_deg, 30.0), 0.0) << true_deg;
    EXPECT_LE(graspAngleDistanceDeg(bin_deg, true_deg), 15.0) << true_deg;
  }
}

TEST(TwoPoint, ConfidenceIsTheMeanOfOrientationAndWidthMaxima) {
  GraspMaps maps = emptyMaps(1);
  maps.branches[0][3].at<float>(5, 7) = 0.8f;  // orientation bin 3
  maps.branches[0][1].at<float>(5, 7) = 0.2f;
  maps.branches[0][6 + 2].at<float>(5, 7) = 0.4f;  // width class 2
  const cv::Mat c = confidenceMap(maps, 0);
  EXPECT_FLOAT_EQ(c.at<float>(5, 7), 0.6f);
  EXPECT_FLOAT_EQ(c.at<float>(0, 0), 0.0f);
}

TEST(TwoPoint, RefusesMapsItCannotRead) {
  const TwoPointDecoder decoder{TwoPointOptions{}};
  EXPECT_THROW(decoder.decode(emptyMaps(1), image448()), UsageError);
  GraspMaps qaw;
  qaw.encoding = MapEncoding::QualityAngleWidth;
  qaw.image_size = cv::Size(448, 448);
  qaw.branches = {std::vector<cv::Mat>(4, cv::Mat::zeros(8, 8, CV_32FC1))};
  EXPECT_THROW(decoder.decode(qaw, image448()), UsageError);
  plugin::Params p = plugin::Params::defaults(TwoPointDecoder::schema());
  p.set("second_branch", std::int64_t(0));
  EXPECT_THROW(TwoPointDecoder{p}, InputError);
}

}  // namespace
}  // namespace fewgrasp::two_point
