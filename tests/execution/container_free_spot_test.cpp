// freeSpotInContainer: objects set down beside earlier ones in a box, found in its depth view.
#include "fewgrasp/execution/container_free_spot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/world/renderer.h"
#include "test_objects.h"

namespace fewgrasp::execution {
namespace {

using test::block;
using test::box;

// test::box is 120 x 90 mm outside, walls 6 mm, 45 mm high, floor 4 mm: inside 108 (x) by 78 (y).
constexpr double kBoxX = 0.50, kBoxY = -0.08, kFarWallY = kBoxY + 0.042, kFloor = 0.004;

class ContainerFreeSpot : public ::testing::Test {
 protected:
  ContainerFreeSpot() : renderer_(world::defaultCamera()) { scene_.add(box("bin"), {kBoxX, kBoxY, 0.0, 0.0}); }

  // The inside as the executor finds it: from a grasp across the middle of the far wall.
  ContainerInterior locate() const {
    const Eigen::Vector2d px = renderer_.camera().robotToPixel(Eigen::Vector3d(kBoxX, kFarWallY, 0.045));
    PlanarGrasp g;
    g.x = px.x();
    g.y = px.y();
    g.angle_deg = wrapGraspAngleDeg(90.0 + 90.0);  // closing along robot y
    g.width_px = 20;
    const auto in = locateContainerInterior(view(), g);
    EXPECT_TRUE(in);
    return in.value_or(ContainerInterior{});
  }
  RgbdImage view() const { return renderer_.render(scene_).image; }
  // Sets a block down at a spot, on what it rests on.
  void put(const std::string& id, const ContainerSpot& spot, double along, double across, double height) {
    scene_.add(block(id, along, across, height), {spot.xy.x(), spot.xy.y(), 0.0, spot.rest_height_m});
  }

