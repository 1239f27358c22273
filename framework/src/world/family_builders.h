#pragma once
/// @file Building blocks of the family builders (private to framework/src/world): outlines,
/// the colour palette, part and point constructors. Shared by the seen, held-out and
/// assembly families so that every family draws sizes and looks the same way.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/random.h"
#include <Eigen/Geometry>

#include "fewgrasp/world/families.h"
#include "fewgrasp/world/object_model.h"

namespace fewgrasp::world::builders {

using V2 = Eigen::Vector2d;
using Outline = std::vector<V2>;

// Gripper stroke (85 mm) minus a little: designated openings never exceed it.
inline constexpr double kMaxOpening = 0.082;

inline Outline rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline Outline ellipse(double cx, double cy, double rx, double ry, int n = 20) {
  Outline o;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    o.emplace_back(cx + rx * std::cos(a), cy + ry * std::sin(a));
  }
  return o;
}

// Rectangle of length len (along x) and width wid centred at (cx, cy) with rounded ends.
inline Outline capsule(double cx, double cy, double len, double wid, int n = 8) {
  const double r = wid / 2, half = std::max(0.0, len / 2 - r);
  Outline o;
  for (int i = 0; i <= n; ++i) {  // right cap
    const double a = -M_PI / 2 + M_PI * i / n;
    o.emplace_back(cx + half + r * std::cos(a), cy + r * std::sin(a));
  }
  for (int i = 0; i <= n; ++i) {  // left cap
    const double a = M_PI / 2 + M_PI * i / n;
    o.emplace_back(cx - half + r * std::cos(a), cy + r * std::sin(a));
  }
  return o;
}

// Quadrilateral from x0 (width w0) to x1 (width w1), symmetric about y = cy.
inline Outline taper(double x0, double w0, double x1, double w1, double cy = 0) {
  return {{x0, cy - w0 / 2}, {x1, cy - w1 / 2}, {x1, cy + w1 / 2}, {x0, cy + w0 / 2}};
}

struct Palette {
  static cv::Vec3b pick(Rng& rng) {
    static const cv::Vec3b colours[] = {
        {220, 40, 40},  {240, 130, 30}, {240, 210, 40}, {60, 170, 60},  {40, 120, 210},
        {120, 60, 180}, {230, 90, 160}, {40, 190, 190}, {245, 245, 240}, {35, 35, 40},
        {150, 90, 50},  {120, 200, 80}, {200, 60, 90},  {90, 90, 200},  {190, 190, 190},
        {250, 170, 170}};
    const auto& c = colours[rng.integer(0, std::size(colours) - 1)];
    cv::Vec3b out;
    for (int k = 0; k < 3; ++k) out[k] = cv::saturate_cast<uchar>(c[k] + rng.integer(-22, 22));
    return out;
  }
};

inline Appearance look(Rng& rng, double pattern_probability = 0.5) {
  Appearance a;
  a.primary = Palette::pick(rng);
  a.secondary = Palette::pick(rng);
  a.texture = Texture::Solid;
  if (rng.bernoulli(pattern_probability)) {
    const int t = int(rng.integer(1, 4));
    a.texture = Texture(t);
  }
  a.period_m = rng.uniform(0.006, 0.018);
  a.stripe_angle_rad = rng.uniform(0, M_PI);
  a.pattern_seed = std::uint32_t(rng.next());
  return a;
}

inline Appearance solid(cv::Vec3b c, Rng& rng) {
  Appearance a;
  for (int k = 0; k < 3; ++k) a.primary[k] = cv::saturate_cast<uchar>(c[k] + rng.integer(-15, 15));
  a.secondary = a.primary * 0.7;
  a.pattern_seed = std::uint32_t(rng.next());
  return a;
}

inline Part part(std::string name, Outline outline, ProfileKind kind, double bottom, double height,
          double density, double friction, bool fragile, Appearance appearance) {
  Part p;
  p.name = std::move(name);
  p.outline = std::move(outline);
  p.profile = {kind, bottom, height};
  p.density_kg_m3 = density;
  p.friction = friction;
  p.fragile = fragile;
  p.appearance = appearance;
  return p;
}

inline DesignatedPoint point(std::string part, V2 pos, double closing, double width, std::string why,
                      std::optional<V2> p2 = std::nullopt, bool any_angle = false) {
  DesignatedPoint d;
  d.part = std::move(part);
  d.position = pos;
  d.closing_angle_rad = closing;
  d.width_m = std::min(width, kMaxOpening);
  d.any_angle = any_angle;
  d.second_point = p2;
  d.why = std::move(why);
  return d;
}

inline ObjectModel finish(ObjectModel m) {
  m.validate();
  return m;
}

inline const cv::Vec3b kWood{170, 120, 70}, kMetal{150, 155, 165}, kCork{200, 160, 110},
    kFeather{245, 245, 240}, kGlass{225, 235, 240}, kBrass{200, 170, 90};

// An outline turned by `angle` about the object origin (arms of a star, a tripod's legs).
inline Outline turned(const Outline& o, double angle) {
  const Eigen::Rotation2Dd R(angle);
  Outline out;
  for (const auto& p : o) out.push_back(R * p);
  return out;
}

// An outline moved by `offset`.
inline Outline shifted(const Outline& o, const V2& offset) {
  Outline out;
  for (const auto& p : o) out.push_back(p + offset);
  return out;
}

// Segment k of n of an annulus (radii r_in < r_out) centred at c, counter-clockwise.
inline Outline annulusSegment(const V2& c, double r_in, double r_out, int k, int n) {
  const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
  return {c + r_in * V2(std::cos(a0), std::sin(a0)), c + r_out * V2(std::cos(a0), std::sin(a0)),
          c + r_out * V2(std::cos(a1), std::sin(a1)), c + r_in * V2(std::cos(a1), std::sin(a1))};
}

}  // namespace fewgrasp::world::builders

namespace fewgrasp::world {
/// The held-out families (validation, then test), in order (families_held_out.cpp).
const std::vector<Family>& heldOutFamilies();
/// The procedural assembly families (families_assembly.cpp).
const std::vector<Family>& assemblyFamilies();
}  // namespace fewgrasp::world
