#include "fewgrasp/robot/robot_config.h"

#include <cmath>
#include <set>
#include <sstream>

#include "fewgrasp/core/error.h"
#include "fewgrasp/pipeline/yaml_config.h"

namespace fewgrasp::robot {

namespace {

using plugin::ParamSchema;
using plugin::Params;

ParamSchema robotSchema() {
  ParamSchema s;
  s.path("urdf", std::nullopt, "URDF file, relative to this YAML");
  s.text("base_link", std::string("base_link"), "root of the planning chain");
  s.text("tip_link", std::string("tool0"), "flange link where analytic IK is solved");
  s.text("tcp_link", std::string("tcp"), "tool centre point link, fixed to the tip");
  s.numbers("home", std::nullopt, "home configuration, 6 joint angles (rad)");
  s.numbers("acceleration_limits", std::nullopt, "6 joint acceleration limits (rad/s^2)").atLeast(1e-6);
  return s;
}

ParamSchema cameraSchema() {
  ParamSchema s;
  // Bounded like the world's images: the renderer allocates width x height per view.
  s.integer("width", std::nullopt, "image width (px)").range(16, 4096);
  s.integer("height", std::nullopt, "image height (px)").range(16, 4096);
  s.number("fx", std::nullopt, "focal length x (px)").atLeast(1e-9);
  s.number("fy", std::nullopt, "focal length y (px)").atLeast(1e-9);
  s.number("cx", std::nullopt, "principal point x (px)");
  s.number("cy", std::nullopt, "principal point y (px)");
  s.numbers("position", std::nullopt, "optical centre in the robot frame (m), 3 numbers");
  s.numbers("x_axis", std::nullopt, "camera x axis (image right) in the robot frame");
  s.numbers("y_axis", std::nullopt, "camera y axis (image down) in the robot frame");
  s.numbers("z_axis", std::nullopt, "camera z axis (optical axis) in the robot frame");
  return s;
}

ParamSchema workspaceSchema() {
  ParamSchema s;
  s.numbers("x_range", std::nullopt, "workspace x bounds [min, max] (m)");
  s.numbers("y_range", std::nullopt, "workspace y bounds [min, max] (m)");
  return s;
}

ParamSchema binSchema() {
  ParamSchema s;
  s.numbers("centre", std::nullopt, "centre of the bin's footprint on the table (m), 3 numbers");
  s.numbers("size", std::nullopt, "outer x, y size and wall height (m)").atLeast(1e-3);
  s.number("wall", 0.01, "wall and floor thickness (m)").range(1e-3, 0.1);
  return s;
}

ParamSchema obstacleSchema() {
  ParamSchema s;
  s.text("name", std::nullopt, "obstacle name (unique)");
  s.numbers("centre", std::nullopt, "box centre (m), 3 numbers");
  s.numbers("size", std::nullopt, "box side lengths (m), 3 numbers").atLeast(1e-4);
  s.number("yaw", 0.0, "rotation about z (rad)");
  return s;
}

/// Reports a wrong list length at the key's node; returns whether the length is right.
bool needLength(YamlConfig& cfg, const YAML::Node& section, const std::string& path, const std::string& key,
                const std::vector<double>& v, std::size_t n) {
  if (v.size() == n) return true;
  cfg.problem(section[key], path + "." + key,
              "has " + std::to_string(v.size()) + " numbers; expected " + std::to_string(n));
  return false;
}

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

std::vector<collision::BoxObstacle> BinSpec::boxes(const std::string& name) const {
  const double sx = size.x(), sy = size.y(), h = size.z(), w = wall;
  const Eigen::Vector3d c = centre;
  return {
      collision::makeBox(name + "_floor", c + Eigen::Vector3d(0, 0, w / 2), {sx, sy, w}),
      collision::makeBox(name + "_wall_xmin", c + Eigen::Vector3d(-sx / 2 + w / 2, 0, h / 2), {w, sy, h}),
      collision::makeBox(name + "_wall_xmax", c + Eigen::Vector3d(sx / 2 - w / 2, 0, h / 2), {w, sy, h}),
      collision::makeBox(name + "_wall_ymin", c + Eigen::Vector3d(0, -sy / 2 + w / 2, h / 2), {sx, w, h}),
      collision::makeBox(name + "_wall_ymax", c + Eigen::Vector3d(0, sy / 2 - w / 2, h / 2), {sx, w, h}),
  };
}

std::filesystem::path RobotConfig::defaultUr5File() {
  return std::filesystem::path(FEWGRASP_SOURCE_DIR) / "robots" / "ur5" / "ur5.yaml";
}

RobotConfig RobotConfig::load(const std::filesystem::path& file) {
  YamlConfig cfg = YamlConfig::load(file);
  const YAML::Node& root = cfg.root();
  if (!root.IsMap()) {
    cfg.problem(root, "", "expected a map with keys robot, camera, workspace, bin, obstacles, collision");
    cfg.throwIfProblems();
  }
  cfg.checkKeys(root, "", {"robot", "camera", "workspace", "bin", "obstacles", "collision"});
  for (const char* required : {"robot", "camera", "workspace", "bin"}) {
    if (!root[required]) cfg.problem(root, required, std::string("missing section '") + required + "'");
  }
  const Params rp = cfg.readParams(robotSchema(), root["robot"], "robot");
  const Params cp = cfg.readParams(cameraSchema(), root["camera"], "camera");
  const Params wp = cfg.readParams(workspaceSchema(), root["workspace"], "workspace");
  const Params bp = cfg.readParams(binSchema(), root["bin"], "bin");
  std::vector<Params> obstacle_params;
  std::vector<YAML::Node> obstacle_nodes;
  const YAML::Node obstacles = root["obstacles"];
  if (obstacles && !obstacles.IsSequence()) {
    cfg.problem(obstacles, "obstacles", "expected a list of boxes {name, centre, size, yaw}");
  } else if (obstacles) {
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      obstacle_params.push_back(cfg.readParams(obstacleSchema(), obstacles[i], "obstacles[" + std::to_string(i) + "]"));
      obstacle_nodes.push_back(obstacles[i]);
    }
  }
  cfg.throwIfProblems();

