#include "fewgrasp/execution/object_geometry.h"

#include <algorithm>
#include <limits>

namespace fewgrasp::execution {

std::optional<int> partAt(const world::PlacedObject& o, const Eigen::Vector2d& xy, double z) {
  const Eigen::Vector2d q = o.pose.toObject(xy);
  for (std::size_t i = 0; i < o.model->parts.size(); ++i) {
    const auto& p = o.model->parts[i];
    const auto top = p.topAt(q);
    if (!top) continue;
    const double bottom = o.pose.base_z + p.profile.bottom_m;
    if (z >= bottom - 1e-9 && z <= o.pose.base_z + *top + 1e-9) return int(i);
  }
  return std::nullopt;
}

double materialRun(const world::PlacedObject& o, const Eigen::Vector2d& c, const Eigen::Vector2d& d, double z,
                   double s, double limit) {
  constexpr double kStep = 0.0005;  // the outcome model's grasp-line resolution
  double lo = s, hi = s;
  while (hi - s < limit && partAt(o, c + (hi + kStep) * d, z)) hi += kStep;
  while (s - lo < limit && partAt(o, c + (lo - kStep) * d, z)) lo -= kStep;
  return hi - lo + kStep;
}

std::optional<double> topOf(const world::PlacedObject& o, const Eigen::Vector2d& xy) {
  const Eigen::Vector2d q = o.pose.toObject(xy);
  std::optional<double> best;
  for (const auto& p : o.model->parts)
    if (auto t = p.topAt(q)) best = std::max(best.value_or(-std::numeric_limits<double>::infinity()), o.pose.base_z + *t);
  return best;
}

std::vector<Eigen::Vector2d> footprintSamples(const world::PlacedObject& o, double step_m) {
  std::vector<Eigen::Vector2d> out;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : o.model->parts)
    for (const auto& v : p.outline) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  for (double x = lo.x(); x <= hi.x() + 1e-12; x += step_m)
    for (double y = lo.y(); y <= hi.y() + 1e-12; y += step_m)
      for (const auto& p : o.model->parts)
        if (p.topAt({x, y})) { out.push_back(o.pose.toRobot({x, y}).head<2>()); break; }
  // Vertices pulled 0.5 mm towards their part's centroid, so thin parts are never skipped.
  for (const auto& p : o.model->parts) {
    const Eigen::Vector2d c = p.centroid();
    for (const auto& v : p.outline) {
      const Eigen::Vector2d d = c - v;
      const double n = d.norm();
      const Eigen::Vector2d in = n > 1e-6 ? Eigen::Vector2d(v + d / n * std::min(0.0005, n / 2)) : v;
      if (p.topAt(in)) out.push_back(o.pose.toRobot(in).head<2>());
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> rectangleSamples(const Eigen::Vector2d& centre, const Eigen::Vector2d& along,
                                              double length, double width, int nu, int nv) {
  const Eigen::Vector2d across(-along.y(), along.x());
  std::vector<Eigen::Vector2d> out;
  out.reserve(std::size_t(nu * nv));
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double s = nu > 1 ? (double(i) / (nu - 1) - 0.5) * length : 0.0;
      const double t = nv > 1 ? (double(j) / (nv - 1) - 0.5) * width : 0.0;
      out.push_back(centre + s * along + t * across);
    }
  return out;
}

}  // namespace fewgrasp::execution
