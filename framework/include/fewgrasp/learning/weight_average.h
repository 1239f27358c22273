#pragma once
/// @file Running mean of a model's parameters over the last stretch of training (stochastic
/// weight averaging, Izmailov et al. 2018), shared by the trainers.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <torch/torch.h>

#include "fewgrasp/plugin/params.h"

namespace fewgrasp::learning {

/// Which steps are averaged: every `every`-th step from `from` on (after the update of that
/// step); from < 0 switches averaging off.
struct WeightAverageOptions {
  std::int64_t from = -1;
  std::int64_t every = 100;

  bool enabled() const { return from >= 0; }
  /// Whether the weights after `step` updates are taken into the mean.
  bool takes(std::size_t step) const;

  /// Declares `average_from` and `average_every`, so every trainer spells them the same way.
  static void declare(plugin::ParamSchema& schema);
  static WeightAverageOptions read(const plugin::Params& params);
};

/// The equal-weight mean of the parameter snapshots added so far (detached copies, so the
/// training graph is not kept alive).
class WeightAverage {
 public:
  /// Adds one snapshot; every call must pass tensors of the same shapes in the same order.
  /// Throws std::invalid_argument when they differ from the first snapshot's.
  void add(const std::vector<torch::Tensor>& params);
  /// How many snapshots the mean holds.
  std::int64_t count() const { return count_; }
  /// The mean, one tensor per parameter; empty before the first add().
  const std::vector<torch::Tensor>& mean() const { return mean_; }
  /// Restores a mean from a checkpoint (the tensors are taken as they are).
  void restore(std::vector<torch::Tensor> mean, std::int64_t count);

 private:
  std::vector<torch::Tensor> mean_;
  std::int64_t count_ = 0;
};

}  // namespace fewgrasp::learning
