#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/pipeline/pipeline.h"
#include "fewgrasp/pipeline/report.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using ::testing::HasSubstr;

namespace {
const fs::path kData = fs::path(FEWGRASP_TEST_DATA_DIR) / "data";
const plugin::Registry& registry() {
  static const plugin::Registry r({fs::path(FEWGRASP_FIXTURE_DIR) / "good"});
  return r;
}
std::string problemsOf(const std::string& file) {
  try {
    loadPipeline(kData / file, registry());
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "(valid)";
}
}  // namespace

TEST(Pipeline, ValidFileResolvesPluginsParamsAndOutput) {
  const PipelineSpec s = loadPipeline(kData / "good.yaml", registry());
  EXPECT_EQ(s.name, "discs");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.scene.params.get<int>("episodes"), 4);
  EXPECT_DOUBLE_EQ(s.policy.params.get<double>("sharpness"), 0.05);  // default filled in
  EXPECT_EQ(s.output, (kData / "out/discs").lexically_normal());
  EXPECT_FALSE(s.planner.has_value());
}

TEST(Pipeline, UnknownKeysAreReportedWithLines) {
  const std::string msg = problemsOf("unknown_key.yaml");
  EXPECT_THAT(msg, HasSubstr("unknown_key.yaml:7:5: policy.params.sharpnes: unknown parameter 'sharpnes'; expected one of: sharpness"));
  EXPECT_THAT(msg, HasSubstr("unknown_key.yaml:12:1: extra_section: unknown key 'extra_section'"));
}

TEST(Pipeline, WrongTypesAreReportedWithValueAndExpectation) {
  const std::string msg = problemsOf("wrong_type.yaml");
  EXPECT_THAT(msg, HasSubstr("wrong_type.yaml:5:15: scene.params.episodes: value 'three' is not an integer; expected int in [1, 100]"));
  EXPECT_THAT(msg, HasSubstr("wrong_type.yaml:13:19: executor.params.tolerance_px: value a list is not a number"));
}

TEST(Pipeline, OutOfRangeValue) {
  EXPECT_THAT(problemsOf("out_of_range.yaml"),
              HasSubstr("out_of_range.yaml:5:11: scene.params.size: value '4096' is out of range; expected int in [64, 512]"));
}

TEST(Pipeline, MissingPluginListsAvailableNamesAndMissingSection) {
  const std::string msg = problemsOf("missing_plugin.yaml");
  EXPECT_THAT(msg, HasSubstr("missing_plugin.yaml:5:11: policy.plugin: no policy plugin named 'igml_q'; available policy plugins: test_colour"));
  EXPECT_THAT(msg, HasSubstr("executor: missing required section 'executor'"));
}

TEST(Pipeline, DuplicateKeysAreRefusedBeforeTheFirstOneCanWin) {
  const std::string msg = problemsOf("duplicate_key.yaml");
  EXPECT_THAT(msg, HasSubstr("duplicate_key.yaml:13:1: executor: duplicate key 'executor' (first at line 11)"));
  EXPECT_THAT(msg, HasSubstr("duplicate_key.yaml:6:36: scene.params.size: duplicate key 'size' (first at line 6)"));
}

TEST(Pipeline, NanParameterIsRefusedAtValidationNamingTheKey) {
  const fs::path f = fs::temp_directory_path() / "fewgrasp_pipeline_nan.yaml";
  std::string text = readTextFile(kData / "good.yaml");
  text.replace(text.find("  plugin: test_colour\n"), 21, "  plugin: test_colour\n  params: {sharpness: nan}\n");
  writeTextAtomically(f, text);
  std::string msg = "(valid)";
  try {
    loadPipeline(f, registry());
  } catch (const ValidationError& e) {
    msg = e.what();
  }
  fs::remove(f);
  EXPECT_THAT(msg, HasSubstr("policy.params.sharpness: value 'nan' is not a finite number; expected double in [0.001, 1]"));
}

TEST(Pipeline, SyntaxErrorNamesFileAndLine) {
  EXPECT_THAT(problemsOf("syntax_error.yaml"), HasSubstr("syntax_error.yaml:"));
  EXPECT_THAT(problemsOf("syntax_error.yaml"), HasSubstr("YAML syntax error"));
}

TEST(Pipeline, MissingFileIsAnInputErrorNamingIt) {
  EXPECT_THROW(loadPipeline(kData / "nope.yaml", registry()), InputError);
}

