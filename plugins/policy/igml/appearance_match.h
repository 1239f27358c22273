#pragma once
/// @file Appearance matching: each branch's confidence weighted by how closely a query cell's
/// backbone features match those of the support's target cells (not in the paper).
///
/// Why: with the head alone adapted, nearly every wrong grasp of the shipped models was on the
/// wrong object, often another instance of the target's family (docs/RESULTS.md, "Where the
/// wrong grasps go"). The backbone is not adapted, so the support's and the query's features
/// can be compared directly; the best match over the target cells (not their mean) keeps the
/// different sides and views of one object apart.
#include <vector>

#include <torch/types.h>

#include "dihedral_average.h"

namespace fewgrasp::igml {

/// The unit-length features of each branch's target cells: `features` [N, C, h, w] of the
/// support images, `labels` [N, branches * (n + m), h, w] as makeLabels builds them (a cell is
/// a target cell when one of the branch's orientation channels is 1; widths and -1 do not
/// count). Returns one [K_b, C] tensor per branch, K_b = 0 where the branch has no target.
/// Throws UsageError when the shapes disagree.
std::vector<torch::Tensor> targetExemplars(const torch::Tensor& features, const torch::Tensor& labels,
                                           const PrimitiveChannels& layout);

/// The unit-length features of the cells of each branch's target object that lie away from the
/// demonstrated point: on the object's mask `masks` [N, branches, h, w] (1 where a cell lies on
/// the object) and at least two cells from every target cell of `labels`. They are what the
/// demonstration did not choose: other parts of the same object. One [K_b, C] tensor per
/// branch (K_b = 0 without a mask). Throws UsageError when the shapes disagree.
std::vector<torch::Tensor> otherPartExemplars(const torch::Tensor& features, const torch::Tensor& labels,
                                              const torch::Tensor& masks, const PrimitiveChannels& layout);

/// How the appearance weights are made.
struct AppearanceMatching {
  double gamma = 32;   ///< sharpness of the object match; 0 = no weighting at all
  /// Sharpness of the part match: 0 = off; else each weight is also multiplied by
  /// sigmoid(contrast * (c - c_other)), c_other the best cosine to the other parts.
  double contrast = 0;
};

/// Weights [N, branches, h, w] = ((1 + c) / (1 + c_top))^gamma for `features` [N, C, h, w], c the
/// largest cosine between the cell's features and the branch's exemplars, c_top the largest c
/// in that image (so its best-matching cell weighs 1); 1 for a branch without exemplars, and
/// everywhere for gamma = 0. With `matching.contrast` > 0 and `other_parts` for the branch, each
/// cell's weight is also multiplied by sigmoid(contrast * (c - c_other)) (point-level: a cell
/// that looks more like the demonstrated part than like the object's other parts), and the
/// product divided by its largest value in the image, so that the best cell still weighs 1.
/// Throws UsageError when the channels disagree.
torch::Tensor appearanceWeights(const torch::Tensor& features, const std::vector<torch::Tensor>& exemplars,
                                const AppearanceMatching& matching,
                                const std::vector<torch::Tensor>& other_parts = {});
/// The object match alone (contrast 0), as before part matching existed.
inline torch::Tensor appearanceWeights(const torch::Tensor& features, const std::vector<torch::Tensor>& exemplars,
                                       double gamma) {
  return appearanceWeights(features, exemplars, AppearanceMatching{gamma, 0.0});
}

}  // namespace fewgrasp::igml
