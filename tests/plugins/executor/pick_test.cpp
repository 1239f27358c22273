// The pick executor over hand-built scenes, with preset decoded grasps so each test controls
// exactly what the robot "sees".
#include <gtest/gtest.h>

#include "executor_doubles.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/placement.h"
#include "pick/pick_executor.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;
using namespace fewgrasp::execution::test;

namespace {

constexpr double kAcrossX = M_PI / 2;

// A 80 x 30 x 20 mm block (o1) at (0.40, 0.08), a distractor, and the box (o2) at (0.50, -0.08).
world::Scene pickScene() {
  world::Scene s;
  s.add(block("target", 0.08, 0.03, 0.02), {0.40, 0.08, 0.0, 0.0});
  s.add(block("distractor", 0.06, 0.03, 0.02), {0.33, -0.05, 0.0, 0.0});
  s.add(box("bin"), {0.50, -0.08, 0.0, 0.0});
  return s;
}

DecodedGrasp targetGrasp(double score = 0.95) { return decoded(0, 0.40, 0.08, 0.02, kAcrossX, 0.035, score); }
// Across the box's far wall (its +y wall, 6 mm thick, centred 42 mm from the box centre).
DecodedGrasp boxGrasp() { return decoded(1, 0.50, -0.08 + 0.042, 0.045, kAcrossX, 0.028, 0.9); }

plugin::Params params(std::vector<std::pair<std::string, plugin::ParamValue>> changes) {
  plugin::Params p = plugin::Params::defaults(pick::PickExecutor::schema());
  p.set("frames", std::int64_t(2));
  for (auto& [k, v] : changes) p.set(k, v);
  return p;
}

struct PickRun {
  EpisodeResult result;
  std::unique_ptr<world::SyntheticEnvironment> env;
  std::filesystem::path dir;
};

PickRun runPick(const std::vector<DecodedGrasp>& grasps, MotionPlanner* planner, const plugin::Params& p,
        const std::string& name, world::Scene scene = pickScene()) {
  PickRun r;
  r.env = episode(std::move(scene), "target", "bin");
  r.dir = reportDir(name);
  NullPolicy policy;
  PresetDecoder decoder;
  decoder.grasps = grasps;
  Report report(r.dir);
  pick::PickExecutor ex(p);
  ExecutionContext ctx{*r.env, policy, decoder, planner, report, 7, 0};
  r.result = ex.run(ctx);
  return r;
}

}  // namespace

TEST(PickExecutor, PicksTheTargetIntoTheContainerItFindsInTheDepthImage) {
  const PickRun r = runPick({targetGrasp(), boxGrasp()}, nullptr, params({}), "into_box");
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_EQ(metric(r.result, "true_picks"), 1);
  EXPECT_EQ(metric(r.result, "false_picks"), 0);
  EXPECT_EQ(metric(r.result, "placed"), 1);
  const world::Scene& s = r.env->scene();
  const int t = s.find("target"), b = s.find("bin");
  ASSERT_GE(t, 0);
  EXPECT_EQ(containment(s, std::size_t(b), std::size_t(t)), Containment::Inside);
  const std::string pr = readTextFile(r.dir / "precision_recall.csv");
  EXPECT_NE(pr.find("1,1,0,1,1,1.0000,1.0000"), std::string::npos) << pr;
  EXPECT_TRUE(std::filesystem::exists(r.dir / "figures" / "pick_e000_00.png"));
}

