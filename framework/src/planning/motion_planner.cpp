#include "fewgrasp/planning/motion_planner.h"

namespace fewgrasp {
// Out-of-line destructor: one vtable and type_info, in libfewgrasp (see policy.cpp).
MotionPlanner::~MotionPlanner() = default;
}  // namespace fewgrasp

namespace fewgrasp::planning {

std::string toString(PlanningStatus status) {
  switch (status) {
    case PlanningStatus::Success: return "success";
    case PlanningStatus::InvalidRequest: return "invalid request";
    case PlanningStatus::NoIk: return "no IK";
    case PlanningStatus::StartInCollision: return "start in collision";
    case PlanningStatus::GoalInCollision: return "goal in collision";
    case PlanningStatus::Timeout: return "timeout";
    case PlanningStatus::CartesianPathFailed: return "Cartesian path failed";
    case PlanningStatus::ValidationFailed: return "validation failed";
  }
  return "unknown";
}

}  // namespace fewgrasp::planning
