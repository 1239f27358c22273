#pragma once
/// @file The robot YAML: URDF, planning chain, limits, home, camera, workspace, table and bin.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fewgrasp/collision/box_obstacle.h"
#include "fewgrasp/core/camera.h"
#include "fewgrasp/robot/robot_model.h"

namespace fewgrasp::robot {

/// An open-topped bin on the table (floor and four walls).
struct BinSpec {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< centre of the floor's underside (on the table)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    ///< outer x, y and wall height
  double wall = 0.01;                                ///< wall and floor thickness
  /// Floor and walls as five boxes named "<name>_floor", "<name>_wall_*".
  std::vector<collision::BoxObstacle> boxes(const std::string& name = "bin") const;
};

/// Everything fewgrasp knows about one robot cell, read from a robot YAML file.
/// Immutable once loaded; share it by const reference or shared_ptr across threads.
struct RobotConfig {
  std::filesystem::path file;  ///< the YAML itself
  std::filesystem::path urdf;
  ChainNames chain;
  std::shared_ptr<const RobotModel> model;
  JointVector acceleration_limits = JointVector::Zero();  ///< rad/s^2
  JointVector home = JointVector::Zero();
  CameraModel camera;
  Eigen::Vector2d workspace_x = Eigen::Vector2d::Zero(), workspace_y = Eigen::Vector2d::Zero();
  BinSpec bin;
  /// Fixed obstacles (table, camera body, ...) plus the bin's boxes.
  std::vector<collision::BoxObstacle> obstacles;
  /// Link pairs never checked against each other (adjacent or never colliding).
  std::vector<std::pair<std::string, std::string>> disabled_pairs;
  /// (link, obstacle) pairs allowed to touch (e.g. the base standing on the table).
  std::vector<std::pair<std::string, std::string>> allowed_contacts;

  /// Loads and validates a robot YAML. Every problem is reported at once as a ValidationError
  /// with file:line, key, value and expectation; a bad URDF gives an InputError naming it.
  static RobotConfig load(const std::filesystem::path& file);
  /// The robot YAML shipped with fewgrasp (robots/ur5/ur5.yaml in the source tree).
  static std::filesystem::path defaultUr5File();
};

}  // namespace fewgrasp::robot
