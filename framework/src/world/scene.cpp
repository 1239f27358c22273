#include "fewgrasp/world/scene.h"

#include <algorithm>
#include <cmath>

#include "fewgrasp/core/error.h"

namespace fewgrasp::world {

Eigen::Vector3d Pose2::toRobot(const Eigen::Vector2d& p, double z) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y(), base_z + z};
}

Eigen::Vector2d Pose2::toObject(const Eigen::Vector2d& p) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double dx = p.x() - x, dy = p.y() - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Eigen::Vector2d Pose2::direction(double a) const {
  return {std::cos(yaw_rad + a), std::sin(yaw_rad + a)};
}

std::size_t Scene::add(std::shared_ptr<const ObjectModel> model, const Pose2& pose) {
  if (!model) throw UsageError("Scene::add: null object model");
  objects.push_back({std::move(model), pose});
  return objects.size() - 1;
}

void Scene::remove(std::size_t index) {
  if (index >= objects.size())
    throw UsageError("Scene::remove: index " + std::to_string(index) + " but the scene has " +
                     std::to_string(objects.size()) + " objects");
  objects.erase(objects.begin() + std::ptrdiff_t(index));
}

int Scene::find(const std::string& id) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].model->id == id) return int(i);
  return -1;
}

double Scene::surfaceHeightAt(const Eigen::Vector2d& xy) const {
  double h = 0;
  for (const auto& o : objects) {
    const Eigen::Vector2d q = o.pose.toObject(xy);
    for (const auto& p : o.model->parts)
      if (auto t = p.topAt(q)) h = std::max(h, o.pose.base_z + *t);
  }
  return h;
}

std::vector<std::size_t> Scene::objectsAt(const Eigen::Vector2d& xy) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Vector2d q = objects[i].pose.toObject(xy);
    for (const auto& p : objects[i].model->parts)
      if (p.topAt(q)) { out.push_back(i); break; }
  }
  std::stable_sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) {
    return objects[a].pose.base_z < objects[b].pose.base_z;
  });
  return out;
}

}  // namespace fewgrasp::world
