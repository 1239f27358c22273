// The MuJoCo grasp backend: each failure cause in a scene built so that it is the cause, and
// the simulation's determinism. Scenes come from tests/execution/test_objects.h, like the
// outcome model's tests, so both backends are specified on the same objects.
#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/core/error.h"
#include "fewgrasp/physics/mujoco_grasp.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution;
using namespace fewgrasp::execution::test;
using namespace fewgrasp::physics;

namespace {

constexpr double kAcrossX = M_PI / 2;  // closing along robot y: across an object lying along x

world::Scene oneBlock(double width = 0.03, double height = 0.02, double density = 500) {
  world::Scene s;
  s.add(block("target", 0.08, width, height, density), {0.45, 0.0, 0.0, 0.0});
  return s;
}

// A 300 mm bar, 24 mm square, of 0.4 kg along x (the pitfall measured in shared/REFERENCE.md).
world::Scene heavyBar(double friction) {
  world::ObjectModel m{"bar", "bar", {}, {}};
  m.parts.push_back(prism("bar", rect(-0.15, -0.012, 0.15, 0.012), 0.024, 0.4 / (0.3 * 0.024 * 0.024), friction));
  m.points.push_back(point("bar", {0, 0}, 0.04));
  m.validate();
  world::Scene s;
  s.add(std::make_shared<const world::ObjectModel>(m), {0.45, 0.0, 0.0, 0.0});
  return s;
}

}  // namespace

TEST(MujocoGrasp, CentredGraspOnABlockHolds) {
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(oneBlock(), GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(t.outcome.status, GraspStatus::Held) << t.outcome.reason;
  EXPECT_EQ(t.outcome.object, 0);
  EXPECT_EQ(t.outcome.part, "body");
  EXPECT_GT(t.lift_fraction, 0.95);
  EXPECT_LT(t.tilt_deg, 2.0);
  EXPECT_NEAR(t.opening_after_close_m, 0.03, 0.003);  // the block's width, less the soft contacts' give
}

TEST(MujocoGrasp, GraspOffCentreAlongTheClosingLinePushesTheBlockIntoTheMiddle) {
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(oneBlock(), GripperModel{}, grasp(0.45, 0.01, 0.01, kAcrossX, 0.06));
  ASSERT_EQ(t.outcome.status, GraspStatus::Held) << t.outcome.reason;
  // The block's middle lay 10 mm along the closing direction (-y in the hand frame) from the
  // TCP: the first finger pushes it that far, as the outcome model's centring says.
  EXPECT_NEAR(t.outcome.centring_offset_m, -0.01, 0.003);
}

TEST(MujocoGrasp, OpeningNarrowerThanThePartFails) {
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(oneBlock(0.04), GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.03));
  EXPECT_EQ(t.outcome.status, GraspStatus::TooNarrow) << t.outcome.reason;
  EXPECT_EQ(t.outcome.object, 0);
  EXPECT_GT(t.tip_height_error_m, 0.005);  // the fingers rest on the block's top
}

TEST(MujocoGrasp, ALongHeavyBarHeldFarFromItsCentreSlipsButHoldsAtTheCentre) {
  MujocoGraspEvaluator physics;
  const world::Scene s = heavyBar(0.2);
  const MujocoTrial far = physics.simulate(s, GripperModel{}, grasp(0.45 - 0.12, 0, 0.012, kAcrossX, 0.045));
  EXPECT_EQ(far.outcome.status, GraspStatus::Slipped) << far.outcome.reason;
  EXPECT_GT(far.tilt_deg, 10.0);
  const MujocoTrial centre = physics.simulate(s, GripperModel{}, grasp(0.45, 0, 0.012, kAcrossX, 0.045));
  EXPECT_EQ(centre.outcome.status, GraspStatus::Held) << centre.outcome.reason;
  // Friction is the cause: the same far grasp on a grippier bar holds.
  const MujocoTrial grippy = physics.simulate(heavyBar(0.9), GripperModel{}, grasp(0.45 - 0.12, 0, 0.012, kAcrossX, 0.045));
  EXPECT_EQ(grippy.outcome.status, GraspStatus::Held) << grippy.outcome.reason;
}

