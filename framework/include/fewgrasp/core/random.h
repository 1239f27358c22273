#pragma once
/// @file Seeded random numbers that give the same sequence on every platform.
#include <cstdint>
#include <vector>

namespace fewgrasp {

/// SplitMix64-seeded xoshiro256** generator with its own distributions.
/// std::uniform_real_distribution and friends are implementation-defined, so datasets made
/// with them could differ between standard libraries; these are written out here instead.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  /// A generator for a sub-stream (e.g. one task), independent of how much this one was used.
  Rng fork(std::uint64_t stream) const;
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  double uniform(double lo, double hi);
  /// Uniform integer in [lo, hi] inclusive.
  std::int64_t integer(std::int64_t lo, std::int64_t hi);
  double normal(double mean = 0.0, double stddev = 1.0);
  bool bernoulli(double p);
  /// Fisher–Yates shuffle of indices 0..n-1.
  std::vector<std::size_t> permutation(std::size_t n);

 private:
  std::uint64_t seed_;
  std::uint64_t s_[4];
};

}  // namespace fewgrasp
