// The object families. Each builder draws proportions and colours from the Rng, so instances
// of a family differ; designated points are placed where a person would grasp (the `why`).
#include "fewgrasp/world/families.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fewgrasp/core/error.h"
#include "family_builders.h"

namespace fewgrasp::world {
namespace {

using namespace builders;


ObjectModel hammer(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.15, 0.23), w = rng.uniform(0.018, 0.027);
  const double head = rng.uniform(0.07, 0.10), t = rng.uniform(0.022, 0.03);
  ObjectModel m{id, "hammer", {}, {}};
  Appearance handle = rng.bernoulli(0.5) ? solid(kWood, rng) : look(rng, 0.3);
  m.parts.push_back(part("handle", capsule(0, 0, L, w), ProfileKind::CylinderX, 0, w * 0.9, 700, 0.6,
                         false, handle));
  m.parts.push_back(part("head", rect(L / 2 - 0.004, -head / 2, L / 2 - 0.004 + t, head / 2), ProfileKind::Prism,
                         0, t, 7800, 0.35, false, solid(kMetal, rng)));
  m.points.push_back(point("handle", {L / 2 - 0.28 * L, 0}, M_PI / 2, w + 0.02,
                           "near the heavy head: a grasp at the tail slips"));
  return finish(m);
}

ObjectModel shuttlecock(const std::string& id, Rng& rng) {
  const double rc = rng.uniform(0.012, 0.015), len = rng.uniform(0.055, 0.07), skirt = rng.uniform(0.055, 0.066);
  ObjectModel m{id, "shuttlecock", {}, {}};
  m.parts.push_back(part("cork", ellipse(0, 0, rc * 1.1, rc), ProfileKind::Dome, 0, 2 * rc, 250, 0.7, false,
                         solid(rng.bernoulli(0.7) ? kCork : Palette::pick(rng), rng)));
  Appearance f = solid(kFeather, rng);
  if (rng.bernoulli(0.4)) { f.texture = Texture::Stripes; f.secondary = Palette::pick(rng); f.period_m = 0.008; f.stripe_angle_rad = 0; }
  m.parts.push_back(part("feathers", taper(rc * 0.8, 2 * rc, rc * 0.8 + len, skirt), ProfileKind::CylinderX, 0,
                         skirt * 0.7, 30, 0.5, true, f));
  m.points.push_back(point("cork", {0, 0}, M_PI / 2, 2 * rc + 0.014, "the feathers are fragile: grasp the cork"));
  return finish(m);
}

ObjectModel bottle(const std::string& id, Rng& rng) {
  const double Lb = rng.uniform(0.11, 0.17), D = rng.uniform(0.045, 0.064);
  const double shoulder = rng.uniform(0.02, 0.035), neckL = rng.uniform(0.02, 0.035), neckW = D * rng.uniform(0.35, 0.45);
  ObjectModel m{id, "bottle", {}, {}};
  const double x0 = -Lb / 2, x1 = Lb / 2;
  Appearance body = look(rng, 0.6);
  if (body.texture == Texture::Solid) { body.texture = Texture::TwoTone; }
  m.parts.push_back(part("body", capsule(0, 0, Lb, D, 4), ProfileKind::CylinderX, 0, D, 400, 0.5, false, body));
  m.parts.push_back(part("shoulder", taper(x1 - 0.004, D * 0.95, x1 + shoulder, neckW), ProfileKind::CylinderX, 0,
                         D * 0.8, 400, 0.5, false, solid(body.primary, rng)));
  const double nx = x1 + shoulder;
  Appearance capLook = solid(Palette::pick(rng), rng);
  m.parts.push_back(part("neck", rect(nx - 0.002, -neckW / 2, nx + neckL, neckW / 2), ProfileKind::CylinderX,
                         D / 2 - neckW / 2, neckW, 400, 0.5, false, solid(body.primary, rng)));
  m.parts.push_back(part("cap", rect(nx + neckL - 0.001, -neckW * 0.6, nx + neckL + 0.012, neckW * 0.6),
                         ProfileKind::CylinderX, D / 2 - neckW * 0.6, neckW * 1.2, 900, 0.6, false, capLook));
  (void)x0;
  m.points.push_back(point("body", {0, 0}, M_PI / 2, D + 0.014, "across the body; the head (p2) shows how to stand it up",
                           V2(nx + neckL + 0.006, 0)));
  return finish(m);
}

ObjectModel mug(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.07, 0.095), D = rng.uniform(0.052, 0.066);
  ObjectModel m{id, "mug", {}, {}};
  Appearance body = look(rng, 0.5);
  m.parts.push_back(part("body", rect(-L / 2, -D / 2, L / 2, D / 2), ProfileKind::CylinderX, 0, D, 900, 0.5, false, body));
  m.parts.push_back(part("rim", rect(L / 2 - 0.002, -D / 2, L / 2 + 0.005, D / 2), ProfileKind::CylinderX, 0, D, 900,
                         0.5, false, solid(body.secondary, rng)));
  const double hw = rng.uniform(0.03, 0.045);
  m.parts.push_back(part("handle", rect(-hw / 2, D / 2 - 0.002, hw / 2, D / 2 + 0.018), ProfileKind::Prism, D * 0.3,
                         0.01, 900, 0.5, false, solid(body.primary, rng)));
  m.points.push_back(point("body", {-L * 0.1, 0}, M_PI / 2, D + 0.014, "across the body; the opening (p2) goes up",
                           V2(L / 2 + 0.002, 0)));
  return finish(m);
}

