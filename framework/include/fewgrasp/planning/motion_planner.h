#pragma once
/// @file The planner kind: collision-free arm motions for executors.
///
/// An executor calls planPickPlace on the MotionPlanner the pipeline hands it; the request
/// and result types (planning_types.h) hold only Eigen and core types.
#include "fewgrasp/planning/planning_types.h"
#include "fewgrasp/plugin/plugin_api.h"

namespace fewgrasp {

/// A motion planner for pick-and-place with a parallel gripper.
class MotionPlanner : public plugin::PluginBase {
 public:
  using Interface = MotionPlanner;
  ~MotionPlanner() override;
  /// Planner name and settings, one line, for reports.
  virtual std::string describe() const = 0;
  /// Plans every leg of a pick and place. Thread safe: several threads may plan at once.
  /// Expected failures come back as a status with a reason; only misuse throws.
  virtual planning::PickPlacePlan planPickPlace(const planning::PickPlaceRequest& request) const = 0;
};

}  // namespace fewgrasp

namespace fewgrasp::plugin {
template <> struct KindOf<MotionPlanner> { static constexpr PluginKind value = PluginKind::Planner; };
}  // namespace fewgrasp::plugin
