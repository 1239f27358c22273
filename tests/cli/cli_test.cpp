// The `fewgrasp` program as a user meets it: exit codes and the one-line errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli_runner.h"

namespace {
using fewgrasp::test::CliRun;
using fewgrasp::test::runCli;
const std::string kData = std::string(FEWGRASP_SOURCE_DIR) + "/tests/pipeline/data/";

CliRun run(const std::string& args) { return runCli(args); }
}  // namespace

using ::testing::HasSubstr;

TEST(Cli, HelpListsSubcommands) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("run"));
  EXPECT_THAT(r.output, HasSubstr("plugins"));
}

TEST(Cli, PluginsListShowsKindVersionAndLibrary) {
  const CliRun r = run("plugins list");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, ::testing::ContainsRegex("policy +test_colour +0\\.1\\.0 +/.*libfixture_colour_world\\.so"));
}

TEST(Cli, PluginsShowPrintsParametersWithDefaultsAndDocs) {
  const CliRun r = run("plugins show test_discs");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("episodes : int in [1, 100] = 3"));
  EXPECT_THAT(r.output, HasSubstr("number of episodes"));
}

TEST(Cli, UnknownKeyExitsNonZeroWithFileLineAndExpectation) {
  const CliRun r = run("run " + kData + "unknown_key.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown_key.yaml:7:5: policy.params.sharpnes: unknown parameter 'sharpnes'; expected one of: sharpness"));
}

TEST(Cli, WrongTypeExitsNonZeroWithFileLineAndExpectation) {
  const CliRun r = run("run " + kData + "wrong_type.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("wrong_type.yaml:5:15: scene.params.episodes: value 'three' is not an integer; expected int in [1, 100]"));
}

TEST(Cli, MissingPluginExitsNonZeroListingAvailableNames) {
  const CliRun r = run("run " + kData + "missing_plugin.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("missing_plugin.yaml:5:11: policy.plugin: no policy plugin named 'igml_q'; available policy plugins: "));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("available policy plugins: [a-z_, ]*test_colour"));
}

TEST(Cli, MissingFileIsOneErrorLine) {
  const CliRun r = run("run /nonexistent/pipeline.yaml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("fewgrasp: error: /nonexistent/pipeline.yaml: cannot open file for reading"));
}

TEST(Cli, CheckValidatesWithoutRunning) {
  const CliRun r = run("run --check " + kData + "good.yaml");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("valid pipeline 'discs'"));
}

TEST(Cli, UnknownSubcommandFails) {
  EXPECT_NE(run("frobnicate").exit_code, 0);
}

// One bad library in the search path once stopped every command, `plugins list` included.
TEST(Cli, BrokenPluginLibraryIsListedAndSkippedAndOnlyAPipelineNeedingItFails) {
  const std::string fixtures = std::string(FEWGRASP_BINARY_DIR) + "/test-plugins/";
  const char* before = std::getenv("FEWGRASP_PLUGIN_PATH");
  const std::string saved = before ? before : "";
  setenv("FEWGRASP_PLUGIN_PATH", (fixtures + "good:" + fixtures + "no_entry:" + fixtures + "entry_throws_foreign").c_str(), 1);
  const CliRun list = run("plugins list");
  const CliRun good = run("run --check " + kData + "good.yaml");
  const CliRun missing = run("run --check " + kData + "missing_plugin.yaml");
  setenv("FEWGRASP_PLUGIN_PATH", saved.c_str(), 1);
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_THAT(list.output, ::testing::ContainsRegex("policy +test_colour +0\\.1\\.0"));
  EXPECT_THAT(list.output, ::testing::ContainsRegex("BROKEN .*libfixture_no_entry\\.so"));
  EXPECT_THAT(list.output, HasSubstr("not a fewgrasp plugin"));
  EXPECT_THAT(list.output, HasSubstr("fixture::RegistrationFailed, which is not a std::exception"));
  EXPECT_THAT(list.output, HasSubstr("2 broken libraries"));
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("2 plugin libraries were skipped"));
}

TEST(Cli, PlanRefusesNegativeSeedZeroWidthAndNonFiniteNumbers) {
  const CliRun seed = run("plan --seed -1 --out /nonexistent/x");
  EXPECT_NE(seed.exit_code, 0);
  EXPECT_THAT(seed.output, HasSubstr("--seed: value -1 is negative; expected an integer >= 0"));
  const CliRun timeout = run("plan --timeout nan --out /nonexistent/x");
  EXPECT_NE(timeout.exit_code, 0);
  EXPECT_THAT(timeout.output, HasSubstr("value nan is not a finite number"));
  const CliRun grasp = run("plan --empty-scene --grasp 0.4,0.0,0.1,0,inf --out /nonexistent/x");
  EXPECT_NE(grasp.exit_code, 0);
  EXPECT_THAT(grasp.output, HasSubstr("value inf is not a finite number"));
  const CliRun width = run("plan --empty-scene --grasp 0.4,0.0,0.1,0,0 --out /nonexistent/x");
  EXPECT_EQ(width.exit_code, 1);
  EXPECT_THAT(width.output, HasSubstr("--grasp: width 0.000000 m; expected > 0 m"));
}
