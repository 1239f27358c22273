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

TEST(UprightPlace, AHeadSeenTheWrongWayRoundStandsItOnItsHead) {
  auto env = episode(bottleScene(), "bottle", "bottle");
  upright_place::UprightPlaceExecutor ex(plugin::Params::defaults(upright_place::UprightPlaceExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.45, 0.0, 0.05, 0.07, 270.0, 0.085), nullptr, "upright_flip");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "upside_down"), 1) << r.message;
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

TEST(Insertion, ATipSeenTheWrongWayRoundIsTilted) {
  auto env = episode(pegScene(), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.39, 0.10, 0.02, 0.034, 270.0, 0.047), nullptr, "insert_flip");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "tilted"), 1) << r.message;
}

TEST(Insertion, AGraspRotatedByFiveDegreesMissesTheTwoMillimetreTolerance) {
  auto env = episode(pegScene(), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  DecodedGrasp g = twoPoint(0.39, 0.10, 0.02, 0.034, 90.0, 0.047);
  g.robot.yaw_rad += 5.0 * M_PI / 180.0;  // the tip then swings 4 mm sideways
  const EpisodeResult r = runWith(ex, *env, g, nullptr, "insert_rot");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "offset"), 1) << r.message;
}

TEST(Insertion, APegWiderThanTheHoleJams) {
  auto env = episode(pegScene(0.03), "peg", "block");
  insertion::InsertionExecutor ex(plugin::Params::defaults(insertion::InsertionExecutor::schema()));
  const EpisodeResult r = runWith(ex, *env, twoPoint(0.39, 0.10, 0.03, 0.044, 90.0, 0.047), nullptr, "insert_jam");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(metric(r, "jammed"), 1) << r.message;
}
