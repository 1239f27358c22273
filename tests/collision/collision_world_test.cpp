// The collision world: robot links, fingers at the commanded opening, table, bin and scene
// boxes, self collision with disabled pairs.
#include <algorithm>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/collision/collision_world.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/robot/robot_config.h"
#include "fewgrasp/robot/ur5_kinematics.h"

using namespace fewgrasp;
using namespace fewgrasp::collision;
using namespace fewgrasp::robot;

namespace {

const RobotConfig& cell() {
  static const RobotConfig c = RobotConfig::load(RobotConfig::defaultUr5File());
  return c;
}

/// Top-down flange pose for a TCP at p with closing direction along x.
JointVector topDownIk(const Eigen::Vector3d& tcp_position, double yaw = 0) {
  const RobotConfig& c = cell();
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.linear() << std::cos(yaw), std::sin(yaw), 0, std::sin(yaw), -std::cos(yaw), 0, 0, 0, -1;
  tcp.translation() = tcp_position;
  const Ur5Kinematics k(DhParameters::ur5(), c.model->lowerLimits(), c.model->upperLimits());
  const auto q = k.nearest(tcp * c.model->tipToTcp().inverse(), c.home);
  EXPECT_TRUE(q.has_value()) << tcp_position.transpose();
  return q.value_or(c.home);
}

}  // namespace

TEST(CollisionWorld, HomeIsFreeAndOutsideTheCameraView) {
  const RobotConfig& c = cell();
  const CollisionWorld w = CollisionWorld::fromConfig(c);
  CollisionData data(*c.model);
  CollisionReport report;
  EXPECT_FALSE(w.inCollision(data, c.home, 0.085, &report)) << report.describe();
  // No robot shape's bounding sphere reaches into the camera's view frustum.
  w.poseShapes(data, c.home, 0.085);
  const auto& k = c.camera.intrinsics();
  for (std::size_t s = 0; s < w.robotShapes().size(); ++s) {
    const Eigen::Vector3d p = c.camera.robotFromCamera().inverse() * data.shape_poses[s].translation();
    const double r = w.robotShapes()[s].radius;
    ASSERT_GT(p.z(), 0) << "shape " << s;
    // Distance from the frustum's side planes, in metres at that depth.
    const double half_w = (k.width / 2.0) / k.fx * p.z(), half_h = (k.height / 2.0) / k.fy * p.z();
    const bool outside = std::abs(p.x()) > half_w + r || std::abs(p.y()) > half_h + r;
    EXPECT_TRUE(outside) << c.model->links()[w.robotShapes()[s].link].name << " is in the camera view at home";
  }
}

TEST(CollisionWorld, TcpBelowTheTableHitsTheTable) {
  const RobotConfig& c = cell();
  const CollisionWorld w = CollisionWorld::fromConfig(c);
  CollisionData data(*c.model);
  CollisionReport report;
  EXPECT_FALSE(w.inCollision(data, topDownIk({0.45, 0.0, 0.02}), 0.05, &report)) << report.describe();
  EXPECT_TRUE(w.inCollision(data, topDownIk({0.45, 0.0, -0.01}), 0.05, &report));
  EXPECT_EQ(report.second, "table");
}

TEST(CollisionWorld, EveryRobotShapeCollidesWithABoxPlacedOnIt) {
  const RobotConfig& c = cell();
  const JointVector q = topDownIk({0.45, 0.1, 0.25});
  const CollisionWorld empty(c.model, c.disabled_pairs, {}, {});
  CollisionData data(*c.model);
  empty.poseShapes(data, q, 0.06);
  ASSERT_FALSE(empty.inCollision(data, q, 0.06));
  for (std::size_t s = 0; s < empty.robotShapes().size(); ++s) {
    const std::string link = c.model->links()[empty.robotShapes()[s].link].name;
    const Eigen::Vector3d centre = data.shape_poses[s].translation();
    const CollisionWorld on(c.model, c.disabled_pairs, {}, {makeBox("probe", centre, {0.01, 0.01, 0.01})});
    const CollisionWorld off(c.model, c.disabled_pairs, {}, {makeBox("probe", centre + Eigen::Vector3d(0, 0, 2.0), {0.01, 0.01, 0.01})});
    CollisionReport report;
    EXPECT_TRUE(on.inCollision(data, q, 0.06, &report)) << link;
    EXPECT_EQ(report.second, "probe") << link;
    EXPECT_FALSE(off.inCollision(data, q, 0.06)) << link;
  }
}

