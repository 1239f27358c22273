// The robot YAML: the shipped one loads and agrees with the fixed conventions; bad ones give
// file:line errors naming key, value and expectation.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/robot/robot_config.h"

using namespace fewgrasp;
using namespace fewgrasp::robot;
using ::testing::HasSubstr;

namespace {

const std::filesystem::path kYaml = std::filesystem::path(FEWGRASP_SOURCE_DIR) / "robots/ur5/ur5.yaml";

/// The shipped YAML with one text replacement, written next to the URDF's folder so that
/// the relative URDF path still resolves.
std::filesystem::path variant(const std::string& from, const std::string& to, const std::string& tag) {
  std::ifstream in(kYaml);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const auto dir = std::filesystem::path(FEWGRASP_BINARY_DIR) / "tests" / "robot_yaml";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kYaml.parent_path() / "ur5.urdf", dir / "ur5.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  const auto file = dir / (tag + ".yaml");
  std::ofstream(file) << text;
  return file;
}

std::string errorOf(const std::filesystem::path& file) {
  try {
    RobotConfig::load(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(RobotConfig, ShippedYamlMatchesTheFixedConventions) {
  const RobotConfig c = RobotConfig::load(kYaml);
  EXPECT_EQ(c.camera.intrinsics().width, 448);
  EXPECT_EQ(c.camera.intrinsics().fx, 680);
  EXPECT_EQ(c.camera.intrinsics().cx, 224);
  // Principal point at 0.6 m depth is the table point below the camera.
  EXPECT_LT((c.camera.pixelToRobot(224, 224, 0.6) - Eigen::Vector3d(0.45, 0, 0)).norm(), 1e-12);
  // Image right is robot -y, image down is robot -x.
  EXPECT_LT((c.camera.pixelToRobot(324, 224, 0.6) - c.camera.pixelToRobot(224, 224, 0.6)).normalized()
                .isApprox(Eigen::Vector3d(0, -1, 0)) ? 0 : 1, 1);
  EXPECT_TRUE((c.camera.pixelToRobot(224, 324, 0.6) - c.camera.pixelToRobot(224, 224, 0.6)).normalized()
                  .isApprox(Eigen::Vector3d(-1, 0, 0)));
  // The image covers the workspace at the table.
  EXPECT_NEAR(c.camera.pixelToRobot(224, 448, 0.6).x(), 0.45 - 224.0 / 680 * 0.6, 1e-12);
  EXPECT_NEAR(c.workspace_x[0], 0.25, 1e-12);
  EXPECT_NEAR(c.workspace_y[1], 0.20, 1e-12);
  EXPECT_LT((c.bin.centre - Eigen::Vector3d(0.45, -0.40, 0)).norm(), 1e-12);
  EXPECT_TRUE(c.model->withinLimits(c.home));
}

TEST(RobotConfig, CameraExtrinsicsEqualTheUrdfCameraFrame) {
  const RobotConfig c = RobotConfig::load(kYaml);
  RobotData data(*c.model);
  forwardKinematics(*c.model, data, JointVector::Zero(), 0);
  const Eigen::Isometry3d urdf_camera = data.link_poses[c.model->requireLink("camera_optical_frame")];
  EXPECT_LT((urdf_camera.matrix() - c.camera.robotFromCamera().matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RobotConfig, UnknownKeyGivesFileLineAndExpectedKeys) {
  const auto f = variant("workspace:\n", "workspaces:\n  x: 1\nworkspace:\n", "unknown_key");
  const std::string e = errorOf(f);
  EXPECT_THAT(e, HasSubstr(f.string() + ":"));
  EXPECT_THAT(e, HasSubstr("unknown key 'workspaces'"));
  EXPECT_THAT(e, HasSubstr("expected one of"));
}

TEST(RobotConfig, WrongListLengthNamesKeyAndCount) {
  const auto f = variant("position: [0.45, 0.0, 0.60]", "position: [0.45, 0.0]", "short_list");
  const std::string e = errorOf(f);
  EXPECT_THAT(e, HasSubstr("camera.position"));
  EXPECT_THAT(e, HasSubstr("has 2 numbers; expected 3"));
  EXPECT_THAT(e, ::testing::MatchesRegex(".*short_list.yaml:[0-9]+:[0-9]+: .*"));
}

TEST(RobotConfig, NonNumberNamesValueAndExpectation) {
  const auto f = variant("fx: 680", "fx: wide", "not_a_number");
  const std::string e = errorOf(f);
  EXPECT_THAT(e, HasSubstr("camera.fx"));
  EXPECT_THAT(e, HasSubstr("'wide'"));
  EXPECT_THAT(e, HasSubstr("expected"));
}

TEST(RobotConfig, SkewCameraAxesAreRefused) {
  const auto f = variant("z_axis: [0, 0, -1]", "z_axis: [0, 0, 1]", "left_handed");
  EXPECT_THAT(errorOf(f), HasSubstr("right-handed orthonormal"));
}

TEST(RobotConfig, DisabledPairWithUnknownLinkNamesIt) {
  const auto f = variant("- [base_link_inertia, shoulder_link]", "- [base_link_inertia, shoulder]", "bad_pair");
  const std::string e = errorOf(f);
  EXPECT_THAT(e, HasSubstr("collision.disabled_pairs[0]"));
  EXPECT_THAT(e, HasSubstr("'shoulder' is no link"));
}

// Found by fuzz_robot_yaml: a collision block that is a scalar made yaml-cpp throw its own
// exception (BadSubscript) out of RobotConfig::load instead of an InputError.
TEST(RobotConfig, CollisionBlockThatIsNoMapIsAnInputError) {
  // "|": the indented block below becomes one text scalar.
  const auto f = variant("collision:\n", "collision: |\n", "scalar_collision");
  const std::string e = errorOf(f);
  EXPECT_THAT(e, HasSubstr("collision: expected a map with disabled_pairs and allowed_contacts"));
}

TEST(RobotConfig, HomeOutsideLimitsIsRefused) {
  const auto f = variant("home: [-1.5708,", "home: [7.0,", "home_limits");
  const std::string e = errorOf(f);
  EXPECT_THAT(e, HasSubstr("robot.home"));
  EXPECT_THAT(e, HasSubstr("outside the joint limits"));
}

TEST(RobotConfig, MissingUrdfNamesTheUrdfFile) {
  const auto f = variant("urdf: ur5.urdf", "urdf: missing.urdf", "missing_urdf");
  EXPECT_THAT(errorOf(f), HasSubstr("missing.urdf: URDF file not found"));
}

// A camera of 1e8 pixels a side allocated until the process was killed: now a bound.
TEST(RobotConfig, HugeCameraImageIsRefusedWithItsBound) {
  const std::string e = errorOf(variant("width: 448", "width: 100000000", "huge_width"));
  EXPECT_THAT(e, HasSubstr("camera.width"));
  EXPECT_THAT(e, HasSubstr("100000000"));
  EXPECT_THAT(e, HasSubstr("[16, 4096]"));
}