TEST(Pipeline, RunsEndToEndThroughPluginsAndWritesTheReport) {
  PipelineSpec s = loadPipeline(kData / "good.yaml", registry());
  s.output = fs::temp_directory_path() / "fewgrasp_pipeline_test";
  fs::remove_all(s.output);
  const PipelineResult r = runPipeline(s, registry());
  ASSERT_EQ(r.episodes.size(), 4u);
  // The colour policy finds the red disc in every episode of this seed.
  EXPECT_EQ(r.successes(), 4);
  EXPECT_EQ(r.episodes[0].episode_id, "disc_0");
  const std::string csv = readTextFile(r.results_csv);
  EXPECT_THAT(csv, HasSubstr("episode,id,success,found,error_px,message"));
  const std::string md = readTextFile(r.report_markdown);
  EXPECT_THAT(md, HasSubstr("**Episodes: 4/4 succeeded** (100.0 % [51.0, 100.0] (4 / 4), Wilson 95 % interval)."));
  EXPECT_THAT(md, HasSubstr("| found | 4 |"));
  // The executor's running headline figure: set after every episode, the last value stays.
  ASSERT_EQ(r.summary.size(), 1u);
  EXPECT_EQ(r.summary[0], (std::pair<std::string, std::string>{"found so far", "4/4"}));
  EXPECT_THAT(md, HasSubstr("| found so far | 4/4 |"));
  fs::remove_all(s.output);
}

TEST(Report, ARunStartsWithoutTheFiguresOfAnEarlierRun) {
  const fs::path dir = fs::temp_directory_path() / "fewgrasp_report_stale";
  fs::remove_all(dir);
  {
    Report earlier(dir);
    earlier.addFigure("pick_e000_03", cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(0)));
  }
  writeTextAtomically(dir / "notes.txt", "kept");
  ASSERT_TRUE(fs::exists(dir / "figures" / "pick_e000_03.png"));
  Report now(dir);
  EXPECT_FALSE(fs::exists(dir / "figures" / "pick_e000_03.png"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // only figures/ belongs to the report as a whole
  now.addFigure("pick_e000_00", cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(0)));
  EXPECT_TRUE(fs::exists(dir / "figures" / "pick_e000_00.png"));
  fs::remove_all(dir);
}

TEST(Pipeline, SameSeedSameResults) {
  PipelineSpec s = loadPipeline(kData / "good.yaml", registry());
  s.output = fs::temp_directory_path() / "fewgrasp_pipeline_seed";
  const std::string a = readTextFile(runPipeline(s, registry()).results_csv);
  const std::string b = readTextFile(runPipeline(s, registry()).results_csv);
  EXPECT_EQ(a, b);
  s.seed = 4;
  EXPECT_NE(readTextFile(runPipeline(s, registry()).results_csv), a);
  fs::remove_all(s.output);
}

TEST(Pipeline, ARunReplacesTheEarlierOutputOnlyWhenCompleteAndKeepsItAsPrevious) {
  PipelineSpec s = loadPipeline(kData / "good.yaml", registry());
  const fs::path root = fs::temp_directory_path() / "fewgrasp_pipeline_staged";
  fs::remove_all(root);
  s.output = root / "out";
  runPipeline(s, registry());
  writeTextAtomically(s.output / "figures" / "from_the_first_run.png", "x");
  const PipelineResult second = runPipeline(s, registry());
  EXPECT_EQ(second.report_markdown, fs::absolute(s.output) / "report.md");
  EXPECT_TRUE(fs::exists(second.report_markdown));
  EXPECT_FALSE(fs::exists(s.output / "figures" / "from_the_first_run.png"));  // not mixed into the new run
  EXPECT_TRUE(fs::exists(root / "out.previous" / "figures" / "from_the_first_run.png"));  // nor deleted
  int staging = 0;
  for (const auto& e : fs::directory_iterator(root)) staging += e.path().filename().string().find(".partial-") != std::string::npos;
  EXPECT_EQ(staging, 0);
  // A folder holding something else is not a run's output: refused before any episode runs.
  writeTextAtomically(root / "mine" / "notes.txt", "precious");
  s.output = root / "mine";
  EXPECT_THROW(runPipeline(s, registry()), InputError);
  EXPECT_EQ(readTextFile(root / "mine" / "notes.txt"), "precious");
  fs::remove_all(root);
}

TEST(Pipeline, OutputThatIsThePipelinesOwnFolderIsRefusedAtValidation) {
  for (const std::string out : {"\"\"", ".", "./"}) {
    const fs::path f = fs::temp_directory_path() / "fewgrasp_pipeline_own_folder.yaml";
    std::string text = readTextFile(kData / "good.yaml");
    text.replace(text.find("output: out/discs"), 17, "output: " + out);
    writeTextAtomically(f, text);
    std::string msg = "(valid)";
    try {
      loadPipeline(f, registry());
    } catch (const ValidationError& e) {
      msg = e.what();
    }
    fs::remove(f);
    EXPECT_THAT(msg, HasSubstr(":3:9: output: value "));
    EXPECT_THAT(msg, HasSubstr("is the pipeline's own folder"));
  }
}

TEST(Pipeline, AskingForMoreEpisodesThanTheSceneHasIsAnError) {
  PipelineSpec s = loadPipeline(kData / "good.yaml", registry());
  s.episodes = 99;
  s.output = fs::temp_directory_path() / "fewgrasp_pipeline_many";
  EXPECT_THROW(runPipeline(s, registry()), InputError);
}
