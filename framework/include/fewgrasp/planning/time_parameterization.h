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
/// waypoint. Both stay within the limits (checked by checkDynamics). Segment durations start
/// at the velocity bound and are stretched where acceleration is exceeded; paths should be
/// dense (see densify) so that speeding up and slowing down spread over several segments.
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