TEST(PickExecutor, AFailedPlanIsReportedWithItsReasonAndLeavesTheSceneUnchanged) {
  FailingPlanner planner;
  const world::Scene before = pickScene();
  const PickRun r = runPick({targetGrasp(), boxGrasp()}, &planner, params({}), "plan_fails");
  EXPECT_FALSE(r.result.success);
  EXPECT_NE(r.result.message.find("no IK"), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.message.find("beyond the arm's reach"), std::string::npos) << r.result.message;
  EXPECT_EQ(metric(r.result, "attempts"), 0);   // a refusal is not an attempt: the arm never moved
  EXPECT_EQ(metric(r.result, "refusals"), 1);   // the one candidate, after its refinements
  EXPECT_EQ(metric(r.result, "plan_failures"), 1);
  EXPECT_EQ(metric(r.result, "refused_plan_no IK"), 1);
  // The decoded pose first, then each refinement: every one refused.
  ASSERT_EQ(planner.requests.size(), 1u + defaultRefinements().size());
  EXPECT_NEAR(planner.requests[0].grasp.position.x(), 0.40, 1e-9);
  ASSERT_TRUE(planner.requests[0].place.has_value());
  // In the box's inside, found from depth (108 x 78 mm; the 80 x 30 mm block's free spot
  // lies towards one corner, its footprint clear of the walls).
  EXPECT_NEAR(planner.requests[0].place->x(), 0.50, 0.054 - 0.040);
  EXPECT_NEAR(planner.requests[0].place->y(), -0.08, 0.039 - 0.015);
  const world::Scene& s = r.env->scene();
  ASSERT_EQ(s.objects.size(), before.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(s.objects[i].model->id, before.objects[i].model->id);
    EXPECT_DOUBLE_EQ(s.objects[i].pose.x, before.objects[i].pose.x);
    EXPECT_DOUBLE_EQ(s.objects[i].pose.y, before.objects[i].pose.y);
    EXPECT_DOUBLE_EQ(s.objects[i].pose.base_z, before.objects[i].pose.base_z);
  }
}

TEST(PickExecutor, AnAcceptedPlanIsExecuted) {
  AcceptingPlanner planner;
  const PickRun r = runPick({targetGrasp(), boxGrasp()}, &planner, params({}), "plan_ok");
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_GE(planner.requests.size(), 1u);
}

TEST(PickExecutor, LiftingTheWrongObjectLowersPrecision) {
  const DecodedGrasp wrong = decoded(0, 0.33, -0.05, 0.02, kAcrossX, 0.035, 0.9);
  const PickRun r = runPick({wrong, boxGrasp()}, nullptr, params({}), "wrong");
  EXPECT_FALSE(r.result.success);
  EXPECT_EQ(metric(r.result, "true_picks"), 0);
  EXPECT_EQ(metric(r.result, "false_picks"), 1);
  EXPECT_EQ(r.env->scene().find("target"), 0);  // the target is still where it was
}

TEST(PickExecutor, GraspsBelowTheThresholdAreNotExecuted) {
  const PickRun r = runPick({targetGrasp(0.79), boxGrasp()}, nullptr, params({}), "threshold");
  EXPECT_FALSE(r.result.success);
  EXPECT_EQ(metric(r.result, "attempts"), 0);
  EXPECT_NE(r.result.message.find("threshold 0.80"), std::string::npos) << r.result.message;
  const PickRun lower = runPick({targetGrasp(0.79), boxGrasp()}, nullptr, params({{"threshold", 0.7}}), "threshold_low");
  EXPECT_EQ(metric(lower.result, "true_picks"), 1);
}

TEST(PickExecutor, TheContainerIsFoundAtTheFirstContainerGraspWhoseDepthShowsAnInside) {
  // Branch o2's most confident grasp is on the distractor, where the depth image shows no box;
  // its weaker second one is on the box's wall.
  const DecodedGrasp on_distractor = decoded(1, 0.33, -0.05, 0.02, kAcrossX, 0.03, 0.95);
  DecodedGrasp weak_box = boxGrasp();
  weak_box.pixel.score = weak_box.robot.score = 0.2;
  const PickRun r = runPick({targetGrasp(), on_distractor, weak_box}, nullptr, params({}), "second_container_grasp");
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_EQ(metric(r.result, "placed"), 1);
  // Below container_threshold the box's grasp is not tried, and the stop says why.
  const PickRun strict = runPick({targetGrasp(), on_distractor, weak_box}, nullptr,
                                 params({{"container_threshold", 0.5}}), "container_threshold");
  EXPECT_EQ(metric(strict.result, "attempts"), 0);
  EXPECT_NE(strict.result.message.find("none of the 1 container grasps at or above 0.50 shows a container interior"),
            std::string::npos)
      << strict.result.message;
  // The stop has a frame of its own (the grasp it would have made, the container grasp it tried).
  EXPECT_TRUE(std::filesystem::exists(strict.dir / "figures" / "pick_e000_00.png"));
}

