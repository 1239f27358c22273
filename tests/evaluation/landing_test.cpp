// What a predicted grasp landed on: own target, other target, a distractor of the target's
// family or another, or the table, from the scene's masks with a snap radius.
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/landing.h"

using namespace fewgrasp;
using namespace fewgrasp::evaluation;

namespace {

dataset::ObjectLabel object(const std::string& family, int branch, cv::Rect box) {
  dataset::ObjectLabel o;
  o.object_id = family + "_" + std::to_string(box.x);
  o.family = family;
  o.branch = branch;
  o.mask = cv::Mat::zeros(448, 448, CV_8UC1);
  o.mask(box).setTo(255);
  return o;
}

// o1 a shuttlecock, o2 a mug, a second shuttlecock and a hammer as distractors, in a row.
dataset::ExampleData scene() {
  dataset::ExampleData e;
  e.objects.push_back(object("shuttlecock", 0, {20, 20, 40, 40}));
  e.objects.push_back(object("mug", 1, {120, 20, 40, 40}));
  e.objects.push_back(object("shuttlecock", -1, {220, 20, 40, 40}));
  e.objects.push_back(object("hammer", -1, {320, 20, 40, 40}));
  return e;
}

std::optional<PlanarGrasp> at(double x, double y) {
  PlanarGrasp g;
  g.x = x;
  g.y = y;
  return g;
}

}  // namespace

TEST(Landing, NamesTheObjectUnderTheCentreForEachBranch) {
  const auto e = scene();
  EXPECT_EQ(landingOf(at(40, 40), 0, e, 16), GraspLanding::OwnTarget);
  EXPECT_EQ(landingOf(at(140, 40), 0, e, 16), GraspLanding::OtherTarget);
  EXPECT_EQ(landingOf(at(240, 40), 0, e, 16), GraspLanding::SameFamilyDistractor);
  EXPECT_EQ(landingOf(at(340, 40), 0, e, 16), GraspLanding::OtherDistractor);
  // For o2 (a mug) the shuttlecocks are the other target and a distractor of another family.
  EXPECT_EQ(landingOf(at(40, 40), 1, e, 16), GraspLanding::OtherTarget);
  EXPECT_EQ(landingOf(at(140, 40), 1, e, 16), GraspLanding::OwnTarget);
  EXPECT_EQ(landingOf(at(240, 40), 1, e, 16), GraspLanding::OtherDistractor);
}

TEST(Landing, ACentreOffEveryMaskSnapsToTheNearestObjectWithinTheRadius) {
  const auto e = scene();
  // 10 px right of o1's right edge (x 59) and 51 px left of o2's (x 120): o1.
  EXPECT_EQ(landingOf(at(69, 40), 0, e, 16), GraspLanding::OwnTarget);
  // 12 px from o2, 49 from o1: o2, the nearer.
  EXPECT_EQ(landingOf(at(108, 40), 0, e, 16), GraspLanding::OtherTarget);
  // Far from everything, or beyond a smaller radius: the table.
  EXPECT_EQ(landingOf(at(200, 300), 0, e, 16), GraspLanding::Table);
  EXPECT_EQ(landingOf(at(69, 40), 0, e, 5), GraspLanding::Table);
}

TEST(Landing, NoPredictionAndAnAbsentTarget) {
  auto e = scene();
  EXPECT_EQ(landingOf(std::nullopt, 0, e, 16), GraspLanding::NoPrediction);
  // Without o1 in the scene no distractor is of o1's family.
  e.objects.erase(e.objects.begin());
  EXPECT_EQ(landingOf(at(240, 40), 0, e, 16), GraspLanding::OtherDistractor);
  EXPECT_EQ(toString(GraspLanding::SameFamilyDistractor), "same-family distractor");
}

TEST(Landing, RejectsANegativeBranchOrRadius) {
  const auto e = scene();
  EXPECT_THROW(landingOf(at(40, 40), -1, e, 16), UsageError);
  EXPECT_THROW(landingOf(at(40, 40), 0, e, -1), UsageError);
}
