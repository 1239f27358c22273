#pragma once
// Hand-built objects for the execution tests: each has just the geometry and physics a test
// needs, so a test's scene shows its cause and nothing else.
#include <memory>
#include <string>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/world/object_model.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::execution::test {

inline std::vector<Eigen::Vector2d> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline world::Part prism(std::string name, std::vector<Eigen::Vector2d> outline, double height, double density = 500,
                         double friction = 0.6, bool fragile = false, double bottom = 0) {
  world::Part p;
  p.name = std::move(name);
  p.outline = std::move(outline);
  p.profile = {world::ProfileKind::Prism, bottom, height};
  p.density_kg_m3 = density;
  p.friction = friction;
  p.fragile = fragile;
  return p;
}

inline world::DesignatedPoint point(std::string part, Eigen::Vector2d at, double width,
                                    std::optional<Eigen::Vector2d> p2 = std::nullopt) {
  world::DesignatedPoint d;
  d.part = std::move(part);
  d.position = at;
  d.closing_angle_rad = M_PI / 2;
  d.width_m = width;
  d.second_point = p2;
  return d;
}

/// A block `length` (x) by `width` (y) by `height`, centred on its origin.
inline std::shared_ptr<const world::ObjectModel> block(const std::string& id, double length, double width,
                                                       double height, double density = 500, bool fragile = false) {
  world::ObjectModel m{id, "block", {}, {}};
  m.parts.push_back(prism("body", rect(-length / 2, -width / 2, length / 2, width / 2), height, density, 0.6, fragile));
  m.points.push_back(point("body", {0, 0}, width + 0.01));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

/// A hammer: a light 200 mm wooden handle along x (22 mm wide, 20 mm high) from x = -0.1 to
/// 0.1, and a steel head (26 x 90 x 26 mm) at its +x end.
inline std::shared_ptr<const world::ObjectModel> hammer(const std::string& id) {
  world::ObjectModel m{id, "hammer", {}, {}};
  m.parts.push_back(prism("handle", rect(-0.1, -0.011, 0.1, 0.011), 0.02, 700, 0.6));
  m.parts.push_back(prism("head", rect(0.1, -0.045, 0.126, 0.045), 0.026, 7800, 0.35));
  m.points.push_back(point("handle", {0.06, 0}, 0.042));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

/// A shuttlecock: a cork at the origin (26 mm) and fragile feathers along +x.
inline std::shared_ptr<const world::ObjectModel> shuttlecock(const std::string& id) {
  world::ObjectModel m{id, "shuttlecock", {}, {}};
  m.parts.push_back(prism("cork", rect(-0.013, -0.013, 0.013, 0.013), 0.026, 250, 0.7));
  m.parts.push_back(prism("feathers", {{0.013, -0.014}, {0.08, -0.032}, {0.08, 0.032}, {0.013, 0.014}}, 0.03, 30, 0.5,
                          true));
  m.points.push_back(point("cork", {0, 0}, 0.04));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

/// A bottle lying along x: body 120 x 50 x 50 mm centred on the origin and a neck to x = 0.09;
/// its grasp point at the origin has p2 at the neck (the head).
inline std::shared_ptr<const world::ObjectModel> bottle(const std::string& id) {
  world::ObjectModel m{id, "bottle", {}, {}};
  m.parts.push_back(prism("body", rect(-0.06, -0.025, 0.06, 0.025), 0.05, 400, 0.5));
  m.parts.push_back(prism("neck", rect(0.06, -0.01, 0.09, 0.01), 0.02, 400, 0.5, false, 0.015));
  m.points.push_back(point("body", {0, 0}, 0.064, Eigen::Vector2d(0.085, 0)));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

/// A peg lying along x: a shaft of diameter `d` from x = -0.04 to 0.04; p2 (the tip) at +x.
inline std::shared_ptr<const world::ObjectModel> peg(const std::string& id, double d) {
  world::ObjectModel m{id, "peg", {}, {}};
  m.parts.push_back(prism("shaft", rect(-0.04, -d / 2, 0.04, d / 2), d, 700, 0.5));
  m.points.push_back(point("shaft", {-0.01, 0}, d + 0.014, Eigen::Vector2d(0.037, 0)));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

/// A 60 mm square block, 30 mm high, with a square hole of half-side `r` at its centre (p2).
inline std::shared_ptr<const world::ObjectModel> holeBlock(const std::string& id, double r) {
  world::ObjectModel m{id, "hole_block", {}, {}};
  const double h = 0.03;
  m.parts.push_back(prism("side_left", rect(-h, -h, -r, h), 0.03));
  m.parts.push_back(prism("side_right", rect(r, -h, h, h), 0.03));
  m.parts.push_back(prism("side_near", rect(-r, -h, r, -r), 0.03));
  m.parts.push_back(prism("side_far", rect(-r, r, r, h), 0.03));
  m.points.push_back(point("side_left", {-(h + r) / 2, 0}, 0.07, Eigen::Vector2d(0, 0)));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

/// An open box 120 x 90 mm, walls 6 mm thick and 45 mm high, a 4 mm floor.
inline std::shared_ptr<const world::ObjectModel> box(const std::string& id) {
  world::ObjectModel m{id, "box", {}, {}};
  const double L = 0.12, W = 0.09, t = 0.006, H = 0.045;
  m.parts.push_back(prism("floor", rect(-L / 2 + t, -W / 2 + t, L / 2 - t, W / 2 - t), 0.004));
  m.parts.push_back(prism("wall_far", rect(-L / 2, W / 2 - t, L / 2, W / 2), H));
  m.parts.push_back(prism("wall_near", rect(-L / 2, -W / 2, L / 2, -W / 2 + t), H));
  m.parts.push_back(prism("wall_left", rect(-L / 2, -W / 2 + t, -L / 2 + t, W / 2 - t), H));
  m.parts.push_back(prism("wall_right", rect(L / 2 - t, -W / 2 + t, L / 2, W / 2 - t), H));
  m.points.push_back(point("wall_far", {0, W / 2 - t / 2}, 0.028, Eigen::Vector2d(0, 0)));
  m.validate();
  return std::make_shared<const world::ObjectModel>(m);
}

/// A top-down grasp with the TCP at (x, y, z), closing along yaw, opening `width`.
inline InstanceGrasp grasp(double x, double y, double z, double yaw, double width) {
  InstanceGrasp g;
  g.position = {x, y, z};
  g.yaw_rad = yaw;
  g.width_m = width;
  return g;
}

}  // namespace fewgrasp::execution::test
