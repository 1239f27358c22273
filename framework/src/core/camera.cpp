#include "fewgrasp/core/camera.h"

#include <cmath>
#include <sstream>

#include "fewgrasp/core/error.h"

namespace fewgrasp {

CameraModel::CameraModel(const PinholeIntrinsics& k, const Eigen::Isometry3d& robot_from_camera)
    : k_(k), robot_from_camera_(robot_from_camera) {
  if (!(k.fx > 0 && k.fy > 0) || k.width <= 0 || k.height <= 0) {
    std::ostringstream s;
    s << "camera intrinsics: fx=" << k.fx << " fy=" << k.fy << " width=" << k.width
      << " height=" << k.height << "; expected fx, fy > 0 and a non-empty image size";
    throw InputError(s.str());
  }
}

Eigen::Vector3d CameraModel::pixelToCamera(double u, double v, double z) const {
  return {(u - k_.cx) / k_.fx * z, (v - k_.cy) / k_.fy * z, z};
}

Eigen::Vector3d CameraModel::pixelToRobot(double u, double v, double z) const {
  return robot_from_camera_ * pixelToCamera(u, v, z);
}

Eigen::Vector2d CameraModel::robotToPixel(const Eigen::Vector3d& p_robot) const {
  const Eigen::Vector3d p = robot_from_camera_.inverse() * p_robot;
  if (p.z() <= 1e-9) throw UsageError("robotToPixel: point is behind the camera");
  return {k_.fx * p.x() / p.z() + k_.cx, k_.fy * p.y() / p.z() + k_.cy};
}

double CameraModel::depthOf(const Eigen::Vector3d& p_robot) const {
  return (robot_from_camera_.inverse() * p_robot).z();
}

double CameraModel::pixelsToMetres(double pixels, double z) const {
  return pixels * z / (0.5 * (k_.fx + k_.fy));
}

double CameraModel::metresToPixels(double metres, double z) const {
  return metres * 0.5 * (k_.fx + k_.fy) / z;
}

double CameraModel::imageAngleToRobotYaw(double angle_deg, double u, double v, double z) const {
  // Image angles are counter-clockwise as seen, i.e. towards -v.
  const double a = angle_deg * M_PI / 180.0;
  const double du = std::cos(a), dv = -std::sin(a);
  const Eigen::Vector3d p0 = pixelToRobot(u - du, v - dv, z);
  const Eigen::Vector3d p1 = pixelToRobot(u + du, v + dv, z);
  return std::atan2(p1.y() - p0.y(), p1.x() - p0.x());
}

}  // namespace fewgrasp