ObjectModel lightBulb(const std::string& id, Rng& rng) {
  const double R = rng.uniform(0.026, 0.034), bw = rng.uniform(0.024, 0.028), bl = rng.uniform(0.022, 0.028);
  ObjectModel m{id, "light_bulb", {}, {}};
  Appearance glass = solid(rng.bernoulli(0.7) ? kGlass : cv::Vec3b(250, 240, 190), rng);
  m.parts.push_back(part("glass", ellipse(R, 0, R, R, 24), ProfileKind::Dome, 0, 2 * R, 150, 0.3, true, glass));
  m.parts.push_back(part("neck", taper(-0.004, bw, 0.012, bw * 1.25), ProfileKind::CylinderX, R - bw / 2, bw, 300, 0.4,
                         true, glass));
  Appearance screw = solid(rng.bernoulli(0.5) ? kBrass : kMetal, rng);
  screw.texture = Texture::Stripes;
  screw.period_m = 0.004;
  screw.stripe_angle_rad = M_PI / 2;
  screw.secondary = screw.primary * 0.75;
  m.parts.push_back(part("base", rect(-bl, -bw / 2, -0.002, bw / 2), ProfileKind::CylinderX, R - bw / 2, bw, 2500, 0.4,
                         false, screw));
  m.points.push_back(point("base", {-bl / 2, 0}, M_PI / 2, bw + 0.014, "the glass is fragile: grasp the screw base",
                           V2(R * 1.6, 0)));
  return finish(m);
}

ObjectModel toyAnimal(const std::string& id, Rng& rng) {
  const double rx = rng.uniform(0.035, 0.05), ry = rng.uniform(0.02, 0.028);
  const double tailL = rng.uniform(0.05, 0.08), tailW = rng.uniform(0.018, 0.026);
  const double hr = rng.uniform(0.014, 0.02), neck = rng.uniform(0.015, 0.03);
  ObjectModel m{id, "toy_animal", {}, {}};
  Appearance skin = look(rng, 0.4);
  m.parts.push_back(part("body", ellipse(0, 0, rx, ry), ProfileKind::Dome, 0, 2 * ry, 600, 0.8, false, skin));
  m.parts.push_back(part("neck", taper(rx * 0.7, ry * 0.9, rx + neck, hr * 1.2), ProfileKind::CylinderX, ry * 0.4, ry,
                         600, 0.8, false, solid(skin.primary, rng)));
  m.parts.push_back(part("head", ellipse(rx + neck + hr * 0.6, 0, hr * 1.2, hr), ProfileKind::Dome, ry * 0.3, 2 * hr,
                         600, 0.8, false, solid(skin.primary, rng)));
  m.parts.push_back(part("tail", taper(-rx * 0.8, tailW, -rx - tailL, tailW * 0.25), ProfileKind::CylinderX, 0,
                         tailW * 0.8, 600, 0.8, false, solid(skin.primary, rng)));
  const double legW = rng.uniform(0.009, 0.013), legL = rng.uniform(0.012, 0.02);
  for (int i = 0; i < 4; ++i) {
    const double x = (i < 2 ? 0.5 : -0.5) * rx, s = (i % 2) ? 1 : -1;
    m.parts.push_back(part("leg" + std::to_string(i), rect(x - legW / 2, s > 0 ? ry * 0.7 : -ry * 0.7 - legL,
                                                          x + legW / 2, s > 0 ? ry * 0.7 + legL : -ry * 0.7),
                           ProfileKind::Prism, 0, ry * 0.8, 600, 0.8, false, solid(skin.primary * 0.85, rng)));
  }
  const double tx = -rx - tailL * 0.3;
  const double tw = tailW * (1.0 - 0.75 * (tailL * 0.3 + rx * 0.2) / (tailL + rx * 0.2));
  m.points.push_back(point("tail", {tx, 0}, M_PI / 2, tw + 0.012, "the tail: narrow enough for a firm pinch"));
  m.points.push_back(point("body", {0, 0}, M_PI / 2, 2 * ry + 0.012, "across the body"));
  return finish(m);
}

