// The held-out families: shapes and part arrangements that no training family has (a bar
// between two weights, an open jaw, a ring, a five-armed star, a curved fruit, ...). No
// training task ever uses them, so Table I's unseen-family columns measure novel shapes, not
// new sizes and colours of known ones. Most have several designated points on different
// parts, and not always the narrow part a learner of habits would pick: the task plan draws
// one, so the demonstration, not a prior, says where to hold. Symmetric ones declare their
// turns (symmetry_order), so every turn of the designated grasp is labelled.
//
// Validation families (to choose models and settings by) are not test families either.
#include <algorithm>
#include <cmath>

#include "family_builders.h"

namespace fewgrasp::world {
namespace {

using namespace builders;

// ---- test families --------------------------------------------------------------------------

ObjectModel dumbbell(const std::string& id, Rng& rng) {
  const double Lb = rng.uniform(0.07, 0.11), d = rng.uniform(0.018, 0.024);
  const double D = rng.uniform(0.045, 0.06), t = rng.uniform(0.018, 0.028);
  ObjectModel m{id, "dumbbell", {}, {}};
  const Appearance weights = look(rng, 0.3);
  m.parts.push_back(part("bar", rect(-Lb / 2 - 0.002, -d / 2, Lb / 2 + 0.002, d / 2), ProfileKind::CylinderX,
                         (D - d) / 2, d, 1500, 0.5, false, solid(kMetal, rng)));
  m.parts.push_back(part("weight_right", rect(Lb / 2, -D / 2, Lb / 2 + t, D / 2), ProfileKind::CylinderX, 0, D, 1500,
                         0.5, false, weights));
  m.parts.push_back(part("weight_left", rect(-Lb / 2 - t, -D / 2, -Lb / 2, D / 2), ProfileKind::CylinderX, 0, D, 1500,
                         0.5, false, weights));
  m.points.push_back(point("bar", {0, 0}, M_PI / 2, d + 0.014, "the bar between the weights"));
  m.points.back().symmetry_order = 2;  // end for end it looks the same
  m.points.push_back(point("weight_right", {Lb / 2 + t / 2, 0}, 0, t + 0.016, "a weight, across its thickness"));
  m.points.back().symmetry_order = 2;
  return finish(m);
}

ObjectModel wrench(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.12, 0.16), w = rng.uniform(0.014, 0.02);
  const double J = rng.uniform(0.032, 0.04), pw = rng.uniform(0.009, 0.012), pl = rng.uniform(0.014, 0.02);
  const double R = rng.uniform(0.014, 0.018);
  ObjectModel m{id, "wrench", {}, {}};
  const Appearance steel = rng.bernoulli(0.6) ? solid(kMetal, rng) : look(rng, 0.2);
  m.parts.push_back(part("handle", capsule(0, 0, L, w), ProfileKind::Prism, 0, 0.006, 1200, 0.4, false, steel));
  const double jx = L / 2 + 0.012;
  m.parts.push_back(part("jaw_base", rect(L / 2 - 0.004, -J / 2, jx, J / 2), ProfileKind::Prism, 0, 0.008, 1200, 0.4,
                         false, steel));
  m.parts.push_back(part("jaw_upper", rect(jx, J / 2 - pw, jx + pl, J / 2), ProfileKind::Prism, 0, 0.008, 1200, 0.4,
                         false, steel));
  m.parts.push_back(part("jaw_lower", rect(jx, -J / 2, jx + pl, -J / 2 + pw), ProfileKind::Prism, 0, 0.008, 1200, 0.4,
                         false, steel));
  m.parts.push_back(part("ring_end", ellipse(-L / 2 - 0.004, 0, R, R, 16), ProfileKind::Prism, 0, 0.008, 1200, 0.4,
                         false, steel));
  m.points.push_back(point("handle", {0, 0}, M_PI / 2, w + 0.016, "the flat handle"));
  m.points.push_back(point("jaw_upper", {jx + pl / 2, J / 2 - pw / 2}, M_PI / 2, pw + 0.016, "one prong of the open jaw"));
  m.points.push_back(point("ring_end", {-L / 2 - 0.004, 0}, M_PI / 2, 2 * R + 0.014, "the round ring end, any angle",
                           std::nullopt, true));
  return finish(m);
}

ObjectModel lBracket(const std::string& id, Rng& rng) {
  const double La = rng.uniform(0.08, 0.12), Lb = rng.uniform(0.07, 0.1), w = rng.uniform(0.02, 0.03);
  const double H = rng.uniform(0.015, 0.03);
  ObjectModel m{id, "l_bracket", {}, {}};
  const Appearance a = look(rng, 0.4);
  m.parts.push_back(part("leg_long", rect(0, 0, La, w), ProfileKind::Prism, 0, H, 700, 0.6, false, a));
  m.parts.push_back(part("leg_short", rect(0, w, w, Lb), ProfileKind::Prism, 0, H, 700, 0.6, false, a));
  m.points.push_back(point("leg_long", {La * 0.6, w / 2}, M_PI / 2, w + 0.014, "the long leg"));
  m.points.push_back(point("leg_short", {w / 2, w + (Lb - w) * 0.6}, 0, w + 0.014, "the short leg"));
  return finish(m);
}

ObjectModel cross(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.08, 0.12), w = rng.uniform(0.018, 0.026), H = rng.uniform(0.015, 0.025);
  ObjectModel m{id, "cross", {}, {}};
  const Appearance a = look(rng, 0.5);
  m.parts.push_back(part("bar_x", rect(-L / 2, -w / 2, L / 2, w / 2), ProfileKind::Prism, 0, H, 600, 0.6, false, a));
  m.parts.push_back(part("bar_y", rect(-w / 2, -L / 2, w / 2, L / 2), ProfileKind::Prism, 0, H, 600, 0.6, false, a));
  m.points.push_back(point("bar_x", {L * 0.32, 0}, M_PI / 2, w + 0.014, "an arm, across it"));
  m.points.back().symmetry_order = 4;  // four equal arms
  return finish(m);
}

