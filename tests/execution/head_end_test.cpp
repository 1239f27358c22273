// Which end is the head, from what the camera sees: the narrower end in depth (a bottle's
// neck, a peg's tip), a rim band in colour (a mug's opening); a decoded p2 at the wrong end is
// turned round before the arm moves.
#include <gtest/gtest.h>

#include <algorithm>

#include "fewgrasp/core/random.h"
#include "fewgrasp/execution/head_end.h"
#include "fewgrasp/execution/pose_refinement.h"
#include "fewgrasp/execution/pose_run_log.h"
#include "fewgrasp/world/families.h"
#include "fewgrasp/world/renderer.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;

namespace {

RgbdImage look(const world::Scene& s) { return world::Renderer(world::defaultCamera()).render(s).image; }

// A two-point grasp as a decoder would give it, p1 and p2 at robot-frame points.
DecodedGrasp decodedAt(const RgbdImage& view, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  DecodedGrasp g;
  const Eigen::Vector2d a = view.camera.robotToPixel(p1), b = view.camera.robotToPixel(p2);
  g.pixel.x = a.x();
  g.pixel.y = a.y();
  g.robot.position = p1;
  g.robot.width_m = 0.03;
  g.second_point_px = b;
  double deg = std::atan2(-(b.y() - a.y()), b.x() - a.x()) * 180.0 / M_PI;
  g.object_angle_deg = deg < 0 ? deg + 360 : deg;
  return g;
}

PoseRefinementOptions cues(bool width, bool band) {
  PoseRefinementOptions o;
  o.head_end.by_width = width;
  o.head_end.by_band = band;
  return o;
}

struct Seen {
  PoseRefinement refined;
  PoseError error;  // of the refined pose against the truth
};

// Instance `k` of `family` lying at a yaw of its own, decoded with p2 at its true place or,
// `flipped`, mirrored onto the other end (about the middle of the object's length: as far
// in from that end as the true p2 is from its own).
Seen seeInstance(const std::string& family, int k, bool flipped, const PoseRefinementOptions& o) {
  Rng rng{std::uint64_t(100 + k)};
  const auto model = std::make_shared<const world::ObjectModel>(world::family(family).build(family, rng));
  world::Scene s;
  const world::Pose2 at{0.45, 0.02 * (k % 3 - 1), 0.37 + 0.9 * k, 0.0};
  s.add(model, at);
  const RgbdImage view = look(s);
  const auto& pt = model->points.front();
  double lo = 1e9, hi = -1e9;
  for (const auto& part : model->parts)
    for (const auto& v : part.outline) { lo = std::min(lo, v.x()); hi = std::max(hi, v.x()); }
  const Eigen::Vector2d p2 =
      flipped ? Eigen::Vector2d(lo + hi - pt.second_point->x(), pt.second_point->y()) : *pt.second_point;
  const double z = 0.8 * model->height();
  Seen out;
  out.refined = refinePose(view, decodedAt(view, at.toRobot(pt.position, z), at.toRobot(p2, z)), o);
  if (out.refined.pose)
    out.error = poseError(out.refined.pose->p1.head<2>(), out.refined.pose->p2.head<2>(),
                          out.refined.pose->head_yaw_rad, s.objects[0]);
  return out;
}

}  // namespace

TEST(HeadEnd, ABottleDecodedWithItsHeadAtItsFootIsTurnedToItsNarrowNeck) {
  for (int k = 0; k < 8; ++k) {
    const Seen seen = seeInstance("bottle", k, true, cues(true, true));
    ASSERT_TRUE(seen.refined.ok()) << k << ": " << seen.refined.reason;
    EXPECT_TRUE(seen.refined.pose->head_turned) << k << ": " << seen.refined.pose->head_end.reason;
    EXPECT_EQ(seen.refined.pose->head_end.cue, "width");
    EXPECT_LT(seen.error.axis_deg, 2.0) << k << ": " << describe(seen.error);
    EXPECT_LT(seen.error.p2_mm, 25.0) << k << ": " << describe(seen.error);  // at the neck, not the foot
  }
}

TEST(HeadEnd, ABottleDecodedTheRightWayRoundKeepsItsHead) {
  for (int k = 0; k < 8; ++k) {
    const Seen seen = seeInstance("bottle", k, false, cues(true, true));
    ASSERT_TRUE(seen.refined.ok()) << k << ": " << seen.refined.reason;
    EXPECT_FALSE(seen.refined.pose->head_turned) << k << ": " << seen.refined.pose->head_end.reason;
    EXPECT_EQ(seen.refined.pose->head_end.side, +1) << k << ": " << seen.refined.pose->head_end.reason;
    EXPECT_LT(seen.error.axis_deg, 2.0) << k << ": " << describe(seen.error);
  }
}

