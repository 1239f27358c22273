// Each failure cause of the grasp outcome model, in a scene built so that it is the cause.
#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/grasp_outcome.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;
using namespace fewgrasp::execution::test;

namespace {

constexpr double kAcrossX = M_PI / 2;  // closing along robot y: across an object lying along x

world::Scene oneBlock(double width = 0.03, double height = 0.02) {
  world::Scene s;
  s.add(block("target", 0.08, width, height), {0.45, 0.0, 0.0, 0.0});
  return s;
}

}  // namespace

TEST(GraspOutcome, HoldsABlockGraspedAcrossItsWidth) {
  const auto o = evaluateGrasp(oneBlock(), GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(o.status, GraspStatus::Held) << o.reason;
  EXPECT_EQ(o.object, 0);
  EXPECT_EQ(o.part, "body");
  EXPECT_NEAR(o.part_width_m, 0.03, 0.001);
}

TEST(GraspOutcome, OpeningBeyondTheStrokeIsRefused) {
  const auto o = evaluateGrasp(oneBlock(), GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.10));
  EXPECT_EQ(o.status, GraspStatus::OpeningOutOfRange);
  EXPECT_NE(o.reason.find("100.0 mm"), std::string::npos) << o.reason;
}

TEST(GraspOutcome, FingerLandingOnANeighbourIsACollision) {
  world::Scene s = oneBlock();
  // A taller block right beside the target, where the second finger comes down.
  s.add(block("neighbour", 0.04, 0.012, 0.04), {0.45, 0.03, 0.0, 0.0});
  const auto o = evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.04));
  EXPECT_EQ(o.status, GraspStatus::FingerCollision) << o.reason;
  EXPECT_EQ(o.obstacle, 1);
  EXPECT_NE(o.reason.find("neighbour"), std::string::npos) << o.reason;
  // With the neighbour out of the finger's way the same grasp holds.
  s.objects[1].pose.y = 0.06;
  EXPECT_EQ(evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.04)).status, GraspStatus::Held);
}

TEST(GraspOutcome, PalmHittingATallObjectIsACollision) {
  world::Scene s = oneBlock();
  // 80 mm tall, off the grasp line and clear of the fingers, but under the palm.
  s.add(block("tower", 0.01, 0.02, 0.08), {0.45 + 0.022, 0.0, 0.0, 0.0});
  const auto o = evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(o.status, GraspStatus::FingerCollision) << o.reason;
  EXPECT_EQ(o.obstacle, 1);
  EXPECT_NE(o.reason.find("palm"), std::string::npos) << o.reason;
}

TEST(GraspOutcome, TipsBelowTheTableCollideWithIt) {
  const auto o = evaluateGrasp(oneBlock(), GripperModel{}, grasp(0.45, 0, -0.002, kAcrossX, 0.045));
  EXPECT_EQ(o.status, GraspStatus::FingerCollision);
  EXPECT_EQ(o.obstacle, -1);
}

TEST(GraspOutcome, OpeningNarrowerThanThePartIsTooNarrow) {
  const auto o = evaluateGrasp(oneBlock(0.03), GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.025));
  EXPECT_EQ(o.status, GraspStatus::TooNarrow) << o.reason;
  EXPECT_EQ(o.object, 0);
  EXPECT_NEAR(o.part_width_m, 0.03, 0.001);
}

TEST(GraspOutcome, AFingerOnAWiderPartBesideTheGraspLineSaysSo) {
  // A 20 mm shaft along x with a 50 mm wide knob starting 8 mm from the grasp line: the
  // opening fits the shaft, but a finger's 22 mm pad reaches over the knob.
  world::ObjectModel m{"peg", "peg", {}, {}};
  m.parts.push_back(prism("shaft", rect(-0.05, -0.01, 0.008, 0.01), 0.02));
  m.parts.push_back(prism("knob", rect(0.008, -0.025, 0.03, 0.025), 0.02));
  m.points.push_back(point("shaft", {0, 0}, 0.03));
  m.validate();
  world::Scene s;
  s.add(std::make_shared<const world::ObjectModel>(m), {0.45, 0.0, 0.0, 0.0});
  const auto o = evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.035));
  EXPECT_EQ(o.status, GraspStatus::TooNarrow) << o.reason;
  EXPECT_NEAR(o.part_width_m, 0.02, 0.001);
  EXPECT_NE(o.reason.find("beside the grasp line"), std::string::npos) << o.reason;
  // Well away from the knob the same opening holds the shaft.
  EXPECT_EQ(evaluateGrasp(s, GripperModel{}, grasp(0.41, 0, 0.01, kAcrossX, 0.035)).status, GraspStatus::Held);
}

