#include "fewgrasp/world/world_config.h"

#include <cstdio>
#include <sstream>

#include "fewgrasp/core/error.h"
#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/world/families.h"

namespace fewgrasp::world {

using plugin::ParamSchema;
using plugin::Params;

const std::vector<std::string>& splitNames() {
  static const std::vector<std::string> names = {"train", "test1", "test2", "noise", "val_unseen", "test1_unseen",
                                                 "test2_unseen"};
  return names;
}

Pool splitPool(const std::string& split) {
  if (split == "train") return Pool::Train;
  if (split == "test1" || split == "test2" || split == "noise") return Pool::Test;
  if (split == "val_unseen") return Pool::UnseenValidation;
  if (split == "test1_unseen" || split == "test2_unseen") return Pool::UnseenTest;
  std::string names;
  for (const auto& n : splitNames()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("split '" + split + "': unknown; expected one of " + names);
}

namespace {

// The split names in one line, for messages.
std::string splitList() {
  std::string out;
  for (const auto& n : splitNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

ParamSchema cameraSchema() {
  ParamSchema s;
  s.integer("width", 448, "image width in pixels").range(16, 4096);
  s.integer("height", 448, "image height in pixels").range(16, 4096);
  s.number("fx", 680.0, "focal length along u in pixels").range(1, 1e5);
  s.number("fy", 680.0, "focal length along v in pixels").range(1, 1e5);
  s.number("cx", 224.0, "principal point u in pixels").range(-1e4, 1e4);
  s.number("cy", 224.0, "principal point v in pixels").range(-1e4, 1e4);
  s.numbers("position", std::vector<double>{0.45, 0.0, 0.60},
            "camera centre in the UR5 base frame (x, y, z metres); it looks straight down").range(-5, 5);
  return s;
}

ParamSchema catalogueSchema() {
  ParamSchema s;
  s.integer("train_objects", 122, "objects only training tasks use").range(2, 100000);
  s.integer("test_objects", 47, "novel objects only test tasks use").range(2, 100000);
  s.texts("families", std::vector<std::string>{}, "seen families to draw from; empty = all").oneOf(familyNames());
  s.integer("assembly_objects", 60, "procedural part assemblies added to the train pool").range(0, 100000);
  s.integer("unseen_validation_objects", 16, "objects of the held-out validation families").range(0, 100000);
  s.integer("unseen_test_objects", 48, "objects of the held-out test families").range(0, 100000);
  return s;
}

ParamSchema scenesSchema() {
  const ArrangementOptions d;
  ParamSchema s;
  s.integers("distractors_n", std::vector<std::int64_t>{d.distractors_n[0], d.distractors_n[1]},
             "[min, max] distractors in non-cluttered (N) scenes").range(0, 200);
  s.integers("distractors_c", std::vector<std::int64_t>{d.distractors_c[0], d.distractors_c[1]},
             "[min, max] distractors in cluttered (C) scenes").range(0, 200);
  s.integers("distractors_d", std::vector<std::int64_t>{d.distractors_d[0], d.distractors_d[1]},
             "[min, max] distractors in densely cluttered (D) scenes").range(0, 200);
  s.number("gap_n_m", d.gap_n_m, "least gap between objects in N scenes (m)").range(0, 0.1);
  s.number("gap_c_m", d.gap_c_m, "least gap between objects in C scenes (m)").range(0, 0.1);
  s.number("target_clearance_m", d.target_clearance_m, "free space around each target (m)").range(0, 0.1);
  s.number("margin_m", d.margin_m, "objects stay this far inside the visible table (m)").range(0, 0.1);
  s.number("max_stack_m", d.max_stack_m, "D scenes: highest base of a distractor resting on others (m)").range(0, 0.3);
  s.integer("attempts_per_object", d.attempts_per_object, "placement attempts per object").range(1, 10000);
  s.number("min_target_visible", 0.9, "least visible share of a target; else the scene is redrawn").range(0, 1);
  return s;
}

ParamSchema noiseSchema() {
  ParamSchema s;
  s.flag("shadows", true, "soft offset shadows");
  s.number("shadow_strength", 0.45, "share of light removed in full shadow").range(0, 1);
  s.number("depth_noise_m", 0.003, "Gaussian depth noise, standard deviation (m)").range(0, 0.05);
  s.number("depth_hole_fraction", 0.02, "share of pixels without a depth reading").range(0, 0.5);
  s.number("lighting", 0.4, "amplitude of lighting changes (gain, gradient, tint)").range(0, 1);
  s.flag("background_change", true, "a different table colour and texture");
  return s;
}

ParamSchema splitSchema() {
  ParamSchema s;
  s.text("pool", std::nullopt, "which objects the split's tasks use")
      .oneOf({"train", "test", "unseen_validation", "unseen_test"});
  s.integer("tasks", std::nullopt, "number of tasks").range(1, 100000);
  s.texts("clutter", std::vector<std::string>{"N", "C", "D"}, "clutter levels dealt to tasks in turn")
      .oneOf({"N", "C", "D"});
  s.integer("support", 5, "support (demonstration) examples per task").range(0, 1000);
  s.integer("query", 6, "query examples per task (train: held-out examples)").range(0, 1000);
  s.integer("training", 0, "train only: meta-training examples per task (support = first of them)").range(0, 100000);
  s.flag("noise", false, "render the split's scenes with environmental noise");
  s.text("query_distractors", "any", "distractors of query scenes: any of the pool, or only d_sup")
      .oneOf({"any", "from_support"});
  s.number("look_variation", 0.0, "share of examples rendered with the noise options (training: many looks)")
      .range(0, 1);
  s.number("camera_height_jitter_m", 0.0,
           "each example's camera rises or sinks by up to this (uniform, metres; its pose is written to the label)")
      .range(0, 0.15);
  s.number("camera_tilt_jitter_deg", 0.0,
           "each example's camera tilts by up to this angle about a random horizontal axis (degrees)")
      .range(0, 15);
  return s;
}

ParamSchema outputSchema() {
  ParamSchema s;
  s.integer("png_compression", 1, "zlib level of written PNGs (0 = none, 9 = smallest)").range(0, 9);
  return s;
}

std::array<int, 2> pair(const Params& p, const std::string& name, YamlConfig& cfg, const YAML::Node& node,
                        const std::string& key) {
  const auto v = p.get<std::vector<std::int64_t>>(name);
  if (v.size() != 2 || v[0] > v[1]) {
    cfg.problem(node[name], key + "." + name, "value has " + std::to_string(v.size()) +
                                                  " entries; expected [min, max] with min <= max");
    return {0, 0};
  }
  return {int(v[0]), int(v[1])};
}

}  // namespace

WorldConfig WorldConfig::paperDefaults() {
  WorldConfig c;
  c.camera = defaultCamera();
  c.noise.shadows = true;
  c.noise.depth_noise_m = 0.003;
  c.noise.depth_hole_fraction = 0.02;
  c.noise.lighting = 0.4;
  c.noise.background_change = true;
  const std::vector<Clutter> ncd = {Clutter::NonCluttered, Clutter::Cluttered, Clutter::Dense};
  c.splits.push_back({"train", Pool::Train, 150, ncd, 5, 2, 39, false, QueryDistractors::Any, 0.5});
  c.splits.push_back({"test1", Pool::Test, 30, ncd, 5, 6, 0, false, QueryDistractors::Any});
  c.splits.push_back({"test2", Pool::Test, 30, ncd, 5, 6, 0, false, QueryDistractors::FromSupport});
  c.splits.push_back({"noise", Pool::Test, 3, ncd, 5, 6, 0, true, QueryDistractors::Any});
  c.splits.push_back({"val_unseen", Pool::UnseenValidation, 24, ncd, 5, 6, 0, false, QueryDistractors::Any});
  c.splits.push_back({"test1_unseen", Pool::UnseenTest, 30, ncd, 5, 6, 0, false, QueryDistractors::Any});
  c.splits.push_back({"test2_unseen", Pool::UnseenTest, 30, ncd, 5, 6, 0, false, QueryDistractors::FromSupport});
  return c;
}

WorldConfig WorldConfig::load(const std::filesystem::path& file) {
  YamlConfig cfg = YamlConfig::load(file);
  return read(cfg);
}

WorldConfig WorldConfig::read(YamlConfig& cfg) {
  const YAML::Node& root = cfg.root();
  if (!root.IsMap()) {
    cfg.problem(root, "", "expected a map with keys format_version, name, seed, camera, catalogue, scenes, noise, splits, output");
    cfg.throwIfProblems();
  }
  cfg.checkKeys(root, "", {"format_version", "name", "seed", "camera", "catalogue", "scenes", "noise", "splits", "output"});
  ParamSchema top;
  top.integer("format_version", 1, "format version of the dataset to write").range(1, 1);
  top.text("name", "dataset", "dataset name");
  top.integer("seed", 1, "master seed (--seed overrides)").range(0, 9.2e18);
  YAML::Node topNode;
  for (const char* k : {"format_version", "name", "seed"})
    if (root[k]) topNode[k] = root[k];
  // Top-level scalars are read through a schema too, so their errors look like the others.
  Params tp = cfg.readParams(top, topNode.size() ? topNode : YAML::Node(), "");
  Params cam = cfg.readParams(cameraSchema(), root["camera"], "camera");
  Params cat = cfg.readParams(catalogueSchema(), root["catalogue"], "catalogue");
  Params sc = cfg.readParams(scenesSchema(), root["scenes"], "scenes");
  Params no = cfg.readParams(noiseSchema(), root["noise"], "noise");
  Params outp = cfg.readParams(outputSchema(), root["output"], "output");
  std::vector<std::pair<std::string, Params>> splits;
  const YAML::Node sn = root["splits"];
  if (!sn || !sn.IsMap() || sn.size() == 0) {
    cfg.problem(sn ? sn : root, "splits", "expected a map of splits (" + splitList() + ")");
  } else {
    cfg.checkKeys(sn, "splits", splitNames());
    for (const auto& name : splitNames())
      if (sn[name]) splits.emplace_back(name, cfg.readParams(splitSchema(), sn[name], "splits." + name));
  }
  cfg.throwIfProblems();

  WorldConfig c;
  c.name = tp.get<std::string>("name");
  c.seed = std::uint64_t(tp.get<std::int64_t>("seed"));
  const auto pos = cam.get<std::vector<double>>("position");
  if (pos.size() != 3) cfg.problem(root["camera"]["position"], "camera.position", "expected 3 numbers (x, y, z)");
  try {
    if (pos.size() == 3)
      c.camera = topDownCamera(cam.get<int>("width"), cam.get<int>("height"), cam.get<double>("fx"),
                               cam.get<double>("fy"), cam.get<double>("cx"), cam.get<double>("cy"),
                               {pos[0], pos[1], pos[2]});
  } catch (const InputError& e) {
    cfg.problem(root["camera"], "camera", e.what());
  }
  c.catalogue.train_objects = cat.get<int>("train_objects");
  c.catalogue.test_objects = cat.get<int>("test_objects");
  c.catalogue.families = cat.get<std::vector<std::string>>("families");
  c.catalogue.assembly_objects = cat.get<int>("assembly_objects");
  c.catalogue.unseen_validation_objects = cat.get<int>("unseen_validation_objects");
  c.catalogue.unseen_test_objects = cat.get<int>("unseen_test_objects");
  for (const auto& f : c.catalogue.families)
    if (family(f).group != FamilyGroup::Seen)
      cfg.problem(root["catalogue"]["families"], "catalogue.families",
                  "value '" + f + "' is a held-out or assembly family; expected a seen family");
  c.arrangement.distractors_n = pair(sc, "distractors_n", cfg, root["scenes"], "scenes");
  c.arrangement.distractors_c = pair(sc, "distractors_c", cfg, root["scenes"], "scenes");
  c.arrangement.distractors_d = pair(sc, "distractors_d", cfg, root["scenes"], "scenes");
  c.arrangement.gap_n_m = sc.get<double>("gap_n_m");
  c.arrangement.gap_c_m = sc.get<double>("gap_c_m");
  c.arrangement.target_clearance_m = sc.get<double>("target_clearance_m");
  c.arrangement.margin_m = sc.get<double>("margin_m");
  c.arrangement.max_stack_m = sc.get<double>("max_stack_m");
  c.arrangement.attempts_per_object = sc.get<int>("attempts_per_object");
  c.min_target_visible = sc.get<double>("min_target_visible");
  c.noise.shadows = no.get<bool>("shadows");
  c.noise.shadow_strength = no.get<double>("shadow_strength");
  c.noise.depth_noise_m = no.get<double>("depth_noise_m");
  c.noise.depth_hole_fraction = no.get<double>("depth_hole_fraction");
  c.noise.lighting = no.get<double>("lighting");
  c.noise.background_change = no.get<bool>("background_change");
  c.png_compression = outp.get<int>("png_compression");
  for (const auto& [name, p] : splits) {
    SplitConfig s;
    s.name = name;
    s.pool = poolFromString(p.get<std::string>("pool"));
    s.tasks = p.get<int>("tasks");
    for (const auto& t : p.get<std::vector<std::string>>("clutter")) {
      Clutter cl;
      parseClutter(t, cl);
      s.clutter_cycle.push_back(cl);
    }
    s.support = p.get<int>("support");
    s.query = p.get<int>("query");
    s.training = p.get<int>("training");
    s.noise = p.get<bool>("noise");
    s.query_distractors = p.get<std::string>("query_distractors") == "any" ? QueryDistractors::Any
                                                                           : QueryDistractors::FromSupport;
    s.look_variation = p.get<double>("look_variation");
    s.camera_height_jitter_m = p.get<double>("camera_height_jitter_m");
    s.camera_tilt_jitter_deg = p.get<double>("camera_tilt_jitter_deg");
    const std::string key = "splits." + name;
    const YAML::Node node = sn[name];
    if (s.clutter_cycle.empty()) cfg.problem(node["clutter"], key + ".clutter", "empty list; expected at least one of N, C, D");
    if (s.training > 0 && s.support > s.training)
      cfg.problem(node["support"], key + ".support", "value " + std::to_string(s.support) +
                                                         " exceeds training " + std::to_string(s.training) +
                                                         "; expected support <= training (support = first training examples)");
    if (s.training == 0 && s.support < 1)
      cfg.problem(node["support"], key + ".support", "value 0; expected at least 1 support example for a task without training examples");
    if (s.pool != splitPool(name))
      cfg.problem(node["pool"], key + ".pool",
                  "value '" + toString(s.pool) + "' for the " + name + " split; expected '" + toString(splitPool(name)) +
                      "' (" + (s.pool == Pool::Train ? "test objects must be novel"
                                                     : "each split draws from its own pool") + ")");
    c.splits.push_back(s);
  }
  cfg.throwIfProblems();
  c.validate();
  return c;
}

void WorldConfig::validate() const {
  catalogue.validate();
  arrangement.validate();
  noise.validate();
  if (splits.empty()) throw InputError("splits: none; expected at least one of " + splitList());
  if (!(png_compression >= 0 && png_compression <= 9))
    throw InputError("output.png_compression = " + std::to_string(png_compression) + "; expected 0..9");
  for (const auto& s : splits) {
    bool known = false;
    for (const auto& n : splitNames()) known = known || n == s.name;
    if (!known) throw InputError("splits." + s.name + ": unknown split; expected one of " + splitList());
    if (s.pool != splitPool(s.name))
      throw InputError("splits." + s.name + ".pool = " + toString(s.pool) + "; expected " + toString(splitPool(s.name)));
    if (!(s.look_variation >= 0 && s.look_variation <= 1))
      throw InputError("splits." + s.name + ".look_variation = " + std::to_string(s.look_variation) + "; expected 0..1");
    if (!(s.camera_height_jitter_m >= 0 && s.camera_height_jitter_m <= 0.15))
      throw InputError("splits." + s.name + ".camera_height_jitter_m = " + std::to_string(s.camera_height_jitter_m) +
                       "; expected 0..0.15");
    if (!(s.camera_tilt_jitter_deg >= 0 && s.camera_tilt_jitter_deg <= 15))
      throw InputError("splits." + s.name + ".camera_tilt_jitter_deg = " + std::to_string(s.camera_tilt_jitter_deg) +
                       "; expected 0..15");
    if (s.tasks < 1) throw InputError("splits." + s.name + ".tasks = " + std::to_string(s.tasks) + "; expected at least 1");
    if (s.clutter_cycle.empty()) throw InputError("splits." + s.name + ".clutter: empty; expected N, C or D");
  }
}

const SplitConfig* WorldConfig::split(const std::string& name) const {
  for (const auto& s : splits)
    if (s.name == name) return &s;
  return nullptr;
}

std::string WorldConfig::toYaml() const {
  std::ostringstream o;
  char buf[1024];
  const auto& k = camera.intrinsics();
  const Eigen::Vector3d p = camera.robotFromCamera().translation();
  o << "format_version: 1\nname: " << name << "\nseed: " << seed << "\ncamera:\n";
  std::snprintf(buf, sizeof buf,
                "  width: %d\n  height: %d\n  fx: %.6g\n  fy: %.6g\n  cx: %.6g\n  cy: %.6g\n  position: [%.6g, %.6g, %.6g]\n",
                k.width, k.height, k.fx, k.fy, k.cx, k.cy, p.x(), p.y(), p.z());
  o << buf << "catalogue:\n  train_objects: " << catalogue.train_objects << "\n  test_objects: " << catalogue.test_objects
    << "\n  families: [";
  for (std::size_t i = 0; i < catalogue.families.size(); ++i) o << (i ? ", " : "") << catalogue.families[i];
  o << "]\n  assembly_objects: " << catalogue.assembly_objects
    << "\n  unseen_validation_objects: " << catalogue.unseen_validation_objects
    << "\n  unseen_test_objects: " << catalogue.unseen_test_objects << "\nscenes:\n";
  const auto& a = arrangement;
  std::snprintf(buf, sizeof buf,
                "  distractors_n: [%d, %d]\n  distractors_c: [%d, %d]\n  distractors_d: [%d, %d]\n"
                "  gap_n_m: %.6g\n  gap_c_m: %.6g\n  target_clearance_m: %.6g\n  margin_m: %.6g\n"
                "  max_stack_m: %.6g\n  attempts_per_object: %d\n  min_target_visible: %.6g\n",
                a.distractors_n[0], a.distractors_n[1], a.distractors_c[0], a.distractors_c[1], a.distractors_d[0],
                a.distractors_d[1], a.gap_n_m, a.gap_c_m, a.target_clearance_m, a.margin_m, a.max_stack_m,
                a.attempts_per_object, min_target_visible);
  o << buf;
  std::snprintf(buf, sizeof buf,
                "noise:\n  shadows: %s\n  shadow_strength: %.6g\n  depth_noise_m: %.6g\n  depth_hole_fraction: %.6g\n"
                "  lighting: %.6g\n  background_change: %s\n",
                noise.shadows ? "true" : "false", noise.shadow_strength, noise.depth_noise_m, noise.depth_hole_fraction,
                noise.lighting, noise.background_change ? "true" : "false");
  o << buf << "splits:\n";
  for (const auto& s : splits) {
    o << "  " << s.name << ":\n    pool: " << toString(s.pool) << "\n    tasks: " << s.tasks << "\n    clutter: [";
    for (std::size_t i = 0; i < s.clutter_cycle.size(); ++i) o << (i ? ", " : "") << toString(s.clutter_cycle[i]);
    o << "]\n    support: " << s.support << "\n    query: " << s.query << "\n    training: " << s.training
      << "\n    noise: " << (s.noise ? "true" : "false") << "\n    query_distractors: "
      << (s.query_distractors == QueryDistractors::Any ? "any" : "from_support") << "\n";
    if (s.look_variation > 0) {
      std::snprintf(buf, sizeof buf, "    look_variation: %.6g\n", s.look_variation);
      o << buf;
    }
    if (s.camera_height_jitter_m > 0) {
      std::snprintf(buf, sizeof buf, "    camera_height_jitter_m: %.6g\n", s.camera_height_jitter_m);
      o << buf;
    }
    if (s.camera_tilt_jitter_deg > 0) {
      std::snprintf(buf, sizeof buf, "    camera_tilt_jitter_deg: %.6g\n", s.camera_tilt_jitter_deg);
      o << buf;
    }
  }
  o << "output:\n  png_compression: " << png_compression << "\n";
  return o.str();
}

}  // namespace fewgrasp::world
