// `fewgrasp dataset import`: Cornell and Jacquard files, written here in miniature, become
// indiscriminate tasks that `dataset check` accepts; malformed files are refused by file and line.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/dataset/import.h"
#include "test_dataset_fixture.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using namespace fewgrasp::dataset;
using ::testing::HasSubstr;

namespace {

void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// A 64 x 48 scene: grey table with a darker object block at columns 20..44, rows 14..34.
cv::Mat sceneBgr() {
  cv::Mat bgr(48, 64, CV_8UC3, cv::Scalar(120, 120, 120));
  bgr(cv::Rect(20, 14, 24, 20)).setTo(cv::Scalar(40, 60, 200));
  return bgr;
}

cv::Mat depthMetres() {
  cv::Mat d(48, 64, CV_32FC1, cv::Scalar(0.70f));
  d(cv::Rect(20, 14, 24, 20)).setTo(0.65f);
  return d;
}

// Cornell: one rectangle centred on the block, closing along +u, 16 px open.
const char* kCornellRect = "24 20\n40 20\n40 28\n24 28\n";

void writeCornellScene(const fs::path& dir, const std::string& stem, bool point_cloud) {
  fs::create_directories(dir);
  cv::imwrite((dir / (stem + "r.png")).string(), sceneBgr());
  writeText(dir / (stem + "cpos.txt"), kCornellRect);
  writeText(dir / (stem + "cneg.txt"), "0 0\n5 0\n5 5\n0 5\n");
  if (!point_cloud) {
    cv::imwrite((dir / (stem + "d.tiff")).string(), depthMetres());
    return;
  }
  std::string pcd = "# .PCD v.7 - Point Cloud Data file format\nFIELDS x y z rgb index\nSIZE 4 4 4 4 4\n"
                    "TYPE F F F F U\nCOUNT 1 1 1 1 1\nWIDTH 3072\nHEIGHT 1\nPOINTS 3072\nDATA ascii\n";
  for (int i = 0; i < 64 * 48; ++i) pcd += "0 0 700 0 " + std::to_string(i) + "\n";
  writeText(dir / (stem + ".txt"), pcd);
}

void writeJacquardScene(const fs::path& dir, int n, const std::string& grasps) {
  fs::create_directories(dir);
  const std::string prefix = (dir / (std::to_string(n) + "_" + dir.filename().string())).string();
  cv::imwrite(prefix + "_RGB.png", sceneBgr());
  cv::Mat mask(48, 64, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(20, 14, 24, 20)).setTo(255);
  cv::imwrite(prefix + "_mask.png", mask);
  cv::imwrite(prefix + "_perfect_depth.tiff", depthMetres());
  writeText(prefix + "_grasps.txt", grasps);
}

}  // namespace

TEST(CornellImport, RectangleBecomesAGraspAtItsCentreClosingAlongItsFirstEdge) {
  const fs::path f = dataset_test::tempFolder("cornell_rect") / "pcd0001cpos.txt";
  writeText(f, "10 20\n20 10\n30 30\n20 40\n" + std::string(kCornellRect));
  std::size_t nan = 0;
  const auto g = readCornellRectangles(f, &nan);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_DOUBLE_EQ(g[0].x, 20);
  EXPECT_DOUBLE_EQ(g[0].y, 25);
  EXPECT_NEAR(g[0].angle_deg, 45, 1e-9);  // p0 -> p1 goes right and up in the picture
  EXPECT_NEAR(g[0].width_px, std::sqrt(200.0), 1e-9);
  EXPECT_NEAR(g[1].angle_deg, 0, 1e-9);
  EXPECT_DOUBLE_EQ(g[1].width_px, 16);
  EXPECT_EQ(nan, 0u);
}

TEST(CornellImport, RectanglesWithNanCornersAreSkippedAndCounted) {
  const fs::path f = dataset_test::tempFolder("cornell_nan") / "pcd0132cpos.txt";
  writeText(f, std::string("NaN NaN\n256 313\n277 313\nNaN NaN\n") + kCornellRect);
  std::size_t nan = 0;
  EXPECT_EQ(readCornellRectangles(f, &nan).size(), 1u);
  EXPECT_EQ(nan, 1u);
}

