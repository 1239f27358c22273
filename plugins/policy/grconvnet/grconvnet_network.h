#pragma once
/// @file GR-ConvNet3 (Kumra et al. 2020): a generative residual network predicting, per
/// pixel, grasp quality, cos 2θ, sin 2θ and opening width.
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace fewgrasp::learning {
class ProcessGroup;  // learning/distributed.h
}  // namespace fewgrasp::learning

namespace fewgrasp::grconvnet {

/// Shape of a GR-ConvNet3: input channels (4 for depth + RGB), base channel count, dropout.
struct NetworkOptions {
  int input_channels = 4;
  int channels = 32;
  double dropout = 0.1;
};

/// conv3x3-BN-ReLU-conv3x3-BN plus the identity skip, as in GR-ConvNet's residual blocks.
/// With a batch statistics group set, its batch norms use the statistics of the whole batch
/// shared over the group's workers (learning/distributed_batch_norm.h).
class ResidualBlockImpl : public torch::nn::Module {
 public:
  explicit ResidualBlockImpl(int channels);
  torch::Tensor forward(const torch::Tensor& x);
  /// The workers whose rows make up the batch (nullptr: this process's rows alone).
  void setBatchStatisticsGroup(learning::ProcessGroup* group) { group_ = group; }
  /// The biases of its two convolutions, each followed by a batch norm.
  std::vector<torch::Tensor> biasesBeforeBatchNorm() const { return {conv1_->bias, conv2_->bias}; }

 private:
  learning::ProcessGroup* group_ = nullptr;
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
  torch::nn::BatchNorm2d bn1_{nullptr}, bn2_{nullptr};
};
TORCH_MODULE(ResidualBlock);

/// The four output maps of one forward pass, each [N, 1, H, W].
struct NetworkOutput {
  torch::Tensor quality, cos2, sin2, width;
};

/// GR-ConvNet3: 9x9 conv, two stride-2 4x4 convs, 5 residual blocks, three transposed convs,
/// dropout, and four 2x2 convolution heads. A 224x224 input gives 224x224 maps.
class NetworkImpl : public torch::nn::Module {
 public:
  explicit NetworkImpl(const NetworkOptions& options = {});
  NetworkOutput forward(const torch::Tensor& x);
  const NetworkOptions& options() const { return options_; }

  /// Data-parallel training: the batch norms take the statistics of the rows of every worker of
  /// `group` (nullptr: of this forward call's rows, torch's batch norm). The group must outlive
  /// the forward and backward passes that use it.
  void setBatchStatisticsGroup(learning::ProcessGroup* group);
  /// Training: the dropout masks of the next forward calls' rows drawn from these seeds, one a
  /// row (each row's four head masks from its own generator), so that a row's masks do not
  /// depend on which worker holds it or what else is in the batch. Empty (the default): torch's
  /// dropout on the global generator.
  void setDropoutSeeds(std::vector<std::uint64_t> row_seeds) { dropout_seeds_ = std::move(row_seeds); }
  /// The biases of the convolutions that feed a batch norm. In training mode the norm subtracts
  /// the batch mean, so their exact gradient is zero; what backward computes is rounding noise,
  /// which Adam (dividing by the gradient's own size) turns into steps of the full learning rate
  /// in a direction that changes with how the batch is split. The trainer zeroes it.
  std::vector<torch::Tensor> biasesBeforeBatchNorm() const;

 private:
  /// bn(x), or with a batch statistics group its distributed form.
  torch::Tensor normalise(torch::nn::BatchNorm2d& bn, const torch::Tensor& x, const char* name);
  /// The four heads' dropout masks for `x` [N, C, H, W] from dropout_seeds_: [4, N, C, H, W],
  /// kept values scaled by 1 / (1 - p) as torch's dropout does.
  torch::Tensor seededDropoutMasks(const torch::Tensor& x) const;

  NetworkOptions options_;
  learning::ProcessGroup* group_ = nullptr;
  std::vector<std::uint64_t> dropout_seeds_;
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr};
  torch::nn::BatchNorm2d bn1_{nullptr}, bn2_{nullptr}, bn3_{nullptr}, bn4_{nullptr}, bn5_{nullptr};
  torch::nn::Sequential residuals_{nullptr};
  torch::nn::ConvTranspose2d conv4_{nullptr}, conv5_{nullptr}, conv6_{nullptr};
  torch::nn::Conv2d quality_{nullptr}, cos_{nullptr}, sin_{nullptr}, width_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(Network);

/// Number of trainable scalars (1,900,900 for RGB-D with 32 channels).
std::int64_t parameterCount(torch::nn::Module& module);

}  // namespace fewgrasp::grconvnet
