#pragma once
/// @file Requests and results of pick-and-place planning, shared by planners and executors.
///
/// Only Eigen and core types here, so executors need not see OMPL, FCL or urdfdom.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::planning {

/// Six arm joint angles (rad), base to wrist 3.
using ArmJoints = Eigen::Matrix<double, 6, 1>;

/// Outcome of a planning request. Everything but Success is an expected failure with a
/// reason, never an exception escaping the pipeline.
enum class PlanningStatus {
  Success,
  InvalidRequest,       ///< e.g. grasp wider than the stroke, no scene camera
  NoIk,                 ///< a target pose has no IK solution within the joint limits
  StartInCollision,     ///< the start configuration collides
  GoalInCollision,      ///< every IK solution of a target collides
  Timeout,              ///< the sampling planner found no path in time
  CartesianPathFailed,  ///< a straight-line leg broke IK continuity or collided
  ValidationFailed,     ///< the dense re-check of a returned path found a collision
};
/// "success", "no IK", "start in collision", ...
std::string toString(PlanningStatus status);

/// One timed waypoint: arm angles and speeds, and the gripper opening (m).
struct TrajectoryPoint {
  double time = 0;  ///< seconds from the start of the leg
  ArmJoints q = ArmJoints::Zero();
  ArmJoints qd = ArmJoints::Zero();
  double opening = 0;
};

/// A timed, validated trajectory for one leg (e.g. "descend").
struct LegTrajectory {
  std::string name;
  std::vector<TrajectoryPoint> points;
  double duration() const { return points.empty() ? 0.0 : points.back().time - points.front().time; }
};

/// The object in the gripper, as the planner checks it while carrying it (transport and place
/// legs): an upright cylinder around the object's footprint, from its bottom to its top. Relative
/// to the grasp: x along the grasp's yaw (the closing direction), y to its left, z up, origin at
/// the grasp position (the TCP when the fingers close).
struct HeldObject {
  Eigen::Vector2d centre_xy = Eigen::Vector2d::Zero();  ///< footprint centre (m)
  double radius = 0;                                    ///< footprint radius about centre_xy (m)
  double bottom_z = 0;  ///< lowest point, relative to the grasp position (m; < 0 below it)
  double top_z = 0;     ///< highest point (m)
  double length() const { return top_z - bottom_z; }
};

/// Plan home -> pre-grasp -> descend -> close -> lift -> transport -> place for one grasp.
struct PickPlaceRequest {
  InstanceGrasp grasp;               ///< TCP target, yaw of the closing direction, width
  /// Depth view of the scene; its obstacles come from the heightmap. Null: no scene obstacles.
  const RgbdImage* scene = nullptr;
  std::optional<ArmJoints> start;    ///< default: the robot's home
  std::optional<Eigen::Vector3d> place;  ///< TCP release point; default: above the bin centre
  bool approach_only = false;        ///< stop after "descend" (benchmarks, grasp-only tasks)
  /// What the gripper will carry. Set: transport and place are planned (and validated) with
  /// this shape attached to the tool, checked against every obstacle and the arm, and its whole
  /// footprint is taken out of the scene's heightmap once held. Unset: only arm and gripper.
  std::optional<HeldObject> held_object;
  std::uint64_t seed = 0;            ///< seeds the sampling planner: same seed, same plan
};

/// The result: a status with its reason and, on success, one trajectory per leg.
struct PickPlacePlan {
  PlanningStatus status = PlanningStatus::InvalidRequest;
  std::string reason;        ///< one line: what failed and why
  std::string failed_leg;    ///< the leg that failed, empty on success
  std::vector<LegTrajectory> legs;
  double planning_seconds = 0;
  bool ok() const { return status == PlanningStatus::Success; }
  /// Total path length of the TCP over all legs (m), filled by the planner.
  double tcp_path_length = 0;
  /// Joint-space path length over all legs (rad).
  double joint_path_length = 0;
};

}  // namespace fewgrasp::planning
