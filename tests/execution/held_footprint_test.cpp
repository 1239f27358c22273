// heldFootprint: where the object under a grasp lies relative to the gripper, from depth alone.
#include "fewgrasp/execution/held_footprint.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "fewgrasp/world/renderer.h"
#include "test_objects.h"

namespace fewgrasp::execution {
namespace {

using test::block;

// A TCP command at an object-frame point of `pose`, closing across the object's x axis.
InstanceGrasp commandAt(const world::Pose2& pose, const Eigen::Vector2d& object_point) {
  InstanceGrasp g;
  g.position = pose.toRobot(object_point, 0.01);
  g.yaw_rad = pose.yaw_rad + M_PI / 2;
  g.width_m = 0.04;
  return g;
}

PlanarGrasp pixelOf(const world::Renderer& r, const InstanceGrasp& g) {
  const Eigen::Vector2d px = r.camera().robotToPixel(g.position);
  PlanarGrasp p;
  p.x = px.x();
  p.y = px.y();
  return p;
}

Eigen::Vector2d centroidInRobot(const InstanceGrasp& g, const HeldFootprint& f) {
  return g.position.head<2>() + Eigen::Rotation2Dd(g.yaw_rad) * f.centre_m;
}

TEST(HeldFootprint, AGraspNearOneEndFindsTheObjectsMiddle) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  const world::Pose2 pose{0.50, 0.02, 0.4, 0.0};
  s.add(block("bar", 0.14, 0.03, 0.03), pose);
  const RgbdImage view = r.render(s).image;
  const InstanceGrasp g = commandAt(pose, {0.055, 0});  // 55 mm from the middle
  const auto f = heldFootprint(view, pixelOf(r, g), g);
  ASSERT_TRUE(f);
  // Walls seen from the side widen the top face a little; a few millimetres is the image's say.
  EXPECT_NEAR((centroidInRobot(g, *f) - Eigen::Vector2d(pose.x, pose.y)).norm(), 0.0, 0.004);
  EXPECT_NEAR(f->centre_m.norm(), 0.055, 0.004);
  EXPECT_NEAR(f->radius_m, 0.072, 0.01);  // half the diagonal of 140 x 30 mm
}

TEST(HeldFootprint, ATouchingNeighbourOfAnotherHeightIsNotPartOfIt) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  const world::Pose2 pose{0.50, 0.0, 0.0, 0.0};
  s.add(block("bar", 0.10, 0.03, 0.02), pose);
  s.add(block("tall", 0.04, 0.04, 0.06), {0.57, 0.0, 0.0, 0.0});  // touches the bar's +x end
  const RgbdImage view = r.render(s).image;
  const InstanceGrasp g = commandAt(pose, {-0.03, 0});
  const auto f = heldFootprint(view, pixelOf(r, g), g);
  ASSERT_TRUE(f);
  EXPECT_NEAR((centroidInRobot(g, *f) - Eigen::Vector2d(0.50, 0.0)).norm(), 0.0, 0.005);
}

TEST(HeldFootprint, BareTableUnderTheGraspGivesNothing) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  s.add(block("bar", 0.10, 0.03, 0.02), {0.50, 0.0, 0.0, 0.0});
  const RgbdImage view = r.render(s).image;
  const InstanceGrasp g = commandAt({0.40, 0.10, 0.0, 0.0}, {0, 0});
  EXPECT_FALSE(heldFootprint(view, pixelOf(r, g), g));
}

TEST(HeldFootprint, TheTcpForAPlaceTargetPutsTheCentroidThere) {
  HeldFootprint f;
  f.centre_m = {0.05, -0.01};
  const Eigen::Vector2d target(0.3, -0.2);
  for (double yaw : {0.0, 1.0, -2.5}) {
    const Eigen::Vector2d tcp = tcpForObjectAt(target, yaw, f);
    EXPECT_NEAR((tcp + Eigen::Rotation2Dd(yaw) * f.centre_m - target).norm(), 0.0, 1e-12);
    EXPECT_NEAR((tcp - target).norm(), f.centre_m.norm(), 1e-12);
  }
}

// What the planner carries: the footprint's circle (plus the margin) from the table, below
// the grasp, up to the top seen, relative to the grasp.
TEST(HeldFootprint, TheHeldObjectReachesFromTheTableToTheTopSeenAroundTheFootprint) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  const world::Pose2 pose{0.50, 0.02, 0.4, 0.0};
  s.add(block("bar", 0.14, 0.03, 0.05), pose);  // 5 cm tall
  const RgbdImage view = r.render(s).image;
  InstanceGrasp g = commandAt(pose, {0.055, 0});
  g.position.z() = 0.03;  // 2 cm below the top
  const auto h = heldObject(view, pixelOf(r, g), g);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->bottom_z, -0.03, 1e-12);
  EXPECT_NEAR(h->top_z, 0.02, 0.002);
  EXPECT_NEAR(h->centre_xy.norm(), 0.055, 0.004);
  EXPECT_NEAR(h->radius, 0.072 + kHeldObjectMargin, 0.01);
  EXPECT_GE(h->radius, 0.0715 + kHeldObjectMargin - 0.003);  // the bar's corners are inside, to the image's few mm
  // Nothing raised under the grasp: nothing to carry.
  InstanceGrasp bare = g;
  bare.position.head<2>() = Eigen::Vector2d(0.35, -0.15);
  EXPECT_FALSE(heldObject(view, pixelOf(r, bare), bare));
}

}  // namespace
}  // namespace fewgrasp::execution
