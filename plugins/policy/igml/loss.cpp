#include "loss.h"

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {

torch::Tensor focalLoss(const torch::Tensor& z, const torch::Tensor& y, const LossWeights& w) {
  if (!z.sizes().equals(y.sizes())) throw UsageError("focalLoss: logits and labels differ in shape");
  const torch::Tensor p = torch::sigmoid(z);        // ŷ
  const torch::Tensor q = torch::sigmoid(-z);       // 1 - ŷ, without cancellation
  const torch::Tensor log_p = torch::log_sigmoid(z);
  const torch::Tensor log_q = torch::log_sigmoid(-z);
  const torch::Tensor pos = (y > 0.5).to(z.dtype());
  const torch::Tensor neg = (y < -0.5).to(z.dtype());
  const torch::Tensor bg = 1.0 - pos - neg;
  // Negative-side term ŷ^γ log(1 - ŷ), shared by labels 0 and -1 with different weights.
  const torch::Tensor neg_term = torch::pow(p, w.gamma) * log_q;
  torch::Tensor per = -w.alpha * pos * torch::pow(q, w.gamma) * log_p;
  per = per - (w.kappa * bg + w.nu * neg) * neg_term;
  return per.mean();
}

}  // namespace fewgrasp::igml
