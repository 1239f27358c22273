// `fewgrasp dataset import`: Cornell and Jacquard scenes written as indiscriminate tasks of the
// fewgrasp format (dataset/import.h), staged and checked before they take the output's place.
#include "fewgrasp/dataset/import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/core/staged_folder.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/generator.h"
#include "format.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset {

bool parseImportFormat(const std::string& text, ImportFormat& format) {
  if (text == "cornell") format = ImportFormat::Cornell;
  else if (text == "jacquard") format = ImportFormat::Jacquard;
  else return false;
  return true;
}

std::string ImportSummary::describe() const {
  std::ostringstream s;
  s << scenes << " scenes of " << objects << " objects -> " << train_tasks << " train and " << test_tasks
    << " test1 tasks, " << grasps << " good grasps";
  const std::size_t dropped = outside + too_wide + off_object;
  if (dropped)
    s << "; not imported: " << outside << " grasps centred outside the image, " << too_wide
      << " wider than the format allows (200 px, or 87.5 mm at their depth), " << off_object << " off the object's mask";
  if (nan_rectangles) s << "; " << nan_rectangles << " rectangle(s) with NaN corners skipped";
  if (negative_files) s << "; " << negative_files << " cneg.txt file(s) (negative rectangles) not imported: the format has none";
  return s.str();
}

namespace {

/// One scene of the source, by its files.
struct SourceScene {
  std::string object_id, stem;
  fs::path rgb, depth, mask, grasps;  // mask empty: none (Cornell)
  bool depth_is_point_cloud = false;
};

fs::path requireFile(const fs::path& p, const fs::path& beside, const std::string& what) {
  if (!fs::is_regular_file(p))
    throw InputError(p.string() + ": missing; expected the " + what + " of " + beside.filename().string());
  return p;
}

std::vector<fs::path> filesMatching(const fs::path& root, const std::regex& pattern) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), pattern)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Cornell: <folder>/pcdNNNNr.png, pcdNNNNcpos.txt, depth from pcdNNNNd.tiff (GR-ConvNet's
// generated depth) when present, else the point cloud pcdNNNN.txt. One object per image: the
// raw download does not say which images show the same object.
std::vector<SourceScene> cornellScenes(const fs::path& root, ImportSummary& summary) {
  std::vector<SourceScene> out;
  std::map<std::string, fs::path> seen;
  for (const fs::path& pos : filesMatching(root, std::regex(R"(pcd\d+cpos\.txt)"))) {
    const std::string name = pos.filename().string();
    const std::string stem = name.substr(0, name.size() - std::string("cpos.txt").size());
    if (auto [it, fresh] = seen.emplace(stem, pos); !fresh)
      throw InputError(pos.string() + ": a second " + name + " (the first is " + it->second.string() +
                       "); expected each image name once");
    const fs::path dir = pos.parent_path();
    SourceScene s;
    s.object_id = stem;
    s.stem = stem;
    s.grasps = pos;
    s.rgb = requireFile(dir / (stem + "r.png"), pos, "RGB image");
    if (fs::is_regular_file(dir / (stem + "d.tiff"))) {
      s.depth = dir / (stem + "d.tiff");
    } else {
      s.depth = requireFile(dir / (stem + ".txt"), pos, "point cloud (or depth " + stem + "d.tiff)");
      s.depth_is_point_cloud = true;
    }
    if (fs::is_regular_file(dir / (stem + "cneg.txt"))) ++summary.negative_files;
    out.push_back(s);
  }
  if (out.empty()) throw InputError(root.string() + ": no pcdNNNNcpos.txt files; expected the Cornell grasp data set's folders");
  return out;
}

// Jacquard: <object>/<n>_<object>_RGB.png, _mask.png, _perfect_depth.tiff or _stereo_depth.tiff,
// _grasps.txt; the folder names the object, its scenes are views of it.
std::vector<SourceScene> jacquardScenes(const fs::path& root, bool stereo) {
  std::vector<SourceScene> out;
  for (const fs::path& g : filesMatching(root, std::regex(R"((\d+)_(.+)_grasps\.txt)"))) {
    const std::string name = g.filename().string();
    const std::string prefix = name.substr(0, name.size() - std::string("_grasps.txt").size());
    const fs::path dir = g.parent_path();
    SourceScene s;
    s.object_id = dir.filename().string();
    s.stem = "v" + prefix.substr(0, prefix.find('_'));
    s.grasps = g;
    s.rgb = requireFile(dir / (prefix + "_RGB.png"), g, "RGB image");
    s.mask = requireFile(dir / (prefix + "_mask.png"), g, "object mask");
    s.depth = requireFile(dir / (prefix + (stereo ? "_stereo_depth.tiff" : "_perfect_depth.tiff")), g, "depth image");
    out.push_back(s);
  }
  if (out.empty()) throw InputError(root.string() + ": no *_grasps.txt files; expected the Jacquard data set's object folders");
  return out;
}

cv::Mat readRgb(const fs::path& file) {
  cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR), rgb;
  if (bgr.empty()) throw InputError(file.string() + ": cannot be read as an image; expected an 8-bit colour PNG");
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Mat readDepthTiff(const fs::path& file, double unit_m, cv::Size size) {
  const cv::Mat raw = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw InputError(file.string() + ": cannot be read as an image; expected a one-channel depth TIFF");
  if (raw.channels() != 1)
    throw InputError(file.string() + ": has " + std::to_string(raw.channels()) + " channels; expected one (depth)");
  if (raw.size() != size)
    throw InputError(file.string() + ": is " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) +
                     "; expected the RGB image's " + std::to_string(size.width) + "x" + std::to_string(size.height));
  cv::Mat d;
  raw.convertTo(d, CV_32FC1, unit_m);
  // NaN, infinite and negative values are no reading (0 in the format).
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) {
      float& z = d.at<float>(v, u);
      if (!std::isfinite(z) || z < 0) z = 0;
    }
  return d;
}