ObjectModel toyAirplane(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.13, 0.18), w = rng.uniform(0.02, 0.028);
  const double span = rng.uniform(0.11, 0.16), chord = rng.uniform(0.03, 0.042);
  const double tspan = rng.uniform(0.045, 0.06);
  ObjectModel m{id, "toy_airplane", {}, {}};
  Appearance body = look(rng, 0.4);
  m.parts.push_back(part("fuselage", capsule(0, 0, L, w), ProfileKind::CylinderX, 0, w, 500, 0.6, false, body));
  const double wx = L * 0.08;
  const Appearance wingLook = solid(rng.bernoulli(0.5) ? body.primary : Palette::pick(rng), rng);
  m.parts.push_back(part("wing_left", {{wx - chord / 2, w / 2 - 0.002}, {wx + chord / 2, w / 2 - 0.002},
                                       {wx, span / 2}, {wx - chord / 2 - 0.01, span / 2}},
                         ProfileKind::Prism, w * 0.35, 0.006, 500, 0.6, false, wingLook));
  m.parts.push_back(part("wing_right", {{wx - chord / 2 - 0.01, -span / 2}, {wx, -span / 2},
                                        {wx + chord / 2, -w / 2 + 0.002}, {wx - chord / 2, -w / 2 + 0.002}},
                         ProfileKind::Prism, w * 0.35, 0.006, 500, 0.6, false, wingLook));
  const double tx = -L / 2 + 0.012;
  m.parts.push_back(part("tail", {{tx - 0.012, -tspan / 2}, {tx + 0.006, -tspan / 2}, {tx + 0.016, 0},
                                  {tx + 0.006, tspan / 2}, {tx - 0.012, tspan / 2}},
                         ProfileKind::Prism, w * 0.4, 0.005, 500, 0.6, false, wingLook));
  m.points.push_back(point("fuselage", {(wx - chord / 2 + tx + 0.016) / 2, 0}, M_PI / 2, w + 0.012,
                           "the fuselage between wing and tail: the only part clear of the wings"));
  return finish(m);
}

// A box of outer length L, width W, wall thickness t and wall height H; its look from `rng`.
ObjectModel boxOfSize(const std::string& id, double L, double W, double t, double H, Rng& rng) {
  ObjectModel m{id, "box", {}, {}};
  Appearance a = look(rng, 0.4);
  Appearance inner = solid(a.primary * 0.8, rng);
  m.parts.push_back(part("floor", rect(-L / 2 + t, -W / 2 + t, L / 2 - t, W / 2 - t), ProfileKind::Prism, 0, 0.004, 600,
                         0.6, false, inner));
  m.parts.push_back(part("wall_far", rect(-L / 2, W / 2 - t, L / 2, W / 2), ProfileKind::Prism, 0, H, 600, 0.6, false, a));
  m.parts.push_back(part("wall_near", rect(-L / 2, -W / 2, L / 2, -W / 2 + t), ProfileKind::Prism, 0, H, 600, 0.6, false, a));
  m.parts.push_back(part("wall_left", rect(-L / 2, -W / 2 + t, -L / 2 + t, W / 2 - t), ProfileKind::Prism, 0, H, 600, 0.6,
                         false, a));
  m.parts.push_back(part("wall_right", rect(L / 2 - t, -W / 2 + t, L / 2, W / 2 - t), ProfileKind::Prism, 0, H, 600, 0.6,
                         false, a));
  m.points.push_back(point("wall_far", {0, W / 2 - t / 2}, M_PI / 2, t + 0.022,
                           "pinch the middle of a long wall; the inside (p2) is where things go",
                           V2(0, 0)));
  m.points.back().symmetry_order = 2;  // the near wall is the same wall turned half round
  return finish(m);
}

ObjectModel box(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.10, 0.15), W = rng.uniform(0.07, 0.10), t = rng.uniform(0.006, 0.01);
  const double H = rng.uniform(0.035, 0.055);
  return boxOfSize(id, L, W, t, H, rng);
}

