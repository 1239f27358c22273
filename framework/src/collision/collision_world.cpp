#include "fewgrasp/collision/collision_world.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fcl/narrowphase/collision.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::collision {

namespace {

std::shared_ptr<const fcl::CollisionGeometryd> makeGeometry(const robot::LinkShape& s, double pad) {
  switch (s.type) {
    case robot::ShapeType::Box:
      return std::make_shared<fcl::Boxd>(s.dims.x() + 2 * pad, s.dims.y() + 2 * pad, s.dims.z() + 2 * pad);
    case robot::ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.dims.x() + pad, s.dims.y() + 2 * pad);
    case robot::ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(s.dims.x() + pad);
  }
  throw UsageError("unknown shape type");
}

double squaredDistance(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0);
  return d.squaredNorm();
}

bool fclCollide(const fcl::CollisionGeometryd* a, const Eigen::Isometry3d& ta, const fcl::CollisionGeometryd* b,
                const Eigen::Isometry3d& tb) {
  fcl::CollisionRequestd request;  // one contact, no details: a yes/no answer is enough
  fcl::CollisionResultd result;
  return fcl::collide(a, ta, b, tb, request, result) > 0;
}

}  // namespace

CollisionWorld::CollisionWorld(std::shared_ptr<const robot::RobotModel> model,
                               const std::vector<std::pair<std::string, std::string>>& disabled_pairs,
                               const std::vector<std::pair<std::string, std::string>>& allowed_contacts,
                               std::vector<BoxObstacle> obstacles, double padding)
    : model_(std::move(model)), padding_(padding), allowed_contacts_(allowed_contacts) {
  if (!model_) throw UsageError("CollisionWorld: null robot model");
  if (!(padding >= 0)) throw InputError("collision padding " + std::to_string(padding) + " m; expected >= 0");
  const auto& links = model_->links();
  for (std::size_t l = 0; l < links.size(); ++l) {
    for (const auto& s : links[l].shapes) {
      RobotShape rs;
      rs.link = int(l);
      rs.geometry = makeGeometry(s, padding);
      rs.origin = s.origin;
      rs.radius = s.boundingRadius() + padding * 1.7320508075688772;
      shapes_.push_back(rs);
    }
  }
  // Enabled self pairs: every pair of links with shapes unless disabled.
  std::vector<std::vector<char>> disabled(links.size(), std::vector<char>(links.size(), 0));
  for (const auto& [a, b] : disabled_pairs) {
    const int ia = model_->requireLink(a), ib = model_->requireLink(b);
    disabled[ia][ib] = disabled[ib][ia] = 1;
  }
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    for (std::size_t j = i + 1; j < shapes_.size(); ++j) {
      const int la = shapes_[i].link, lb = shapes_[j].link;
      if (la != lb && !disabled[la][lb]) self_pairs_.emplace_back(int(i), int(j));
    }
  fixed_count_ = obstacles.size();
  setObstacles(std::move(obstacles), allowed_contacts_);
}

CollisionWorld CollisionWorld::fromConfig(const robot::RobotConfig& config, const std::vector<BoxObstacle>& scene,
                                          double padding) {
  CollisionWorld w(config.model, config.disabled_pairs, config.allowed_contacts, config.obstacles, padding);
  return scene.empty() ? w : w.withScene(scene);
}

CollisionWorld CollisionWorld::withScene(const std::vector<BoxObstacle>& scene) const {
  CollisionWorld w(*this);
  std::vector<BoxObstacle> all(obstacles_.begin(), obstacles_.begin() + long(fixed_count_));
  all.insert(all.end(), scene.begin(), scene.end());
  w.setObstacles(std::move(all), allowed_contacts_);
  return w;
}

void CollisionWorld::setObstacles(std::vector<BoxObstacle> obstacles,
                                  const std::vector<std::pair<std::string, std::string>>& allowed) {
  obstacles_ = std::move(obstacles);
  fcl_obstacles_.clear();
  scene_bounds_.setEmpty();
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const BoxObstacle& b = obstacles_[i];
    if (!(b.size.array() > 0).all()) throw InputError("obstacle '" + b.name + "': box sides must be > 0");
    Obstacle o;
    o.geometry = std::make_shared<fcl::Boxd>(b.size.x(), b.size.y(), b.size.z());
    o.bounds = b.bounds();
    if (i >= fixed_count_) scene_bounds_.extend(o.bounds);
    fcl_obstacles_.push_back(o);
  }
  skip_.assign(shapes_.size(), std::vector<char>(obstacles_.size(), 0));
  for (const auto& [link, obstacle] : allowed) {
    const int l = model_->requireLink(link);
    bool found = false;
    for (std::size_t o = 0; o < obstacles_.size(); ++o) {
      if (obstacles_[o].name != obstacle) continue;
      found = true;
      for (std::size_t s = 0; s < shapes_.size(); ++s)
        if (shapes_[s].link == l && shapes_[s].name.empty()) skip_[s][o] = 1;  // not attached shapes
    }
    if (!found) throw InputError("allowed contact [" + link + ", " + obstacle + "]: no obstacle named '" + obstacle + "'");
  }
}

