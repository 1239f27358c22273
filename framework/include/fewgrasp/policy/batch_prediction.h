#pragma once
/// @file Prediction for several observations at once: an optional ability of a policy (found
/// by dynamic_cast, as TrainablePolicy is), and the call that uses it where it is there.
#include <vector>

#include "fewgrasp/core/grasp_maps.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/policy/policy.h"

namespace fewgrasp {

/// A policy whose network takes several observations as one batch: one pass instead of N, which
/// is what a GPU needs to be busy. Same thread rules as Policy.
class BatchPredictingPolicy {
 public:
  virtual ~BatchPredictingPolicy();
  /// The maps predict() gives for each image, in order, from the current weights.
  virtual std::vector<GraspMaps> predictBatch(const std::vector<const RgbdImage*>& images) = 0;
};

/// policy's predictBatch when it has one, else predict() on each image in turn.
std::vector<GraspMaps> predictAll(Policy& policy, const std::vector<const RgbdImage*>& images);

}  // namespace fewgrasp
