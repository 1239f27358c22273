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

std::vector<torch::Tensor> otherPartExemplars(const torch::Tensor& features, const torch::Tensor& labels,
                                              const torch::Tensor& masks, const PrimitiveChannels& layout) {
  const std::int64_t per = layout.orientations + layout.widths;
  if (features.dim() != 4 || labels.dim() != 4 || masks.dim() != 4 || masks.size(0) != features.size(0) ||
      masks.size(1) != layout.branches || masks.size(2) != features.size(2) || masks.size(3) != features.size(3) ||
      labels.size(1) != layout.branches * per)
    throw UsageError("otherPartExemplars: features [N, C, h, w], labels and masks [N, branches, h, w] disagree");
  const torch::Tensor cells = unitPerCell(features).permute({0, 2, 3, 1});  // [N, h, w, C]
  std::vector<torch::Tensor> out;
  for (int b = 0; b < layout.branches; ++b) {
    const torch::Tensor target = labels.narrow(1, b * per, layout.orientations).amax(1, /*keepdim=*/true);  // [N, 1, h, w]
    // Two cells from a target cell: its 5 x 5 neighbourhood is left out.
    const torch::Tensor near = torch::max_pool2d(target, 5, 1, 2).squeeze(1) > 0.5;
    const torch::Tensor other = (masks.select(1, b) > 0.5).logical_and(near.logical_not());
    out.push_back(cells.index({other}).contiguous());
  }
  return out;
}

namespace {

// The largest cosine of each cell of `unit` [N, C, h, w] to the rows of `e` [K, C]: [N, h, w].
torch::Tensor bestCosine(const torch::Tensor& unit, const torch::Tensor& e) {
  if (e.dim() != 2 || e.size(1) != unit.size(1))
    throw UsageError("appearanceWeights: exemplars must be [K, " + std::to_string(unit.size(1)) + "]");
  // The cosines as a 1 x 1 convolution, which runs on libtorch's own thread pool like the rest
  // of the network: as a matrix product it went to OpenBLAS, whose threads then spun beside
  // that pool and nearly doubled the time of the convolutions after it on two threads.
  return torch::conv2d(unit, e.view({e.size(0), e.size(1), 1, 1})).amax(1);
}

}  // namespace

torch::Tensor appearanceWeights(const torch::Tensor& features, const std::vector<torch::Tensor>& exemplars,
                                const AppearanceMatching& matching, const std::vector<torch::Tensor>& other_parts) {
  if (features.dim() != 4) throw UsageError("appearanceWeights: features must be [N, C, h, w]");
  if (!other_parts.empty() && other_parts.size() != exemplars.size())
    throw UsageError("appearanceWeights: other parts for " + std::to_string(other_parts.size()) + " branches, exemplars for " +
                     std::to_string(exemplars.size()));
  const torch::Tensor unit = unitPerCell(features);
  std::vector<torch::Tensor> weights;
  for (std::size_t b = 0; b < exemplars.size(); ++b) {
    const torch::Tensor& e = exemplars[b];
    if (e.size(0) == 0 || matching.gamma == 0) {
      weights.push_back(torch::ones({features.size(0), features.size(2), features.size(3)}, features.options()));
      continue;
    }
    const torch::Tensor best = bestCosine(unit, e);  // [N, h, w]
    // Relative to the image's best-matching cell, which keeps its confidence: the policy's
    // scores stay what pipelines' thresholds expect where the demonstrated object is seen.
    const torch::Tensor top = best.amax({1, 2}, /*keepdim=*/true);
    torch::Tensor w = ((1.0 + best) / (1.0 + top).clamp_min(1e-6)).clamp_min(0).pow(matching.gamma);
    if (matching.contrast > 0 && !other_parts.empty() && other_parts[b].size(0) > 0) {
      // Point level: the object match alone lights the whole object (its features say which
      // object more than which part); the other parts of the demonstrated object say which
      // cells the person did not choose.
      const torch::Tensor part = torch::sigmoid(matching.contrast * (best - bestCosine(unit, other_parts[b])));
      w = w * part;
      w = w / w.amax({1, 2}, /*keepdim=*/true).clamp_min(1e-12);
    }
    weights.push_back(w);
  }
  return torch::stack(weights, 1);
}

}  // namespace fewgrasp::igml
