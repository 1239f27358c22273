// The dataset format: generation, loading, counts, labels, determinism.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/contact_sheet.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/dataset/generator.h"
#include "test_dataset_fixture.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using namespace fewgrasp::dataset;

namespace {

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> files(const fs::path& root) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), root));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(Dataset, OpensWithTheConfiguredSplitsAndCounts) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  EXPECT_EQ(d.splits(), (std::vector<std::string>{"train", "test1", "test2", "noise"}));
  EXPECT_EQ(d.info().format_version, kFormatVersion);
  EXPECT_EQ(d.camera().intrinsics().width, 448);
  const auto& train = d.tasks("train");
  ASSERT_EQ(train.size(), 2u);
  for (const auto& t : train) {
    EXPECT_EQ(t.training.size(), 3u);
    EXPECT_EQ(t.held_out.size(), 1u);
    ASSERT_EQ(t.support.size(), 2u);
    EXPECT_EQ(t.support[0].id, t.training[0].id) << "train support = first training examples";
    ASSERT_EQ(t.query.size(), 1u);
    EXPECT_EQ(t.query[0].id, t.held_out[0].id) << "train query = held-out examples";
    EXPECT_NE(t.targets[0], t.targets[1]);
    EXPECT_EQ(d.object(t.targets[0])->pool, "train");
  }
  const auto& test2 = d.tasks("test2");
  ASSERT_EQ(test2.size(), 1u);
  EXPECT_EQ(test2[0].support.size(), 2u);
  EXPECT_EQ(test2[0].query.size(), 2u);
  EXPECT_TRUE(test2[0].training.empty());
  EXPECT_EQ(test2[0].clutter, Clutter::Dense);
  EXPECT_TRUE(d.tasks("noise")[0].noise);
  EXPECT_EQ(d.object(test2[0].targets[1])->pool, "test");
}

TEST(Dataset, UnknownSplitOrTaskIsAUsageErrorNamingWhatExists) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  try {
    d.tasks("validation");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("train, test1, test2, noise"), std::string::npos) << e.what();
  }
  EXPECT_THROW(d.task("train", "task_999"), UsageError);
}

TEST(Dataset, MissingFolderOrIndexIsAnInputErrorNamingTheFile) {
  EXPECT_THROW(Dataset::open("/nonexistent/fewgrasp"), InputError);
  const fs::path empty = dataset_test::tempFolder("empty_dataset");
  fs::create_directories(empty);
  try {
    Dataset::open(empty);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dataset.yaml"), std::string::npos) << e.what();
  }
}

TEST(Example, LoadGivesImageDepthAndEveryObjectWithMasksAndGrasps) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const Task& t = d.tasks("test1")[0];
  const ExampleData e = t.query[0].load(d.camera());
  EXPECT_NO_THROW(e.image.validate());
  EXPECT_EQ(e.clutter, Clutter::Cluttered);
  double lo, hi;
  cv::minMaxLoc(e.image.depth, &lo, &hi);
  EXPECT_GT(lo, 0.35);
  EXPECT_NEAR(hi, 0.60, 0.01) << "the table at the image corners is 0.60 m away or a little more";
  ASSERT_GE(e.objects.size(), 3u);
  std::set<int> instances;
  for (const auto& o : e.objects) {
    EXPECT_TRUE(instances.insert(o.instance).second);
    EXPECT_GT(cv::countNonZero(o.mask), 0) << o.object_id;
    EXPECT_FALSE(o.grasps.empty()) << "indiscriminate labels for every object, distractors included";
    EXPECT_FALSE(o.family.empty());
  }
  for (int b = 0; b < 2; ++b) {
    const ObjectLabel* target = e.target(b);
    ASSERT_NE(target, nullptr);
    EXPECT_EQ(target->object_id, t.targets[std::size_t(b)]);
    const auto demo = e.demonstration(b);
    ASSERT_TRUE(demo.has_value());
    EXPECT_GT(demo->mask.at<std::uint8_t>(int(std::lround(demo->grasp.y)), int(std::lround(demo->grasp.x))), 0);
    EXPECT_GE(demo->grasp.angle_deg, 0.0);
    EXPECT_LT(demo->grasp.angle_deg, 180.0);
  }
  EXPECT_EQ(e.distractorIds().size(), e.objects.size() - 2);
}

TEST(Task, SupportSetHoldsBothBranchesPerShot) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const Task& t = d.tasks("test2")[0];
  const SupportSet s = t.supportSet(2, d.camera());
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.branches(), 2);
  EXPECT_EQ(s.examples.size(), 2u);
  EXPECT_THROW(t.supportSet(3, d.camera()), UsageError);
  EXPECT_THROW(t.supportSet(0, d.camera()), UsageError);
  // Test Set 2: every query distractor is in d_sup.
  const std::set<std::string> dsup(t.support_distractors.begin(), t.support_distractors.end());
  for (const auto& q : t.query)
    for (const auto& id : q.load(d.camera()).distractorIds()) EXPECT_EQ(dsup.count(id), 1u) << id;
}

