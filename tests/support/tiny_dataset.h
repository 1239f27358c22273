#pragma once
/// @file The tiny generated dataset (examples/datasets/tiny.yaml) for tests that train on, or
/// score, real dataset files.
// Generated once per test process into a folder of its own: ctest -j runs each test of a binary
// as its own process, and two checkouts may run the same test at once, so no two processes may
// share the folder. Removed when the process ends.
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

#include "fewgrasp/dataset/generator.h"
#include "fewgrasp/world/world_config.h"

namespace fewgrasp::test {

/// A scratch folder of this test process, made on first use and removed when the process ends,
/// holding the tiny dataset at `tinyDatasetFolder() / "tiny"`; tests write their outputs beside it.
inline const std::filesystem::path& tinyDatasetFolder() {
  namespace fs = std::filesystem;
  struct Folder {
    fs::path root = fs::temp_directory_path() / ("fewgrasp_tiny_dataset_" + std::to_string(::getpid()));
    Folder() {
      fs::remove_all(root);
      dataset::generate(world::WorldConfig::load(fs::path(FEWGRASP_SOURCE_DIR) / "examples/datasets/tiny.yaml"),
                        root / "tiny", false);
    }
    ~Folder() {
      std::error_code ignored;
      fs::remove_all(root, ignored);
    }
  };
  static const Folder folder;
  return folder.root;
}

/// The tiny dataset of this test process (generated on first use).
inline std::filesystem::path tinyDataset() { return tinyDatasetFolder() / "tiny"; }

}  // namespace fewgrasp::test