ObjectModel peg(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.065, 0.09), D = rng.uniform(0.02, 0.03), knob = D * rng.uniform(1.3, 1.6);
  ObjectModel m{id, "peg", {}, {}};
  Appearance a = look(rng, 0.3);
  m.parts.push_back(part("shaft", rect(-L / 2, -D / 2, L / 2, D / 2), ProfileKind::CylinderX, 0, D, 700, 0.5, false, a));
  m.parts.push_back(part("knob", ellipse(-L / 2, 0, knob / 2 * 0.8, knob / 2), ProfileKind::Dome, 0, knob, 700, 0.5, false,
                         solid(a.secondary, rng)));
  m.points.push_back(point("shaft", {-L * 0.1, 0}, M_PI / 2, D + 0.014, "hold the shaft; p2 is the tip to insert first",
                           V2(L / 2 - 0.003, 0)));
  return finish(m);
}

ObjectModel holeBlock(const std::string& id, Rng& rng) {
  const double S = rng.uniform(0.055, 0.068), r = rng.uniform(0.011, 0.016), H = rng.uniform(0.025, 0.04);
  ObjectModel m{id, "hole_block", {}, {}};
  Appearance a = look(rng, 0.3);
  const double h = S / 2;
  m.parts.push_back(part("side_left", rect(-h, -h, -r, h), ProfileKind::Prism, 0, H, 700, 0.6, false, a));
  m.parts.push_back(part("side_right", rect(r, -h, h, h), ProfileKind::Prism, 0, H, 700, 0.6, false, a));
  m.parts.push_back(part("side_near", rect(-r, -h, r, -r), ProfileKind::Prism, 0, H, 700, 0.6, false, a));
  m.parts.push_back(part("side_far", rect(-r, r, r, h), ProfileKind::Prism, 0, H, 700, 0.6, false, a));
  m.points.push_back(point("side_left", {-(h + r) / 2, 0}, M_PI / 2, S + 0.012,
                           "across the block beside the hole; p2 is the hole", V2(0, 0)));
  m.points.back().symmetry_order = 4;  // a square block round a square hole: each side is the same
  return finish(m);
}

ObjectModel fruit(const std::string& id, Rng& rng) {
  const bool lemon = rng.bernoulli(0.35);
  const double r = rng.uniform(0.026, 0.035), ry = lemon ? r * rng.uniform(0.7, 0.8) : r * rng.uniform(0.93, 1.0);
  ObjectModel m{id, "fruit", {}, {}};
  static const cv::Vec3b fruitColours[] = {{200, 30, 30}, {240, 140, 20}, {245, 220, 50}, {120, 190, 60}};
  Appearance skin = solid(fruitColours[rng.integer(0, 3)], rng);
  skin.texture = Texture::Noise;
  skin.secondary = skin.primary * 0.82;
  skin.period_m = 0.006;
  m.parts.push_back(part("flesh", ellipse(0, 0, r, ry, 24), ProfileKind::Dome, 0, 2 * ry, 850, 0.7, false, skin));
  m.parts.push_back(part("stem", rect(0.004, 0.002, 0.0095, 0.006), ProfileKind::Prism, 2 * ry - 0.006, 0.006, 900, 0.7,
                         false, solid({90, 60, 30}, rng)));
  m.points.push_back(point("flesh", {0, 0}, M_PI / 2, 2 * ry + 0.012, "any side of a round fruit", std::nullopt,
                           !lemon));
  return finish(m);
}

ObjectModel ball(const std::string& id, Rng& rng) {
  const double r = rng.uniform(0.02, 0.034);
  ObjectModel m{id, "ball", {}, {}};
  Appearance a = look(rng, 0.7);
  m.parts.push_back(part("ball", ellipse(0, 0, r, r, 24), ProfileKind::Dome, 0, 2 * r, 200, 0.6, false, a));
  m.points.push_back(point("ball", {0, 0}, 0, 2 * r + 0.012, "a ball: any closing angle through the centre",
                           std::nullopt, true));
  return finish(m);
}

ObjectModel screwdriver(const std::string& id, Rng& rng) {
  const double hl = rng.uniform(0.075, 0.1), hd = rng.uniform(0.024, 0.032);
  const double sl = rng.uniform(0.07, 0.11), sw = rng.uniform(0.005, 0.007);
  ObjectModel m{id, "screwdriver", {}, {}};
  Appearance grip = look(rng, 0.5);
  m.parts.push_back(part("handle", capsule(-hl / 2, 0, hl, hd), ProfileKind::CylinderX, 0, hd, 900, 0.8, false, grip));
  m.parts.push_back(part("shaft", rect(-0.002, -sw / 2, sl, sw / 2), ProfileKind::CylinderX, hd / 2 - sw / 2, sw, 7800,
                         0.3, false, solid(kMetal, rng)));
  m.points.push_back(point("handle", {-hl / 2, 0}, M_PI / 2, hd + 0.014, "the handle, not the thin metal shaft"));
  return finish(m);
}

