#pragma once
/// @file A world the robot acts in: one task's scene, its demonstrations, and its state.
#include <string>
#include <vector>

#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/core/support_set.h"

namespace fewgrasp {

/// Ground truth for one target object in the current scene, when the source knows it.
struct TargetTruth {
  int branch = 0;
  std::string object_id;
  std::vector<PlanarGrasp> grasps;  ///< every designated grasp of the object, in pixels
  cv::Mat mask;                     ///< CV_8UC1
};

/// One episode of a task: what the camera sees now and what the person demonstrated.
/// Executors drive it; the world's response to actions is added by the world's own interface.
class Environment {
 public:
  virtual ~Environment();
  /// A short id for reports ("task_017/scene_03").
  virtual std::string id() const = 0;
  /// Renders or reads the current view.
  virtual RgbdImage observe() = 0;
  /// The demonstrations for this task, at most `shots` of them.
  virtual SupportSet support(int shots) = 0;
  /// Ground truth of the targets in the current view (empty if unknown, e.g. real data).
  virtual std::vector<TargetTruth> truth() const = 0;

  /// How many targets the episode asks for one after another, each with its own
  /// demonstrations (pick and place in a predefined order, paper §IV-C); 1 for one task.
  virtual int sequenceLength() const { return 1; }
  /// Makes target `i` of the sequence the current task: support() and truth() then describe
  /// it. Throws UsageError for i outside [0, sequenceLength()).
  virtual void selectInSequence(int i);

 protected:
  /// Throws UsageError naming this environment when i is outside [0, sequenceLength()).
  void checkSequenceIndex(int i) const;
};

}  // namespace fewgrasp
