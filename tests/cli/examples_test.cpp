// The shipped examples stay valid: every pipeline and training file in examples/ (and the
// GR-ConvNet recipe) passes `--check` against the real plugins, and every checkpoint a
// pipeline names is a file in the repository, so the README's commands work after a build.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "cli_runner.h"

namespace fs = std::filesystem;

namespace {
using fewgrasp::test::CliRun;
using fewgrasp::test::runCli;
const fs::path kSource = FEWGRASP_SOURCE_DIR;

CliRun run(const std::string& args) { return runCli(args); }

std::vector<fs::path> yamlFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> pipelines() {
  auto files = yamlFiles(kSource / "examples" / "pipelines");
  files.push_back(kSource / "examples" / "pick_and_place" / "demo.yaml");
  for (const auto& f : yamlFiles(kSource / "examples" / "pipelines_issue23")) files.push_back(f);  // measured variants
  return files;
}
}  // namespace

TEST(Examples, EveryPipelineValidates) {
  const auto files = pipelines();
  ASSERT_GE(files.size(), 9u);  // the demo and the paper's experiments
  for (const auto& f : files) {
    const CliRun r = run("run --check " + f.string());
    EXPECT_EQ(r.exit_code, 0) << f << "\n" << r.output;
  }
}

TEST(Examples, EveryTrainingFileValidates) {
  auto files = yamlFiles(kSource / "examples" / "training");
  files.push_back(kSource / "plugins" / "policy" / "grconvnet" / "train_grconvnet.yaml");
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    const CliRun r = run("train --check " + f.string());
    EXPECT_EQ(r.exit_code, 0) << f << "\n" << r.output;
  }
}

TEST(Examples, EveryCheckpointAPipelineNamesIsShipped) {
  const std::regex key(R"(checkpoint:\s*([^\s,}#]+))");
  int named = 0;
  for (const auto& f : pipelines()) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (line.find('#') == 0 || !std::regex_search(line, m, key)) continue;
      ++named;
      const fs::path ckpt = f.parent_path() / m[1].str();
      EXPECT_TRUE(fs::is_regular_file(ckpt)) << f << " names " << m[1].str() << ", which is not a file";
    }
  }
  EXPECT_GE(named, 5);
}
