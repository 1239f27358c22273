// The good-grasp label set: every sampled grasp that the outcome model holds, over the whole
// object, and none where the model says it fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/good_grasps.h"
#include "fewgrasp/execution/grasp_outcome.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;
using namespace fewgrasp::execution::test;

namespace {

// `g` (object frame) as a robot-frame command for the object placed at `pose`.
InstanceGrasp placed(const world::ObjectGrasp& g, const world::Pose2& pose, double finger_depth) {
  InstanceGrasp c;
  c.position = pose.toRobot(g.position, graspTipHeight(g.top_m, finger_depth));
  const Eigen::Vector2d d = pose.direction(g.closing_angle_rad);
  c.yaw_rad = std::atan2(d.y(), d.x());
  c.width_m = g.width_m;
  return c;
}

}  // namespace

TEST(GoodGrasps, EachIsHeldWhereverTheObjectLies) {
  const auto model = block("b", 0.08, 0.03, 0.02);
  const auto grasps = goodGrasps(*model, GripperModel{});
  ASSERT_GT(grasps.size(), 20u);
  world::Scene scene;
  const world::Pose2 pose{0.4, -0.1, 0.7, 0.0};
  scene.add(model, pose);
  for (const auto& g : grasps) {
    const GraspOutcome o = evaluateGrasp(scene, GripperModel{}, placed(g, pose, GoodGraspOptions{}.finger_depth_m));
    EXPECT_TRUE(o.held()) << o.reason;
    EXPECT_EQ(g.part, "body");
    EXPECT_GT(g.width_m, 0.0);
    EXPECT_LE(g.width_m, GoodGraspOptions{}.max_width_m);
  }
}

TEST(GoodGrasps, CoverEveryWallOfABoxAlongItsLength) {
  // The designated point is one spot in the middle of the far wall; nothing in a picture marks
  // it. The good grasps run along all four walls.
  const auto grasps = goodGrasps(*box("x"), GripperModel{});
  for (const std::string wall : {"wall_far", "wall_near", "wall_left", "wall_right"}) {
    double lo = 1, hi = -1;
    for (const auto& g : grasps)
      if (g.part == wall) {
        const double along = wall == "wall_far" || wall == "wall_near" ? g.position.x() : g.position.y();
        lo = std::min(lo, along);
        hi = std::max(hi, along);
      }
    const double length = wall == "wall_far" || wall == "wall_near" ? 0.12 : 0.09;
    EXPECT_GT(hi - lo, 0.6 * length) << wall;
  }
}

TEST(GoodGrasps, NoneWhereTheWeightTwistsTheObjectOut) {
  // The test hammer's centre of mass lies near its steel head (x about 0.1). Closed straight
  // across the handle (the weight's lever is the distance along the handle), a grasp more than
  // about 95 mm from it slips: the tail half of the handle has none.
  const auto model = hammer("h");
  const auto grasps = goodGrasps(*model, GripperModel{});
  const double com_x = model->centreOfMass().x();
  int across = 0;
  for (const auto& g : grasps) {
    if (g.part != "handle" || std::abs(g.closing_angle_rad - M_PI / 2) > 1e-9) continue;
    ++across;
    EXPECT_LT(com_x - g.position.x(), 0.096) << "at x = " << g.position.x() << " the weight twists it out";
  }
  EXPECT_GT(across, 5) << "the handle near the head holds";
}

TEST(GoodGrasps, NoneOnAFragilePart) {
  const auto grasps = goodGrasps(*shuttlecock("s"), GripperModel{});
  ASSERT_FALSE(grasps.empty());
  for (const auto& g : grasps) EXPECT_EQ(g.part, "cork");
}

TEST(GoodGrasps, NoneWiderThanAllowed) {
  // A block 120 x 100 mm is wider than the largest opening (82 mm) in every direction.
  const auto wide = goodGrasps(*block("w", 0.12, 0.10, 0.02), GripperModel{});
  EXPECT_TRUE(wide.empty());
}

TEST(GoodGrasps, SameInputSameGrasps) {
  const auto a = goodGrasps(*box("x"), GripperModel{}), b = goodGrasps(*box("x"), GripperModel{});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].closing_angle_rad, b[i].closing_angle_rad);
    EXPECT_EQ(a[i].width_m, b[i].width_m);
  }
}

TEST(GoodGrasps, CacheGivesTheSameGraspsOncePerObject) {
  GoodGraspCache cache;
  const auto model = box("x");
  const auto& first = cache.of(*model);
  EXPECT_EQ(&first, &cache.of(*model)) << "computed once, then looked up";
  EXPECT_EQ(first.size(), goodGrasps(*model, GripperModel{}).size());
}

TEST(GoodGraspOptions, ValidationNamesTheOptionAndValue) {
  GoodGraspOptions o;
  o.spacing_m = 0;
  try {
    goodGrasps(*box("x"), GripperModel{}, o);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("spacing_m"), std::string::npos) << e.what();
  }
  o = GoodGraspOptions{};
  o.max_width_m = 0.01;
  EXPECT_THROW(goodGrasps(*box("x"), GripperModel{}, o), UsageError);
}