TEST(GraspOutcome, ClosingOnEmptyTableMisses) {
  const auto o = evaluateGrasp(oneBlock(), GripperModel{}, grasp(0.30, 0.1, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(o.status, GraspStatus::Missed);
  EXPECT_EQ(o.object, -1);
  // Above the block's top the fingers close on air too.
  EXPECT_EQ(evaluateGrasp(oneBlock(), GripperModel{}, grasp(0.45, 0, 0.03, kAcrossX, 0.045)).status,
            GraspStatus::Missed);
}

TEST(GraspOutcome, ClosingOnASliverThinnerThanTheScanStepMisses) {
  // Tips just under the top of a dome: the material there is a disc of well under a scan step
  // (0.5 mm) at the grasp centre, which the closing scans from the finger sides step over.
  // Both scans finding nothing once indexed a part of "no object" (a crash on an assembly).
  world::ObjectModel m{"dome", "dome", {}, {}};
  world::Part dome = prism("dome", {}, 0.03);
  for (int i = 0; i < 24; ++i)
    dome.outline.emplace_back(0.02 * std::cos(2 * M_PI * i / 24), 0.02 * std::sin(2 * M_PI * i / 24));
  dome.profile.kind = world::ProfileKind::Dome;
  m.parts.push_back(dome);
  m.points.push_back(point("dome", {0, 0}, 0.034));
  m.validate();
  world::Scene s;
  s.add(std::make_shared<const world::ObjectModel>(m), {0.45, 0.0, 0.0, 0.0});
  const auto o = evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.03 * (1 - 1e-5), kAcrossX, 0.0403));
  EXPECT_EQ(o.status, GraspStatus::Missed) << o.reason;
  EXPECT_NE(o.reason.find("sliver"), std::string::npos) << o.reason;
}

TEST(GraspOutcome, ClosingOnTwoTouchingObjectsIsReported) {
  world::Scene s;
  s.add(block("a", 0.06, 0.02, 0.02), {0.45, -0.012, 0.0, 0.0});
  s.add(block("b", 0.06, 0.02, 0.02), {0.45, 0.012, 0.0, 0.0});
  const auto o = evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.06));
  EXPECT_EQ(o.status, GraspStatus::TwoObjects) << o.reason;
  EXPECT_NE(o.reason.find("a and b"), std::string::npos) << o.reason;
}

TEST(GraspOutcome, SqueezingFeathersDamagesThemButTheCorkHolds) {
  world::Scene s;
  s.add(shuttlecock("shuttle"), {0.45, 0.0, 0.0, 0.0});
  const auto feathers = evaluateGrasp(s, GripperModel{}, grasp(0.50, 0, 0.012, kAcrossX, 0.07));
  EXPECT_EQ(feathers.status, GraspStatus::Damaged) << feathers.reason;
  EXPECT_EQ(feathers.part, "feathers");
  const auto cork = evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.012, kAcrossX, 0.04));
  EXPECT_EQ(cork.status, GraspStatus::Held) << cork.reason;
}

TEST(GraspOutcome, HammerHeldByTheTailSlipsButNotNearTheHead) {
  world::Scene s;
  s.add(hammer("hammer"), {0.45, 0.0, 0.0, 0.0});
  const GripperModel g;
  const auto tail = evaluateGrasp(s, g, grasp(0.45 - 0.08, 0, 0.01, kAcrossX, 0.042));
  EXPECT_EQ(tail.status, GraspStatus::Slipped) << tail.reason;
  EXPECT_GT(tail.weight_torque_nm, tail.friction_torque_nm);
  const auto near_head = evaluateGrasp(s, g, grasp(0.45 + 0.06, 0, 0.01, kAcrossX, 0.042));
  EXPECT_EQ(near_head.status, GraspStatus::Held) << near_head.reason;
  EXPECT_LT(near_head.weight_torque_nm, near_head.friction_torque_nm);
  // A stronger grip holds even the tail: the slip is friction against torque, nothing else.
  GripperModel strong = g;
  strong.grip_force_n = 200;
  EXPECT_EQ(evaluateGrasp(s, strong, grasp(0.45 - 0.08, 0, 0.01, kAcrossX, 0.042)).status, GraspStatus::Held);
}

