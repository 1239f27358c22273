#pragma once
/// @file The IGML policy: meta-policy θ, fast adaptation to a support set, map prediction,
/// and meta-training through the torch-free TrainablePolicy interface.
#include <memory>
#include <string>
#include <vector>

#include <torch/types.h>

#include "fewgrasp/plugin/params.h"
#include "fewgrasp/policy/batch_prediction.h"
#include "fewgrasp/policy/policy.h"
#include "fewgrasp/policy/trainable.h"
#include "appearance_match.h"
#include "dihedral_average.h"
#include "labels.h"
#include "maml.h"
#include "network.h"

namespace fewgrasp::igml {

/// The two published configurations differ only in the adaptive loss (paper §III-E).
enum class Variant { P, PN };

/// IGML-P / IGML-PN: one implementation, two registered configurations.
class IgmlPolicy : public Policy, public TrainablePolicy, public BatchPredictingPolicy {
 public:
  /// Policy parameters; `variant` only changes defaults (adaptive κ: 0 for P, 0.09 for PN).
  static plugin::ParamSchema schema(Variant variant);
  IgmlPolicy(const plugin::Params& params, Variant variant);

  PolicyInfo info() const override;
  void adapt(const SupportSet& support) override;
  void reset() override;
  GraspMaps predict(const RgbdImage& image) override;
  /// The images as one batch (8N views with dihedral test-time augmentation), unless the network
  /// uses batch statistics or the sizes differ: then one at a time, as predict().
  std::vector<GraspMaps> predictBatch(const std::vector<const RgbdImage*>& images) override;

  plugin::ParamSchema trainingSchema() const override;
  TrainingSummary train(const TrainingRequest& request) override;

  // For tests, benchmarks and the trainer.
  const Network& network() const { return *net_; }
  const std::vector<torch::Tensor>& metaWeights() const { return theta_; }
  std::vector<torch::Tensor>& metaWeights() { return theta_; }
  const std::vector<torch::Tensor>& learnedRates() const { return rates_; }
  const InnerLoop& innerLoop() const { return inner_; }
  const LabelGeometry& labelGeometry() const { return labels_; }
  bool adapted() const { return adapted_; }
  /// Where θ, φ and every batch live (the `device` parameter).
  const torch::Device& device() const { return device_; }
  /// Support images and labels for adaptation, as the trainer and adapt() build them.
  std::pair<torch::Tensor, torch::Tensor> supportTensors(const SupportSet& support) const;
  /// [N, branches, h, w]: 1 where a label cell lies on the branch's target (its demonstrated
  /// mask covers at least half of the cell), 0 elsewhere and where no mask was given.
  torch::Tensor supportMasks(const SupportSet& support, std::int64_t h, std::int64_t w) const;
  /// The metadata every checkpoint of this policy carries (network signature, variant).
  std::map<std::string, std::string> checkpointSignature() const;
  /// Loads weights (and learned rates) from a checkpoint; InputError on any mismatch.
  void loadWeights(const std::filesystem::path& file);
  /// Logits for a batch under the current weights (φ if adapted, else θ), no autograd.
  torch::Tensor logits(const torch::Tensor& x) const;
  /// Backbone features of a batch under the current weights, no autograd (image by image
  /// when the network uses batch statistics).
  torch::Tensor features(const torch::Tensor& x) const;

 private:
  /// The channel layout of this network's maps, for the dihedral views.
  PrimitiveChannels primitiveChannels() const;

  Variant variant_;
  torch::Device device_;
  learning::InputChannels input_;
  std::unique_ptr<Network> net_;
  InnerLoop inner_;
  LabelGeometry labels_;
  std::vector<torch::Tensor> theta_, phi_, rates_;
  bool dihedral_ = false;  ///< test_time_augmentation: dihedral
  bool dihedral_support_ = false;  ///< support_augmentation: dihedral
  bool adapted_ = false;
  double appearance_gamma_ = 0;         ///< appearance_gamma; 0 = off
  double part_contrast_ = 0;            ///< part_contrast; 0 = object-level matching only
  std::vector<torch::Tensor> exemplars_;  ///< per branch [K, C], set by adapt() when appearance_gamma > 0
  std::vector<torch::Tensor> other_parts_;  ///< per branch [K, C]: the target's cells away from the point
};

/// Registered as igml_p.
class IgmlP : public IgmlPolicy {
 public:
  explicit IgmlP(const plugin::Params& p) : IgmlPolicy(p, Variant::P) {}
};
/// Registered as igml_pn.
class IgmlPN : public IgmlPolicy {
 public:
  explicit IgmlPN(const plugin::Params& p) : IgmlPolicy(p, Variant::PN) {}
};

}  // namespace fewgrasp::igml
