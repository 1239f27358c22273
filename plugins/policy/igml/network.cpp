#include "network.h"

#include <cmath>

#include <torch/nn/functional.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {
namespace {

constexpr double kLeakySlope = 0.01;

/// Walks the architecture once: in building mode it records parameter shapes; in applying
/// mode it consumes weights in the same order. One walk defines the architecture for both, so
/// the parameter list and the forward pass cannot disagree.
class Walker {
 public:
  Walker(const NetworkConfig& c, std::vector<ParamInfo>* build, const std::vector<torch::Tensor>* weights,
         std::size_t first)
      : config_(c), build_(build), weights_(weights), next_(first) {}

  torch::Tensor conv(const torch::Tensor& x, const std::string& name, std::int64_t in, std::int64_t out, int k,
                     int stride = 1, int dilation = 1, bool head = false) {
    const torch::Tensor& w = take(name + ".weight", {out, in, k, k}, head);
    const torch::Tensor& b = take(name + ".bias", {out}, head);
    if (!x.defined()) return x;
    return torch::conv2d(x, w, b, stride, dilation * (k / 2), dilation);
  }

  torch::Tensor norm(const torch::Tensor& x, const std::string& name, std::int64_t channels) {
    if (config_.norm == Norm::None) return x;
    const torch::Tensor& g = take(name + ".scale", {channels}, false);
    const torch::Tensor& b = take(name + ".shift", {channels}, false);
    if (!x.defined()) return x;
    if (config_.norm == Norm::Batch)
      return torch::batch_norm(x, g, b, {}, {}, /*training=*/true, 0.1, 1e-5, false);
    return torch::instance_norm(x, g, b, {}, {}, /*use_input_stats=*/true, 0.1, 1e-5, false);
  }

  /// conv + norm + leaky ReLU: the authors' unit.
  torch::Tensor unit(const torch::Tensor& x, const std::string& name, std::int64_t in, std::int64_t out, int k,
                     int stride = 1, int dilation = 1) {
    torch::Tensor y = norm(conv(x, name, in, out, k, stride, dilation), name + ".norm", out);
    return y.defined() ? torch::leaky_relu(y, kLeakySlope) : y;
  }

  std::size_t position() const { return next_; }

 private:
  const torch::Tensor& take(const std::string& name, std::vector<std::int64_t> shape, bool head) {
    if (build_) {
      build_->push_back({name, std::move(shape), head});
      ++next_;
      return undefined_;
    }
    if (next_ >= weights_->size()) throw UsageError("IGML network: too few weight tensors");
    return (*weights_)[next_++];
  }