TEST(MujocoGrasp, AFragilePartBreaksAboveItsForceThresholdOnly) {
  world::Scene s;
  s.add(block("glass", 0.08, 0.03, 0.02, 300, /*fragile=*/true), {0.45, 0.0, 0.0, 0.0});
  GraspSequence sequence;
  sequence.fragile_break_force_n = 15.0;
  MujocoGraspEvaluator physics({}, sequence);
  GripperModel gentle, firm;
  gentle.grip_force_n = 8.0;
  firm.grip_force_n = 30.0;
  const MujocoTrial soft = physics.simulate(s, gentle, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(soft.outcome.status, GraspStatus::Held) << soft.outcome.reason;
  EXPECT_LT(soft.max_fragile_force_n, 15.0);
  const MujocoTrial hard = physics.simulate(s, firm, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(hard.outcome.status, GraspStatus::Damaged) << hard.outcome.reason;
  EXPECT_GT(hard.max_fragile_force_n, 15.0);
}

TEST(MujocoGrasp, ClosingOnTheEmptyTableMisses) {
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(oneBlock(), GripperModel{}, grasp(0.30, 0.1, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(t.outcome.status, GraspStatus::Missed) << t.outcome.reason;
}

TEST(MujocoGrasp, AFingerLandingOnANeighbourIsACollision) {
  world::Scene s = oneBlock();
  s.add(block("neighbour", 0.08, 0.03, 0.04), {0.45, 0.04, 0.0, 0.0});  // under the +y finger, taller
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.045));
  EXPECT_EQ(t.outcome.status, GraspStatus::FingerCollision) << t.outcome.reason;
  EXPECT_EQ(t.outcome.obstacle, 1);
}

TEST(MujocoGrasp, ClosingOnTwoTouchingObjectsIsReported) {
  world::Scene s;
  s.add(block("a", 0.08, 0.02, 0.02), {0.45, -0.0101, 0.0, 0.0});
  s.add(block("b", 0.08, 0.02, 0.02), {0.45, 0.0101, 0.0, 0.0});
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.06));
  EXPECT_EQ(t.outcome.status, GraspStatus::TwoObjects) << t.outcome.reason;
}

TEST(MujocoGrasp, OpeningBeyondTheStrokeIsRefusedWithoutSimulating) {
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(oneBlock(), GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.10));
  EXPECT_EQ(t.outcome.status, GraspStatus::OpeningOutOfRange);
  EXPECT_EQ(t.steps, 0);
}

TEST(MujocoGrasp, TheSameGraspGivesTheSameTrialAndTheModelIsCompiledOncePerScene) {
  MujocoGraspEvaluator physics;
  const world::Scene s = heavyBar(0.3);
  const MujocoTrial a = physics.simulate(s, GripperModel{}, grasp(0.40, 0, 0.012, kAcrossX, 0.045));
  const MujocoTrial other = physics.simulate(s, GripperModel{}, grasp(0.45, 0, 0.012, kAcrossX, 0.045));
  const MujocoTrial b = physics.simulate(s, GripperModel{}, grasp(0.40, 0, 0.012, kAcrossX, 0.045));
  EXPECT_EQ(a.outcome.status, b.outcome.status);
  EXPECT_EQ(a.tilt_deg, b.tilt_deg);
  EXPECT_EQ(a.lift_fraction, b.lift_fraction);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(physics.compilations(), 1);
  (void)other;
}

