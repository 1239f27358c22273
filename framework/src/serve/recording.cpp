#include "fewgrasp/serve/recording.h"

#include <algorithm>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/pipeline/yaml_config.h"

namespace fs = std::filesystem;

namespace fewgrasp::serve {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

double number(YamlConfig& cfg, const YAML::Node& map, const std::string& key) {
  const YAML::Node n = map[key];
  if (!n) {
    cfg.problem(map, "camera." + key, "missing key '" + key + "'; expected a number");
    return 0;
  }
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    cfg.problem(n, "camera." + key, "value '" + (n.IsScalar() ? n.Scalar() : std::string("(not a scalar)")) + "' is not a number");
    return 0;
  }
}

}  // namespace

CameraModel readCameraFile(const fs::path& file) { return parseCamera(readTextFile(file), file); }

CameraModel parseCamera(const std::string& text, const fs::path& file) {
  YamlConfig cfg = YamlConfig::parse(text, file);
  const YAML::Node cam = cfg.root()["camera"];
  if (!cam || !cam.IsMap()) {
    cfg.problem(cfg.root(), "camera", "missing map 'camera'; expected width, height, fx, fy, cx, cy, robot_from_camera");
    cfg.throwIfProblems();
  }
  cfg.checkKeys(cam, "camera", {"width", "height", "fx", "fy", "cx", "cy", "robot_from_camera"});
  PinholeIntrinsics k;
  k.width = int(number(cfg, cam, "width"));
  k.height = int(number(cfg, cam, "height"));
  k.fx = number(cfg, cam, "fx");
  k.fy = number(cfg, cam, "fy");
  k.cx = number(cfg, cam, "cx");
  k.cy = number(cfg, cam, "cy");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const YAML::Node rows = cam["robot_from_camera"];
  if (!rows || !rows.IsSequence() || rows.size() != 3) {
    cfg.problem(rows ? rows : cam, "camera.robot_from_camera", "expected 3 rows of 4 numbers");
  } else {
    for (int r = 0; r < 3; ++r) {
      if (!rows[r].IsSequence() || rows[r].size() != 4) {
        cfg.problem(rows[r], "camera.robot_from_camera[" + std::to_string(r) + "]", "expected 4 numbers");
        continue;
      }
      for (int c = 0; c < 4; ++c) {
        try {
          T.matrix()(r, c) = rows[r][c].as<double>();
        } catch (const YAML::Exception&) {
          cfg.problem(rows[r][c], "camera.robot_from_camera[" + std::to_string(r) + "]", "value is not a number");
        }
      }
    }
  }
  if (cfg.problems().empty() && (k.width <= 0 || k.height <= 0 || k.fx <= 0 || k.fy <= 0))
    cfg.problem(cam, "camera", "width, height, fx and fy must be > 0");
  cfg.throwIfProblems();
  return CameraModel(k, T);
}

Recording Recording::open(const fs::path& folder) {
  Recording r;
  r.folder_ = folder;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder.string() + ": not a folder");
  const fs::path own_camera = folder / "camera.yaml";
  const fs::path dataset_root = folder.parent_path().parent_path();
  if (fs::exists(own_camera, ec)) {
    r.camera_ = readCameraFile(own_camera);
  } else if (fs::exists(dataset_root / "dataset.yaml", ec) && fs::exists(folder / "task.yaml", ec)) {
    r.camera_ = dataset::Dataset::open(dataset_root).camera();
    r.in_dataset_ = true;
  } else {
    throw InputError(folder.string() + ": no camera; expected camera.yaml in the folder (the camera map of dataset.yaml) "
                     "or a task folder of a dataset");
  }
  std::map<std::string, RecordingFrame> by_stem;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    for (const char* tail : {"_rgb.png", "_rgb.jpg"})
      if (endsWith(name, tail)) {
        auto& f = by_stem[name.substr(0, name.size() - std::string(tail).size())];
        f.rgb = entry.path();
      }
  }
  for (auto& [stem, f] : by_stem) {
    f.stem = stem;
    f.depth = folder / (stem + "_depth.png");
    if (!fs::exists(f.depth, ec)) continue;
    if (fs::exists(folder / (stem + "_instances.png"), ec)) f.instances = folder / (stem + "_instances.png");
    if (fs::exists(folder / (stem + "_label.yaml"), ec)) f.label = folder / (stem + "_label.yaml");
    r.frames_.push_back(f);
  }
  if (r.frames_.empty())
    throw InputError(folder.string() + ": no frame; expected STEM_rgb.png (or .jpg) with STEM_depth.png beside it");
  return r;
}

const RecordingFrame& Recording::frame(const std::string& stem) const {
  for (const auto& f : frames_)
    if (f.stem == stem) return f;
  throw InputError(folder_.string() + ": no frame '" + stem + "'");
}

RgbdImage Recording::image(const std::string& stem) const {
  const RecordingFrame& f = frame(stem);
  const auto& k = camera_.intrinsics();
  const cv::Mat bgr = cv::imread(f.rgb.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw InputError(f.rgb.string() + ": cannot be read as a colour image");
  const cv::Mat mm = cv::imread(f.depth.string(), cv::IMREAD_UNCHANGED);
  if (mm.empty() || mm.type() != CV_16UC1) throw InputError(f.depth.string() + ": expected a 16-bit one-channel PNG (millimetres)");
  for (const auto& [path, m] : {std::pair{f.rgb, bgr}, std::pair{f.depth, mm}})
    if (m.cols != k.width || m.rows != k.height)
      throw InputError(path.string() + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + " pixels; the camera is " +
                       std::to_string(k.width) + "x" + std::to_string(k.height));
  RgbdImage img;
  cv::cvtColor(bgr, img.rgb, cv::COLOR_BGR2RGB);
  mm.convertTo(img.depth, CV_32FC1, 0.001);
  img.camera = camera_;
  return img;
}

cv::Mat Recording::instances(const std::string& stem) const {
  const RecordingFrame& f = frame(stem);
  if (!f.instances) return {};
  cv::Mat m = cv::imread(f.instances->string(), cv::IMREAD_UNCHANGED);
  if (m.type() != CV_8UC1) throw InputError(f.instances->string() + ": expected an 8-bit one-channel PNG");
  return m;
}

std::optional<dataset::ExampleData> Recording::labelled(const std::string& stem) const {
  const RecordingFrame& f = frame(stem);
  if (!in_dataset_ || !f.label || !f.instances) return std::nullopt;
  dataset::Example e;
  e.id = stem;
  e.rgb = f.rgb;
  e.depth = f.depth;
  e.instances = *f.instances;
  e.label = *f.label;
  e.good_grasps = folder_ / (stem + "_good_grasps.csv");
  return e.load(camera_);
}

}  // namespace fewgrasp::serve