ObjectModel spatula(const std::string& id, Rng& rng) {
  const double hl = rng.uniform(0.1, 0.14), hw = rng.uniform(0.014, 0.02);
  const double bl = rng.uniform(0.05, 0.07), bw = rng.uniform(0.05, 0.07);
  ObjectModel m{id, "spatula", {}, {}};
  Appearance a = look(rng, 0.3);
  m.parts.push_back(part("handle", capsule(-hl / 2, 0, hl, hw), ProfileKind::Prism, 0, 0.012, 800, 0.6, false, a));
  m.parts.push_back(part("blade", taper(-0.002, hw * 1.2, bl, bw), ProfileKind::Prism, 0, 0.004, 1100, 0.4, false,
                         solid(rng.bernoulli(0.5) ? kMetal : a.secondary, rng)));
  m.points.push_back(point("handle", {-hl * 0.55, 0}, M_PI / 2, hw + 0.016, "the handle; the thin blade lies flat"));
  return finish(m);
}

}  // namespace

std::string toString(FamilyGroup g) {
  switch (g) {
    case FamilyGroup::Seen: return "seen";
    case FamilyGroup::Assembly: return "assembly";
    case FamilyGroup::HeldOutValidation: return "held_out_validation";
    case FamilyGroup::HeldOutTest: return "held_out_test";
  }
  return "?";
}

const std::vector<Family>& families() {
  static const std::vector<Family> all = [] {
    std::vector<Family> f = {
      {"hammer", "heavy head: a grasp at the tail slips", hammer},
      {"shuttlecock", "fragile feathers: grasp the cork", shuttlecock},
      {"bottle", "a head (p2) for upright placement; round body", bottle},
      {"mug", "an opening (p2) for upright placement; a handle", mug},
      {"light_bulb", "fragile glass: grasp the screw base", lightBulb},
      {"toy_animal", "tail, limbs and head: many wrong places", toyAnimal},
      {"toy_airplane", "complex outline: wings block most grasps", toyAirplane},
      {"box", "a container: grasp a wall, put things inside (p2)", box},
      {"peg", "insertion piece: grasp the shaft, tip first (p2)", peg},
      {"hole_block", "insertion target: the hole is p2", holeBlock},
      {"fruit", "round and smooth: any angle, soft", fruit},
      {"ball", "rolls; any closing angle", ball},
      {"screwdriver", "thin metal shaft: grasp the handle", screwdriver},
      {"spatula", "flat blade: grasp the handle", spatula},
    };
    for (const auto* more : {&heldOutFamilies(), &assemblyFamilies()}) f.insert(f.end(), more->begin(), more->end());
    return f;
  }();
  return all;
}

ObjectModel containerBox(const std::string& id, double min_inner_length_m, double min_inner_width_m, Rng& rng,
                         double min_wall_height_m) {
  if (!(min_inner_length_m >= 0) || !(min_inner_width_m >= 0) || !(min_wall_height_m >= 0) ||
      min_inner_length_m > kMaxContainerInnerLength || min_inner_width_m > kMaxContainerInnerWidth ||
      min_wall_height_m > kMaxContainerWallHeight)
    throw UsageError(fmt::format("containerBox: inside {} x {} m, walls {} m asked; expected 0 to {} x 0 to {} m, walls 0 "
                                 "to {} m",
                                 min_inner_length_m, min_inner_width_m, min_wall_height_m, kMaxContainerInnerLength,
                                 kMaxContainerInnerWidth, kMaxContainerWallHeight));
  // The same draws as the box family, so a small enough request gives that family's box.
  double L = rng.uniform(0.10, 0.15), W = rng.uniform(0.07, 0.10);
  const double t = rng.uniform(0.006, 0.01);
  double H = rng.uniform(0.035, 0.055);
  L = std::max(L, min_inner_length_m + 2 * t);
  W = std::max(W, min_inner_width_m + 2 * t);
  H = std::max(H, min_wall_height_m);
  return boxOfSize(id, L, W, t, H, rng);
}

const Family& family(const std::string& name) {
  for (const auto& f : families())
    if (f.name == name) return f;
  std::string names;
  for (const auto& f : families()) names += (names.empty() ? "" : ", ") + f.name;
  throw InputError("unknown object family '" + name + "'; expected one of " + names);
}

std::vector<std::string> familyNames() { return familyNames(FamilyGroup::Seen); }

std::vector<std::string> familyNames(FamilyGroup group) {
  std::vector<std::string> n;
  for (const auto& f : families())
    if (f.group == group) n.push_back(f.name);
  return n;
}

}  // namespace fewgrasp::world
