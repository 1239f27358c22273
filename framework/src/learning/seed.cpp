#include "fewgrasp/learning/seed.h"

#include <dlfcn.h>

#include <ATen/Parallel.h>
#include <torch/utils.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {

void seedTorch(std::uint64_t seed) { torch::manual_seed(seed); }

void setTorchThreads(int threads) {
  if (threads < 1) throw InputError("threads = " + std::to_string(threads) + ": expected an integer >= 1");
  at::set_num_threads(threads);
  // libtorch's matrix products go to OpenBLAS (pthread build), whose own pool defaults to one
  // thread per core and spins in sched_yield between calls: with --threads 1 a run still took
  // both cores. Looked up at run time because the BLAS behind libblas.so.3 is chosen by Debian's
  // alternatives and need not be OpenBLAS.
  using SetBlasThreads = void (*)(int);
  if (auto* set = reinterpret_cast<SetBlasThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(threads);
}

}  // namespace fewgrasp::learning
