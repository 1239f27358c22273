#pragma once
/// @file Training GR-ConvNet on indiscriminate labels (every labelled grasp of every object).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/learning/lr_schedule.h"
#include "fewgrasp/plugin/params.h"
#include "grconvnet_input.h"
#include "grconvnet_network.h"

namespace fewgrasp::grconvnet {

class GrConvNetPolicy;

/// The `training:` keys of a GR-ConvNet config (see trainingSchema()).
struct TrainOptions {
  std::filesystem::path dataset;
  std::string split = "train";
  int steps = 2000;            ///< optimiser steps (batches)
  int batch_size = 8;
  /// learning_rate, learning_rate_milestones and learning_rate_gamma.
  learning::MultiStepSchedule learning_rate;
  int checkpoint_every = 50;   ///< steps between writes of last.pt and the loss curve
  int validate_every = 50;     ///< steps between validation passes (0 = never)
  int validation_examples = 40;
  double time_limit_minutes = 0;  ///< stop (and save) after this much wall time; 0 = none
  bool augment = true;
  double jaw_fraction = 0.5;
  /// Which labels teach it: "designated" (each object's designated grasps) or "good" (those
  /// and every good grasp the dataset holds, dataset::ObjectLabel::good_grasps).
  std::string labels = "good";
  static plugin::ParamSchema schema();
  /// Reads the keys; throws InputError naming `config_file` and the key for milestones out of order.
  static TrainOptions from(const plugin::Params& params, const std::string& config_file);
};

/// Every labelled grasp of every object in the scene: the designated ones, and with
/// `with_good` the good grasps too (ObjectLabel::good_grasps, empty in older datasets).
std::vector<PlanarGrasp> indiscriminateLabels(const dataset::ExampleData& example, bool with_good = true);

/// The training loss: smooth-L1 on each of the four maps (mean over pixels), summed.
torch::Tensor trainingLoss(const NetworkOutput& out, const torch::Tensor& targets);

/// One batch: inputs [N, 4, S, S] and targets [N, 4, S, S].
struct Batch {
  torch::Tensor inputs, targets;
};
Batch makeBatch(const std::vector<dataset::ExampleData>& examples, int input_size, const TargetOptions& targets,
                bool with_good = true);

/// Fraction of `examples` whose best decoded grasp (quality_peaks, default settings) matches
/// any labelled grasp of any object (indiscriminateLabels with `with_good`) by the paper's
/// grid metric (cells of width / 28 px).
double indiscriminateSuccess(GrConvNetPolicy& policy, const std::vector<dataset::ExampleData>& examples,
                             bool with_good = true);

}  // namespace fewgrasp::grconvnet
