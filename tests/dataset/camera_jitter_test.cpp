// Training data drawn through a varied camera
// (splits.<name>.camera_height_jitter_m and camera_tilt_jitter_deg): each
// example records its own camera pose in its label, loading gives that camera,
// the labels still pass `dataset check`, and splits without jitter write no
// pose.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/dataset/generator.h"
#include "test_dataset_fixture.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using namespace fewgrasp::dataset;

namespace {

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Angle in degrees between two cameras' optical axes.
double tiltBetween(const CameraModel& a, const CameraModel& b) {
  const double c = a.robotFromCamera().linear().col(2).dot(b.robotFromCamera().linear().col(2));
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

const fs::path& jitteredDataset() {
  static const fs::path folder = [] {
    world::WorldConfig c = dataset_test::smallConfig();
    c.splits.resize(1);  // train: 2 tasks x (3 training + 1 held out)
    c.splits[0].camera_height_jitter_m = 0.05;
    c.splits[0].camera_tilt_jitter_deg = 6.0;
    const fs::path out = dataset_test::tempFolder("camera_jitter") / "ds";
    generate(c, out, false);
    return out;
  }();
  return folder;
}

}  // namespace

TEST(CameraJitter, EachExampleHasItsOwnPoseWithinTheBoundsAndLoadGivesIt) {
  const Dataset d = Dataset::open(jitteredDataset());
  const CameraModel& nominal = d.camera();
  int examples = 0;
  double largest_dz = 0, largest_tilt = 0;
  for (const Task& t : d.tasks("train"))
    for (const auto* role : {&t.training, &t.query})
      for (const Example& e : *role) {
        EXPECT_NE(text(e.label).find("robot_from_camera:"), std::string::npos) << e.label;
        const ExampleData x = e.load(nominal);
        ASSERT_TRUE(x.robot_from_camera.has_value()) << e.id;
        const CameraModel& cam = x.image.camera;
        EXPECT_TRUE(cam.robotFromCamera().isApprox(*x.robot_from_camera, 1e-12));
        EXPECT_EQ(cam.intrinsics().fx, nominal.intrinsics().fx);
        const double dz = cam.robotFromCamera().translation().z() - nominal.robotFromCamera().translation().z();
        const double tilt = tiltBetween(cam, nominal);
        EXPECT_LE(std::fabs(dz), 0.05 + 1e-6) << e.id;
        EXPECT_LE(tilt, 6.0 + 1e-3) << e.id;
        largest_dz = std::max(largest_dz, std::fabs(dz));
        largest_tilt = std::max(largest_tilt, tilt);
        ++examples;
      }
  EXPECT_EQ(examples, 8);
  // The poses really vary (8 draws all within 1 mm and 0.5 degrees of nominal: not varied).
  EXPECT_GT(largest_dz, 0.001);
  EXPECT_GT(largest_tilt, 0.5);
}

TEST(CameraJitter, TheJitteredLabelsPassCheck) {
  const CheckReport r = check(jitteredDataset());
  EXPECT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front().format());
}

TEST(CameraJitter, ASplitWithoutJitterWritesNoPoseAndLoadsTheDatasetCamera) {
  const Dataset d = Dataset::open(dataset_test::smallDataset());
  const Example& e = d.tasks("test1")[0].query[0];
  EXPECT_EQ(text(e.label).find("robot_from_camera"), std::string::npos);
  const ExampleData x = e.load(d.camera());
  EXPECT_FALSE(x.robot_from_camera.has_value());
  EXPECT_TRUE(x.image.camera.robotFromCamera().isApprox(d.camera().robotFromCamera()));
}

TEST(CameraJitter, ALabelPoseThatIsNotARotationIsRefusedNamingFileAndKey) {
  const fs::path copy = dataset_test::tempFolder("bad_pose");
  fs::copy(jitteredDataset(), copy, fs::copy_options::recursive);
  const fs::path label = copy / "train" / "task_000" / "e000_label.yaml";
  std::string s = text(label);
  const auto at = s.find("robot_from_camera:\n  - [");
  ASSERT_NE(at, std::string::npos);
  // The first row's first entry becomes 2.5: the 3x3 part is no longer a
  // rotation.
  const auto open = s.find('[', at), comma = s.find(',', at);
  s.replace(open + 1, comma - open - 1, "2.5");
  std::ofstream(label) << s;
  const Dataset d = Dataset::open(copy);
  try {
    d.tasks("train")[0].training[0].load(d.camera());
    FAIL() << "a label pose that is not a rotation was accepted";
  } catch (const InputError& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("e000_label.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("robot_from_camera"), std::string::npos) << m;
    EXPECT_NE(m.find("not a rotation"), std::string::npos) << m;
  }
  EXPECT_FALSE(check(copy).ok());
}
