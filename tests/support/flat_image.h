#pragma once
// A flat synthetic RGB-D picture for tests that need an image and a camera but no rendered
// world: uniform colour and depth seen through a centred pinhole camera.
#include <opencv2/core.hpp>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::test {

/// Where the test camera sits.
enum class CameraPose {
  Identity,     ///< camera frame = robot frame (pixel geometry only)
  LookingDown,  ///< 0.7 m above robot point (0.4, 0): camera x = robot x, camera y = -robot y
};

/// A `size` x `size` picture of uniform `colour` at `depth_m`, focal length `focal_px`,
/// principal point at the image centre.
inline RgbdImage flatImage(int size, double focal_px, float depth_m, const cv::Scalar& colour,
                           CameraPose pose = CameraPose::Identity) {
  PinholeIntrinsics k;
  k.fx = k.fy = focal_px;
  k.cx = k.cy = size / 2.0;
  k.width = k.height = size;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (pose == CameraPose::LookingDown) {
    T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    T.translation() << 0.4, 0.0, 0.7;
  }
  RgbdImage im;
  im.camera = CameraModel(k, T);
  im.rgb = cv::Mat(size, size, CV_8UC3, colour);
  im.depth = cv::Mat(size, size, CV_32FC1, cv::Scalar(depth_m));
  return im;
}

}  // namespace fewgrasp::test