CameraModel cameraFor(const ImportOptions& o, cv::Size size) {
  const double nominal = o.format == ImportFormat::Cornell ? 525.0 : double(size.width);
  PinholeIntrinsics k{o.fx.value_or(nominal), o.fy.value_or(o.fx.value_or(nominal)),
                      o.cx.value_or((size.width - 1) / 2.0), o.cy.value_or((size.height - 1) / 2.0), size.width, size.height};
  // Neither data set is calibrated to a robot: the camera frame stands for the robot frame.
  return CameraModel(k, Eigen::Isometry3d::Identity());
}

// Keeps the grasps `dataset check` accepts and counts the others by reason.
std::vector<GraspLabel> admissible(const std::vector<PlanarGrasp>& grasps, const cv::Mat& depth_m, const cv::Mat& mask,
                                   const CameraModel& camera, ImportSummary& summary) {
  std::vector<GraspLabel> out;
  const int W = mask.cols, H = mask.rows;
  for (const PlanarGrasp& g : grasps) {
    if (!(g.x >= 0 && g.y >= 0 && g.x <= W - 1 && g.y <= H - 1)) {
      ++summary.outside;
      continue;
    }
    const int u = int(std::lround(g.x)), v = int(std::lround(g.y));
    // As check reads it: the depth PNG's millimetres at the grasp pixel.
    const double z = std::round(depth_m.at<float>(v, u) * 1000.0) / 1000.0;
    if (!(g.width_px <= 200) || (z > 0 && camera.pixelsToMetres(g.width_px, z) > 0.0875)) {
      ++summary.too_wide;
      continue;
    }
    bool on = false;
    for (int dv = -1; dv <= 1 && !on; ++dv)
      for (int du = -1; du <= 1 && !on; ++du)
        on = mask.at<std::uint8_t>(std::clamp(v + dv, 0, H - 1), std::clamp(u + du, 0, W - 1)) != 0;
    if (!on) {
      ++summary.off_object;
      continue;
    }
    GraspLabel l;
    l.grasp = g;
    l.grasp.score = 0;
    l.part = "object";
    l.point = -1;
    out.push_back(l);
  }
  return out;
}

std::string taskName(std::size_t i, std::size_t n) {
  const int digits = std::max(3, int(std::to_string(n).size()));
  std::string s = std::to_string(i);
  return "task_" + std::string(std::size_t(std::max(0, digits - int(s.size()))), '0') + s;
}

}  // namespace