TEST(PickExecutor, APhysicalFailureIsCountedByCauseAndNotRepeatedOnTheSameSpot) {
  // Decoded too narrow for the block: the fingers land on it (neither the margin nor the
  // widening to clear it is on).
  DecodedGrasp narrow = targetGrasp();
  narrow.robot.width_m = 0.015;
  const PickRun r = runPick({narrow, boxGrasp()}, nullptr,
                            params({{"opening_margin_m", 0.0}, {"widen_to_clear", false}}), "narrow");
  EXPECT_FALSE(r.result.success);
  EXPECT_EQ(metric(r.result, "grasp_too_narrow"), 1);
  EXPECT_EQ(metric(r.result, "attempts"), 1);  // excluded afterwards: nothing else to try
  EXPECT_EQ(r.env->scene().find("target"), 0);
}

TEST(PickExecutor, AnOpeningTooNarrowForTheObjectIsWidenedFromTheDepthImage) {
  // The same too-narrow grasp: by default the depth image shows the block under the fingers,
  // the gripper opens wider and the block is held.
  DecodedGrasp narrow = targetGrasp();
  narrow.robot.width_m = 0.015;
  const PickRun r = runPick({narrow, boxGrasp()}, nullptr, params({{"opening_margin_m", 0.0}}), "widened");
  EXPECT_EQ(metric(r.result, "grasp_too_narrow"), -1) << r.result.message;  // no such outcome at all
  EXPECT_EQ(metric(r.result, "grasp_held"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "true_picks"), 1) << r.result.message;
}

TEST(PickExecutor, IdenticalCopiesAreEachCountedAndTheEpisodeEndsWhenAllArePlaced) {
  // Two copies of one target share its object id, as experiment_scenes builds them.
  world::Scene s;
  const auto copy = block("target", 0.04, 0.025, 0.02);
  s.add(copy, {0.40, 0.08, 0.0, 0.0});
  s.add(copy, {0.40, 0.15, 0.0, 0.0});
  s.add(box("bin"), {0.50, -0.08, 0.0, 0.0});
  const DecodedGrasp first = decoded(0, 0.40, 0.08, 0.02, kAcrossX, 0.03, 0.95);
  const DecodedGrasp second = decoded(0, 0.40, 0.15, 0.02, kAcrossX, 0.03, 0.9);
  const PickRun r = runPick({first, second, boxGrasp()}, nullptr, params({}), "copies", std::move(s));
  EXPECT_EQ(metric(r.result, "targets"), 2);
  EXPECT_EQ(metric(r.result, "true_picks"), 2) << r.result.message;
  EXPECT_EQ(metric(r.result, "repicks"), 0) << r.result.message;
  EXPECT_EQ(metric(r.result, "placed"), 2) << r.result.message;
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_NE(r.result.message.find("every target placed"), std::string::npos) << r.result.message;
}

TEST(PickExecutor, CopiesAreSetDownBesideEachOtherOnTheBoxsFloorNotOntoTheFirst) {
  // Three 30 mm tall copies: dropped onto each other the third would rest 64 mm up, above the
  // 45 mm rim; set down on free floor found in depth, all three are inside.
  world::Scene s;
  const auto copy = block("target", 0.04, 0.025, 0.03);
  s.add(copy, {0.40, 0.08, 0.0, 0.0});
  s.add(copy, {0.40, 0.15, 0.0, 0.0});
  s.add(copy, {0.34, 0.12, 0.0, 0.0});
  s.add(box("bin"), {0.50, -0.08, 0.0, 0.0});
  const PickRun r = runPick({decoded(0, 0.40, 0.08, 0.03, kAcrossX, 0.03, 0.95), decoded(0, 0.40, 0.15, 0.03, kAcrossX, 0.03, 0.9),
                             decoded(0, 0.34, 0.12, 0.03, kAcrossX, 0.03, 0.85), boxGrasp()},
                            nullptr, params({{"max_attempts", std::int64_t(8)}}), "copies_beside", std::move(s));
  EXPECT_EQ(metric(r.result, "placed"), 3) << r.result.message;
  const auto& objects = r.env->scene().objects;
  const int bin = r.env->scene().find("bin");
  ASSERT_GE(bin, 0);
  int on_floor = 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].model->id != "target") continue;
    EXPECT_EQ(containment(r.env->scene(), std::size_t(bin), i), Containment::Inside) << "copy at " << objects[i].pose.x << ", " << objects[i].pose.y;
    on_floor += objects[i].pose.base_z < 0.006 ? 1 : 0;
  }
  EXPECT_EQ(on_floor, 3);
}

