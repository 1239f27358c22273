// template_match: finds a moved and turned object and carries the demonstrated grasp with it.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "template_match_policy.h"
#include "flat_image.h"

namespace fewgrasp::template_match {
namespace {

RgbdImage table() { return test::flatImage(448, 500, 0.60f, cv::Scalar(120, 110, 100)); }

/// Rotates a point given relative to `c` counter-clockwise as seen by `deg`.
cv::Point2d turn(cv::Point2d d, double deg) {
  const double a = deg * M_PI / 180;
  return {d.x * std::cos(a) + d.y * std::sin(a), -d.x * std::sin(a) + d.y * std::cos(a)};
}

/// Draws an L-shaped block (two bars) of colour `rgb` centred at c, turned by deg; returns its mask.
cv::Mat drawL(RgbdImage& im, cv::Point2d c, double deg, cv::Scalar rgb) {
  cv::Mat mask = cv::Mat::zeros(im.rgb.size(), CV_8UC1);
  const std::vector<std::vector<cv::Point2d>> bars = {
      {{-40, -10}, {40, -10}, {40, 10}, {-40, 10}},    // long bar
      {{20, 10}, {40, 10}, {40, 45}, {20, 45}}};       // short arm
  for (const auto& bar : bars) {
    std::vector<cv::Point> poly;
    for (const auto& p : bar) poly.push_back(c + turn(p, deg));
    cv::fillConvexPoly(mask, poly, cv::Scalar(255));
  }
  im.rgb.setTo(rgb, mask);
  im.depth.setTo(0.56f, mask);
  // A second colour patch so that orientation is visible in RGB too.
  cv::circle(im.rgb, c + turn({-30, 0}, deg), 6, cv::Scalar(250, 250, 250), -1);
  return mask;
}

cv::Mat drawBar(RgbdImage& im, cv::Point2d c, double deg, cv::Scalar rgb) {
  cv::Mat mask = cv::Mat::zeros(im.rgb.size(), CV_8UC1);
  std::vector<cv::Point> poly;
  for (const auto& p : std::vector<cv::Point2d>{{-30, -8}, {30, -8}, {30, 8}, {-30, 8}}) poly.push_back(c + turn(p, deg));
  cv::fillConvexPoly(mask, poly, cv::Scalar(255));
  im.rgb.setTo(rgb, mask);
  im.depth.setTo(0.57f, mask);
  return mask;
}

struct Best {
  cv::Point2d pixel;
  double angle = 0, width = 0, score = 0;
};
Best argmax(const GraspMaps& maps, int b) {
  double v;
  cv::Point p;
  cv::minMaxLoc(maps.branches[b][0], nullptr, &v, nullptr, &p);
  const double cw = maps.cellWidthPx();
  Best r;
  r.pixel = {(p.x + 0.5) * cw - 0.5, (p.y + 0.5) * cw - 0.5};
  r.angle = 0.5 * std::atan2(maps.branches[b][2].at<float>(p), maps.branches[b][1].at<float>(p)) * 180 / M_PI;
  r.angle = wrapGraspAngleDeg(r.angle);
  r.width = maps.branches[b][3].at<float>(p) * maps.width_scale_px;
  r.score = v;
  return r;
}

// Also guards against matching bare table: before the low-energy guard, OpenCV's masked
// TM_CCOEFF_NORMED scored flat table patches up to 1 and o1 was "found" at (86.5, 36.5).
TEST(TemplateMatch, FollowsTheTargetsThroughAShiftAndATurn) {
  // Support: o1 (red L) and o2 (blue bar), demonstrated grasps on the L's arm and the bar's end.
  RgbdImage support = table();
  const cv::Point2d l0(150, 160), bar0(320, 300);
  const cv::Mat ml = drawL(support, l0, 0, {220, 30, 30});
  const cv::Mat mb = drawBar(support, bar0, 0, {30, 40, 220});
  SupportExample ex;
  ex.image = support;
  DemonstratedGrasp d1;
  d1.grasp = {l0.x + 30, l0.y + 35, 0.0, 40, 1};  // across the arm
  d1.mask = ml;
  DemonstratedGrasp d2;
  d2.grasp = {bar0.x + 20, bar0.y, 90.0, 30, 1};  // across the bar near one end
  d2.mask = mb;
  ex.targets = {d1, d2};
  SupportSet set;
  set.examples = {ex};

  // Query: the L turned by 90 deg and moved, the bar turned by 45 deg, a green L as distractor.
  RgbdImage query = table();
  const cv::Point2d l1(300, 140), bar1(140, 330);
  drawL(query, l1, 90, {220, 30, 30});
  drawBar(query, bar1, 45, {30, 40, 220});
  drawL(query, {330, 340}, 0, {40, 200, 40});

  TemplateMatchPolicy policy{MatchOptions{}};
  policy.adapt(set);
  const GraspMaps maps = policy.predict(query);
  ASSERT_NO_THROW(maps.validate());
  ASSERT_EQ(maps.branches.size(), 2u);

  const Best o1 = argmax(maps, 0);
  const cv::Point2d expect1 = l1 + turn({30, 35}, 90);
  EXPECT_LT(cv::norm(o1.pixel - expect1), 6.0) << o1.pixel << " vs " << expect1;
  EXPECT_LT(graspAngleDistanceDeg(o1.angle, 90.0), 1.0) << o1.angle;
  EXPECT_NEAR(o1.width, 40, 1e-3);
  EXPECT_GT(o1.score, 0.8);

  const Best o2 = argmax(maps, 1);
  const cv::Point2d expect2 = bar1 + turn({20, 0}, 45);
  const cv::Point2d other_end = bar1 + turn({-20, 0}, 45);  // a bar is symmetric: either end
  EXPECT_LT(std::min(cv::norm(o2.pixel - expect2), cv::norm(o2.pixel - other_end)), 6.0) << o2.pixel;
  EXPECT_LT(graspAngleDistanceDeg(o2.angle, 135.0), 1.0) << o2.angle;
}

TEST(TemplateMatch, WithoutSupportEveryMapIsZero) {
  TemplateMatchPolicy policy{MatchOptions{}};
  const GraspMaps maps = policy.predict(table());
  ASSERT_EQ(maps.branches.size(), 2u);
  EXPECT_EQ(cv::countNonZero(maps.branches[0][0]), 0);
  EXPECT_TRUE(policy.info().needs_support);
}

TEST(TemplateMatch, CropWithoutMaskIsASquareAroundTheGrasp) {
  RgbdImage im = table();
  DemonstratedGrasp d;
  d.grasp = {100, 120, 30, 50, 1};
  MatchOptions o;
  const Template t = makeTemplate(im, d, o);
  EXPECT_EQ(t.image.size(), cv::Size(48, 48));
  EXPECT_NEAR(t.grasp_offset.x, 0.25, 1e-9);  // crop centre at 99.5
  EXPECT_EQ(t.image.type(), CV_32FC4);
  d.grasp.x = -500;
  EXPECT_THROW(makeTemplate(im, d, o), InputError);
}

}  // namespace
}  // namespace fewgrasp::template_match
