// The simulated arm: what grasping, carrying and releasing do to the scene.
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/placement.h"
#include "fewgrasp/execution/simulated_arm.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;
using namespace fewgrasp::execution::test;

namespace {
constexpr double kAcrossX = M_PI / 2;
}

TEST(SimulatedArm, AHeldObjectLeavesTheTableAndAFailedGraspChangesNothing) {
  world::Scene s;
  s.add(block("target", 0.08, 0.03, 0.02), {0.45, 0.0, 0.0, 0.0});
  s.add(block("other", 0.05, 0.03, 0.02), {0.35, 0.1, 0.0, 0.0});
  SimulatedArm arm;
  const auto miss = arm.grasp(s, grasp(0.45, 0, 0.01, kAcrossX, 0.025));  // too narrow
  EXPECT_EQ(miss.status, GraspStatus::TooNarrow);
  EXPECT_FALSE(arm.holding());
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(s.objects[0].pose.x, 0.45);

  const auto ok = arm.grasp(s, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  ASSERT_TRUE(ok.held()) << ok.reason;
  EXPECT_TRUE(arm.holding());
  EXPECT_EQ(arm.held().model->id, "target");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.find("target"), -1);
  EXPECT_DOUBLE_EQ(s.surfaceHeightAt({0.45, 0.0}), 0.0);
  EXPECT_THROW(arm.grasp(s, grasp(0.35, 0.1, 0.01, kAcrossX, 0.045)), UsageError);
}

TEST(SimulatedArm, TheObjectMovesRigidlyWithTheGripper) {
  world::Scene s;
  const world::Pose2 start{0.40, 0.05, 0.3, 0.0};
  s.add(block("target", 0.08, 0.03, 0.02), start);
  SimulatedArm arm;
  // Grasp 20 mm from the object's origin along its length, closing across it.
  const Eigen::Vector3d tcp = start.toRobot({0.02, 0.0}, 0.01);
  ASSERT_TRUE(arm.grasp(s, grasp(tcp.x(), tcp.y(), 0.01, 0.3 + kAcrossX, 0.045)).held());
  // Carry it to (0.5, -0.1) and turn the gripper a further 90 degrees.
  const PlaceResult p = arm.place(s, {0.5, -0.1}, 0.3 + kAcrossX + M_PI / 2);
  EXPECT_FALSE(arm.holding());
  EXPECT_NEAR(p.pose.yaw_rad, 0.3 + M_PI / 2, 1e-12);
  // The grasp point is now under the TCP.
  const Eigen::Vector3d g = p.pose.toRobot({0.02, 0.0});
  EXPECT_NEAR(g.x(), 0.5, 1e-5);  // up to the contact search's resolution
  EXPECT_NEAR(g.y(), -0.1, 1e-5);
  EXPECT_EQ(p.support, -1);
  EXPECT_DOUBLE_EQ(p.pose.base_z, 0.0);
  EXPECT_EQ(s.find("target"), int(p.index));
  EXPECT_NEAR(s.surfaceHeightAt({0.5, -0.1}), 0.02, 1e-9);
}

TEST(SimulatedArm, ReleasedIntoABoxItLiesInsideOnTheWallsItRestsOnTheRim) {
  for (const auto& [dx, expected] : std::vector<std::pair<double, Containment>>{
           {0.0, Containment::Inside}, {0.055, Containment::OnRim}, {0.2, Containment::Outside}}) {
    world::Scene s;
    const std::size_t bin = s.add(box("bin"), {0.45, -0.1, 0.0, 0.0});
    s.add(block("cube", 0.03, 0.03, 0.03), {0.30, 0.1, 0.0, 0.0});
    SimulatedArm arm;
    ASSERT_TRUE(arm.grasp(s, grasp(0.30, 0.1, 0.015, kAcrossX, 0.045)).held());
    const PlaceResult p = arm.place(s, {0.45 + dx, -0.1}, kAcrossX);
    EXPECT_EQ(containment(s, bin, p.index), expected) << "offset " << dx;
    if (expected == Containment::Inside) {
      EXPECT_NEAR(p.pose.base_z, 0.004, 1e-9);  // on the floor
      EXPECT_EQ(p.support, int(bin));
    }
    if (expected == Containment::OnRim) {
      EXPECT_NEAR(p.pose.base_z, 0.045, 1e-9);
    }
  }
}

