#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/pipeline/yaml_config.h"

using namespace fewgrasp;
using namespace fewgrasp::plugin;
using ::testing::HasSubstr;

namespace {
ParamSchema schema() {
  ParamSchema s;
  s.number("threshold", 0.8, "confidence to act").range(0, 1);
  s.integer("shots", 5, "support images").range(1, 5);
  s.text("input", std::string("rgbd"), "channels").oneOf({"rgb", "rgbd"});
  s.path("checkpoint", std::nullopt, "model file");
  s.flag("draw", true, "write figures");
  s.numbers("place", std::vector<double>{0.4, -0.3}, "place position");
  return s;
}
}  // namespace

TEST(YamlConfig, ValidValuesDefaultsAndPathResolution) {
  auto cfg = YamlConfig::parse("p:\n  threshold: 0.5\n  checkpoint: models/x.pt\n  draw: false\n", "/cfg/run.yaml");
  const Params p = cfg.readParams(schema(), cfg.root()["p"], "p");
  EXPECT_TRUE(cfg.problems().empty());
  EXPECT_DOUBLE_EQ(p.get<double>("threshold"), 0.5);
  EXPECT_EQ(p.get<int>("shots"), 5);
  EXPECT_FALSE(p.get<bool>("draw"));
  EXPECT_EQ(p.get<std::string>("checkpoint"), "/cfg/models/x.pt");  // against the file's folder
}

TEST(YamlConfig, EveryProblemIsReportedWithLineKeyValueAndExpectation) {
  auto cfg = YamlConfig::parse(
      "p:\n"
      "  threshold: 1.5\n"     // line 2: out of range
      "  shots: two\n"         // line 3: wrong type
      "  input: depth\n"       // line 4: not a choice
      "  colour: red\n"        // line 5: unknown
      "  place: [0.1, x]\n",   // line 6: list element
      "/cfg/run.yaml");
  cfg.readParams(schema(), cfg.root()["p"], "p");
  const auto& ps = cfg.problems();
  ASSERT_EQ(ps.size(), 6u);  // the five above and the missing checkpoint
  std::string all;
  for (const auto& d : ps) all += d.format() + "\n";
  EXPECT_THAT(all, HasSubstr("/cfg/run.yaml:2:14: p.threshold: value '1.5' is out of range; expected double in [0, 1]"));
  EXPECT_THAT(all, HasSubstr("/cfg/run.yaml:3:10: p.shots: value 'two' is not an integer; expected int in [1, 5]"));
  EXPECT_THAT(all, HasSubstr(":4:10: p.input: value 'depth' is not allowed; expected string one of {rgb, rgbd}"));
  EXPECT_THAT(all, HasSubstr(":5:3: p.colour: unknown parameter 'colour'; expected one of: threshold, shots"));
  EXPECT_THAT(all, HasSubstr(":6:16: p.place: value 'x' is not a number"));
  EXPECT_THAT(all, HasSubstr("p.checkpoint: missing required parameter 'checkpoint'; expected path"));
  EXPECT_THROW(cfg.throwIfProblems(), ValidationError);
}

TEST(YamlConfig, SyntaxErrorCarriesLine) {
  try {
    YamlConfig::parse("a: [1, 2\nb: 3\n", "/x.yaml");
    FAIL();
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_GT(e.diagnostics()[0].line, 0);
    EXPECT_THAT(e.what(), HasSubstr("/x.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("YAML syntax error"));
  }
}

TEST(YamlConfig, NonMapParamsAreOneProblem) {
  auto cfg = YamlConfig::parse("p: [1, 2]\n", "/x.yaml");
  cfg.readParams(schema(), cfg.root()["p"], "p");
  ASSERT_EQ(cfg.problems().size(), 1u);
  EXPECT_THAT(cfg.problems()[0].message, HasSubstr("expected a map of parameters"));
}
