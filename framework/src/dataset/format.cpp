#include "format.h"

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/csv.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/world/catalogue.h"
#include "fewgrasp/world/world_config.h"
#include "yaml_read.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset::detail {

std::string rgbName(const std::string& stem) { return stem + "_rgb.png"; }
std::string depthName(const std::string& stem) { return stem + "_depth.png"; }
std::string instancesName(const std::string& stem) { return stem + "_instances.png"; }
std::string labelName(const std::string& stem) { return stem + "_label.yaml"; }
std::string goodGraspsName(const std::string& stem) { return stem + "_good_grasps.csv"; }

Example exampleFiles(const fs::path& folder, const std::string& split, const std::string& task, const std::string& stem) {
  Example e;
  e.id = split + "/" + task + "/" + stem;
  e.rgb = folder / rgbName(stem);
  e.depth = folder / depthName(stem);
  e.instances = folder / instancesName(stem);
  e.label = folder / labelName(stem);
  e.good_grasps = folder / goodGraspsName(stem);
  return e;
}

namespace {

// Angles are written to 2 decimals: 179.996 would read back as 180, outside [0, 180).
double writtenAngle(double angle_deg) {
  double angle = std::round(angle_deg * 100.0) / 100.0;
  return angle >= 180.0 ? angle - 180.0 : angle;
}

void writeGrasp(std::ostringstream& o, const GraspLabel& g) {
  const double angle = writtenAngle(g.grasp.angle_deg);
  o << "      - {";
  o << "point: " << g.point << ", part: " << g.part << ", x: " << num(g.grasp.x, 2) << ", y: " << num(g.grasp.y, 2)
    << ", angle: " << num(angle, 2) << ", width: " << num(g.grasp.width_px, 2);
  if (g.second_point_px) o << ", p2: [" << num(g.second_point_px->x(), 2) << ", " << num(g.second_point_px->y(), 2) << "]";
  o << "}\n";
}

const std::vector<std::string> kLabelKeys = {"format_version", "id", "clutter", "noise", "robot_from_camera", "objects"};
const std::vector<std::string> kObjectKeys = {"id", "family", "instance", "branch", "visible_fraction", "grasps",
                                              "target_grasps"};
const char* const kGoodGraspsHeader = "object,part,x,y,angle,width";
const std::vector<std::string> kGraspKeys = {"point", "part", "x", "y", "angle", "width", "p2"};

bool readGrasps(YamlConfig& cfg, const YAML::Node& obj, const std::string& key, const std::string& path,
                std::vector<GraspLabel>& out) {
  if (!isList(cfg, obj, key, path, false)) return true;
  int i = 0;
  for (const auto& g : obj[key]) {
    const std::string gp = path + "." + key + "[" + std::to_string(i++) + "]";
    if (!isMap(cfg, g, gp)) continue;
    cfg.checkKeys(g, gp, kGraspKeys);
    GraspLabel l;
    l.point = int(readInt(cfg, g, "point", gp).value_or(0));
    l.part = readString(cfg, g, "part", gp).value_or("");
    l.grasp.x = readDouble(cfg, g, "x", gp).value_or(0);
    l.grasp.y = readDouble(cfg, g, "y", gp).value_or(0);
    l.grasp.angle_deg = readDouble(cfg, g, "angle", gp).value_or(0);
    l.grasp.width_px = readDouble(cfg, g, "width", gp).value_or(0);
    l.grasp.score = 1.0;
    if (auto p2 = readNumbers(cfg, g, "p2", gp, 2, false)) l.second_point_px = Eigen::Vector2d((*p2)[0], (*p2)[1]);
    out.push_back(l);
  }
  return true;
}

void versionCheck(YamlConfig& cfg, const YAML::Node& root) {
  if (auto v = readInt(cfg, root, "format_version", "")) {
    if (*v != kFormatVersion)
      cfg.problem(root["format_version"], "format_version",
                  "value " + std::to_string(*v) + " is not supported; expected " + std::to_string(kFormatVersion));
  }
}

}  // namespace

std::string labelYaml(const ExampleData& e) {
  std::ostringstream o;
  o << "format_version: " << kFormatVersion << "\nid: " << e.id << "\nclutter: " << toString(e.clutter)
    << "\nnoise: " << (e.noise ? "true" : "false") << "\n";
  if (e.robot_from_camera) {
    o << "robot_from_camera:\n";
    writePoseRows(o, *e.robot_from_camera, "  ");
  }
  o << "objects:\n";
  for (const auto& ob : e.objects) {
    o << "  - id: " << ob.object_id << "\n    family: " << ob.family << "\n    instance: " << ob.instance
      << "\n    branch: " << ob.branch << "\n    visible_fraction: " << num(ob.visible_fraction, 3) << "\n";
    o << "    grasps:" << (ob.grasps.empty() ? " []\n" : "\n");
    for (const auto& g : ob.grasps) writeGrasp(o, g);
    if (!ob.target_grasps.empty()) {
      o << "    target_grasps:\n";
      for (const auto& g : ob.target_grasps) writeGrasp(o, g);
    }
  }
  return o.str();
}

