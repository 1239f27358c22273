#include "fewgrasp/physics/mjcf_scene.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace fewgrasp::physics {

namespace {

using V2 = Eigen::Vector2d;

// Height fractions of the stacked cross-sections of a curved part (denser near the top, where
// the outline shrinks fastest). Few: a convex mesh's collision cost grows with its vertices.
constexpr double kCurvedLayers[] = {0.0, 0.4, 0.7, 0.9, 1.0};
constexpr double kHandMassKg = 1.0, kFingerMassKg = 0.1, kPalmHeightM = 0.02;

double cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool isConvex(const std::vector<V2>& o) {
  const std::size_t n = o.size();
  for (std::size_t i = 0; i < n; ++i)
    if (cross(o[(i + 1) % n] - o[i], o[(i + 2) % n] - o[(i + 1) % n]) < -1e-12) return false;
  return true;
}

// A rectangle (four right angles): its centre, half sizes and the direction of its first edge.
bool asRectangle(const std::vector<V2>& o, V2& centre, V2& half, double& angle) {
  if (o.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const V2 a = o[(i + 1) % 4] - o[i], b = o[(i + 2) % 4] - o[(i + 1) % 4];
    if (std::abs(a.dot(b)) > 1e-9 * std::max(1e-12, a.norm() * b.norm()) * 1e3) return false;
  }
  centre = (o[0] + o[1] + o[2] + o[3]) / 4;
  half = {(o[1] - o[0]).norm() / 2, (o[2] - o[1]).norm() / 2};
  angle = std::atan2(o[1].y() - o[0].y(), o[1].x() - o[0].x());
  return half.x() > 0 && half.y() > 0;
}

// Ear clipping of a simple counter-clockwise polygon into triangles.
std::vector<std::vector<V2>> triangles(std::vector<V2> poly) {
  std::vector<std::vector<V2>> out;
  auto inside = [](const V2& p, const V2& a, const V2& b, const V2& c) {
    return cross(b - a, p - a) > 0 && cross(c - b, p - b) > 0 && cross(a - c, p - c) > 0;
  };
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const V2 &a = poly[(i + n - 1) % n], &b = poly[i], &c = poly[(i + 1) % n];
      if (cross(b - a, c - b) <= 1e-14) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k)
        if (k != i && k != (i + 1) % n && k != (i + n - 1) % n && inside(poly[k], a, b, c)) empty = false;
      if (!empty) continue;
      out.push_back({a, b, c});
      poly.erase(poly.begin() + long(i));
      clipped = true;
    }
    if (!clipped) break;  // not simple: keep what is left as one (hull) piece
  }
  out.push_back(poly);
  return out;
}

double polygonArea(const std::vector<V2>& o) {
  double a = 0;
  for (std::size_t i = 0; i < o.size(); ++i) a += cross(o[i], o[(i + 1) % o.size()]);
  return std::abs(a) / 2;
}

// Vertex v of the part's outline at height fraction f, shrunk as Part::crossSection does.
V2 shrunk(const world::Part& p, const V2& centroid, const V2& v, double f) {
  const double s = std::sqrt(std::max(0.0, 1.0 - f * f));
  if (p.profile.kind == world::ProfileKind::Dome) return centroid + s * (v - centroid);
  return {v.x(), centroid.y() + s * (v.y() - centroid.y())};
}

std::string meshVertices(const world::Part& p, const std::vector<V2>& piece) {
  const V2 c = p.centroid();
  const double z0 = p.profile.bottom_m, h = p.profile.height_m;
  std::vector<Eigen::Vector3d> pts;
  auto add = [&](const V2& q, double z) {
    const Eigen::Vector3d v(q.x(), q.y(), z);
    for (const auto& e : pts)
      if ((e - v).norm() < 1e-7) return;
    pts.push_back(v);
  };
  if (p.profile.kind == world::ProfileKind::Prism) {
    for (double f : {0.0, 1.0})
      for (const auto& v : piece) add(v, z0 + f * h);
  } else {
    for (double f : kCurvedLayers)
      for (const auto& v : piece) add(shrunk(p, c, v, f), z0 + f * h);
  }
  std::string s;
  for (const auto& v : pts) s += fmt::format("{:.7g} {:.7g} {:.7g} ", v.x(), v.y(), v.z());
  return s;
}

