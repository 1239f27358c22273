#pragma once
/// @file Step-decay learning-rate schedule shared by the trainers (PyTorch's MultiStepLR).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fewgrasp/plugin/params.h"

namespace fewgrasp::learning {

/// The rate is `base`, multiplied by `gamma` once for every milestone at or below the step.
/// It depends on the step number alone, so a run resumed from a checkpoint takes the same
/// rates as an unbroken one.
struct MultiStepSchedule {
  double base = 1e-3;
  std::vector<std::int64_t> milestones;  ///< strictly ascending step numbers, each >= 1
  double gamma = 0.1;

  /// The rate for optimiser step `step` (0-based: the step about to be taken).
  double at(std::size_t step) const;
  /// Throws InputError starting with `where` (the file and key, e.g. "train.yaml:
  /// training.meta_lr_milestones") if the milestones are not strictly ascending (what a
  /// schema's per-value ranges cannot say).
  void validate(const std::string& where) const;

  /// Declares the keys `name` (the base rate, in [min_rate, 1]), `name`_milestones and
  /// `name`_gamma, so that every trainer spells its schedule the same way.
  static void declare(plugin::ParamSchema& schema, const std::string& name, double default_rate,
                      double min_rate, const std::string& doc);
  /// Reads the keys declare() made and validate()s them, `where` naming the file.
  static MultiStepSchedule read(const plugin::Params& params, const std::string& name, const std::string& where);
};

}  // namespace fewgrasp::learning
