#pragma once
/// @file Pinhole camera with its pose in the robot base frame; pixel <-> robot conversions.
#include <Eigen/Geometry>

namespace fewgrasp {

/// Pinhole intrinsics in pixels for an image of width x height.
struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

/// A calibrated camera: intrinsics plus the camera-to-robot-base transform.
/// Camera frame follows OpenCV: x right, y down, z forward (into the scene).
class CameraModel {
 public:
  CameraModel() = default;
  /// Throws InputError if the intrinsics are not positive or the size is empty.
  CameraModel(const PinholeIntrinsics& intrinsics, const Eigen::Isometry3d& robot_from_camera);

  const PinholeIntrinsics& intrinsics() const { return k_; }
  const Eigen::Isometry3d& robotFromCamera() const { return robot_from_camera_; }

  /// Point in the camera frame seen at pixel (u, v) at depth z (metres along the optical axis).
  Eigen::Vector3d pixelToCamera(double u, double v, double depth_m) const;
  /// Point in the robot base frame seen at pixel (u, v) at depth z.
  Eigen::Vector3d pixelToRobot(double u, double v, double depth_m) const;
  /// Pixel of a robot-frame point; throws UsageError if the point is behind the camera.
  Eigen::Vector2d robotToPixel(const Eigen::Vector3d& p_robot) const;
  /// Depth (camera z) of a robot-frame point.
  double depthOf(const Eigen::Vector3d& p_robot) const;
  /// Length in metres of a segment of `pixels` pixels seen at depth z, across the image.
  double pixelsToMetres(double pixels, double depth_m) const;
  /// Length in pixels of a segment of `metres` at depth z.
  double metresToPixels(double metres, double depth_m) const;
  /// Yaw in the robot frame (radians, about base z) of an image direction at angle_deg,
  /// measured in the image from +u towards -v (counter-clockwise as a person sees it),
  /// for a segment centred at pixel (u, v) on a surface at depth z.
  double imageAngleToRobotYaw(double angle_deg, double u, double v, double depth_m) const;

 private:
  PinholeIntrinsics k_;
  Eigen::Isometry3d robot_from_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace fewgrasp
