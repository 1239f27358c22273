// clearOpening / graspCommand: the opening widens until the fingers come down beside the
// object seen in the depth image, not on it.
#include "fewgrasp/execution/grasp_command.h"

#include <gtest/gtest.h>

#include "fewgrasp/execution/grasp_outcome.h"
#include "fewgrasp/world/renderer.h"
#include "test_objects.h"

namespace fewgrasp::execution {
namespace {

using test::block;

// A top-down command at the middle of the block at `pose`, closing along the block's y axis,
// finger tips `tip_z` above the table.
InstanceGrasp acrossY(const world::Pose2& pose, double width_m, double tip_z) {
  InstanceGrasp g;
  g.position = pose.toRobot({0, 0}, tip_z);
  g.yaw_rad = pose.yaw_rad + M_PI / 2;
  g.width_m = width_m;
  return g;
}

RgbdImage viewOf(const world::Scene& s) { return world::Renderer(world::defaultCamera()).render(s).image; }

// The view of one 100 mm long, 30 mm high block at `pose`, `across_m` along the closing direction.
RgbdImage blockView(const world::Pose2& pose, double across_m) {
  world::Scene s;
  s.add(block("b", 0.10, across_m, 0.03), pose);
  return viewOf(s);
}

const world::Pose2 kMiddle{0.45, 0.0, 0.0, 0.0};

// A decoded grasp of `robot`'s position and yaw, at the pixel where the camera sees that
// position at height `surface_z` (the top of what is grasped).
DecodedGrasp decodedAt(const RgbdImage& view, const InstanceGrasp& robot, double surface_z) {
  DecodedGrasp d;
  d.robot = robot;
  const Eigen::Vector2d px =
      view.camera.robotToPixel(Eigen::Vector3d(robot.position.x(), robot.position.y(), surface_z));
  d.pixel.x = px.x();
  d.pixel.y = px.y();
  return d;
}

TEST(ClearOpening, ANarrowOpeningOverABlockWidensToJustBeyondIt) {
  const world::Pose2 pose{0.48, 0.03, 0.5, 0.0};  // turned: the footprint is not axis-aligned
  const auto opening = clearOpening(blockView(pose, 0.04), acrossY(pose, 0.02, 0.01), GripperModel{}, 0.002, 0.0);
  ASSERT_TRUE(opening);
  // The top face seen from above is the block's 40 mm (its walls add a little at the image's
  // edge of view); the pads must not come down on it.
  EXPECT_GE(*opening, 0.040);
  EXPECT_LE(*opening, 0.046);
}

TEST(ClearOpening, TheMarginKeepsThatMuchMoreOnEachSide) {
  const world::Pose2 pose = kMiddle;
  const RgbdImage view = blockView(pose, 0.04);
  const auto bare = clearOpening(view, acrossY(pose, 0.02, 0.01), GripperModel{}, 0.002, 0.0);
  const auto kept = clearOpening(view, acrossY(pose, 0.02, 0.01), GripperModel{}, 0.002, 0.005);
  ASSERT_TRUE(bare && kept);
  EXPECT_NEAR(*kept - *bare, 0.010, 0.002);
}

TEST(ClearOpening, AnOpeningThatAlreadyClearsIsKept) {
  const world::Pose2 pose = kMiddle;
  const auto opening = clearOpening(blockView(pose, 0.04), acrossY(pose, 0.06, 0.01), GripperModel{}, 0.002, 0.0);
  ASSERT_TRUE(opening);
  EXPECT_DOUBLE_EQ(*opening, 0.06);
}

TEST(ClearOpening, SurfaceBelowTheTipsDoesNotBlock) {
  const world::Pose2 pose = kMiddle;
  // Tips 35 mm up: above the 30 mm block, nothing is in the fingers' way.
  const auto opening = clearOpening(blockView(pose, 0.04), acrossY(pose, 0.02, 0.035), GripperModel{}, 0.002, 0.0);
  ASSERT_TRUE(opening);
  EXPECT_DOUBLE_EQ(*opening, 0.02);
}

TEST(ClearOpening, AnObjectWiderThanTheStrokeHasNoClearOpening) {
  // 100 mm across, the stroke is 85 mm.
  EXPECT_FALSE(clearOpening(blockView(kMiddle, 0.10), acrossY(kMiddle, 0.02, 0.01), GripperModel{}, 0.002, 0.0));
}

TEST(ClearOpening, ANeighbourUnderAWidenedFingerPushesItFurther) {
  world::Scene s;
  const world::Pose2 pose{0.45, 0.0, 0.0, 0.0};
  s.add(block("b", 0.10, 0.03, 0.03), pose);
  // A 6 mm strip 4 mm beside the block on the +y side: the finger (9 mm thick) does not fit
  // in the gap and must go beyond the strip.
  s.add(block("strip", 0.10, 0.006, 0.02), {0.45, 0.015 + 0.004 + 0.003, 0.0, 0.0});
  const auto opening = clearOpening(viewOf(s), acrossY(pose, 0.02, 0.01), GripperModel{}, 0.002, 0.0);
  ASSERT_TRUE(opening);
  // Beyond the strip's far edge, 25 mm out (a pixel, about a millimetre, either way).
  EXPECT_GE(*opening, 0.048);
  EXPECT_LE(*opening, 0.058);
}

TEST(GraspCommand, WidensOnlyWhenAskedTo) {
  const world::Pose2 pose = kMiddle;
  const RgbdImage view = blockView(pose, 0.04);
  const DecodedGrasp d = decodedAt(view, acrossY(pose, 0.02, 0.03), 0.03);
  CommandOptions o;
  o.widen_to_clear = false;
  const auto plain = graspCommand(d, view, GripperModel{}, o);
  ASSERT_TRUE(plain);
  EXPECT_NEAR(plain->width_m, 0.02 + o.opening_margin_m, 1e-12);
  o.widen_to_clear = true;
  const auto widened = graspCommand(d, view, GripperModel{}, o);
  ASSERT_TRUE(widened);
  EXPECT_GE(widened->width_m, 0.040 + 2 * o.finger_margin_m);
}

TEST(GraspCommand, APartLyingOnAWideBlockIsPinchedAboveTheBlockNotBesideIt) {
  // A 20 mm wide, 12 mm high bar across the top of a 100 mm square block 40 mm high: the bar's
  // top is 52 mm up, so the tips would go to 26 mm, inside the block, which no opening within
  // the stroke clears. Raised, they close on the bar above the block, and it holds.
  world::Scene s;
  s.add(block("base", 0.10, 0.10, 0.04), kMiddle);
  s.add(block("bar", 0.09, 0.02, 0.012), {kMiddle.x, kMiddle.y, 0.0, 0.04});
  const RgbdImage view = viewOf(s);
  const DecodedGrasp d = decodedAt(view, acrossY(kMiddle, 0.02, 0.0), 0.052);
  CommandOptions o;
  o.raise_to_clear = false;
  const auto deep = graspCommand(d, view, GripperModel{}, o);
  ASSERT_TRUE(deep);
  EXPECT_NEAR(deep->position.z(), 0.026, 0.002);
  EXPECT_FALSE(clearOpening(view, *deep, GripperModel{}, o.finger_clearance_m, o.finger_margin_m));
  o.raise_to_clear = true;
  const auto raised = graspCommand(d, view, GripperModel{}, o);
  ASSERT_TRUE(raised);
  EXPECT_GT(raised->position.z(), 0.040 + o.finger_clearance_m - 1e-9);
  EXPECT_LE(raised->position.z(), 0.052 - o.min_grip_depth_m + 0.002);
  EXPECT_TRUE(clearOpening(view, *raised, GripperModel{}, o.finger_clearance_m, o.finger_margin_m));
  const GraspOutcome held = evaluateGrasp(s, GripperModel{}, *raised);
  EXPECT_TRUE(held.held()) << held.reason;
  EXPECT_EQ(s.objects[std::size_t(held.object)].model->id, "bar");
}

}  // namespace
}  // namespace fewgrasp::execution
