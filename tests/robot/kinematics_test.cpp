// UR5 analytic IK against DH forward kinematics, and the URDF tree against DH.
#include <cmath>

#include <gtest/gtest.h>

#include "fewgrasp/core/random.h"
#include "fewgrasp/robot/robot_config.h"
#include "fewgrasp/robot/ur5_kinematics.h"

using namespace fewgrasp;
using namespace fewgrasp::robot;

namespace {

constexpr double kPi = 3.14159265358979323846;

JointVector randomJoints(Rng& rng, const JointVector& lo, const JointVector& hi) {
  JointVector q;
  for (int j = 0; j < 6; ++j) q[j] = rng.uniform(lo[j], hi[j]);
  return q;
}

double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

double angleDistance(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * kPi));
}

const RobotModel& ur5() {
  static const RobotModel m = RobotModel::fromUrdfFile(std::string(FEWGRASP_SOURCE_DIR) + "/robots/ur5/ur5.urdf",
                                                         ChainNames{"base", "tool0", "tcp"});
  return m;
}

}  // namespace

// For thousands of random configurations q: every IK solution of FK(q) reproduces the pose
// within 1e-9, and q itself (up to 2 pi) is among the solutions. Poses within 1e-3 of a
// singularity (sin q5 = 0, elbow straight, wrist centre on the base axis) are skipped: there
// the solutions form a continuum and q need not be the representative returned.
TEST(Ur5Kinematics, InverseOfForwardReproducesPoseAndContainsTheConfiguration) {
  const RobotModel& m = ur5();
  const Ur5Kinematics k(DhParameters::ur5(), m.lowerLimits(), m.upperLimits());
  Rng rng(42);
  int tested = 0;
  for (int i = 0; i < 5000; ++i) {
    const JointVector q = randomJoints(rng, m.lowerLimits(), m.upperLimits());
    if (std::abs(std::sin(q[4])) < 1e-3 || std::abs(std::sin(q[2])) < 1e-3) continue;
    const Eigen::Isometry3d t = k.forward(q);
    const Eigen::Vector3d wrist = t.translation() - 0.0823 * t.linear().col(2);
    if (std::hypot(wrist.x(), wrist.y()) < 0.11) continue;
    const IkSolutions sol = k.solveAll(t);
    ASSERT_GT(sol.count, 0) << "q = " << q.transpose();
    bool found = false;
    for (int s = 0; s < sol.count; ++s) {
      EXPECT_LT(poseError(k.forward(sol.q[s]), t), 1e-9) << "solution " << s << " of q = " << q.transpose();
      bool same = true;
      for (int j = 0; j < 6; ++j) same = same && angleDistance(sol.q[s][j], q[j]) < 1e-7;
      found = found || same;
    }
    EXPECT_TRUE(found) << "q = " << q.transpose() << " not among " << sol.count << " solutions";
    ++tested;
  }
  EXPECT_GT(tested, 4500);
}

TEST(Ur5Kinematics, GenericPoseHasEightSolutions) {
  const RobotModel& m = ur5();
  const Ur5Kinematics k(DhParameters::ur5(), m.lowerLimits(), m.upperLimits());
  JointVector q;
  q << 0.3, -1.2, 1.1, -0.7, 1.2, 0.4;
  EXPECT_EQ(k.solveAll(k.forward(q)).count, 8);
}

TEST(Ur5Kinematics, NearestSolutionIsTheSeedConfigurationWithinLimits) {
  const RobotModel& m = ur5();
  const Ur5Kinematics k(DhParameters::ur5(), m.lowerLimits(), m.upperLimits());
  // Angles beyond pi: the nearest representative within +-2 pi must be picked.
  JointVector q;
  q << 3.9, -1.0, 1.5, -4.0, -1.3, 5.0;
  const auto best = k.nearest(k.forward(q), q);
  ASSERT_TRUE(best.has_value());
  EXPECT_LT((*best - q).cwiseAbs().maxCoeff(), 1e-8);
  const auto all = k.solve(k.forward(q), q);
  ASSERT_FALSE(all.empty());
  for (std::size_t i = 1; i < all.size(); ++i)
    EXPECT_LE((all[i - 1] - q).norm(), (all[i] - q).norm()) << "solutions must be sorted by distance";
  for (const auto& s : all) EXPECT_TRUE(m.withinLimits(s));
}

TEST(Ur5Kinematics, UnreachablePoseHasNoSolution) {
  const RobotModel& m = ur5();
  const Ur5Kinematics k(DhParameters::ur5(), m.lowerLimits(), m.upperLimits());
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0, 0.3);
  EXPECT_EQ(k.solveAll(far).count, 0);
  EXPECT_FALSE(k.nearest(far, JointVector::Zero()).has_value());
}

TEST(Ur5Kinematics, SingularWristUsesTheRequestedWrist3Angle) {
  const RobotModel& m = ur5();
  const Ur5Kinematics k(DhParameters::ur5(), m.lowerLimits(), m.upperLimits());
  JointVector q;
  q << 0.5, -1.0, 1.2, -0.4, 0.0, 0.7;  // sin q5 = 0
  const Eigen::Isometry3d t = k.forward(q);
  const IkSolutions sol = k.solveAll(t, 0.7);
  ASSERT_GT(sol.count, 0);
  for (int s = 0; s < sol.count; ++s) {
    EXPECT_LT(poseError(k.forward(sol.q[s]), t), 1e-9);
    if (std::abs(std::sin(sol.q[s][4])) < 1e-9) {
      EXPECT_NEAR(sol.q[s][5], 0.7, 1e-12);
    }
  }
}

// The URDF's tree (joint origins from DH, rotations about local z) gives the same flange
// pose as the DH product, for random configurations.
TEST(RobotModel, UrdfTreeForwardKinematicsEqualsDh) {
  const RobotModel& m = ur5();
  const Ur5Kinematics k(DhParameters::ur5(), m.lowerLimits(), m.upperLimits());
  RobotData data(m);
  Rng rng(7);
  for (int i = 0; i < 2000; ++i) {
    const JointVector q = randomJoints(rng, m.lowerLimits(), m.upperLimits());
    forwardKinematics(m, data, q, 0.05);
    EXPECT_LT(poseError(data.link_poses[m.tipIndex()], k.forward(q)), 1e-12) << q.transpose();
  }
}

TEST(RobotModel, TcpIsFifteenCentimetresAlongTheFlangeAxis) {
  const RobotModel& m = ur5();
  const Ur5Kinematics k(DhParameters::ur5(), m.lowerLimits(), m.upperLimits());
  JointVector q;
  q << 0.1, -1.3, 1.4, -1.7, -1.5, 0.2;
  const Eigen::Isometry3d flange = k.forward(q);
  const Eigen::Isometry3d tcp = tcpPose(m, q);
  EXPECT_LT((tcp.translation() - (flange.translation() + 0.15 * flange.linear().col(2))).norm(), 1e-12);
}
