#pragma once
/// @file The executor parameters that shape a grasp command (grip force, finger depth, opening
/// margin, widening to clear the object), declared and read in one place so that every
/// executor offers the same keys with the same defaults and limits.
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::execution {

/// Adds grip_force_n, finger_depth_m, opening_margin_m, widen_to_clear and raise_to_clear to `schema`.
void addGraspCommandParams(plugin::ParamSchema& schema);

/// Reads the keys addGraspCommandParams declared into `gripper` and `command`.
void readGraspCommandParams(const plugin::Params& params, GripperModel& gripper, CommandOptions& command);

}  // namespace fewgrasp::execution
