#pragma once
/// @file A world::Scene and the parallel gripper as MuJoCo MJCF text: the table, each object a
/// free body of its parts, the hand on a vertical slider with two force-limited fingers.
///
/// Parts become primitives where one is exact (a rectangular prism is a box) and convex meshes
/// otherwise: the outline's cross-sections stacked up the part's height profile (a dome, a
/// half-cylinder lying along x), split into triangles first when the outline is not convex
/// (MuJoCo collides a mesh by its convex hull). Each part keeps its mass and friction.
#include <string>
#include <vector>

#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/physics/contact_settings.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::physics {

/// Names in the generated model, used to find bodies, geoms, joints and actuators after
/// compiling. Object i is body "obj<i>"; its geoms are "obj<i>_part<k>_<piece>".
struct MjcfNames {
  static constexpr const char* hand = "hand";
  static constexpr const char* lift_joint = "lift";
  static constexpr const char* finger_a = "finger_a";  ///< on the -closing side, closes along +closing
  static constexpr const char* finger_b = "finger_b";
  static constexpr const char* palm = "palm";
  static constexpr const char* table = "table";
};

/// The geoms one part became: the object and part indices they stand for.
struct PartGeoms {
  int object = -1;
  int part = -1;
  std::vector<std::string> geoms;
};

/// MJCF of `scene` with the gripper; the hand's horizontal place and yaw are set on the compiled
/// model (body_pos, body_quat of "hand"), so one model serves every grasp in the scene. The hand's
/// frame: origin at the TCP (between the finger tips), x the closing direction, z up. `parts`, if
/// given, receives the geoms of every part.
/// `room` scales the contact and constraint room preallocated (MuJoCo 2.2 allocates a dense
/// njmax x njmax matrix per mjData, so it is kept near what a grasp needs; a caller that finds
/// it full compiles again with twice the room).
std::string sceneMjcf(const world::Scene& scene, const execution::GripperModel& gripper,
                      const ContactSettings& contact, std::vector<PartGeoms>* parts = nullptr, int room = 1);

}  // namespace fewgrasp::physics
