#include "fewgrasp/dataset/dataset.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/input_file.h"
#include "format.h"
#include "png_header.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset {

const ObjectLabel* ExampleData::target(int branch) const {
  for (const auto& o : objects)
    if (o.branch == branch) return &o;
  return nullptr;
}

ObjectLabel* ExampleData::target(int branch) {
  for (auto& o : objects)
    if (o.branch == branch) return &o;
  return nullptr;
}

std::vector<std::string> ExampleData::distractorIds() const {
  std::vector<std::string> out;
  for (const auto& o : objects)
    if (o.branch < 0) out.push_back(o.object_id);
  return out;
}

std::optional<DemonstratedGrasp> ExampleData::demonstration(int branch) const {
  const ObjectLabel* t = target(branch);
  if (!t || t->target_grasps.empty()) return std::nullopt;
  DemonstratedGrasp d;
  d.grasp = t->target_grasps.front().grasp;
  d.pose_known = true;
  d.mask = t->mask;
  d.second_point_px = t->target_grasps.front().second_point_px;
  return d;
}

SupportExample ExampleData::toSupportExample() const {
  SupportExample s;
  s.image = image;
  s.targets = {demonstration(0), demonstration(1)};
  return s;
}

namespace {

cv::Mat readPng(const fs::path& file, int flags, const PinholeIntrinsics& k) {
  if (!fs::exists(file)) throw InputError(file.string() + ": file is missing");
  // The size is read from the header first: decoding a huge image would allocate gigabytes.
  const auto size = detail::readPngSize(file);
  if (!size) throw InputError(file.string() + ": not a PNG (no PNG signature and IHDR header)");
  if (size->width != k.width || size->height != k.height)
    throw InputError(file.string() + ": image is " + std::to_string(size->width) + "x" + std::to_string(size->height) +
                     "; expected the camera's " + std::to_string(k.width) + "x" + std::to_string(k.height));
  cv::Mat m = cv::imread(file.string(), flags);
  if (m.empty()) throw InputError(file.string() + ": cannot read the image (not a PNG or damaged)");
  return m;
}

}  // namespace

ExampleData Example::load(const CameraModel& camera) const {
  ExampleData out;
  const auto& k = camera.intrinsics();
  cv::Mat bgr = readPng(rgb, cv::IMREAD_UNCHANGED, k);
  if (bgr.type() != CV_8UC3)
    throw InputError(rgb.string() + ": expected an 8-bit RGB PNG, got " + std::to_string(bgr.channels()) +
                     " channel(s) of depth " + std::to_string(bgr.depth()));
  cv::cvtColor(bgr, out.image.rgb, cv::COLOR_BGR2RGB);
  cv::Mat d16 = readPng(depth, cv::IMREAD_UNCHANGED, k);
  if (d16.type() != CV_16UC1) throw InputError(depth.string() + ": expected a 16-bit one-channel PNG (millimetres)");
  d16.convertTo(out.image.depth, CV_32FC1, detail::kDepthUnitM);
  cv::Mat inst = readPng(instances, cv::IMREAD_UNCHANGED, k);
  if (inst.type() != CV_8UC1) throw InputError(instances.string() + ": expected an 8-bit one-channel PNG");
  for (const auto& [file, m] : {std::pair<const fs::path&, const cv::Mat&>{rgb, out.image.rgb}, {depth, d16}, {instances, inst}}) {
    if (m.cols != k.width || m.rows != k.height)
      throw InputError(file.string() + ": image is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                       "; expected the camera's " + std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  out.image.camera = camera;
  YamlConfig cfg = YamlConfig::parse(readTextFile(label), label);
  detail::readLabel(cfg, out);
  cfg.throwIfProblems();
  if (fs::exists(good_grasps)) {
    const auto problems = detail::readGoodGrasps(good_grasps, out);
    if (!problems.empty())
      throw InputError(problems.front().format() +
                       (problems.size() > 1 ? " (and " + std::to_string(problems.size() - 1) + " more problems)" : ""));
  }
  for (auto& o : out.objects) {
    o.mask = inst == o.instance;
  }
  return out;
}

SupportSet Task::supportSet(int shots, const CameraModel& camera) const {
  if (shots < 1 || shots > int(support.size()))
    throw UsageError("task " + split + "/" + id + ": asked for " + std::to_string(shots) + " shots; it has " +
                     std::to_string(support.size()) + " support examples");
  SupportSet s;
  s.task_id = split + "/" + id;
  for (int i = 0; i < shots; ++i) s.examples.push_back(support[std::size_t(i)].load(camera).toSupportExample());
  return s;
}

Dataset Dataset::open(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a dataset folder (no such directory)");
  Dataset d;
  d.root_ = dir;
  const fs::path infoFile = dir / detail::kDatasetFile;
  if (!fs::exists(infoFile)) throw InputError(infoFile.string() + ": file is missing; is " + dir.string() + " a dataset folder?");
  std::vector<detail::SplitCount> counts;
  {
    YamlConfig cfg = YamlConfig::load(infoFile);
    detail::readDatasetInfo(cfg, d.info_, counts);
    cfg.throwIfProblems();
  }
  {
    YamlConfig cfg = YamlConfig::load(dir / detail::kObjectsFile);
    detail::readObjects(cfg, d.objects_);
    cfg.throwIfProblems();
  }
  for (const auto& c : counts) {
    std::vector<Task> tasks;
    const fs::path splitDir = dir / c.name;
    if (!fs::is_directory(splitDir)) throw InputError(splitDir.string() + ": split folder is missing (listed in dataset.yaml)");
    std::vector<fs::path> taskDirs;
    for (const auto& e : fs::directory_iterator(splitDir))
      if (e.is_directory()) taskDirs.push_back(e.path());
    std::sort(taskDirs.begin(), taskDirs.end());
    for (const auto& td : taskDirs) {
      YamlConfig cfg = YamlConfig::load(td / detail::kTaskFile);
      Task t;
      detail::readTask(cfg, td, c.name, t);
      cfg.throwIfProblems();
      tasks.push_back(std::move(t));
    }
    if (tasks.size() != c.tasks)
      throw InputError(infoFile.string() + ": splits." + c.name + ".tasks = " + std::to_string(c.tasks) + " but " +
                       splitDir.string() + " holds " + std::to_string(tasks.size()) + " task folders");
    d.splits_[c.name] = std::move(tasks);
  }
  return d;
}

std::vector<std::string> Dataset::splits() const {
  std::vector<std::string> out;
  for (const char* s : kSplits)
    if (splits_.count(s)) out.push_back(s);
  return out;
}

bool Dataset::hasSplit(const std::string& s) const { return splits_.count(s) > 0; }

const std::vector<Task>& Dataset::tasks(const std::string& split) const {
  auto it = splits_.find(split);
  if (it == splits_.end()) {
    std::string names;
    for (const auto& s : splits()) names += (names.empty() ? "" : ", ") + s;
    throw UsageError("dataset " + root_.string() + " has no split '" + split + "'; it has: " + names);
  }
  return it->second;
}

const Task& Dataset::task(const std::string& split, const std::string& id) const {
  for (const auto& t : tasks(split))
    if (t.id == id) return t;
  throw UsageError("dataset " + root_.string() + ": split '" + split + "' has no task '" + id + "'");
}

const ObjectInfo* Dataset::object(const std::string& id) const {
  for (const auto& o : objects_)
    if (o.id == id) return &o;
  return nullptr;
}

}  // namespace fewgrasp::dataset
