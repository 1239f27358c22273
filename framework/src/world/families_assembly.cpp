// Procedural part assemblies for meta-training: a body with one to three arms, knobs or
// handles attached at random sides and angles, and a designated point on every part that a
// parallel gripper can hold. The task plan draws one of those points, so which part is "the"
// grasp is the demonstration's choice: no prior learnt from household objects can solve the
// task, only following the support images can. Parts share one look half of the time, so the
// colour does not give the part away either.
#include <algorithm>
#include <array>
#include <cmath>

#include "family_builders.h"

namespace fewgrasp::world {
namespace {

using namespace builders;

// Whether no other part covers p (the designated part must be the one seen from above there).
bool uncovered(const ObjectModel& m, std::size_t own, const V2& p) {
  for (std::size_t i = 0; i < m.parts.size(); ++i)
    if (i != own && m.parts[i].topAt(p)) return false;
  return true;
}

ObjectModel assembly(const std::string& id, Rng& rng) {
  ObjectModel m{id, "assembly", {}, {}};
  const bool oneLook = rng.bernoulli(0.5);
  const Appearance shared = look(rng, 0.5);
  auto partLook = [&] { return oneLook ? shared : look(rng, 0.5); };

  // The body: a box, a rounded bar or an oval, lying along x.
  const int shape = int(rng.integer(0, 2));
  const double bl = rng.uniform(0.05, 0.11), bw = rng.uniform(0.026, std::min(0.06, bl * 0.7));
  const Outline body = shape == 0 ? rect(-bl / 2, -bw / 2, bl / 2, bw / 2)
                       : shape == 1 ? capsule(0, 0, bl, bw) : ellipse(0, 0, bl / 2, bw / 2, 20);
  const ProfileKind kind =
      rng.bernoulli(0.5) ? ProfileKind::Prism : (shape == 2 ? ProfileKind::Dome : ProfileKind::CylinderX);
  const double bh = kind == ProfileKind::CylinderX ? bw : rng.uniform(0.015, 0.04);
  m.parts.push_back(part("body", body, kind, 0, bh, 450, 0.6, false, partLook()));
  std::vector<DesignatedPoint> candidates;
  candidates.push_back(point("body", {0, 0}, M_PI / 2, bw + 0.014, "across the body"));

  // One to three appendages on different sides (+x, -x, +y, -y), each turned up to ~30 degrees.
  const std::array<double, 4> normals = {0, M_PI, M_PI / 2, -M_PI / 2};
  const auto sides = rng.permutation(4);
  const int count = int(rng.integer(1, 3));
  for (int k = 0; k < count; ++k) {
    const std::size_t side = sides[std::size_t(k)];
    const double la = rng.uniform(0.035, 0.07), wa = rng.uniform(0.012, std::min(0.03, la * 0.45));
    const double phi = normals[side] + rng.uniform(-0.5, 0.5);
    V2 attach = side < 2 ? V2((side == 0 ? 1 : -1) * (bl / 2 - 0.004), rng.uniform(-bw / 4, bw / 4))
                         : V2(rng.uniform(-bl / 3, bl / 3), (side == 2 ? 1 : -1) * (bw / 2 - 0.004));
    const bool knob = rng.bernoulli(0.25);
    const std::string name = (knob ? "knob_" : "arm_") + std::to_string(k);
    const Eigen::Rotation2Dd R(phi);
    if (knob) {
      // A round knob on a short neck: grasped at any angle.
      const double r = rng.uniform(0.011, 0.018);
      m.parts.push_back(part(name + "_neck", shifted(turned(rect(0, -0.005, la * 0.5, 0.005), phi), attach),
                             ProfileKind::Prism, 0, 0.008, 450, 0.6, false, partLook()));
      const V2 c = attach + R * V2(la * 0.5 + r * 0.8, 0);
      m.parts.push_back(part(name, ellipse(c.x(), c.y(), r, r, 16), ProfileKind::Dome, 0, 2 * r, 450, 0.6, false, partLook()));
      candidates.push_back(point(name, c, phi + M_PI / 2, 2 * r + 0.014, "the round knob, any angle", std::nullopt, true));
    } else {
      const double h = rng.uniform(0.008, std::max(0.009, bh * 0.9));
      m.parts.push_back(part(name, shifted(turned(rect(0, -wa / 2, la, wa / 2), phi), attach), ProfileKind::Prism, 0, h,
                             450, 0.6, false, partLook()));
      candidates.push_back(point(name, attach + R * V2(la * 0.65, 0), phi + M_PI / 2, wa + 0.014, "across an arm"));
    }
  }
  // Keep the points whose part is the one seen from above there (arms may cross each other).
  for (const auto& c : candidates) {
    const int pi = m.partIndex(c.part);
    if (uncovered(m, std::size_t(pi), c.position)) m.points.push_back(c);
  }
  return finish(m);
}

}  // namespace

const std::vector<Family>& assemblyFamilies() {
  static const std::vector<Family> all = {
      {"assembly", "random parts: the demonstration alone says which one", assembly, FamilyGroup::Assembly},
  };
  return all;
}

}  // namespace fewgrasp::world