std::string goodGraspsCsv(const ExampleData& e) {
  std::ostringstream o;
  for (const auto& ob : e.objects)
    for (const auto& g : ob.good_grasps)
      o << csvField(ob.object_id) << ',' << csvField(g.part) << ',' << num(g.grasp.x, 2) << ',' << num(g.grasp.y, 2) << ','
        << num(writtenAngle(g.grasp.angle_deg), 2) << ',' << num(g.grasp.width_px, 2) << '\n';
  const std::string rows = o.str();
  return rows.empty() ? rows : std::string(kGoodGraspsHeader) + "\n" + rows;
}

std::vector<CheckProblem> readGoodGrasps(const fs::path& file, ExampleData& out, std::vector<std::vector<int>>* lines) {
  const std::string text = readTextFile(file);
  std::vector<CheckProblem> problems;
  const auto problem = [&](int line, std::string message) { problems.push_back({file, line, std::move(message)}); };
  std::map<std::string, std::size_t> by_id;
  for (std::size_t i = 0; i < out.objects.size(); ++i) by_id[out.objects[i].object_id] = i;
  if (lines) lines->assign(out.objects.size(), {});
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line != kGoodGraspsHeader)
        problem(1, "header is '" + std::string(line) + "'; expected '" + kGoodGraspsHeader + "'");
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> f = splitCsvLine(line);
    if (f.size() != 6) {
      problem(line_no, std::to_string(f.size()) + " fields; expected 6 (" + kGoodGraspsHeader + ")");
      continue;
    }
    const auto it = by_id.find(f[0]);
    if (it == by_id.end()) {
      problem(line_no, "object '" + std::string(f[0]) + "' is not in the example's label file");
      continue;
    }
    if (f[1].empty()) {
      problem(line_no, "part is empty; expected the name of a part");
      continue;
    }
    static const char* const kColumns[] = {"object", "part", "x", "y", "angle", "width"};
    double v[4];
    bool ok = true;
    for (int k = 0; k < 4 && ok; ++k) {
      const std::string& s = f[std::size_t(k + 2)];
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v[k]);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v[k])) {
        problem(line_no, std::string(kColumns[k + 2]) + ": value '" + std::string(s) + "' is not a number");
        ok = false;
      }
    }
    if (!ok) continue;
    GraspLabel g;
    g.point = -1;  // a good grasp is not a designated point
    g.part = std::string(f[1]);
    g.grasp.x = v[0];
    g.grasp.y = v[1];
    g.grasp.angle_deg = v[2];
    g.grasp.width_px = v[3];
    g.grasp.score = 1.0;
    out.objects[it->second].good_grasps.push_back(std::move(g));
    if (lines) (*lines)[it->second].push_back(line_no);
  }
  if (line_no == 0) problem(0, "file is empty; expected the header '" + std::string(kGoodGraspsHeader) + "'");
  return problems;
}

