#include "fewgrasp/physics/agreement.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/execution/grasp_outcome.h"
#include "fewgrasp/execution/object_geometry.h"
#include "fewgrasp/world/arrangement.h"
#include "fewgrasp/world/catalogue.h"
#include "fewgrasp/world/renderer.h"

namespace fewgrasp::physics {

using execution::GraspStatus;

void TrialDrawOptions::validate() const {
  auto need = [](bool ok, const char* field, double v, const char* expected) {
    if (!ok) throw InputError(fmt::format("agreement study: {} = {}; expected {}", field, v, expected));
  };
  need(scenes >= 1, "scenes", scenes, ">= 1");
  need(grasps_per_scene >= 1, "grasps_per_scene", grasps_per_scene, ">= 1");
  need(std::isfinite(position_sigma_m) && position_sigma_m >= 0, "position_sigma_m", position_sigma_m, ">= 0");
  need(std::isfinite(angle_sigma_deg) && angle_sigma_deg >= 0, "angle_sigma_deg", angle_sigma_deg, ">= 0");
  need(std::isfinite(width_sigma_m) && width_sigma_m >= 0, "width_sigma_m", width_sigma_m, ">= 0");
  need(random_share >= 0 && random_share <= 1, "random_share", random_share, "in [0, 1]");
  need(std::isfinite(opening_margin_m) && opening_margin_m >= 0, "opening_margin_m", opening_margin_m, ">= 0");
  need(std::isfinite(finger_depth_m) && finger_depth_m >= 0, "finger_depth_m", finger_depth_m, ">= 0");
}

namespace {

constexpr double kStroke = execution::GripperModel{}.stroke_m;

InstanceGrasp commanded(const world::Scene& scene, const Eigen::Vector2d& xy, double yaw, double width,
                        const TrialDrawOptions& o) {
  InstanceGrasp g;
  const double z = execution::graspTipHeight(scene.surfaceHeightAt(xy), o.finger_depth_m);
  g.position = {xy.x(), xy.y(), z};
  g.yaw_rad = yaw;
  g.width_m = std::clamp(width + o.opening_margin_m, 0.005, kStroke);
  return g;
}

InstanceGrasp drawGrasp(const world::Scene& scene, Rng& rng, const TrialDrawOptions& o) {
  const auto& obj = scene.objects[std::size_t(rng.integer(0, std::int64_t(scene.objects.size()) - 1))];
  if (rng.bernoulli(o.random_share) || obj.model->points.empty()) {
    const auto samples = execution::footprintSamples(obj, 0.004);
    const Eigen::Vector2d xy = samples[std::size_t(rng.integer(0, std::int64_t(samples.size()) - 1))];
    return commanded(scene, xy, rng.uniform(0, M_PI), rng.uniform(0.02, kStroke - o.opening_margin_m), o);
  }
  const auto& p = obj.model->points[std::size_t(rng.integer(0, std::int64_t(obj.model->points.size()) - 1))];
  const Eigen::Vector3d at = obj.pose.toRobot(p.position);
  const Eigen::Vector2d xy(at.x() + rng.normal(0, o.position_sigma_m), at.y() + rng.normal(0, o.position_sigma_m));
  const double yaw = p.any_angle ? rng.uniform(0, M_PI)
                                 : obj.pose.yaw_rad + p.closing_angle_rad + rng.normal(0, o.angle_sigma_deg * M_PI / 180);
  return commanded(scene, xy, yaw, p.width_m + rng.normal(0, o.width_sigma_m), o);
}

}  // namespace

std::vector<TrialScene> drawTrialScenes(const TrialDrawOptions& o) {
  o.validate();
  const world::Catalogue cat = world::Catalogue::generate(world::CatalogueOptions{}, Rng(o.seed));
  std::vector<std::shared_ptr<const world::ObjectModel>> all;
  for (const auto& e : cat.entries()) all.push_back(e.model);
  const world::ArrangementOptions arrangement;
  const CameraModel camera = world::defaultCamera();
  const world::Clutter levels[] = {world::Clutter::NonCluttered, world::Clutter::Cluttered, world::Clutter::Dense};
  std::vector<TrialScene> out;
  for (int k = 0; k < o.scenes; ++k) {
    Rng rng = Rng(o.seed).fork(std::uint64_t(k) + 1);
    world::ArrangementRequest req;
    const auto order = rng.permutation(all.size());
    req.targets = {all[order[0]], all[order[1]]};
    req.target_points = {0, 0};
    for (std::size_t i = 2; i < order.size(); ++i) req.distractor_pool.push_back(all[order[i]]);
    req.clutter = levels[k % 3];
    world::Arrangement a = world::arrange(req, arrangement, camera, rng);
    if (a.status != world::ArrangementStatus::Placed || a.scene.objects.empty()) continue;
    TrialScene t;
    t.clutter = req.clutter;
    t.scene = std::move(a.scene);
    for (int g = 0; g < o.grasps_per_scene; ++g) t.grasps.push_back(drawGrasp(t.scene, rng, o));
    out.push_back(std::move(t));
  }
  return out;
}

int AgreementMatrix::total() const {
  int n = 0;
  for (const auto& row : counts)
    for (int c : row) n += c;
  return n;
}

int AgreementMatrix::agreed() const {
  int n = 0;
  for (int i = 0; i < kStatuses; ++i) n += counts[std::size_t(i)][std::size_t(i)];
  return n;
}

int AgreementMatrix::agreedOnSuccess() const {
  const auto held = std::size_t(GraspStatus::Held);
  int both_held = counts[held][held], both_failed = 0;
  for (std::size_t i = 0; i < kStatuses; ++i)
    for (std::size_t j = 0; j < kStatuses; ++j)
      if (i != held && j != held) both_failed += counts[i][j];
  return both_held + both_failed;
}

std::string AgreementMatrix::markdown() const {
  std::string s = fmt::format("| {} \\ {} |", first, second);
  for (int j = 0; j < kStatuses; ++j) s += " " + execution::toString(GraspStatus(j)) + " |";
  s += " total |\n|---|";
  for (int j = 0; j <= kStatuses; ++j) s += "---:|";
  s += "\n";
  for (int i = 0; i < kStatuses; ++i) {
    int row = 0;
    for (int c : counts[std::size_t(i)]) row += c;
    s += "| " + execution::toString(GraspStatus(i)) + " |";
    for (int j = 0; j < kStatuses; ++j) s += fmt::format(" {} |", counts[std::size_t(i)][std::size_t(j)]);
    s += fmt::format(" {} |\n", row);
  }
  const int n = total();
  auto pct = [n](int k) { return n ? 100.0 * k / n : 0.0; };
  s += fmt::format("\n{} grasps; same cause: {} ({:.1f} %); same success (held or not): {} ({:.1f} %)\n", n, agreed(),
                   pct(agreed()), agreedOnSuccess(), pct(agreedOnSuccess()));
  return s;
}

AgreementMatrix compareEvaluators(const std::vector<TrialScene>& scenes, const execution::GripperModel& gripper,
                                  execution::GraspEvaluator& first, execution::GraspEvaluator& second,
                                  const std::function<void(int)>& progress,
                                  const std::function<void(const GraspVerdicts&)>& each) {
  AgreementMatrix m;
  m.first = first.name();
  m.second = second.name();
  int done = 0;
  for (const auto& t : scenes) {
    for (const auto& g : t.grasps) {
      GraspVerdicts v{done, &t, &g, first.evaluate(t.scene, gripper, g), second.evaluate(t.scene, gripper, g)};
      ++m.counts[std::size_t(v.first.status)][std::size_t(v.second.status)];
      if (each) each(v);
    }
    if (progress) progress(++done);
  }
  return m;
}

namespace {

std::string csvField(std::string s) {
  for (char& ch : s)
    if (ch == '"') ch = '\'';
  return "\"" + s + "\"";
}

const char* profileName(world::ProfileKind k) {
  switch (k) {
    case world::ProfileKind::Prism: return "prism";
    case world::ProfileKind::Dome: return "dome";
    case world::ProfileKind::CylinderX: return "cylinder_x";
  }
  return "?";
}

}  // namespace

std::string verdictsCsvHeader() {
  return "scene,clutter,object,part,profile,tip_z_mm,part_top_mm,first,second,first_reason,second_reason\n";
}

std::string verdictsCsvRow(const GraspVerdicts& v) {
  const world::Scene& scene = v.trial->scene;
  const int object = v.first.object >= 0 ? v.first.object : v.second.object;
  std::string id, part, profile;
  double top = 0;
  if (object >= 0 && object < int(scene.objects.size())) {
    const world::PlacedObject& o = scene.objects[std::size_t(object)];
    id = o.model->id;
    const std::string& named = !v.first.part.empty() ? v.first.part : v.second.part;
    for (const auto& p : o.model->parts)
      if (named.rfind(p.name, 0) == 0) {
        part = p.name;
        profile = profileName(p.profile.kind);
        top = o.pose.base_z + p.profile.bottom_m + p.profile.height_m;
        break;
      }
  }
  return fmt::format("{},{},{},{},{},{:.1f},{:.1f},{},{},{},{}\n", v.scene, world::toString(v.trial->clutter), id, part,
                     profile, 1000 * v.grasp->position.z(), 1000 * top, execution::toString(v.first.status),
                     execution::toString(v.second.status), csvField(v.first.reason), csvField(v.second.reason));
}

}  // namespace fewgrasp::physics
