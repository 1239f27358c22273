#include "fewgrasp/execution/good_grasps.h"

#include <cmath>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/grasp_outcome.h"
#include "fewgrasp/execution/object_geometry.h"

namespace fewgrasp::execution {

void GoodGraspOptions::validate() const {
  auto need = [](bool ok, const std::string& key, double v, const std::string& what) {
    if (!ok) throw UsageError("GoodGraspOptions." + key + " = " + std::to_string(v) + ": expected " + what);
  };
  need(spacing_m > 0, "spacing_m", spacing_m, "> 0");
  need(angles >= 1, "angles", angles, ">= 1");
  need(finger_depth_m >= 0, "finger_depth_m", finger_depth_m, ">= 0");
  need(width_margin_m > 0, "width_margin_m", width_margin_m, "> 0");
  need(max_width_m > width_margin_m, "max_width_m", max_width_m, "> width_margin_m");
}

std::vector<world::ObjectGrasp> goodGrasps(const world::ObjectModel& model, const GripperModel& gripper,
                                           const GoodGraspOptions& options) {
  options.validate();
  gripper.validate();
  // The object alone, its frame on the robot's: robot-frame results are object-frame ones.
  world::Scene scene;
  scene.add(std::make_shared<const world::ObjectModel>(model), world::Pose2{});
  const world::PlacedObject& o = scene.objects.front();
  const double max_width = std::min(options.max_width_m, gripper.stroke_m);
  std::vector<world::ObjectGrasp> out;
  for (const Eigen::Vector2d& c : footprintSamples(o, options.spacing_m)) {
    const std::optional<double> top = topOf(o, c);
    if (!top) continue;
    const double z = graspTipHeight(*top, options.finger_depth_m);
    const std::optional<int> part = partAt(o, c, z);
    if (!part) continue;  // nothing at tip height under the centre (a raised wing)
    for (int k = 0; k < options.angles; ++k) {
      const double angle = M_PI * k / options.angles;
      const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
      const double extent = materialRun(o, c, d, z, 0.0, max_width);
      const double width = extent + options.width_margin_m;
      if (width > max_width) continue;
      InstanceGrasp g;
      g.position = {c.x(), c.y(), z};
      g.yaw_rad = angle;
      g.width_m = width;
      const GraspOutcome r = evaluateGrasp(scene, gripper, g);
      if (!r.held()) continue;
      world::ObjectGrasp og;
      og.position = c;
      og.top_m = *top;
      og.closing_angle_rad = angle;
      og.width_m = width;
      og.part = model.parts[std::size_t(*part)].name;
      out.push_back(og);
    }
  }
  return out;
}

GoodGraspCache::GoodGraspCache(GripperModel gripper, GoodGraspOptions options)
    : gripper_(gripper), options_(options) {
  gripper_.validate();
  options_.validate();
}

const std::vector<world::ObjectGrasp>& GoodGraspCache::of(const world::ObjectModel& model) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = grasps_.find(model.id); it != grasps_.end()) return it->second;
  }
  std::vector<world::ObjectGrasp> g = goodGrasps(model, gripper_, options_);
  const std::lock_guard<std::mutex> lock(mutex_);
  return grasps_.emplace(model.id, std::move(g)).first->second;  // unordered_map keeps references valid
}

}  // namespace fewgrasp::execution
