#include <gtest/gtest.h>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/error.h"

using namespace fewgrasp;

namespace {
// A camera 0.7 m above the table looking straight down, image x along robot -y.
CameraModel topDown() {
  PinholeIntrinsics k{600, 600, 224, 224, 448, 448};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // camera z points down (-z robot)
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0.5, 0.0, 0.7);
  return CameraModel(k, T);
}
}  // namespace

TEST(Camera, PixelRobotRoundTrip) {
  const CameraModel cam = topDown();
  for (double u : {0.0, 100.5, 224.0, 447.0})
    for (double v : {3.0, 224.0, 400.25}) {
      const Eigen::Vector3d p = cam.pixelToRobot(u, v, 0.65);
      const Eigen::Vector2d px = cam.robotToPixel(p);
      EXPECT_NEAR(px.x(), u, 1e-9);
      EXPECT_NEAR(px.y(), v, 1e-9);
      EXPECT_NEAR(cam.depthOf(p), 0.65, 1e-12);
    }
}

TEST(Camera, PrincipalPointIsBelowTheCamera) {
  const Eigen::Vector3d p = topDown().pixelToRobot(224, 224, 0.7);
  EXPECT_NEAR(p.x(), 0.5, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
}

TEST(Camera, MetresPixelsConversionIsConsistent) {
  const CameraModel cam = topDown();
  EXPECT_NEAR(cam.pixelsToMetres(cam.metresToPixels(0.085, 0.6), 0.6), 0.085, 1e-12);
  EXPECT_NEAR(cam.metresToPixels(0.1, 0.6), 100.0, 1e-9);
}

TEST(Camera, ImageAngleMapsToRobotYaw) {
  const CameraModel cam = topDown();
  // Image +u is robot -y: yaw -90 deg. Image "up" (angle 90) is -v, i.e. robot +x: yaw 0.
  EXPECT_NEAR(cam.imageAngleToRobotYaw(0, 224, 224, 0.7), -M_PI / 2, 1e-9);
  EXPECT_NEAR(cam.imageAngleToRobotYaw(90, 224, 224, 0.7), 0.0, 1e-9);
}

TEST(Camera, RejectsBadIntrinsics) {
  EXPECT_THROW(CameraModel(PinholeIntrinsics{0, 600, 1, 1, 448, 448}, Eigen::Isometry3d::Identity()), InputError);
  EXPECT_THROW(CameraModel(PinholeIntrinsics{600, 600, 1, 1, 0, 448}, Eigen::Isometry3d::Identity()), InputError);
}

TEST(Camera, PointBehindCameraIsAnError) {
  EXPECT_THROW(topDown().robotToPixel(Eigen::Vector3d(0.5, 0, 1.0)), UsageError);
}
