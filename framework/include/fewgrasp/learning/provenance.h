/// @file Where a trained model came from: the config, the seed, the dataset (path, name, seed,
/// a hash of its index) and the source commit, recorded in every checkpoint a trainer writes.
#pragma once
#include <filesystem>
#include <map>
#include <string>

#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/policy/trainable.h"

namespace fewgrasp::learning {

/// A 64-bit FNV-1a-style hash of `text` as 16 hex digits: a cheap fingerprint, not a
/// cryptographic hash. Its offset basis is 1469598103934665603, FNV's published basis without
/// its last digit, as the trainer has always used: checkpoints record it (dataset_hash) and a
/// resume compares it, so it must not change.
std::string fingerprint(const std::string& text);

/// The short commit of the git tree that holds `folder`, or "unknown" outside git.
std::string sourceCommit(const std::filesystem::path& folder);

/// Checkpoint metadata of a training run: config_file, config, seed, dataset, dataset_name,
/// dataset_seed, dataset_hash (fingerprint of dataset.yaml and objects.yaml) and commit (of the
/// tree holding the config file).
std::map<std::string, std::string> trainingProvenance(const TrainingRequest& request, const dataset::Dataset& ds);

}  // namespace fewgrasp::learning
