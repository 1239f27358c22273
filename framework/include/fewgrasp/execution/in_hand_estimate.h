#pragma once
/// @file Where the held object's second point (a peg's tip) will be relative to the gripper
/// once it is turned about the closing axis, predicted before the grasp from the pose refined
/// in depth and from what closing the fingers does to the object.
///
/// The closing fingers push the object along the closing direction until the grasped section
/// is centred between them (the outcome model, grasp_outcome.h): its midline then passes
/// through the tool centre point. The tip's offset from the TCP follows from the refined
/// p2, the midline, and the height of the tip's middle (half its top, for a part lying on its
/// side). The prediction's error is what the depth image got wrong (mostly the axis, whose
/// error the tip's distance from the grasp multiplies); the executor measures it against the
/// simulated hand in every episode (`in_hand_error_mm`), and a compliant search on contact
/// absorbs it.
#include <Eigen/Core>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/execution/pose_refinement.h"

namespace fewgrasp::execution {

/// The predicted in-hand pose: the TCP-to-p2 offset (robot frame) after the turn.
struct InHandEstimate {
  Eigen::Vector3d turned_offset = Eigen::Vector3d::Zero();
  double centring_shift_m = 0;  ///< how far the fingers are predicted to push the object along the closing direction
};

/// Predicts where p2 of `pose` ends up relative to the TCP of `command` after a turn of
/// `turn` (+1 / -1, as SimulatedArm::insert) about the closing axis.
InHandEstimate estimateTurnedSecondPoint(const RefinedPose& pose, const InstanceGrasp& command, int turn);

}  // namespace fewgrasp::execution
