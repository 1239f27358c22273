#include "fewgrasp/execution/simulated_arm.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/object_geometry.h"
#include "fewgrasp/execution/standing.h"

namespace fewgrasp::execution {

std::string toString(UprightStatus s) {
  switch (s) {
    case UprightStatus::Standing: return "standing";
    case UprightStatus::UpsideDown: return "upside_down";
    case UprightStatus::Toppled: return "toppled";
  }
  return "?";
}

std::string toString(InsertStatus s) {
  switch (s) {
    case InsertStatus::Inserted: return "inserted";
    case InsertStatus::Jammed: return "jammed";
    case InsertStatus::Offset: return "off_hole";
    case InsertStatus::Tilted: return "tilted";
    case InsertStatus::Dropped: return "dropped";
  }
  return "?";
}

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Rotation by turn * 90 degrees about the horizontal unit axis d: R v = s (d x v) + d (d . v).
// With turn = +1 the direction z x d (left of the closing direction) goes to +z.
Eigen::Vector3d turned(const Eigen::Vector3d& v, const Eigen::Vector3d& d, int turn) {
  return double(turn) * d.cross(v) + d * d.dot(v);
}

// Robot-frame 3-D position, at grasp time, of an object-frame point on the object's axis
// (mid-height of the part it lies on).
Eigen::Vector3d pointOnAxis(const HeldObject& h, const Eigen::Vector2d& p) {
  double z = h.model->height() / 2;
  for (const auto& part : h.model->parts)
    if (part.topAt(p)) { z = part.profile.bottom_m + part.profile.height_m / 2; break; }
  return h.pose_at_grasp.toRobot(p, z);
}

Eigen::Vector3d closingAxis(const InstanceGrasp& g) { return {std::cos(g.yaw_rad), std::sin(g.yaw_rad), 0.0}; }

void checkTurn(int turn) {
  if (turn != 1 && turn != -1) throw UsageError("SimulatedArm: turn must be +1 or -1, got " + std::to_string(turn));
}

// The designated point with a second point (the head), or the first point.
const world::DesignatedPoint& headPoint(const world::ObjectModel& m) {
  for (const auto& p : m.points)
    if (p.second_point) return p;
  headAxis(m);  // throws with the object's name
  return m.points.front();
}

// Half the width across `axis` of the part under object-frame point p.
double halfWidthAcross(const world::ObjectModel& m, const Eigen::Vector2d& p, const Eigen::Vector2d& axis) {
  const Eigen::Vector2d v(-axis.y(), axis.x());
  auto covered = [&](const Eigen::Vector2d& q) {
    for (const auto& part : m.parts)
      if (part.topAt(q)) return true;
    return false;
  };
  double a = 0, b = 0;
  while (a < 0.2 && covered(p + (a + 2.5e-4) * v)) a += 2.5e-4;
  while (b < 0.2 && covered(p - (b + 2.5e-4) * v)) b += 2.5e-4;
  return (a + b) / 2;
}

// Free radius around object-frame point p: the nearest material in 36 directions.
double freeRadius(const world::ObjectModel& m, const Eigen::Vector2d& p) {
  double best = 0.2;
  for (int k = 0; k < 36; ++k) {
    const Eigen::Vector2d dir(std::cos(k * M_PI / 18), std::sin(k * M_PI / 18));
    for (double s = 0; s < best; s += 2.5e-4) {
      bool hit = false;
      for (const auto& part : m.parts) hit = hit || part.topAt(p + s * dir).has_value();
      if (hit) { best = s; break; }
    }
  }
  return best;
}

}  // namespace

Eigen::Vector3d turnAboutClosingAxis(const Eigen::Vector3d& v, double closing_yaw_rad, int turn) {
  checkTurn(turn);
  return turned(v, {std::cos(closing_yaw_rad), std::sin(closing_yaw_rad), 0.0}, turn);
}

