#pragma once
/// @file GR-ConvNet3 (Kumra et al. 2020): a generative residual network predicting, per
/// pixel, grasp quality, cos 2θ, sin 2θ and opening width.
#include <torch/torch.h>

namespace fewgrasp::grconvnet {

/// Shape of a GR-ConvNet3: input channels (4 for depth + RGB), base channel count, dropout.
struct NetworkOptions {
  int input_channels = 4;
  int channels = 32;
  double dropout = 0.1;
};

/// conv3x3-BN-ReLU-conv3x3-BN plus the identity skip, as in GR-ConvNet's residual blocks.
class ResidualBlockImpl : public torch::nn::Module {
 public:
  explicit ResidualBlockImpl(int channels);
  torch::Tensor forward(const torch::Tensor& x);

 private:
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

 private:
  NetworkOptions options_;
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
