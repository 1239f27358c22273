#include "fewgrasp/planning/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "fewgrasp/core/error.h"

namespace fewgrasp::planning {

namespace {

/// Shortest segment duration (s): keeps a zero-length segment from dividing by zero.
constexpr double kMinDt = 1e-4;

double span(const std::vector<double>& dt, std::size_t i) {
  return 0.5 * ((i > 0 ? dt[i - 1] : 0.0) + (i < dt.size() ? dt[i] : 0.0));
}

}  // namespace

std::vector<ArmJoints> densify(const std::vector<ArmJoints>& path, double max_step) {
  if (!(max_step > 0)) throw UsageError("densify: max_step must be > 0");
  std::vector<ArmJoints> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const ArmJoints d = path[k] - path[k - 1];
    const int n = std::max(1, int(std::ceil(d.cwiseAbs().maxCoeff() / max_step - 1e-12)));
    for (int s = 1; s <= n; ++s) out.push_back(path[k - 1] + d * (double(s) / n));
  }
  return out;
}

LegTrajectory timeParameterize(const std::string& name, const std::vector<ArmJoints>& input,
                               const std::vector<double>& input_openings, const ArmJoints& vmax,
                               const ArmJoints& amax) {
  if (input.empty()) throw UsageError("timeParameterize: empty path");
  if (input_openings.size() != 1 && input_openings.size() != input.size())
    throw UsageError("timeParameterize: need one opening or one per waypoint");
  if (!((vmax.array() > 0).all() && (amax.array() > 0).all()))
    throw UsageError("timeParameterize: limits must be > 0");
  // One segment that starts and ends at rest has no room to speed up: split it.
  std::vector<ArmJoints> path = input;
  std::vector<double> openings = input_openings;
  if (path.size() == 2) {
    path.insert(path.begin() + 1, 0.5 * (path[0] + path[1]));
    if (openings.size() == 2) openings.insert(openings.begin() + 1, 0.5 * (openings[0] + openings[1]));
  }
  const std::size_t n = path.size() - 1;  // segments
  LegTrajectory leg;
  leg.name = name;
  if (n == 0) {
    leg.points.push_back({0.0, path[0], ArmJoints::Zero(), openings[0]});
    return leg;
  }
  // Path parameter s runs 0..n, one unit per segment; u_i = ds/dt at waypoint i, and s
  // accelerates uniformly within a segment. Half the acceleration limit goes to speeding
  // up along the path, half to the direction change at waypoints (|dq_i - dq_{i-1}| u^2).
  std::vector<ArmJoints> dq(n);
  for (std::size_t k = 0; k < n; ++k) dq[k] = path[k + 1] - path[k];
  auto speedCap = [&](const ArmJoints& d, const ArmJoints& limit) {
    double cap = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 6; ++j)
      if (std::abs(d[j]) > 1e-15) cap = std::min(cap, limit[j] / std::abs(d[j]));
    return cap;
  };
  std::vector<double> u(n + 1, 0.0), alpha(n);
  for (std::size_t k = 0; k < n; ++k) alpha[k] = speedCap(dq[k], 0.5 * amax);
  for (std::size_t i = 1; i < n; ++i) {
    u[i] = std::min(speedCap(dq[i - 1], vmax), speedCap(dq[i], vmax));
    u[i] = std::min(u[i], std::sqrt(speedCap(dq[i] - dq[i - 1], 0.5 * amax)));
  }
  for (std::size_t i = 0; i < n; ++i) u[i + 1] = std::min(u[i + 1], std::sqrt(u[i] * u[i] + 2 * alpha[i]));
  for (std::size_t i = n; i-- > 0;) u[i] = std::min(u[i], std::sqrt(u[i + 1] * u[i + 1] + 2 * alpha[i]));
  std::vector<double> dt(n);
  for (std::size_t k = 0; k < n; ++k) dt[k] = std::max(kMinDt, 2.0 / (u[k] + u[k + 1]));
  double t = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    TrajectoryPoint p;
    p.time = t;
    p.q = path[i];
    p.qd = (i == 0 || i == n) ? ArmJoints::Zero() : ArmJoints(0.5 * (dq[i - 1] + dq[i]) * u[i]);
    p.opening = openings.size() == 1 ? openings[0] : openings[i];
    leg.points.push_back(p);
    if (i < n) t += dt[i];
  }
  // The finite-difference model of checkDynamics differs slightly from the continuous one
  // above; a uniform slow-down by f divides speeds by f and accelerations by f^2.
  double worst = 1;
  for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, 1.0 / (dt[k] * speedCap(dq[k], vmax)));
  for (std::size_t i = 0; i <= n; ++i) {
    const ArmJoints v_prev = i == 0 ? ArmJoints::Zero() : ArmJoints(dq[i - 1] / dt[i - 1]);
    const ArmJoints v_next = i == n ? ArmJoints::Zero() : ArmJoints(dq[i] / dt[i]);
    const ArmJoints a = (v_next - v_prev) / span(dt, i);
    worst = std::max(worst, std::sqrt((a.cwiseAbs().array() / amax.array()).maxCoeff()));
  }
  if (worst > 1) {
    const double f = worst * (1 + 1e-9);
    for (auto& p : leg.points) {
      p.time *= f;
      p.qd /= f;
    }
  }
  return leg;
}

std::string checkDynamics(const LegTrajectory& leg, const ArmJoints& vmax, const ArmJoints& amax, double tol) {
  const auto& p = leg.points;
  const std::size_t n = p.size() < 2 ? 0 : p.size() - 1;
  std::vector<ArmJoints> v(n);
  std::vector<double> dt(n);
  for (std::size_t k = 0; k < n; ++k) {
    dt[k] = p[k + 1].time - p[k].time;
    if (!(dt[k] > 0)) {
      std::ostringstream s;
      s << leg.name << ": segment " << k << " has duration " << dt[k] << " s; expected > 0";
      return s.str();
    }
    v[k] = (p[k + 1].q - p[k].q) / dt[k];
    for (int j = 0; j < 6; ++j)
      if (std::abs(v[k][j]) > vmax[j] * (1 + tol)) {
        std::ostringstream s;
        s << leg.name << ": segment " << k << " joint " << j + 1 << " speed " << std::abs(v[k][j])
          << " rad/s exceeds the limit " << vmax[j];
        return s.str();
      }
  }
  for (std::size_t i = 0; i <= n && n > 0; ++i) {
    const ArmJoints a = ((i == n ? ArmJoints::Zero() : v[i]) - (i == 0 ? ArmJoints::Zero() : v[i - 1])) / span(dt, i);
    for (int j = 0; j < 6; ++j)
      if (std::abs(a[j]) > amax[j] * (1 + tol)) {
        std::ostringstream s;
        s << leg.name << ": waypoint " << i << " joint " << j + 1 << " acceleration " << std::abs(a[j])
          << " rad/s^2 exceeds the limit " << amax[j];
        return s.str();
      }
  }
  return {};
}

}  // namespace fewgrasp::planning
