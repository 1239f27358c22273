#include "fewgrasp/robot/ur5_kinematics.h"

#include <algorithm>
#include <cmath>

namespace fewgrasp::robot {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Arguments of acos/asin that exceed 1 by less than this are rounding, not unreachability.
constexpr double kRoundOff = 1e-10;

double wrapPi(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

bool clampUnit(double& x) {
  if (x > 1.0 + kRoundOff || x < -1.0 - kRoundOff) return false;
  x = std::clamp(x, -1.0, 1.0);
  return true;
}

/// T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), written out.
Eigen::Matrix4d dhMatrix(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,
       st, ct * ca, -ct * sa, a * st,
       0, sa, ca, d,
       0, 0, 0, 1;
  return m;
}

}  // namespace

DhParameters DhParameters::ur5() {
  DhParameters p;
  p.d = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  p.a = {0, -0.42500, -0.39225, 0, 0, 0};
  p.alpha = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  return p;
}

Ur5Kinematics::Ur5Kinematics(const DhParameters& dh, const JointVector& lower, const JointVector& upper)
    : dh_(dh), lower_(lower), upper_(upper) {}

Eigen::Isometry3d Ur5Kinematics::forward(const JointVector& q) const {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) t = t * dhMatrix(q[i], dh_.d[i], dh_.a[i], dh_.alpha[i]);
  Eigen::Isometry3d out;
  out.matrix() = t;
  return out;
}

// Derivation (the structure of Hawkins' "Analytic IK for the UR-5/UR-10"): with z1 = the
// common direction of the three parallel axes 2-4, the wrist centre p05 = p06 - d6 z6 lies d4
// off the arm plane (fixes q1, two ways); z6 . z1 = cos q5 (two ways); the third row of
// R16 = Rz(q234) Ry(-q5) Rz(q6) gives q6; what remains is a planar 2R arm for q2, q3 (elbow
// up/down) and q4 = q234 - q2 - q3.
IkSolutions Ur5Kinematics::solveAll(const Eigen::Isometry3d& flange, double q6_when_singular) const {
  IkSolutions out;
  const double d1 = dh_.d[0], d4 = dh_.d[3], d5 = dh_.d[4], d6 = dh_.d[5];
  const double a2 = dh_.a[1], a3 = dh_.a[2];
  const Eigen::Matrix3d r = flange.linear();
  const Eigen::Vector3d p = flange.translation();
  const Eigen::Vector3d p05 = p - d6 * r.col(2);

  const double rho = std::hypot(p05.x(), p05.y());
  if (rho < 1e-12) return out;  // wrist centre on the base axis: q1 is arbitrary (not handled)
  double s = d4 / rho;
  if (!clampUnit(s)) return out;
  const double psi = std::atan2(p05.y(), p05.x());
  const double asin_s = std::asin(s);
  const double q1s[2] = {wrapPi(psi + asin_s), wrapPi(psi + kPi - asin_s)};

  for (double q1 : q1s) {
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    double c5 = (p.x() * s1 - p.y() * c1 - d4) / d6;
    if (!clampUnit(c5)) continue;
    const double q5a = std::acos(c5);
    for (double q5 : {q5a, -q5a}) {
      const double s5 = std::sin(q5);
      double q6;
      if (std::abs(s5) < 1e-10) {
        q6 = q6_when_singular;
      } else {
        q6 = std::atan2((-s1 * r(0, 1) + c1 * r(1, 1)) / s5, (s1 * r(0, 0) - c1 * r(1, 0)) / s5);
      }
      // T14 = T01^-1 T06 T56^-1 T45^-1.
      const Eigen::Matrix4d t01 = dhMatrix(q1, d1, dh_.a[0], dh_.alpha[0]);
      const Eigen::Matrix4d t45 = dhMatrix(q5, d5, dh_.a[4], dh_.alpha[4]);
      const Eigen::Matrix4d t56 = dhMatrix(q6, d6, dh_.a[5], dh_.alpha[5]);
      auto inv = [](const Eigen::Matrix4d& m) {
        Eigen::Matrix4d i = Eigen::Matrix4d::Identity();
        i.topLeftCorner<3, 3>() = m.topLeftCorner<3, 3>().transpose();
        i.topRightCorner<3, 1>() = -m.topLeftCorner<3, 3>().transpose() * m.topRightCorner<3, 1>();
        return i;
      };
      const Eigen::Matrix4d t14 = inv(t01) * flange.matrix() * inv(t56) * inv(t45);
      // Frame 4's origin in frame 1 is (a2 c2 + a3 c23, a2 s2 + a3 s23, d4): a planar 2R arm.
      const double px = t14(0, 3);
      const double py = t14(1, 3);
      double c3 = (px * px + py * py - a2 * a2 - a3 * a3) / (2 * a2 * a3);
      if (!clampUnit(c3)) continue;
      const double q3a = std::acos(c3);
      const double q234 = std::atan2(t14(1, 0), t14(0, 0));
      for (double q3 : {q3a, -q3a}) {
        const double q2 = std::atan2(py, px) - std::atan2(a3 * std::sin(q3), a2 + a3 * std::cos(q3));
        const double q4 = q234 - q2 - q3;
        JointVector q;
        q << q1, wrapPi(q2), q3, wrapPi(q4), q5, wrapPi(q6);
        out.q[out.count++] = q;
      }
    }
  }
  return out;
}

bool Ur5Kinematics::wrapNear(JointVector& q, const JointVector& reference) const {
  for (int j = 0; j < 6; ++j) {
    // The representative q + 2 pi k nearest the reference, then the nearest one in limits.
    double best = 0;
    bool found = false;
    const double k0 = std::round((reference[j] - q[j]) / (2 * kPi));
    for (double k = k0 - 1; k <= k0 + 1; ++k) {
      const double v = q[j] + 2 * kPi * k;
      if (v < lower_[j] || v > upper_[j]) continue;
      if (!found || std::abs(v - reference[j]) < std::abs(best - reference[j])) best = v;
      found = true;
    }
    if (!found) return false;
    q[j] = best;
  }
  return true;
}

std::vector<JointVector> Ur5Kinematics::solve(const Eigen::Isometry3d& flange, const JointVector& reference) const {
  const IkSolutions all = solveAll(flange, reference[5]);
  std::vector<JointVector> out;
  out.reserve(all.count);
  for (int i = 0; i < all.count; ++i) {
    JointVector q = all.q[i];
    if (wrapNear(q, reference)) out.push_back(q);
  }
  std::sort(out.begin(), out.end(), [&](const JointVector& a, const JointVector& b) {
    return (a - reference).squaredNorm() < (b - reference).squaredNorm();
  });
  return out;
}

std::optional<JointVector> Ur5Kinematics::nearest(const Eigen::Isometry3d& flange, const JointVector& reference) const {
  const IkSolutions all = solveAll(flange, reference[5]);
  std::optional<JointVector> best;
  double best_d = 0;
  for (int i = 0; i < all.count; ++i) {
    JointVector q = all.q[i];
    if (!wrapNear(q, reference)) continue;
    const double d = (q - reference).squaredNorm();
    if (!best || d < best_d) {
      best = q;
      best_d = d;
    }
  }
  return best;
}

}  // namespace fewgrasp::robot
