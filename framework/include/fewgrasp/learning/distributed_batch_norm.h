#pragma once
/// @file Batch normalisation over a batch whose rows are shared out among the workers of a
/// data-parallel run (PyTorch's SyncBatchNorm): the mean and variance are those of the whole
/// batch, so N workers compute what one process computes with every row.
#include <string>

#include <torch/nn/modules/batchnorm.h>

#include "fewgrasp/learning/distributed.h"

namespace fewgrasp::learning {

/// `bn` applied to x [n, C, H, W], this worker's rows of the batch. In training mode in a group
/// of several, the statistics are summed over `group` (in float64: the sums and the count,
/// then the squared deviations from the global mean; their gradients are summed again in the
/// backward pass, so every rank runs the same backward), and `bn`'s running mean and unbiased
/// variance take the whole batch's values as torch's BatchNorm2d would. Otherwise (evaluation,
/// or a group of one) it is bn.forward(x). `what` names the layer in errors.
torch::Tensor distributedBatchNorm(torch::nn::BatchNorm2dImpl& bn, const torch::Tensor& x, ProcessGroup& group,
                                   const std::string& what);

}  // namespace fewgrasp::learning
