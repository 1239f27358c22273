// `dataset check`: a clean dataset passes; each kind of damage is reported, all at once.
#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/dataset.h"
#include "test_dataset_fixture.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using namespace fewgrasp::dataset;

namespace {

bool reported(const CheckReport& r, const std::string& file_part, const std::string& message_part, int line = -1) {
  for (const auto& p : r.problems)
    if (p.file.string().find(file_part) != std::string::npos && p.message.find(message_part) != std::string::npos &&
        (line < 0 || p.line == line))
      return true;
  return false;
}

std::string dump(const CheckReport& r) {
  std::string s;
  for (const auto& p : r.problems) s += p.format() + "\n";
  return s;
}

void replaceInFile(const fs::path& f, const std::string& from, const std::string& to) {
  std::string text = readTextFile(f);
  const auto pos = text.find(from);
  ASSERT_NE(pos, std::string::npos) << from << " not in " << f;
  text.replace(pos, from.size(), to);
  std::ofstream(f, std::ios::binary) << text;
}

}  // namespace

TEST(Check, GeneratedDatasetPasses) {
  const CheckReport r = check(dataset_test::smallDataset());
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.tasks, 5u);
  EXPECT_EQ(r.examples, 2u * 4 + 3u * 4);
}

TEST(Check, ReportsEveryProblemWithFileLineKeyAndValue) {
  const fs::path d = dataset_test::tempFolder("damaged");
  fs::copy(dataset_test::smallDataset(), d, fs::copy_options::recursive);
  const fs::path task = d / "test1" / "task_000";
  // 1. a missing image
  fs::remove(task / "q00_rgb.png");
  // 2. an image of the wrong size
  cv::imwrite((task / "q01_rgb.png").string(), cv::Mat(100, 120, CV_8UC3, cv::Scalar(1, 2, 3)));
  // 3. depth that is not 16-bit
  cv::imwrite((task / "s00_depth.png").string(), cv::Mat(448, 448, CV_8UC1, cv::Scalar(9)));
  // 4. an unknown key in a label (line 2)
  replaceInFile(task / "s01_label.yaml", "id: s01\n", "id: s01\ncolour: red\n");
  // 5. a grasp outside the image and 6. a target grasp off its object
  const fs::path label = d / "train" / "task_000" / "e001_label.yaml";
  {
    std::string text = readTextFile(label);
    const auto t = text.find("target_grasps:");
    const auto x = text.find("x: ", t);
    text.replace(x, text.find(',', x) - x, "x: 900.00");
    // The next object's target grasp (the check judges "on the object" for target grasps).
    const auto g = text.find("target_grasps:", t + 1);
    ASSERT_NE(g, std::string::npos) << label;
    const auto y = text.find("y: ", g);
    text.replace(y, text.find(',', y) - y, "y: 1.00");
    std::ofstream(label, std::ios::binary) << text;
  }
  // 7. a task naming an object that does not exist
  replaceInFile(d / "test2" / "task_000" / "task.yaml", "object: ", "object: ghost_");
  // 8. a good grasp (line 2 of its CSV) with an angle out of range, 9. a row that is not a number
  const fs::path good = d / "noise" / "task_000" / "s00_good_grasps.csv";
  {
    std::string text = readTextFile(good);
    const auto row2 = text.find('\n') + 1, row3 = text.find('\n', row2) + 1;
    std::string row = text.substr(row2, row3 - row2);
    const auto angle = row.rfind(',', row.rfind(',') - 1) + 1;  // the fifth field
    row.replace(angle, row.rfind(',') - angle, "181.00");
    std::string bad = text.substr(row2, row3 - row2);
    bad.replace(bad.rfind(',') + 1, std::string::npos, "wide\n");
    text = text.substr(0, row2) + row + bad + text.substr(row3);
    std::ofstream(good, std::ios::binary) << text;
  }

  const CheckReport r = check(d);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(reported(r, "q00_rgb.png", "missing")) << dump(r);
  EXPECT_TRUE(reported(r, "q01_rgb.png", "expected the camera's 448x448")) << dump(r);
  EXPECT_TRUE(reported(r, "s00_depth.png", "16-bit")) << dump(r);
  EXPECT_TRUE(reported(r, "s01_label.yaml", "unknown key 'colour'", 3)) << dump(r);
  EXPECT_TRUE(reported(r, "e001_label.yaml", "outside the 448x448 image")) << dump(r);
  EXPECT_TRUE(reported(r, "e001_label.yaml", "off its object")) << dump(r);
  EXPECT_TRUE(reported(r, "test2/task_000/task.yaml", "'ghost_")) << dump(r);
  EXPECT_TRUE(reported(r, "noise/task_000/s00_good_grasps.csv", "angle 181.00 is out of range", 2)) << dump(r);
  EXPECT_TRUE(reported(r, "noise/task_000/s00_good_grasps.csv", "width: value 'wide' is not a number", 3)) << dump(r);
  EXPECT_GE(r.problems.size(), 9u);
}

