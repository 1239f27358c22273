#pragma once
/// @file The GR-ConvNet policy plugin: indiscriminate grasp maps from one RGB-D image.
#include <filesystem>
#include <string>

#include "fewgrasp/plugin/params.h"
#include "fewgrasp/policy/policy.h"
#include "grconvnet_network.h"

namespace fewgrasp::grconvnet {

/// GR-ConvNet3 as a fewgrasp Policy: one branch, QualityAngleWidth maps, no support needed.
class GrConvNetPolicy : public Policy {
 public:
  explicit GrConvNetPolicy(const plugin::Params& params);
  static plugin::ParamSchema schema();

  PolicyInfo info() const override;
  /// Indiscriminate: the support set is ignored.
  void adapt(const SupportSet& support) override;
  void reset() override;
  GraspMaps predict(const RgbdImage& image) override;

  Network& network() { return net_; }
  int inputSize() const { return input_size_; }
  double widthScalePx() const { return width_scale_px_; }

  /// Writes the weights (and the channel count, checked on load) atomically.
  void saveCheckpoint(const std::filesystem::path& file);
  /// Reads weights written by saveCheckpoint; throws InputError naming the file if it cannot
  /// be read or was written for another channel count.
  void loadCheckpoint(const std::filesystem::path& file);

 private:
  Network net_{nullptr};
  int input_size_ = 224;
  double width_scale_px_ = 150.0;
};

}  // namespace fewgrasp::grconvnet
