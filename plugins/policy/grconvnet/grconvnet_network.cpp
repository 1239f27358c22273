#include "grconvnet_network.h"

#include <ATen/CPUGeneratorImpl.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/distributed_batch_norm.h"

namespace fewgrasp::grconvnet {

namespace nn = torch::nn;

namespace {
torch::Tensor normaliseWith(learning::ProcessGroup* group, nn::BatchNorm2d& bn, const torch::Tensor& x,
                            const char* name) {
  return group ? learning::distributedBatchNorm(*bn, x, *group, name) : bn(x);
}
}  // namespace

ResidualBlockImpl::ResidualBlockImpl(int c) {
  conv1_ = register_module("conv1", nn::Conv2d(nn::Conv2dOptions(c, c, 3).padding(1)));
  bn1_ = register_module("bn1", nn::BatchNorm2d(c));
  conv2_ = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(c, c, 3).padding(1)));
  bn2_ = register_module("bn2", nn::BatchNorm2d(c));
}

torch::Tensor ResidualBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = torch::relu(normaliseWith(group_, bn1_, conv1_(x), "residual bn1"));
  return normaliseWith(group_, bn2_, conv2_(y), "residual bn2") + x;
}

NetworkImpl::NetworkImpl(const NetworkOptions& o) : options_(o) {
  const int c = o.channels;
  conv1_ = register_module("conv1", nn::Conv2d(nn::Conv2dOptions(o.input_channels, c, 9).padding(4)));
  bn1_ = register_module("bn1", nn::BatchNorm2d(c));
  conv2_ = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(c, 2 * c, 4).stride(2).padding(1)));
  bn2_ = register_module("bn2", nn::BatchNorm2d(2 * c));
  conv3_ = register_module("conv3", nn::Conv2d(nn::Conv2dOptions(2 * c, 4 * c, 4).stride(2).padding(1)));
  bn3_ = register_module("bn3", nn::BatchNorm2d(4 * c));
  residuals_ = register_module("residuals", nn::Sequential());
  for (int i = 0; i < 5; ++i) residuals_->push_back(ResidualBlock(4 * c));
  // Paddings and output paddings as in the authors' code: 56 -> 113 -> 225 -> 225, and the
  // unpadded 2x2 heads bring it back to the input size (224).
  conv4_ = register_module("conv4", nn::ConvTranspose2d(
      nn::ConvTranspose2dOptions(4 * c, 2 * c, 4).stride(2).padding(1).output_padding(1)));
  bn4_ = register_module("bn4", nn::BatchNorm2d(2 * c));
  conv5_ = register_module("conv5", nn::ConvTranspose2d(
      nn::ConvTranspose2dOptions(2 * c, c, 4).stride(2).padding(2).output_padding(1)));
  bn5_ = register_module("bn5", nn::BatchNorm2d(c));
  conv6_ = register_module("conv6", nn::ConvTranspose2d(nn::ConvTranspose2dOptions(c, c, 9).padding(4)));
  quality_ = register_module("quality", nn::Conv2d(nn::Conv2dOptions(c, 1, 2)));
  cos_ = register_module("cos", nn::Conv2d(nn::Conv2dOptions(c, 1, 2)));
  sin_ = register_module("sin", nn::Conv2d(nn::Conv2dOptions(c, 1, 2)));
  width_ = register_module("width", nn::Conv2d(nn::Conv2dOptions(c, 1, 2)));
  dropout_ = register_module("dropout", nn::Dropout(nn::DropoutOptions(o.dropout)));
}

void NetworkImpl::setBatchStatisticsGroup(learning::ProcessGroup* group) {
  group_ = group;
  for (const auto& block : residuals_->children())
    if (auto* r = dynamic_cast<ResidualBlockImpl*>(block.get())) r->setBatchStatisticsGroup(group);
}

std::vector<torch::Tensor> NetworkImpl::biasesBeforeBatchNorm() const {
  std::vector<torch::Tensor> out{conv1_->bias, conv2_->bias, conv3_->bias};
  for (const auto& block : residuals_->children())
    if (const auto* r = dynamic_cast<const ResidualBlockImpl*>(block.get()))
      for (const torch::Tensor& b : r->biasesBeforeBatchNorm()) out.push_back(b);
  out.push_back(conv4_->bias);
  out.push_back(conv5_->bias);
  return out;
}

torch::Tensor NetworkImpl::normalise(nn::BatchNorm2d& bn, const torch::Tensor& x, const char* name) {
  return normaliseWith(group_, bn, x, name);
}

torch::Tensor NetworkImpl::seededDropoutMasks(const torch::Tensor& x) const {
  if (std::int64_t(dropout_seeds_.size()) != x.size(0))
    throw UsageError("grconvnet: " + std::to_string(dropout_seeds_.size()) + " dropout seeds for a batch of " +
                     std::to_string(x.size(0)) + " rows");
  const double keep = 1.0 - options_.dropout;
  std::vector<torch::Tensor> rows;
  for (const std::uint64_t seed : dropout_seeds_) {
    auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
    rows.push_back(torch::empty({4, x.size(1), x.size(2), x.size(3)}).bernoulli_(keep, generator));
  }
  return (torch::stack(rows, 1) / keep).to(x.device());
}

NetworkOutput NetworkImpl::forward(const torch::Tensor& input) {
  torch::Tensor x = torch::relu(normalise(bn1_, conv1_(input), "bn1"));
  x = torch::relu(normalise(bn2_, conv2_(x), "bn2"));
  x = torch::relu(normalise(bn3_, conv3_(x), "bn3"));
  x = residuals_->forward(x);
  x = torch::relu(normalise(bn4_, conv4_(x), "bn4"));
  x = torch::relu(normalise(bn5_, conv5_(x), "bn5"));
  x = conv6_(x);
  // One dropout per head, as in the original (each head sees its own mask).
  if (is_training() && options_.dropout > 0 && !dropout_seeds_.empty()) {
    const torch::Tensor masks = seededDropoutMasks(x);
    return {quality_(x * masks[0]), cos_(x * masks[1]), sin_(x * masks[2]), width_(x * masks[3])};
  }
  return {quality_(dropout_(x)), cos_(dropout_(x)), sin_(dropout_(x)), width_(dropout_(x))};
}

std::int64_t parameterCount(torch::nn::Module& module) {
  std::int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

}  // namespace fewgrasp::grconvnet
