#pragma once
/// @file GR-ConvNet's input tensor (depth first, then RGB) and its training targets.
#include <vector>

#include <torch/torch.h>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::grconvnet {

/// The network input of one image: [4, size, size] float, channel 0 depth, 1..3 R, G, B.
/// The whole image is resized to size x size (area averaging). As in the authors' code,
/// depth (metres) has its mean subtracted and is clipped to [-1, 1]; missing depth readings
/// (0) take the mean first. RGB is scaled to [0, 1] and has its mean subtracted.
torch::Tensor inputTensor(const RgbdImage& image, int size);

/// How the training maps are drawn from grasp labels.
struct TargetOptions {
  int size = 224;                 ///< map side in pixels
  double width_scale_px = 150.0;  ///< width channel = opening in image pixels / this
  /// Jaw breadth of the drawn rectangle as a fraction of the opening (the Jacquard convention).
  double jaw_fraction = 0.5;
};

/// The four target maps [4, size, size]: quality (1 on the middle third of each grasp
/// rectangle), cos 2θ, sin 2θ and width / width_scale_px on the same cells, 0 elsewhere.
/// Grasps are in pixels of an image of `image_size`; θ follows fewgrasp's image convention
/// (counter-clockwise as seen from +u). Where rectangles overlap the later grasp wins.
torch::Tensor targetTensor(const std::vector<PlanarGrasp>& grasps, cv::Size image_size,
                           const TargetOptions& options);

}  // namespace fewgrasp::grconvnet