TEST(HeadEnd, APegDecodedWithItsTipAtTheKnobIsTurnedToTheNarrowerTip) {
  for (int k = 0; k < 8; ++k) {
    const Seen seen = seeInstance("peg", k, true, cues(true, false));
    ASSERT_TRUE(seen.refined.ok()) << k << ": " << seen.refined.reason;
    EXPECT_TRUE(seen.refined.pose->head_turned) << k << ": " << seen.refined.pose->head_end.reason;
    EXPECT_LT(seen.error.axis_deg, 2.0) << k << ": " << describe(seen.error);
    EXPECT_LT(seen.error.p2_mm, 15.0) << k << ": " << describe(seen.error);
    const Seen right = seeInstance("peg", k, false, cues(true, false));
    ASSERT_TRUE(right.refined.ok()) << k << ": " << right.refined.reason;
    EXPECT_FALSE(right.refined.pose->head_turned) << k << ": " << right.refined.pose->head_end.reason;
  }
}

TEST(HeadEnd, AMugDecodedWithItsOpeningAtItsFootIsTurnedToItsRimWhereTheRimStandsOut) {
  // 30 mugs of every look: the rim stands out by its colour or, on a striped or dotted body
  // that shares it, by being of one colour; where neither is clear (the rim the body's
  // colour) the decoder's end is kept; never is a mug turned wrongly.
  int turned = 0;
  for (int k = 0; k < 30; ++k) {
    const Seen seen = seeInstance("mug", k, true, cues(true, true));
    ASSERT_TRUE(seen.refined.ok()) << k << ": " << seen.refined.reason;
    const HeadEnd& h = seen.refined.pose->head_end;
    EXPECT_NE(h.cue, "width") << k << ": " << h.reason;  // both ends are as wide
    EXPECT_NE(h.side, +1) << k << ": " << h.reason;
    if (seen.refined.pose->head_turned) {
      ++turned;
      EXPECT_EQ(h.cue, "rim band");
      EXPECT_LT(seen.error.axis_deg, 2.0) << k << ": " << describe(seen.error);
    }
  }
  EXPECT_GE(turned, 22);
}

TEST(HeadEnd, AMugDecodedTheRightWayRoundIsNeverTurnedToItsFoot) {
  for (int k = 0; k < 30; ++k) {
    const Seen seen = seeInstance("mug", k, false, cues(true, true));
    ASSERT_TRUE(seen.refined.ok()) << k << ": " << seen.refined.reason;
    EXPECT_FALSE(seen.refined.pose->head_turned) << k << ": " << seen.refined.pose->head_end.reason;
    EXPECT_LT(seen.error.axis_deg, 2.0) << k << ": " << describe(seen.error);
  }
}

TEST(HeadEnd, WithoutCuesTheDecodersEndIsKept) {
  const Seen seen = seeInstance("bottle", 0, true, cues(false, false));
  ASSERT_TRUE(seen.refined.ok()) << seen.refined.reason;
  EXPECT_FALSE(seen.refined.pose->head_turned);
  EXPECT_GT(seen.error.axis_deg, 170.0);
}

TEST(HeadEnd, ADecodedAxisFortyDegreesOffIsAcceptedOnlyWhereTheNarrowEndShowsTheHead) {
  world::Scene s;
  const world::Pose2 at{0.45, 0.0, 0.2, 0.0};
  s.add(test::bottle("bottle"), at);
  const RgbdImage view = look(s);
  // p2 on the body 40 degrees round from the axis, towards the foot.
  const Eigen::Vector3d p1 = at.toRobot({0.0, 0.0}, 0.05);
  const Eigen::Vector3d p2 = at.toRobot({-0.03 * std::cos(0.7), 0.03 * std::sin(0.7)}, 0.05);
  const DecodedGrasp g = decodedAt(view, p1, p2);
  const PoseRefinement without = refinePose(view, g, cues(false, false));
  EXPECT_EQ(without.refusal, PoseRefusal::AxisDisagrees) << without.reason;
  const PoseRefinement with = refinePose(view, g, cues(true, false));
  ASSERT_TRUE(with.ok()) << with.reason;
  EXPECT_TRUE(with.pose->head_turned);
  EXPECT_LT(poseError(with.pose->p1.head<2>(), with.pose->p2.head<2>(), with.pose->head_yaw_rad, s.objects[0]).axis_deg,
            1.0);
}

TEST(HeadEnd, AnOutlineWithNoSectionsOrPixelsSaysNothingOfItsHead) {
  HeadEndOptions o;
  o.by_width = o.by_band = true;
  const HeadEnd h = headEndSeen({}, {}, {}, 0.05, o);
  EXPECT_EQ(h.side, 0) << h.reason;
  EXPECT_TRUE(h.cue.empty());
  EXPECT_EQ(h.contrast_plus, -1);
}
