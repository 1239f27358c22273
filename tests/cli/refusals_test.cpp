// The real program and the real plugins on inputs of the bad-input probe (issue 28) that once
// gave a plausible result: NaN and inf in any plugin's numbers, an IGML checkpoint of the other
// variant, and `eval` on labels that `dataset check` refuses. Each is now refused naming the
// file and key, and writes no result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "cli_runner.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/plugin/registry.h"
#include "fewgrasp/policy/policy.h"
#include "tiny_dataset.h"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace fewgrasp {
namespace {

using test::CliRun;
using test::runCli;

/// An evaluation of template matching (no checkpoint needed) on the first task of test1.
fs::path evalConfig(const fs::path& dataset, const std::string& name) {
  const fs::path file = test::tinyDatasetFolder() / (name + ".yaml");
  writeTextAtomically(file, "evaluation:\n"
                            "  dataset: " + dataset.string() + "\n"
                            "  output: " + (test::tinyDatasetFolder() / (name + "_out")).string() + "\n"
                            "  shots: [1]\n"
                            "  splits: [test1]\n"
                            "  max_tasks: 1\n"
                            "policies:\n"
                            "  - { name: Matching, plugin: template_match, params: { rotations: 4 } }\n"
                            "decoder:\n"
                            "  plugin: quality_peaks\n");
  return file;
}

// The probe found NaN passing `threshold`, `inner_lr`, `appearance_gamma`, `exclusion_px` and
// `bin_xy`, and inf passing where there is no upper bound. One check serves every number of every
// plugin, so every number parameter of every shipped plugin refuses both, naming the key.
TEST(Refusals, EveryNumberOfEveryShippedPluginRefusesNanAndInfinityNamingTheKey) {
  const plugin::Registry registry = plugin::Registry::fromDefaultPath();
  std::set<std::string> numbers;
  for (const plugin::PluginEntry* e : registry.entries()) {
    const plugin::Registration& r = e->registration;
    for (const plugin::ParamSpec& spec : r.params.specs()) {
      const bool list = spec.type == plugin::ParamType::DoubleList;
      if (spec.type != plugin::ParamType::Double && !list) continue;
      numbers.insert(spec.name);
      for (const std::string bad : {"nan", "inf", "-inf"}) {
        YamlConfig cfg = YamlConfig::parse(spec.name + ": " + (list ? "[" + bad + ", " + bad + "]" : bad) + "\n",
                                           "/cfg/" + r.name + ".yaml");
        cfg.readParams(r.params, cfg.root(), r.name + ".params");
        std::string all;
        for (const auto& d : cfg.problems()) all += d.format() + "\n";
        EXPECT_THAT(all, HasSubstr("/cfg/" + r.name + ".yaml:1:"));
        EXPECT_THAT(all, HasSubstr(r.name + ".params." + spec.name + ": value '" + bad + "' is not a finite number"));
      }
    }
  }
  for (const char* key : {"threshold", "inner_lr", "appearance_gamma", "exclusion_px", "bin_xy", "timeout"})
    EXPECT_EQ(numbers.count(key), 1u) << key << " is a number of no shipped plugin: the list above is out of date";
}

// The probe gave the shipped igml_pn.pt to igml_p, which took it. Each shipped IGML checkpoint
// now loads into its own variant and is refused by the other, naming the file.
TEST(Refusals, EachShippedIgmlCheckpointIsRefusedByTheOtherVariantNamingTheFile) {
  const plugin::Registry registry = plugin::Registry::fromDefaultPath();
  const auto params = [&](const std::string& variant, const std::string& file) {
    plugin::Params p = plugin::Params::defaults(registry.find(plugin::PluginKind::Policy, variant).registration.params);
    p.set("checkpoint", (fs::path(FEWGRASP_SOURCE_DIR) / "plugins/policy/igml/models" / file).string());
    return p;
  };
  for (const auto& [own, other] : {std::pair<std::string, std::string>{"igml_p", "igml_pn"}, {"igml_pn", "igml_p"}}) {
    EXPECT_NO_THROW(registry.create<Policy>(own, params(own, own + ".pt"))) << own;
    try {
      registry.create<Policy>(other, params(other, own + ".pt"));
      ADD_FAILURE() << other << " accepted " << own << ".pt";
    } catch (const std::exception& e) {
      EXPECT_THAT(e.what(), HasSubstr("models/" + own + ".pt: checkpoint was meta-trained for " + own +
                                      " but is loaded by " + other));
    }
  }
}

// A grasp at x = 5000 in a task that eval scores: eval once scored it without complaint.
TEST(Refusals, EvalOfLabelsThatDatasetCheckRefusesExitsNonZeroNamingTheFileAndWritesNoTable) {
  const CliRun clean = runCli("-q eval " + evalConfig(test::tinyDataset(), "clean").string());
  ASSERT_EQ(clean.exit_code, 0) << clean.output;  // the same evaluation on the intact data runs
  EXPECT_TRUE(fs::exists(test::tinyDatasetFolder() / "clean_out" / "table.md"));

  const fs::path damaged = test::tinyDatasetFolder() / "damaged";
  fs::copy(test::tinyDataset(), damaged, fs::copy_options::recursive);
  const fs::path label = damaged / "test1" / "task_000" / "q00_label.yaml";
  std::string text = readTextFile(label);
  const auto x = text.find("x: ", text.find("grasps:"));
  ASSERT_NE(x, std::string::npos) << label;
  text.replace(x, text.find(',', x) - x, "x: 5000.00");
  std::ofstream(label, std::ios::binary) << text;
  const CliRun r = runCli("-q eval " + evalConfig(damaged, "damaged").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dataset check found"));
  EXPECT_THAT(r.output, HasSubstr(label.string()));
  EXPECT_THAT(r.output, HasSubstr("grasp at (5000.00, "));
  EXPECT_FALSE(fs::exists(test::tinyDatasetFolder() / "damaged_out" / "table.md"));
}

}  // namespace
}  // namespace fewgrasp
