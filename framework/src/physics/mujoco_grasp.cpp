#include "fewgrasp/physics/mujoco_grasp.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/object_geometry.h"
#include "fewgrasp/physics/mjcf_scene.h"

namespace fewgrasp::physics {

using execution::GraspOutcome;
using execution::GraspStatus;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// Servo gains of the hand: stiff enough that the hand follows its path within a millimetre
// while carrying a kilogram, soft enough for a 2 ms step (natural period ~30 ms).
constexpr double kLiftKp = 20000.0, kLiftMaxForceN = 150.0;
// Finger servos: the target moves past the centre at the closing speed, so a finger stopped by
// the object falls behind it and the force limit (the grip force) sets the squeeze. Critically
// damped for a 0.1 kg finger; heavy joint damping instead would fight the contact solver.
constexpr double kFingerKp = 5000.0, kFingerDamping = 45.0;
constexpr double kCloseTargetM = -0.02;
constexpr double kScanStep = 0.0005;      // the outcome model's grasp-line resolution

double mm(double m) { return m * 1000.0; }

// Thrown inside a trial whose contacts overflowed the model's room.
struct RoomFull {};

void need(bool ok, const char* owner, const char* field, double v, const char* expected) {
  if (!ok) throw UsageError(fmt::format("{}: {} = {}; expected {}", owner, field, v, expected));
}

// The object at the grasp line, at tip height, nearest the TCP (the outcome model's target).
int objectAtGraspLine(const world::Scene& scene, const InstanceGrasp& g) {
  const Eigen::Vector2d c = g.position.head<2>(), d(std::cos(g.yaw_rad), std::sin(g.yaw_rad));
  for (int k = 0; k * kScanStep <= g.width_m / 2; ++k)
    for (double s : {k * kScanStep, -k * kScanStep})
      for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (execution::partAt(scene.objects[i], c + s * d, g.position.z())) return int(i);
  return -1;
}

}  // namespace

void ContactSettings::validate() const {
  const char* o = "ContactSettings";
  need(condim == 1 || condim == 3 || condim == 4 || condim == 6, o, "condim", condim, "1, 3, 4 or 6");
  need(mesh_condim == 1 || mesh_condim == 3 || mesh_condim == 4 || mesh_condim == 6, o, "mesh_condim", mesh_condim,
       "1, 3, 4 or 6");
  need(std::isfinite(torsional_per_friction_m) && torsional_per_friction_m >= 0, o, "torsional_per_friction_m",
       torsional_per_friction_m, ">= 0");
  need(std::isfinite(timestep_s) && timestep_s > 0 && timestep_s <= 0.01, o, "timestep_s", timestep_s, "in (0, 0.01] s");
  need(std::isfinite(solref_timeconst_s) && solref_timeconst_s >= 2 * timestep_s, o, "solref_timeconst_s",
       solref_timeconst_s, "at least twice the time step");
  need(std::isfinite(solref_damping_ratio) && solref_damping_ratio > 0, o, "solref_damping_ratio", solref_damping_ratio,
       "> 0");
  need(solimp_d0 > 0 && solimp_d0 < 1, o, "solimp_d0", solimp_d0, "in (0, 1)");
  need(solimp_dwidth > 0 && solimp_dwidth < 1, o, "solimp_dwidth", solimp_dwidth, "in (0, 1)");
  need(std::isfinite(solimp_width_m) && solimp_width_m > 0, o, "solimp_width_m", solimp_width_m, "> 0");
  need(std::isfinite(impratio) && impratio >= 1, o, "impratio", impratio, ">= 1");
  need(std::isfinite(table_friction) && table_friction >= 0, o, "table_friction", table_friction, ">= 0");
  need(std::isfinite(min_contact_mass_kg) && min_contact_mass_kg >= 0, o, "min_contact_mass_kg", min_contact_mass_kg,
       ">= 0");
}

