#pragma once
/// @file `ompl_ur5`: the UR5 pick-and-place planning service as a planner plugin.
#include <memory>

#include "fewgrasp/planning/motion_planner.h"
#include "fewgrasp/planning/pick_place_planner.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::ompl_ur5 {

/// Planner plugin: reads the robot YAML and the planner settings, then plans every leg of a
/// pick and place with OMPL (joint space) and straight-line Cartesian legs, checked with FCL.
class OmplUr5Planner : public MotionPlanner {
 public:
  explicit OmplUr5Planner(const plugin::Params& params);
  static plugin::ParamSchema schema();
  /// The settings a Params holds (shared with `fewgrasp plan`).
  static planning::PlannerSettings settingsFrom(const plugin::Params& params);

  std::string describe() const override { return service_->describe(); }
  planning::PickPlacePlan planPickPlace(const planning::PickPlaceRequest& request) const override;
  const planning::PickPlacePlanner& service() const { return *service_; }

 private:
  std::unique_ptr<planning::PickPlacePlanner> service_;
};

}  // namespace fewgrasp::ompl_ur5