ImportSummary importDataset(const fs::path& source, const fs::path& out, const ImportOptions& o) {
  if (!fs::is_directory(source)) throw InputError(source.string() + ": not a folder; expected the data set's root folder");
  if (!(o.test_fraction >= 0 && o.test_fraction < 1))
    throw UsageError("test fraction " + std::to_string(o.test_fraction) + "; expected [0, 1)");
  if (!(o.validation_fraction >= 0 && o.validation_fraction < 1))
    throw UsageError("validation fraction " + std::to_string(o.validation_fraction) + "; expected [0, 1)");
  if (!(o.depth_unit_m > 0)) throw UsageError("depth unit " + std::to_string(o.depth_unit_m) + " m; expected > 0");
  ImportSummary summary;
  const std::vector<SourceScene> scenes =
      o.format == ImportFormat::Cornell ? cornellScenes(source, summary) : jacquardScenes(source, o.jacquard_stereo_depth);

  // Objects in a seeded order; the first test_fraction of them are the test pool, then the
  // validation share of the rest is held out.
  std::map<std::string, std::vector<const SourceScene*>> by_object;
  for (const SourceScene& s : scenes) by_object[s.object_id].push_back(&s);
  std::vector<std::string> objects;
  for (const auto& [id, list] : by_object) objects.push_back(id);
  Rng rng(o.seed);
  const auto order = rng.permutation(objects.size());
  const std::size_t n_test = std::size_t(std::lround(o.test_fraction * double(objects.size())));
  const std::size_t n_val = std::size_t(std::lround(o.validation_fraction * double(objects.size() - n_test)));
  std::map<std::string, int> role;  // 0 = training, 1 = held out, 2 = test
  for (std::size_t i = 0; i < order.size(); ++i)
    role[objects[order[i]]] = i < n_test ? 2 : (i < n_test + n_val ? 1 : 0);

  StagedFolder staged(out, StagedFolder::Replace::OnlyEmpty);
  const fs::path root = staged.path();
  const std::string family = o.format == ImportFormat::Cornell ? "cornell" : "jacquard";
  std::optional<CameraModel> camera;
  cv::Size size;
  std::size_t train_examples = 0, test_examples = 0, train_index = 0, test_index = 0;
  const std::size_t n_train_objects = objects.size() - n_test;
  Progress progress("import", scenes.size());
  std::size_t done = 0;
  std::ostringstream objects_yaml;
  objects_yaml << "format_version: " << kFormatVersion << "\nobjects:\n";
  for (const std::string& id : objects) {  // sorted: task numbers follow object names
    const bool test = role[id] == 2;
    const std::string split = test ? "test1" : "train";
    Task task;
    task.id = test ? taskName(test_index++, n_test) : taskName(train_index++, n_train_objects);
    task.split = split;
    std::vector<std::string> stems;
    for (const SourceScene* s : by_object[id]) {
      ExampleData e;
      e.id = s->stem;
      e.image.rgb = readRgb(s->rgb);
      if (!camera) {
        size = e.image.rgb.size();
        camera = cameraFor(o, size);
      } else if (e.image.rgb.size() != size) {
        throw InputError(s->rgb.string() + ": is " + std::to_string(e.image.rgb.cols) + "x" + std::to_string(e.image.rgb.rows) +
                         "; expected " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                         " as the first image (one size per dataset)");
      }
      e.image.camera = *camera;
      e.image.depth = s->depth_is_point_cloud ? readCornellPointCloud(s->depth, size) : readDepthTiff(s->depth, o.depth_unit_m, size);
      cv::Mat mask(size, CV_8UC1, cv::Scalar(255));  // Cornell: no masks, the object is the whole picture
      if (!s->mask.empty()) {
        const cv::Mat m = cv::imread(s->mask.string(), cv::IMREAD_GRAYSCALE);
        if (m.empty() || m.size() != size)
          throw InputError(s->mask.string() + ": cannot be read as a mask of " + std::to_string(size.width) + "x" +
                           std::to_string(size.height) + "; expected an 8-bit image, non-zero on the object");
        mask = m != 0;
        if (cv::countNonZero(mask) == 0) throw InputError(s->mask.string() + ": is empty; expected the object's pixels non-zero");
      }
      const std::vector<PlanarGrasp> raw =
          o.format == ImportFormat::Cornell ? readCornellRectangles(s->grasps, &summary.nan_rectangles) : readJacquardGrasps(s->grasps);
      ObjectLabel ob;
      ob.object_id = id;
      ob.family = family;
      ob.branch = -1;
      ob.instance = 1;
      ob.mask = mask;
      ob.good_grasps = admissible(raw, e.image.depth, mask, *camera, summary);
      summary.grasps += ob.good_grasps.size();
      e.objects.push_back(std::move(ob));
      writeExample(e, root / split / task.id, s->stem);
      stems.push_back(s->stem);
      ++summary.scenes;
      progress.update(++done);
    }
    const std::vector<std::string> none;
    if (test) {
      writeTextAtomically(root / split / task.id / detail::kTaskFile, detail::taskYaml(task, none, stems, none, none));
      ++summary.test_tasks;
      test_examples += stems.size();
    } else {
      const bool held = role[id] == 1;
      writeTextAtomically(root / split / task.id / detail::kTaskFile,
                          detail::taskYaml(task, none, held ? stems : none, held ? none : stems, held ? stems : none));
      ++summary.train_tasks;
      train_examples += stems.size();
    }
    objects_yaml << "  - {id: " << id << ", family: " << family << ", pool: " << (test ? "test" : "train") << "}\n";
  }
  progress.finish();
  summary.objects = objects.size();
  writeTextAtomically(root / detail::kObjectsFile, objects_yaml.str());
  DatasetInfo info;
  info.name = o.name.empty() ? fs::absolute(source).lexically_normal().filename().string() : o.name;
  // A plain YAML scalar: letters, digits and _ . - only.
  for (char& ch : info.name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '.' && ch != '-') ch = '_';
  if (info.name.empty()) info.name = family;
  info.generator = "fewgrasp dataset import --format " + family;
  info.seed = o.seed;
  info.camera = *camera;
  std::vector<detail::SplitCount> counts;
  if (summary.train_tasks) counts.push_back({"train", summary.train_tasks, train_examples});
  if (summary.test_tasks) counts.push_back({"test1", summary.test_tasks, test_examples});
  writeTextAtomically(root / detail::kDatasetFile, detail::datasetYaml(info, counts));

  // The output must be what `dataset check` accepts; otherwise nothing takes its place.
  const CheckReport report = check(root, false);
  if (!report.ok())
    throw InputError(source.string() + ": the converted dataset has " + std::to_string(report.problems.size()) +
                     " problem(s), first: " + report.problems.front().format());
  staged.commit();
  return summary;
}

}  // namespace fewgrasp::dataset