void GraspSequence::validate() const {
  const char* o = "GraspSequence";
  auto positive = [&](const char* f, double v) { need(std::isfinite(v) && v > 0, o, f, v, "> 0"); };
  auto nonNegative = [&](const char* f, double v) { need(std::isfinite(v) && v >= 0, o, f, v, ">= 0"); };
  nonNegative("approach_clearance_m", approach_clearance_m);
  positive("descend_speed_m_s", descend_speed_m_s);
  nonNegative("settle_s", settle_s);
  positive("close_speed_m_s", close_speed_m_s);
  positive("close_s", close_s);
  positive("lift_m", lift_m);
  positive("lift_speed_m_s", lift_speed_m_s);
  nonNegative("hold_s", hold_s);
  positive("blocked_tolerance_m", blocked_tolerance_m);
  nonNegative("neighbourhood_m", neighbourhood_m);
  need(min_lift_fraction > 0 && min_lift_fraction <= 1, o, "min_lift_fraction", min_lift_fraction, "in (0, 1]");
  need(max_tilt_deg > 0 && max_tilt_deg < 180, o, "max_tilt_deg", max_tilt_deg, "in (0, 180)");
  positive("fragile_break_force_n", fragile_break_force_n);
}

/// The compiled model of one scene and the ids the trial needs. Each object of the scene it was
/// compiled from is a *slot*: a free body at the origin, placed per trial through its free
/// joint's qpos, or parked out of reach with its collisions off. A later scene whose objects are
/// all among the slots' models (the same scene after a pick, a push, another neighbourhood)
/// reuses the model.
struct MujocoGraspEvaluator::Compiled {
  std::string hand_key;  // the hand, contact settings and room it was compiled with
  int room = 1;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int hand = -1, lift_qpos = -1, lift_dof = -1;
  int finger_qpos[2] = {-1, -1}, finger_dof[2] = {-1, -1}, finger_geom[2] = {-1, -1};
  int act_lift = -1, act_finger[2] = {-1, -1};
  int palm_geom = -1;
  std::vector<int> geom_slot, geom_part;    // per geom: its slot and part index, -1 for the rest
  std::vector<char> geom_fragile;
  std::vector<int> geom_contype, geom_conaffinity;  // as compiled (a parked slot's are set to 0)
  std::vector<const world::ObjectModel*> slot_model;
  std::vector<int> slot_body, slot_qpos, slot_dof;
  std::vector<std::vector<int>> slot_geoms;
  double hand_mass = 0;

  ~Compiled() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }

  // Slots for the objects of `scene` (one each, same model), or empty if some model has none.
  std::vector<int> slotsFor(const world::Scene& scene) const {
    std::vector<char> used(slot_model.size(), 0);
    std::vector<int> out;
    for (const auto& o : scene.objects) {
      std::size_t k = 0;
      while (k < slot_model.size() && (used[k] || slot_model[k] != o.model.get())) ++k;
      if (k == slot_model.size()) return {};
      used[k] = 1;
      out.push_back(int(k));
    }
    return out;
  }
};

MujocoGraspEvaluator::MujocoGraspEvaluator(ContactSettings contact, GraspSequence sequence)
    : contact_(contact), sequence_(sequence) {
  contact_.validate();
  sequence_.validate();
}

MujocoGraspEvaluator::~MujocoGraspEvaluator() = default;

int MujocoGraspEvaluator::compilations() const { return compilations_; }

GraspOutcome MujocoGraspEvaluator::evaluate(const world::Scene& scene, const execution::GripperModel& gripper,
                                            const InstanceGrasp& grasp) {
  return simulate(scene, gripper, grasp).outcome;
}

std::vector<int> MujocoGraspEvaluator::simulatedObjects(const world::Scene& scene, const execution::GripperModel& g,
                                                        const InstanceGrasp& grasp) const {
  const std::size_t n = scene.objects.size();
  std::vector<Eigen::Vector2d> centre(n);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o = scene.objects[i];
    centre[i] = o.pose.toRobot(o.model->extentCentre()).head<2>();
    radius[i] = o.model->extentRadius();
  }
  const double reach = g.stroke_m / 2 + g.finger_thickness_m + sequence_.neighbourhood_m;
  std::vector<char> keep(n, 0);
  for (std::size_t i = 0; i < n; ++i) keep[i] = (centre[i] - grasp.position.head<2>()).norm() - radius[i] < reach;
  // What a kept object rests on is kept too (repeatedly: a stack), or it would fall.
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i] && scene.objects[i].pose.base_z > 1e-6)
        for (std::size_t j = 0; j < n; ++j)
          if (!keep[j] && (centre[i] - centre[j]).norm() < radius[i] + radius[j] &&
              scene.objects[j].pose.base_z + scene.objects[j].model->height() > scene.objects[i].pose.base_z - 0.005)
            keep[j] = grew = true;
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(int(i));
  return out;
}

