#include "maml.h"

#include <cmath>

#include <torch/autograd.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {

std::vector<std::size_t> adaptedIndices(const Network& net, AdaptScope scope) {
  if (scope == AdaptScope::Head) return net.headIndices();
  std::vector<std::size_t> all(net.params().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

Adaptation adapt(const Network& net, const std::vector<torch::Tensor>& theta, const torch::Tensor& support_x,
                 const torch::Tensor& support_y, const InnerLoop& inner, bool create_graph,
                 const std::vector<torch::Tensor>& rates, torch::Tensor support_features) {
  const auto idx = adaptedIndices(net, inner.scope);
  if (!rates.empty() && rates.size() != idx.size())
    throw UsageError("IGML adapt: " + std::to_string(rates.size()) + " learned rates for " +
                     std::to_string(idx.size()) + " adapted tensors");
  Adaptation out;
  out.weights = theta;
  // At test time (no graph) the adapted tensors must still require grad for autograd::grad.
  std::vector<torch::Tensor>& w = out.weights;
  if (!create_graph)
    for (std::size_t i : idx) w[i] = w[i].detach().requires_grad_(true);
  const bool head_only = inner.scope == AdaptScope::Head;
  if (head_only && !support_features.defined()) {
    if (create_graph) support_features = net.features(support_x, w);
    else {
      torch::NoGradGuard no_grad;
      support_features = net.features(support_x, w);
    }
  }
  for (int s = 0; s < inner.steps; ++s) {
    const torch::Tensor logits = head_only ? net.head(support_features, w) : net.forward(support_x, w);
    const torch::Tensor loss = focalLoss(logits, support_y, inner.loss);
    if (s == 0) out.first_loss = loss.item<double>();
    std::vector<torch::Tensor> inputs;
    for (std::size_t i : idx) inputs.push_back(w[i]);
    const auto grads = torch::autograd::grad({loss}, inputs, {}, /*retain_graph=*/create_graph,
                                             /*create_graph=*/create_graph, /*allow_unused=*/true);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (!grads[k].defined()) continue;
      const torch::Tensor step = rates.empty() ? grads[k] * inner.lr : grads[k] * rates[k];
      w[idx[k]] = create_graph ? w[idx[k]] - step : (w[idx[k]] - step).detach().requires_grad_(true);
    }
  }
  if (!create_graph)
    for (std::size_t i : idx) w[i] = w[i].detach();
  return out;
}

TaskLoss taskLoss(const Network& net, const std::vector<torch::Tensor>& theta, const torch::Tensor& support_x,
                  const torch::Tensor& support_y, const torch::Tensor& query_x, const torch::Tensor& query_y,
                  const InnerLoop& inner, const LossWeights& meta_loss, bool second_order,
                  const std::vector<torch::Tensor>& rates) {
  TaskLoss r;
  const bool head_only = inner.scope == AdaptScope::Head;
  // Head-only: the backbone runs once per image; support and query share one forward pass
  // when norm statistics do not couple images (otherwise each batch runs on its own).
  torch::Tensor fs, fq;
  if (head_only) {
    if (net.config().norm == Norm::Batch) {
      fs = net.features(support_x, theta);
      fq = net.features(query_x, theta);
    } else {
      const torch::Tensor f = net.features(torch::cat({support_x, query_x}), theta);
      fs = f.narrow(0, 0, support_x.size(0));
      fq = f.narrow(0, support_x.size(0), query_x.size(0));
    }
  }
  std::vector<torch::Tensor> phi;
  const auto idx = adaptedIndices(net, inner.scope);
  if (second_order) {
    Adaptation a = adapt(net, theta, support_x, support_y, inner, true, rates, fs);
    phi = std::move(a.weights);
    r.adaptive_loss = a.first_loss;
  } else {
    // First order: the inner gradients are constants, so ∂φ/∂θ = I and the meta-gradient is
    // the query gradient at φ. Learned rates still get their gradient through φ = θ - η Δ.
    std::vector<torch::Tensor> frozen = theta, frozen_rates;
    for (auto& t : frozen) t = t.detach();
    for (const auto& rt : rates) frozen_rates.push_back(rt.detach());
    Adaptation g = adapt(net, frozen, support_x, support_y, inner, false, frozen_rates, fs.defined() ? fs.detach() : fs);
    r.adaptive_loss = g.first_loss;
    phi = theta;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const torch::Tensor delta = (frozen[idx[k]] - g.weights[idx[k]]).detach();  // Σ η ∇ over steps
      phi[idx[k]] = rates.empty() ? theta[idx[k]] - delta : theta[idx[k]] - rates[k] * (delta / frozen_rates[k]);
    }
  }
  const torch::Tensor logits = head_only ? net.head(fq, phi) : net.forward(query_x, phi);
  r.meta_loss = focalLoss(logits, query_y, meta_loss);
  return r;
}

Adam::Adam(double lr, double beta1, double beta2, double eps) : lr_(lr), b1_(beta1), b2_(beta2), eps_(eps) {}

void Adam::initialise(const std::vector<torch::Tensor>& params) {
  if (m_.size() == params.size()) return;
  m_.clear();
  v_.clear();
  for (const auto& p : params) {
    m_.push_back(torch::zeros_like(p).detach());
    v_.push_back(torch::zeros_like(p).detach());
  }
}

void Adam::step(std::vector<torch::Tensor>& params, const std::vector<torch::Tensor>& grads) {
  if (grads.size() != params.size()) throw UsageError("Adam: gradient count differs from parameter count");
  initialise(params);
  torch::NoGradGuard guard;
  ++t_;
  const double c1 = 1.0 - std::pow(b1_, double(t_)), c2 = 1.0 - std::pow(b2_, double(t_));
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (!grads[i].defined()) continue;
    m_[i].mul_(b1_).add_(grads[i], 1.0 - b1_);
    v_[i].mul_(b2_).addcmul_(grads[i], grads[i], 1.0 - b2_);
    const torch::Tensor denom = (v_[i] / c2).sqrt_().add_(eps_);
    params[i].addcdiv_(m_[i], denom, -lr_ / c1);
  }
}

double clipGradients(std::vector<torch::Tensor>& grads, double max_norm) {
  double sq = 0;
  for (const auto& g : grads)
    if (g.defined()) sq += g.pow(2).sum().item<double>();
  const double norm = std::sqrt(sq);
  if (max_norm > 0 && norm > max_norm)
    for (auto& g : grads)
      if (g.defined()) g = g * (max_norm / (norm + 1e-12));
  return norm;
}

}  // namespace fewgrasp::igml
