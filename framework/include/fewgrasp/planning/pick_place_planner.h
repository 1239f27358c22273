#pragma once
/// @file The planning service: pick-and-place trajectories for the UR5 with OMPL and FCL.
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/collision/collision_world.h"
#include "fewgrasp/collision/heightmap.h"
#include "fewgrasp/planning/planning_types.h"
#include "fewgrasp/robot/robot_config.h"
#include "fewgrasp/robot/ur5_kinematics.h"

namespace fewgrasp::planning {

/// Settings of the planning service (from the planner plugin's YAML parameters).
struct PlannerSettings {
  std::string planner = "RRTConnect";  ///< any OMPL geometric planner by class name
  double timeout = 1.0;                ///< seconds per joint-space leg
  /// OMPL's state validity checking resolution, a fraction of the state space's extent.
  double validity_resolution = 0.01;
  bool simplify = true;                ///< SimpleSetup::simplifySolution after solve
  double simplify_time = 0.05;         ///< seconds allowed for simplification
  int max_attempts = 3;                ///< re-plans (resolution / 4 each) if the dense check fails
  double approach_height = 0.10;       ///< pre-grasp and pre-place: this far above the target (m)
  double lift_height = 0.10;           ///< lift after closing (m)
  double place_height = 0.05;          ///< release: TCP this far above the bin rim (m)
  double opening_margin = 0.02;        ///< open this much wider than the grasp width (m)
  double cartesian_step = 0.005;       ///< TCP step of straight-line legs (m)
  double max_joint_jump = 0.1;         ///< largest joint change per Cartesian step (rad)
  double close_time = 0.5;             ///< seconds to close or open the gripper
  double dense_joint_step = 0.5 * 3.14159265358979323846 / 180.0;  ///< final check step (rad)
  double dense_tcp_step = 0.005;       ///< final check TCP step (m)
  double timing_step = 0.05;           ///< joint paths are resampled to this step before timing (rad)
  double padding = 0.0;                ///< robot shapes inflated by this (m)
  /// Half sides (closing direction, across) of the region around the grasp cleared from the
  /// heightmap once the object is held: the held object is not an obstacle to its gripper.
  Eigen::Vector2d held_clear_half{0.06, 0.045};
  collision::HeightmapOptions heightmap;
  /// Throws InputError naming the setting, its value and the constraint.
  void validate() const;
};

/// Statistics of one plan call, for benchmarks.
struct PlanStats {
  std::size_t collision_checks = 0;
  int joint_legs = 0;
  int replans = 0;  ///< joint legs re-planned because the dense check rejected a path
};

/// Plans pick and place for one robot cell. Immutable after construction (the robot model,
/// its fixed collision world and the kinematics are shared); every call builds its own
/// workspaces, so plan() may run on several threads at once.
class PickPlacePlanner {
 public:
  PickPlacePlanner(std::shared_ptr<const robot::RobotConfig> config, PlannerSettings settings);

  /// The whole task, leg by leg; failures come back as a status with a reason.
  PickPlacePlan plan(const PickPlaceRequest& request, PlanStats* stats = nullptr) const;

  // Building blocks, public for tests, benchmarks and pictures.
  /// TCP pose of a top-down grasp: tool z down, closing direction (tool x) at `yaw`.
  static Eigen::Isometry3d topDownTcp(const Eigen::Vector3d& position, double yaw);
  /// Flange pose that puts the TCP at `tcp`.
  Eigen::Isometry3d flangeFor(const Eigen::Isometry3d& tcp) const;
  /// The fixed cell plus obstacles from the depth image (none if image is null); with
  /// `held` set, the region around that grasp is cleared first.
  collision::CollisionWorld sceneWorld(const RgbdImage* image, const InstanceGrasp* held = nullptr) const;
  /// As above, and with `object` (relative to `held`, the grasp as executed) the whole
  /// footprint of the object is cleared too: once lifted it is no obstacle to itself.
  collision::CollisionWorld sceneWorld(const RgbdImage* image, const InstanceGrasp* held,
                                       const HeldObject* object) const;
  /// `world` with `object` attached to the TCP as a cylinder ("held object"), for a TCP that
  /// closed on it at `held` (its yaw may be the request's turned by pi).
  collision::CollisionWorld carryingWorld(const collision::CollisionWorld& world, const HeldObject& object,
                                          const InstanceGrasp& request_grasp, double tcp_yaw) const;
  /// Legs planned with the held object attached (when the request gives one).
  static bool carriesObject(const std::string& leg) { return leg == "transport" || leg == "place"; }

  /// A timed joint-space leg from start to goal with the sampling planner.
  struct LegOutcome {
    PlanningStatus status = PlanningStatus::InvalidRequest;
    std::string reason;
    LegTrajectory trajectory;
  };
  LegOutcome planJointLeg(const std::string& name, const collision::CollisionWorld& world, const ArmJoints& start,
                          const ArmJoints& goal, double opening, std::uint64_t seed, PlanStats* stats = nullptr) const;
  /// A timed straight-line TCP leg from the TCP pose of `start` to `to` (same orientation
  /// path by slerp), each step IK-continuous and collision checked.
  LegOutcome planCartesianLeg(const std::string& name, const collision::CollisionWorld& world, const ArmJoints& start,
                              const Eigen::Isometry3d& to, double opening) const;

  const robot::RobotConfig& config() const { return *config_; }
  const PlannerSettings& settings() const { return settings_; }
  const robot::Ur5Kinematics& kinematics() const { return ik_; }
  const collision::CollisionWorld& fixedWorld() const { return fixed_world_; }
  /// One line for reports: planner name and settings.
  std::string describe() const;

 private:
  /// Dense check of a joint path with the fast checker; empty if valid.
  std::string denseCheck(const collision::CollisionWorld& world, const std::vector<ArmJoints>& path,
                         double opening) const;
  LegTrajectory timed(const std::string& name, const std::vector<ArmJoints>& path,
                      const std::vector<double>& openings) const;

  std::shared_ptr<const robot::RobotConfig> config_;
  PlannerSettings settings_;
  robot::Ur5Kinematics ik_;
  collision::CollisionWorld fixed_world_;
};

}  // namespace fewgrasp::planning
