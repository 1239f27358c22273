// Timing joint paths within velocity and acceleration limits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/planning/ompl_planners.h"
#include "fewgrasp/planning/time_parameterization.h"

using namespace fewgrasp;
using namespace fewgrasp::planning;

namespace {
const ArmJoints kV = ArmJoints::Constant(3.14159);
const ArmJoints kA = ArmJoints::Constant(3.14159);
}  // namespace

TEST(TimeParameterization, RandomDensePathsKeepLimitsAndStartAndEndAtRest) {
  Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<ArmJoints> path;
    ArmJoints q = ArmJoints::Zero();
    path.push_back(q);
    const int n = int(rng.integer(1, 6));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < 6; ++j) q[j] += rng.uniform(-2, 2);
      path.push_back(q);
    }
    const LegTrajectory leg = timeParameterize("t", densify(path, 0.05), {0.04}, kV, kA);
    EXPECT_EQ(checkDynamics(leg, kV, kA), "") << "trial " << trial;
    EXPECT_TRUE(leg.points.front().qd.isZero());
    EXPECT_TRUE(leg.points.back().qd.isZero());
    EXPECT_LT((leg.points.back().q - path.back()).norm(), 1e-12);
    for (std::size_t k = 1; k < leg.points.size(); ++k) EXPECT_GT(leg.points[k].time, leg.points[k - 1].time);
  }
}

TEST(TimeParameterization, LongMoveIsNearTheTrapezoidalMinimumTime) {
  // 2 rad on one joint at vmax = amax = pi: no profile within the limits is faster than the
  // trapezoid, 2/pi + 1 = 1.64 s.
  std::vector<ArmJoints> path{ArmJoints::Zero(), ArmJoints::Zero()};
  path[1][0] = 2.0;
  const LegTrajectory leg = timeParameterize("t", densify(path, 0.01), {0.0}, kV, kA);
  EXPECT_EQ(checkDynamics(leg, kV, kA), "");
  EXPECT_GT(leg.duration(), 2.0 / M_PI + 1.0 - 0.05);
  // Half the limit is budgeted for speeding up along the path: a triangle at pi/2 takes 2.26 s.
  EXPECT_LT(leg.duration(), 2.5);
}

TEST(TimeParameterization, CheckDynamicsFlagsTooFastMotion) {
  LegTrajectory leg;
  leg.name = "fast";
  ArmJoints q = ArmJoints::Zero();
  leg.points.push_back({0.0, q, ArmJoints::Zero(), 0});
  q[2] = 1.0;
  leg.points.push_back({0.1, q, ArmJoints::Zero(), 0});  // 10 rad/s
  EXPECT_THAT(checkDynamics(leg, kV, kA), ::testing::HasSubstr("joint 3 speed 10"));
}

TEST(OmplPlanners, EveryNamedPlannerAllocatesAndUnknownNamesAreListed) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(6);
  space->setBounds(-1, 1);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  for (const auto& name : geometricPlannerNames()) {
    const auto p = allocateGeometricPlanner(name, si);
    ASSERT_TRUE(p) << name;
  }
  EXPECT_EQ(allocateGeometricPlanner("RRTConnect", si)->getName(), "RRTConnect");
  try {
    allocateGeometricPlanner("RRTConect", si);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("OMPL planner 'RRTConect' is unknown"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("RRTConnect"));
  }
}
