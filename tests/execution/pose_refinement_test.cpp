// Sub-cell pose from the depth image: p1, p2 and the axis refined around a decoded two-point
// grasp, refusals, the hole's rim fit, and the in-hand tip prediction.
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/depth_search.h"
#include "fewgrasp/execution/error_histogram.h"
#include "fewgrasp/execution/grasp_candidates.h"
#include "fewgrasp/execution/in_hand_estimate.h"
#include "fewgrasp/execution/pose_refinement.h"
#include "fewgrasp/execution/pose_run_log.h"
#include "fewgrasp/execution/simulated_arm.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/world/families.h"
#include "fewgrasp/world/renderer.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;
using namespace fewgrasp::execution::test;

namespace {

RgbdImage look(const world::Scene& s) { return world::Renderer(world::defaultCamera()).render(s).image; }

// A two-point grasp as a decoder would give it: p1 and p2 at robot-frame table points seen
// at their surface height, the object angle from their pixels.
DecodedGrasp decodedAt(const RgbdImage& view, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double yaw) {
  DecodedGrasp g;
  const Eigen::Vector2d a = view.camera.robotToPixel(p1), b = view.camera.robotToPixel(p2);
  g.pixel.x = a.x();
  g.pixel.y = a.y();
  g.robot.position = p1;
  g.robot.yaw_rad = yaw;
  g.robot.width_m = 0.03;
  g.second_point_px = b;
  double deg = std::atan2(-(b.y() - a.y()), b.x() - a.x()) * 180.0 / M_PI;
  g.object_angle_deg = deg < 0 ? deg + 360 : deg;
  return g;
}

}  // namespace

TEST(PoseRefinement, PointsHalfACellOffAndAnAxisSevenDegreesOffAreMovedOntoTheBottlesMidline) {
  world::Scene s;
  const world::Pose2 at{0.45, 0.02, 0.4, 0.0};
  s.add(bottle("bottle"), at);
  const RgbdImage view = look(s);
  // p1 8 mm across the body, p2 7 degrees round and 6 mm aside: a decoder half a cell off.
  const Eigen::Vector3d p1 = at.toRobot({0.0, 0.008}, 0.05);
  const Eigen::Vector3d p2 = at.toRobot({0.085 * std::cos(0.12), 0.085 * std::sin(0.12) + 0.006}, 0.035);
  const DecodedGrasp g = decodedAt(view, p1, p2, 0.4 + M_PI / 2 + 0.1);
  const PoseError before = poseError(decodedPose(g, view).p1, decodedPose(g, view).p2, decodedPose(g, view).head_yaw_rad,
                                     s.objects[0]);
  const PoseRefinement r = refinePose(view, g);
  ASSERT_TRUE(r.ok()) << r.reason;
  const PoseError after = poseError(r.pose->p1.head<2>(), r.pose->p2.head<2>(), r.pose->head_yaw_rad, s.objects[0]);
  EXPECT_GT(before.p1_mm, 7.0);
  EXPECT_GT(before.axis_deg, 5.0);
  EXPECT_LT(after.p1_mm, 1.0) << describe(after);
  EXPECT_LT(after.axis_deg, 0.7) << describe(after);
  EXPECT_LT(after.p2_mm, before.p2_mm);
  EXPECT_GT(r.pose->elongation, 2.0);
  // The object angle is the image angle of the refined p1 -> p2, in [0, 360), on both points.
  const DecodedGrasp moved = refinedGrasp(g, *r.pose, view);
  ASSERT_TRUE(moved.object_angle_deg);
  EXPECT_GE(*moved.object_angle_deg, 0.0);
  EXPECT_LT(*moved.object_angle_deg, 360.0);
  EXPECT_DOUBLE_EQ(*moved.object_angle_deg, r.pose->object_angle_deg);
  const Eigen::Vector2d d = *moved.second_point_px - Eigen::Vector2d(moved.pixel.x, moved.pixel.y);
  double seen = std::atan2(-d.y(), d.x()) * 180.0 / M_PI;
  if (seen < 0) seen += 360;
  EXPECT_NEAR(seen, *moved.object_angle_deg, 1e-6);
  // It closes across the refined axis.
  EXPECT_NEAR(std::cos(moved.robot.yaw_rad - r.pose->head_yaw_rad), 0.0, 1e-9);
}

