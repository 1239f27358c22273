#pragma once
/// @file Collision checking of the arm, gripper and obstacles with FCL.
///
/// Only geometry pairs FCL supports are ever formed: robot links are boxes, cylinders and
/// spheres (meshes are refused when the URDF is read) and every obstacle is a box. FCL
/// reports an unsupported pair as "no collision", so this matters (REFERENCE 7); the tests
/// check every pair type collides when it should.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fewgrasp/collision/box_obstacle.h"
#include "fewgrasp/robot/robot_config.h"
#include "fewgrasp/robot/robot_model.h"

namespace fcl {
template <typename S> class CollisionGeometry;
}

namespace fewgrasp::collision {

/// What a check found: the first colliding pair, by name.
struct CollisionReport {
  bool collision = false;
  std::string first;   ///< a robot link
  std::string second;  ///< another link or an obstacle
  std::string describe() const { return collision ? first + " with " + second : "no collision"; }
};

/// A cylinder carried by the robot (a held object), fixed to one link.
struct AttachedCylinder {
  std::string name;  ///< how reports name it, e.g. "held object"
  std::string link;  ///< the link it moves with (e.g. the TCP)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< centre in the link frame, axis along its z
  double radius = 0, length = 0;  ///< m, both > 0
};

/// Per-call workspace for CollisionWorld; one per thread.
struct CollisionData {
  explicit CollisionData(const robot::RobotModel& model) : robot(model) {}
  robot::RobotData robot;
  std::vector<Eigen::Isometry3d> shape_poses;
  std::size_t checks = 0;  ///< number of full checks made with this workspace
};

/// Immutable collision model: robot shapes, enabled self pairs and box obstacles.
///
/// Cheap bounding-sphere and box culling comes before FCL's narrow phase, so a full-robot
/// check usually calls FCL only for the few shapes near something.
class CollisionWorld {
 public:
  /// Robot shapes are inflated by `padding` (m). Throws InputError if a pair names an
  /// unknown link or obstacle.
  CollisionWorld(std::shared_ptr<const robot::RobotModel> model,
                 const std::vector<std::pair<std::string, std::string>>& disabled_pairs,
                 const std::vector<std::pair<std::string, std::string>>& allowed_contacts,
                 std::vector<BoxObstacle> obstacles, double padding = 0.0);
  /// The robot cell of a robot YAML: its fixed obstacles plus `scene` (e.g. from a heightmap).
  static CollisionWorld fromConfig(const robot::RobotConfig& config, const std::vector<BoxObstacle>& scene = {},
                                   double padding = 0.0);
  /// This world with other scene obstacles (robot geometry is shared, not copied).
  CollisionWorld withScene(const std::vector<BoxObstacle>& scene) const;
  /// This world with `shape` carried by the robot: checked (inflated by the padding) against
  /// every obstacle, with no allowed contacts, and against every link except those rigidly
  /// attached to it: the links that no arm joint moves relative to `shape.link` (for a held
  /// object, the wrist 3 link, flange, gripper and fingers; the object is between the fingers).
  /// Throws InputError for an unknown link or a size that is not > 0.
  CollisionWorld withAttached(const AttachedCylinder& shape) const;

  /// Full check: self collision plus every obstacle, for arm angles q and gripper opening.
  bool inCollision(CollisionData& data, const robot::JointVector& q, double opening,
                   CollisionReport* report = nullptr) const;
  /// Only robot-robot pairs.
  bool inSelfCollision(CollisionData& data, const robot::JointVector& q, double opening,
                       CollisionReport* report = nullptr) const;

  const robot::RobotModel& model() const { return *model_; }
  const std::shared_ptr<const robot::RobotModel>& modelPtr() const { return model_; }
  const std::vector<BoxObstacle>& obstacles() const { return obstacles_; }
  /// Obstacles that came from the configuration, not the scene.
  std::size_t fixedObstacleCount() const { return fixed_count_; }
  double padding() const { return padding_; }
  /// Robot link pairs that are checked (names), for reports and tests.
  std::vector<std::pair<std::string, std::string>> enabledSelfPairs() const;

  /// One robot primitive as FCL sees it (shared, immutable).
  struct RobotShape {
    int link = 0;
    std::shared_ptr<const fcl::CollisionGeometry<double>> geometry;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    double radius = 0;  ///< bounding sphere about origin (with padding)
    std::string name;   ///< an attached shape's name; empty for the link's own shapes
  };
  const std::vector<RobotShape>& robotShapes() const { return shapes_; }
  /// Enabled self-collision pairs as indices into robotShapes().
  const std::vector<std::pair<int, int>>& selfShapePairs() const { return self_pairs_; }
  /// How reports name robot shape s: its link, or an attached shape's name.
  const std::string& shapeName(std::size_t s) const;
  /// Whether robot shape s may touch obstacle o (an allowed contact).
  bool allowedContact(std::size_t s, std::size_t o) const { return skip_[s][o] != 0; }
  /// Poses of every robot shape in the base frame (after inCollision or poseShapes).
  void poseShapes(CollisionData& data, const robot::JointVector& q, double opening) const;

 private:
  struct Obstacle {
    std::shared_ptr<const fcl::CollisionGeometry<double>> geometry;
    Eigen::AlignedBox3d bounds;
  };
  bool checkObstacles(CollisionData& data, CollisionReport* report) const;
  bool checkSelf(CollisionData& data, CollisionReport* report) const;
  void setObstacles(std::vector<BoxObstacle> obstacles, const std::vector<std::pair<std::string, std::string>>& allowed);

  std::shared_ptr<const robot::RobotModel> model_;
  double padding_ = 0;
  std::vector<RobotShape> shapes_;
  std::vector<std::pair<int, int>> self_pairs_;  ///< shape indices
  std::vector<std::pair<std::string, std::string>> allowed_contacts_;
  std::vector<BoxObstacle> obstacles_;
  std::vector<Obstacle> fcl_obstacles_;
  std::vector<std::vector<char>> skip_;  ///< skip_[shape][obstacle]: an allowed contact
  std::size_t fixed_count_ = 0;
  /// Union of the scene obstacles' bounds: one test rejects a shape far from all clutter.
  Eigen::AlignedBox3d scene_bounds_;
};

}  // namespace fewgrasp::collision
