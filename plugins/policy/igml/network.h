#pragma once
/// @file The IGML network (paper §III-F): a backbone, then one head giving for each object
/// branch n orientation and m width maps at stride 16, as logits (sigmoid gives confidences).
///
/// The forward pass takes the weights explicitly (Pinocchio-style: the Network is the
/// immutable description, the weights are passed per call), so MAML's adapted weights φ are
/// used directly without copying modules.
#include <map>
#include <string>
#include <vector>

#include <torch/types.h>

#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/tensor.h"

namespace fewgrasp::igml {

/// How activations are normalised. Every mode behaves identically in training and at test.
enum class Norm {
  Batch,  ///< batch norm with the statistics of the forward call's batch, never running stats
  Image,  ///< statistics of each image alone (instance norm), independent of the batch size
  None,   ///< no normalisation; convolutions with biases only
};
Norm parseNorm(const std::string& text);
std::string toString(Norm norm);

/// Which backbone and head, chosen in YAML.
struct NetworkConfig {
  std::string backbone = "compact";        ///< "compact" or "resnet50_40"
  learning::InputChannels input = learning::InputChannels::Rgbd;
  int branches = 2;                        ///< 2 (o1, o2) or 1 (single-object tasks)
  int orientations = 6;                    ///< n
  int widths = 3;                          ///< m
  Norm norm = Norm::None;
  /// Compact backbone: channels of its four conv groups (the input is first halved by
  /// 2x2 average pooling, so it computes at 224 x 224 for a 448 x 448 image).
  std::vector<std::int64_t> compact_channels = {16, 32, 64, 64};
  std::int64_t head_channels = 64;         ///< hidden channels of the head (256 for resnet50_40)

  int outputChannels() const { return branches * (orientations + widths); }
  /// Throws InputError naming the field, value and constraint.
  void validate() const;
  /// The fields that a checkpoint must match, as strings (stored in its metadata).
  std::map<std::string, std::string> signature() const;
};

/// Description of one parameter tensor.
struct ParamInfo {
  std::string name;
  std::vector<std::int64_t> shape;
  bool head = false;    ///< part of the head (adapted by the default inner loop)
};

/// The network description: architecture and parameter list, no weights.
class Network {
 public:
  explicit Network(NetworkConfig config);
  const NetworkConfig& config() const { return config_; }
  const std::vector<ParamInfo>& params() const { return params_; }
  /// Indices of head parameters (the last ones) and of backbone parameters.
  std::vector<std::size_t> headIndices() const;
  std::vector<std::size_t> backboneIndices() const;
  std::int64_t parameterCount(bool head_only = false) const;

  /// Fresh weights: Kaiming-uniform convolutions (leaky ReLU gain), zero biases, unit norm
  /// scales; drawn from torch's global generator (seed it with learning::seedTorch).
  std::vector<torch::Tensor> initialWeights() const;
  /// Weights as named tensors (for checkpoints) and back.
  learning::NamedTensors named(const std::vector<torch::Tensor>& weights) const;

  /// Backbone features of x [N, C, H, W] (H, W multiples of 16) with `weights`.
  torch::Tensor features(const torch::Tensor& x, const std::vector<torch::Tensor>& weights) const;
  /// Head logits [N, branches * (n + m), H/16, W/16] from features with `weights`.
  torch::Tensor head(const torch::Tensor& features, const std::vector<torch::Tensor>& weights) const;
  /// head(features(x)).
  torch::Tensor forward(const torch::Tensor& x, const std::vector<torch::Tensor>& weights) const {
    return head(features(x, weights), weights);
  }

 private:
  NetworkConfig config_;
  std::vector<ParamInfo> params_;
  std::size_t first_head_ = 0;
};

}  // namespace fewgrasp::igml
