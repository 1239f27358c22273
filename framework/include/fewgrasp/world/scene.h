#pragma once
/// @file A table with objects lying on it: the state that the renderer draws and that
/// grasp physics (issue 7) changes (lift an object off, put it somewhere else).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "fewgrasp/world/object_model.h"

namespace fewgrasp::world {

/// Where an object lies: position of its origin on the table, yaw about z, and the height
/// of its base above the table (non-zero when it rests on other objects).
struct Pose2 {
  double x = 0, y = 0;    ///< robot frame (m)
  double yaw_rad = 0;
  double base_z = 0;
  /// Robot-frame point of an object-frame point at height z above the object's base.
  Eigen::Vector3d toRobot(const Eigen::Vector2d& p_object, double z_above_base = 0) const;
  /// Object-frame xy of a robot-frame xy.
  Eigen::Vector2d toObject(const Eigen::Vector2d& p_robot) const;
  /// Robot-frame direction (xy unit vector) of an object-frame angle.
  Eigen::Vector2d direction(double angle_object_rad) const;
};

/// One object in a scene. The model is shared and immutable; the pose is the state.
struct PlacedObject {
  std::shared_ptr<const ObjectModel> model;
  Pose2 pose;
};

/// The table's look (its background) and the objects on it. The first objects are drawn
/// first; an object resting on another has a larger base_z. Object indices are stable until
/// remove() is called; the instance map of a render is index + 1.
class Scene {
 public:
  /// Table appearance (texture in robot-frame coordinates).
  struct Table {
    cv::Vec3b primary{150, 120, 90};
    cv::Vec3b secondary{130, 100, 75};
    double period_m = 0.03;
    std::uint32_t pattern_seed = 0;
  };

  Table table;
  std::vector<PlacedObject> objects;

  /// Appends an object; returns its index.
  std::size_t add(std::shared_ptr<const ObjectModel> model, const Pose2& pose);
  /// Removes an object (e.g. lifted out by the gripper); later indices shift down by one.
  /// Throws UsageError if out of range.
  void remove(std::size_t index);
  /// Index of the object with this id, or -1.
  int find(const std::string& object_id) const;
  /// Height of the highest object surface at robot-frame xy (0 = the bare table).
  double surfaceHeightAt(const Eigen::Vector2d& xy) const;
  /// Indices of the objects whose footprint covers robot-frame xy, lowest base first.
  std::vector<std::size_t> objectsAt(const Eigen::Vector2d& xy) const;
};

}  // namespace fewgrasp::world
