#include "grconvnet_input.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::grconvnet {

torch::Tensor inputTensor(const RgbdImage& image, int size) {
  image.validate();
  if (size <= 0) throw UsageError("grconvnet inputTensor: size must be positive");
  const cv::Size out(size, size);

  cv::Mat depth;
  if (image.depth.empty()) {
    depth = cv::Mat::zeros(out, CV_32FC1);
  } else {
    cv::Mat valid = image.depth > 0.f;
    const double mean = cv::countNonZero(valid) ? cv::mean(image.depth, valid)[0] : 0.0;
    cv::Mat filled = image.depth.clone();
    filled.setTo(mean, ~valid);
    cv::resize(filled, depth, out, 0, 0, cv::INTER_AREA);
    depth -= cv::mean(depth)[0];
    cv::min(depth, 1.0, depth);
    cv::max(depth, -1.0, depth);
  }

  cv::Mat rgb;
  cv::resize(image.rgb, rgb, out, 0, 0, cv::INTER_AREA);
  rgb.convertTo(rgb, CV_32FC3, 1.0 / 255.0);
  const cv::Scalar m = cv::mean(rgb);
  rgb -= cv::Scalar(m[0], m[1], m[2]);
  std::vector<cv::Mat> channels;
  cv::split(rgb, channels);

  torch::Tensor t = torch::empty({4, size, size}, torch::kFloat32);
  const std::size_t plane = std::size_t(size) * size * sizeof(float);
  std::memcpy(t[0].data_ptr<float>(), depth.ptr<float>(), plane);
  for (int c = 0; c < 3; ++c) {
    cv::Mat ch = channels[c].isContinuous() ? channels[c] : channels[c].clone();
    std::memcpy(t[c + 1].data_ptr<float>(), ch.ptr<float>(), plane);
  }
  return t;
}

torch::Tensor targetTensor(const std::vector<PlanarGrasp>& grasps, cv::Size image_size,
                           const TargetOptions& o) {
  if (image_size.width <= 0 || image_size.height <= 0)
    throw UsageError("grconvnet targetTensor: empty image size");
  const cv::Size out(o.size, o.size);
  cv::Mat quality = cv::Mat::zeros(out, CV_32FC1), cos2 = quality.clone(),
          sin2 = quality.clone(), width = quality.clone();
  const double sx = double(o.size) / image_size.width, sy = double(o.size) / image_size.height;
  for (const PlanarGrasp& g : grasps) {
    const double a = g.angle_deg * M_PI / 180.0;
    // Closing direction in map pixels: image convention is counter-clockwise as seen, so the
    // v component is negative.
    const cv::Point2d along(std::cos(a) * sx, -std::sin(a) * sy);
    const cv::Point2d across(std::sin(a) * sx, std::cos(a) * sy);
    const cv::Point2d c(g.x * sx + 0.5 * sx - 0.5, g.y * sy + 0.5 * sy - 0.5);
    const double half_len = g.width_px / 3.0 / 2.0;  // middle third of the opening
    const double half_jaw = std::max(1.0, g.width_px * o.jaw_fraction / 2.0);
    const cv::Point corners[4] = {
        c + along * half_len + across * half_jaw, c + along * half_len - across * half_jaw,
        c - along * half_len - across * half_jaw, c - along * half_len + across * half_jaw};
    cv::Mat mask = cv::Mat::zeros(out, CV_8UC1);
    cv::fillConvexPoly(mask, corners, 4, cv::Scalar(255));
    if (cv::countNonZero(mask) == 0) {  // tiny grasp: at least its centre cell
      const cv::Point p(int(std::lround(c.x)), int(std::lround(c.y)));
      if (p.inside(cv::Rect(0, 0, o.size, o.size))) mask.at<std::uint8_t>(p) = 255;
    }
    quality.setTo(1.0, mask);
    cos2.setTo(std::cos(2 * a), mask);
    sin2.setTo(std::sin(2 * a), mask);
    width.setTo(g.width_px / o.width_scale_px, mask);
  }
  torch::Tensor t = torch::empty({4, o.size, o.size}, torch::kFloat32);
  const std::size_t plane = std::size_t(o.size) * o.size * sizeof(float);
  const cv::Mat* maps[4] = {&quality, &cos2, &sin2, &width};
  for (int i = 0; i < 4; ++i) std::memcpy(t[i].data_ptr<float>(), maps[i]->ptr<float>(), plane);
  return t;
}

}  // namespace fewgrasp::grconvnet