TEST(MujocoGrasp, ARoundDomePartIsGraspedAsAConvexMesh) {
  world::ObjectModel m{"ball", "ball", {}, {}};
  world::Part p = prism("ball", {}, 0.05, 200, 0.6);
  for (int i = 0; i < 20; ++i) p.outline.emplace_back(0.025 * std::cos(2 * M_PI * i / 20), 0.025 * std::sin(2 * M_PI * i / 20));
  p.profile = {world::ProfileKind::Dome, 0.0, 0.05};
  m.parts.push_back(p);
  m.points.push_back(point("ball", {0, 0}, 0.06));
  m.validate();
  world::Scene s;
  s.add(std::make_shared<const world::ObjectModel>(m), {0.45, 0.0, 0.0, 0.0});
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.065));
  EXPECT_EQ(t.outcome.status, GraspStatus::Held) << t.outcome.reason;
  // The pads hold it on its curved flank: wider apart than a closed hand, at most its 50 mm
  // diameter. (Squeezed hard, the light dome creeps up the pads to a narrower section: the soft
  // contacts' give, docs/physics.md.)
  EXPECT_GT(t.opening_after_close_m, 0.03);
  EXPECT_LT(t.opening_after_close_m, 0.05);
}

TEST(MujocoGrasp, OutOfRangeSettingsNameTheirField) {
  ContactSettings contact;
  contact.condim = 2;
  try {
    MujocoGraspEvaluator bad(contact);
    FAIL() << "condim 2 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("condim = 2"), std::string::npos) << e.what();
  }
  GraspSequence sequence;
  sequence.lift_m = -1;
  EXPECT_THROW(MujocoGraspEvaluator({}, sequence), UsageError);
}

TEST(MujocoGrasp, OnlyObjectsWithinTheHandsReachAndWhatTheyRestOnAreSimulated) {
  world::Scene s = oneBlock();                                   // 0: under the TCP
  s.add(block("far", 0.04, 0.03, 0.02), {0.30, 0.15, 0.0, 0.0});  // 1: out of reach
  s.add(block("support", 0.04, 0.04, 0.03), {0.62, 0.0, 0.0, 0.0});  // 2: out of reach, but carries 3
  s.add(block("on_top", 0.12, 0.03, 0.02), {0.57, 0.0, 0.0, 0.03});  // 3: its end reaches the hand
  MujocoGraspEvaluator physics;
  const auto g = grasp(0.45, 0, 0.01, kAcrossX, 0.045);
  EXPECT_EQ(physics.simulatedObjects(s, GripperModel{}, g), (std::vector<int>{0, 2, 3}));
  // Indices in the outcome are the scene's, not the simulated subset's.
  world::Scene shifted;
  shifted.add(block("far", 0.04, 0.03, 0.02), {0.30, 0.15, 0.0, 0.0});
  shifted.add(block("target", 0.08, 0.03, 0.02), {0.45, 0.0, 0.0, 0.0});
  EXPECT_EQ(physics.simulate(shifted, GripperModel{}, g).outcome.object, 1);
}

namespace {

// One part as its own object at (0.45, 0), its designated point at the origin.
world::Scene onePart(world::Part p) {
  world::ObjectModel m{"part", "part", {}, {}};
  m.points.push_back(point(p.name, {0, 0}, 0.03));
  m.parts.push_back(std::move(p));
  m.validate();
  world::Scene s;
  s.add(std::make_shared<const world::ObjectModel>(m), {0.45, 0.0, 0.0, 0.0});
  return s;
}

std::vector<Eigen::Vector2d> circle(double r, int n) {
  std::vector<Eigen::Vector2d> o;
  for (int k = 0; k < n; ++k) o.emplace_back(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n));
  return o;
}

}  // namespace

TEST(MujocoGrasp, ALightRoundDiscIsHeldNotSqueezedThroughThePads) {
  // 25 mm across, 8 mm high, 2 g, a convex mesh: with softer contacts (solimp 0.95 / 0.99) and
  // no contact mass the two 60 N pads passed through it and closed on nothing.
  const world::Scene s = onePart(prism("disc", circle(0.0125, 16), 0.008, 500, 0.6));
  MujocoGraspEvaluator physics;
  const MujocoTrial t = physics.simulate(s, GripperModel{}, grasp(0.45, 0, 0.003, kAcrossX, 0.04));
  EXPECT_EQ(t.outcome.status, GraspStatus::Held) << t.outcome.reason;
  EXPECT_NEAR(t.opening_after_close_m, 0.025, 0.004);
  ContactSettings soft;
  soft.solimp_d0 = 0.95;
  soft.solimp_dwidth = 0.99;
  soft.min_contact_mass_kg = 0;
  MujocoGraspEvaluator soft_physics(soft);
  EXPECT_NE(soft_physics.simulate(s, GripperModel{}, grasp(0.45, 0, 0.003, kAcrossX, 0.04)).outcome.status,
            GraspStatus::Held);
}

