#pragma once
/// @file Making torch runs reproducible and sizing its thread pool.
#include <cstdint>

namespace fewgrasp::learning {

/// Seeds torch's global generator (weight initialisation, any torch randomness). fewgrasp's own
/// sampling uses fewgrasp::Rng; together a seed fixes a run.
void seedTorch(std::uint64_t seed);

/// Sets torch's intra-op threads, and OpenBLAS's when it is the BLAS in use (1 while other
/// heavy jobs share the machine).
/// With threads > 1 the two pools spin beside each other: a libtorch matrix product (mm, matmul,
/// einsum) on a hot path slows the convolutions after it (docs/RESULTS.md, "Two thread pools");
/// a 1 x 1 convolution stays on libtorch's pool.
/// Throws InputError for threads < 1.
void setTorchThreads(int threads);

}  // namespace fewgrasp::learning
