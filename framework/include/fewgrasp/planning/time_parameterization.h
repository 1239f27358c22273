#pragma once
/// @file Timing a joint path within velocity and acceleration limits.
#include <string>
#include <vector>

#include "fewgrasp/planning/planning_types.h"

namespace fewgrasp::planning {

/// Times a piecewise-linear joint path that starts and ends at rest.
///
/// The trajectory model: joints move linearly between waypoints at constant velocity
/// v_k = dq_k / dt_k; acceleration at waypoint i is the finite difference
/// (v_i - v_{i-1}) / ((dt_{i-1} + dt_i) / 2), with v = 0 before the first and after the last
/// waypoint. Both stay within the limits (checked by checkDynamics). The schedule is a
/// path-speed profile (one unit of path per segment, uniform path acceleration inside a
/// segment) from a forward pass (speed up from rest) and a backward pass (slow to rest), with
/// half the acceleration limit for speeding up and half for direction changes at waypoints;
/// a final uniform slow-down removes what the discrete check would still flag. Paths should be
/// dense (see densify) so that speeding up and slowing down spread over many segments.
/// `openings` gives the gripper opening per waypoint (or one value for all).
LegTrajectory timeParameterize(const std::string& name, const std::vector<ArmJoints>& path,
                               const std::vector<double>& openings, const ArmJoints& max_velocity,
                               const ArmJoints& max_acceleration);

/// Inserts waypoints so that no joint moves more than max_step (rad) between two.
std::vector<ArmJoints> densify(const std::vector<ArmJoints>& path, double max_step);

/// Empty if the trajectory keeps the limits in the model above; otherwise one line saying
/// which segment or waypoint, which joint, the value and the limit.
std::string checkDynamics(const LegTrajectory& leg, const ArmJoints& max_velocity, const ArmJoints& max_acceleration,
                          double tolerance = 1e-6);

}  // namespace fewgrasp::planning