bool readLabel(YamlConfig& cfg, ExampleData& out) {
  const std::size_t before = cfg.problems().size();
  const YAML::Node& root = cfg.root();
  if (!isMap(cfg, root, "")) return false;
  cfg.checkKeys(root, "", kLabelKeys);
  versionCheck(cfg, root);
  out.id = readString(cfg, root, "id", "").value_or("");
  if (auto c = readString(cfg, root, "clutter", "")) {
    if (!parseClutter(*c, out.clutter))
      cfg.problem(root["clutter"], "clutter", "value '" + *c + "' is not a clutter level; expected N, C or D");
  }
  out.noise = readBool(cfg, root, "noise", "").value_or(false);
  out.robot_from_camera.reset();
  if (root["robot_from_camera"]) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (readPoseRows(cfg, root, "robot_from_camera", "", T)) {
      out.robot_from_camera = T;
      // Load keeps the dataset's intrinsics and takes the example's pose.
      if (out.image.camera.intrinsics().width > 0) out.image.camera = CameraModel(out.image.camera.intrinsics(), T);
    }
  }
  out.objects.clear();
  if (isList(cfg, root, "objects", "")) {
    int i = 0;
    for (const auto& ob : root["objects"]) {
      const std::string p = "objects[" + std::to_string(i++) + "]";
      if (!isMap(cfg, ob, p)) continue;
      if (ob["good_grasps"]) {
        // Labels written on 2026-12-16 held them; say where they went rather than "unknown key".
        cfg.problem(ob["good_grasps"], p + ".good_grasps",
                    "good grasps are read from <stem>_good_grasps.csv, not from the label (dataset format of "
                    "2026-12-17, docs/dataset-format.md); regenerate the dataset");
        std::vector<std::string> keys = kObjectKeys;
        keys.push_back("good_grasps");
        cfg.checkKeys(ob, p, keys);
      } else {
        cfg.checkKeys(ob, p, kObjectKeys);
      }
      ObjectLabel l;
      l.object_id = readString(cfg, ob, "id", p).value_or("");
      l.family = readString(cfg, ob, "family", p).value_or("");
      // Range-checked as read (64-bit), then narrowed: a value out of range is reported and
      // replaced by a harmless one, so no reader indexes an array with it.
      const long long instance = readInt(cfg, ob, "instance", p).value_or(0);
      if (instance < 1 || instance > 255)
        cfg.problem(ob["instance"], p + ".instance", "value " + std::to_string(instance) + " is out of range; expected 1..255");
      l.instance = instance >= 1 && instance <= 255 ? int(instance) : 0;
      const long long branch = readInt(cfg, ob, "branch", p).value_or(-1);
      if (branch < -1 || branch > 1)
        cfg.problem(ob["branch"], p + ".branch", "value " + std::to_string(branch) + " is out of range; expected -1, 0 or 1");
      l.branch = branch >= -1 && branch <= 1 ? int(branch) : -1;
      l.visible_fraction = readDouble(cfg, ob, "visible_fraction", p, false).value_or(1.0);
      readGrasps(cfg, ob, "grasps", p, l.grasps);
      readGrasps(cfg, ob, "target_grasps", p, l.target_grasps);
      if (l.branch >= 0 && l.target_grasps.empty())
        cfg.problem(ob, p + ".target_grasps", "target (branch " + std::to_string(l.branch) + ") without target_grasps; expected at least one");
      out.objects.push_back(std::move(l));
    }
  }
  return cfg.problems().size() == before;
}

std::string taskYaml(const Task& t, const std::vector<std::string>& support, const std::vector<std::string>& query,
                     const std::vector<std::string>& training, const std::vector<std::string>& held_out) {
  std::ostringstream o;
  auto list = [&](const char* key, const std::vector<std::string>& v) {
    o << "  " << key << ": [";
    for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
    o << "]\n";
  };
  o << "format_version: " << kFormatVersion << "\nid: " << t.id << "\nsplit: " << t.split << "\ntargets:";
  if (t.targets[0].empty() && t.targets[1].empty()) o << " []\n";  // an indiscriminate task (imported data)
  else o << "\n";
  for (int b = 0; b < 2 && !t.targets[b].empty(); ++b)
    o << "  - {branch: " << b << ", object: " << t.targets[b] << ", point: " << t.target_points[b] << "}\n";
  o << "clutter: " << toString(t.clutter) << "\nnoise: " << (t.noise ? "true" : "false") << "\nsupport_distractors: [";
  for (std::size_t i = 0; i < t.support_distractors.size(); ++i) o << (i ? ", " : "") << t.support_distractors[i];
  o << "]\nexamples:\n";
  list("support", support);
  list("query", query);
  if (!training.empty() || !held_out.empty()) {
    list("training", training);
    list("held_out", held_out);
  }
  return o.str();
}

