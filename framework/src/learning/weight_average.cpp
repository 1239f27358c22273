#include "fewgrasp/learning/weight_average.h"

#include <stdexcept>
#include <string>

namespace fewgrasp::learning {

bool WeightAverageOptions::takes(std::size_t step) const {
  if (!enabled() || std::int64_t(step) < from) return false;
  return (std::int64_t(step) - from) % every == 0;
}

void WeightAverageOptions::declare(plugin::ParamSchema& schema) {
  schema.integer("average_from", -1,
                 "average the weights from this step on and save the mean as final.pt (stochastic weight "
                 "averaging; -1 = off, final.pt holds the last weights)")
      .atLeast(-1);
  schema.integer("average_every", 100, "steps between the snapshots that go into the mean").atLeast(1);
}

WeightAverageOptions WeightAverageOptions::read(const plugin::Params& params) {
  WeightAverageOptions o;
  o.from = params.get<std::int64_t>("average_from");
  o.every = params.get<std::int64_t>("average_every");
  return o;
}

void WeightAverage::add(const std::vector<torch::Tensor>& params) {
  torch::NoGradGuard no_grad;
  if (count_ == 0) {
    mean_.clear();
    for (const auto& p : params) mean_.push_back(p.detach().clone());
    count_ = 1;
    return;
  }
  if (params.size() != mean_.size())
    throw std::invalid_argument("WeightAverage::add: " + std::to_string(params.size()) + " tensors, the mean has " +
                                std::to_string(mean_.size()));
  for (std::size_t i = 0; i < params.size(); ++i)
    if (!params[i].sizes().equals(mean_[i].sizes()))
      throw std::invalid_argument("WeightAverage::add: tensor " + std::to_string(i) + " changed shape");
  ++count_;
  // Incremental mean: m += (p - m) / n keeps the values of the order of the weights.
  for (std::size_t i = 0; i < params.size(); ++i) mean_[i].add_((params[i].detach() - mean_[i]) / double(count_));
}

void WeightAverage::restore(std::vector<torch::Tensor> mean, std::int64_t count) {
  mean_ = std::move(mean);
  count_ = count;
}

}  // namespace fewgrasp::learning