TEST(PoseRefinement, TheHeadStaysOnTheSideTheDecoderSawItOn) {
  world::Scene s;
  const world::Pose2 at{0.45, 0.0, 0.0, 0.0};
  s.add(bottle("bottle"), at);
  const RgbdImage view = look(s);
  const DecodedGrasp g = decodedAt(view, at.toRobot({0.0, 0.0}, 0.05), at.toRobot({-0.05, 0.0}, 0.05), M_PI / 2);
  const PoseRefinement r = refinePose(view, g);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(r.pose->axis.x(), -1.0, 1e-3);  // towards the foot, as decoded: the depth does not overrule it
}

TEST(PoseRefinement, AMugAsWideAsItIsLongTakesItsAxisFromTheSlopeOfItsBody) {
  for (int k = 0; k < 4; ++k) {
    Rng rng{std::uint64_t(k)};
    const auto mug = std::make_shared<const world::ObjectModel>(world::family("mug").build("mug", rng));
    world::Scene s;
    const world::Pose2 at{0.45, 0.0, 0.3 + 0.7 * k, 0.0};
    s.add(mug, at);
    const RgbdImage view = look(s);
    const auto& pt = mug->points.front();
    const DecodedGrasp g = decodedAt(view, at.toRobot(pt.position, 0.05), at.toRobot(*pt.second_point, 0.05), 0.0);
    const PoseRefinement r = refinePose(view, g);
    ASSERT_TRUE(r.ok()) << r.reason;
    if (r.pose->elongation < PoseRefinementOptions{}.min_elongation) {
      EXPECT_TRUE(r.pose->axis_from_slope);
    }
    const PoseError e = poseError(r.pose->p1.head<2>(), r.pose->p2.head<2>(), r.pose->head_yaw_rad, s.objects[0]);
    EXPECT_LT(e.axis_deg, 1.0) << k << ": " << describe(e);
  }
}

TEST(PoseRefinement, ASquareOutlineHasAnAmbiguousAxis) {
  world::Scene s;
  s.add(block("cube", 0.06, 0.06, 0.05), {0.45, 0.0, 0.3, 0.0});
  const RgbdImage view = look(s);
  const DecodedGrasp g = decodedAt(view, {0.45, 0.0, 0.05}, {0.47, 0.0, 0.05}, 0.0);
  const PoseRefinement r = refinePose(view, g);
  EXPECT_EQ(r.refusal, PoseRefusal::AxisAmbiguous) << r.reason;
  EXPECT_FALSE(r.ok());
}

TEST(PoseRefinement, AP2NearTheMiddleOfTheObjectIsNoHead) {
  world::Scene s;
  s.add(bottle("bottle"), {0.45, 0.0, 0.0, 0.0});
  const RgbdImage view = look(s);
  const DecodedGrasp g = decodedAt(view, {0.40, 0.0, 0.05}, {0.455, 0.0, 0.05}, M_PI / 2);
  const PoseRefinement r = refinePose(view, g);
  EXPECT_EQ(r.refusal, PoseRefusal::HeadNotFound) << r.reason;
}

TEST(PoseRefinement, AP1OnBareTableFindsNoObject) {
  world::Scene s;
  s.add(bottle("bottle"), {0.45, 0.0, 0.0, 0.0});
  const RgbdImage view = look(s);
  const DecodedGrasp g = decodedAt(view, {0.45, 0.15, 0.0}, {0.50, 0.15, 0.0}, M_PI / 2);
  EXPECT_EQ(refinePose(view, g).refusal, PoseRefusal::NoObject);
}

TEST(PoseRefinement, AGraspWithoutASecondPointIsMisuse) {
  world::Scene s;
  const RgbdImage view = look(s);
  DecodedGrasp g;
  EXPECT_THROW(refinePose(view, g), UsageError);
}

