#pragma once
/// @file Pictures of a policy's grasp maps over the query image, for the Inspect page.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::serve {

/// The closing angle (degrees, [0, 180)) a branch's maps give at every cell, map resolution:
/// the best orientation bin for grasp primitives, ½·atan2(sin 2θ, cos 2θ) for QualityAngleWidth.
cv::Mat mapAngleDeg(const GraspMaps& maps, int branch);
/// The opening (pixels) at every cell: the best width class's width for grasp primitives,
/// the width channel times width_scale_px for QualityAngleWidth.
cv::Mat mapWidthPx(const GraspMaps& maps, int branch);

/// The three views of one branch, each an RGB image of the query's size.
struct BranchViews {
  cv::Mat heat;         ///< confidence as a colour heat map blended over the query
  cv::Mat orientation;  ///< angle as hue, brightness = confidence, over a grey query
  cv::Mat width;        ///< opening as a colour map (0 .. widest), brightness = confidence
};

/// The views of `branch` (maps upsampled to the image; confidence from
/// evaluation::displayConfidence). Throws UsageError if the maps lack the branch.
BranchViews branchViews(const GraspMaps& maps, int branch, const RgbdImage& query);

/// The query with each decoded grasp drawn to scale (closing line, jaws), o1 red, o2 blue,
/// labelled with its branch and score.
cv::Mat graspsOverlay(const RgbdImage& query, const std::vector<DecodedGrasp>& grasps);

/// An RGB image as PNG bytes.
std::string encodePng(const cv::Mat& rgb);

}  // namespace fewgrasp::serve