bool readTask(YamlConfig& cfg, const fs::path& folder, const std::string& split, Task& out) {
  const std::size_t before = cfg.problems().size();
  const YAML::Node& root = cfg.root();
  if (!isMap(cfg, root, "")) return false;
  cfg.checkKeys(root, "", {"format_version", "id", "split", "targets", "clutter", "noise", "support_distractors", "examples"});
  versionCheck(cfg, root);
  out.id = readString(cfg, root, "id", "").value_or("");
  out.split = split;
  if (auto s = readString(cfg, root, "split", "")) {
    if (*s != split)
      cfg.problem(root["split"], "split", "value '" + *s + "' but the task lies in split folder '" + split + "'; expected '" + split + "'");
  }
  if (out.id != folder.filename().string())
    cfg.problem(root["id"], "id", "value '" + out.id + "' differs from the folder name '" + folder.filename().string() + "'");
  if (isList(cfg, root, "targets", "")) {
    const YAML::Node t = root["targets"];
    // No entries: an indiscriminate task (single-object data imported from Cornell or Jacquard),
    // whose objects are all labelled for indiscriminate grasping; its ids stay empty.
    if (t.size() != 2 && t.size() != 0)
      cfg.problem(t, "targets", "has " + std::to_string(t.size()) + " entries; expected 2 (o1, o2), or none for an indiscriminate task");
    for (std::size_t i = 0; i < t.size() && i < 2; ++i) {
      const std::string p = "targets[" + std::to_string(i) + "]";
      if (!isMap(cfg, t[i], p)) continue;
      cfg.checkKeys(t[i], p, {"branch", "object", "point"});
      const auto b = readInt(cfg, t[i], "branch", p);
      if (b && *b != long(i)) cfg.problem(t[i]["branch"], p + ".branch", "value " + std::to_string(*b) + "; expected " + std::to_string(i));
      out.targets[i] = readString(cfg, t[i], "object", p).value_or("");
      out.target_points[i] = int(readInt(cfg, t[i], "point", p).value_or(0));
    }
  }
  if (auto c = readString(cfg, root, "clutter", "")) {
    if (!parseClutter(*c, out.clutter))
      cfg.problem(root["clutter"], "clutter", "value '" + *c + "' is not a clutter level; expected N, C or D");
  }
  out.noise = readBool(cfg, root, "noise", "").value_or(false);
  out.support_distractors = readStrings(cfg, root, "support_distractors", "", false);
  const YAML::Node ex = root["examples"];
  if (!ex || !isMap(cfg, ex, "examples")) {
    if (!ex) cfg.problem(root, "examples", "missing key 'examples'; expected a map with support, query, training, held_out");
  } else {
    cfg.checkKeys(ex, "examples", {"support", "query", "training", "held_out"});
    auto fill = [&](const char* key, std::vector<Example>& dst, bool required) {
      for (const auto& stem : readStrings(cfg, ex, key, "examples", required)) {
        // A stem names files inside the task folder; "../task_001/q00" would score another
        // task's example under this task's targets.
        if (stem.empty() || stem == "." || stem == ".." || stem.find_first_of("/\\") != std::string::npos) {
          cfg.problem(ex[key], std::string("examples.") + key,
                      "stem '" + stem + "' is not a file name stem; expected a name like q00 (no folders)");
          continue;
        }
        dst.push_back(exampleFiles(folder, split, out.id, stem));
      }
    };
    fill("support", out.support, true);
    fill("query", out.query, true);
    fill("training", out.training, false);
    fill("held_out", out.held_out, false);
  }
  return cfg.problems().size() == before;
}

std::string datasetYaml(const DatasetInfo& info, const std::vector<SplitCount>& splits) {
  std::ostringstream o;
  const auto& k = info.camera.intrinsics();
  o << "format_version: " << kFormatVersion << "\nname: " << info.name << "\ngenerator: " << info.generator
    << "\nseed: " << info.seed << "\ndepth_unit_m: 0.001\ncamera:\n  width: " << k.width << "\n  height: " << k.height
    << "\n  fx: " << num(k.fx, 4) << "\n  fy: " << num(k.fy, 4) << "\n  cx: " << num(k.cx, 4) << "\n  cy: " << num(k.cy, 4)
    << "\n  robot_from_camera:\n";
  writePoseRows(o, info.camera.robotFromCamera(), "    ");
  o << "splits:\n";
  for (const auto& s : splits) o << "  " << s.name << ": {tasks: " << s.tasks << ", examples: " << s.examples << "}\n";
  return o.str();
}