  RobotConfig rc;
  rc.file = cfg.file();

  // Lengths and geometric constraints.
  const YAML::Node rn = root["robot"], cn = root["camera"], wn = root["workspace"], bn = root["bin"];
  const auto home = rp.get<std::vector<double>>("home");
  const auto acc = rp.get<std::vector<double>>("acceleration_limits");
  const bool home_ok = needLength(cfg, rn, "robot", "home", home, 6);
  const bool acc_ok = needLength(cfg, rn, "robot", "acceleration_limits", acc, 6);
  const auto pos = cp.get<std::vector<double>>("position");
  const auto ax = cp.get<std::vector<double>>("x_axis");
  const auto ay = cp.get<std::vector<double>>("y_axis");
  const auto az = cp.get<std::vector<double>>("z_axis");
  const bool cam_ok = needLength(cfg, cn, "camera", "position", pos, 3) & needLength(cfg, cn, "camera", "x_axis", ax, 3) &
                      needLength(cfg, cn, "camera", "y_axis", ay, 3) & needLength(cfg, cn, "camera", "z_axis", az, 3);
  const auto wx = wp.get<std::vector<double>>("x_range");
  const auto wy = wp.get<std::vector<double>>("y_range");
  if (needLength(cfg, wn, "workspace", "x_range", wx, 2) && !(wx[0] < wx[1]))
    cfg.problem(wn["x_range"], "workspace.x_range", "min must be below max");
  if (needLength(cfg, wn, "workspace", "y_range", wy, 2) && !(wy[0] < wy[1]))
    cfg.problem(wn["y_range"], "workspace.y_range", "min must be below max");
  const auto bc = bp.get<std::vector<double>>("centre");
  const auto bs = bp.get<std::vector<double>>("size");
  needLength(cfg, bn, "bin", "centre", bc, 3);
  if (needLength(cfg, bn, "bin", "size", bs, 3) && (bs[0] <= 2 * bp.get<double>("wall") || bs[1] <= 2 * bp.get<double>("wall")))
    cfg.problem(bn["size"], "bin.size", "must be larger than twice the wall thickness");

  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (cam_ok) {
    r.col(0) = vec3(ax);
    r.col(1) = vec3(ay);
    r.col(2) = vec3(az);
    const double ortho = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
    if (ortho > 1e-6 || r.determinant() < 0) {
      std::ostringstream s;
      s << "camera axes are not a right-handed orthonormal frame (|R^T R - I| = " << ortho
        << ", det = " << r.determinant() << "); expected unit, mutually orthogonal x, y, z = x cross y";
      cfg.problem(cn["x_axis"], "camera.x_axis", s.str());
    }
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < obstacle_params.size(); ++i) {
    const auto c = obstacle_params[i].get<std::vector<double>>("centre");
    const auto s = obstacle_params[i].get<std::vector<double>>("size");
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    const bool ok = needLength(cfg, obstacle_nodes[i], path, "centre", c, 3) &
                    needLength(cfg, obstacle_nodes[i], path, "size", s, 3);
    const std::string name = obstacle_params[i].get<std::string>("name");
    if (!names.insert(name).second) cfg.problem(obstacle_nodes[i]["name"], path + ".name", "duplicate obstacle name '" + name + "'");
    if (ok) rc.obstacles.push_back(collision::makeBox(name, vec3(c), vec3(s), obstacle_params[i].get<double>("yaw")));
  }
  cfg.throwIfProblems();