void InsertSearch::validate() const {
  auto need = [](bool ok, const char* field, double v, const char* expected) {
    if (!ok) throw UsageError(fmt::format("InsertSearch: {} = {}; expected {}", field, v, expected));
  };
  need(std::isfinite(contact_force_n) && contact_force_n > 0, "contact_force_n", contact_force_n, "a positive force");
  need(std::isfinite(spiral_pitch_m) && spiral_pitch_m > 0, "spiral_pitch_m", spiral_pitch_m, "a positive pitch");
  need(std::isfinite(speed_m_s) && speed_m_s > 0, "speed_m_s", speed_m_s, "a positive speed");
  need(std::isfinite(max_time_s) && max_time_s >= 0, "max_time_s", max_time_s, "a time >= 0");
  need(std::isfinite(max_radius_m) && max_radius_m >= 0, "max_radius_m", max_radius_m, "a radius >= 0");
}

SimulatedArm::SimulatedArm(GripperModel gripper) : SimulatedArm(gripper, nullptr) {}

SimulatedArm::SimulatedArm(GripperModel gripper, std::shared_ptr<GraspEvaluator> evaluator)
    : gripper_(gripper), evaluator_(evaluator ? std::move(evaluator) : std::make_shared<RuleGraspEvaluator>()) {
  gripper_.validate();
}

GraspOutcome SimulatedArm::preview(const world::Scene& scene, const InstanceGrasp& g) const {
  return evaluator_->evaluate(scene, gripper_, g);
}

const HeldObject& SimulatedArm::held() const {
  if (!held_) throw UsageError("SimulatedArm::held: the gripper holds nothing");
  return *held_;
}

GraspOutcome SimulatedArm::grasp(world::Scene& scene, const InstanceGrasp& g) {
  if (held_) throw UsageError("SimulatedArm::grasp: already holding " + held_->model->id);
  GraspOutcome o = evaluator_->evaluate(scene, gripper_, g);
  if (o.held()) {
    const auto& obj = scene.objects[std::size_t(o.object)];
    // The fingers close symmetrically: the object is pushed until its grasped section is
    // centred between them, so in the hand it sits as if it had lain centred under the TCP.
    world::Pose2 centred = obj.pose;
    centred.x -= o.centring_offset_m * std::cos(g.yaw_rad);
    centred.y -= o.centring_offset_m * std::sin(g.yaw_rad);
    held_ = HeldObject{obj.model, centred, g, o.part};
    scene.remove(std::size_t(o.object));
  }
  return o;
}

PlaceResult SimulatedArm::place(world::Scene& scene, const Eigen::Vector2d& tcp_xy, double yaw_rad) {
  const HeldObject h = held();
  // The object keeps its pose relative to the gripper: T_obj' = T_tcp' * T_tcp^-1 * T_obj.
  const double dyaw = yaw_rad - h.grasp.yaw_rad;
  const Eigen::Vector2d rel(h.pose_at_grasp.x - h.grasp.position.x(), h.pose_at_grasp.y - h.grasp.position.y());
  const Eigen::Vector2d moved = tcp_xy + Eigen::Rotation2Dd(dyaw) * rel;
  held_.reset();
  return dropObject(scene, h.model, moved.x(), moved.y(), h.pose_at_grasp.yaw_rad + dyaw);
}

Eigen::Vector3d SimulatedArm::turnedOffset(const Eigen::Vector2d& object_point, int turn) const {
  checkTurn(turn);
  const HeldObject& h = held();
  return turned(pointOnAxis(h, object_point) - h.grasp.position, closingAxis(h.grasp), turn);
}

