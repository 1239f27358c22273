// The UR5's collision shapes hold the real arm: every point of the official collision meshes
// (ur_description, shipped in robots/ur5/meshes/) lies inside the cylinders of the link it
// belongs to; and the frames are the official ones (base_link, base, tool0).
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>

#include <gtest/gtest.h>

#include "fewgrasp/robot/robot_config.h"

using namespace fewgrasp;
using namespace fewgrasp::robot;

namespace {

const std::string kMeshes = std::string(FEWGRASP_SOURCE_DIR) + "/robots/ur5/meshes/collision/";

using Triangle = std::array<Eigen::Vector3d, 3>;

std::vector<Triangle> readBinaryStl(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 84) throw std::runtime_error(file + ": too short for a binary STL");
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (bytes.size() != 84 + 50 * std::size_t(n)) throw std::runtime_error(file + ": size does not match its triangle count");
  std::vector<Triangle> out(n);
  for (std::uint32_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      float v[3];
      std::memcpy(v, bytes.data() + 84 + 50 * std::size_t(t) + 12 + 12 * k, 12);
      out[t][std::size_t(k)] = Eigen::Vector3d(v[0], v[1], v[2]);
    }
  return out;
}

/// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d origin(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

/// One official mesh and where ur_description places it: the <collision><origin> of each
/// link in urdf/inc/ur_macro.xacro, with the UR5 offsets of config/ur5/physical_parameters.yaml
/// (shoulder_offset 0.13585, elbow_offset 0.0165) and visual_parameters.yaml (wrist visual
/// offsets -0.093, -0.095, -0.0818).
struct OfficialMesh {
  const char* file;
  const char* link;
  Eigen::Isometry3d origin;
};

std::vector<OfficialMesh> officialMeshes() {
  return {{"base.stl", "base_link_inertia", origin(0, 0, 0, 0, 0, M_PI)},
          {"shoulder.stl", "shoulder_link", origin(0, 0, 0, 0, 0, M_PI)},
          {"upperarm.stl", "upper_arm_link", origin(0, 0, 0.13585, M_PI / 2, 0, -M_PI / 2)},
          {"forearm.stl", "forearm_link", origin(0, 0, 0.0165, M_PI / 2, 0, -M_PI / 2)},
          {"wrist1.stl", "wrist_1_link", origin(0, 0, -0.093, M_PI / 2, 0, 0)},
          {"wrist2.stl", "wrist_2_link", origin(0, 0, -0.095, 0, 0, 0)},
          {"wrist3.stl", "wrist_3_link", origin(0, 0, -0.0818, M_PI / 2, 0, 0)}};
}

/// How far p lies inside the shape (negative: outside), in the link frame.
double clearance(const LinkShape& s, const Eigen::Vector3d& p_link) {
  const Eigen::Vector3d p = s.origin.inverse() * p_link;
  switch (s.type) {
    case ShapeType::Cylinder: return std::min(s.dims.x() - p.head<2>().norm(), 0.5 * s.dims.y() - std::abs(p.z()));
    case ShapeType::Box: return (0.5 * s.dims - p.cwiseAbs()).minCoeff();
    case ShapeType::Sphere: return s.dims.x() - p.norm();
  }
  return -1;
}

double clearance(const std::vector<LinkShape>& shapes, const Eigen::Vector3d& p) {
  double best = -1e9;
  for (const auto& s : shapes) best = std::max(best, clearance(s, p));
  return best;
}

/// A triangle is inside a convex shape if one of its corners is at least its longest edge
/// deep in it (the triangle lies in the ball of that radius about the corner). Triangles are
/// halved along their longest edge until that holds or the edge is below `finest`.
bool triangleInside(const std::vector<LinkShape>& shapes, const Triangle& t, double finest, int depth = 0) {
  const double e[3] = {(t[0] - t[1]).norm(), (t[1] - t[2]).norm(), (t[2] - t[0]).norm()};
  const int longest = int(std::max_element(e, e + 3) - e);
  for (const auto& s : shapes)
    for (const auto& v : t)
      if (clearance(s, v) >= e[longest]) return true;
  if (e[longest] < finest || depth > 40) return false;
  const std::size_t a = std::size_t(longest), b = (a + 1) % 3, c = (a + 2) % 3;
  const Eigen::Vector3d m = 0.5 * (t[a] + t[b]);
  return triangleInside(shapes, {t[a], m, t[c]}, finest, depth + 1) &&
         triangleInside(shapes, {m, t[b], t[c]}, finest, depth + 1);
}

const RobotConfig& cell() {
  static const RobotConfig c = RobotConfig::load(RobotConfig::defaultUr5File());
  return c;
}

Eigen::Isometry3d linkPose(const std::string& link, const JointVector& q) {
  RobotData data(*cell().model);
  forwardKinematics(*cell().model, data, q, 0.0);
  return data.link_poses[std::size_t(cell().model->requireLink(link))];
}

}  // namespace