TEST(PickExecutor, LiftingAnObjectBackOutOfTheContainerIsARepickNotAPick) {
  // The target already lies in the box; the only confident grasp is on it, inside the box.
  world::Scene s;
  s.add(box("bin"), {0.50, -0.08, 0.0, 0.0});
  s.add(block("target", 0.04, 0.025, 0.02), {0.50, -0.08, 0.0, 0.0});
  s.add(block("target", 0.04, 0.025, 0.02), {0.40, 0.15, 0.0, 0.0});
  const DecodedGrasp in_box = decoded(0, 0.50, -0.08, 0.024, kAcrossX, 0.03, 0.95);
  const PickRun r = runPick({in_box, boxGrasp()}, nullptr, params({{"max_attempts", std::int64_t(1)}}), "repick",
                            std::move(s));
  EXPECT_EQ(metric(r.result, "attempts"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "repicks"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "true_picks"), 0) << r.result.message;
  EXPECT_FALSE(r.result.success);
}

TEST(PickExecutor, LiftingTheContainerItselfIsAFalsePick) {
  // Branch o1 points at the box's wall: the box is lifted, set down again, and counted wrong.
  const DecodedGrasp wall_as_o1 = decoded(0, 0.50, -0.08 + 0.042, 0.045, kAcrossX, 0.028, 0.95);
  const PickRun r = runPick({wall_as_o1, boxGrasp()}, nullptr, params({{"max_attempts", std::int64_t(1)}}),
                            "lift_container");
  EXPECT_EQ(metric(r.result, "attempts"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "false_picks"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "true_picks"), 0) << r.result.message;
  EXPECT_EQ(metric(r.result, "placed"), 0) << r.result.message;
  EXPECT_FALSE(r.result.success);
}

TEST(PickExecutor, IntoTheBinWithIndiscriminateTargets) {
  const DecodedGrasp other = decoded(0, 0.33, -0.05, 0.02, kAcrossX, 0.035, 0.85);
  const PickRun r = runPick({targetGrasp(), other}, nullptr,
                    params({{"place", std::string("bin")}, {"targets", std::string("any")}, {"adapt", false}}), "bin");
  // Both blocks are lifted (the box is too wide for the gripper and is never decoded here).
  EXPECT_EQ(metric(r.result, "true_picks"), 2);
  EXPECT_EQ(metric(r.result, "false_picks"), 0);
  const world::Scene& s = r.env->scene();
  const auto& t = s.objects[std::size_t(s.find("target"))].pose;
  EXPECT_LT(t.y, -0.3);  // in the bin beside the table
}

TEST(PickExecutor, BadParametersAreInputErrors) {
  EXPECT_THROW(pick::PickExecutor(params({{"bin_xy", std::vector<double>{0.4}}})), InputError);
  EXPECT_THROW(pick::PickExecutor(params({{"container_branch", std::int64_t(0)}})), InputError);
}

namespace {

// Two targets picked in a predefined order (pick and place 2): "first", then "second", both into "bin".
struct SequenceRun {
  EpisodeResult result;
  int adaptations = 0;
};
SequenceRun runSequence(const std::vector<DecodedGrasp>& grasps, const std::string& name) {
  world::Scene s;
  s.add(block("first", 0.04, 0.025, 0.02), {0.40, 0.08, 0.0, 0.0});
  s.add(block("second", 0.04, 0.025, 0.02), {0.36, 0.16, 0.0, 0.0});
  s.add(box("bin"), {0.50, -0.08, 0.0, 0.0});
  auto renderer = std::make_shared<const world::Renderer>(world::defaultCamera());
  std::vector<world::SceneTask> tasks = {{{}, {"first", "bin"}, {0, 0}}, {{}, {"second", "bin"}, {0, 0}}};
  world::SyntheticEnvironment env("test/sequence", renderer, std::move(tasks), std::move(s), world::NoiseOptions{}, 1);
  NullPolicy policy;
  policy.needs_support = true;
  PresetDecoder decoder;
  decoder.grasps = grasps;
  Report report(reportDir(name));
  pick::PickExecutor ex(params({}));
  ExecutionContext ctx{env, policy, decoder, nullptr, report, 7, 0};
  SequenceRun r;
  r.result = ex.run(ctx);
  r.adaptations = policy.adapted;
  return r;
}

DecodedGrasp onFirst(double score) { return decoded(0, 0.40, 0.08, 0.02, kAcrossX, 0.03, score); }
DecodedGrasp onSecond(double score) { return decoded(0, 0.36, 0.16, 0.02, kAcrossX, 0.03, score); }

}  // namespace