ObjectModel ring(const std::string& id, Rng& rng) {
  constexpr int kSegments = 8;
  const double R = rng.uniform(0.032, 0.045), tube = rng.uniform(0.012, 0.018);
  ObjectModel m{id, "ring", {}, {}};
  const Appearance a = look(rng, 0.5);
  for (int k = 0; k < kSegments; ++k)
    m.parts.push_back(part("segment_" + std::to_string(k), annulusSegment({0, 0}, R - tube / 2, R + tube / 2, k, kSegments),
                           ProfileKind::Prism, 0, tube * 0.8, 500, 0.7, false, a));
  const double a0 = M_PI / kSegments;
  m.points.push_back(point("segment_0", R * std::cos(M_PI / kSegments) * V2(std::cos(a0), std::sin(a0)), a0,
                           tube + 0.014, "the ring itself, one finger inside"));
  m.points.back().symmetry_order = kSegments;
  return finish(m);
}

ObjectModel star(const std::string& id, Rng& rng) {
  const double rc = rng.uniform(0.018, 0.024), La = rng.uniform(0.045, 0.06), bw = rng.uniform(0.022, 0.03);
  const double H = rng.uniform(0.012, 0.02), tip = 0.008;
  ObjectModel m{id, "star", {}, {}};
  const Appearance a = look(rng, 0.5);
  m.parts.push_back(part("centre", ellipse(0, 0, rc, rc, 5), ProfileKind::Prism, 0, H, 500, 0.6, false, a));
  const double x0 = rc * 0.5;
  for (int k = 0; k < 5; ++k)
    m.parts.push_back(part("arm_" + std::to_string(k), turned(taper(x0, bw, La, tip), 2 * M_PI * k / 5),
                           ProfileKind::Prism, 0, H, 500, 0.6, false, a));
  const double x = (rc + La) / 2, wx = bw + (tip - bw) * (x - x0) / (La - x0);
  m.points.push_back(point("arm_0", {x, 0}, M_PI / 2, wx + 0.014, "an arm, across it"));
  m.points.back().symmetry_order = 5;
  return finish(m);
}