TEST(Ur5Geometry, EveryPointOfTheOfficialCollisionMeshesIsInsideItsLinksShapes) {
  const RobotModel& model = *cell().model;
  for (const OfficialMesh& mesh : officialMeshes()) {
    const std::vector<Triangle> triangles = readBinaryStl(kMeshes + mesh.file);
    ASSERT_GT(triangles.size(), 100u) << mesh.file;
    const std::vector<LinkShape>& shapes = model.links()[std::size_t(model.requireLink(mesh.link))].shapes;
    ASSERT_FALSE(shapes.empty()) << mesh.link;
    int outside = 0;
    double least = 1e9;  // smallest clearance of a mesh vertex: the shapes' margin
    for (Triangle t : triangles) {
      for (auto& v : t) {
        v = mesh.origin * v;
        least = std::min(least, clearance(shapes, v));
      }
      if (!triangleInside(shapes, t, 1e-4)) ++outside;
    }
    EXPECT_EQ(outside, 0) << mesh.file << ": " << outside << " of " << triangles.size()
                          << " triangles stick out of " << mesh.link << "'s shapes";
    EXPECT_GT(least, 0.0) << mesh.file << ": a vertex lies " << -least * 1000 << " mm outside";
    std::cout << mesh.link << ": " << triangles.size() << " triangles inside, least vertex clearance "
              << least * 1000 << " mm\n";
  }
}

TEST(Ur5Geometry, ReadsTheShippedMeshesAsBinaryStl) {
  EXPECT_THROW(readBinaryStl(kMeshes + "../../ur5.yaml"), std::runtime_error);
  EXPECT_EQ(readBinaryStl(kMeshes + "wrist3.stl").size(), 446u);
}

// ur_description: base_link -> base is rz(pi), base_link -> base_link_inertia is rz(pi), and
// the arm hangs from base_link_inertia. The planning frame here is `base`.
TEST(Ur5Frames, BaseIsTheOfficialBaseLinkTurnedByPiAboutZ) {
  const JointVector q = JointVector::Zero();
  const Eigen::Isometry3d base_link = linkPose("base_link", q);
  EXPECT_TRUE(base_link.isApprox(origin(0, 0, 0, 0, 0, M_PI), 1e-12));
  EXPECT_TRUE(linkPose("base_link_inertia", q).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  EXPECT_EQ(cell().model->baseIndex(), cell().model->requireLink("base"));
}

// The official chain from base_link_inertia (ur_description/config/ur5/default_kinematics.yaml)
// and its flange -> tool0 joints give the same tool0 pose as the project's URDF.
TEST(Ur5Frames, Tool0MatchesTheOfficialKinematics) {
  const std::array<Eigen::Isometry3d, 6> official = {
      origin(0, 0, 0.089159, 0, 0, 0),
      origin(0, 0, 0, 1.570796327, 0, 0),
      origin(-0.425, 0, 0, 0, 0, 0),
      origin(-0.39225, 0, 0.10915, 0, 0, 0),
      origin(0, -0.09465, -1.941303950897609e-11, 1.570796327, 0, 0),
      origin(0, 0.0823, -1.688001216681175e-11, 1.570796326589793, M_PI, M_PI)};
  const Eigen::Isometry3d flange_to_tool0 =
      origin(0, 0, 0, 0, -M_PI / 2, -M_PI / 2) * origin(0, 0, 0, M_PI / 2, 0, M_PI / 2);
  for (const JointVector& q : {JointVector::Zero().eval(), (JointVector() << 0.3, -1.2, 1.1, -0.4, 0.9, 2.0).finished(),
                               cell().home}) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int j = 0; j < 6; ++j) t = t * official[std::size_t(j)] * Eigen::AngleAxisd(q[j], Eigen::Vector3d::UnitZ());
    t = t * flange_to_tool0;
    const Eigen::Isometry3d ours = linkPose("tool0", q);
    EXPECT_LT((ours.translation() - t.translation()).norm(), 1e-8) << q.transpose();
    EXPECT_LT((ours.linear() - t.linear()).norm(), 1e-8) << q.transpose();
  }
}

// The camera of the robot YAML is camera_optical_frame of the URDF, both in `base`; seen from
// the official base_link it is mirrored in x and y.
TEST(Ur5Frames, CameraPoseIsTheSameInTheUrdfAndTheRobotYaml) {
  const Eigen::Isometry3d cam = linkPose("camera_optical_frame", JointVector::Zero());
  const CameraModel& c = cell().camera;
  const Eigen::Isometry3d yaml = c.robotFromCamera();
  EXPECT_TRUE(cam.isApprox(yaml, 1e-9)) << cam.matrix() << "\n" << yaml.matrix();
  const Eigen::Vector3d in_base_link = linkPose("base_link", JointVector::Zero()).inverse() * cam.translation();
  EXPECT_TRUE(in_base_link.isApprox(Eigen::Vector3d(-cam.translation().x(), -cam.translation().y(), cam.translation().z()), 1e-12));
}