TEST(CollisionWorld, FingersCollideOnlyWhenTheOpeningIsNarrowerThanTheObject) {
  const RobotConfig& c = cell();
  // A 4 cm block standing under the TCP, its long side across the closing direction (x).
  const Eigen::Vector3d grasp(0.45, 0.0, 0.03);
  const CollisionWorld w = CollisionWorld::fromConfig(c, {makeBox("block", {0.45, 0.0, 0.025}, {0.04, 0.02, 0.05})});
  const JointVector q = topDownIk(grasp);
  CollisionData data(*c.model);
  CollisionReport report;
  EXPECT_FALSE(w.inCollision(data, q, 0.06, &report)) << report.describe();
  EXPECT_TRUE(w.inCollision(data, q, 0.03, &report));
  EXPECT_THAT(report.first, ::testing::EndsWith("_finger"));
  EXPECT_EQ(report.second, "block");
}

TEST(CollisionWorld, AllowedContactIsNotReported) {
  const RobotConfig& c = cell();
  // The base stands on the table: a contact unless allowed.
  const CollisionWorld strict(c.model, c.disabled_pairs, {}, c.obstacles);
  const CollisionWorld allowed = CollisionWorld::fromConfig(c);
  CollisionData data(*c.model);
  CollisionReport report;
  EXPECT_TRUE(strict.inCollision(data, c.home, 0.085, &report));
  EXPECT_EQ(report.first, "base_link_inertia");
  EXPECT_EQ(report.second, "table");
  EXPECT_FALSE(allowed.inCollision(data, c.home, 0.085, &report)) << report.describe();
}

TEST(CollisionWorld, SelfCollisionsFoundAreEnabledPairsAndNeverDisabledOnes) {
  const RobotConfig& c = cell();
  const CollisionWorld w(c.model, c.disabled_pairs, {}, {});
  std::set<std::pair<std::string, std::string>> disabled;
  for (auto [a, b] : c.disabled_pairs) {
    disabled.insert({a, b});
    disabled.insert({b, a});
  }
  CollisionData data(*c.model);
  CollisionReport report;
  Rng rng(3);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = rng.uniform(c.model->lowerLimits()[j], c.model->upperLimits()[j]);
    if (!w.inSelfCollision(data, q, 0.085, &report)) continue;
    ++hits;
    EXPECT_FALSE(disabled.count({report.first, report.second})) << report.describe();
  }
  // Random configurations of a UR5 fold onto themselves often; the checker must see it.
  EXPECT_GT(hits, 100);
  EXPECT_FALSE(w.inSelfCollision(data, c.home, 0.085, &report)) << report.describe();
}

TEST(CollisionWorld, PaddingInflatesRobotShapes) {
  const RobotConfig& c = cell();
  const JointVector q = topDownIk({0.45, 0.0, 0.10});
  // A box 1 cm below the finger tips (the fingers end at the TCP).
  const BoxObstacle below = makeBox("slab", {0.45, 0.0, 0.10 - 0.01 - 0.005}, {0.2, 0.2, 0.01});
  const CollisionWorld tight(c.model, c.disabled_pairs, {}, {below}, 0.0);
  const CollisionWorld padded(c.model, c.disabled_pairs, {}, {below}, 0.015);
  CollisionData data(*c.model);
  EXPECT_FALSE(tight.inCollision(data, q, 0.05));
  EXPECT_TRUE(padded.inCollision(data, q, 0.05));
}