TEST(Check, NotADatasetFolder) {
  const CheckReport r = check("/nonexistent/fewgrasp_dataset");
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_NE(r.problems[0].message.find("not a directory"), std::string::npos);
}

// Fuzz mutants of a label's `branch` (2, 3, 100, 2^32): each one is reported as a problem of its
// label, and the other problems of the dataset are still in the report (they once indexed a
// two-element array out of bounds and lost the whole report).
TEST(Check, BranchOutOfRangeIsReportedAndTheRestOfTheReportKept) {
  for (const std::string bad : {"2", "3", "100", "4294967296"}) {
    const fs::path d = dataset_test::tempFolder("branch_" + bad);
    fs::copy(dataset_test::smallDataset(), d, fs::copy_options::recursive);
    const fs::path task = d / "test1" / "task_000";
    replaceInFile(task / "q00_label.yaml", "branch: 0", "branch: " + bad);
    fs::remove(task / "q01_rgb.png");
    const CheckReport r = check(d);
    EXPECT_TRUE(reported(r, "q00_label.yaml", "branch: value " + bad + " is out of range; expected -1, 0 or 1")) << dump(r);
    EXPECT_TRUE(reported(r, "q00_label.yaml", "no object with branch 0")) << dump(r);
    EXPECT_TRUE(reported(r, "q01_rgb.png", "missing")) << dump(r);
  }
}

// A stem with a folder in it scored another task's example under this task's targets.
TEST(Check, ExampleStemWithAFolderIsReported) {
  const fs::path d = dataset_test::tempFolder("stem");
  fs::copy(dataset_test::smallDataset(), d, fs::copy_options::recursive);
  const fs::path task = d / "test1" / "task_000" / "task.yaml";
  std::string text = readTextFile(task);
  const auto q = text.find("query: [");
  ASSERT_NE(q, std::string::npos);
  text.insert(q + 8, "../task_001/q00, ");
  std::ofstream(task, std::ios::binary) << text;
  const CheckReport r = check(d);
  EXPECT_TRUE(reported(r, "test1/task_000/task.yaml", "stem '../task_001/q00' is not a file name stem")) << dump(r);
  EXPECT_THROW(Dataset::open(d), InputError);
}

// The size comes from the PNG header: a huge image is refused without being decoded.
TEST(Check, ImageSizeIsCheckedFromThePngHeaderBeforeDecoding) {
  const fs::path d = dataset_test::tempFolder("huge_png");
  fs::copy(dataset_test::smallDataset(), d, fs::copy_options::recursive);
  const fs::path png = d / "test1" / "task_000" / "q00_rgb.png";
  std::string bytes = readTextFile(png);
  ASSERT_GT(bytes.size(), 24u);
  for (int i = 0; i < 2; ++i) {  // width and height = 30000 (big-endian), IHDR's CRC left stale
    const std::uint32_t v = 30000;
    for (int b = 0; b < 4; ++b) bytes[std::size_t(16 + 4 * i + b)] = char((v >> (24 - 8 * b)) & 0xff);
  }
  std::ofstream(png, std::ios::binary) << bytes;
  const CheckReport r = check(d);
  EXPECT_TRUE(reported(r, "q00_rgb.png", "image is 30000x30000; expected the camera's 448x448")) << dump(r);
  const Dataset ds = Dataset::open(d);
  try {
    ds.task("test1", "task_000").query.front().load(ds.camera());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("image is 30000x30000"), std::string::npos) << e.what();
  }
}

