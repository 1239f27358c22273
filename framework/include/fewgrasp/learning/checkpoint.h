#pragma once
/// @file Checkpoints: named tensors plus string metadata, written atomically, read with
/// clear errors when a file does not match the configuration that loads it.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <torch/types.h>

namespace fewgrasp::learning {

/// Named tensors in a fixed order.
using NamedTensors = std::vector<std::pair<std::string, torch::Tensor>>;

/// What a checkpoint file holds: weights (and optimiser state) by name, and metadata such as
/// the configuration, the dataset seed and hash, the commit and the training step.
struct Checkpoint {
  std::map<std::string, std::string> metadata;
  NamedTensors tensors;

  /// The tensor called `name`; throws InputError naming `file` and the name if absent.
  const torch::Tensor& tensor(const std::string& name, const std::filesystem::path& file = {}) const;
  bool has(const std::string& name) const;
  /// Metadata value or `fallback`.
  std::string meta(const std::string& key, const std::string& fallback = "") const;
};

/// Writes `checkpoint` to `path` atomically (temporary file, then rename), with a content
/// checksum over every tensor and metadata entry. Tensors are written as CPU tensors whatever
/// device they are on, so every checkpoint loads on any machine.
void saveCheckpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

/// Reads a checkpoint with every tensor on the CPU (map_location), also one that an older
/// writer stored from a GPU; callers move what they need to their device. Throws InputError
/// naming the file if it is missing, not a fewgrasp checkpoint, damaged (unreadable entries,
/// or content that does not match its checksum), or if any floating-point tensor holds NaN or
/// infinity. A file without a checksum (written before 2026-12-18, like the shipped models)
/// loads as a legacy file: everything but the checksum is checked. Which model a file is for
/// is the caller's check (requireMetadata with the architecture and the model kind, e.g.
/// IGML's `variant`).
Checkpoint loadCheckpoint(const std::filesystem::path& path);

/// Whether `path` carries a content checksum (false for legacy files and unreadable ones).
bool hasContentChecksum(const std::filesystem::path& path);

/// Throws InputError listing every key of `expected` whose metadata value differs, e.g.
/// "model.pt: checkpoint has backbone = 'compact' but the configuration asks for 'resnet50_40'".
void requireMetadata(const Checkpoint& checkpoint, const std::filesystem::path& file,
                     const std::map<std::string, std::string>& expected);

/// Copies each tensor of `checkpoint` into the tensor of the same name in `into` (in place,
/// without autograd). Throws InputError naming the file, the tensor and both shapes on a shape
/// mismatch, and listing missing or unexpected names; tensors whose name starts with one of
/// `ignore_prefixes` (e.g. optimiser state) are not required to be in `into`.
void copyTensorsInto(const Checkpoint& checkpoint, const std::filesystem::path& file, NamedTensors& into,
                     const std::vector<std::string>& ignore_prefixes = {});

}  // namespace fewgrasp::learning
