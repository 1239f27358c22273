// Depth image -> heightmap -> boxes: the boxes cover what the camera sees and no more.
#include <gtest/gtest.h>

#include "fewgrasp/collision/heightmap.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/planning/box_scene.h"
#include "fewgrasp/robot/robot_config.h"

using namespace fewgrasp;
using namespace fewgrasp::collision;

namespace {

const robot::RobotConfig& cell() {
  static const robot::RobotConfig c = robot::RobotConfig::load(robot::RobotConfig::defaultUr5File());
  return c;
}

bool covered(const std::vector<BoxObstacle>& boxes, const Eigen::Vector3d& p) {
  for (const auto& b : boxes) {
    const Eigen::Vector3d l = b.pose.inverse() * p;
    if ((l.cwiseAbs().array() <= 0.5 * b.size.array() + 1e-9).all()) return true;
  }
  return false;
}

}  // namespace

TEST(Heightmap, EmptyTableGivesNoBoxes) {
  const RgbdImage img = planning::renderBoxes({}, cell().camera);
  HeightmapOptions o;
  EXPECT_TRUE(heightmapBoxes(buildHeightmap(img, o), o).empty());
}

TEST(Heightmap, BoxesCoverTheVisibleTopOfATurnedBoxAndStayNearIt) {
  const BoxObstacle object = makeBox("o", {0.42, 0.05, 0.04}, {0.04, 0.08, 0.08}, 0.6);
  const RgbdImage img = planning::renderBoxes({object}, cell().camera);
  HeightmapOptions o;
  const auto boxes = heightmapBoxes(buildHeightmap(img, o), o);
  ASSERT_FALSE(boxes.empty());
  // Points of the object's top face (inset by a cell to stay off the rim) are covered.
  for (double a = -0.45; a <= 0.45; a += 0.05)
    for (double b = -0.45; b <= 0.45; b += 0.05) {
      const Eigen::Vector3d p = object.pose * Eigen::Vector3d(a / 0.45 * 0.016, b / 0.45 * 0.036, 0.04 - 1e-3);
      EXPECT_TRUE(covered(boxes, p)) << p.transpose();
    }
  // Every box touches the object's footprint and is as high as the object, no higher.
  const double object_radius = 0.5 * std::hypot(0.04, 0.08);
  for (const auto& b : boxes) {
    const double gap = (b.pose.translation() - object.pose.translation()).head<2>().norm();
    EXPECT_LT(gap, object_radius + 0.5 * std::hypot(b.size.x(), b.size.y()) + 1e-6);
    EXPECT_LE(b.size.z(), 0.08 + 1e-4);
    EXPECT_GT(b.size.z(), 0.07);
  }
}

TEST(Heightmap, ClearedRectangleRemovesTheObject) {
  const BoxObstacle object = makeBox("o", {0.50, -0.05, 0.03}, {0.03, 0.05, 0.06});
  const RgbdImage img = planning::renderBoxes({object}, cell().camera);
  HeightmapOptions o;
  Heightmap map = buildHeightmap(img, o);
  map.clearRectangle({0.50, -0.05}, 0.0, {0.03, 0.04});
  EXPECT_TRUE(heightmapBoxes(map, o).empty());
}

TEST(Heightmap, BadOptionNamesOptionValueAndConstraint) {
  HeightmapOptions o;
  o.cell = 0;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "heightmap option cell = 0; expected a cell side in (0.0001, 1) m");
  }
}
