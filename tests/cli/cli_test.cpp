// The `fewgrasp` program as a user meets it: exit codes and the one-line errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