  const NetworkConfig& config_;
  std::vector<ParamInfo>* build_;
  const std::vector<torch::Tensor>* weights_;
  std::size_t next_;
  torch::Tensor undefined_;
};

/// Compact backbone: at half resolution, six conv units ending at stride 16 with dilated
/// convolutions for context (receptive field ~240 px of the 448 image).
torch::Tensor compactBackbone(Walker& w, torch::Tensor x, const NetworkConfig& c) {
  const auto& ch = c.compact_channels;
  if (x.defined()) x = torch::avg_pool2d(x, 2);
  x = w.unit(x, "b.conv1", learning::channelCount(c.input), ch[0], 5, 2);
  x = w.unit(x, "b.conv2", ch[0], ch[1], 3, 2);
  x = w.unit(x, "b.conv3", ch[1], ch[1], 3, 1);
  x = w.unit(x, "b.conv4", ch[1], ch[2], 3, 2);
  x = w.unit(x, "b.conv5", ch[2], ch[3], 3, 1, 2);
  x = w.unit(x, "b.conv6", ch[3], ch[3], 3, 1, 4);
  return x;
}

/// Bottleneck with the authors' changes: projection shortcut on every block, stride in the 3x3.
torch::Tensor bottleneck(Walker& w, const torch::Tensor& x, const std::string& name, std::int64_t in,
                         std::int64_t mid, std::int64_t out, int stride) {
  torch::Tensor y = w.unit(x, name + ".a", in, mid, 1);
  y = w.unit(y, name + ".b", mid, mid, 3, stride);
  y = w.norm(w.conv(y, name + ".c", mid, out, 1), name + ".c.norm", out);
  torch::Tensor s = w.norm(w.conv(x, name + ".proj", in, out, 1, stride), name + ".proj.norm", out);
  return y.defined() ? torch::leaky_relu(y + s, kLeakySlope) : y;
}

/// The first 40 convolutions of ResNet-50 (REFERENCE §1): 7x7 stem, max-pool, 3 + 4 + 6 blocks.
torch::Tensor resnetBackbone(Walker& w, torch::Tensor x, const NetworkConfig& c) {
  x = w.unit(x, "stem", learning::channelCount(c.input), 64, 7, 2);
  if (x.defined()) x = torch::max_pool2d(x, 3, 2, 1);
  struct Stage { int blocks; std::int64_t mid, out; int stride; };
  const Stage stages[] = {{3, 64, 256, 1}, {4, 128, 512, 2}, {6, 256, 1024, 2}};
  std::int64_t in = 64;
  for (int s = 0; s < 3; ++s)
    for (int b = 0; b < stages[s].blocks; ++b) {
      x = bottleneck(w, x, "s" + std::to_string(s + 1) + "." + std::to_string(b), in, stages[s].mid, stages[s].out,
                     b == 0 ? stages[s].stride : 1);
      in = stages[s].out;
    }
  return x;
}

std::int64_t featureChannels(const NetworkConfig& c) {
  return c.backbone == "resnet50_40" ? 1024 : c.compact_channels[3];
}

torch::Tensor backbone(Walker& w, const torch::Tensor& x, const NetworkConfig& c) {
  return c.backbone == "resnet50_40" ? resnetBackbone(w, x, c) : compactBackbone(w, x, c);
}

torch::Tensor headWalk(Walker& w, torch::Tensor f, const NetworkConfig& c) {
  f = w.conv(f, "head.conv1", featureChannels(c), c.head_channels, 3, 1, 1, true);
  if (f.defined()) f = torch::leaky_relu(f, kLeakySlope);
  return w.conv(f, "head.conv2", c.head_channels, c.outputChannels(), 1, 1, 1, true);
}

}  // namespace

Norm parseNorm(const std::string& text) {
  if (text == "batch") return Norm::Batch;
  if (text == "image") return Norm::Image;
  if (text == "none") return Norm::None;
  throw InputError("norm '" + text + "': expected one of {batch, image, none}");
}

std::string toString(Norm norm) {
  switch (norm) {
    case Norm::Batch: return "batch";
    case Norm::Image: return "image";
    case Norm::None: return "none";
  }
  return "none";
}

void NetworkConfig::validate() const {
  if (backbone != "compact" && backbone != "resnet50_40")
    throw InputError("backbone '" + backbone + "': expected one of {compact, resnet50_40}");
  if (branches != 1 && branches != 2)
    throw InputError("branches = " + std::to_string(branches) + ": expected 1 or 2");
  if (orientations < 1 || widths < 1) throw InputError("orientations and widths must be >= 1");
  if (compact_channels.size() != 4)
    throw InputError("compact_channels has " + std::to_string(compact_channels.size()) +
                     " entries: expected 4 (one per conv group)");
  for (auto c : compact_channels)
    if (c < 1) throw InputError("compact_channels entry " + std::to_string(c) + ": expected >= 1");
  if (head_channels < 1) throw InputError("head_channels = " + std::to_string(head_channels) + ": expected >= 1");
}

