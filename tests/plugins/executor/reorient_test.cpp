// upright_place and insertion over hand-built scenes with preset decoded two-point grasps.
#include <gtest/gtest.h>

#include "executor_doubles.h"
#include "fewgrasp/core/error.h"
#include "insertion/insertion_executor.h"
#include "test_objects.h"
#include "upright_place/upright_place_executor.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;
using namespace fewgrasp::execution::test;

namespace {

constexpr double kAcrossX = M_PI / 2;

// A two-point grasp: p1 across an object lying along robot x, its head towards +x
// (image "up", object angle 90 degrees) or, flipped, towards -x (270 degrees).
DecodedGrasp twoPoint(double x, double y, double surface, double width, double head_deg, double head_dist) {
  DecodedGrasp g = decoded(0, x, y, surface, kAcrossX, width, 0.9);
  g.object_angle_deg = head_deg;
  const CameraModel cam = world::defaultCamera();
  const double dir = head_deg == 90.0 ? 1.0 : -1.0;
  g.second_point_px = cam.robotToPixel({x + dir * head_dist, y, surface});
  return g;
}

template <typename Ex>
EpisodeResult runWith(Ex& ex, world::SyntheticEnvironment& env, const DecodedGrasp& g, MotionPlanner* planner,
                      const std::string& name) {
  NullPolicy policy;
  PresetDecoder decoder;
  decoder.grasps = {g};
  Report report(reportDir(name));
  ExecutionContext ctx{env, policy, decoder, planner, report, 3, 0};
  return ex.run(ctx);
}

world::Scene bottleScene() {
  world::Scene s;
  s.add(bottle("bottle"), {0.45, 0.0, 0.0, 0.0});
  s.add(block("distractor", 0.05, 0.03, 0.02), {0.35, -0.12, 0.0, 0.0});
  return s;
}

world::Scene pegScene(double peg_d = 0.02) {
  world::Scene s;
  s.add(peg("peg", peg_d), {0.40, 0.10, 0.0, 0.0});
  s.add(holeBlock("block", 0.013), {0.50, -0.05, 0.0, 0.0});
  s.add(block("distractor", 0.05, 0.03, 0.02), {0.33, -0.12, 0.0, 0.0});
  return s;
}

/// A peg like test::peg's with a knob at its -x end, half as wide again as the shaft.
std::shared_ptr<const world::ObjectModel> knobbedPeg(const std::string& id, double d) {
  world::ObjectModel m{id, "peg", {}, {}};
  m.parts.push_back(prism("shaft", rect(-0.04, -d / 2, 0.04, d / 2), d, 700, 0.5));
  m.parts.push_back(prism("knob", rect(-0.052, -0.75 * d, -0.036, 0.75 * d), d, 700, 0.5));
  m.points.push_back(point("shaft", {-0.01, 0}, d + 0.014, Eigen::Vector2d(0.037, 0)));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

world::Scene knobbedPegScene(double peg_d = 0.02) {
  world::Scene s;
  s.add(knobbedPeg("peg", peg_d), {0.40, 0.10, 0.0, 0.0});
  s.add(holeBlock("block", 0.013), {0.50, -0.05, 0.0, 0.0});
  s.add(block("distractor", 0.05, 0.03, 0.02), {0.33, -0.12, 0.0, 0.0});
  return s;
}

/// Refuses every grasp within `radius` of `xy` (a neighbour in the way there), accepts others.
class NearRefusingPlanner : public MotionPlanner {
 public:
  NearRefusingPlanner(Eigen::Vector2d xy, double radius) : xy_(xy), radius_(radius) {}
  std::string describe() const override { return "test planner refusing near a point"; }
  planning::PickPlacePlan planPickPlace(const planning::PickPlaceRequest& r) const override {
    requests.push_back(r);
    planning::PickPlacePlan p;
    p.status = planning::PlanningStatus::Success;
    if ((r.grasp.position.head<2>() - xy_).norm() < radius_) {
      p.status = planning::PlanningStatus::GoalInCollision;
      p.failed_leg = "descend";
      p.reason = "a finger would hit a neighbour";
    }
    return p;
  }
  mutable std::vector<planning::PickPlaceRequest> requests;

 private:
  Eigen::Vector2d xy_;
  double radius_;
};

}  // namespace

TEST(UprightPlace, StandsTheBottleHeadUpWhenTheHeadIsSeenRight) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 90.0, 0.085), nullptr, "upright_ok");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(metric(r, "standing"), 1);
  // It now stands, as tall as it is long, on a free spot near the preferred (0.55, 0.12).
  const auto& s = env->scene();
  const auto& b = s.objects[std::size_t(s.find("bottle"))];
  EXPECT_NEAR(b.model->height(), 0.151, 0.002);
  EXPECT_NEAR(b.pose.x, 0.55, 0.03);
}

