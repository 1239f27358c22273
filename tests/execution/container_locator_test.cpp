// locateContainerInterior: the inside of a box from one grasp across its wall and depth alone.
#include "fewgrasp/execution/container_locator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/world/renderer.h"
#include "test_objects.h"

namespace fewgrasp::execution {
namespace {

using test::block;
using test::box;

// The default camera's image angle of a grasp closing along robot yaw (image +u is robot -y).
PlanarGrasp wallGrasp(const world::Renderer& r, double x, double y, double z, double yaw) {
  const Eigen::Vector2d px = r.camera().robotToPixel(Eigen::Vector3d(x, y, z));
  PlanarGrasp g;
  g.x = px.x();
  g.y = px.y();
  g.angle_deg = wrapGraspAngleDeg(yaw * 180.0 / M_PI + 90.0);
  g.width_px = 20;
  return g;
}

// test::box is 120 x 90 mm outside, walls 6 mm, 45 mm high: inside 108 x 78 mm.
constexpr double kBoxX = 0.50, kBoxY = -0.08, kFarWallY = kBoxY + 0.042;

TEST(ContainerLocator, AGraspAcrossTheMiddleOfAWallFindsTheMiddleOfTheBox) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  s.add(box("bin"), {kBoxX, kBoxY, 0.0, 0.0});
  const auto in = locateContainerInterior(r.render(s).image, wallGrasp(r, kBoxX, kFarWallY, 0.045, M_PI / 2));
  ASSERT_TRUE(in);
  EXPECT_NEAR(in->centre.x(), kBoxX, 0.006);
  EXPECT_NEAR(in->centre.y(), kBoxY, 0.006);
  // From the grasped (+y) wall towards the opposite one: robot -y.
  EXPECT_NEAR(std::remainder(in->across_yaw_rad + M_PI / 2, 2 * M_PI), 0.0, 0.05);
  EXPECT_NEAR(in->inner_length_m, 0.078, 0.008);
  EXPECT_NEAR(in->inner_along_m, 0.108, 0.008);
  EXPECT_NEAR(in->wall_height_m, 0.045, 0.003);
}

TEST(ContainerLocator, AGraspNearOneEndOfAWallIsCentredBetweenTheEndWallsToo) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  s.add(box("bin"), {kBoxX, kBoxY, 0.0, 0.0});
  // 40 mm from the wall's middle, 14 mm from the end wall's inner face.
  const auto in = locateContainerInterior(r.render(s).image, wallGrasp(r, kBoxX + 0.04, kFarWallY, 0.045, M_PI / 2));
  ASSERT_TRUE(in);
  EXPECT_NEAR(in->centre.x(), kBoxX, 0.006);
  EXPECT_NEAR(in->centre.y(), kBoxY, 0.006);
}

TEST(ContainerLocator, BareTableBetweenTwoObjectsIsNoInside) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  // Two bars along x, 50 mm of bare table between them; the grasp crosses the first.
  s.add(block("a", 0.10, 0.02, 0.04), {0.50, 0.0, 0.0, 0.0});
  s.add(block("b", 0.10, 0.02, 0.04), {0.50, -0.07, 0.0, 0.0});
  const RgbdImage view = r.render(s).image;
  const PlanarGrasp g = wallGrasp(r, 0.50, 0.0, 0.04, M_PI / 2);
  EXPECT_FALSE(locateContainerInterior(view, g));
  // It is the floor rule that refuses it: with any floor height allowed the gap looks like a box.
  const auto gap = locateContainerInterior(view, g, 0.20, -1.0);
  ASSERT_TRUE(gap);
  EXPECT_NEAR(gap->centre.y(), -0.035, 0.008);
}

TEST(ContainerLocator, AGraspOnBareTableFindsNothing) {
  const world::Renderer r(world::defaultCamera());
  world::Scene s;
  s.add(box("bin"), {kBoxX, kBoxY, 0.0, 0.0});
  EXPECT_FALSE(locateContainerInterior(r.render(s).image, wallGrasp(r, 0.35, 0.15, 0.0, M_PI / 2)));
}

}  // namespace
}  // namespace fewgrasp::execution
