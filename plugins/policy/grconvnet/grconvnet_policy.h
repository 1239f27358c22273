#pragma once
/// @file The GR-ConvNet policy plugin: indiscriminate grasp maps from one RGB-D image.
#include <filesystem>
#include <map>
#include <string>

#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/plugin/params.h"
#include "fewgrasp/policy/policy.h"
#include "fewgrasp/policy/trainable.h"
#include "grconvnet_network.h"

namespace fewgrasp::grconvnet {

/// GR-ConvNet3 as a fewgrasp Policy: one branch, QualityAngleWidth maps, no support needed;
/// trainable by `fewgrasp train` on indiscriminate labels.
class GrConvNetPolicy : public Policy, public TrainablePolicy {
 public:
  explicit GrConvNetPolicy(const plugin::Params& params);
  static plugin::ParamSchema schema();

  PolicyInfo info() const override;
  /// Indiscriminate: the support set is ignored.
  void adapt(const SupportSet& support) override;
  void reset() override;
  GraspMaps predict(const RgbdImage& image) override;

  /// The `training:` keys (TrainOptions::schema()).
  plugin::ParamSchema trainingSchema() const override;
  /// Adam with smooth-L1 on the four maps; writes last.pt every checkpoint_every steps,
  /// final.pt at the end, loss.csv and loss.png. Resume restores weights, Adam moments and
  /// the step; the example order continues from the same seeded stream.
  TrainingSummary train(const TrainingRequest& request) override;

  Network& network() { return net_; }
  int inputSize() const { return input_size_; }
  double widthScalePx() const { return width_scale_px_; }
  /// Where the network's weights live and run (the `device` parameter).
  const torch::Device& device() const { return device_; }

  /// Writes weights and batch-norm statistics atomically, with `metadata` plus the network
  /// shape (policy, channels, input_size, width_scale_px), which loading checks; `extra`
  /// tensors (names starting with "adam.": optimiser state) are stored too.
  void saveCheckpoint(const std::filesystem::path& file, const std::map<std::string, std::string>& metadata = {},
                      const learning::NamedTensors& extra = {});
  /// Reads weights written by saveCheckpoint; throws InputError naming the file if it cannot
  /// be read or was written for another network shape. Returns the file's content.
  learning::Checkpoint loadCheckpoint(const std::filesystem::path& file);
  /// Parameters and buffers by name (the tensors themselves, not copies).
  learning::NamedTensors stateTensors();

 private:
  Network net_{nullptr};
  int input_size_ = 224;
  double width_scale_px_ = 150.0;
  torch::Device device_{torch::kCPU};
};

}  // namespace fewgrasp::grconvnet