TEST(PickExecutor, ASequenceAdaptsToEachTargetInTurnAndPicksThemInOrder) {
  const SequenceRun r = runSequence({onFirst(0.95), onSecond(0.9), boxGrasp()}, "sequence");
  EXPECT_EQ(r.adaptations, 2);  // once per target of the sequence
  EXPECT_EQ(metric(r.result, "targets"), 2);
  EXPECT_EQ(metric(r.result, "true_picks"), 2) << r.result.message;
  EXPECT_EQ(metric(r.result, "false_picks"), 0) << r.result.message;
  EXPECT_EQ(metric(r.result, "placed"), 2) << r.result.message;
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_NE(r.result.message.find("target 1 (first): every target placed"), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.message.find("target 2 (second): every target placed"), std::string::npos) << r.result.message;
}

TEST(PickExecutor, ATargetLiftedOutOfItsTurnIsAFalsePick) {
  // The most confident grasp is on "second" while "first" is asked for.
  const SequenceRun r = runSequence({onSecond(0.95), onFirst(0.9), boxGrasp()}, "out_of_turn");
  EXPECT_EQ(metric(r.result, "false_picks"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "true_picks"), 1) << r.result.message;  // "first", after the wrong lift
  EXPECT_FALSE(r.result.success) << r.result.message;
}

namespace {

// A 40 x 30 x 20 mm target at (0.40, 0.08) between two 40 x 40 x 40 mm neighbours, 4 mm off
// its long sides: closing along y no opening within the stroke clears them, along x it is free.
world::Scene hemmedInScene() {
  world::Scene s;
  s.add(block("target", 0.04, 0.03, 0.02), {0.40, 0.08, 0.0, 0.0});
  s.add(block("left", 0.04, 0.04, 0.04), {0.40, 0.08 + 0.015 + 0.004 + 0.02, 0.0, 0.0});
  s.add(block("right", 0.04, 0.04, 0.04), {0.40, 0.08 - 0.015 - 0.004 - 0.02, 0.0, 0.0});
  return s;
}

plugin::Params binParams(std::vector<std::pair<std::string, plugin::ParamValue>> changes) {
  changes.insert(changes.begin(), {"place", std::string("bin")});
  return params(std::move(changes));
}

/// Refuses any grasp closing within 5 degrees of `yaw` (mod 180): the pose as decoded.
class YawRefusingPlanner : public MotionPlanner {
 public:
  explicit YawRefusingPlanner(double yaw) : yaw_(yaw) {}
  std::string describe() const override { return "test planner refusing one yaw"; }
  planning::PickPlacePlan planPickPlace(const planning::PickPlaceRequest& r) const override {
    requests.push_back(r);
    planning::PickPlacePlan p;
    const double d = std::abs(std::remainder(r.grasp.yaw_rad - yaw_, M_PI));
    p.status = d < 5 * M_PI / 180 ? planning::PlanningStatus::CartesianPathFailed : planning::PlanningStatus::Success;
    if (!p.ok()) p.reason = "the descent would hit the wrist's limit";
    return p;
  }
  mutable std::vector<planning::PickPlaceRequest> requests;

 private:
  double yaw_;
};

}  // namespace

TEST(PickExecutor, ABestGraspBlockedByNeighboursIsSolvedThroughALowerRankedCandidate) {
  const DecodedGrasp blocked = decoded(0, 0.40, 0.08, 0.02, kAcrossX, 0.035, 0.95);  // fingers onto the neighbours
  const DecodedGrasp along = decoded(0, 0.40, 0.08, 0.02, 0.0, 0.045, 0.85);         // across the 40 mm length
  const PickRun r = runPick({blocked, along}, nullptr, binParams({}), "lower_ranked", hemmedInScene());
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_EQ(metric(r.result, "attempts"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "refusals"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "refused_fingers_blocked"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "lower_ranked"), 1) << r.result.message;
  // Committed to the best grasp alone, the episode moves nothing and fails.
  const PickRun best_only =
      runPick({blocked, along}, nullptr, binParams({{"max_candidates", std::int64_t(1)}, {"move_blockers", false}}),
              "best_only", hemmedInScene());
  EXPECT_FALSE(best_only.result.success);
  EXPECT_EQ(metric(best_only.result, "attempts"), 0) << best_only.result.message;
  EXPECT_EQ(best_only.env->scene().find("target"), 0);
}