TEST(SimulatedArm, UprightPlacementStandsTheBottleOnlyWhenTurnedHeadUp) {
  auto attempt = [](double yaw_error, int turn) {
    world::Scene s;
    s.add(bottle("bottle"), {0.45, 0.0, 0.0, 0.0});
    SimulatedArm arm;
    const auto g = arm.grasp(s, grasp(0.45, 0, 0.025, kAcrossX + yaw_error, 0.08));
    EXPECT_TRUE(g.held()) << g.reason;
    UprightResult r = arm.placeUpright(s, {0.40, 0.10}, turn, 20.0);
    return std::make_pair(r, s);
  };
  // Closing along +y, the head (+x) lies right of the closing direction: turn -1 lifts it.
  const auto [up, s_up] = attempt(0.0, -1);
  EXPECT_EQ(up.status, UprightStatus::Standing) << up.reason;
  EXPECT_NEAR(up.tilt_deg, 0.0, 1e-6);
  ASSERT_EQ(s_up.objects.size(), 1u);
  EXPECT_EQ(s_up.objects[0].model->id, "bottle");
  // It stands under the TCP, as tall as the bottle is long (150 mm).
  EXPECT_NEAR(s_up.surfaceHeightAt({0.40, 0.10}), 0.151, 0.002);

  const auto [down, s_down] = attempt(0.0, +1);
  EXPECT_EQ(down.status, UprightStatus::UpsideDown) << down.reason;
  EXPECT_NEAR(down.tilt_deg, 180.0, 1e-6);

  const auto [tilted, s_t] = attempt(30.0 * M_PI / 180, -1);
  EXPECT_EQ(tilted.status, UprightStatus::Toppled) << tilted.reason;
  EXPECT_NEAR(tilted.tilt_deg, 30.0, 1e-6);
  EXPECT_LT(s_t.objects[0].model->height(), 0.06);  // lying again, not standing
}

TEST(SimulatedArm, InsertionNeedsPositionAngleAndAPegThatFits) {
  struct Case {
    double peg_d, yaw_error_deg, offset_m;
    InsertStatus expected;
  };
  for (const Case& c : {Case{0.02, 0, 0, InsertStatus::Inserted}, Case{0.02, 0, 0.003, InsertStatus::Offset},
                        Case{0.02, 10, 0, InsertStatus::Tilted}, Case{0.03, 0, 0, InsertStatus::Jammed}}) {
    world::Scene s;
    s.add(peg("peg", c.peg_d), {0.40, 0.10, 0.0, 0.0});
    const std::size_t hole = s.add(holeBlock("block", 0.013), {0.50, -0.05, 0.0, 0.0});
    SimulatedArm arm;
    const auto g = arm.grasp(s, grasp(0.39, 0.10, c.peg_d / 2, kAcrossX + c.yaw_error_deg * M_PI / 180, c.peg_d + 0.014));
    ASSERT_TRUE(g.held()) << g.reason;
    // Closing along +y with the tip at +x: turn +1 points the tip down, straight under the TCP.
    const Eigen::Vector3d tip = arm.turnedOffset({0.037, 0.0}, +1);
    if (c.yaw_error_deg == 0) {
      EXPECT_NEAR(tip.head<2>().norm(), 0.0, 1e-5);
      EXPECT_NEAR(tip.z(), -0.047, 1e-5);
    }
    const InsertResult r = arm.insert(s, hole - 1, {0.50 + c.offset_m, -0.05}, +1, InsertTolerance{});
    EXPECT_EQ(r.status, c.expected) << r.reason;
    EXPECT_NEAR(r.hole_radius_m, 0.013, 0.0005);
    EXPECT_NEAR(r.peg_radius_m, c.peg_d / 2, 0.0005);
    EXPECT_FALSE(arm.holding());
    if (c.expected == InsertStatus::Inserted) {
      const auto& placed = s.objects[r.placed.index];
      EXPECT_DOUBLE_EQ(placed.pose.base_z, 0.0);  // down in the hole, not on the block
      EXPECT_NEAR(s.surfaceHeightAt({0.50, -0.05}), 0.08, 0.002);
    }
  }
}

