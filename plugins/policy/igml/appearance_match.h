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

/// Weights [N, branches, h, w] = ((1 + c) / (1 + c_top))^gamma for `features` [N, C, h, w], c the
/// largest cosine between the cell's features and the branch's exemplars, c_top the largest c
/// in that image (so its best-matching cell weighs 1); 1 for a branch without exemplars, and
/// everywhere for gamma = 0. Throws UsageError when the channels disagree.
torch::Tensor appearanceWeights(const torch::Tensor& features, const std::vector<torch::Tensor>& exemplars,
                                double gamma);

}  // namespace fewgrasp::igml