bool readDatasetInfo(YamlConfig& cfg, DatasetInfo& out, std::vector<SplitCount>& splits) {
  const std::size_t before = cfg.problems().size();
  const YAML::Node& root = cfg.root();
  if (!isMap(cfg, root, "")) return false;
  cfg.checkKeys(root, "", {"format_version", "name", "generator", "seed", "depth_unit_m", "camera", "splits"});
  versionCheck(cfg, root);
  out.name = readString(cfg, root, "name", "").value_or("");
  out.generator = readString(cfg, root, "generator", "", false).value_or("");
  out.seed = std::uint64_t(readInt(cfg, root, "seed", "", false).value_or(0));
  if (auto d = readDouble(cfg, root, "depth_unit_m", "")) {
    if (std::abs(*d - kDepthUnitM) > 1e-12)
      cfg.problem(root["depth_unit_m"], "depth_unit_m", "value " + num(*d, 6) + " is not supported; expected 0.001 (millimetres)");
  }
  const YAML::Node cam = root["camera"];
  if (!cam) cfg.problem(root, "camera", "missing key 'camera'; expected intrinsics and robot_from_camera");
  else if (isMap(cfg, cam, "camera")) {
    cfg.checkKeys(cam, "camera", {"width", "height", "fx", "fy", "cx", "cy", "robot_from_camera"});
    PinholeIntrinsics k;
    k.width = int(readInt(cfg, cam, "width", "camera").value_or(0));
    k.height = int(readInt(cfg, cam, "height", "camera").value_or(0));
    k.fx = readDouble(cfg, cam, "fx", "camera").value_or(0);
    k.fy = readDouble(cfg, cam, "fy", "camera").value_or(0);
    k.cx = readDouble(cfg, cam, "cx", "camera").value_or(0);
    k.cy = readDouble(cfg, cam, "cy", "camera").value_or(0);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    readPoseRows(cfg, cam, "robot_from_camera", "camera", T);
    try {
      out.camera = CameraModel(k, T);
    } catch (const InputError& e) {
      cfg.problem(cam, "camera", e.what());
    }
  }
  splits.clear();
  if (isMap(cfg, root["splits"], "splits")) {
    cfg.checkKeys(root["splits"], "splits", world::splitNames());
    for (const auto& kv : root["splits"]) {
      SplitCount s;
      s.name = kv.first.Scalar();
      const std::string p = "splits." + s.name;
      if (!isMap(cfg, kv.second, p)) continue;
      s.tasks = std::size_t(readInt(cfg, kv.second, "tasks", p).value_or(0));
      s.examples = std::size_t(readInt(cfg, kv.second, "examples", p).value_or(0));
      splits.push_back(s);
    }
  }
  return cfg.problems().size() == before;
}

std::string objectsYaml(const world::Catalogue& catalogue) {
  std::ostringstream o;
  o << "format_version: " << kFormatVersion << "\nobjects:\n";
  for (const auto& e : catalogue.entries()) {
    const auto& m = *e.model;
    o << "  - id: " << m.id << "\n    family: " << m.family << "\n    pool: " << world::toString(e.pool)
      << "\n    mass_kg: " << num(m.mass(), 4) << "\n    height_m: " << num(m.height(), 4) << "\n    parts:\n";
    for (const auto& p : m.parts)
      o << "      - {name: " << p.name << ", profile: "
        << (p.profile.kind == world::ProfileKind::Prism ? "prism" : p.profile.kind == world::ProfileKind::Dome ? "dome" : "cylinder_x")
        << ", height_m: " << num(p.profile.height_m, 4) << ", density: " << num(p.density_kg_m3, 1)
        << ", friction: " << num(p.friction, 2) << ", fragile: " << (p.fragile ? "true" : "false")
        << ", texture: " << world::toString(p.appearance.texture) << "}\n";
    o << "    points:\n";
    for (const auto& d : m.points) {
      o << "      - {part: " << d.part << ", x_m: " << num(d.position.x(), 4) << ", y_m: " << num(d.position.y(), 4)
        << ", closing_deg: " << num(d.closing_angle_rad * 180 / M_PI, 2) << ", width_m: " << num(d.width_m, 4)
        << ", any_angle: " << (d.any_angle ? "true" : "false");
      if (d.symmetry_order > 1) o << ", symmetry_order: " << d.symmetry_order;
      if (d.second_point) o << ", p2_m: [" << num(d.second_point->x(), 4) << ", " << num(d.second_point->y(), 4) << "]";
      o << ", why: \"" << d.why << "\"}\n";
    }
  }
  return o.str();
}

bool readObjects(YamlConfig& cfg, std::vector<ObjectInfo>& out) {
  const std::size_t before = cfg.problems().size();
  const YAML::Node& root = cfg.root();
  if (!isMap(cfg, root, "")) return false;
  cfg.checkKeys(root, "", {"format_version", "objects"});
  versionCheck(cfg, root);
  out.clear();
  if (isList(cfg, root, "objects", "")) {
    int i = 0;
    for (const auto& ob : root["objects"]) {
      const std::string p = "objects[" + std::to_string(i++) + "]";
      if (!isMap(cfg, ob, p)) continue;
      cfg.checkKeys(ob, p, {"id", "family", "pool", "mass_kg", "height_m", "parts", "points"});
      ObjectInfo info;
      info.id = readString(cfg, ob, "id", p).value_or("");
      info.family = readString(cfg, ob, "family", p).value_or("");
      info.pool = readString(cfg, ob, "pool", p).value_or("");
      try {
        world::poolFromString(info.pool);
      } catch (const InputError& e) {
        cfg.problem(ob["pool"], p + ".pool", e.what());
      }
      out.push_back(info);
    }
  }
  return cfg.problems().size() == before;
}

}  // namespace fewgrasp::dataset::detail