TEST(Check, RequireValidLooksOnlyAtTheTasksToBeScoredAndNamesTheFirstProblem) {
  const fs::path d = dataset_test::tempFolder("require_valid");
  fs::copy(dataset_test::smallDataset(), d, fs::copy_options::recursive);
  // o1 = o2 in test2 only.
  const fs::path task = d / "test2" / "task_000" / "task.yaml";
  std::string text = readTextFile(task);
  const auto o1 = text.find("object: ") + 8, o2 = text.find("object: ", o1) + 8;
  text.replace(o2, text.find(',', o2) - o2, text.substr(o1, text.find(',', o1) - o1));
  std::ofstream(task, std::ios::binary) << text;
  CheckOptions test1;
  test1.splits = {"test1"};
  EXPECT_NO_THROW(requireValid(d, test1, "eval"));
  CheckOptions test2;
  test2.splits = {"test2"};
  test2.max_tasks_per_split = 1;
  try {
    requireValid(d, test2, "eval");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dataset check found"), std::string::npos) << msg;
    EXPECT_NE(msg.find("targets: o1 and o2 are the same object"), std::string::npos) << msg;
  }
}

// The probe's corrupt labels that `eval` once scored without complaint: a grasp at x = 5000, an
// angle of -400 degrees, a depth image that is all zero, an object id no object has. Each is
// reported against its file.
TEST(Check, TheProbesCorruptLabelValuesAreEachReportedNamingTheFile) {
  const fs::path d = dataset_test::tempFolder("probe_values");
  fs::copy(dataset_test::smallDataset(), d, fs::copy_options::recursive);
  const fs::path task = d / "test1" / "task_000";
  {
    const fs::path label = task / "q00_label.yaml";
    std::string text = readTextFile(label);
    // The first object's first grasp far right of the image, the second object's at -400 degrees.
    const auto x = text.find("x: ", text.find("grasps:"));
    text.replace(x, text.find(',', x) - x, "x: 5000.00");
    const auto second = text.find("  - id: ", text.find("  - id: ") + 1);
    ASSERT_NE(second, std::string::npos) << label;
    const auto angle = text.find("angle: ", text.find("grasps:", second));
    text.replace(angle, text.find(',', angle) - angle, "angle: -400.00");
    std::ofstream(label, std::ios::binary) << text;
  }
  replaceInFile(task / "q01_label.yaml", "  - id: ", "  - id: no_such_");
  cv::imwrite((task / "s00_depth.png").string(), cv::Mat(448, 448, CV_16UC1, cv::Scalar(0)));
  const CheckReport r = check(d);
  EXPECT_TRUE(reported(r, "test1/task_000/q00_label.yaml", "grasp at (5000.00, ")) << dump(r);
  EXPECT_TRUE(reported(r, "test1/task_000/q00_label.yaml", "is outside the 448x448 image")) << dump(r);
  EXPECT_TRUE(reported(r, "test1/task_000/q00_label.yaml", "angle -400.00 is out of range; expected [0, 180) degrees")) << dump(r);
  EXPECT_TRUE(reported(r, "test1/task_000/q01_label.yaml", "(no_such_")) << dump(r);
  EXPECT_TRUE(reported(r, "test1/task_000/q01_label.yaml", "object is not in objects.yaml")) << dump(r);
  EXPECT_TRUE(reported(r, "test1/task_000/s00_depth.png", "more than half of the pixels have no depth reading")) << dump(r);
}

// A missing instance map is one problem; the example's grasps are still judged against the
// camera's image size, not called "outside the 0x0 image".
TEST(Check, AMissingInstanceMapDoesNotMakeEveryGraspOutsideTheImage) {
  const fs::path d = dataset_test::tempFolder("no_instances");
  fs::copy(dataset_test::smallDataset(), d, fs::copy_options::recursive);
  const fs::path task = d / "test1" / "task_000";
  ASSERT_TRUE(fs::remove(task / "q00_instances.png"));
  const CheckReport r = check(d);
  EXPECT_TRUE(reported(r, "q00_instances.png", "missing")) << dump(r);
  EXPECT_FALSE(reported(r, "q00_label.yaml", "outside the")) << dump(r);
  EXPECT_FALSE(reported(r, "q00_label.yaml", "0x0")) << dump(r);
}
