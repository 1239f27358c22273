#pragma once
/// @file Test-time augmentation over the square's eight symmetries (four quarter turns, each
/// also mirrored): predict each, map it back, average.
///
/// Training already turns and mirrors every image (dataset::AugmentationOptions), so each of
/// the eight views is one the network was taught on; their average is a steadier map. With n
/// orientation bins of 180/n degrees a mirror and (for even n) a quarter turn move the bins
/// exactly onto each other, so nothing is interpolated.
#include <functional>

#include <torch/torch.h>

namespace fewgrasp::igml {

/// Grasp-primitive channel layout of the maps being averaged.
struct PrimitiveChannels {
  int branches = 2;
  int orientations = 6;  ///< n: orientation maps first in each branch, bin i at 180/n * i degrees
  int widths = 3;        ///< m: then the width maps, left as they are
};

/// The mean over the eight symmetries T of T⁻¹(predict(T(x))), where T⁻¹ also moves each
/// orientation map to the bin of the original image, for each of the N images of `x`
/// [N, C, S, S] (square): `predict` returns [N, branches * (n + m), s, s] maps whose cells tile
/// the image evenly for a view of the N images. Throws UsageError for a non-square input or an
/// odd n (a quarter turn would fall between bins). `one_batch`: `predict` gets the eight views
/// as one batch [8N, C, S, S], view by view (faster; only for a network whose outputs do not
/// depend on the rest of the batch, i.e. no batch statistics).
torch::Tensor dihedralAverage(const torch::Tensor& x, const PrimitiveChannels& layout,
                              const std::function<torch::Tensor(const torch::Tensor&)>& predict,
                              bool one_batch = false);

/// The eight symmetries of a support batch: images `x` [N, C, S, S] and their label maps `y`
/// [N, branches * (n + m), s, s] turned and mirrored together, the orientation maps moved to
/// the bins of the turned image. Returns [8N, ...] both, the untouched batch first. Throws
/// UsageError as dihedralAverage does, or when x and y disagree on N.
std::pair<torch::Tensor, torch::Tensor> dihedralViews(const torch::Tensor& x, const torch::Tensor& y,
                                                      const PrimitiveChannels& layout);

}  // namespace fewgrasp::igml
