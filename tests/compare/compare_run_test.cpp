// fewgrasp compare end to end on a tiny generated dataset: tables, CSV, figures, determinism.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/compare_config.h"
#include "fewgrasp/evaluation/compare_run.h"
#include "tiny_dataset.h"

namespace fewgrasp::evaluation {
namespace {

namespace fs = std::filesystem;

class CompareEndToEnd : public ::testing::Test {
 protected:
  // The folder of this test process that holds the tiny dataset (as "tiny").
  static const fs::path& root() { return test::tinyDatasetFolder(); }

  static CompareConfig config(const std::string& out) {
    const fs::path f = root() / (out + ".yaml");
    std::ofstream(f) << "name: " << out << "\n"
                     << "dataset: tiny\nsplits: [test1]\nshots: [1, 2]\nseed: 3\n"
                     << "policies:\n"
                     << "  - label: Matching\n    plugin: template_match\n    params: { rotations: 8 }\n"
                     << "    decoder: { plugin: quality_peaks, params: { max_grasps: 2 } }\n";
    static const plugin::Registry registry({fs::path(FEWGRASP_BINARY_DIR) / "lib" / "fewgrasp" / "plugins"});
    return loadCompareConfig(f, registry);
  }
};

TEST_F(CompareEndToEnd, WritesTablesCsvAndOneFigurePerTask) {
  static const plugin::Registry registry({fs::path(FEWGRASP_BINARY_DIR) / "lib" / "fewgrasp" / "plugins"});
  const CompareConfig c = config("run_a");
  const ComparisonResult r = runComparison(c, registry, 2);
  // 2 tasks x 2 queries x 2 shot counts.
  EXPECT_EQ(r.examples.size(), 8u);
  EXPECT_EQ(r.figures.size(), 2u);
  for (const auto& f : r.figures) EXPECT_TRUE(fs::exists(f)) << f;
  const std::string md = readTextFile(r.table_markdown);
  EXPECT_NE(md.find("| Matching | 1-shot |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Matching | 2-shot |"), std::string::npos) << md;
  EXPECT_NE(md.find("Best grasp on any object"), std::string::npos);
  const std::string csv = readTextFile(r.results_csv);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);  // header + 8 rows
  EXPECT_NE(csv.find(",o1_on,o2_on\n"), std::string::npos) << csv;
  // Every branch says what it grasped; a right grasp is on its own target.
  for (const auto& e : r.examples) {
    ASSERT_EQ(e.landings.size(), 2u);
    for (std::size_t b = 0; b < e.judgement.branches.size(); ++b)
      if (e.judgement.branches[b].correct()) {
        EXPECT_EQ(e.landings[b], GraspLanding::OwnTarget) << e.example_id;
      }
  }
  int table_trials = 0;
  for (const auto& row : r.table.rows())
    for (const auto& col : r.table.columns()) table_trials += r.table.get(row.first, row.second, col).trials;
  EXPECT_EQ(table_trials, 8);
}

TEST_F(CompareEndToEnd, SameConfigAndSeedGiveTheSameResults) {
  static const plugin::Registry registry({fs::path(FEWGRASP_BINARY_DIR) / "lib" / "fewgrasp" / "plugins"});
  const ComparisonResult a = runComparison(config("det_a"), registry, 1);
  const ComparisonResult b = runComparison(config("det_b"), registry, 1);
  EXPECT_EQ(readTextFile(a.table_csv), readTextFile(b.table_csv));
  // results.csv differs only in the timing column: compare the predictions.
  ASSERT_EQ(a.examples.size(), b.examples.size());
  for (std::size_t i = 0; i < a.examples.size(); ++i)
    for (std::size_t br = 0; br < a.examples[i].predictions.size(); ++br) {
      ASSERT_EQ(a.examples[i].predictions[br].has_value(), b.examples[i].predictions[br].has_value());
      if (a.examples[i].predictions[br]) {
        EXPECT_DOUBLE_EQ(a.examples[i].predictions[br]->x, b.examples[i].predictions[br]->x);
        EXPECT_DOUBLE_EQ(a.examples[i].predictions[br]->angle_deg, b.examples[i].predictions[br]->angle_deg);
      }
    }
}

// compare once scored corrupt labels without complaint (here an angle of -400 degrees).
TEST_F(CompareEndToEnd, DatasetWhoseCheckFailsIsRefusedBeforeScoring) {
  static const plugin::Registry registry({fs::path(FEWGRASP_BINARY_DIR) / "lib" / "fewgrasp" / "plugins"});
  const fs::path damaged = root() / "damaged";
  fs::copy(test::tinyDataset(), damaged, fs::copy_options::recursive);
  fs::path label;
  for (const auto& e : fs::recursive_directory_iterator(damaged / "test1"))
    if (e.path().filename().string().rfind("q00_label.yaml") != std::string::npos) { label = e.path(); break; }
  ASSERT_FALSE(label.empty());
  std::string text = readTextFile(label);
  const auto a = text.find("angle: ");
  ASSERT_NE(a, std::string::npos);
  text.replace(a, text.find(',', a) - a, "angle: -400.00");
  std::ofstream(label, std::ios::binary) << text;
  const fs::path f = root() / "damaged.yaml";
  std::ofstream(f) << "name: damaged\ndataset: damaged\nsplits: [test1]\nshots: [1]\nseed: 3\npolicies:\n"
                   << "  - label: Matching\n    plugin: template_match\n    params: { rotations: 8 }\n"
                   << "    decoder: { plugin: quality_peaks, params: { max_grasps: 2 } }\n";
  try {
    runComparison(loadCompareConfig(f, registry), registry, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dataset check found"), std::string::npos) << msg;
    EXPECT_NE(msg.find("angle -400.00 is out of range"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace fewgrasp::evaluation
