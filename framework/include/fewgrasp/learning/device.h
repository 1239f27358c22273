#pragma once
/// @file Where tensors live: the `device` parameter (cpu, cuda, cuda:N) parsed into a
/// torch::Device, with a clear error when this libtorch cannot give what was asked for.
#include <string>

#include <torch/types.h>

#include "fewgrasp/plugin/params.h"

namespace fewgrasp::learning {

/// "cpu", "cuda" or "cuda:N" as a torch::Device. Throws InputError naming the value when the
/// text is none of these, when CUDA is asked for but this libtorch was built without it or sees
/// no GPU (torch::cuda::is_available()), and when N is not below the number of visible GPUs.
torch::Device parseDevice(const std::string& text);

/// Declares the `device` key (default "cpu") with its doc line, so that every learned policy
/// spells it the same way.
void declareDevice(plugin::ParamSchema& schema);

/// The device a worker of a multi-process run uses: a plain "cuda" becomes cuda:(local_rank
/// modulo the visible GPUs), one GPU per local worker as torchrun's users expect; an explicit
/// index or the CPU is kept.
torch::Device deviceForLocalRank(const torch::Device& device, int local_rank);

/// "cpu", "cuda:0", ...: the form parseDevice reads back.
std::string toString(const torch::Device& device);

}  // namespace fewgrasp::learning
