#include "fewgrasp/planning/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fewgrasp/core/error.h"

namespace fewgrasp::planning {

namespace {

/// Shortest segment duration (s): keeps a zero-length segment from dividing by zero.
constexpr double kMinDt = 1e-4;

/// Required time span at waypoint i so that the velocity change there is within limits.
double requiredSpan(const std::vector<ArmJoints>& dq, const std::vector<double>& dt, std::size_t i,
                    const ArmJoints& amax) {
  const std::size_t n = dq.size();
  const ArmJoints v_prev = i == 0 ? ArmJoints::Zero() : ArmJoints(dq[i - 1] / dt[i - 1]);
  const ArmJoints v_next = i == n ? ArmJoints::Zero() : ArmJoints(dq[i] / dt[i]);
  return ((v_next - v_prev).cwiseAbs().array() / amax.array()).maxCoeff();
}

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

LegTrajectory timeParameterize(const std::string& name, const std::vector<ArmJoints>& path,
                               const std::vector<double>& openings, const ArmJoints& vmax, const ArmJoints& amax) {
  if (path.empty()) throw UsageError("timeParameterize: empty path");
  if (openings.size() != 1 && openings.size() != path.size())
    throw UsageError("timeParameterize: need one opening or one per waypoint");
  if (!((vmax.array() > 0).all() && (amax.array() > 0).all()))
    throw UsageError("timeParameterize: limits must be > 0");
  const std::size_t n = path.size() - 1;  // segments
  std::vector<ArmJoints> dq(n);
  std::vector<double> dt(n);
  for (std::size_t k = 0; k < n; ++k) {
    dq[k] = path[k + 1] - path[k];
    dt[k] = std::max(kMinDt, (dq[k].cwiseAbs().array() / vmax.array()).maxCoeff());
  }
  if (n > 0) {
    // Stretch the two segments around a waypoint by sqrt(required / available): both
    // velocities fall by that factor and the span grows by it, so that waypoint is then
    // exactly within its limit. Repeat until no waypoint needs it.
    for (int iter = 0; iter < 2000; ++iter) {
      bool changed = false;
      for (std::size_t i = 0; i <= n; ++i) {
        const double need = requiredSpan(dq, dt, i, amax), have = span(dt, i);
        if (need <= have * (1 + 1e-9)) continue;
        const double f = std::sqrt(need / have) * (1 + 1e-9);
        if (i > 0) dt[i - 1] *= f;
        if (i < n) dt[i] *= f;
        changed = true;
      }
      if (!changed) break;
    }
    // Whatever remains is removed by a uniform slow-down (accelerations fall with its square).
    double worst = 1;
    for (std::size_t i = 0; i <= n; ++i) worst = std::max(worst, requiredSpan(dq, dt, i, amax) / span(dt, i));
    if (worst > 1)
      for (double& t : dt) t *= std::sqrt(worst) * (1 + 1e-9);
  }
  LegTrajectory leg;
  leg.name = name;
  double t = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    TrajectoryPoint p;
    p.time = t;
    p.q = path[i];
    const ArmJoints v_prev = i == 0 ? ArmJoints::Zero() : ArmJoints(dq[i - 1] / dt[i - 1]);
    const ArmJoints v_next = i == n ? ArmJoints::Zero() : ArmJoints(dq[i] / dt[i]);
    p.qd = (i == 0 || i == n) ? ArmJoints::Zero() : ArmJoints(0.5 * (v_prev + v_next));
    p.opening = openings.size() == 1 ? openings[0] : openings[i];
    leg.points.push_back(p);
    if (i < n) t += dt[i];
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
