#pragma once
/// @file GR-ConvNet's post-processing as a decoder: smoothing, then quality peaks.
#include <vector>

#include "fewgrasp/decoder/decoder.h"
#include <memory>

#include "fewgrasp/core/score_calibration.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::quality_peaks {

/// Settings of the post-processing; sigmas and distances are in map pixels.
struct PeakOptions {
  double quality_sigma = 2.0;
  double angle_sigma = 2.0;
  double width_sigma = 1.0;
  int min_distance = 20;
  double threshold = 0.2;
  int max_grasps = 1;
};

/// Peaks of a quality map: cells that are the maximum of their (2 d + 1)^2 neighbourhood,
/// at least `threshold`, then greedily kept best first if no kept peak lies within d cells
/// (Chebyshev distance, as a plateau can hold several equal maxima). At most max_peaks.
std::vector<cv::Point> findPeaks(const cv::Mat& quality, int min_distance, double threshold, int max_peaks);

/// Decodes QualityAngleWidth maps (any number of branches): Gaussian filtering of quality
/// (σ = 2), of cos 2θ and sin 2θ before θ = atan2(sin, cos) / 2 (σ = 2; filtering the two
/// components rather than the angle itself keeps the wrap at ±90° from being smeared), and
/// of width (σ = 1); then up to max_grasps peaks per branch, best first.
class QualityPeaksDecoder : public Decoder {
 public:
  explicit QualityPeaksDecoder(const plugin::Params& params);
  explicit QualityPeaksDecoder(const PeakOptions& options) : o_(options) {}
  static plugin::ParamSchema schema();
  std::vector<DecodedGrasp> decode(const GraspMaps& maps, const RgbdImage& image) const override;

 private:
  PeakOptions o_;
  std::shared_ptr<const ScoreCalibration> calibration_;  ///< null: the filtered quality
};

}  // namespace fewgrasp::quality_peaks