TEST(PickExecutor, ABestGraspThePlannerRefusesIsSolvedByARefinedCandidate) {
  const DecodedGrasp g = targetGrasp();
  YawRefusingPlanner planner(g.robot.yaw_rad);
  const PickRun r = runPick({g, boxGrasp()}, &planner, params({}), "refined");
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_EQ(metric(r.result, "refined"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "attempts"), 1) << r.result.message;
  ASSERT_GE(planner.requests.size(), 2u);
  EXPECT_GT(std::abs(std::remainder(planner.requests.back().grasp.yaw_rad - g.robot.yaw_rad, M_PI)), 0.1);
  // Without refinement the only candidate is refused and nothing moves.
  YawRefusingPlanner strict(g.robot.yaw_rad);
  const PickRun unrefined = runPick({g, boxGrasp()}, &strict, params({{"refine", false}}), "unrefined");
  EXPECT_FALSE(unrefined.result.success);
  EXPECT_EQ(metric(unrefined.result, "attempts"), 0) << unrefined.result.message;
  EXPECT_EQ(strict.requests.size(), 1u);
}

TEST(PickExecutor, ATargetWithNoFeasibleGraspIsSolvedByMovingTheNeighboursAside) {
  // Closing along y, the only candidate's fingers come down on a 30 x 50 x 40 mm neighbour on
  // each side; nothing else is decoded. Each neighbour can be taken across its 30 mm side.
  world::Scene s;
  s.add(block("target", 0.04, 0.03, 0.02), {0.40, 0.08, 0.0, 0.0});
  s.add(block("left", 0.03, 0.05, 0.04), {0.40, 0.08 + 0.015 + 0.004 + 0.025, 0.0, 0.0});
  s.add(block("right", 0.03, 0.05, 0.04), {0.40, 0.08 - 0.015 - 0.004 - 0.025, 0.0, 0.0});
  const DecodedGrasp blocked = decoded(0, 0.40, 0.08, 0.02, kAcrossX, 0.035, 0.95);
  const PickRun r = runPick({blocked}, nullptr, binParams({}), "move_aside", s);
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_EQ(metric(r.result, "moved_aside"), 2) << r.result.message;
  EXPECT_EQ(metric(r.result, "true_picks"), 1) << r.result.message;
  EXPECT_EQ(metric(r.result, "false_picks"), 0) << r.result.message;  // moving aside is not a pick
  const world::Scene& after = r.env->scene();
  for (const char* id : {"left", "right"}) {
    const int i = after.find(id);
    ASSERT_GE(i, 0) << id << " is still on the table";
    const auto& pose = after.objects[std::size_t(i)].pose;
    EXPECT_GT(std::hypot(pose.x - 0.40, pose.y - 0.08), 0.06) << id << " was set down out of the way";
  }
  // Without moving neighbours the target stays where it is.
  const PickRun stuck = runPick({blocked}, nullptr, binParams({{"move_blockers", false}}), "no_move_aside", s);
  EXPECT_FALSE(stuck.result.success);
  EXPECT_EQ(metric(stuck.result, "attempts"), 0) << stuck.result.message;
}

TEST(PickExecutor, WithMujocoPhysicsPicksTheTargetIntoTheContainer) {
  const PickRun r = runPick({targetGrasp(), boxGrasp()}, nullptr, params({{"physics", std::string("mujoco")}}),
                            "into_box_mujoco");
  EXPECT_TRUE(r.result.success) << r.result.message;
  EXPECT_EQ(metric(r.result, "true_picks"), 1);
  const world::Scene& s = r.env->scene();
  EXPECT_EQ(containment(s, std::size_t(s.find("bin")), std::size_t(s.find("target"))), Containment::Inside);
}

TEST(PickExecutor, WithMujocoPhysicsATooNarrowOpeningIsCountedByItsCause) {
  DecodedGrasp narrow = targetGrasp();
  narrow.robot.width_m = 0.015;
  const PickRun r = runPick({narrow, boxGrasp()}, nullptr,
                            params({{"opening_margin_m", 0.0}, {"widen_to_clear", false},
                                    {"physics", std::string("mujoco")}}),
                            "narrow_mujoco");
  EXPECT_FALSE(r.result.success);
  EXPECT_EQ(metric(r.result, "grasp_too_narrow"), 1);
}