  // The URDF; its errors name the URDF file.
  rc.urdf = rp.path("urdf");
  rc.chain.base_link = rp.get<std::string>("base_link");
  rc.chain.tip_link = rp.get<std::string>("tip_link");
  rc.chain.tcp_link = rp.get<std::string>("tcp_link");
  rc.model = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(rc.urdf, rc.chain));

  if (home_ok) {
    for (int j = 0; j < 6; ++j) rc.home[j] = home[j];
    if (!rc.model->withinLimits(rc.home, 1e-12)) {
      std::ostringstream s;
      s << "home " << rc.home.transpose() << " is outside the joint limits of " << rc.urdf.string();
      cfg.problem(rn["home"], "robot.home", s.str());
    }
  }
  if (acc_ok)
    for (int j = 0; j < 6; ++j) rc.acceleration_limits[j] = acc[j];

  PinholeIntrinsics k;
  k.width = int(cp.get<std::int64_t>("width"));
  k.height = int(cp.get<std::int64_t>("height"));
  k.fx = cp.get<double>("fx");
  k.fy = cp.get<double>("fy");
  k.cx = cp.get<double>("cx");
  k.cy = cp.get<double>("cy");
  Eigen::Isometry3d robot_from_camera = Eigen::Isometry3d::Identity();
  robot_from_camera.linear() = r;
  robot_from_camera.translation() = vec3(pos);
  rc.camera = CameraModel(k, robot_from_camera);
  rc.workspace_x = {wx[0], wx[1]};
  rc.workspace_y = {wy[0], wy[1]};
  rc.bin.centre = vec3(bc);
  rc.bin.size = vec3(bs);
  rc.bin.wall = bp.get<double>("wall");
  for (auto& b : rc.bin.boxes("bin")) {
    if (!names.insert(b.name).second) cfg.problem(root["bin"], "bin", "obstacle name '" + b.name + "' is taken");
    rc.obstacles.push_back(b);
  }

  // Collision pairs: lists of two names, links checked against the URDF.
  auto readPairs = [&](const char* key, bool second_is_obstacle) {
    std::vector<std::pair<std::string, std::string>> out;
    const YAML::Node col = root["collision"];
    if (!col) return out;
    // yaml-cpp throws its own exception when a scalar or a list is subscripted by a key
    // (found by tests/fuzz/fuzz_robot_yaml): a collision block that is no map is a problem.
    if (!col.IsMap()) {
      if (second_is_obstacle) cfg.problem(col, "collision", "expected a map with disabled_pairs and allowed_contacts");
      return out;
    }
    const YAML::Node list = col[key];
    const std::string path = std::string("collision.") + key;
    if (!list) return out;
    if (!list.IsSequence()) {
      cfg.problem(list, path, "expected a list of [name, name] pairs");
      return out;
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node p = list[i];
      const std::string ip = path + "[" + std::to_string(i) + "]";
      if (!p.IsSequence() || p.size() != 2 || !p[0].IsScalar() || !p[1].IsScalar()) {
        cfg.problem(p, ip, "expected a pair [name, name]");
        continue;
      }
      const std::string a = p[0].Scalar(), b = p[1].Scalar();
      if (rc.model->linkIndex(a) < 0) cfg.problem(p[0], ip, "'" + a + "' is no link of " + rc.urdf.string());
      if (second_is_obstacle) {
        if (!names.count(b)) cfg.problem(p[1], ip, "'" + b + "' is no obstacle of this file");
      } else if (rc.model->linkIndex(b) < 0) {
        cfg.problem(p[1], ip, "'" + b + "' is no link of " + rc.urdf.string());
      }
      out.emplace_back(a, b);
    }
    return out;
  };
  if (root["collision"]) cfg.checkKeys(root["collision"], "collision", {"disabled_pairs", "allowed_contacts"});
  rc.disabled_pairs = readPairs("disabled_pairs", false);
  rc.allowed_contacts = readPairs("allowed_contacts", true);
  cfg.throwIfProblems();
  return rc;
}

}  // namespace fewgrasp::robot