ObjectModel banana(const std::string& id, Rng& rng) {
  constexpr int kSegments = 5;
  const double Rc = rng.uniform(0.09, 0.13), span = rng.uniform(0.9, 1.3);
  const double wMid = rng.uniform(0.03, 0.036), wEnd = rng.uniform(0.016, 0.02), H = rng.uniform(0.025, 0.032);
  ObjectModel m{id, "banana", {}, {}};
  Appearance skin = solid(rng.bernoulli(0.7) ? cv::Vec3b(240, 210, 60) : cv::Vec3b(150, 190, 60), rng);
  skin.texture = Texture::Noise;
  skin.secondary = skin.primary * 0.85;
  // Along an arc of radius Rc whose middle is the object origin (centre of curvature at -Rc in y).
  auto at = [&](double theta, double r) { return V2(r * std::sin(theta), r * std::cos(theta) - Rc); };
  auto widthAt = [&](int k) { return wEnd + (wMid - wEnd) * (1 - std::abs(k - (kSegments - 1) / 2.0) / 2.0); };
  for (int k = 0; k < kSegments; ++k) {
    const double t0 = -span / 2 + span * k / kSegments, t1 = -span / 2 + span * (k + 1) / kSegments;
    const double w = widthAt(k);
    m.parts.push_back(part("segment_" + std::to_string(k),
                           {at(t0, Rc - w / 2), at(t1, Rc - w / 2), at(t1, Rc + w / 2), at(t0, Rc + w / 2)},
                           ProfileKind::Prism, 0, H, 900, 0.6, false, skin));
  }
  auto centreOf = [&](int k) { return -span / 2 + span * (k + 0.5) / kSegments; };
  auto radial = [&](int k) { const V2 d = at(centreOf(k), Rc + 1) - at(centreOf(k), Rc); return std::atan2(d.y(), d.x()); };
  m.points.push_back(point("segment_2", at(centreOf(2), Rc), radial(2), widthAt(2) + 0.014, "the middle of the curve"));
  m.points.push_back(point("segment_4", at(centreOf(4), Rc), radial(4), widthAt(4) + 0.014, "near one end"));
  return finish(m);
}

ObjectModel brush(const std::string& id, Rng& rng) {
  const double hl = rng.uniform(0.05, 0.07), hw = rng.uniform(0.03, 0.04), hh = rng.uniform(0.022, 0.03);
  const double Lh = rng.uniform(0.09, 0.13), d = rng.uniform(0.016, 0.022);
  ObjectModel m{id, "brush", {}, {}};
  const Appearance wood = rng.bernoulli(0.5) ? solid(kWood, rng) : look(rng, 0.4);
  m.parts.push_back(part("handle", capsule(-Lh / 2 + 0.004, 0, Lh, d), ProfileKind::CylinderX, 0, d, 700, 0.6, false, wood));
  m.parts.push_back(part("head", rect(0, -hw / 2, hl, hw / 2), ProfileKind::Prism, 0, hh, 700, 0.6, false,
                         rng.bernoulli(0.5) ? wood : look(rng, 0.3)));
  m.points.push_back(point("handle", {-Lh * 0.5, 0}, M_PI / 2, d + 0.014, "the handle"));
  m.points.push_back(point("head", {hl / 2, 0}, M_PI / 2, hw + 0.014, "across the bristle block: the wide part"));
  return finish(m);
}

ObjectModel key(const std::string& id, Rng& rng) {
  const double rb = rng.uniform(0.014, 0.019), ry = rb * rng.uniform(0.8, 0.95);
  const double sw = rng.uniform(0.007, 0.01), Ls = rng.uniform(0.04, 0.06), H = 0.008;
  ObjectModel m{id, "key", {}, {}};
  const Appearance metal = solid(rng.bernoulli(0.5) ? kBrass : kMetal, rng);
  m.parts.push_back(part("bow", ellipse(0, 0, rb, ry, 18), ProfileKind::Prism, 0, H, 1500, 0.4, false,
                         rng.bernoulli(0.5) ? metal : look(rng, 0.3)));
  const double sx = rb * 0.8;
  m.parts.push_back(part("shaft", rect(sx, -sw / 2, sx + Ls, sw / 2), ProfileKind::Prism, 0, H * 0.8, 1500, 0.4, false, metal));
  const int teeth = int(rng.integer(2, 3));
  for (int k = 0; k < teeth; ++k) {
    const double x = sx + Ls * (0.6 + 0.13 * k), tw = 0.004, th = rng.uniform(0.003, 0.006);
    m.parts.push_back(part("tooth_" + std::to_string(k), rect(x, -sw / 2 - th, x + tw, -sw / 2 + 0.001), ProfileKind::Prism,
                           0, H * 0.8, 1500, 0.4, false, metal));
  }
  m.points.push_back(point("bow", {0, 0}, M_PI / 2, 2 * ry + 0.014, "the bow: the wide end"));
  m.points.push_back(point("shaft", {sx + Ls * 0.3, 0}, M_PI / 2, sw + 0.014, "the shaft, clear of the teeth"));
  return finish(m);
}

