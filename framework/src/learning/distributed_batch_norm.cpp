#include "fewgrasp/learning/distributed_batch_norm.h"

#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {

torch::Tensor distributedBatchNorm(torch::nn::BatchNorm2dImpl& bn, const torch::Tensor& x, ProcessGroup& group,
                                   const std::string& what) {
  if (!bn.is_training() || group.size() == 1) return bn.forward(x);
  if (x.dim() != 4) throw UsageError("distributedBatchNorm(" + what + "): expected [n, C, H, W], got " +
                                     std::to_string(x.dim()) + " dimensions");
  const std::int64_t channels = x.size(1);
  const std::vector<std::int64_t> dims{0, 2, 3};
  const auto wide = x.options().dtype(torch::kFloat64);
  // Sums and the number of values per channel in one round trip; a worker may hold fewer rows.
  const torch::Tensor local =
      torch::cat({x.sum(dims, false, torch::kFloat64), torch::full({1}, double(x.numel() / channels), wide)});
  const torch::Tensor total = group.differentiableSum(local, what + " batch sums");
  const torch::Tensor count = total.narrow(0, channels, 1).detach();
  const torch::Tensor mean = total.narrow(0, 0, channels) / count;
  // Two passes, as torch's own batch norm: the squared deviations from the global mean, not
  // E[x^2] - mean^2, which loses the variance to cancellation when the mean is large.
  const torch::Tensor centred = x - mean.to(x.scalar_type()).view({1, channels, 1, 1});
  const torch::Tensor squares =
      group.differentiableSum(centred.pow(2).sum(dims, false, torch::kFloat64), what + " batch squares");
  const torch::Tensor variance = squares / count;  // biased, as in the normalisation
  const double eps = bn.options.eps();
  torch::Tensor y = centred * torch::rsqrt(variance + eps).to(x.scalar_type()).view({1, channels, 1, 1});
  if (bn.options.affine()) y = y * bn.weight.view({1, channels, 1, 1}) + bn.bias.view({1, channels, 1, 1});

  if (bn.options.track_running_stats() && bn.num_batches_tracked.defined()) {
    // As torch::nn::BatchNorm2d::forward: momentum, or a cumulative mean without one.
    torch::NoGradGuard no_grad;
    bn.num_batches_tracked += 1;
    const auto momentum = bn.options.momentum();
    const double factor = momentum ? *momentum : 1.0 / bn.num_batches_tracked.item<double>();
    const double n = count.item<double>();
    const torch::Tensor unbiased = variance.detach() * (n / std::max(n - 1.0, 1.0));
    bn.running_mean.mul_(1.0 - factor).add_(mean.detach().to(bn.running_mean.scalar_type()), factor);
    bn.running_var.mul_(1.0 - factor).add_(unbiased.to(bn.running_var.scalar_type()), factor);
  }
  return y;
}

}  // namespace fewgrasp::learning
