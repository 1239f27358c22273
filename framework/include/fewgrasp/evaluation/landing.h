#pragma once
/// @file Where a predicted grasp went: the object under its centre, read from the scene's masks.
///
/// The metric (metric.h) says whether a branch is right. This says what a wrong one grasped:
/// its own target (at the wrong point, angle or width), the other target, a distractor of its
/// target's family (an instance mix-up, the mistake few-shot instance grasping exists to
/// avoid), another distractor, or the table. It is a diagnostic for examples.csv and
/// results.csv; no success depends on it. Unlike the metric's "confused", which only compares
/// distances to the targets' grasp points, it knows which object was grasped.
#include <optional>
#include <string>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/dataset/dataset.h"

namespace fewgrasp::evaluation {

/// What a branch's predicted grasp centre lies on.
enum class GraspLanding { NoPrediction, OwnTarget, OtherTarget, SameFamilyDistractor, OtherDistractor, Table };

/// "own target", "other target", "same-family distractor", "other distractor", "table" or
/// "no prediction".
std::string toString(GraspLanding landing);

/// The object under the centre of `prediction`, judged for `branch` (0 = o1, 1 = o2) of
/// `example`. A centre off every mask (between the fingers, beside a thin part) goes to the
/// object whose mask comes nearest to it within `snap_px`; beyond that it is the table. A
/// distractor is "same-family" when its family is that of the branch's target (none when the
/// target is not in the scene). Throws UsageError for a negative branch or snap_px.
GraspLanding landingOf(const std::optional<PlanarGrasp>& prediction, int branch, const dataset::ExampleData& example,
                       double snap_px);

}  // namespace fewgrasp::evaluation