ObjectModel fryingPan(const std::string& id, Rng& rng) {
  constexpr int kRim = 12;
  const double R = rng.uniform(0.05, 0.065), t = rng.uniform(0.006, 0.009), Hr = rng.uniform(0.025, 0.035);
  const double hw = rng.uniform(0.018, 0.024), Lh = rng.uniform(0.08, 0.11);
  ObjectModel m{id, "frying_pan", {}, {}};
  const Appearance outside = look(rng, 0.2), inside = solid({60, 60, 65}, rng);
  m.parts.push_back(part("floor", ellipse(0, 0, R - t + 0.0005, R - t + 0.0005, 24), ProfileKind::Prism, 0, 0.006, 1500,
                         0.5, false, inside));
  for (int k = 0; k < kRim; ++k)
    m.parts.push_back(part("rim_" + std::to_string(k), annulusSegment({0, 0}, R - t, R, k, kRim), ProfileKind::Prism, 0,
                           Hr, 1500, 0.5, false, outside));
  m.parts.push_back(part("handle", rect(R - 0.002, -hw / 2, R + Lh, hw / 2), ProfileKind::Prism, Hr - 0.014, 0.012, 700,
                         0.6, false, rng.bernoulli(0.5) ? solid(kWood, rng) : look(rng, 0.3)));
  m.points.push_back(point("handle", {R + Lh * 0.55, 0}, M_PI / 2, hw + 0.014, "the handle"));
  const double a = 2 * M_PI * 5.5 / kRim;  // the rim segment across from the handle
  m.points.push_back(point("rim_5", (R - t / 2) * std::cos(M_PI / kRim) * V2(std::cos(a), std::sin(a)), a, t + 0.02,
                           "the rim across from the handle, one finger inside"));
  return finish(m);
}

ObjectModel remote(const std::string& id, Rng& rng) {
  const double L = rng.uniform(0.12, 0.17), W = rng.uniform(0.038, 0.05), H = rng.uniform(0.016, 0.022);
  ObjectModel m{id, "remote", {}, {}};
  const Appearance body = rng.bernoulli(0.6) ? solid({40, 40, 45}, rng) : look(rng, 0.3);
  m.parts.push_back(part("body", capsule(0, 0, L, W, 6), ProfileKind::Prism, 0, H, 700, 0.6, false, body));
  const Appearance keys = look(rng, 0.0);
  const double bs = rng.uniform(0.007, 0.01);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 2; ++c) {
      const double x = -0.15 * L + r * (0.4 * L - bs) / 2, y = (c ? 1 : -1) * W * 0.22;
      m.parts.push_back(part("button_" + std::to_string(2 * r + c), rect(x, y - bs / 2, x + bs, y + bs / 2),
                             ProfileKind::Prism, H, 0.003, 700, 0.6, false, keys));
    }
  m.points.push_back(point("body", {-L * 0.35, 0}, M_PI / 2, W + 0.014, "the lower end, clear of the buttons"));
  m.points.push_back(point("body", {L * 0.38, 0}, M_PI / 2, W + 0.014, "the top end, above the buttons"));
  return finish(m);
}