TEST(Generate, SameSeedGivesByteIdenticalFolders) {
  const fs::path again = dataset_test::tempFolder("again");
  generate(dataset_test::smallConfig(), again, false);
  const auto a = files(dataset_test::smallDataset()), b = files(again);
  ASSERT_EQ(a, b);
  for (const auto& f : a) EXPECT_EQ(bytes(dataset_test::smallDataset() / f), bytes(again / f)) << f;
}

TEST(Generate, AnotherSeedGivesOtherImages) {
  auto c = dataset_test::smallConfig();
  c.seed += 100;
  c.splits.resize(1);
  c.splits[0].tasks = 1;
  const fs::path other = dataset_test::tempFolder("other_seed");
  generate(c, other, false);
  const fs::path f = "train/task_000/e000_rgb.png";
  EXPECT_NE(bytes(dataset_test::smallDataset() / f), bytes(other / f));
}

TEST(Generate, RefusesANonEmptyOutputFolder) {
  EXPECT_THROW(generate(dataset_test::smallConfig(), dataset_test::smallDataset(), false), InputError);
}

// A generation is written beside its place and renamed when complete: until then (and for
// ever, if it is killed) there is no folder at the place for check to call clean or for a
// regeneration to refuse.
TEST(Generate, WritesBesideItsPlaceAndLeavesNoStagingFolder) {
  auto c = dataset_test::smallConfig();
  c.splits.resize(1);
  c.splits[0].tasks = 1;
  const fs::path parent = dataset_test::tempFolder("staged_generation");
  generate(c, parent / "ds", false);
  EXPECT_TRUE(fs::exists(parent / "ds" / "dataset.yaml"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(parent)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"ds"});
}

TEST(Generate, PngsAreRgb8AndDepth16InMillimetres) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const Example& e = d.tasks("train")[0].training[0];
  const cv::Mat depth = cv::imread(e.depth.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  const ExampleData data = e.load(d.camera());
  EXPECT_NEAR(depth.at<std::uint16_t>(0, 0) / 1000.0, data.image.depth.at<float>(0, 0), 1e-6);
  EXPECT_NEAR(depth.at<std::uint16_t>(0, 0), 600, 10) << "table corner at about 600 mm";
  EXPECT_EQ(cv::imread(e.rgb.string(), cv::IMREAD_UNCHANGED).type(), CV_8UC3);
}

TEST(ContactSheet, DrawsTheDemonstrationInTheBranchColour) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const ExampleData e = d.tasks("test1")[0].support[0].load(d.camera());
  const cv::Mat drawn = drawExample(e);
  const auto& g = e.target(0)->target_grasps[0].grasp;
  // The circle of radius 6 around o1's point is drawn in red (R-G-B order).
  const cv::Vec3b px = drawn.at<cv::Vec3b>(int(std::lround(g.y)), int(std::lround(g.x + 6)));
  EXPECT_GT(px[0], 200);
  EXPECT_LT(px[2], 120);
  ContactSheetOptions o;
  o.columns = 2;
  o.tile_px = 100;
  const cv::Mat sheet = contactSheet({e, e, e}, o);
  EXPECT_EQ(sheet.cols, 200);
  EXPECT_EQ(sheet.rows, 2 * (100 + 18));
}

TEST(Example, GoodGraspsLabelTheObjectsWhereThePictureShowsThem) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  int objects = 0, labelled = 0;
  for (const Task& t : d.tasks("test1"))
    for (const Example& ex : t.query) {
      const ExampleData e = ex.load(d.camera());
      for (const ObjectLabel& o : e.objects) {
        ++objects;
        labelled += !o.good_grasps.empty();
        for (const GraspLabel& g : o.good_grasps) {
          EXPECT_EQ(g.point, -1) << "a good grasp is not a designated point";
          EXPECT_FALSE(g.part.empty());
          EXPECT_GE(g.grasp.angle_deg, 0.0);
          EXPECT_LT(g.grasp.angle_deg, 180.0);
          EXPECT_GT(o.mask.at<std::uint8_t>(int(std::lround(g.grasp.y)), int(std::lround(g.grasp.x))), 0)
              << o.object_id << ": the centre shows the object";
        }
      }
    }
  ASSERT_GT(objects, 0);
  EXPECT_GT(labelled, objects / 2) << "most objects have grasps the outcome model holds";
}