TEST(SimulatedArm, ReorientingNeedsAHeadPoint) {
  world::Scene s;
  s.add(block("plain", 0.08, 0.03, 0.02), {0.45, 0.0, 0.0, 0.0});
  SimulatedArm arm;
  ASSERT_TRUE(arm.grasp(s, grasp(0.45, 0, 0.01, kAcrossX, 0.045)).held());
  EXPECT_THROW(arm.placeUpright(s, {0.4, 0.1}, -1, 20.0), UsageError);
  EXPECT_THROW(arm.placeUpright(s, {0.4, 0.1}, 2, 20.0), UsageError);
}

TEST(SimulatedArm, ClosingCentresTheObjectBetweenTheFingers) {
  world::Scene s;
  s.add(block("target", 0.08, 0.03, 0.02), {0.45, 0.0, 0.0, 0.0});
  SimulatedArm arm;
  // TCP 5 mm off the block's middle along the closing direction (+y).
  const auto o = arm.grasp(s, grasp(0.45, 0.005, 0.01, kAcrossX, 0.05));
  ASSERT_TRUE(o.held()) << o.reason;
  EXPECT_NEAR(o.centring_offset_m, -0.005, 0.0006);
  EXPECT_NEAR(arm.held().pose_at_grasp.y, 0.005, 0.0006);  // now centred under the TCP
  const PlaceResult p = arm.place(s, {0.5, 0.1}, kAcrossX);
  EXPECT_NEAR(p.pose.y, 0.1, 0.0006);
}

namespace {

// A 20 mm peg held across its shaft at its designated point, and a block whose 26 mm hole
// (or `hole_r` half-side) is at (0.50, -0.05).
struct PegAndHole {
  world::Scene scene;
  SimulatedArm arm;
  std::size_t block = 0;
  Eigen::Vector2d hole{0.50, -0.05};
  Eigen::Vector3d tip;  // turned offset of the tip from the TCP

  explicit PegAndHole(double peg_d = 0.02, double hole_r = 0.013, GripperModel gripper = {}) : arm(gripper) {
    scene.add(peg("peg", peg_d), {0.40, 0.10, 0.0, 0.0});
    scene.add(holeBlock("block", hole_r), {hole.x(), hole.y(), 0.0, 0.0});
    const auto held = arm.grasp(scene, grasp(0.39, 0.10, peg_d / 2, kAcrossX, peg_d + 0.014));
    EXPECT_TRUE(held.held()) << held.reason;
    block = std::size_t(scene.find("block"));
    tip = arm.turnedOffset({0.037, 0.0}, +1);  // closing along +y, the side left of it (-x) goes up: the tip down
  }
};

}  // namespace