TEST(CornellImport, MalformedCornerLineNamesFileLineValueAndExpectation) {
  const fs::path f = dataset_test::tempFolder("cornell_bad") / "pcd0001cpos.txt";
  writeText(f, "10 20\n12 abc\n30 30\n20 40\n");
  EXPECT_THAT(message([&] { readCornellRectangles(f, nullptr); }),
              HasSubstr(f.string() + ":2: '12 abc'; expected two numbers 'x y'"));
  writeText(f, "10 20\n20 10\n30 30\n");
  EXPECT_THAT(message([&] { readCornellRectangles(f, nullptr); }), HasSubstr("3 corner lines; expected four per rectangle"));
}

TEST(JacquardImport, AngleIsNegatedIntoTheFormatsConventionAndTheJawIsNotKept) {
  const fs::path f = dataset_test::tempFolder("jacquard_line") / "0_abc_grasps.txt";
  writeText(f, "50;60;30;20;10\n51.5;61;-45.5;25;12\n");
  const auto g = readJacquardGrasps(f);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_DOUBLE_EQ(g[0].x, 50);
  EXPECT_DOUBLE_EQ(g[0].y, 60);
  EXPECT_DOUBLE_EQ(g[0].angle_deg, 150);  // 30 degrees clockwise as seen = 150 counter-clockwise
  EXPECT_DOUBLE_EQ(g[0].width_px, 20);
  EXPECT_DOUBLE_EQ(g[1].angle_deg, 45.5);
}

TEST(JacquardImport, MalformedGraspLineNamesFileLineValueAndExpectation) {
  const fs::path f = dataset_test::tempFolder("jacquard_bad") / "0_abc_grasps.txt";
  writeText(f, "50;60;30;20;10\n1;2;3;4\n");
  EXPECT_THAT(message([&] { readJacquardGrasps(f); }),
              HasSubstr(f.string() + ":2: '1;2;3;4'; expected five finite numbers 'x;y;theta;opening;jaw'"));
  writeText(f, "1;2;3;0;4\n");
  EXPECT_THAT(message([&] { readJacquardGrasps(f); }), HasSubstr(":1: '1;2;3;0;4'; expected an opening > 0 px"));
}

TEST(CornellImport, PointCloudPointsLandAtTheirIndexPixelAsDistanceInMetres) {
  const fs::path f = dataset_test::tempFolder("cornell_pcd") / "pcd0001.txt";
  writeText(f, "FIELDS x y z rgb index\nDATA ascii\n300 0 400 4.2e6 5\n0 0 1000 0 70\n");
  const cv::Mat d = readCornellPointCloud(f, cv::Size(64, 48));
  EXPECT_FLOAT_EQ(d.at<float>(0, 5), 0.5f);
  EXPECT_FLOAT_EQ(d.at<float>(1, 6), 1.0f);
  EXPECT_EQ(cv::countNonZero(d), 2);
  writeText(f, "FIELDS x y z rgb index\nDATA ascii\n0 0 1 0 99999\n");
  EXPECT_THAT(message([&] { readCornellPointCloud(f, cv::Size(64, 48)); }), HasSubstr(":3: '0 0 1 0 99999'; expected an index in [0, 3072)"));
}

