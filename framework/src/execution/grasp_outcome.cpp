#include "fewgrasp/execution/grasp_outcome.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "fewgrasp/execution/object_geometry.h"

namespace fewgrasp::execution {

std::string toString(GraspStatus s) {
  switch (s) {
    case GraspStatus::Held: return "held";
    case GraspStatus::OpeningOutOfRange: return "opening_out_of_range";
    case GraspStatus::FingerCollision: return "finger_collision";
    case GraspStatus::TooNarrow: return "too_narrow";
    case GraspStatus::Missed: return "missed";
    case GraspStatus::TwoObjects: return "two_objects";
    case GraspStatus::Damaged: return "damaged";
    case GraspStatus::Slipped: return "slipped";
  }
  return "?";
}

double graspTipHeight(double surface_z, double finger_depth, double min_tip_z) {
  return std::max(min_tip_z, surface_z - std::min(surface_z / 2, finger_depth));
}

namespace {

constexpr double kStep = 0.0005;    // grasp-line scan resolution (m)
constexpr double kGravity = 9.81;

double mm(double m) { return m * 1000.0; }

struct LineHit {
  int object = -1;
  int part = -1;
  double s = 0;
};

// First material met walking along the grasp line from s0 towards s1 at height z.
LineHit firstMaterial(const world::Scene& scene, const Eigen::Vector2d& c, const Eigen::Vector2d& d, double z,
                      double s0, double s1) {
  const double dir = s1 >= s0 ? 1.0 : -1.0;
  const int n = int(std::floor(std::abs(s1 - s0) / kStep)) + 1;
  for (int k = 0; k < n; ++k) {
    const double s = s0 + dir * k * kStep;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      if (auto p = partAt(scene.objects[i], c + s * d, z)) {
        // Refine the contact between the last free sample and this one (to ~1 micrometre).
        double free = s - dir * kStep, hit = s;
        if (k == 0) return {int(i), *p, s};
        for (int it = 0; it < 10; ++it) {
          const double mid = (free + hit) / 2;
          (partAt(scene.objects[i], c + mid * d, z) ? hit : free) = mid;
        }
        return {int(i), *p, hit};
      }
  }
  return {};
}

// Highest surface (and its object) above the samples.
std::pair<double, int> highestAbove(const world::Scene& scene, const std::vector<Eigen::Vector2d>& samples) {
  double top = 0;
  int who = -1;
  for (const auto& p : samples)
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      if (auto t = topOf(scene.objects[i], p); t && *t > top) { top = *t; who = int(i); }
  return {top, who};
}

// Where a pad closing along `inward` * d (+1: it comes from -s) first meets object `o`'s
// material at height zq, searching from `start` at most `far` on; refined to a micrometre.
std::optional<double> padContact(const world::PlacedObject& o, const Eigen::Vector2d& c, const Eigen::Vector2d& d,
                                 double zq, double start, int inward, double far) {
  auto solid = [&](double at) { return partAt(o, c + at * d, zq).has_value(); };
  if (solid(start)) return start;
  for (int k = 1; k * kStep <= far; ++k) {
    const double at = start + inward * k * kStep;
    if (!solid(at)) continue;
    double free = at - inward * kStep, hit = at;
    for (int it = 0; it < 10; ++it) {
      const double mid = (free + hit) / 2;
      (solid(mid) ? hit : free) = mid;
    }
    return hit;
  }
  return std::nullopt;
}

// How far the flank of object `o` that a pad touches at s (at height z) recedes from that pad
// per unit height: tan of its normal's tilt above the squeeze direction (central difference
// over half a millimetre). 0 for a vertical wall, or one that overhangs; large where the tips
// are at the very top.
double flankSlope(const world::PlacedObject& o, const Eigen::Vector2d& c, const Eigen::Vector2d& d, double z, double s,
                  int inward) {
  constexpr double kHalf = 0.00025, kFar = 0.2;
  const double start = s - inward * kStep;
  const auto above = padContact(o, c, d, z + kHalf, start, inward, kFar);
  if (!above) return kFar / kHalf;
  const auto below = z - kHalf > 0 ? padContact(o, c, d, z - kHalf, start, inward, kFar) : std::nullopt;
  const double from = below ? *below : s, dz = below ? 2 * kHalf : kHalf;
  return std::max(0.0, inward * (*above - from)) / dz;
}

}  // namespace

GraspOutcome evaluateGrasp(const world::Scene& scene, const GripperModel& g, const InstanceGrasp& grasp) {
  g.validate();
  GraspOutcome out;
  const double w = grasp.width_m, z = grasp.position.z();
  const Eigen::Vector2d c = grasp.position.head<2>();
  const Eigen::Vector2d d(std::cos(grasp.yaw_rad), std::sin(grasp.yaw_rad));
  const Eigen::Vector2d n(-d.y(), d.x());
  auto idOf = [&](int i) { return i < 0 ? std::string("the table") : scene.objects[std::size_t(i)].model->id; };

  if (!(w > 0) || w > g.stroke_m + 1e-9) {
    out.status = GraspStatus::OpeningOutOfRange;
    out.reason = fmt::format("commanded opening {:.1f} mm is outside the gripper's (0, {:.1f}] mm", mm(w), mm(g.stroke_m));
    return out;
  }

  // The object being grasped: the material on the grasp line, at tip height, nearest the TCP.
  LineHit target;
  for (int k = 0; k * kStep <= w / 2 && target.object < 0; ++k)
    for (double s : {k * kStep, -k * kStep}) {
      for (std::size_t i = 0; i < scene.objects.size() && target.object < 0; ++i)
        if (auto p = partAt(scene.objects[i], c + s * d, z)) target = {int(i), *p, s};
      if (target.object >= 0) break;
    }

  // 1. Descent: the table, the palm, then each finger.
  if (z < -1e-9) {
    out.status = GraspStatus::FingerCollision;
    out.object = target.object;
    out.reason = fmt::format("the finger tips were sent {:.1f} mm below the table top", mm(-z));
    return out;
  }
  const double palm_bottom = z + g.finger_length_m;
  const auto [palm_top, palm_hit] =
      highestAbove(scene, rectangleSamples(c, d, w + 2 * g.finger_thickness_m, g.palm_width_m, 9, 7));
  if (palm_top > palm_bottom + g.contact_tolerance_m) {
    out.status = GraspStatus::FingerCollision;
    out.object = target.object;
    out.obstacle = palm_hit;
    out.reason = fmt::format("the palm hits {} ({:.0f} mm high) before the finger tips reach {:.0f} mm",
                             idOf(palm_hit), mm(palm_top), mm(z));
    return out;
  }
  std::optional<GraspOutcome> narrow;
  for (int side : {-1, 1}) {
    const Eigen::Vector2d fc = c + side * (w / 2 + g.finger_thickness_m / 2) * d;
    const auto [top, hit] = highestAbove(scene, rectangleSamples(fc, d, g.finger_thickness_m, g.finger_width_m, 5, 7));
    if (top <= z + g.contact_tolerance_m) continue;
    if (hit == target.object) {
      if (narrow) continue;
      GraspOutcome o;
      o.status = GraspStatus::TooNarrow;
      o.object = hit;
      o.part = scene.objects[std::size_t(hit)].model->parts[std::size_t(target.part)].name;
      o.part_width_m = materialRun(scene.objects[std::size_t(hit)], c, d, z, target.s);
      o.reason = o.part_width_m < w
                     // The part on the grasp line fits; the finger's pad meets the object beside
                     // that line (a peg's wider knob next to its shaft).
                     ? fmt::format("a finger lands on {} ({:.0f} mm high) beside the grasp line: the {} there "
                                   "({:.0f} mm) fits the opening ({:.0f} mm), the object next to it does not",
                                   idOf(hit), mm(top), o.part, mm(o.part_width_m), mm(w))
                     : fmt::format("the opening ({:.0f} mm) is narrower than the {} of {} at the grasp line "
                                   "({:.0f} mm): a finger lands on it",
                                   mm(w), o.part, idOf(hit), mm(o.part_width_m));
      narrow = o;
      continue;
    }
    out.status = GraspStatus::FingerCollision;
    out.object = target.object;
    out.obstacle = hit;
    out.reason = fmt::format("the {} finger lands on {} ({:.0f} mm high; finger tips at {:.0f} mm)",
                             side < 0 ? "first" : "second", idOf(hit), mm(top), mm(z));
    return out;
  }
  if (narrow) return *narrow;

  // 2. Closing: each finger stops at the first material it meets.
  if (target.object < 0) {
    out.status = GraspStatus::Missed;
    out.reason = fmt::format("the fingers closed on nothing ({:.0f} mm opening, tips {:.0f} mm above the table)",
                             mm(w), mm(z));
    return out;
  }
  const LineHit a = firstMaterial(scene, c, d, z, -w / 2, w / 2);
  const LineHit b = firstMaterial(scene, c, d, z, w / 2, -w / 2);
  if (a.object < 0 || b.object < 0) {
    // The scan from the centre met material that the closing scans, on their own grid, do
    // not: a sliver thinner than the scan step at tip height (the top of a dome). Nothing
    // there for the pads to hold.
    out.status = GraspStatus::Missed;
    out.object = target.object;
    out.reason = fmt::format("the fingers closed on a sliver of {} thinner than {:.1f} mm at tip height {:.0f} mm",
                             idOf(target.object), mm(kStep), mm(z));
    return out;
  }
  if (a.object != b.object) {
    out.status = GraspStatus::TwoObjects;
    out.object = target.object;
    out.obstacle = a.object == target.object ? b.object : a.object;
    out.reason = fmt::format("the fingers closed on two objects at once: {} and {}", idOf(a.object), idOf(b.object));
    return out;
  }
  const world::PlacedObject& obj = scene.objects[std::size_t(a.object)];
  const world::Part& pa = obj.model->parts[std::size_t(a.part)];
  const world::Part& pb = obj.model->parts[std::size_t(b.part)];
  out.object = a.object;
  out.part = pa.name == pb.name ? pa.name : pa.name + "+" + pb.name;
  out.part_width_m = b.s - a.s;
  out.centring_offset_m = (a.s + b.s) / 2;

  // 3. Squeezing a fragile part breaks it.
  if (pa.fragile || pb.fragile) {
    out.status = GraspStatus::Damaged;
    out.reason = fmt::format("squeezed the fragile {} of {}", pa.fragile ? pa.name : pb.name, obj.model->id);
    return out;
  }

  // 4. Lifting. Each pad's bottom edge presses the part where its flank is at tip height; a
  // flank that slopes inwards going up (a dome, a lying cylinder above its widest section) turns
  // part of the squeeze downwards. Rigid Coulomb contact: a pad squeezing with P on a flank whose
  // normal is tilted theta above the squeeze direction holds at most P * tan(atan(mu) - theta)
  // upwards (negative: it pushes the part down out of the pads). On a vertical wall that is
  // mu * P, the model's friction.
  const double slope_a = flankSlope(obj, c, d, z, a.s, +1), slope_b = flankSlope(obj, c, d, z, b.s, -1);
  const double theta_a = std::atan(slope_a), theta_b = std::atan(slope_b);
  const double lift_a = std::tan(std::atan(pa.friction) - theta_a), lift_b = std::tan(std::atan(pb.friction) - theta_b);
  out.flank_deg = std::max(theta_a, theta_b) * 180.0 / M_PI;
  const double mass = obj.model->mass();
  const Eigen::Vector2d com = obj.pose.toRobot(obj.model->centreOfMass()).head<2>();
  const double lever = std::abs((com - c).dot(n));
  out.weight_torque_nm = mass * kGravity * lever;
  out.friction_torque_nm = (std::max(0.0, lift_a) + std::max(0.0, lift_b)) * g.grip_force_n * g.pad_torsion_radius_m;
  if (lift_a + lift_b <= 0) {
    const bool a_steeper = theta_a - std::atan(pa.friction) >= theta_b - std::atan(pb.friction);
    out.status = GraspStatus::Slipped;
    out.reason = fmt::format("the flank of the {} of {} at the pads slopes {:.0f} degrees, steeper than the friction "
                             "angle {:.0f} degrees: the squeeze pushes it down out of the pads",
                             a_steeper ? pa.name : pb.name, obj.model->id,
                             (a_steeper ? theta_a : theta_b) * 180.0 / M_PI,
                             std::atan(a_steeper ? pa.friction : pb.friction) * 180.0 / M_PI);
    return out;
  }
  const double lift_force = (lift_a + lift_b) * g.grip_force_n;
  if (mass * kGravity > lift_force) {
    out.status = GraspStatus::Slipped;
    out.reason = fmt::format("{} ({:.2f} kg) is heavier than the pads' friction holds ({:.1f} N)", obj.model->id, mass,
                             lift_force);
    return out;
  }
  if (out.weight_torque_nm > out.friction_torque_nm) {
    out.status = GraspStatus::Slipped;
    out.reason = fmt::format("{} ({:.2f} kg) has its centre of mass {:.0f} mm from the grasp line: {:.2f} N*m twists "
                             "it out of the pads, which hold {:.2f} N*m",
                             obj.model->id, mass, mm(lever), out.weight_torque_nm, out.friction_torque_nm);
    return out;
  }
  out.status = GraspStatus::Held;
  out.reason = fmt::format("held {} by the {} ({:.0f} mm wide at the grasp line)", obj.model->id, out.part,
                           mm(out.part_width_m));
  return out;
}

}  // namespace fewgrasp::execution