ObjectModel scissors(const std::string& id, Rng& rng) {
  const double bw = rng.uniform(0.014, 0.02), Lb = rng.uniform(0.06, 0.09);
  const double hl = rng.uniform(0.035, 0.045), hr = rng.uniform(0.011, 0.015), ho = rng.uniform(0.012, 0.016);
  ObjectModel m{id, "scissors", {}, {}};
  const Appearance grip = look(rng, 0.3);
  m.parts.push_back(part("blades", taper(0, bw, Lb, 0.003), ProfileKind::Prism, 0, 0.005, 7800, 0.35, false, solid(kMetal, rng)));
  m.parts.push_back(part("neck", rect(-0.012, -0.008, 0.004, 0.008), ProfileKind::Prism, 0, 0.006, 900, 0.6, false, grip));
  m.parts.push_back(part("handle_upper", ellipse(-hl / 2 - 0.006, ho, hl / 2, hr, 16), ProfileKind::Prism, 0, 0.008, 900,
                         0.6, false, grip));
  m.parts.push_back(part("handle_lower", ellipse(-hl / 2 - 0.006, -ho, hl / 2, hr, 16), ProfileKind::Prism, 0, 0.008, 900,
                         0.6, false, grip));
  m.parts.push_back(part("pivot", ellipse(0, 0, 0.005, 0.005, 10), ProfileKind::Prism, 0, 0.009, 7800, 0.35, false,
                         solid(kMetal, rng)));
  const double bx = Lb * 0.35, bwx = bw + (0.003 - bw) * 0.35;
  m.points.push_back(point("blades", {bx, 0}, M_PI / 2, bwx + 0.014, "the closed blades, near the pivot"));
  m.points.push_back(point("handle_upper", {-hl / 2 - 0.006, ho}, M_PI / 2, 2 * hr + 0.014, "one finger loop"));
  return finish(m);
}

// ---- validation families --------------------------------------------------------------------

ObjectModel tHandle(const std::string& id, Rng& rng) {
  const double Lb = rng.uniform(0.08, 0.11), bw = rng.uniform(0.02, 0.026);
  const double sw = rng.uniform(0.014, 0.02), Ls = rng.uniform(0.06, 0.09);
  ObjectModel m{id, "t_handle", {}, {}};
  const Appearance a = look(rng, 0.4);
  m.parts.push_back(part("bar", rect(-Lb / 2, -bw / 2, Lb / 2, bw / 2), ProfileKind::Prism, 0, 0.025, 700, 0.6, false, a));
  m.parts.push_back(part("stem", rect(-sw / 2, -Ls, sw / 2, -bw / 2 + 0.002), ProfileKind::Prism, 0, 0.02, 700, 0.6, false,
                         rng.bernoulli(0.5) ? a : look(rng, 0.4)));
  m.points.push_back(point("bar", {Lb * 0.3, 0}, M_PI / 2, bw + 0.014, "one side of the crossbar"));
  m.points.push_back(point("stem", {0, -Ls * 0.6}, 0, sw + 0.014, "the stem"));
  return finish(m);
}

ObjectModel horseshoe(const std::string& id, Rng& rng) {
  const double S = rng.uniform(0.06, 0.08), t = rng.uniform(0.016, 0.022), La = rng.uniform(0.04, 0.06);
  const double H = rng.uniform(0.015, 0.025);
  ObjectModel m{id, "horseshoe", {}, {}};
  const Appearance a = look(rng, 0.4);
  m.parts.push_back(part("base", rect(0, -S / 2, t, S / 2), ProfileKind::Prism, 0, H, 900, 0.6, false, a));
  m.parts.push_back(part("arm_upper", rect(t, S / 2 - t, t + La, S / 2), ProfileKind::Prism, 0, H, 900, 0.6, false, a));
  m.parts.push_back(part("arm_lower", rect(t, -S / 2, t + La, -S / 2 + t), ProfileKind::Prism, 0, H, 900, 0.6, false, a));
  m.points.push_back(point("base", {t / 2, 0}, 0, t + 0.014, "the closed side"));
  m.points.push_back(point("arm_upper", {t + La * 0.6, S / 2 - t / 2}, M_PI / 2, t + 0.014, "one arm"));
  return finish(m);
}

