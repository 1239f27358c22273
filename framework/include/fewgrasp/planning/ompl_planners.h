#pragma once
/// @file OMPL geometric planners by name.
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace fewgrasp::planning {

/// Names accepted by allocateGeometricPlanner (OMPL 1.5 class names), sorted.
const std::vector<std::string>& geometricPlannerNames();
/// Throws InputError listing the accepted names if `name` is not one of them.
void checkPlannerName(const std::string& name);
/// A new planner of that class; throws InputError listing the names if unknown.
ompl::base::PlannerPtr allocateGeometricPlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

}  // namespace fewgrasp::planning