TEST(SimulatedArmInsert, APegHeldThreeMillimetresOffStillInsertsThroughTheSpiralSearch) {
  PegAndHole t;
  // Aimed with an in-hand estimate 3 mm wrong: the tip comes down 3 mm from the centre.
  const Eigen::Vector2d tcp = t.hole - t.tip.head<2>() + Eigen::Vector2d(0.0021, -0.0021);
  const InsertResult r = t.arm.insert(t.scene, t.block, tcp, +1, InsertTolerance{}, InsertSearch{});
  EXPECT_EQ(r.status, InsertStatus::Inserted) << r.reason;
  EXPECT_NEAR(r.contact_error_m, 0.003, 1e-4);
  EXPECT_GT(r.search_time_s, 0.0);
  EXPECT_LE(r.search_time_s, InsertSearch{}.max_time_s);
  EXPECT_LE(r.position_error_m, 0.003 - 0.001 + 1e-9);  // centred by the hole's walls to within the clearance
  EXPECT_FALSE(t.arm.holding());
  EXPECT_NEAR(t.scene.surfaceHeightAt(t.hole), 0.08, 0.002);  // it stands in the hole
}

TEST(SimulatedArmInsert, WithoutTheSearchTheSameThreeMillimetresMissTheHole) {
  PegAndHole t;
  const Eigen::Vector2d tcp = t.hole - t.tip.head<2>() + Eigen::Vector2d(0.0021, -0.0021);
  const InsertResult r = t.arm.insert(t.scene, t.block, tcp, +1, InsertTolerance{});
  EXPECT_EQ(r.status, InsertStatus::Offset) << r.reason;
  EXPECT_EQ(toString(r.status), "off_hole");
  EXPECT_DOUBLE_EQ(r.search_time_s, 0.0);
}

TEST(SimulatedArmInsert, ATipBeyondTheSearchRadiusIsOffTheHoleWithinTheTimeBound) {
  PegAndHole t;
  const Eigen::Vector2d tcp = t.hole - t.tip.head<2>() + Eigen::Vector2d(0.010, 0.0);
  InsertSearch search;
  const InsertResult r = t.arm.insert(t.scene, t.block, tcp, +1, InsertTolerance{}, search);
  EXPECT_EQ(r.status, InsertStatus::Offset) << r.reason;
  EXPECT_LE(r.search_time_s, search.max_time_s);
  EXPECT_GT(r.search_path_m, 0.0);
  EXPECT_FALSE(t.arm.holding());  // released where it came down
}

TEST(SimulatedArmInsert, AJammedPegIsReportedAsJammedNotAsSuccess) {
  PegAndHole t(0.03, 0.013);  // 30 mm peg, 26 mm hole
  const Eigen::Vector2d tcp = t.hole - t.tip.head<2>() + Eigen::Vector2d(0.0, 0.003);
  const InsertResult r = t.arm.insert(t.scene, t.block, tcp, +1, InsertTolerance{}, InsertSearch{});
  EXPECT_EQ(r.status, InsertStatus::Jammed) << r.reason;
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("wider than the hole"), std::string::npos) << r.reason;
  // Released where it came down: it lies across the block, it does not stand in the hole.
  const auto& peg_now = t.scene.objects[std::size_t(t.scene.find("peg"))];
  EXPECT_NEAR(peg_now.model->height(), 0.03, 1e-9);
}

TEST(SimulatedArmInsert, AContactForceBeyondTheGripsFrictionDropsThePeg) {
  GripperModel weak;
  weak.grip_force_n = 8;  // the pads hold 2 * 0.5 * 8 = 8 N along the peg
  PegAndHole t(0.02, 0.013, weak);
  const InsertResult r = t.arm.insert(t.scene, t.block, t.hole - t.tip.head<2>(), +1, InsertTolerance{}, InsertSearch{});
  EXPECT_EQ(r.status, InsertStatus::Dropped) << r.reason;
  EXPECT_NEAR(r.axial_hold_n, 8.0, 1e-9);
}

TEST(SimulatedArmInsert, ASearchWithANegativeTimeIsMisuse) {
  PegAndHole t;
  InsertSearch bad;
  bad.max_time_s = -1;
  EXPECT_THROW(t.arm.insert(t.scene, t.block, t.hole, +1, InsertTolerance{}, bad), UsageError);
}