std::map<std::string, std::string> NetworkConfig::signature() const {
  std::string ch;
  for (auto c : compact_channels) ch += (ch.empty() ? "" : ",") + std::to_string(c);
  return {{"backbone", backbone},
          {"input", learning::toString(input)},
          {"branches", std::to_string(branches)},
          {"orientations", std::to_string(orientations)},
          {"widths", std::to_string(widths)},
          {"norm", toString(norm)},
          {"compact_channels", backbone == "compact" ? ch : "-"},
          {"head_channels", std::to_string(head_channels)}};
}

Network::Network(NetworkConfig config) : config_(std::move(config)) {
  config_.validate();
  Walker w(config_, &params_, nullptr, 0);
  backbone(w, torch::Tensor(), config_);
  first_head_ = params_.size();
  headWalk(w, torch::Tensor(), config_);
}

std::vector<std::size_t> Network::headIndices() const {
  std::vector<std::size_t> v;
  for (std::size_t i = first_head_; i < params_.size(); ++i) v.push_back(i);
  return v;
}

std::vector<std::size_t> Network::backboneIndices() const {
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < first_head_; ++i) v.push_back(i);
  return v;
}

std::int64_t Network::parameterCount(bool head_only) const {
  std::int64_t n = 0;
  for (std::size_t i = head_only ? first_head_ : 0; i < params_.size(); ++i) {
    std::int64_t k = 1;
    for (auto s : params_[i].shape) k *= s;
    n += k;
  }
  return n;
}

std::vector<torch::Tensor> Network::initialWeights() const {
  torch::NoGradGuard guard;
  std::vector<torch::Tensor> w;
  for (const ParamInfo& p : params_) {
    const bool is_weight = p.name.size() > 7 && p.name.compare(p.name.size() - 7, 7, ".weight") == 0;
    const bool is_scale = p.name.size() > 6 && p.name.compare(p.name.size() - 6, 6, ".scale") == 0;
    torch::Tensor t;
    if (is_weight) {
      const double fan_in = double(p.shape[1] * p.shape[2] * p.shape[3]);
      const double gain = std::sqrt(2.0 / (1.0 + kLeakySlope * kLeakySlope));
      const double bound = gain * std::sqrt(3.0 / fan_in);
      t = torch::empty(p.shape, torch::kFloat32).uniform_(-bound, bound);
    } else if (is_scale) {
      t = torch::ones(p.shape, torch::kFloat32);
    } else {
      t = torch::zeros(p.shape, torch::kFloat32);
    }
    w.push_back(t);
  }
  // Start the output layer towards "no grasp" (sigmoid ~ 0.01): the focal loss otherwise
  // spends its first steps pushing every background cell down.
  w.back().fill_(-4.6);
  return w;
}

learning::NamedTensors Network::named(const std::vector<torch::Tensor>& weights) const {
  if (weights.size() != params_.size()) throw UsageError("IGML network: weight count differs from parameter count");
  learning::NamedTensors out;
  for (std::size_t i = 0; i < params_.size(); ++i) out.emplace_back(params_[i].name, weights[i]);
  return out;
}

torch::Tensor Network::features(const torch::Tensor& x, const std::vector<torch::Tensor>& weights) const {
  if (weights.size() != params_.size())
    throw UsageError("IGML network: " + std::to_string(weights.size()) + " weight tensors for " +
                     std::to_string(params_.size()) + " parameters");
  if (x.dim() != 4 || x.size(1) != learning::channelCount(config_.input) || x.size(2) % 16 || x.size(3) % 16)
    throw UsageError("IGML network: input must be [N, " + std::to_string(learning::channelCount(config_.input)) +
                     ", H, W] with H, W multiples of 16");
  Walker w(config_, nullptr, &weights, 0);
  return backbone(w, x, config_);
}

torch::Tensor Network::head(const torch::Tensor& features, const std::vector<torch::Tensor>& weights) const {
  Walker w(config_, nullptr, &weights, first_head_);
  return headWalk(w, features, config_);
}

}  // namespace fewgrasp::igml
