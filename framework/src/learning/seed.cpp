#include "fewgrasp/learning/seed.h"

#include <ATen/Parallel.h>
#include <torch/utils.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {

void seedTorch(std::uint64_t seed) { torch::manual_seed(seed); }

void setTorchThreads(int threads) {
  if (threads < 1) throw InputError("threads = " + std::to_string(threads) + ": expected an integer >= 1");
  at::set_num_threads(threads);
}

}  // namespace fewgrasp::learning
