#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/plugin/number_check.h"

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

// NaN compares false with every bound, so it passed each range check and acted as a value;
// infinity passed wherever a range has no upper bound. Both are refused for every number.
TEST(YamlConfig, NanAndInfinityAreRefusedForEveryNumberWithTheKeyNamed) {
  ParamSchema s;
  s.number("threshold", 0.8, "confidence to act").range(0, 1);
  s.number("inner_lr", 0.1, "inner learning rate").atLeast(0);  // no upper bound
  s.number("gamma", 1.0, "any number");                          // no bound at all
  s.numbers("bin_xy", std::vector<double>{0.4, -0.3}, "bin position");
  for (const std::string bad : {"nan", "NaN", "inf", "-inf", "infinity"}) {
    auto cfg = YamlConfig::parse("p:\n  threshold: " + bad + "\n  inner_lr: " + bad + "\n  gamma: " + bad +
                                     "\n  bin_xy: [" + bad + ", " + bad + "]\n",
                                 "/cfg/run.yaml");
    const Params p = cfg.readParams(s, cfg.root()["p"], "p");
    std::string all;
    for (const auto& d : cfg.problems()) all += d.format() + "\n";
    EXPECT_EQ(cfg.problems().size(), 5u) << all;
    EXPECT_THAT(all, HasSubstr(":2:14: p.threshold: value '" + bad + "' is not a finite number; expected double in [0, 1]"));
    EXPECT_THAT(all, HasSubstr(":3:13: p.inner_lr: value '" + bad + "' is not a finite number"));
    EXPECT_THAT(all, HasSubstr(":4:10: p.gamma: value '" + bad + "' is not a finite number"));
    EXPECT_THAT(all, HasSubstr("p.bin_xy: value '" + bad + "' is not a finite number"));
  }
}

TEST(YamlConfig, NumberProblemIsTheOneRuleForFinitenessAndRange) {
  ParamSpec spec;
  spec.range(0, 1);
  EXPECT_EQ(numberProblem(spec, 0.5), "");
  EXPECT_EQ(numberProblem(spec, std::nan("")), "is not a finite number");
  EXPECT_EQ(numberProblem(spec, 1.5), "is out of range");
  ParamSpec open;
  EXPECT_EQ(numberProblem(open, HUGE_VAL), "is not a finite number");
}

namespace {
/// The formatted problems of parsing `text`, one a line; "" when it parses.
std::string parseProblems(const std::string& text) {
  try {
    YamlConfig::parse(text, "/cfg/run.yaml");
  } catch (const ValidationError& e) {
    std::string all;
    for (const auto& d : e.diagnostics()) all += d.format() + "\n";
    return all;
  }
  return "";
}
}  // namespace

// yaml-cpp keeps both and lets the first win, so a second `executor:` naming a plugin that does
// not exist went unnoticed.
TEST(YamlConfig, DuplicateKeyIsRefusedNamingBothLines) {
  const std::string all = parseProblems("name: a\nexecutor:\n  plugin: pick\nexecutor:\n  plugin: nothing_like_it\n");
  EXPECT_THAT(all, HasSubstr("/cfg/run.yaml:4:1: executor: duplicate key 'executor' (first at line 2)"));
  EXPECT_THAT(parseProblems("p:\n  params: {threshold: 0.5, threshold: 0.9}\n"),
              HasSubstr(":2:28: p.params.threshold: duplicate key 'threshold' (first at line 2)"));
  EXPECT_THAT(parseProblems("list:\n  - {a: 1, b: 2}\n  - {a: 1, a: 2}\n"), HasSubstr("list[1].a: duplicate key 'a'"));
  // The same key in two different maps is fine.
  EXPECT_EQ(parseProblems("a: {x: 1}\nb: {x: 1}\nc: [{x: 1}, {x: 2}]\n"), "");
}

TEST(YamlConfig, SecondDocumentIsRefused) {
  EXPECT_THAT(parseProblems("a: 1\n---\nb: 2\n"), HasSubstr("/cfg/run.yaml:2:1: a second YAML document"));
  EXPECT_EQ(parseProblems("---\na: 1\n...\n"), "");
  EXPECT_EQ(parseProblems(""), "");
}

TEST(YamlConfig, UnknownTagIsRefusedAndCoreTagsAccepted) {
  EXPECT_THAT(parseProblems("threshold: !percent 50\n"),
              HasSubstr("/cfg/run.yaml:1:12: threshold: unknown tag '!percent'"));
  EXPECT_THAT(parseProblems("bins: !!set {a, b}\n"), HasSubstr("bins: unknown tag '!!set'"));
  EXPECT_EQ(parseProblems("name: !!str 123\nn: !!int 4\nq: \"quoted\"\n"), "");
}

TEST(YamlConfig, AnAliasBombIsRefusedOnceByTheExpansionBoundNotByTheStrictnessCheck) {
  // Nine levels of nine aliases: 9^9 nodes if expanded, a few hundred events if not. The
  // strictness check reads events, so it finds nothing; the bound on the expanded size
  // (issue 25) refuses the document, with one problem.
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 9; ++k) text += ", " + prev;
    text += "]\n";
  }
  const std::string problems = parseProblems(text);
  EXPECT_THAT(problems, HasSubstr("expands to more than 1000000 nodes"));
  EXPECT_EQ(std::count(problems.begin(), problems.end(), '\n'), 1) << problems;
}