UprightResult SimulatedArm::placeUpright(world::Scene& scene, const Eigen::Vector2d& tcp_xy, int turn,
                                         double tolerance_deg) {
  checkTurn(turn);
  const HeldObject h = held();
  const Eigen::Vector2d u_obj = headAxis(*h.model);
  const Eigen::Vector2d u2 = h.pose_at_grasp.direction(std::atan2(u_obj.y(), u_obj.x()));
  const Eigen::Vector3d up = turned({u2.x(), u2.y(), 0.0}, closingAxis(h.grasp), turn);
  UprightResult r;
  r.tilt_deg = std::acos(std::clamp(up.z(), -1.0, 1.0)) * kRadToDeg;
  if (r.tilt_deg > tolerance_deg && r.tilt_deg < 180.0 - tolerance_deg) {
    r.status = UprightStatus::Toppled;
    r.placed = place(scene, tcp_xy, h.grasp.yaw_rad);
    r.reason = fmt::format("{} was set down {:.0f} degrees from upright (at most {:.0f} stand) and fell over",
                           h.model->id, r.tilt_deg, tolerance_deg);
    return r;
  }
  // It stands on whichever end is down: the point of its axis furthest along -up.
  const bool head_up = r.tilt_deg <= tolerance_deg;
  const world::DesignatedPoint& hp = headPoint(*h.model);
  double lo = 1e9, hi = -1e9;
  for (const auto& part : h.model->parts)
    for (const auto& v : part.outline) { lo = std::min(lo, v.dot(u_obj)); hi = std::max(hi, v.dot(u_obj)); }
  const double t0 = hp.position.dot(u_obj);
  const Eigen::Vector2d end = hp.position + ((head_up ? lo : hi) - t0) * u_obj;
  const Eigen::Vector3d off = turned(pointOnAxis(h, end) - h.grasp.position, closingAxis(h.grasp), turn);
  held_.reset();
  r.placed = dropObject(scene, standingModel(*h.model, head_up ? u_obj : Eigen::Vector2d(-u_obj)),
                        tcp_xy.x() + off.x(), tcp_xy.y() + off.y(), 0.0);
  r.status = head_up ? UprightStatus::Standing : UprightStatus::UpsideDown;
  r.reason = head_up ? fmt::format("{} stands {:.0f} degrees from upright", h.model->id, r.tilt_deg)
                     : fmt::format("{} stands on its head ({:.0f} degrees from upright)", h.model->id, r.tilt_deg);
  return r;
}

InsertResult SimulatedArm::insert(world::Scene& scene, std::size_t hole, const Eigen::Vector2d& tcp_xy, int turn,
                                  const InsertTolerance& tol) {
  InsertSearch single_push;
  single_push.max_time_s = 0;
  return insert(scene, hole, tcp_xy, turn, tol, single_push);
}

