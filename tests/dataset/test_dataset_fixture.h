#pragma once
// A small generated dataset shared by the dataset tests (made once per test process).
#include <filesystem>
#include <string>

#include "fewgrasp/world/world_config.h"

namespace fewgrasp::dataset_test {

/// 2 train tasks (3 training + 1 held out), 1 task each in test1, test2 and noise (2 + 2).
world::WorldConfig smallConfig();
/// The folder of smallConfig() generated with its seed (created on first call).
const std::filesystem::path& smallDataset();
/// A fresh empty temporary folder (removed at process exit).
std::filesystem::path tempFolder(const std::string& name);

}  // namespace fewgrasp::dataset_test
