#pragma once
/// @file Every top-down grasp of an object that the world's outcome model holds: the
/// indiscriminate label set ("good grasps on every graspable object"), as opposed to the few
/// designated points a person would demonstrate.
///
/// A designated point is one spot; on a uniform box wall or hammer handle nothing in the
/// picture marks it, so a learner of indiscriminate grasps (GR-ConvNet) that is shown only
/// that spot is taught that its neighbours, which hold just as well, are bad. These grasps
/// are sampled over the whole object and kept when evaluateGrasp says Held.
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/world/labels.h"
#include "fewgrasp/world/object_model.h"

namespace fewgrasp::execution {

/// How goodGrasps samples candidates and sizes their openings.
struct GoodGraspOptions {
  double spacing_m = 0.005;      ///< grid of grasp centres over the footprint (finer than a 6 mm box wall)
  int angles = 6;                ///< closing directions tried at each centre, every 180/angles degrees
  double finger_depth_m = 0.03;  ///< tip height below the surface, as the executors' finger_depth_m
  /// Opening = the part's extent along the grasp line at tip height plus this; the
  /// designated points of the families use 14 to 20 mm.
  double width_margin_m = 0.016;
  double max_width_m = 0.082;    ///< wider grasps are not labelled (the families' largest designated opening)

  /// Throws UsageError naming the option whose value is out of range.
  void validate() const;
};

/// The grasps of `model`, lying alone on the table, that evaluateGrasp holds: centres on a
/// `spacing_m` grid over the footprint, `angles` closing directions each, the tips at
/// graspTipHeight of the surface there, opening sized to the part. Object frame (so they
/// follow the object to any pose). Deterministic: no random draws.
std::vector<world::ObjectGrasp> goodGrasps(const world::ObjectModel& model, const GripperModel& gripper,
                                           const GoodGraspOptions& options = {});

/// goodGrasps memoised per object id: a dataset shows each catalogue object in many scenes.
/// Safe to share between threads.
class GoodGraspCache {
 public:
  explicit GoodGraspCache(GripperModel gripper = {}, GoodGraspOptions options = {});
  /// The good grasps of `model` (computed on first use).
  const std::vector<world::ObjectGrasp>& of(const world::ObjectModel& model);

 private:
  GripperModel gripper_;
  GoodGraspOptions options_;
  std::mutex mutex_;
  std::unordered_map<std::string, std::vector<world::ObjectGrasp>> grasps_;
};

}  // namespace fewgrasp::execution