MujocoTrial MujocoGraspEvaluator::simulate(const world::Scene& scene, const execution::GripperModel& g,
                                           const InstanceGrasp& grasp) {
  g.validate();
  const std::vector<int> kept = simulatedObjects(scene, g, grasp);
  world::Scene near;
  near.table = scene.table;
  for (int i : kept) near.objects.push_back(scene.objects[std::size_t(i)]);
  MujocoTrial t;
  for (int room = compiled_ ? compiled_->room : 1;; room *= 2) {
    try {
      const std::vector<int> slots = prepare(scene, g, room);
      std::vector<int> near_slots;
      for (int i : kept) near_slots.push_back(slots[std::size_t(i)]);
      t = simulateNear(near, g, grasp, near_slots);
      break;
    } catch (const RoomFull&) {
      if (room >= 64) throw UsageError("MuJoCo ran out of contact room even with 64 times the usual room");
    }
  }
  auto back = [&](int i) { return i < 0 ? i : kept[std::size_t(i)]; };
  t.outcome.object = back(t.outcome.object);
  t.outcome.obstacle = back(t.outcome.obstacle);
  return t;
}

std::vector<int> MujocoGraspEvaluator::prepare(const world::Scene& full, const execution::GripperModel& g, int room) {
  const std::string hand_key = sceneMjcf(world::Scene{}, g, contact_, nullptr, room);
  if (compiled_ && compiled_->hand_key == hand_key && compiled_->room == room) {
    std::vector<int> slots = compiled_->slotsFor(full);
    if (slots.size() == full.objects.size()) return slots;
  }
  // A new model: every object of `full` a slot, at the origin (its pose goes in qpos per trial).
  world::Scene canonical;
  canonical.table = full.table;
  for (const auto& o : full.objects) canonical.objects.push_back({o.model, world::Pose2{}});
  std::vector<PartGeoms> part_geoms;
  const std::string xml = sceneMjcf(canonical, g, contact_, &part_geoms, room);
  compiled_.reset();
  auto c = std::make_unique<Compiled>();
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* file = "fewgrasp_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, int(xml.size())) != 0)
    throw InputError("MuJoCo: could not make the in-memory model file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], xml.data(), xml.size());
  char error[1000] = "";
  c->m = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!c->m) throw InputError(std::string("MuJoCo refused the scene's model: ") + error);
  c->d = mj_makeData(c->m);
  mjModel* m = c->m;
  auto id = [&](int type, const char* name) {
    const int i = mj_name2id(m, type, name);
    if (i < 0) throw UsageError(std::string("MuJoCo scene model lacks ") + name);
    return i;
  };
  c->hand = id(mjOBJ_BODY, MjcfNames::hand);
  const int lift = id(mjOBJ_JOINT, MjcfNames::lift_joint);
  c->lift_qpos = m->jnt_qposadr[lift];
  c->lift_dof = m->jnt_dofadr[lift];
  c->act_lift = id(mjOBJ_ACTUATOR, MjcfNames::lift_joint);
  const char* fingers[2] = {MjcfNames::finger_a, MjcfNames::finger_b};
  for (int k = 0; k < 2; ++k) {
    const int j = id(mjOBJ_JOINT, fingers[k]);
    c->finger_qpos[k] = m->jnt_qposadr[j];
    c->finger_dof[k] = m->jnt_dofadr[j];
    c->finger_geom[k] = id(mjOBJ_GEOM, fingers[k]);
    c->act_finger[k] = id(mjOBJ_ACTUATOR, fingers[k]);
  }
  c->palm_geom = id(mjOBJ_GEOM, MjcfNames::palm);
  c->geom_slot.assign(std::size_t(m->ngeom), -1);
  c->geom_part.assign(std::size_t(m->ngeom), -1);
  c->geom_fragile.assign(std::size_t(m->ngeom), 0);
  c->geom_contype.assign(m->geom_contype, m->geom_contype + m->ngeom);
  c->geom_conaffinity.assign(m->geom_conaffinity, m->geom_conaffinity + m->ngeom);
  c->slot_geoms.resize(full.objects.size());
  for (const auto& pg : part_geoms)
    for (const auto& name : pg.geoms) {
      const int gi = id(mjOBJ_GEOM, name.c_str());
      c->geom_slot[std::size_t(gi)] = pg.object;
      c->geom_part[std::size_t(gi)] = pg.part;
      c->geom_fragile[std::size_t(gi)] =
          full.objects[std::size_t(pg.object)].model->parts[std::size_t(pg.part)].fragile ? 1 : 0;
      c->slot_geoms[std::size_t(pg.object)].push_back(gi);
    }
  for (std::size_t i = 0; i < full.objects.size(); ++i) {
    const int b = id(mjOBJ_BODY, fmt::format("obj{}", i).c_str());
    c->slot_model.push_back(full.objects[i].model.get());
    c->slot_body.push_back(b);
    c->slot_qpos.push_back(m->jnt_qposadr[m->body_jntadr[b]]);
    c->slot_dof.push_back(m->jnt_dofadr[m->body_jntadr[b]]);
    // Light parts move under the pads as if they weighed contact.min_contact_mass_kg (armature
    // on their free joints: inertia without weight), so that the soft contacts between two
    // 60 N pads do not squeeze a few grams through a pad or let it creep; their weight is unchanged.
    const double extra = std::max(0.0, contact_.min_contact_mass_kg - m->body_subtreemass[b]);
    const double r = full.objects[i].model->extentRadius();
    for (int k = 0; k < 3; ++k) m->dof_armature[c->slot_dof.back() + k] = extra;
    for (int k = 3; k < 6; ++k) m->dof_armature[c->slot_dof.back() + k] = extra * r * r;
  }
  c->hand_mass = m->body_subtreemass[c->hand];
  c->hand_key = hand_key;
  c->room = room;
  compiled_ = std::move(c);
  ++compilations_;
  return compiled_->slotsFor(full);
}

