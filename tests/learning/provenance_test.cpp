// Provenance recorded in checkpoints: the fingerprint stays the one earlier checkpoints recorded
// (a resume compares dataset_hash), and a folder outside any git tree has the commit "unknown".
#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "fewgrasp/learning/provenance.h"

using namespace fewgrasp;

TEST(Provenance, FingerprintIsTheOneEarlierCheckpointsRecorded) {
  EXPECT_EQ(learning::fingerprint(""), "14650fb0739d0383");
  EXPECT_EQ(learning::fingerprint("a"), "44bd8ad473cd9906");
  EXPECT_NE(learning::fingerprint("dataset.yaml v1"), learning::fingerprint("dataset.yaml v2"));
}

TEST(Provenance, AFolderOutsideGitHasAnUnknownCommit) {
  const auto dir = std::filesystem::temp_directory_path() / ("fewgrasp_provenance_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_EQ(learning::sourceCommit(dir), "unknown");
  std::filesystem::remove_all(dir);
}