ObjectModel tripod(const std::string& id, Rng& rng) {
  const double La = rng.uniform(0.05, 0.07), w = rng.uniform(0.018, 0.026), H = rng.uniform(0.015, 0.025);
  ObjectModel m{id, "tripod", {}, {}};
  const Appearance a = look(rng, 0.5);
  m.parts.push_back(part("hub", ellipse(0, 0, w * 0.8, w * 0.8, 12), ProfileKind::Prism, 0, H, 600, 0.6, false, a));
  for (int k = 0; k < 3; ++k)
    m.parts.push_back(part("arm_" + std::to_string(k), turned(rect(0, -w / 2, La, w / 2), 2 * M_PI * k / 3),
                           ProfileKind::Prism, 0, H, 600, 0.6, false, a));
  m.points.push_back(point("arm_0", {La * 0.65, 0}, M_PI / 2, w + 0.014, "an arm, across it"));
  m.points.back().symmetry_order = 3;
  return finish(m);
}

ObjectModel pliers(const std::string& id, Rng& rng) {
  const double jw = rng.uniform(0.016, 0.022), Lj = rng.uniform(0.03, 0.045);
  const double hw = rng.uniform(0.012, 0.016), Lh = rng.uniform(0.08, 0.11), a = rng.uniform(0.2, 0.3);
  ObjectModel m{id, "pliers", {}, {}};
  const Appearance grip = look(rng, 0.3);
  m.parts.push_back(part("jaw", taper(0.004, jw, 0.004 + Lj, 0.006), ProfileKind::Prism, 0, 0.01, 7800, 0.35, false,
                         solid(kMetal, rng)));
  m.parts.push_back(part("pivot", ellipse(0, 0, 0.01, 0.01, 12), ProfileKind::Prism, 0, 0.012, 7800, 0.35, false,
                         solid(kMetal, rng)));
  m.parts.push_back(part("handle_upper", turned(rect(-Lh, -hw / 2, 0, hw / 2), -a), ProfileKind::Prism, 0, 0.01, 900, 0.6,
                         false, grip));
  m.parts.push_back(part("handle_lower", turned(rect(-Lh, -hw / 2, 0, hw / 2), a), ProfileKind::Prism, 0, 0.01, 900, 0.6,
                         false, grip));
  const double jx = 0.004 + Lj * 0.35;
  m.points.push_back(point("jaw", {jx, 0}, M_PI / 2, jw + (0.006 - jw) * 0.35 + 0.014, "the closed jaw"));
  const V2 h = Eigen::Rotation2Dd(-a) * V2(-Lh * 0.6, 0);
  m.points.push_back(point("handle_upper", h, M_PI / 2 - a, hw + 0.014, "one handle"));
  return finish(m);
}

}  // namespace

const std::vector<Family>& heldOutFamilies() {
  static const std::vector<Family> all = {
      {"t_handle", "a crossbar or the stem", tHandle, FamilyGroup::HeldOutValidation},
      {"horseshoe", "a U: the closed side or an arm", horseshoe, FamilyGroup::HeldOutValidation},
      {"tripod", "three equal arms (turned thrice)", tripod, FamilyGroup::HeldOutValidation},
      {"pliers", "the jaw or one of two diverging handles", pliers, FamilyGroup::HeldOutValidation},
      {"dumbbell", "the bar or a weight; end for end the same", dumbbell, FamilyGroup::HeldOutTest},
      {"wrench", "handle, a jaw prong or the round ring end", wrench, FamilyGroup::HeldOutTest},
      {"l_bracket", "either leg of an L", lBracket, FamilyGroup::HeldOutTest},
      {"cross", "four equal arms (turned four times)", cross, FamilyGroup::HeldOutTest},
      {"ring", "a ring: one finger inside (turned eight times)", ring, FamilyGroup::HeldOutTest},
      {"star", "five equal arms", star, FamilyGroup::HeldOutTest},
      {"banana", "a curve: the middle or an end", banana, FamilyGroup::HeldOutTest},
      {"brush", "the handle or the wide bristle block", brush, FamilyGroup::HeldOutTest},
      {"key", "the wide bow or the thin shaft", key, FamilyGroup::HeldOutTest},
      {"frying_pan", "the handle or the rim across from it", fryingPan, FamilyGroup::HeldOutTest},
      {"remote", "either end, clear of the buttons", remote, FamilyGroup::HeldOutTest},
      {"scissors", "the blades or a finger loop", scissors, FamilyGroup::HeldOutTest},
  };
  return all;
}

}  // namespace fewgrasp::world
