#include "quality_peaks_decoder.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "robot_frame.h"

namespace fewgrasp::quality_peaks {

plugin::ParamSchema QualityPeaksDecoder::schema() {
  plugin::ParamSchema s;
  s.number("quality_sigma", 2.0, "Gaussian sigma on the quality map (map pixels; 0 = none)").range(0, 50);
  s.number("angle_sigma", 2.0, "Gaussian sigma on cos 2θ and sin 2θ (map pixels; 0 = none)").range(0, 50);
  s.number("width_sigma", 1.0, "Gaussian sigma on the width map (map pixels; 0 = none)").range(0, 50);
  s.integer("min_distance", 20, "minimum distance between two peaks (map pixels)").range(1, 1000);
  s.number("threshold", 0.2, "smallest filtered quality that counts as a grasp").range(-10, 10);
  s.integer("max_grasps", 1, "grasps returned per branch, best first").range(1, 1000);
  s.path("calibration", std::string(""),
         "confidence calibration of the policy's checkpoint (e.g. grconvnet.calibration.yaml, written by fewgrasp "
         "calibrate): returned scores are probabilities that the grasp is right; empty = the filtered quality");
  return s;
}

QualityPeaksDecoder::QualityPeaksDecoder(const plugin::Params& p) {
  o_.quality_sigma = p.get<double>("quality_sigma");
  o_.angle_sigma = p.get<double>("angle_sigma");
  o_.width_sigma = p.get<double>("width_sigma");
  o_.min_distance = p.get<int>("min_distance");
  o_.threshold = p.get<double>("threshold");
  o_.max_grasps = p.get<int>("max_grasps");
  if (const auto file = p.path("calibration"); !file.empty())
    calibration_ = std::make_shared<const ScoreCalibration>(readCalibration(file));
}

std::vector<cv::Point> findPeaks(const cv::Mat& q, int d, double threshold, int max_peaks) {
  cv::Mat dilated;
  cv::dilate(q, dilated, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * d + 1, 2 * d + 1)));
  std::vector<std::pair<float, cv::Point>> candidates;
  for (int y = 0; y < q.rows; ++y)
    for (int x = 0; x < q.cols; ++x) {
      const float v = q.at<float>(y, x);
      if (v >= threshold && v >= dilated.at<float>(y, x)) candidates.push_back({v, {x, y}});
    }
  // Best first; ties in reading order so the result does not depend on sort stability.
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    return a.second.y != b.second.y ? a.second.y < b.second.y : a.second.x < b.second.x;
  });
  std::vector<cv::Point> kept;
  for (const auto& [v, p] : candidates) {
    if (int(kept.size()) >= max_peaks) break;
    const bool near = std::any_of(kept.begin(), kept.end(), [&](const cv::Point& k) {
      return std::max(std::abs(k.x - p.x), std::abs(k.y - p.y)) <= d;
    });
    if (!near) kept.push_back(p);
  }
  return kept;
}

namespace {
cv::Mat smooth(const cv::Mat& m, double sigma) {
  if (sigma <= 0) return m;
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}
}  // namespace

std::vector<DecodedGrasp> QualityPeaksDecoder::decode(const GraspMaps& maps, const RgbdImage& image) const {
  if (maps.encoding != MapEncoding::QualityAngleWidth)
    throw UsageError("quality_peaks decoder: maps are grasp primitives; expected QualityAngleWidth "
                     "(use the 'single' or 'two_point' decoder for IGML maps)");
  maps.validate();
  std::vector<DecodedGrasp> out;
  const double cw = maps.cellWidthPx(), ch = maps.cellHeightPx();
  for (std::size_t b = 0; b < maps.branches.size(); ++b) {
    const auto& m = maps.branches[b];
    const cv::Mat q = smooth(m[0], o_.quality_sigma);
    const cv::Mat c2 = smooth(m[1], o_.angle_sigma), s2 = smooth(m[2], o_.angle_sigma);
    const cv::Mat w = smooth(m[3], o_.width_sigma);
    for (const cv::Point& p : findPeaks(q, o_.min_distance, o_.threshold, o_.max_grasps)) {
      DecodedGrasp g;
      g.branch = int(b);
      g.pixel.x = (p.x + 0.5) * cw - 0.5;
      g.pixel.y = (p.y + 0.5) * ch - 0.5;
      const double theta = 0.5 * std::atan2(s2.at<float>(p), c2.at<float>(p)) * 180.0 / M_PI;
      g.pixel.angle_deg = wrapGraspAngleDeg(theta);
      g.pixel.width_px = std::max(0.0, double(w.at<float>(p)) * maps.width_scale_px);
      g.pixel.score = std::clamp(double(q.at<float>(p)), 0.0, 1.0);
      if (calibration_) g.pixel.score = calibration_->apply(g.pixel.score);  // keeps the order
      g.robot = toRobotFrame(g.pixel, image);
      out.push_back(g);
    }
  }
  return out;
}

}  // namespace fewgrasp::quality_peaks