TEST(UprightPlace, AHeadSeenAtTheFootIsTurnedToTheNarrowNeckBeforeTheArmMoves) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  // p2 on the body's far end (the foot): on the object, but the depth shows the neck at the other end.
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 270.0, 0.05), nullptr, "upright_flip");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(metric(r, "standing"), 1) << r.message;
  EXPECT_EQ(metric(r, "head_turned"), 1) << r.message;
  EXPECT_LT(metric(r, "axis_error_deg"), 2.0) << r.message;
}

TEST(UprightPlace, WithoutTheHeadCuesAHeadSeenAtTheFootStandsItOnItsHead) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  plugin::Params p = plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema());
  p.set("head_by_width", false);
  p.set("head_by_rim_band", false);
  upright_place::UprightPlaceExecutor ex(p);
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 270.0, 0.05), nullptr, "upright_flip_off");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "upside_down"), 1) << r.message;
  EXPECT_EQ(metric(r, "head_turned"), 0) << r.message;
}

TEST(UprightPlace, AHeadSeenOffTheObjectIsRefusedBeforeTheArmMoves) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  AcceptingPlanner planner;
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  // p2 8.5 cm behind p1: 2.5 cm beyond the bottle's foot, on the bare table.
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 270.0, 0.085), &planner, "upright_off");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "head_not_found"), 1) << r.message;
  EXPECT_TRUE(planner.requests.empty());
  EXPECT_DOUBLE_EQ(env->scene().objects[std::size_t(env->scene().find("bottle"))].pose.x, 0.45);
}

TEST(UprightPlace, AnAmbiguousAxisIsRefusedBeforeTheArmMoves) {
  // A square block seen from above has no long axis: which way is "up" the depth cannot confirm.
  world::Scene s;
  s.add(block("cube", 0.06, 0.06, 0.05), {0.45, 0.0, 0.3, 0.0});
  auto env = episode(std::move(s), "cube", "cube");
  AcceptingPlanner planner;
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 90.0, 0.02), &planner, "upright_cube");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "axis_ambiguous"), 1) << r.message;
  EXPECT_TRUE(planner.requests.empty());
  const auto& cube = env->scene().objects[std::size_t(env->scene().find("cube"))];
  EXPECT_DOUBLE_EQ(cube.pose.x, 0.45);
  EXPECT_DOUBLE_EQ(cube.pose.yaw_rad, 0.3);
}

TEST(UprightPlace, AGraspThePlannerRefusesIsReplacedByOneFurtherAlongTheBody) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  NearRefusingPlanner planner({0.45, 0.0}, 0.005);  // e.g. a neighbour in a finger's way at p1
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 90.0, 0.085), &planner, "upright_around");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_GE(metric(r, "grasp_candidate"), 1);
  EXPECT_GE(planner.requests.size(), 2u);
}

TEST(UprightPlace, ADecodedAxisSevenDegreesOffIsStraightenedByTheDepth) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  DecodedGrasp g = twoPoint(0.452, 0.004, 0.05, 0.07, 90.0, 0.085);
  g.robot.yaw_rad += 7.0 * M_PI / 180.0;
  const EpisodeResult r = runWith(ex, *env, g, nullptr, "upright_axis");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_LT(metric(r, "tilt_deg"), 1.0);
  EXPECT_LT(metric(r, "p1_error_mm"), 3.0);  // 2 mm along the axis stays: the depth cannot tell where p1 was meant
  EXPECT_LT(metric(r, "axis_error_deg"), 1.0);
}

TEST(UprightPlace, AFailedPlanLeavesTheBottleWhereItLies) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  FailingPlanner planner;
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 90.0, 0.085), &planner, "upright_plan");
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("beyond the arm's reach"), std::string::npos) << r.message;
  const auto& b = env->scene().objects[std::size_t(env->scene().find("bottle"))];
  EXPECT_DOUBLE_EQ(b.pose.x, 0.45);
  EXPECT_NEAR(b.model->height(), 0.05, 1e-9);
}

TEST(UprightPlace, ADecoderWithoutObjectAnglesIsMisuse) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  EXPECT_THROW(runWith(ex, *env, decoded(0, 0.45, 0.0, 0.05, kAcrossX, 0.07, 0.9), nullptr, "upright_misuse"),
               UsageError);
}