TEST(CornellImport, ImportedFolderPassesCheckAndLoadsAsIndiscriminateTasks) {
  const fs::path src = dataset_test::tempFolder("cornell_src"), out = dataset_test::tempFolder("cornell_out") / "ds";
  for (int i = 0; i < 5; ++i) writeCornellScene(src / "01", "pcd010" + std::to_string(i), i == 0);
  ImportOptions o;
  o.format = ImportFormat::Cornell;
  o.test_fraction = 0.4;
  o.validation_fraction = 0.0;
  const ImportSummary s = importDataset(src, out, o);
  EXPECT_EQ(s.scenes, 5u);
  EXPECT_EQ(s.test_tasks, 2u);
  EXPECT_EQ(s.train_tasks, 3u);
  EXPECT_EQ(s.grasps, 5u);
  EXPECT_EQ(s.negative_files, 5u);
  const CheckReport r = check(out);
  EXPECT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front().format());
  const Dataset d = Dataset::open(out);
  ASSERT_EQ(d.splits(), (std::vector<std::string>{"train", "test1"}));
  EXPECT_DOUBLE_EQ(d.camera().intrinsics().fx, 525.0);
  const Task& t = d.tasks("test1").front();
  EXPECT_TRUE(t.targets[0].empty() && t.targets[1].empty());
  ASSERT_EQ(t.query.size(), 1u);
  const ExampleData e = t.query.front().load(d.camera());
  ASSERT_EQ(e.objects.size(), 1u);
  EXPECT_EQ(e.objects[0].branch, -1);
  ASSERT_EQ(e.objects[0].good_grasps.size(), 1u);
  EXPECT_DOUBLE_EQ(e.objects[0].good_grasps[0].grasp.x, 32);
  EXPECT_DOUBLE_EQ(e.objects[0].good_grasps[0].grasp.width_px, 16);
  EXPECT_GT(e.image.depth.at<float>(24, 32), 0.64f);  // 0.65 m from a TIFF, 0.70 m from the point cloud
  EXPECT_LT(e.image.depth.at<float>(24, 32), 0.71f);
  EXPECT_THROW(t.supportSet(1, d.camera()), UsageError);  // no targets, no demonstrations
  EXPECT_EQ(d.tasks("train").front().training.size(), 1u);
}

TEST(JacquardImport, ImportedFolderPassesCheckAndDropsGraspsOffTheMaskCountingThem) {
  const fs::path src = dataset_test::tempFolder("jacquard_src"), out = dataset_test::tempFolder("jacquard_out") / "ds";
  for (const char* object : {"1a2b", "3c4d"})
    for (int n = 0; n < 2; ++n) writeJacquardScene(src / object, n, "32;24;0;16;8\n32;24;90;12;8\n5;5;0;10;4\n");
  ImportOptions o;
  o.format = ImportFormat::Jacquard;
  o.test_fraction = 0.5;
  o.validation_fraction = 0.0;
  o.fx = 525.0;  // the default (the image width, 64 px here) would make 16 px wider than the gripper
  const ImportSummary s = importDataset(src, out, o);
  EXPECT_EQ(s.scenes, 4u);
  EXPECT_EQ(s.objects, 2u);
  EXPECT_EQ(s.grasps, 8u);
  EXPECT_EQ(s.off_object, 4u);  // (5, 5) is on the table in every scene
  EXPECT_THAT(s.describe(), HasSubstr("4 off the object's mask"));
  const CheckReport r = check(out);
  EXPECT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front().format());
  const Dataset d = Dataset::open(out);
  const Task& t = d.tasks("train").front();
  ASSERT_EQ(t.training.size(), 2u);
  EXPECT_EQ(t.training[0].id, "train/" + t.id + "/v0");
  const ExampleData e = t.training[0].load(d.camera());
  EXPECT_EQ(cv::countNonZero(e.objects[0].mask), 24 * 20);
  EXPECT_DOUBLE_EQ(e.objects[0].good_grasps[0].grasp.angle_deg, 0);
  EXPECT_DOUBLE_EQ(e.objects[0].good_grasps[1].grasp.angle_deg, 90);
}

TEST(DatasetImport, MalformedFileMidwayLeavesNoOutputFolder) {
  const fs::path src = dataset_test::tempFolder("cornell_broken"), parent = dataset_test::tempFolder("cornell_broken_out");
  for (int i = 0; i < 3; ++i) writeCornellScene(src / "01", "pcd020" + std::to_string(i), false);
  writeText(src / "01" / "pcd0202cpos.txt", "1 2\n3 x\n5 6\n7 8\n");
  ImportOptions o;
  EXPECT_THAT(message([&] { importDataset(src, parent / "ds", o); }), HasSubstr("pcd0202cpos.txt:2: '3 x'"));
  EXPECT_FALSE(fs::exists(parent / "ds"));
  EXPECT_TRUE(fs::is_empty(parent));  // the staging folder is gone too
}

