#pragma once
/// @file The weights of a fewgrasp checkpoint in a file other runtimes read: a pickled dict in
/// the format of Python's torch.save, so `torch.load(path)` gives names, tensors and metadata.
///
/// Layout (format "fewgrasp-weights-1"):
///     {"format": "fewgrasp-weights-1",
///      "metadata": {str: str},          # the checkpoint's metadata (network signature, config, ...)
///      "names": [str, ...],             # tensor names in the network's order
///      "tensors": {name: Tensor, ...}}  # float32 CPU tensors, optimiser state and running mean left out
/// The tensor names and the forward pass they belong to are in docs/igml.md, "Exported weights".
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fewgrasp/learning/checkpoint.h"

namespace fewgrasp::learning {

inline constexpr const char* kWeightExportFormat = "fewgrasp-weights-1";

/// What an exported file holds.
struct ExportedWeights {
  std::map<std::string, std::string> metadata;
  NamedTensors tensors;  ///< in the checkpoint's order
};

/// The weights of `checkpoint`: every tensor except optimiser state ("adam.") and the running
/// mean of weight averaging ("average.").
ExportedWeights exportableWeights(const Checkpoint& checkpoint);

/// Writes `weights` atomically as torch.save's pickle (torch::pickle_save).
void writeExportedWeights(const std::filesystem::path& path, const ExportedWeights& weights);

/// Reads a file written by writeExportedWeights; throws InputError naming the file otherwise.
ExportedWeights readExportedWeights(const std::filesystem::path& path);

}  // namespace fewgrasp::learning