TEST(Insertion, InsertsThePegIntoTheHoleFoundInDepth) {
  auto env = episode(pegScene(), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.39, 0.10, 0.02, 0.034, 90.0, 0.047), nullptr, "insert_ok");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(metric(r, "inserted"), 1);
  EXPECT_LT(metric(r, "hole_estimate_error_mm"), 1.5);
  EXPECT_NEAR(env->scene().surfaceHeightAt({0.50, -0.05}), 0.08, 0.002);  // the peg stands in the hole
}

TEST(Insertion, ATipSeenAtTheOtherEndOfAPegWhoseEndsLookAlikeIsTilted) {
  auto env = episode(pegScene(), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  // p2 on the shaft's other end: this peg has no knob, so the depth cannot tell it is not the tip.
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.39, 0.10, 0.02, 0.034, 270.0, 0.027), nullptr, "insert_flip");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "tilted"), 1) << r.message;
  EXPECT_EQ(metric(r, "tip_turned"), 0) << r.message;
}

TEST(Insertion, ATipSeenAtTheKnobIsTurnedToTheNarrowerEndAndInserts) {
  auto env = episode(knobbedPegScene(), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  // p2 at the knob's end, where the decoder put it; the knob is wider in depth than the tip.
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.39, 0.10, 0.02, 0.034, 270.0, 0.027), nullptr, "insert_knob");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(metric(r, "inserted"), 1) << r.message;
  EXPECT_EQ(metric(r, "tip_turned"), 1) << r.message;
}

TEST(Insertion, WithoutTheWidthCueATipSeenAtTheKnobIsTilted) {
  auto env = episode(knobbedPegScene(), "peg", "block");
  plugin::Params p = plugin::Params::defaults(insertion::InsertionExecutor::schema());
  p.set("tip_by_width", false);
  insertion::InsertionExecutor ex(p);
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.39, 0.10, 0.02, 0.034, 270.0, 0.027), nullptr, "insert_knob_off");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "tilted"), 1) << r.message;
}

TEST(Insertion, AGraspRotatedByFiveDegreesIsTurnedBackAcrossTheAxisSeenInDepth) {
  auto env = episode(pegScene(), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  DecodedGrasp g = twoPoint(0.39, 0.10, 0.02, 0.034, 90.0, 0.047);
  g.robot.yaw_rad += 5.0 * M_PI / 180.0;  // as decoded, the tip would swing 4 mm sideways
  const EpisodeResult r = runWith(ex, *env, g, nullptr, "insert_rot");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_LT(metric(r, "tilt_deg"), 1.0);
  EXPECT_LT(metric(r, "in_hand_error_mm"), 1.0);
}

TEST(Insertion, WithoutRefinementOrSearchAGraspRotatedByFiveDegreesMissesTheHole) {
  auto env = episode(pegScene(), "peg", "block");
  auto params = plugin::Params::defaults(insertion::InsertionExecutor::schema());
  params.set("refine_pose", false);
  params.set("search_time_s", 0.0);
  insertion::InsertionExecutor ex(params);
  DecodedGrasp g = twoPoint(0.39, 0.10, 0.02, 0.034, 90.0, 0.047);
  g.robot.yaw_rad += 5.0 * M_PI / 180.0;
  const EpisodeResult r = runWith(ex, *env, g, nullptr, "insert_rot_raw");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "off_hole"), 1) << r.message;  // the tip 4 mm aside (and the peg 5 degrees off vertical)
}

TEST(Insertion, ARunReportsItsSuccessRateWithAnIntervalAndDrawsTheErrorHistograms) {
  auto env = episode(pegScene(), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  NullPolicy policy;
  PresetDecoder decoder;
  decoder.grasps = {twoPoint(0.39, 0.10, 0.02, 0.034, 90.0, 0.047)};
  Report report(reportDir("insert_log"));
  ExecutionContext ctx{*env, policy, decoder, nullptr, report, 3, 0};
  ASSERT_TRUE(ex.run(ctx).success);
  std::string success;
  for (const auto& [k, v] : report.summary())
    if (k == "insertion success") success = v;
  EXPECT_EQ(success, "100.0 % [20.7, 100.0] (1 / 1)");
  ASSERT_FALSE(report.figures().empty());
  EXPECT_EQ(report.figures().back().filename(), "insertion_errors.png");
  EXPECT_TRUE(std::filesystem::exists(report.figures().back()));
}

TEST(Insertion, APegWiderThanTheHoleJams) {
  auto env = episode(pegScene(0.03), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.39, 0.10, 0.03, 0.044, 90.0, 0.047), nullptr, "insert_jam");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "jammed"), 1) << r.message;
}