TEST(CollisionWorld, SceneObstaclesReplaceEachOtherButFixedOnesStay) {
  const RobotConfig& c = cell();
  const CollisionWorld base = CollisionWorld::fromConfig(c);
  const CollisionWorld a = base.withScene({makeBox("a", {0.4, 0, 0.02}, {0.04, 0.04, 0.04})});
  const CollisionWorld b = a.withScene({makeBox("b", {0.5, 0, 0.02}, {0.04, 0.04, 0.04})});
  EXPECT_EQ(a.obstacles().size(), base.obstacles().size() + 1);
  EXPECT_EQ(b.obstacles().size(), base.obstacles().size() + 1);
  EXPECT_EQ(b.obstacles().back().name, "b");
}

// A held object is a shape carried by the TCP: it hits what the arm alone clears, its grip
// (fingers, gripper, wrist 3) never counts, and the rest of the arm does.
TEST(CollisionWorld, AttachedHeldObjectHitsObstaclesAndTheArmButNotItsOwnGripper) {
  const RobotConfig& c = cell();
  // TCP 20 cm above the table; a post 8 cm tall stands beside the point under it, 3-5 cm off.
  const Eigen::Vector3d tcp(0.45, 0.0, 0.20);
  const CollisionWorld w = CollisionWorld::fromConfig(c, {makeBox("post", {0.45, 0.04, 0.04}, {0.02, 0.02, 0.08})});
  const JointVector q = topDownIk(tcp);
  CollisionData data(*c.model);
  CollisionReport report;
  ASSERT_FALSE(w.inCollision(data, q, 0.04, &report)) << report.describe();
  // An object 9 cm wide hanging 13 cm below the TCP, held in the closed fingers: it reaches
  // down past the post's top (8 cm above the table) and across to the post.
  AttachedCylinder held;
  held.name = "held object";
  held.link = "tcp";
  held.origin.translation() = Eigen::Vector3d(0, 0, 0.15 / 2 - 0.02);  // TCP z points down
  held.radius = 0.045;
  held.length = 0.15;
  const CollisionWorld carrying = w.withAttached(held);
  EXPECT_TRUE(carrying.inCollision(data, q, 0.04, &report));
  EXPECT_EQ(report.first, "held object");
  EXPECT_EQ(report.second, "post");
  // The same object away from the post is clear, though it sits between the closed fingers.
  const JointVector free_q = topDownIk({0.45, -0.08, 0.20});
  EXPECT_FALSE(carrying.inCollision(data, free_q, 0.04, &report)) << report.describe();
  // Its own grip is never a pair; other arm links are.
  for (const auto& [a, b] : carrying.enabledSelfPairs()) {
    if (a != "held object" && b != "held object") continue;
    const std::string link = a == "held object" ? b : a;
    EXPECT_THAT(link, ::testing::Not(::testing::AnyOf("wrist_3_link", "gripper_base", "left_finger", "right_finger")));
  }
  const auto pairs = carrying.enabledSelfPairs();
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), std::make_pair(std::string("forearm_link"), std::string("held object"))),
            pairs.end());
  // A held object that reaches back up to the forearm is a self collision.
  AttachedCylinder long_one = held;
  long_one.radius = 0.30;
  long_one.length = 0.02;
  long_one.origin.translation() = Eigen::Vector3d(0, 0, -0.30);  // above the flange, where the wrists are
  EXPECT_TRUE(w.withAttached(long_one).inCollision(data, free_q, 0.04, &report));
  EXPECT_TRUE(report.first == "held object" || report.second == "held object") << report.describe();
  // Bad sizes and links are refused.
  AttachedCylinder bad = held;
  bad.radius = 0;
  EXPECT_THROW(w.withAttached(bad), InputError);
  bad = held;
  bad.link = "no_such_link";
  EXPECT_THROW(w.withAttached(bad), InputError);
}