// A half-cylinder of radius 12 mm lying along x (widest at the table), friction `mu`.
world::Scene lyingHalfCylinder(double mu) {
  world::ObjectModel m{"rod", "rod", {}, {}};
  world::Part rod = prism("rod", rect(-0.04, -0.012, 0.04, 0.012), 0.012, 700, mu);
  rod.profile.kind = world::ProfileKind::CylinderX;
  m.parts.push_back(rod);
  m.points.push_back(point("rod", {0, 0}, 0.034));
  m.validate();
  world::Scene s;
  s.add(std::make_shared<const world::ObjectModel>(m), {0.45, 0.0, 0.0, 0.0});
  return s;
}

TEST(GraspOutcome, PadsOnAFlankSteeperThanTheFrictionAngleSqueezeThePartOut) {
  // On a round section the flank at height z is tilted asin(z / r) above the squeeze: 30
  // degrees half-way up, 14.5 degrees a quarter of the way. mu 0.5 holds within 26.6 degrees.
  const auto high = evaluateGrasp(lyingHalfCylinder(0.5), GripperModel{}, grasp(0.45, 0, 0.006, kAcrossX, 0.034));
  EXPECT_EQ(high.status, GraspStatus::Slipped) << high.reason;
  EXPECT_NEAR(high.flank_deg, 30.0, 1.0);
  EXPECT_NE(high.reason.find("friction angle"), std::string::npos) << high.reason;
  const auto low = evaluateGrasp(lyingHalfCylinder(0.5), GripperModel{}, grasp(0.45, 0, 0.003, kAcrossX, 0.034));
  EXPECT_EQ(low.status, GraspStatus::Held) << low.reason;
  EXPECT_NEAR(low.flank_deg, 14.5, 1.0);
  // A grippier surface (mu 0.8: 38.7 degrees) holds half-way up too, with less friction to
  // spare than on a vertical wall.
  const auto grippy = evaluateGrasp(lyingHalfCylinder(0.8), GripperModel{}, grasp(0.45, 0, 0.006, kAcrossX, 0.034));
  EXPECT_EQ(grippy.status, GraspStatus::Held) << grippy.reason;
  EXPECT_LT(grippy.friction_torque_nm, 2 * 0.8 * GripperModel{}.grip_force_n * GripperModel{}.pad_torsion_radius_m);
}

TEST(GraspOutcome, VerticalWallsHaveNoFlankTilt) {
  const auto o = evaluateGrasp(oneBlock(), GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  ASSERT_EQ(o.status, GraspStatus::Held) << o.reason;
  EXPECT_DOUBLE_EQ(o.flank_deg, 0.0);
}

TEST(GraspOutcome, ObjectHeavierThanThePadsHoldSlips) {
  world::Scene s;
  s.add(block("lead", 0.08, 0.03, 0.02, 200000.0), {0.45, 0.0, 0.0, 0.0});  // ~9.6 kg
  const auto o = evaluateGrasp(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(o.status, GraspStatus::Slipped) << o.reason;
  EXPECT_NE(o.reason.find("heavier"), std::string::npos) << o.reason;
}

TEST(GraspOutcome, InvalidGripperIsMisuse) {
  GripperModel g;
  g.finger_width_m = 0;
  EXPECT_THROW(evaluateGrasp(oneBlock(), g, grasp(0.45, 0, 0.01, kAcrossX, 0.045)), UsageError);
}

TEST(GraspOutcome, TipHeightIsHalfwayDownButNeverTooLow) {
  EXPECT_DOUBLE_EQ(graspTipHeight(0.02, 0.03), 0.01);
  EXPECT_DOUBLE_EQ(graspTipHeight(0.10, 0.03), 0.07);   // at most finger_depth below the top
  EXPECT_DOUBLE_EQ(graspTipHeight(0.004, 0.03), 0.003); // never into the table
}