TEST(WriteExample, GoodGraspsRoundTripInTheirOwnCsvAndAnglesStayBelow180) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  ExampleData e = d.tasks("test1")[0].query[0].load(d.camera());
  ASSERT_FALSE(e.objects.empty());
  GraspLabel g;
  g.grasp = {100.0, 120.0, 179.999, 40.0, 1.0};
  g.part = "body";
  g.point = -1;
  e.id = "x";
  for (auto& o : e.objects) o.good_grasps.clear();
  e.objects[0].good_grasps = {g};
  e.objects[0].grasps.front().grasp.angle_deg = 179.9951;
  const fs::path folder = dataset_test::tempFolder("good_round_trip");
  const Example files = writeExample(e, folder, "x");
  EXPECT_EQ(bytes(files.label).find("body, x: 100.00"), std::string::npos) << "good grasps are not in the label YAML";
  EXPECT_EQ(bytes(files.good_grasps),
            "object,part,x,y,angle,width\n" + e.objects[0].object_id + ",body,100.00,120.00,0.00,40.00\n");
  const ExampleData back = files.load(d.camera());
  ASSERT_EQ(back.objects[0].good_grasps.size(), 1u);
  EXPECT_EQ(back.objects[0].good_grasps[0].point, -1) << "a good grasp is not a designated point";
  EXPECT_EQ(back.objects[0].good_grasps[0].part, "body");
  EXPECT_NEAR(back.objects[0].good_grasps[0].grasp.x, 100.0, 1e-9);
  EXPECT_NEAR(back.objects[0].good_grasps[0].grasp.angle_deg, 0.0, 1e-9) << "179.999 written as 0.00, not 180.00";
  EXPECT_NEAR(back.objects[0].grasps.front().grasp.angle_deg, 0.0, 1e-9);
  for (std::size_t i = 1; i < back.objects.size(); ++i) EXPECT_TRUE(back.objects[i].good_grasps.empty());

  // Without good grasps no CSV is written, and the example loads without one.
  for (auto& o : e.objects) o.good_grasps.clear();
  const Example plain = writeExample(e, dataset_test::tempFolder("no_good_grasps"), "x");
  EXPECT_FALSE(fs::exists(plain.good_grasps));
  EXPECT_TRUE(plain.load(d.camera()).objects[0].good_grasps.empty());
}

TEST(Example, ABadGoodGraspRowIsAnInputErrorNamingFileLineAndValue) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const ExampleData e = d.tasks("test1")[0].query[0].load(d.camera());
  const fs::path folder = dataset_test::tempFolder("bad_good_grasps");
  const Example files = writeExample(e, folder, "q00");
  const auto expectError = [&](const std::string& csv, const std::string& what) {
    std::ofstream(files.good_grasps, std::ios::binary) << csv;
    try {
      files.load(d.camera());
      ADD_FAILURE() << "no error for " << csv;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(what), std::string::npos) << err.what();
    }
  };
  const std::string header = "object,part,x,y,angle,width\n";
  expectError(header + "ghost_001,body,1,2,3,4\n", "q00_good_grasps.csv:2: object 'ghost_001' is not in the example's label file");
  expectError(header + e.objects[0].object_id + ",body,1,2,3\n", "q00_good_grasps.csv:2: 5 fields; expected 6");
  expectError(header + e.objects[0].object_id + ",body,1,2,3,4\n" + e.objects[0].object_id + ",body,1,2,3e,4\n",
              "q00_good_grasps.csv:3: angle: value '3e' is not a number");
  expectError("x,y\n", "q00_good_grasps.csv:1: header is 'x,y'; expected 'object,part,x,y,angle,width'");
  expectError("", "q00_good_grasps.csv: file is empty");
}

TEST(Example, ALabelOfTheOldLayoutWithGoodGraspsInsideSaysWhereTheyGo) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const ExampleData e = d.tasks("test1")[0].query[0].load(d.camera());
  const Example files = writeExample(e, dataset_test::tempFolder("old_good_grasps"), "q00");
  std::string text = bytes(files.label);
  const auto grasps = text.find("    grasps:");
  ASSERT_NE(grasps, std::string::npos);
  text.insert(grasps, "    good_grasps:\n      - {part: body, x: 1.00, y: 2.00, angle: 3.00, width: 4.00}\n");
  std::ofstream(files.label, std::ios::binary) << text;
  try {
    files.load(d.camera());
    ADD_FAILURE() << "no error for good_grasps inside the label";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("q00_label.yaml"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("objects[0].good_grasps: good grasps are read from <stem>_good_grasps.csv"),
              std::string::npos)
        << err.what();
    EXPECT_EQ(std::string(err.what()).find("unknown key"), std::string::npos) << "one message for one mistake: " << err.what();
  }
}