TEST(MujocoGrasp, PadsOnAFlankSteeperThanTheFrictionAngleLoseALyingHalfCylinder) {
  // The outcome model's friction-cone rule, simulated: a half-cylinder of radius 12 mm at mu
  // 0.5 (friction angle 26.6 degrees) holds with the tips 2.4 mm up (flank tilted 11.5
  // degrees) and slips with them 6 mm up (30 degrees); at mu 0.8 (38.7 degrees) 6 mm holds.
  // (Between, MuJoCo's margin is narrower than the rule's: the mesh's 5 layers make facets
  // steeper than the circle just below each layer, and the soft pad sinks onto them.)
  auto rod = [](double mu) {
    world::Part p = prism("rod", rect(-0.04, -0.012, 0.04, 0.012), 0.012, 700, mu);
    p.profile.kind = world::ProfileKind::CylinderX;
    return onePart(p);
  };
  MujocoGraspEvaluator physics;
  const GripperModel g;
  EXPECT_EQ(physics.simulate(rod(0.5), g, grasp(0.45, 0, 0.0024, kAcrossX, 0.034)).outcome.status, GraspStatus::Held);
  EXPECT_EQ(physics.simulate(rod(0.5), g, grasp(0.45, 0, 0.006, kAcrossX, 0.034)).outcome.status,
            GraspStatus::Slipped);
  EXPECT_EQ(physics.simulate(rod(0.8), g, grasp(0.45, 0, 0.006, kAcrossX, 0.034)).outcome.status, GraspStatus::Held);
}

TEST(MujocoGrasp, OneModelServesTheSceneAfterAPickAndAPushAndMatchesAFreshOne) {
  world::Scene s;
  s.add(block("first", 0.08, 0.03, 0.02), {0.45, 0.0, 0.0, 0.0});
  s.add(block("second", 0.06, 0.03, 0.02), {0.45, 0.2, 0.0, 0.3});
  s.add(block("third", 0.06, 0.04, 0.03), {0.30, -0.2, 0.0, 0.0});
  MujocoGraspEvaluator episode;
  EXPECT_EQ(episode.simulate(s, GripperModel{}, grasp(0.45, 0, 0.01, kAcrossX, 0.045)).outcome.status,
            GraspStatus::Held);
  // The first block is picked, the second pushed 2 cm: the same model, the others placed anew.
  world::Scene after;
  after.add(s.objects[2].model, s.objects[2].pose);
  after.add(s.objects[1].model, {0.47, 0.2, 0.0, 0.3});
  const auto g = grasp(0.47, 0.2, 0.01, 0.3 + kAcrossX, 0.045);
  const MujocoTrial reused = episode.simulate(after, GripperModel{}, g);
  EXPECT_EQ(episode.compilations(), 1);
  EXPECT_EQ(reused.outcome.status, GraspStatus::Held) << reused.outcome.reason;
  EXPECT_EQ(reused.outcome.object, 1);
  MujocoGraspEvaluator fresh;
  const MujocoTrial alone = fresh.simulate(after, GripperModel{}, g);
  EXPECT_EQ(alone.outcome.status, reused.outcome.status);
  EXPECT_NEAR(alone.lift_fraction, reused.lift_fraction, 1e-6);
  EXPECT_NEAR(alone.opening_after_close_m, reused.opening_after_close_m, 1e-6);
  // A scene with an object the model has no slot for compiles a new one.
  world::Scene other = after;
  other.add(block("new", 0.05, 0.03, 0.02), {0.6, 0.0, 0.0, 0.0});
  episode.simulate(other, GripperModel{}, g);
  EXPECT_EQ(episode.compilations(), 2);
}
