#pragma once
/// @file Dropping objects on the table in N, C and D arrangements, targets kept graspable.
#include <array>
#include <memory>
#include <vector>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/world/clutter.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::world {

/// Counts and spacing per clutter level.
struct ArrangementOptions {
  std::array<int, 2> distractors_n{1, 3};   ///< [min, max] distractors in N scenes
  std::array<int, 2> distractors_c{5, 8};
  std::array<int, 2> distractors_d{9, 13};
  double gap_n_m = 0.03;       ///< least gap between footprints in N scenes
  double gap_c_m = 0.006;      ///< ... in C scenes (D scenes let distractors overlap)
  double target_clearance_m = 0.012;  ///< free space kept around each target's footprint
  double margin_m = 0.012;     ///< objects stay this far inside the visible table
  double max_stack_m = 0.06;   ///< in D, a distractor may rest on others up to this height
  int attempts_per_object = 60;
  /// Throws InputError naming the option, value and constraint.
  void validate() const;
  std::array<int, 2> distractors(Clutter c) const;
};

/// What to put on the table.
struct ArrangementRequest {
  std::vector<std::shared_ptr<const ObjectModel>> targets;   ///< o1, o2 (placed first)
  std::vector<int> target_points;                            ///< designated point per target
  std::vector<std::shared_ptr<const ObjectModel>> distractor_pool;  ///< candidates
  Clutter clutter = Clutter::NonCluttered;
  /// Exact distractor count; -1 = draw from the clutter level's range (capped by the pool).
  int distractors = -1;
};

/// Outcome of arrange(): targets are never partial; distractors may be fewer than asked.
enum class ArrangementStatus { Placed, TargetsDidNotFit };

/// The arranged scene: targets are scene objects 0..targets-1, distractors follow.
struct Arrangement {
  ArrangementStatus status = ArrangementStatus::Placed;
  Scene scene;
  std::vector<std::size_t> distractors;  ///< indices into the request's distractor_pool
};

/// Places targets (apart from everything, their finger zones free), then distractors,
/// within the part of the table the camera sees.
Arrangement arrange(const ArrangementRequest& request, const ArrangementOptions& options,
                    const CameraModel& camera, Rng& rng);

}  // namespace fewgrasp::world
