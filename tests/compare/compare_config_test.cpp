// fewgrasp compare: config validation, branch assignment, table columns and figures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/compare_config.h"
#include "fewgrasp/evaluation/compare_figure.h"
#include "fewgrasp/evaluation/compare_run.h"
#include "fewgrasp/pipeline/diagnostics.h"

namespace fewgrasp::evaluation {
namespace {

namespace fs = std::filesystem;

const plugin::Registry& plugins() {
  static const plugin::Registry r({fs::path(FEWGRASP_BINARY_DIR) / "lib" / "fewgrasp" / "plugins"});
  return r;
}

fs::path writeConfig(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "fewgrasp_compare_config_test";
  fs::create_directories(dir);
  const fs::path f = dir / name;
  std::ofstream(f) << text;
  return f;
}

TEST(CompareConfig, ReadsPoliciesDecodersAndResolvesPaths) {
  const fs::path f = writeConfig("ok.yaml", R"(name: demo
dataset: data/tiny
splits: [test1, noise]
shots: [1, 2]
policies:
  - label: Matching
    plugin: template_match
    params: { rotations: 8 }
    decoder: { plugin: quality_peaks, params: { max_grasps: 2 } }
)");
  const CompareConfig c = loadCompareConfig(f, plugins());
  EXPECT_EQ(c.name, "demo");
  EXPECT_EQ(c.dataset, f.parent_path() / "data/tiny");
  EXPECT_EQ(c.output, f.parent_path() / "out" / "demo");
  EXPECT_EQ(c.splits, (std::vector<std::string>{"test1", "noise"}));
  EXPECT_EQ(c.shots, (std::vector<int>{1, 2}));
  ASSERT_EQ(c.policies.size(), 1u);
  EXPECT_EQ(c.policies[0].label, "Matching");
  EXPECT_EQ(c.policies[0].policy.params.get<int>("rotations"), 8);
  EXPECT_EQ(c.policies[0].decoder.params.get<int>("max_grasps"), 2);
}

TEST(CompareConfig, ReportsEveryProblemWithFileLineAndKey) {
  const fs::path f = writeConfig("bad.yaml", R"(dataset: data/tiny
splits: [test1, test9]
shotz: 3
policies:
  - label: A
    plugin: no_such_policy
    decoder: { plugin: quality_peaks }
  - label: B
    plugin: template_match
    params: { rotations: 0 }
    decoder: { plugin: quality_peaks }
  - label: B
    plugin: template_match
)");
  try {
    loadCompareConfig(f, plugins());
    FAIL() << "expected a ValidationError";
  } catch (const ValidationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:2:"), std::string::npos) << what;  // the unknown split
    EXPECT_NE(what.find("test9"), std::string::npos) << what;
    EXPECT_NE(what.find("shotz"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_policy"), std::string::npos) << what;
    EXPECT_NE(what.find("policies[1].params.rotations"), std::string::npos) << what;
    EXPECT_NE(what.find("used twice"), std::string::npos) << what;
    EXPECT_NE(what.find("policies[2].decoder"), std::string::npos) << what;
  }
}

TEST(CompareRun, TableColumnsFollowTableI) {
  EXPECT_EQ(tableColumn("test1", "N"), "TS1 N");
  EXPECT_EQ(tableColumn("test2", "D"), "TS2 D");
  EXPECT_EQ(tableColumn("noise", "D"), "Noise");
  EXPECT_EQ(tableColumn("train", "C"), "Trained");
}

DecodedGrasp decoded(int branch, double x, double score) {
  DecodedGrasp g;
  g.branch = branch;
  g.pixel = {x, 10, 0, 30, score};
  return g;
}

TEST(CompareRun, InstanceAwareMethodsAnswerPerBranchIndiscriminateOnesByRank) {
  const std::vector<DecodedGrasp> grasps = {decoded(1, 5, 0.9), decoded(1, 6, 0.8), decoded(0, 7, 0.7)};
  auto aware = assignBranches(grasps, 2, true);
  ASSERT_TRUE(aware[0] && aware[1]);
  EXPECT_DOUBLE_EQ(aware[0]->x, 7);
  EXPECT_DOUBLE_EQ(aware[1]->x, 5);  // the first grasp of branch 1
  auto ranked = assignBranches(grasps, 2, false);
  EXPECT_DOUBLE_EQ(ranked[0]->x, 5);
  EXPECT_DOUBLE_EQ(ranked[1]->x, 6);
  auto one = assignBranches({decoded(0, 3, 0.5)}, 2, false);
  EXPECT_TRUE(one[0].has_value());
  EXPECT_FALSE(one[1].has_value());
}

TEST(CompareFigure, DrawsOneRowPerMethodWithPredictedGraspsInBranchColours) {
  PinholeIntrinsics k;
  k.fx = k.fy = 600;
  k.cx = k.cy = 224;
  k.width = k.height = 448;
  RgbdImage im;
  im.camera = CameraModel(k, Eigen::Isometry3d::Identity());
  im.rgb = cv::Mat(448, 448, CV_8UC3, cv::Scalar(128, 128, 128));
  im.depth = cv::Mat(448, 448, CV_32FC1, cv::Scalar(0.6f));
  TaskFigure f;
  f.title = "test1/task_000 (N)";
  f.support = im;
  f.query = im;
  f.demonstrations = {PlanarGrasp{100, 100, 0, 40, 1}, std::nullopt};
  f.truths = {{PlanarGrasp{200, 200, 90, 40, 1}}, {PlanarGrasp{300, 120, 45, 30, 1}}};
  FigureRow row;
  row.label = "M";
  row.maps.encoding = MapEncoding::QualityAngleWidth;
  row.maps.image_size = cv::Size(448, 448);
  row.maps.branches = {std::vector<cv::Mat>(4, cv::Mat::zeros(224, 224, CV_32FC1))};
  row.predictions = {PlanarGrasp{200, 200, 90, 40, 1}, std::nullopt};
  row.correct = {true, false};
  f.rows = {row, row};
  const cv::Mat fig = renderTaskFigure(f);
  // Header plus two method rows of 256 + 26 px, below a 34 px title; three columns.
  EXPECT_EQ(fig.rows, 34 + 3 * (256 + 26));
  EXPECT_EQ(fig.cols, 3 * 256);
  ASSERT_EQ(fig.type(), CV_8UC3);
  // The o1 prediction (red jaws) is drawn in the first method row at the grasp centre.
  const int y0 = 34 + (256 + 26) + 26;
  const int c = int(200 * 256.0 / 448);
  const cv::Vec3b centre = fig.at<cv::Vec3b>(y0 + c, c);
  EXPECT_GT(centre[0], 180);
  EXPECT_LT(centre[2], 100);
}

TEST(CompareFigure, ConfidenceOfPrimitiveMapsIsThePapersMean) {
  GraspMaps m;
  m.encoding = MapEncoding::GraspPrimitives;
  m.image_size = cv::Size(448, 448);
  m.branches = {std::vector<cv::Mat>(9, cv::Mat::zeros(28, 28, CV_32FC1))};
  for (auto& c : m.branches[0]) c = c.clone();
  m.branches[0][2].at<float>(3, 4) = 0.8f;
  m.branches[0][7].at<float>(3, 4) = 0.4f;
  const cv::Mat c = displayConfidence(m, 0);
  EXPECT_FLOAT_EQ(c.at<float>(3, 4), 0.6f);
  EXPECT_TRUE(displayConfidence(m, 1).empty());
}

}  // namespace
}  // namespace fewgrasp::evaluation
