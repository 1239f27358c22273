#pragma once
/// @file MAML for IGML, eqs. (2)-(3): inner (fast) adaptation on support images with the
/// adaptive loss, outer evaluation on query images with the meta loss, and Adam for θ.
#include <cstdint>
#include <vector>

#include <torch/types.h>

#include "loss.h"
#include "network.h"

namespace fewgrasp::igml {

/// Which parameters the inner loop adapts.
enum class AdaptScope { Head, All };

/// Fast-adaptation settings (eq. 2).
struct InnerLoop {
  int steps = 1;
  double lr = 0.06;                  ///< η (used when no learned rates are given)
  AdaptScope scope = AdaptScope::Head;
  LossWeights loss{0.0, 9.0, 0.0};   ///< adaptive loss; IGML-P: κ = 0, ν = 0
};

/// The adapted weights and what the adaptation saw.
struct Adaptation {
  std::vector<torch::Tensor> weights;  ///< φ (backbone entries are θ's when scope == Head)
  double first_loss = 0;               ///< adaptive loss before the first step
};

/// φ = θ - η ∇_θ L_adapt(support) repeated `steps` times over the adapted parameters.
/// With create_graph the result stays differentiable w.r.t. θ (second-order MAML); without
/// it the gradients are treated as constants (first order, or adaptation at test time).
/// `rates`, if non-empty, holds one learned step size per adapted tensor (MAML++/Meta-SGD)
/// in the order of the adapted indices. `support_features`, if defined, are backbone
/// features of `support_x` under θ, reused by head-only adaptation.
Adaptation adapt(const Network& net, const std::vector<torch::Tensor>& theta, const torch::Tensor& support_x,
                 const torch::Tensor& support_y, const InnerLoop& inner, bool create_graph,
                 const std::vector<torch::Tensor>& rates = {}, torch::Tensor support_features = {});

/// Indices adapted under a scope.
std::vector<std::size_t> adaptedIndices(const Network& net, AdaptScope scope);

/// Meta loss of one task (eq. 3's summand): adapt on the support, evaluate on the query.
struct TaskLoss {
  torch::Tensor meta_loss;   ///< differentiable w.r.t. θ (and rates)
  double adaptive_loss = 0;  ///< support loss before adaptation
};
TaskLoss taskLoss(const Network& net, const std::vector<torch::Tensor>& theta, const torch::Tensor& support_x,
                  const torch::Tensor& support_y, const torch::Tensor& query_x, const torch::Tensor& query_y,
                  const InnerLoop& inner, const LossWeights& meta_loss, bool second_order,
                  const std::vector<torch::Tensor>& rates = {});

/// Adam over explicit tensors (Kingma & Ba), with state that checkpoints can hold.
class Adam {
 public:
  Adam(double lr, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);
  /// One update of `params` (in place, no autograd) with `grads` (same order and shapes).
  void step(std::vector<torch::Tensor>& params, const std::vector<torch::Tensor>& grads);
  std::int64_t steps() const { return t_; }
  /// The step size of the next updates (a learning-rate schedule sets it before each step).
  void setLearningRate(double lr) { lr_ = lr; }
  /// State for checkpoints: m and v per parameter, and the step count.
  std::vector<torch::Tensor>& m() { return m_; }
  std::vector<torch::Tensor>& v() { return v_; }
  void setSteps(std::int64_t t) { t_ = t; }
  /// Creates zero state shaped like params if none yet.
  void initialise(const std::vector<torch::Tensor>& params);

 private:
  double lr_, b1_, b2_, eps_;
  std::int64_t t_ = 0;
  std::vector<torch::Tensor> m_, v_;
};

/// Scales grads in place so that their joint L2 norm is at most max_norm (0 = off); returns
/// the norm before scaling.
double clipGradients(std::vector<torch::Tensor>& grads, double max_norm);

}  // namespace fewgrasp::igml
