// Exported weights: a checkpoint's weights and metadata, optimiser state and running mean left
// out, in a torch.save pickle that reads back to the same names, order and values; a file that is
// not one is an error naming it.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/weight_export.h"

namespace fewgrasp::learning {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("fewgrasp_export_" + std::to_string(::getpid()) + "_" + name);
}

TEST(WeightExport, WeightsAndMetadataReadBackWithoutOptimiserState) {
  Checkpoint c;
  c.metadata = {{"backbone", "compact"}, {"step", "12"}};
  c.tensors.emplace_back("b.conv1.weight", torch::randn({4, 4, 5, 5}));
  c.tensors.emplace_back("adam.m.0", torch::randn({4, 4, 5, 5}));
  c.tensors.emplace_back("head.conv2.bias", torch::randn({18}));
  c.tensors.emplace_back("average.0", torch::randn({4, 4, 5, 5}));
  c.tensors.emplace_back("inner_rate.0", torch::full({}, 30.0));
  const fs::path file = scratch("w.pt");
  writeExportedWeights(file, exportableWeights(c));
  const ExportedWeights back = readExportedWeights(file);
  fs::remove(file);
  EXPECT_EQ(back.metadata, c.metadata);
  ASSERT_EQ(back.tensors.size(), 3u);
  const char* names[] = {"b.conv1.weight", "head.conv2.bias", "inner_rate.0"};
  const std::size_t from[] = {0, 2, 4};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.tensors[i].first, names[i]);
    EXPECT_TRUE(torch::equal(back.tensors[i].second, c.tensors[from[i]].second)) << names[i];
  }
}

TEST(WeightExport, AFileThatIsNoExportIsAnErrorNamingIt) {
  const fs::path file = scratch("bad.pt");
  std::ofstream(file) << "not a pickle";
  try {
    readExportedWeights(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
  }
  fs::remove(file);
  EXPECT_THROW(readExportedWeights(scratch("missing.pt")), InputError);
}

}  // namespace
}  // namespace fewgrasp::learning
