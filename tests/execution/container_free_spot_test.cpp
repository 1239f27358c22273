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
  std::vector<Eigen::Vector2d> placed;
  for (int k = 0; k < 3; ++k) {
    const auto spot = freeSpotInContainer(view(), in, kSmall);
    ASSERT_TRUE(spot) << "object " << k;
    EXPECT_TRUE(spot->on_floor) << "object " << k;
    for (const auto& p : placed)  // 40 x 30 mm footprints may not overlap
      EXPECT_TRUE(std::abs(spot->xy.x() - p.x()) >= 0.040 || std::abs(spot->xy.y() - p.y()) >= 0.030)
          << "object " << k << " at " << spot->xy.transpose() << " overlaps one at " << p.transpose();
    placed.push_back(spot->xy);
    put("o" + std::to_string(k), *spot, 0.040, 0.030, 0.025);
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

}  // namespace
}  // namespace fewgrasp::execution
