#pragma once
/// @file RGB-D observations as network input tensors, and tensors back to OpenCV maps.
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <torch/types.h>

#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::learning {

/// Which channels a network reads: R, G, B (scaled /255), then optionally depth (mm / 700).
enum class InputChannels { Rgb, Rgbd };

/// Depth is fed as millimetres divided by this (the authors' normalisation, REFERENCE §1).
inline constexpr double kDepthScaleMm = 700.0;

/// 3 for Rgb, 4 for Rgbd.
int channelCount(InputChannels channels);
/// "rgb" or "rgbd"; throws InputError naming the value otherwise.
InputChannels parseInputChannels(const std::string& text);
/// "rgb" or "rgbd".
std::string toString(InputChannels channels);

/// A [C, H, W] float32 tensor: R/255, G/255, B/255 and, for Rgbd, depth in mm / 700.
/// Throws UsageError (via RgbdImage::validate) for inconsistent images.
torch::Tensor imageToTensor(const RgbdImage& image, InputChannels channels);

/// Stacks several images of equal size into [N, C, H, W]; throws UsageError if sizes differ.
torch::Tensor imagesToBatch(const std::vector<const RgbdImage*>& images, InputChannels channels);

/// A 2-D float tensor as a CV_32FC1 matrix (deep copy; the tensor may be on any layout and
/// any device).
cv::Mat tensorToMat(const torch::Tensor& map);

}  // namespace fewgrasp::learning