TEST(DatasetImport, NonEmptyOutputFolderIsRefusedAndKept) {
  const fs::path src = dataset_test::tempFolder("cornell_src2"), out = dataset_test::tempFolder("cornell_full");
  writeCornellScene(src / "01", "pcd0300", false);
  writeText(out / "mine.txt", "keep me");
  EXPECT_THROW(importDataset(src, out, ImportOptions{}), InputError);
  EXPECT_TRUE(fs::exists(out / "mine.txt"));
}

TEST(JacquardImport, WithoutAFocalLengthTheImageWidthIsTakenAndTooWideGraspsAreCounted) {
  const fs::path src = dataset_test::tempFolder("jacquard_src2"), out = dataset_test::tempFolder("jacquard_out2") / "ds";
  writeJacquardScene(src / "5e6f", 0, "32;24;0;16;8\n32;24;0;4;2\n");
  ImportOptions o;
  o.format = ImportFormat::Jacquard;
  o.test_fraction = 0.0;
  const ImportSummary s = importDataset(src, out, o);
  EXPECT_DOUBLE_EQ(Dataset::open(out).camera().intrinsics().fx, 64.0);
  EXPECT_EQ(s.too_wide, 1u);  // 16 px at 0.65 m through a 64 px focal length: 162 mm
  EXPECT_EQ(s.grasps, 1u);
}

TEST(DatasetImport, SourceWithoutAnnotationsNamesWhatWasExpected) {
  const fs::path src = dataset_test::tempFolder("empty_src");
  fs::create_directories(src);
  ImportOptions o;
  o.format = ImportFormat::Jacquard;
  EXPECT_THAT(message([&] { importDataset(src, src / "out", o); }), HasSubstr("no *_grasps.txt files"));
}

namespace {

// A checked import of three Cornell scenes, to plant faults in.
fs::path importedCornell(const std::string& name) {
  const fs::path src = dataset_test::tempFolder(name + "_src"), out = dataset_test::tempFolder(name) / "ds";
  for (int i = 0; i < 3; ++i) writeCornellScene(src / "01", "pcd040" + std::to_string(i), false);
  ImportOptions o;
  o.test_fraction = 0.0;
  o.validation_fraction = 0.0;
  importDataset(src, out, o);
  return out;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void replaceIn(const fs::path& p, const std::string& from, const std::string& to) {
  std::string s = readAll(p);
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << p;
  writeText(p, s.replace(at, from.size(), to));
}

}  // namespace

TEST(IndiscriminateTaskCheck, AnObjectMarkedAsATargetIsReported) {
  const fs::path ds = importedCornell("indiscriminate_branch");
  replaceIn(ds / "train" / "task_000" / "pcd0400_label.yaml", "branch: -1", "branch: 0");
  const CheckReport r = check(ds);
  std::string all;
  for (const auto& p : r.problems) all += p.format() + "\n";
  // Reported twice: as a target without target_grasps, and as no target of this task.
  EXPECT_THAT(all, HasSubstr("pcd0400_label.yaml: objects[0] (pcd0400): branch 0 but the task's target is ''"));
  EXPECT_EQ(r.problems.size(), 2u) << all;
}

TEST(IndiscriminateTaskCheck, ATaskWithOneTargetIsStillRefused) {
  const fs::path ds = importedCornell("indiscriminate_one");
  replaceIn(ds / "train" / "task_001" / "task.yaml", "targets: []", "targets:\n  - {branch: 0, object: pcd0401, point: 0}");
  const CheckReport r = check(ds);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.problems[0].format(), HasSubstr("targets: has 1 entries; expected 2 (o1, o2), or none for an indiscriminate task"));
}
