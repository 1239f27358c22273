#pragma once
/// @file A non-learned instance-grasping baseline: find the demonstrated object by rotated
/// template matching of its support crop, and carry the demonstrated grasp along.
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/plugin/params.h"
#include "fewgrasp/policy/policy.h"

namespace fewgrasp::template_match {

/// Settings of the matcher.
struct MatchOptions {
  int rotations = 16;            ///< template orientations over the full turn
  double scale = 0.5;            ///< images are matched at this scale (speed)
  double crop_margin_px = 6.0;   ///< added around the support mask's bounding box
  double crop_size_px = 96.0;    ///< square crop around the grasp when there is no mask
  double height_weight = 10.0;   ///< height above the table (m) times this is a 4th channel
  double width_scale_px = 150.0; ///< width channel = opening in image pixels / this
  double default_width_px = 64.0;  ///< opening used when a demonstration gives no pose
};

/// One support crop ready for matching (at the working scale).
struct Template {
  cv::Mat image;           ///< CV_32FC4: R, G, B in [0, 1], weighted height
  cv::Mat mask;            ///< CV_8UC1, non-zero where the object is
  cv::Point2d grasp_offset;///< demonstrated grasp point minus the crop centre (working pixels)
  double angle_deg = 0;    ///< demonstrated closing direction
  double width_px = 0;     ///< demonstrated opening (image pixels)
};

/// The four-channel matching image of an observation at `scale`: RGB / 255 and
/// height above the table (median depth) times `height_weight`.
cv::Mat matchingImage(const RgbdImage& image, double scale, double height_weight);

/// The crop of one demonstration (mask bounding box plus margin, or a square around the grasp).
Template makeTemplate(const RgbdImage& image, const DemonstratedGrasp& demo, const MatchOptions& options);

/// The matching baseline as a Policy. adapt() cuts one template per support image and branch;
/// predict() matches every template at every rotation (normalised cross-correlation with the
/// object mask, OpenCV TM_CCOEFF_NORMED;
/// placements over nearly uniform surface score 0) and writes, for each branch,
/// QualityAngleWidth maps (at the working scale) in which each cell holds the best match score of a template pose
/// that puts the demonstrated grasp point there, with that pose's rotated grasp angle and
/// the demonstrated width. Decode with quality_peaks.
class TemplateMatchPolicy : public Policy {
 public:
  explicit TemplateMatchPolicy(const plugin::Params& params);
  explicit TemplateMatchPolicy(const MatchOptions& options) : o_(options) {}
  static plugin::ParamSchema schema();

  PolicyInfo info() const override;
  void adapt(const SupportSet& support) override;
  /// Forgets the templates: predict() then gives all-zero maps.
  void reset() override;
  GraspMaps predict(const RgbdImage& image) override;

 private:
  MatchOptions o_;
  std::vector<std::vector<Template>> templates_;  ///< per branch
  int branches_ = 2;
};

}  // namespace fewgrasp::template_match