CollisionWorld CollisionWorld::withAttached(const AttachedCylinder& shape) const {
  if (!(shape.radius > 0 && shape.length > 0 && std::isfinite(shape.radius) && std::isfinite(shape.length)))
    throw InputError("attached shape '" + shape.name + "': radius " + std::to_string(shape.radius) + " m, length " +
                     std::to_string(shape.length) + " m; expected both > 0");
  const int link = model_->requireLink(shape.link);
  // The links rigidly fixed to `link`: walk up to the nearest link an arm joint moves, then
  // take it and everything below it that only fixed joints and fingers attach.
  const auto& links = model_->links();
  int hand = link;
  while (hand >= 0 && links[std::size_t(hand)].motion != robot::LinkMotion::ArmJoint) hand = links[std::size_t(hand)].parent;
  std::vector<char> rigid(links.size(), 0);
  for (std::size_t l = 0; l < links.size(); ++l) {
    int a = int(l);
    while (a >= 0 && a != hand && links[std::size_t(a)].motion != robot::LinkMotion::ArmJoint) a = links[std::size_t(a)].parent;
    rigid[l] = (a == hand && hand >= 0) || int(l) == link;
  }
  CollisionWorld w(*this);
  RobotShape rs;
  rs.link = link;
  rs.geometry = std::make_shared<fcl::Cylinderd>(shape.radius + padding_, shape.length + 2 * padding_);
  rs.origin = shape.origin;
  rs.radius = std::hypot(shape.radius, shape.length / 2) + padding_ * 1.7320508075688772;
  rs.name = shape.name.empty() ? "attached shape" : shape.name;
  const int index = int(w.shapes_.size());
  w.shapes_.push_back(rs);
  for (int i = 0; i < index; ++i)
    if (!rigid[std::size_t(w.shapes_[std::size_t(i)].link)]) w.self_pairs_.emplace_back(i, index);
  w.skip_.push_back(std::vector<char>(w.obstacles_.size(), 0));
  return w;
}

const std::string& CollisionWorld::shapeName(std::size_t s) const {
  return shapes_[s].name.empty() ? model_->links()[std::size_t(shapes_[s].link)].name : shapes_[s].name;
}

std::vector<std::pair<std::string, std::string>> CollisionWorld::enabledSelfPairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [i, j] : self_pairs_) {
    std::pair<std::string, std::string> p{shapeName(std::size_t(i)), shapeName(std::size_t(j))};
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

void CollisionWorld::poseShapes(CollisionData& data, const robot::JointVector& q, double opening) const {
  robot::forwardKinematics(*model_, data.robot, q, opening);
  data.shape_poses.resize(shapes_.size());
  for (std::size_t s = 0; s < shapes_.size(); ++s)
    data.shape_poses[s] = data.robot.link_poses[shapes_[s].link] * shapes_[s].origin;
}

bool CollisionWorld::checkObstacles(CollisionData& data, CollisionReport* report) const {
  for (std::size_t s = 0; s < shapes_.size(); ++s) {
    const Eigen::Vector3d c = data.shape_poses[s].translation();
    const double r2 = shapes_[s].radius * shapes_[s].radius;
    const bool near_scene = !scene_bounds_.isEmpty() && squaredDistance(scene_bounds_, c) <= r2;
    for (std::size_t o = 0; o < fcl_obstacles_.size(); ++o) {
      if (o >= fixed_count_ && !near_scene) break;
      if (skip_[s][o] || squaredDistance(fcl_obstacles_[o].bounds, c) > r2) continue;
      if (fclCollide(shapes_[s].geometry.get(), data.shape_poses[s], fcl_obstacles_[o].geometry.get(),
                     obstacles_[o].pose)) {
        if (report) {
          report->collision = true;
          report->first = shapeName(s);
          report->second = obstacles_[o].name;
        }
        return true;
      }
    }
  }
  return false;
}

bool CollisionWorld::checkSelf(CollisionData& data, CollisionReport* report) const {
  for (const auto& [i, j] : self_pairs_) {
    const double r = shapes_[i].radius + shapes_[j].radius;
    if ((data.shape_poses[i].translation() - data.shape_poses[j].translation()).squaredNorm() > r * r) continue;
    if (fclCollide(shapes_[i].geometry.get(), data.shape_poses[i], shapes_[j].geometry.get(), data.shape_poses[j])) {
      if (report) {
        report->collision = true;
        report->first = shapeName(std::size_t(i));
        report->second = shapeName(std::size_t(j));
      }
      return true;
    }
  }
  return false;
}

bool CollisionWorld::inCollision(CollisionData& data, const robot::JointVector& q, double opening,
                                 CollisionReport* report) const {
  ++data.checks;
  poseShapes(data, q, opening);
  if (report) *report = CollisionReport{};
  // World first: during planning near clutter it rejects most states.
  return checkObstacles(data, report) || checkSelf(data, report);
}

bool CollisionWorld::inSelfCollision(CollisionData& data, const robot::JointVector& q, double opening,
                                     CollisionReport* report) const {
  poseShapes(data, q, opening);
  if (report) *report = CollisionReport{};
  return checkSelf(data, report);
}

}  // namespace fewgrasp::collision
