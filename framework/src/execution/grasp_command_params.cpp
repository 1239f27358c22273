#include "fewgrasp/execution/grasp_command_params.h"

namespace fewgrasp::execution {

void addGraspCommandParams(plugin::ParamSchema& s) {
  s.number("grip_force_n", 60.0, "squeezing force of each finger pad (N)").range(1.0, 1000.0);
  s.number("finger_depth_m", 0.03, "finger tips go at most this far below the surface at the grasp point").range(0.0, 0.1);
  s.number("opening_margin_m", 0.01, "open this much wider than the decoded width").range(0.0, 0.05);
  s.flag("widen_to_clear", true,
         "open wider (within the stroke) where the depth image shows surface under a finger above the finger tips");
  s.flag("raise_to_clear", true,
         "where no opening clears the fingers, raise the finger tips (at most to 8 mm below the surface at the grasp "
         "point) until one does: a part lying on another object is pinched above it");
}

void readGraspCommandParams(const plugin::Params& p, GripperModel& gripper, CommandOptions& command) {
  gripper.grip_force_n = p.get<double>("grip_force_n");
  command.finger_depth_m = p.get<double>("finger_depth_m");
  command.opening_margin_m = p.get<double>("opening_margin_m");
  command.widen_to_clear = p.get<bool>("widen_to_clear");
  command.raise_to_clear = p.get<bool>("raise_to_clear");
}

}  // namespace fewgrasp::execution
