// Reading the URDF: a good one gives the expected tree, bad ones give clear errors.
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/robot/robot_model.h"

using namespace fewgrasp;
using namespace fewgrasp::robot;
using ::testing::HasSubstr;

namespace {

const std::string kUrdf = std::string(FEWGRASP_SOURCE_DIR) + "/robots/ur5/ur5.urdf";
/// The shipped UR5 is rooted at the official `base` frame (robots/ur5/ur5.urdf).
const ChainNames kUr5Chain{"base", "tool0", "tcp"};

std::string errorOf(const std::string& xml, const ChainNames& chain = {}) {
  try {
    RobotModel::fromUrdfString(xml, "test.urdf", chain);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// A two-link robot with one revolute joint; too short for the 6-joint chain.
const char* kShort = R"(<robot name="r">
  <link name="base_link"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="tool0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="tool0"/>
  <joint name="t" type="fixed"><parent link="tool0"/><child link="tcp"/></joint>
  <link name="tcp"/>
</robot>)";

}  // namespace

TEST(RobotModel, LoadsTheUr5WithLimitsFromReference) {
  const RobotModel m = RobotModel::fromUrdfFile(kUrdf, kUr5Chain);
  ASSERT_EQ(m.jointNames().size(), 6u);
  EXPECT_EQ(m.jointNames()[0], "shoulder_pan_joint");
  EXPECT_EQ(m.jointNames()[5], "wrist_3_joint");
  for (int j = 0; j < 6; ++j) {
    const double limit = j == 2 ? M_PI : 2 * M_PI;  // elbow +-pi as ROS-Industrial plans it
    EXPECT_NEAR(m.upperLimits()[j], limit, 1e-12);
    EXPECT_NEAR(m.lowerLimits()[j], -limit, 1e-12);
    EXPECT_NEAR(m.velocityLimits()[j], M_PI, 1e-12);
    EXPECT_NEAR(m.effortLimits()[j], j < 3 ? 150.0 : 28.0, 1e-12);
  }
  EXPECT_NEAR(m.maxOpening(), 0.085, 1e-12);
  EXPECT_GE(m.linkIndex("camera_optical_frame"), 0);
}

TEST(RobotModel, FingerInnerFacesAreHalfTheOpeningFromTheTcp) {
  const RobotModel m = RobotModel::fromUrdfFile(kUrdf, kUr5Chain);
  RobotData data(m);
  const JointVector q = (JointVector() << 0.2, -1.4, 1.3, -1.5, -1.57, 0.3).finished();
  for (double opening : {0.0, 0.04, 0.085}) {
    forwardKinematics(m, data, q, opening);
    const Eigen::Isometry3d tcp = data.link_poses[m.tcpIndex()];
    for (const char* name : {"left_finger", "right_finger"}) {
      const int l = m.linkIndex(name);
      const LinkShape& s = m.links()[l].shapes.at(0);
      // The finger box's inner face is at its centre minus half its thickness, towards the TCP.
      const Eigen::Vector3d centre = (data.link_poses[l] * s.origin).translation();
      const Eigen::Vector3d local = tcp.inverse() * centre;
      EXPECT_NEAR(std::abs(local.x()) - 0.5 * s.dims.x(), 0.5 * opening, 1e-12) << name << " at " << opening;
    }
  }
}

TEST(RobotModel, MissingFileNamesTheFile) {
  try {
    RobotModel::fromUrdfFile("/nonexistent/robot.urdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("not found"));
  }
}

TEST(RobotModel, MalformedXmlIsAnErrorNotANullModel) {
  const std::string e = errorOf("<robot name='x'><link name='a'></robot");
  EXPECT_THAT(e, HasSubstr("test.urdf"));
  EXPECT_THAT(e, HasSubstr("invalid URDF"));
}

TEST(RobotModel, ChainWithTooFewJointsIsRefused) {
  EXPECT_THAT(errorOf(kShort), HasSubstr("has 1 revolute joints; expected 6"));
}

TEST(RobotModel, UnknownTipNamesTheExistingLinks) {
  ChainNames c;
  c.tip_link = "flange";
  const std::string e = errorOf(kShort, c);
  EXPECT_THAT(e, HasSubstr("chain tip link 'flange' not found"));
  EXPECT_THAT(e, HasSubstr("base_link, tool0, tcp"));
}

TEST(RobotModel, MeshGeometryIsRefused) {
  std::string xml = kShort;
  xml.replace(xml.find("<link name=\"tool0\"/>"), 20,
              "<link name=\"tool0\"><collision><geometry><mesh filename=\"a.stl\"/></geometry></collision></link>");
  EXPECT_THAT(errorOf(xml), HasSubstr("mesh collision geometry is not supported"));
}

TEST(RobotModel, ContinuousJointIsRefused) {
  std::string xml = kShort;
  xml.replace(xml.find("type=\"revolute\""), 15, "type=\"continuous\"");
  EXPECT_THAT(errorOf(xml), HasSubstr("joint 'j1': unsupported type"));
}

// Found by tests/fuzz/fuzz_urdf: two joints that make wrist_2 and wrist_3 each other's parent
// leaked urdfdom's model (a shared_ptr cycle) and only failed later as "tip not found".
TEST(RobotModel, JointCycleIsRefusedNamingTheLinks) {
  std::ifstream in(kUrdf);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "<parent link=\"wrist_1_link\"/>\n    <child link=\"wrist_2_link\"/>";
  const auto at = xml.find(from);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, from.size(), "<parent link=\"wrist_3_link\"/>\n    <child link=\"wrist_2_link\"/>");
  const std::string e = errorOf(xml, kUr5Chain);
  EXPECT_THAT(e, HasSubstr("joints form a cycle"));
  EXPECT_THAT(e, HasSubstr("wrist_2_link"));
  EXPECT_THAT(e, HasSubstr("wrist_3_link"));
}

// Found by fuzz_urdf (tests/fuzz/corpus/urdf/joint_child_is_its_parent.urdf): a joint whose
// child is its own parent link, so urdfdom sees two roots and fails after it has tied the link
// to itself by shared_ptr, leaking it (LeakSanitizer fails this test in build-sanitize/ if the
// cycle reaches urdfdom). Refused before urdfdom parses, naming the link.
TEST(RobotModel, AJointWhoseChildIsItsParentIsRefusedNamingTheLink) {
  std::ifstream in(kUrdf);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "<parent link=\"wrist_1_link\"/>\n    <child link=\"wrist_2_link\"/>";
  const auto at = xml.find(from);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, from.size(), "<parent link=\"wrist_1_link\"/>\n    <child link=\"wrist_1_link\"/>");
  const std::string e = errorOf(xml, kUr5Chain);
  EXPECT_THAT(e, HasSubstr("joints form a cycle wrist_1_link -> wrist_1_link"));
  EXPECT_THAT(e, HasSubstr("test.urdf"));
}
