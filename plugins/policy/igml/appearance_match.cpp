#include "appearance_match.h"

#include <torch/torch.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {

namespace {
torch::Tensor unitPerCell(const torch::Tensor& features) {
  return features / features.norm(2, /*dim=*/1, /*keepdim=*/true).clamp_min(1e-8);
}
}  // namespace

std::vector<torch::Tensor> targetExemplars(const torch::Tensor& features, const torch::Tensor& labels,
                                           const PrimitiveChannels& layout) {
  const std::int64_t per = layout.orientations + layout.widths;
  if (features.dim() != 4 || labels.dim() != 4 || features.size(0) != labels.size(0) ||
      features.size(2) != labels.size(2) || features.size(3) != labels.size(3) ||
      labels.size(1) != layout.branches * per)
    throw UsageError("targetExemplars: features [N, C, h, w] and labels [N, branches * (n + m), h, w] disagree");
  const torch::Tensor cells = unitPerCell(features).permute({0, 2, 3, 1});  // [N, h, w, C]
  std::vector<torch::Tensor> exemplars;
  for (int b = 0; b < layout.branches; ++b) {
    const torch::Tensor target = labels.narrow(1, b * per, layout.orientations).amax(1) > 0.5;  // [N, h, w]
    exemplars.push_back(cells.index({target}).contiguous());
  }
  return exemplars;
}

torch::Tensor appearanceWeights(const torch::Tensor& features, const std::vector<torch::Tensor>& exemplars,
                                double gamma) {
  if (features.dim() != 4) throw UsageError("appearanceWeights: features must be [N, C, h, w]");
  const torch::Tensor unit = unitPerCell(features);
  std::vector<torch::Tensor> weights;
  for (const torch::Tensor& e : exemplars) {
    if (e.size(0) == 0 || gamma == 0) {
      weights.push_back(torch::ones({features.size(0), features.size(2), features.size(3)}, features.options()));
      continue;
    }
    if (e.dim() != 2 || e.size(1) != features.size(1))
      throw UsageError("appearanceWeights: exemplars must be [K, " + std::to_string(features.size(1)) + "]");
    // The cosines as a 1 x 1 convolution, which runs on libtorch's own thread pool like the rest
    // of the network: as a matrix product it went to OpenBLAS, whose threads then spun beside
    // that pool and nearly doubled the time of the convolutions after it on two threads.
    const torch::Tensor best = torch::conv2d(unit, e.view({e.size(0), e.size(1), 1, 1})).amax(1);  // [N, h, w]
    // Relative to the image's best-matching cell, which keeps its confidence: the policy's
    // scores stay what pipelines' thresholds expect where the demonstrated object is seen.
    const torch::Tensor top = best.amax({1, 2}, /*keepdim=*/true);
    weights.push_back(((1.0 + best) / (1.0 + top).clamp_min(1e-6)).clamp_min(0).pow(gamma));
  }
  return torch::stack(weights, 1);
}

}  // namespace fewgrasp::igml
