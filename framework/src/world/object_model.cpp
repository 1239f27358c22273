#include "fewgrasp/world/object_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "fewgrasp/core/error.h"

namespace fewgrasp::world {

std::string toString(Texture t) {
  switch (t) {
    case Texture::Solid: return "solid";
    case Texture::TwoTone: return "two_tone";
    case Texture::Stripes: return "stripes";
    case Texture::Dots: return "dots";
    case Texture::Noise: return "noise";
  }
  return "?";
}

namespace {

bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

// Distance from o along unit direction d to the first crossing of the outline.
double boundaryDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& o,
                        const Eigen::Vector2d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d e = poly[i] - poly[j];
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-15) continue;
    const Eigen::Vector2d w = poly[j] - o;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den;
    const double s = (w.x() * d.y() - w.y() * d.x()) / den;
    if (t > 1e-12 && s >= 0 && s <= 1) best = std::min(best, t);
  }
  return best;
}

// Height fraction in [0, 1] at which a cross-section scale of `lambda` is reached.
double fractionForScale(double lambda) {
  if (lambda >= 1.0) return 0.0;
  return std::sqrt(std::max(0.0, 1.0 - lambda * lambda));
}

}  // namespace

double Part::area() const {
  double a = 0;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++)
    a += outline[j].x() * outline[i].y() - outline[i].x() * outline[j].y();
  return 0.5 * std::abs(a);
}

Eigen::Vector2d Part::centroid() const {
  double a = 0;
  Eigen::Vector2d c(0, 0);
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const double cr = outline[j].x() * outline[i].y() - outline[i].x() * outline[j].y();
    a += cr;
    c += (outline[j] + outline[i]) * cr;
  }
  if (std::abs(a) < 1e-18) return outline.empty() ? Eigen::Vector2d(0, 0) : outline[0];
  return c / (3.0 * a);
}

double Part::volume() const {
  const double k = profile.kind == ProfileKind::Prism ? 1.0
                   : profile.kind == ProfileKind::Dome ? 2.0 / 3.0
                                                       : M_PI / 4.0;
  return area() * profile.height_m * k;
}

std::optional<double> Part::topAt(const Eigen::Vector2d& p) const {
  if (outline.size() < 3 || !insidePolygon(outline, p)) return std::nullopt;
  const double h = profile.height_m;
  if (profile.kind == ProfileKind::Prism) return profile.bottom_m + h;
  const Eigen::Vector2d c = centroid();
  double lambda = 0;
  if (profile.kind == ProfileKind::Dome) {
    const Eigen::Vector2d r = p - c;
    const double n = r.norm();
    if (n > 1e-12) lambda = n / boundaryDistance(outline, c, r / n);
  } else {
    const Eigen::Vector2d o(p.x(), c.y());
    const double dy = p.y() - c.y();
    if (std::abs(dy) > 1e-12 && insidePolygon(outline, o))
      lambda = std::abs(dy) / boundaryDistance(outline, o, Eigen::Vector2d(0, dy > 0 ? 1 : -1));
  }
  return profile.bottom_m + h * fractionForScale(std::min(1.0, lambda));
}

std::vector<Eigen::Vector2d> Part::crossSection(double f) const {
  if (profile.kind == ProfileKind::Prism) return outline;
  const double s = std::sqrt(std::max(0.0, 1.0 - f * f));
  const Eigen::Vector2d c = centroid();
  std::vector<Eigen::Vector2d> out;
  out.reserve(outline.size());
  for (const auto& v : outline) {
    if (profile.kind == ProfileKind::Dome) out.push_back(c + s * (v - c));
    else out.emplace_back(v.x(), c.y() + s * (v.y() - c.y()));
  }
  return out;
}

double ObjectModel::mass() const {
  double m = 0;
  for (const auto& p : parts) m += p.mass();
  return m;
}

Eigen::Vector2d ObjectModel::centreOfMass() const {
  double m = 0;
  Eigen::Vector2d c(0, 0);
  for (const auto& p : parts) {
    m += p.mass();
    c += p.mass() * p.centroid();
  }
  return m > 0 ? Eigen::Vector2d(c / m) : c;
}

double ObjectModel::height() const {
  double h = 0;
  for (const auto& p : parts) h = std::max(h, p.profile.bottom_m + p.profile.height_m);
  return h;
}

double ObjectModel::radius() const {
  double r = 0;
  for (const auto& p : parts)
    for (const auto& v : p.outline) r = std::max(r, v.norm());
  return r;
}

namespace {

// Corners (lowest, highest) of the bounding box of every outline; zeros without parts.
std::pair<Eigen::Vector2d, Eigen::Vector2d> outlineBounds(const std::vector<Part>& parts) {
  if (parts.empty()) return {Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)};
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : parts)
    for (const auto& v : p.outline) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  return {lo, hi};
}

}  // namespace

Eigen::Vector2d ObjectModel::extentCentre() const {
  const auto [lo, hi] = outlineBounds(parts);
  return (lo + hi) / 2;
}

Eigen::Vector2d ObjectModel::extentSize() const {
  const auto [lo, hi] = outlineBounds(parts);
  return hi - lo;
}

double ObjectModel::extentRadius() const {
  const Eigen::Vector2d c = extentCentre();
  double r = 0;
  for (const auto& p : parts)
    for (const auto& v : p.outline) r = std::max(r, (v - c).norm());
  return r;
}

int ObjectModel::partIndex(const std::string& name) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return int(i);
  return -1;
}

void ObjectModel::validate() const {
  if (parts.empty()) throw UsageError("object '" + id + "' has no parts");
  for (const auto& p : parts) {
    if (p.outline.size() < 3) throw UsageError("object '" + id + "': part '" + p.name + "' has fewer than 3 vertices");
    if (!(p.profile.height_m > 0)) throw UsageError("object '" + id + "': part '" + p.name + "' has no height");
  }
  if (points.empty()) throw UsageError("object '" + id + "' has no designated grasping point");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& d = points[i];
    const int pi = partIndex(d.part);
    if (pi < 0) throw UsageError("object '" + id + "': point " + std::to_string(i) + " names missing part '" + d.part + "'");
    if (!parts[pi].topAt(d.position))
      throw UsageError("object '" + id + "': point " + std::to_string(i) + " lies off part '" + d.part + "'");
    if (!(d.width_m > 0)) throw UsageError("object '" + id + "': point " + std::to_string(i) + " has width <= 0");
    if (d.symmetry_order < 1 || d.symmetry_order > 8)
      throw UsageError("object '" + id + "': point " + std::to_string(i) + " has symmetry_order " +
                       std::to_string(d.symmetry_order) + "; expected 1 to 8");
    for (int k = 1; k < d.symmetry_order; ++k) {
      const Eigen::Vector2d q = Eigen::Rotation2Dd(2 * M_PI * k / d.symmetry_order) * d.position;
      bool on = false;
      for (const auto& p : parts) on = on || p.topAt(q).has_value();
      if (!on)
        throw UsageError("object '" + id + "': point " + std::to_string(i) + " turned by " +
                         std::to_string(360 * k / d.symmetry_order) + " degrees lies off the object");
    }
  }
}

}  // namespace fewgrasp::world
