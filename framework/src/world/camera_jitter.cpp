#include "fewgrasp/world/camera_jitter.h"

#include <Eigen/Geometry>
#include <cmath>

namespace fewgrasp::world {

CameraModel jitterCamera(const CameraModel& camera, double height_m, double tilt_deg, Rng& rng) {
  if (height_m <= 0 && tilt_deg <= 0) return camera;
  // Always three draws, so that the height of an example does not depend on
  // whether tilt is on.
  const double dz = rng.uniform(-1.0, 1.0) * height_m;
  const double tilt = rng.uniform(0.0, 1.0) * tilt_deg * M_PI / 180.0;
  const double axis_yaw = rng.uniform(0.0, 2.0 * M_PI);
  Eigen::Isometry3d pose = camera.robotFromCamera();
  pose.translation().z() += dz;
  // A turn about a horizontal robot-frame axis through the camera centre tips
  // the optical axis away from straight down by `tilt`, whichever way the
  // camera was mounted.
  const Eigen::Vector3d axis(std::cos(axis_yaw), std::sin(axis_yaw), 0.0);
  pose.linear() = Eigen::AngleAxisd(tilt, axis).toRotationMatrix() * pose.linear();
  return CameraModel(camera.intrinsics(), pose);
}

}  // namespace fewgrasp::world
