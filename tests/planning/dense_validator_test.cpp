// The independent validator rejects what it should: collisions between waypoints, limits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/planning/dense_validator.h"
#include "fewgrasp/planning/pick_place_planner.h"
#include "fewgrasp/planning/time_parameterization.h"

using namespace fewgrasp;
using namespace fewgrasp::planning;

namespace {

std::shared_ptr<const robot::RobotConfig> cell() {
  static const auto c = std::make_shared<const robot::RobotConfig>(
      robot::RobotConfig::load(robot::RobotConfig::defaultUr5File()));
  return c;
}

}  // namespace

TEST(DenseValidator, FindsAThinWallBetweenTwoFreeWaypoints) {
  const PickPlacePlanner planner(cell(), PlannerSettings{});
  const auto& k = planner.kinematics();
  const ArmJoints a = *k.nearest(planner.flangeFor(PickPlacePlanner::topDownTcp({0.40, 0.10, 0.10}, 0)), cell()->home);
  const ArmJoints b = *k.nearest(planner.flangeFor(PickPlacePlanner::topDownTcp({0.40, -0.10, 0.10}, 0)), a);
  // A 5 mm wall between the two poses, lower than either TCP position's reach downwards.
  const auto wall = collision::makeBox("wall", {0.40, 0.0, 0.06}, {0.3, 0.005, 0.12});
  const collision::CollisionWorld world = planner.fixedWorld().withScene({wall});
  const DenseValidator v(world);
  std::string why;
  ASSERT_TRUE(v.stateValid(a, 0.05, world, &why)) << why;
  ASSERT_TRUE(v.stateValid(b, 0.05, world, &why)) << why;
  // Two waypoints only: a sparse check of the ends would pass.
  const LegTrajectory leg = timeParameterize("sweep", {a, b}, {0.05}, ArmJoints::Constant(M_PI), ArmJoints::Constant(M_PI));
  const ValidationResult r = v.validateLeg(leg, world);
  EXPECT_FALSE(r.valid);
  EXPECT_THAT(r.reason, ::testing::HasSubstr("wall"));
  // Without the wall the same leg is fine, and was checked densely.
  const ValidationResult free = v.validateLeg(leg, planner.fixedWorld());
  EXPECT_TRUE(free.valid) << free.reason;
  EXPECT_GT(free.states_checked, 20u);
}

TEST(DenseValidator, RejectsTooFastTrajectories) {
  const PickPlacePlanner planner(cell(), PlannerSettings{});
  LegTrajectory leg;
  leg.name = "fast";
  ArmJoints q = cell()->home;
  leg.points.push_back({0.0, q, ArmJoints::Zero(), 0.05});
  q[0] += 0.5;
  leg.points.push_back({0.05, q, ArmJoints::Zero(), 0.05});
  const DenseValidator v(planner.fixedWorld());
  const ValidationResult r = v.validateLeg(leg, planner.fixedWorld());
  EXPECT_FALSE(r.valid);
  EXPECT_THAT(r.reason, ::testing::HasSubstr("exceeds the limit"));
}

// The TCP bound holds on its own: with a joint step too coarse to matter, a 20 cm sweep is still
// checked at least every 5 mm of TCP motion (the TCP positions compared are real vectors, not
// views of a destroyed pose).
TEST(DenseValidator, ChecksAStateAtLeastEveryTcpStepWhenJointStepsAreCoarse) {
  const PickPlacePlanner planner(cell(), PlannerSettings{});
  const auto& k = planner.kinematics();
  const ArmJoints a = *k.nearest(planner.flangeFor(PickPlacePlanner::topDownTcp({0.40, 0.10, 0.10}, 0)), cell()->home);
  const ArmJoints b = *k.nearest(planner.flangeFor(PickPlacePlanner::topDownTcp({0.40, -0.10, 0.10}, 0)), a);
  DenseValidatorOptions o;
  o.joint_step = 10.0;  // one state per segment as far as the joints go
  o.tcp_step = 0.005;
  const DenseValidator v(planner.fixedWorld(), o);
  const LegTrajectory leg = timeParameterize("sweep", {a, b}, {0.05}, ArmJoints::Constant(M_PI), ArmJoints::Constant(M_PI));
  const ValidationResult r = v.validateLeg(leg, planner.fixedWorld());
  ASSERT_TRUE(r.valid) << r.reason;
  double tcp_length = 0;
  for (std::size_t i = 1; i < leg.points.size(); ++i)
    tcp_length += (robot::tcpPose(*cell()->model, leg.points[i].q).translation() -
                   robot::tcpPose(*cell()->model, leg.points[i - 1].q).translation()).norm();
  EXPECT_GT(tcp_length, 0.19);
  EXPECT_GE(double(r.states_checked), tcp_length / o.tcp_step);
}
