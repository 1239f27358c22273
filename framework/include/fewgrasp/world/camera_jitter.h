/// @file Per-example variation of the camera pose (height and tilt) for training data, so that a
/// policy does not learn one mounting's scale and perspective.
#pragma once

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/random.h"

namespace fewgrasp::world {

/// `camera` moved up or down by a height drawn uniformly in [-height_m, height_m] and turned
/// about its own centre by an angle drawn uniformly in [0, tilt_deg] about a horizontal axis of
/// random direction; intrinsics unchanged. Both 0 returns `camera` itself without drawing.
CameraModel jitterCamera(const CameraModel& camera, double height_m, double tilt_deg, Rng& rng);

}  // namespace fewgrasp::world
