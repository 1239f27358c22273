#include "fewgrasp/core/rgbd_image.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fewgrasp/core/error.h"

namespace fewgrasp {

void RgbdImage::validate() const {
  std::ostringstream s;
  if (rgb.empty() || rgb.type() != CV_8UC3) s << "rgb must be a non-empty CV_8UC3 image; ";
  if (!depth.empty() && depth.type() != CV_32FC1) s << "depth must be CV_32FC1 metres; ";
  if (!depth.empty() && depth.size() != rgb.size())
    s << "depth is " << depth.cols << "x" << depth.rows << " but rgb is " << rgb.cols << "x" << rgb.rows << "; ";
  const auto& k = camera.intrinsics();
  if (k.width != rgb.cols || k.height != rgb.rows)
    s << "camera is " << k.width << "x" << k.height << " but the image is " << rgb.cols << "x" << rgb.rows << "; ";
  const std::string msg = s.str();
  if (!msg.empty()) throw UsageError("RgbdImage: " + msg.substr(0, msg.size() - 2));
}

float RgbdImage::depthAt(double u, double v) const {
  if (depth.empty()) return 0.f;
  const int x = std::clamp(int(std::lround(u)), 0, depth.cols - 1);
  const int y = std::clamp(int(std::lround(v)), 0, depth.rows - 1);
  return depth.at<float>(y, x);
}

}  // namespace fewgrasp
