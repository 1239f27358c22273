#pragma once
/// @file The basic loss, eq. (4), in numerically stable log-sigmoid form, averaged over every
/// output pixel as in eq. (5).
#include <torch/types.h>

namespace fewgrasp::igml {

/// Weighting factors of eq. (4): kappa for label 0, alpha for 1, nu for -1; the focal
/// exponent is 2 in the paper.
struct LossWeights {
  double kappa = 1.0;
  double alpha = 9.0;
  double nu = 9.0;
  double gamma = 2.0;
};

/// Mean over all elements of eq. (4) for logits z (ŷ = sigmoid(z)) and labels in {-1, 0, 1}
/// of the same shape (UsageError otherwise). log ŷ = log_sigmoid(z) and
/// log(1 - ŷ) = log_sigmoid(-z), so large |z| neither overflows nor gives NaN.
torch::Tensor focalLoss(const torch::Tensor& logits, const torch::Tensor& labels, const LossWeights& w);

}  // namespace fewgrasp::igml