  world::Renderer renderer_;
  world::Scene scene_;
};

// Rectangle of half sides (across, along) = (15, 20) mm: a 40 mm (x) by 30 mm (y) block here,
// since the box's across direction is robot y.
const Eigen::Vector2d kSmall(0.015, 0.020);

TEST_F(ContainerFreeSpot, AnEmptyBoxGivesFloorAtOneEndWithTheObjectClearOfTheWalls) {
  const ContainerInterior in = locate();
  const auto spot = freeSpotInContainer(view(), in, kSmall);
  ASSERT_TRUE(spot);
  EXPECT_TRUE(spot->on_floor);
  EXPECT_NEAR(spot->rest_height_m, kFloor, 0.003);
  // At an end: the block's 20 mm half along x plus the margin from the inner end wall (54 mm).
  EXPECT_GT(std::abs(spot->xy.x() - kBoxX), 0.054 - 0.020 - 0.012);
  EXPECT_LE(std::abs(spot->xy.x() - kBoxX), 0.054 - 0.020 + 0.004);
  EXPECT_LE(std::abs(spot->xy.y() - kBoxY), 0.039 - 0.015 + 0.004);
}

TEST_F(ContainerFreeSpot, TheNextObjectGoesBesideTheFirstNotOntoIt) {
  const ContainerInterior in = locate();
  const Eigen::Vector2d half(0.0125, 0.0175);  // 35 mm (x) by 25 mm (y) blocks
  std::vector<Eigen::Vector2d> placed;
  for (int k = 0; k < 3; ++k) {
    const auto spot = freeSpotInContainer(view(), in, half);
    ASSERT_TRUE(spot) << "object " << k;
    EXPECT_TRUE(spot->on_floor) << "object " << k;
    for (const auto& p : placed)  // the footprints may not overlap
      EXPECT_TRUE(std::abs(spot->xy.x() - p.x()) >= 0.035 || std::abs(spot->xy.y() - p.y()) >= 0.025)
          << "object " << k << " at " << spot->xy.transpose() << " overlaps one at " << p.transpose();
    placed.push_back(spot->xy);
    put("o" + std::to_string(k), *spot, 0.035, 0.025, 0.025);
  }
}

TEST_F(ContainerFreeSpot, AFullFloorPutsTheObjectOnTopOfAnEarlierOneBelowTheRim) {
  const ContainerInterior in = locate();
  const Eigen::Vector2d big(0.030, 0.045);  // 90 x 60 mm: one covers the floor
  const auto first = freeSpotInContainer(view(), in, big);
  ASSERT_TRUE(first);
  ASSERT_TRUE(first->on_floor);
  put("low", *first, 0.090, 0.060, 0.020);
  const auto second = freeSpotInContainer(view(), in, big);
  ASSERT_TRUE(second);
  EXPECT_FALSE(second->on_floor);
  EXPECT_NEAR(second->rest_height_m, kFloor + 0.020, 0.003);
}

TEST_F(ContainerFreeSpot, NoSpotWhenTheObjectWouldStickOutAboveTheRimOrIsWiderThanTheInside) {
  const ContainerInterior in = locate();
  const Eigen::Vector2d big(0.030, 0.045);
  const auto first = freeSpotInContainer(view(), in, big);
  ASSERT_TRUE(first);
  put("tall", *first, 0.090, 0.060, 0.038);  // its top 42 mm: 3 mm below the rim
  EXPECT_FALSE(freeSpotInContainer(view(), in, big));
  EXPECT_FALSE(freeSpotInContainer(view(), in, Eigen::Vector2d(0.045, 0.020)));  // 90 mm across a 78 mm inside
}

// A held footprint in the gripper's frame: `x` by `y` metres about its centroid.
HeldFootprint footprintOf(double x, double y) {
  HeldFootprint f;
  f.extent_lo_m = Eigen::Vector2d(-x / 2, -y / 2);
  f.extent_hi_m = Eigen::Vector2d(x / 2, y / 2);
  return f;
}

TEST_F(ContainerFreeSpot, AnObjectIsTurnedSoThatItsLongSideLiesAcrossTheBox) {
  // 30 x 60 mm, held with its long side along the gripper's y (the box's along direction at
  // the across yaw): two of them fit along the 108 mm inside only turned a quarter (60 mm
  // across the 78 mm inside, 30 mm of the length each).
  const ContainerInterior in = locate();
  const HeldFootprint f = footprintOf(0.030, 0.060);
  for (int k = 0; k < 2; ++k) {
    const auto p = placeInContainer(view(), in, f, in.across_yaw_rad);
    ASSERT_TRUE(p) << "object " << k;
    EXPECT_TRUE(p->spot.on_floor) << "object " << k;
    EXPECT_NEAR(std::abs(std::remainder(p->yaw_rad - in.across_yaw_rad, M_PI)), M_PI / 2, 1e-9) << "object " << k;
    // Turned, its 60 mm lie across the box (robot y), its 30 mm along it (robot x).
    put("b" + std::to_string(k), p->spot, 0.030, 0.060, 0.025);
  }
}

TEST_F(ContainerFreeSpot, ALopsidedFootprintIsPlacedByItsOwnSidesNotASymmetricBox) {
  // A mug-like footprint: 10 mm behind the centroid, 50 mm ahead along the box: a symmetric
  // rectangle of half side 50 mm would not fit the 78 mm across, its own sides do.
  const ContainerInterior in = locate();
  const auto spot = freeSpotInContainer(view(), in, Eigen::Vector2d(-0.010, -0.015), Eigen::Vector2d(0.050, 0.015));
  ASSERT_TRUE(spot);
  EXPECT_FALSE(freeSpotInContainer(view(), in, Eigen::Vector2d(0.050, 0.015)));
  // Its rectangle lies within the inner walls, 39 mm either side of the centre across (robot y).
  const double a = (spot->xy - in.centre.head<2>()).dot(Eigen::Vector2d(std::cos(in.across_yaw_rad), std::sin(in.across_yaw_rad)));
  EXPECT_GE(a - 0.010, -0.039 - 1e-6);
  EXPECT_LE(a + 0.050, 0.039 + 1e-6);
}

}  // namespace
}  // namespace fewgrasp::execution
