#pragma once
/// @file UR5 Denavit-Hartenberg forward kinematics and analytic inverse kinematics.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "fewgrasp/robot/joints.h"

namespace fewgrasp::robot {

/// Standard DH parameters T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) of a UR-type arm.
struct DhParameters {
  std::array<double, 6> d{}, a{}, alpha{};
  /// UR5 (CB3) values of REFERENCE section 6.
  static DhParameters ur5();
};

/// All analytic solutions of one pose; angles in (-pi, pi], not yet checked against limits.
struct IkSolutions {
  std::array<JointVector, 8> q;
  int count = 0;
};

/// Closed-form kinematics of a UR arm (Hawkins' derivation): FK of the flange (DH frame 6) and
/// up to 8 IK solutions. Stateless after construction, so one instance serves every thread.
class Ur5Kinematics {
 public:
  Ur5Kinematics(const DhParameters& dh, const JointVector& lower, const JointVector& upper);

  /// Base -> flange pose.
  Eigen::Isometry3d forward(const JointVector& q) const;
  /// Every analytic solution for flange pose `flange`. When sin(q5) is ~0 the wrist is
  /// singular (q4 and q6 act about one axis): q6 is then set to `q6_when_singular`.
  IkSolutions solveAll(const Eigen::Isometry3d& flange, double q6_when_singular = 0.0) const;
  /// Solutions within the joint limits, each angle shifted by a multiple of 2 pi to the
  /// representative nearest `reference`, sorted by distance to `reference` (nearest first).
  std::vector<JointVector> solve(const Eigen::Isometry3d& flange, const JointVector& reference) const;
  /// The solution nearest `reference`, or nothing if the pose is unreachable within limits.
  std::optional<JointVector> nearest(const Eigen::Isometry3d& flange, const JointVector& reference) const;
  /// Brings every angle of q within limits to its representative nearest `reference`;
  /// false if some angle has no representative within limits.
  bool wrapNear(JointVector& q, const JointVector& reference) const;

  const DhParameters& dh() const { return dh_; }

 private:
  DhParameters dh_;
  JointVector lower_, upper_;
};

}  // namespace fewgrasp::robot
