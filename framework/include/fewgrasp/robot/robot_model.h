#pragma once
/// @file An immutable kinematic tree read from URDF, and its per-call workspace.
///
/// Pinocchio's split: RobotModel never changes after loading and may be shared by threads;
/// RobotData holds the link poses of one evaluation and belongs to one caller.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fewgrasp/robot/joints.h"

namespace fewgrasp::robot {

/// The primitive shapes a link may carry (meshes are refused: see collision/).
enum class ShapeType { Box, Cylinder, Sphere };

/// One collision primitive of a link, in the link frame.
struct LinkShape {
  ShapeType type = ShapeType::Box;
  /// Box: full side lengths (x, y, z). Cylinder: (radius, length along local z, 0).
  /// Sphere: (radius, 0, 0).
  Eigen::Vector3d dims = Eigen::Vector3d::Zero();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /// Radius of a sphere about origin.translation() that holds the whole shape.
  double boundingRadius() const;
};

/// How a link moves relative to its parent.
enum class LinkMotion { Root, Fixed, ArmJoint, Finger };

/// One link of the tree with the joint that attaches it to its parent.
struct ModelLink {
  std::string name;
  std::string joint_name;  ///< empty for the root
  int parent = -1;         ///< index into RobotModel::links(); -1 for the root
  LinkMotion motion = LinkMotion::Root;
  int arm_index = -1;      ///< 0..5 for arm joints
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();  ///< parent frame -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                  ///< unit, in the joint frame
  std::vector<LinkShape> shapes;
};

/// Names that select the planning chain inside a URDF.
struct ChainNames {
  std::string base_link = "base_link";
  std::string tip_link = "tool0";  ///< the flange, where analytic IK is solved
  std::string tcp_link = "tcp";    ///< tool centre point, rigidly attached to the tip
};

/// Immutable kinematic tree of a 6-axis arm with a parallel gripper, read with urdfdom.
///
/// Links are stored parents-first. The chain base -> tip must hold exactly six revolute
/// joints with limits; every prismatic joint elsewhere is a gripper finger that moves by
/// half the commanded opening along its axis; all other joints must be fixed.
class RobotModel {
 public:
  /// Reads a URDF file; throws InputError naming the file and what is wrong.
  static RobotModel fromUrdfFile(const std::filesystem::path& file, const ChainNames& chain = {});
  /// Parses URDF text; `source` names it in error messages.
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source,
                                   const ChainNames& chain = {});

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<ModelLink>& links() const { return links_; }
  /// Index of a link, or -1.
  int linkIndex(const std::string& name) const;
  /// Index of a link; throws InputError naming the link and the ones that exist.
  int requireLink(const std::string& name) const;
  int baseIndex() const { return base_; }
  int tipIndex() const { return tip_; }
  int tcpIndex() const { return tcp_; }
  /// Fixed transform tip (flange) -> TCP.
  const Eigen::Isometry3d& tipToTcp() const { return tip_to_tcp_; }

  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const JointVector& lowerLimits() const { return lower_; }
  const JointVector& upperLimits() const { return upper_; }
  const JointVector& velocityLimits() const { return velocity_; }
  const JointVector& effortLimits() const { return effort_; }
  /// Largest opening of the gripper (twice the finger joints' upper limit), metres.
  double maxOpening() const { return max_opening_; }
  bool withinLimits(const JointVector& q, double tolerance = 0.0) const;

 private:
  RobotModel() = default;
  std::string name_, source_;
  std::vector<ModelLink> links_;
  std::vector<std::string> joint_names_;
  JointVector lower_, upper_, velocity_, effort_;
  double max_opening_ = 0;
  int base_ = -1, tip_ = -1, tcp_ = -1;
  Eigen::Isometry3d tip_to_tcp_ = Eigen::Isometry3d::Identity();
};

/// Per-call workspace: the pose of every link in the base frame after forwardKinematics.
struct RobotData {
  explicit RobotData(const RobotModel& model) : link_poses(model.links().size(), Eigen::Isometry3d::Identity()) {}
  std::vector<Eigen::Isometry3d> link_poses;
};

/// Poses of every link (relative to the root link) for joint angles q and gripper opening (m).
void forwardKinematics(const RobotModel& model, RobotData& data, const JointVector& q, double opening);
/// Pose of the TCP relative to the root, from the URDF tree.
Eigen::Isometry3d tcpPose(const RobotModel& model, const JointVector& q);

}  // namespace fewgrasp::robot
