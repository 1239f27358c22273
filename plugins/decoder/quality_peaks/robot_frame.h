#pragma once
/// @file A pixel grasp to the robot frame through the image's camera.
#include <algorithm>
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::quality_peaks {

/// Depth under a grasp centre: the median of the valid readings in a 5x5 window (a single
/// pixel may be a hole or an edge), else the median of the whole image, else 0.
inline double depthUnder(const RgbdImage& image, double u, double v) {
  if (image.depth.empty()) return 0.0;
  auto median = [](std::vector<float>& vals) {
    std::nth_element(vals.begin(), vals.begin() + vals.size() / 2, vals.end());
    return double(vals[vals.size() / 2]);
  };
  std::vector<float> vals;
  const int cu = int(std::lround(u)), cv_ = int(std::lround(v));
  for (int y = cv_ - 2; y <= cv_ + 2; ++y)
    for (int x = cu - 2; x <= cu + 2; ++x)
      if (x >= 0 && y >= 0 && x < image.depth.cols && y < image.depth.rows && image.depth.at<float>(y, x) > 0)
        vals.push_back(image.depth.at<float>(y, x));
  if (!vals.empty()) return median(vals);
  for (int y = 0; y < image.depth.rows; y += 4)
    for (int x = 0; x < image.depth.cols; x += 4)
      if (image.depth.at<float>(y, x) > 0) vals.push_back(image.depth.at<float>(y, x));
  return vals.empty() ? 0.0 : median(vals);
}

/// IG_r of a pixel grasp: position at the surface depth, yaw of the closing direction, width
/// in metres, score copied. Without any depth the position stays at the origin.
inline InstanceGrasp toRobotFrame(const PlanarGrasp& g, const RgbdImage& image) {
  InstanceGrasp r;
  r.score = g.score;
  const double z = depthUnder(image, g.x, g.y);
  if (z <= 0) return r;
  r.position = image.camera.pixelToRobot(g.x, g.y, z);
  r.yaw_rad = image.camera.imageAngleToRobotYaw(g.angle_deg, g.x, g.y, z);
  r.width_m = image.camera.pixelsToMetres(g.width_px, z);
  return r;
}

}  // namespace fewgrasp::quality_peaks