TEST(PoseRefinement, OtherGraspsAlongTheAxisStayOnTheBody) {
  world::Scene s;
  s.add(bottle("bottle"), {0.45, 0.0, 0.0, 0.0});
  const RgbdImage view = look(s);
  const PoseRefinement r = refinePose(view, decodedAt(view, {0.45, 0.0, 0.05}, {0.535, 0.0, 0.035}, M_PI / 2));
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto offsets = graspOffsetsAlongAxis(*r.pose, 20, 0.01);
  ASSERT_GE(offsets.size(), 5u);
  EXPECT_DOUBLE_EQ(offsets.front(), 0.0);
  for (const double o : offsets) {
    const double x = 0.45 + o;  // the axis is robot +x here
    EXPECT_GT(x, 0.45 - 0.06);  // the body: x in [0.39, 0.51]; the neck beyond is too narrow
    EXPECT_LE(x, 0.45 + 0.06 + 1e-6) << o;
  }
}

TEST(HoleRim, TheRimFitFindsTheSquareHolesCentreToHalfAMillimetre) {
  world::Scene s;
  s.add(holeBlock("block", 0.013), {0.52, -0.08, 0.35, 0.0});
  const RgbdImage view = look(s);
  const auto coarse = locateHole(view);
  ASSERT_TRUE(coarse);
  const auto rim = refineHoleRim(view, *coarse);
  ASSERT_TRUE(rim);
  const Eigen::Vector2d truth(0.52, -0.08);
  EXPECT_LT((rim->centre.head<2>() - truth).norm(), 0.0005) << (coarse->centre.head<2>() - truth).norm();
  EXPECT_GE(rim->rim_points, 36);
}

TEST(HoleRim, NoTopFaceRoundTheEstimateGivesNoRim) {
  world::Scene s;
  const RgbdImage view = look(s);
  HoleEstimate e;
  e.centre = {0.45, 0.0, 0.0};
  e.rim_height_m = 0.03;
  EXPECT_FALSE(refineHoleRim(view, e));
}

TEST(InHandEstimate, TheTipPredictedFromTheRefinedPoseIsWhereTheSimulatedHandHoldsIt) {
  world::Scene s;
  const world::Pose2 at{0.40, 0.10, 0.25, 0.0};
  s.add(peg("peg", 0.02), at);
  const RgbdImage view = look(s);
  const PoseRefinement r =
      refinePose(view, decodedAt(view, at.toRobot({-0.01, 0.004}, 0.02), at.toRobot({0.037, 0.0}, 0.02), 0.25 + M_PI / 2));
  ASSERT_TRUE(r.ok()) << r.reason;
  // The command: across the refined axis at the refined p1 (2 mm off along the closing line,
  // which the fingers take out), tips half-way down.
  InstanceGrasp cmd;
  cmd.yaw_rad = r.pose->head_yaw_rad + M_PI / 2;
  cmd.position = r.pose->p1 + 0.002 * Eigen::Vector3d(std::cos(cmd.yaw_rad), std::sin(cmd.yaw_rad), 0.0);
  cmd.position.z() = 0.01;
  cmd.width_m = 0.034;
  SimulatedArm arm;
  ASSERT_TRUE(arm.grasp(s, cmd).held());
  const int turn = 1;  // the tip (along +axis) is right of the closing direction: +1 points it down
  const Eigen::Vector3d real = arm.turnedOffset({0.037, 0.0}, turn);
  const InHandEstimate e = estimateTurnedSecondPoint(*r.pose, cmd, turn);
  EXPECT_LT((real - e.turned_offset).head<2>().norm(), 0.001);
  EXPECT_NEAR(e.centring_shift_m, 0.002, 0.001);
}

TEST(ErrorHistogram, DrawsOnePanelPerErrorWithItsTolerance) {
  HistogramPanel p{"tip", "mm", {{"refined", {0.1, 0.5, 2.5, 1.0}, {40, 120, 210}}}, 2.0};
  const cv::Mat one = drawHistograms("t", {p});
  const cv::Mat three = drawHistograms("t", {p, p, p});
  EXPECT_EQ(one.type(), CV_8UC3);
  EXPECT_GT(three.rows, one.rows);
  EXPECT_GT(three.cols, one.cols);
  EXPECT_LT(cv::mean(one)[0], 255.0);  // something was drawn
}
