#include "fewgrasp/execution/standing.h"

#include <algorithm>
#include <cmath>

#include "fewgrasp/core/error.h"

namespace fewgrasp::execution {
namespace {

struct Extent {
  double lo = 1e9, hi = -1e9;
  void add(double v) { lo = std::min(lo, v); hi = std::max(hi, v); }
};

Extent extentAlong(const world::ObjectModel& m, const Eigen::Vector2d& dir) {
  Extent e;
  for (const auto& p : m.parts)
    for (const auto& v : p.outline) e.add(v.dot(dir));
  return e;
}

std::vector<Eigen::Vector2d> disc(double r, int n = 24) {
  std::vector<Eigen::Vector2d> o;
  for (int i = 0; i < n; ++i) o.emplace_back(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n));
  return o;
}

}  // namespace

Eigen::Vector2d headAxis(const world::ObjectModel& model) {
  for (const auto& p : model.points)
    if (p.second_point) {
      const Eigen::Vector2d a = *p.second_point - p.position;
      if (a.norm() > 1e-6) return a.normalized();
    }
  throw UsageError("object '" + model.id + "' (" + model.family +
                   ") has no designated point with a second point p2: it has no head to stand on or insert");
}

double standingRadius(const world::ObjectModel& model, const Eigen::Vector2d& axis) {
  const Extent across = extentAlong(model, Eigen::Vector2d(-axis.y(), axis.x()));
  return std::max((across.hi - across.lo) / 2, model.height() / 2);
}

std::shared_ptr<const world::ObjectModel> standingModel(const world::ObjectModel& model, const Eigen::Vector2d& up) {
  const Eigen::Vector2d u = up.normalized();
  const Eigen::Vector2d v(-u.y(), u.x());
  const Extent along = extentAlong(model, u);
  const double length = along.hi - along.lo;
  const double r = standingRadius(model, u);
  // The heaviest part gives the body's look; the part furthest up gives the top's.
  const world::Part* body = &model.parts.front();
  const world::Part* top = &model.parts.front();
  for (const auto& p : model.parts) {
    if (p.mass() > body->mass()) body = &p;
    if (p.centroid().dot(u) > top->centroid().dot(u)) top = &p;
  }
  Extent top_across;
  for (const auto& w : top->outline) top_across.add(w.dot(v));
  const double top_r = std::clamp((top_across.hi - top_across.lo) / 2, 0.004, r);

  world::ObjectModel s;
  s.id = model.id;
  s.family = model.family;
  world::Part b = *body;
  b.name = "standing_body";
  b.outline = disc(r);
  b.profile = {world::ProfileKind::Prism, 0.0, length};
  b.density_kg_m3 = model.mass() / (M_PI * r * r * length);
  b.fragile = false;
  for (const auto& p : model.parts) b.fragile = b.fragile || p.fragile;
  s.parts.push_back(b);
  world::Part t = *top;
  t.name = "standing_top";
  t.outline = disc(top_r);
  t.profile = {world::ProfileKind::Prism, length - 0.002, 0.003};
  t.density_kg_m3 = 1e-6;  // only its look matters; the body carries the mass
  s.parts.push_back(t);
  world::DesignatedPoint d;
  d.part = "standing_body";
  d.width_m = std::min(2 * r + 0.012, 0.082);
  d.any_angle = true;
  d.why = "it stands on its end: grasp around it";
  s.points.push_back(d);
  s.validate();
  return std::make_shared<const world::ObjectModel>(std::move(s));
}

}  // namespace fewgrasp::execution
