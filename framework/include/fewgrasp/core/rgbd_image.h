#pragma once
/// @file An RGB-D observation together with the camera that took it.
#include <opencv2/core.hpp>

#include "fewgrasp/core/camera.h"

namespace fewgrasp {

/// RGB (CV_8UC3, R-G-B order) and depth (CV_32FC1, metres, 0 = no reading) of one view.
struct RgbdImage {
  cv::Mat rgb;
  cv::Mat depth;
  CameraModel camera;

  int width() const { return rgb.cols; }
  int height() const { return rgb.rows; }
  /// Throws UsageError naming what is wrong if types or sizes disagree with the camera.
  void validate() const;
  /// Depth at a pixel, rounded to the nearest one and clamped to the image.
  float depthAt(double u, double v) const;
};

}  // namespace fewgrasp