InsertResult SimulatedArm::insert(world::Scene& scene, std::size_t hole, const Eigen::Vector2d& tcp_xy, int turn,
                                  const InsertTolerance& tol, const InsertSearch& search) {
  checkTurn(turn);
  search.validate();
  const HeldObject h = held();
  if (hole >= scene.objects.size())
    throw UsageError("SimulatedArm::insert: hole object " + std::to_string(hole) + " but the scene has " +
                     std::to_string(scene.objects.size()) + " objects");
  const auto& block = scene.objects[hole];
  const world::DesignatedPoint& hole_point = headPoint(*block.model);
  const Eigen::Vector2d hole_xy = block.pose.toRobot(*hole_point.second_point).head<2>();

  const Eigen::Vector2d u_obj = headAxis(*h.model);  // towards the tip (p2)
  const world::DesignatedPoint& peg_point = headPoint(*h.model);
  const Eigen::Vector3d tip = turnedOffset(*peg_point.second_point, turn);
  const Eigen::Vector2d u2 = h.pose_at_grasp.direction(std::atan2(u_obj.y(), u_obj.x()));
  const Eigen::Vector3d axis = turned({u2.x(), u2.y(), 0.0}, closingAxis(h.grasp), turn);

  InsertResult r;
  r.tilt_deg = std::acos(std::clamp(-axis.z(), -1.0, 1.0)) * kRadToDeg;
  const Eigen::Vector2d landed = tcp_xy + tip.head<2>();
  r.contact_error_m = (landed - hole_xy).norm();
  r.position_error_m = r.contact_error_m;
  r.peg_radius_m = halfWidthAcross(*h.model, *peg_point.second_point, u_obj);
  r.hole_radius_m = freeRadius(*block.model, *hole_point.second_point);
  // Pushed along its axis, the peg is held by the pads' friction alone.
  double friction = 1.0;
  for (const auto& part : h.model->parts)
    if (part.name == h.part) friction = part.friction;
  r.axial_hold_n = 2 * friction * gripper_.grip_force_n;
  const double weight_n = h.model->mass() * 9.81;
  const double capture = std::min(tol.position_m, r.hole_radius_m);
  auto liesWhereItCameDown = [&] { r.placed = place(scene, tcp_xy, h.grasp.yaw_rad); };

  if (search.contact_force_n + weight_n > r.axial_hold_n) {
    r.status = InsertStatus::Dropped;
    r.reason = fmt::format("on contact the peg was pushed out of the fingers ({:.1f} N of contact and weight, the "
                           "pads hold {:.1f} N along it)", search.contact_force_n + weight_n, r.axial_hold_n);
    liesWhereItCameDown();
    return r;
  }
  if (r.tilt_deg > tol.angle_deg) {
    r.status = InsertStatus::Tilted;
    r.reason = fmt::format("the peg came down {:.1f} degrees from vertical (at most {:.1f})", r.tilt_deg, tol.angle_deg);
    liesWhereItCameDown();
    return r;
  }
  // The search: pressed on the surface, the tip slides along r = pitch * angle / 2 pi round
  // where it came down, until it is within the mouth's capture of the hole's centre.
  bool found = r.contact_error_m <= capture;
  Eigen::Vector2d at = landed;
  if (!found && search.max_time_s > 0) {
    constexpr double kStep = 2.5e-4;  // along the path
    const double b = search.spiral_pitch_m / (2 * M_PI);
    double angle = 0, radius = 0;
    while (!found) {
      // Advance about kStep along the path: d(angle) = step / sqrt(r^2 + b^2).
      angle += kStep / std::sqrt(radius * radius + b * b);
      radius = b * angle;
      if (radius > search.max_radius_m) break;
      const Eigen::Vector2d next = landed + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const double t = (r.search_path_m + (next - at).norm()) / search.speed_m_s;
      if (t > search.max_time_s) break;
      r.search_path_m += (next - at).norm();
      r.search_time_s = t;
      at = next;
      found = (at - hole_xy).norm() <= capture;
    }
  }
  if (!found) {
    r.status = InsertStatus::Offset;
    r.reason = fmt::format("the tip came down {:.1f} mm from the hole's centre (at most {:.1f} mm)",
                           r.contact_error_m * 1000, tol.position_m * 1000);
    if (search.max_time_s > 0)
      r.reason += fmt::format(" and a {:.1f} s spiral search out to {:.1f} mm did not find it", r.search_time_s,
                              std::min(search.max_radius_m, r.search_path_m > 0 ? (at - landed).norm() : 0.0) * 1000);
    liesWhereItCameDown();
    return r;
  }
  r.position_error_m = (at - hole_xy).norm();
  const std::string searched =
      r.search_time_s > 0 ? fmt::format(" after a {:.1f} s search ({:.1f} mm slid)", r.search_time_s, r.search_path_m * 1000)
                          : std::string();
  if (r.peg_radius_m >= r.hole_radius_m) {
    r.status = InsertStatus::Jammed;
    r.reason = fmt::format("the tip found the hole{} but the peg ({:.1f} mm across) is wider than the hole ({:.1f} mm): "
                           "jammed at its mouth", searched, 2000 * r.peg_radius_m, 2000 * r.hole_radius_m);
    liesWhereItCameDown();
    return r;
  }
  // In the hole, its walls centre the peg to within the clearance.
  r.position_error_m = std::min(r.position_error_m, r.hole_radius_m - r.peg_radius_m);
  r.status = InsertStatus::Inserted;
  r.reason = fmt::format("inserted{}: came down {:.1f} mm from the centre, {:.1f} degrees from vertical", searched,
                         r.contact_error_m * 1000, r.tilt_deg);
  held_.reset();
  r.placed = dropObject(scene, standingModel(*h.model, -u_obj), hole_xy.x(), hole_xy.y(), 0.0);
  return r;
}

}  // namespace fewgrasp::execution