std::string quatOfYaw(double yaw) { return fmt::format("{:.9g} 0 0 {:.9g}", std::cos(yaw / 2), std::sin(yaw / 2)); }

}  // namespace

std::string sceneMjcf(const world::Scene& scene, const execution::GripperModel& g, const ContactSettings& c,
                      std::vector<PartGeoms>* parts_out, int room) {
  std::string assets, bodies;
  std::vector<PartGeoms> parts;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const world::PlacedObject& o = scene.objects[i];
    bodies += fmt::format("    <body name=\"obj{}\" pos=\"{:.9g} {:.9g} {:.9g}\" quat=\"{}\">\n      <freejoint/>\n", i,
                          o.pose.x, o.pose.y, o.pose.base_z, quatOfYaw(o.pose.yaw_rad));
    for (std::size_t k = 0; k < o.model->parts.size(); ++k) {
      const world::Part& p = o.model->parts[k];
      PartGeoms pg{int(i), int(k), {}};
      const std::string friction =
          fmt::format("{:.6g} {:.6g} 0.0001", p.friction, p.friction * c.torsional_per_friction_m);
      V2 centre, half;
      double angle = 0;
      if (p.profile.kind == world::ProfileKind::Prism && asRectangle(p.outline, centre, half, angle)) {
        const std::string name = fmt::format("obj{}_part{}_0", i, k);
        bodies += fmt::format(
            "      <geom name=\"{}\" type=\"box\" pos=\"{:.9g} {:.9g} {:.9g}\" quat=\"{}\" size=\"{:.9g} {:.9g} {:.9g}\" "
            "mass=\"{:.9g}\" friction=\"{}\"/>\n",
            name, centre.x(), centre.y(), p.profile.bottom_m + p.profile.height_m / 2, quatOfYaw(angle), half.x(),
            half.y(), p.profile.height_m / 2, p.mass(), friction);
        pg.geoms.push_back(name);
      } else {
        const auto pieces = isConvex(p.outline) ? std::vector<std::vector<V2>>{p.outline} : triangles(p.outline);
        double total_area = 0;
        for (const auto& piece : pieces) total_area += polygonArea(piece);
        for (std::size_t j = 0; j < pieces.size(); ++j) {
          const double share = total_area > 0 ? polygonArea(pieces[j]) / total_area : 1.0 / double(pieces.size());
          if (share <= 0) continue;
          const std::string name = fmt::format("obj{}_part{}_{}", i, k, j);
          assets += fmt::format("    <mesh name=\"{}\" vertex=\"{}\"/>\n", name, meshVertices(p, pieces[j]));
          bodies += fmt::format(
              "      <geom name=\"{}\" type=\"mesh\" mesh=\"{}\" condim=\"{}\" mass=\"{:.9g}\" friction=\"{}\"/>\n", name,
              name, c.mesh_condim, p.mass() * share, friction);
          pg.geoms.push_back(name);
        }
      }
      parts.push_back(std::move(pg));
    }
    bodies += "    </body>\n";
  }

  // The hand: palm above two fingers, the TCP (between the finger tips) at its origin.
  const double t = g.finger_thickness_m, fw = g.finger_width_m, fl = g.finger_length_m;
  const double half_stroke = g.stroke_m / 2;
  std::string hand = fmt::format(
      "    <body name=\"{0}\" pos=\"0 0 0.5\">\n"
      "      <joint name=\"{1}\" type=\"slide\" axis=\"0 0 1\"/>\n"
      "      <geom name=\"{2}\" type=\"box\" pos=\"0 0 {3:.9g}\" size=\"{4:.9g} {5:.9g} {6:.9g}\" mass=\"{7}\" "
      "friction=\"0 0 0\"/>\n",
      MjcfNames::hand, MjcfNames::lift_joint, MjcfNames::palm, fl + kPalmHeightM / 2, half_stroke + t,
      g.palm_width_m / 2, kPalmHeightM / 2, kHandMassKg);
  for (int side : {-1, 1}) {
    const char* name = side < 0 ? MjcfNames::finger_a : MjcfNames::finger_b;
    hand += fmt::format(
        "      <body name=\"{0}\">\n"
        "        <joint name=\"{0}\" type=\"slide\" axis=\"{1} 0 0\" limited=\"true\" range=\"0 {2:.9g}\"/>\n"
        "        <geom name=\"{0}\" type=\"box\" pos=\"{3:.9g} 0 {4:.9g}\" size=\"{5:.9g} {6:.9g} {4:.9g}\" mass=\"{7}\" "
        "friction=\"0 0 0\"/>\n"
        "      </body>\n",
        name, side, half_stroke, side * t / 2, fl / 2, t / 2, fw / 2, kFingerMassKg);
  }
  hand += "    </body>\n";

  // Room for the contacts of a grasp: each geom on the table or a neighbour (a box pair gives up
  // to 8 points, a mesh pair 1 to 4) and the hand's; up to 4 constraint rows each (condim 4).
  int geoms = 0;
  for (const auto& pg : parts) geoms += int(pg.geoms.size());
  const int ncon = std::max(1, room) * (40 + 4 * geoms);
  std::string xml = fmt::format(
      "<mujoco model=\"fewgrasp_scene\">\n"
      "  <compiler angle=\"radian\" boundmass=\"1e-6\" boundinertia=\"1e-10\"/>\n"
      "  <option timestep=\"{:.9g}\" cone=\"elliptic\" impratio=\"{:.9g}\" integrator=\"Euler\" jacobian=\"sparse\">\n"
      "    <flag multiccd=\"{}\"/>\n  </option>\n"
      "  <size nconmax=\"{}\" njmax=\"{}\"/>\n"
      "  <default>\n"
      "    <geom condim=\"{}\" solref=\"{:.9g} {:.9g}\" solimp=\"{:.9g} {:.9g} {:.9g}\"/>\n"
      "  </default>\n",
      c.timestep_s, c.impratio, c.multi_point_convex ? "enable" : "disable", ncon, 4 * ncon, c.condim, c.solref_timeconst_s, c.solref_damping_ratio, c.solimp_d0, c.solimp_dwidth,
      c.solimp_width_m);
  if (!assets.empty()) xml += "  <asset>\n" + assets + "  </asset>\n";
  xml += fmt::format("  <worldbody>\n    <geom name=\"{}\" type=\"plane\" size=\"3 3 0.1\" friction=\"{:.6g} {:.6g} 0.0001\"/>\n",
                     MjcfNames::table, c.table_friction, c.table_friction * c.torsional_per_friction_m);
  xml += bodies + hand + "  </worldbody>\n";
  xml += fmt::format("  <contact>\n    <exclude body1=\"{}\" body2=\"{}\"/>\n  </contact>\n", MjcfNames::finger_a,
                     MjcfNames::finger_b);
  // Position servos; gains, damping and force limits are set per grasp on the compiled model.
  xml += fmt::format(
      "  <actuator>\n"
      "    <position name=\"{0}\" joint=\"{0}\" kp=\"1\" forcelimited=\"true\" forcerange=\"-1 1\"/>\n"
      "    <position name=\"{1}\" joint=\"{1}\" kp=\"1\" forcelimited=\"true\" forcerange=\"-1 1\"/>\n"
      "    <position name=\"{2}\" joint=\"{2}\" kp=\"1\" forcelimited=\"true\" forcerange=\"-1 1\"/>\n"
      "  </actuator>\n</mujoco>\n",
      MjcfNames::lift_joint, MjcfNames::finger_a, MjcfNames::finger_b);
  if (parts_out) *parts_out = std::move(parts);
  return xml;
}

}  // namespace fewgrasp::physics