MujocoTrial MujocoGraspEvaluator::simulateNear(const world::Scene& scene, const execution::GripperModel& g,
                                               const InstanceGrasp& grasp, const std::vector<int>& slots) {
  MujocoTrial trial;
  GraspOutcome& out = trial.outcome;
  const double w = grasp.width_m, z = grasp.position.z();
  auto idOf = [&](int i) { return i < 0 ? std::string("the table") : scene.objects[std::size_t(i)].model->id; };

  // Commands no arm executes: the same verdicts as the outcome model, nothing to simulate.
  if (!(w > 0) || w > g.stroke_m + 1e-9) {
    out.status = GraspStatus::OpeningOutOfRange;
    out.reason = fmt::format("commanded opening {:.1f} mm is outside the gripper's (0, {:.1f}] mm", mm(w), mm(g.stroke_m));
    return trial;
  }
  const int target = objectAtGraspLine(scene, grasp);
  if (z < -1e-9) {
    out.status = GraspStatus::FingerCollision;
    out.object = target;
    out.reason = fmt::format("the finger tips were sent {:.1f} mm below the table top", mm(-z));
    return trial;
  }

  Compiled& c = *compiled_;
  mjModel* m = c.m;
  mjData* d = c.d;
  mj_resetData(m, d);

  // This scene: its objects in their slots at their poses, the other slots parked apart far off
  // the table with their collisions off.
  std::vector<int> slot_object(c.slot_model.size(), -1);
  for (std::size_t i = 0; i < slots.size(); ++i) slot_object[std::size_t(slots[i])] = int(i);
  for (std::size_t k = 0; k < c.slot_model.size(); ++k) {
    mjtNum* q = d->qpos + c.slot_qpos[k];
    const int i = slot_object[k];
    const world::Pose2 pose = i >= 0 ? scene.objects[std::size_t(i)].pose : world::Pose2{100.0 + 2.0 * double(k), 100.0, 0, 0};
    q[0] = pose.x;
    q[1] = pose.y;
    q[2] = pose.base_z;
    q[3] = std::cos(pose.yaw_rad / 2);
    q[4] = q[5] = 0;
    q[6] = std::sin(pose.yaw_rad / 2);
    for (int gi : c.slot_geoms[k]) {
      m->geom_contype[gi] = i >= 0 ? c.geom_contype[std::size_t(gi)] : 0;
      m->geom_conaffinity[gi] = i >= 0 ? c.geom_conaffinity[std::size_t(gi)] : 0;
    }
  }
  // The scene object a geom belongs to (-1: the table, the hand, a parked slot).
  auto objectOf = [&](int geom) {
    const int k = c.geom_slot[std::size_t(geom)];
    return k < 0 ? -1 : slot_object[std::size_t(k)];
  };

  // This grasp: the hand over the TCP, turned to the closing direction, with this grip force.
  m->body_pos[3 * c.hand + 0] = grasp.position.x();
  m->body_pos[3 * c.hand + 1] = grasp.position.y();
  m->body_pos[3 * c.hand + 2] = z;
  m->body_quat[4 * c.hand + 0] = std::cos(grasp.yaw_rad / 2);
  m->body_quat[4 * c.hand + 1] = 0;
  m->body_quat[4 * c.hand + 2] = 0;
  m->body_quat[4 * c.hand + 3] = std::sin(grasp.yaw_rad / 2);
  auto servo = [&](int a, double kp, double max_force) {
    m->actuator_gainprm[mjNGAIN * a] = kp;
    m->actuator_biasprm[mjNBIAS * a + 1] = -kp;
    m->actuator_forcerange[2 * a] = -max_force;
    m->actuator_forcerange[2 * a + 1] = max_force;
  };
  servo(c.act_lift, kLiftKp, kLiftMaxForceN);
  m->dof_damping[c.lift_dof] = 2.0 * std::sqrt(kLiftKp * (c.hand_mass + 1.0));
  for (int k = 0; k < 2; ++k) {
    servo(c.act_finger[k], kFingerKp, g.grip_force_n);
    m->dof_damping[c.finger_dof[k]] = kFingerDamping;
  }

  // Start: fingers open at the commanded width, tips above everything on the table.
  double top = 0;
  for (const auto& o : scene.objects) top = std::max(top, o.pose.base_z + o.model->height());
  const double start_q = std::max(top - z, 0.0) + sequence_.approach_clearance_m;
  d->qpos[c.lift_qpos] = start_q;
  d->ctrl[c.act_lift] = start_q;
  for (int k = 0; k < 2; ++k) {
    d->qpos[c.finger_qpos[k]] = w / 2;
    d->ctrl[c.act_finger[k]] = w / 2;
  }
  mj_forward(m, d);

  const double dt = m->opt.timestep;
  auto steps = [&](double seconds) { return std::max(1, int(std::lround(seconds / dt))); };
  bool check_fragile = false;
  auto step = [&] {
    mj_step(m, d);
    ++trial.steps;
    if (!check_fragile) return;
    double pad_force[2] = {0, 0};  // each pad's total normal force on fragile parts
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& con = d->contact[i];
      if (con.efc_address < 0) continue;
      const bool pad1 = con.geom1 == c.finger_geom[0] || con.geom1 == c.finger_geom[1];
      const bool pad2 = con.geom2 == c.finger_geom[0] || con.geom2 == c.finger_geom[1];
      const int other = pad1 ? con.geom2 : pad2 ? con.geom1 : -1;
      if (other < 0 || !c.geom_fragile[std::size_t(other)]) continue;
      mjtNum f[6];
      mj_contactForce(m, d, i, f);
      pad_force[(pad1 ? con.geom1 : con.geom2) == c.finger_geom[0] ? 0 : 1] += f[0];
    }
    trial.max_fragile_force_n = std::max({trial.max_fragile_force_n, pad_force[0], pad_force[1]});
  };
  // The object (and its part) each hand geom presses hardest, and the force.
  struct Press {
    int object = -1, part = -1;
    double force = 0;
  };
  std::vector<double> object_force(scene.objects.size() + 1);  // [object + 1]: -1 is the table
  auto pressedBy = [&](int hand_geom) {
    std::fill(object_force.begin(), object_force.end(), 0.0);
    Press best;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& con = d->contact[i];
      if (con.efc_address < 0 || (con.geom1 != hand_geom && con.geom2 != hand_geom)) continue;
      const int other = con.geom1 == hand_geom ? con.geom2 : con.geom1;
      mjtNum f[6];
      mj_contactForce(m, d, i, f);
      const int object = objectOf(other);
      double& total = object_force[std::size_t(object + 1)];
      total += f[0];
      if (total > best.force) best = {object, c.geom_part[std::size_t(other)], total};
    }
    return best;
  };

  // MuJoCo drops contacts beyond its preallocated room with only a warning: such a trial is
  // thrown away and run again in a model with twice the room.
  auto checkRoom = [&] {
    if (d->warning[mjWARN_CONTACTFULL].number > 0 || d->warning[mjWARN_CNSTRFULL].number > 0) throw RoomFull{};
  };

  // 1. Descend to the commanded tip height, then settle.
  const int n_descend = steps(start_q / sequence_.descend_speed_m_s);
  for (int k = 1; k <= n_descend; ++k) {
    d->ctrl[c.act_lift] = start_q * (1.0 - double(k) / n_descend);
    step();
  }
  for (int k = 0; k < steps(sequence_.settle_s); ++k) step();
  checkRoom();
  trial.tip_height_error_m = d->qpos[c.lift_qpos];
  if (trial.tip_height_error_m > sequence_.blocked_tolerance_m) {
    Press hit;
    for (int hg : {c.finger_geom[0], c.finger_geom[1], c.palm_geom}) {
      const Press p = pressedBy(hg);
      if (p.force > hit.force) hit = p;
    }
    out.object = target;
    out.obstacle = hit.object;
    if (hit.object >= 0 && hit.object == target) {
      out.status = GraspStatus::TooNarrow;
      out.part = scene.objects[std::size_t(target)].model->parts[std::size_t(hit.part)].name;
      out.reason = fmt::format("the hand rests on the {} of {} {:.1f} mm above the commanded tip height: the opening "
                               "({:.0f} mm) does not pass it",
                               out.part, idOf(target), mm(trial.tip_height_error_m), mm(w));
    } else {
      out.status = GraspStatus::FingerCollision;
      out.reason = fmt::format("the hand rests on {} {:.1f} mm above the commanded tip height", idOf(hit.object),
                               mm(trial.tip_height_error_m));
    }
    return trial;
  }

  // 2. Close at the grip force.
  check_fragile = true;
  const int n_close = steps((w / 2 - kCloseTargetM) / sequence_.close_speed_m_s);
  for (int k = 1; k <= n_close; ++k) {
    for (int f = 0; f < 2; ++f) d->ctrl[c.act_finger[f]] = w / 2 + (kCloseTargetM - w / 2) * double(k) / n_close;
    step();
  }
  for (int k = 0; k < steps(sequence_.close_s); ++k) step();
  checkRoom();
  trial.opening_after_close_m = d->qpos[c.finger_qpos[0]] + d->qpos[c.finger_qpos[1]];
  const Press a = pressedBy(c.finger_geom[0]), b = pressedBy(c.finger_geom[1]);
  out.object = a.object >= 0 ? a.object : b.object;
  if (a.object < 0 || b.object < 0) {
    out.status = GraspStatus::Missed;
    out.reason = a.object < 0 && b.object < 0
                     ? fmt::format("the fingers closed on nothing (opening {:.0f} mm after closing)",
                                   mm(trial.opening_after_close_m))
                     : fmt::format("only one finger presses {} after closing: it was pushed away", idOf(out.object));
    return trial;
  }
  if (a.object != b.object) {
    out.status = GraspStatus::TwoObjects;
    out.obstacle = a.object == target ? b.object : a.object;
    out.object = a.object == target ? a.object : b.object;
    out.reason = fmt::format("the fingers closed on two objects at once: {} and {}", idOf(a.object), idOf(b.object));
    return trial;
  }
  const world::PlacedObject& obj = scene.objects[std::size_t(a.object)];
  const std::string& pa = obj.model->parts[std::size_t(a.part)].name;
  const std::string& pb = obj.model->parts[std::size_t(b.part)].name;
  out.part = pa == pb ? pa : pa + "+" + pb;
  out.part_width_m = trial.opening_after_close_m;
  const Eigen::Vector2d d_close(std::cos(grasp.yaw_rad), std::sin(grasp.yaw_rad));
  const int body = c.slot_body[std::size_t(slots[std::size_t(a.object)])];
  const Eigen::Vector3d xpos_closed(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  const Eigen::Vector3d xpos_start = obj.pose.toRobot(Eigen::Vector2d::Zero());
  // The object's frame moved along the closing direction while the fingers centred it.
  out.centring_offset_m = -(xpos_closed - xpos_start).head<2>().dot(d_close);
  auto damaged = [&] {
    if (trial.max_fragile_force_n <= sequence_.fragile_break_force_n) return false;
    out.status = GraspStatus::Damaged;
    out.reason = fmt::format("squeezed a fragile part of {} with {:.0f} N (it gives way at {:.0f} N)", obj.model->id,
                             trial.max_fragile_force_n, sequence_.fragile_break_force_n);
    return true;
  };
  if (damaged()) return trial;
  mjtNum quat_closed[4];
  mju_copy4(quat_closed, d->xquat + 4 * body);
  const double hand_closed = d->qpos[c.lift_qpos];

  // 3. Lift and hold.
  const int n_lift = steps(sequence_.lift_m / sequence_.lift_speed_m_s);
  for (int k = 1; k <= n_lift; ++k) {
    d->ctrl[c.act_lift] = sequence_.lift_m * double(k) / n_lift;
    step();
  }
  for (int k = 0; k < steps(sequence_.hold_s); ++k) step();
  checkRoom();
  const double hand_rise = d->qpos[c.lift_qpos] - hand_closed;
  trial.lift_fraction = hand_rise > 0 ? (d->xpos[3 * body + 2] - xpos_closed.z()) / hand_rise : 0.0;
  mjtNum inv[4], rel[4];
  mju_negQuat(inv, quat_closed);
  mju_mulQuat(rel, d->xquat + 4 * body, inv);
  trial.tilt_deg = 2.0 * std::acos(std::min(1.0, std::abs(double(rel[0])))) * kRadToDeg;

  const double mass = obj.model->mass();
  const Eigen::Vector2d com = obj.pose.toRobot(obj.model->centreOfMass()).head<2>();
  out.weight_torque_nm = mass * 9.81 * std::abs((com - grasp.position.head<2>()).dot(Eigen::Vector2d(-d_close.y(), d_close.x())));
  if (damaged()) return trial;
  if (trial.lift_fraction < sequence_.min_lift_fraction || trial.tilt_deg > sequence_.max_tilt_deg) {
    out.status = GraspStatus::Slipped;
    out.reason = fmt::format("{} ({:.2f} kg) slipped in the pads: it rose {:.0f} % of the hand's {:.0f} mm and turned "
                             "{:.0f} degrees",
                             obj.model->id, mass, 100.0 * trial.lift_fraction, mm(hand_rise), trial.tilt_deg);
    return trial;
  }
  out.status = GraspStatus::Held;
  out.reason = fmt::format("held {} by the {} ({:.0f} mm between the pads; turned {:.1f} degrees in the hand)",
                           obj.model->id, out.part, mm(out.part_width_m), trial.tilt_deg);
  return trial;
}

}  // namespace fewgrasp::physics
