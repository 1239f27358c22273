#include "fewgrasp/dataset/check.h"


#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/input_file.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/world/world_config.h"
#include "format.h"
#include "png_header.h"
#include "yaml_read.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset {

std::string CheckProblem::format() const {
  std::string s = file.string();
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + message;
}

namespace {

// The pool whose objects a split's tasks must use ("" for a split the format does not know,
// which the split listing reports on its own).
std::string expectedPool(const std::string& split) {
  try {
    return world::toString(world::splitPool(split));
  } catch (const InputError&) {
    return "";
  }
}

class Checker {
 public:
  explicit Checker(CheckReport& r) : r_(r) {}
  void add(const fs::path& f, const std::string& msg, int line = 0) { r_.problems.push_back({f, line, msg}); }
  void addAll(const YamlConfig& cfg) {
    for (const auto& d : cfg.problems()) add(d.file, (d.key.empty() ? "" : d.key + ": ") + d.message, d.line);
  }
  // Loads a YAML file, reporting a missing file or a syntax error; nullopt if unusable.
  std::optional<YamlConfig> load(const fs::path& f) {
    if (!fs::exists(f)) {
      add(f, "file is missing");
      return std::nullopt;
    }
    try {
      return YamlConfig::parse(readTextFile(f), f);
    } catch (const ValidationError& e) {
      for (const auto& d : e.diagnostics()) add(d.file, d.message, d.line);
    } catch (const InputError& e) {
      add(f, e.what());
    }
    return std::nullopt;
  }

 private:
  CheckReport& r_;
};

cv::Mat readImage(Checker& c, const fs::path& f, int type, const char* what, const PinholeIntrinsics& k) {
  if (!fs::exists(f)) {
    c.add(f, "file is missing");
    return {};
  }
  // The size is read from the header first: decoding a huge image would allocate gigabytes.
  const auto size = detail::readPngSize(f);
  if (!size) {
    c.add(f, "not a PNG (no PNG signature and IHDR header)");
    return {};
  }
  if (size->width != k.width || size->height != k.height) {
    c.add(f, "image is " + std::to_string(size->width) + "x" + std::to_string(size->height) + "; expected the camera's " +
                 std::to_string(k.width) + "x" + std::to_string(k.height));
    return {};
  }
  cv::Mat m = cv::imread(f.string(), cv::IMREAD_UNCHANGED);
  if (m.empty()) {
    c.add(f, "cannot read the image (not a PNG or damaged)");
    return {};
  }
  if (m.type() != type) {
    c.add(f, std::string("image type has ") + std::to_string(m.channels()) + " channel(s) of OpenCV depth " +
                 std::to_string(m.depth()) + "; expected " + what);
    return {};
  }
  if (m.cols != k.width || m.rows != k.height) {
    c.add(f, "image is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + "; expected the camera's " +
                 std::to_string(k.width) + "x" + std::to_string(k.height));
    return {};
  }
  return m;
}

void checkGrasp(Checker& c, const fs::path& f, const std::string& where, const GraspLabel& g, const cv::Mat& inst,
                int instance, bool on_object, const CameraModel* camera, const cv::Mat& depth, int line = 0) {
  // The camera's size, not the instance map's: a missing or refused map is empty (0x0), and
  // every grasp would be reported outside it.
  const int W = camera ? camera->intrinsics().width : inst.cols, H = camera ? camera->intrinsics().height : inst.rows;
  const auto& p = g.grasp;
  if (!(p.x >= 0 && p.y >= 0 && p.x <= W - 1 && p.y <= H - 1)) {
    c.add(f, where + ": grasp at (" + detail::num(p.x, 2) + ", " + detail::num(p.y, 2) + ") is outside the " +
                 std::to_string(W) + "x" + std::to_string(H) + " image", line);
    return;
  }
  if (!(p.angle_deg >= 0 && p.angle_deg < 180))
    c.add(f, where + ": angle " + detail::num(p.angle_deg, 2) + " is out of range; expected [0, 180) degrees", line);
  if (!(p.width_px > 0 && p.width_px <= 200))
    c.add(f, where + ": width " + detail::num(p.width_px, 2) + " px is out of range; expected (0, 200] px", line);
  else if (camera && !depth.empty()) {
    // The opening must fit the gripper's 85 mm stroke at the depth where the grasp is.
    const float z = depth.at<std::uint16_t>(int(std::lround(p.y)), int(std::lround(p.x))) * float(detail::kDepthUnitM);
    if (z > 0) {
      const double w_m = camera->pixelsToMetres(p.width_px, z);
      if (w_m > 0.0875)
        c.add(f, where + ": width " + detail::num(p.width_px, 2) + " px is " + detail::num(w_m * 1000, 1) +
                     " mm at depth " + detail::num(z, 3) + " m; expected at most 87.5 mm (the 85 mm gripper stroke plus 2.5 mm for "
                     "depth and pixel rounding)", line);
    }
  }
  if (g.second_point_px) {
    const auto& q = *g.second_point_px;
    if (!(q.x() >= 0 && q.y() >= 0 && q.x() <= W - 1 && q.y() <= H - 1))
      c.add(f, where + ": p2 (" + detail::num(q.x(), 2) + ", " + detail::num(q.y(), 2) + ") is outside the image", line);
  }
  if (on_object && !inst.empty()) {
    // On the object: the instance map shows it at the grasp pixel or right next to it.
    bool hit = false;
    const int u = int(std::lround(p.x)), v = int(std::lround(p.y));
    for (int dv = -1; dv <= 1 && !hit; ++dv)
      for (int du = -1; du <= 1 && !hit; ++du) {
        const int uu = std::clamp(u + du, 0, W - 1), vv = std::clamp(v + dv, 0, H - 1);
        hit = inst.at<std::uint8_t>(vv, uu) == instance;
      }
    if (!hit)
      c.add(f, where + ": grasp at (" + detail::num(p.x, 2) + ", " + detail::num(p.y, 2) +
                   ") is off its object (instance " + std::to_string(instance) + " is not there)", line);
  }
}

}  // namespace

CheckReport check(const fs::path& dir, bool progress) {
  CheckOptions o;
  o.progress = progress;
  return check(dir, o);
}

void requireValid(const fs::path& dir, const CheckOptions& options, const std::string& what) {
  const CheckReport r = check(dir, options);
  if (r.ok()) return;
  throw InputError(dir.string() + ": dataset check found " + std::to_string(r.problems.size()) + " problem" +
                   (r.problems.size() == 1 ? "" : "s") + " in the tasks " + what + " would score, so its figures could be " +
                   "wrong; the first: " + r.problems.front().format() + " (run 'fewgrasp dataset check " + dir.string() +
                   "' for all)");
}

CheckReport check(const fs::path& dir, const CheckOptions& options) {
  const bool progress = options.progress;
  CheckReport report;
  Checker c(report);
  if (!fs::is_directory(dir)) {
    c.add(dir, "not a directory; expected a dataset folder");
    return report;
  }
  DatasetInfo info;
  std::vector<detail::SplitCount> counts;
  const fs::path infoFile = dir / detail::kDatasetFile;
  bool cameraOk = false;
  if (auto cfg = c.load(infoFile)) {
    detail::readDatasetInfo(*cfg, info, counts);
    c.addAll(*cfg);
    cameraOk = info.camera.intrinsics().width > 0;
  }
  std::map<std::string, std::string> pools;  // object id -> pool
  const fs::path objectsFile = dir / detail::kObjectsFile;
  if (auto cfg = c.load(objectsFile)) {
    std::vector<ObjectInfo> objs;
    detail::readObjects(*cfg, objs);
    c.addAll(*cfg);
    for (const auto& o : objs) {
      if (pools.count(o.id)) c.add(objectsFile, "object id '" + o.id + "' appears twice; expected unique ids");
      pools[o.id] = o.pool;
    }
  }
  if (!cameraOk) return report;

  // Gather tasks first so that Progress knows the total.
  struct Pending {
    Task task;
  };
  std::vector<Pending> tasks;
  for (const auto& sc : counts) {
    if (!options.splits.empty() && std::find(options.splits.begin(), options.splits.end(), sc.name) == options.splits.end())
      continue;
    const fs::path splitDir = dir / sc.name;
    if (!fs::is_directory(splitDir)) {
      c.add(splitDir, "split folder is missing (listed in dataset.yaml)");
      continue;
    }
    std::vector<fs::path> taskDirs;
    for (const auto& e : fs::directory_iterator(splitDir)) {
      if (e.is_directory()) taskDirs.push_back(e.path());
      else c.add(e.path(), "unexpected file in a split folder; expected task folders only");
    }
    std::sort(taskDirs.begin(), taskDirs.end());
    if (taskDirs.size() != sc.tasks)
      c.add(infoFile, "splits." + sc.name + ".tasks = " + std::to_string(sc.tasks) + " but the folder holds " +
                          std::to_string(taskDirs.size()) + " tasks");
    std::size_t examples = 0;
    // Only the first max_tasks tasks (as eval and compare take them) when limited.
    const bool limited = options.max_tasks_per_split > 0 && taskDirs.size() > options.max_tasks_per_split;
    if (limited) taskDirs.resize(options.max_tasks_per_split);
    for (const auto& td : taskDirs) {
      auto cfg = c.load(td / detail::kTaskFile);
      if (!cfg) continue;
      Task t;
      detail::readTask(*cfg, td, sc.name, t);
      c.addAll(*cfg);
      const fs::path tf = td / detail::kTaskFile;
      const std::string wantPool = expectedPool(sc.name);
      // An indiscriminate task (targets: []) has no targets to check and needs no support.
      const bool indiscriminate = t.targets[0].empty() && t.targets[1].empty();
      for (int b = 0; b < 2 && !indiscriminate; ++b) {
        auto it = pools.find(t.targets[b]);
        if (it == pools.end()) c.add(tf, "targets[" + std::to_string(b) + "].object '" + t.targets[b] + "' is not in objects.yaml");
        else if (it->second != wantPool)
          c.add(tf, "targets[" + std::to_string(b) + "].object '" + t.targets[b] + "' is a " + it->second +
                        " object in split '" + sc.name + "'; expected a " + wantPool + " object");
      }
      if (!indiscriminate && t.targets[0] == t.targets[1])
        c.add(tf, "targets: o1 and o2 are the same object '" + t.targets[0] + "'");
      if (!indiscriminate && t.support.empty()) c.add(tf, "examples.support is empty; expected at least one support example");
      std::set<std::string> stems;
      for (const auto* list : {&t.support, &t.query, &t.training, &t.held_out})
        for (const auto& e : *list) stems.insert(e.id);
      examples += t.training.empty() ? stems.size() : t.training.size() + t.held_out.size();
      tasks.push_back({std::move(t)});
    }
    if (!limited && examples != sc.examples)
      c.add(infoFile, "splits." + sc.name + ".examples = " + std::to_string(sc.examples) + " but the tasks list " +
                          std::to_string(examples));
  }
  std::size_t total = 0;
  for (const auto& p : tasks) {
    std::set<std::string> s;
    for (const auto* list : {&p.task.support, &p.task.query, &p.task.training, &p.task.held_out})
      for (const auto& e : *list) s.insert(e.id);
    total += s.size();
  }
  Progress prog("dataset check", total);
  std::size_t done = 0;
  const auto& k = info.camera.intrinsics();
  for (const auto& p : tasks) {
    const Task& t = p.task;
    report.tasks++;
    std::set<std::string> seen;
    const std::string wantPool = expectedPool(t.split);
    for (const auto* list : {&t.support, &t.query, &t.training, &t.held_out}) {
      for (const auto& e : *list) {
        if (!seen.insert(e.id).second) continue;
        report.examples++;
        cv::Mat rgb = readImage(c, e.rgb, CV_8UC3, "8-bit RGB", k);
        cv::Mat depth = readImage(c, e.depth, CV_16UC1, "16-bit one channel (mm)", k);
        cv::Mat inst = readImage(c, e.instances, CV_8UC1, "8-bit one channel", k);
        if (!depth.empty() && std::size_t(cv::countNonZero(depth)) < depth.total() / 2)
          c.add(e.depth, "more than half of the pixels have no depth reading (0)");
        if (auto cfg = c.load(e.label)) {
          ExampleData d;
          detail::readLabel(*cfg, d);
          c.addAll(*cfg);
          std::vector<std::vector<int>> good_lines;  // CSV line of each good grasp, for the messages
          if (fs::exists(e.good_grasps))
            for (const auto& p : detail::readGoodGrasps(e.good_grasps, d, &good_lines)) c.add(p.file, p.message, p.line);
          const std::string stem = e.id.substr(e.id.rfind('/') + 1);
          if (d.id != stem) c.add(e.label, "id: value '" + d.id + "' differs from the file's example id '" + stem + "'");
          std::set<int> instances;
          for (std::size_t oi = 0; oi < d.objects.size(); ++oi) {
            const auto& o = d.objects[oi];
            const std::string where = "objects[" + std::to_string(oi) + "] (" + o.object_id + ")";
            if (!instances.insert(o.instance).second) c.add(e.label, where + ": instance " + std::to_string(o.instance) + " used twice");
            auto it = pools.find(o.object_id);
            if (it == pools.end()) c.add(e.label, where + ": object is not in objects.yaml");
            else if (it->second != wantPool)
              c.add(e.label, where + ": a " + it->second + " object in a " + t.split + " scene; expected only " + wantPool + " objects");
            if (!inst.empty() && cv::countNonZero(inst == o.instance) == 0)
              c.add(e.instances, where + ": instance " + std::to_string(o.instance) + " does not appear (empty mask)");
            // readLabel reports a branch outside -1..1; never index the two targets with one.
            if (o.branch >= 0 && o.branch < int(t.targets.size()) && o.object_id != t.targets[std::size_t(o.branch)])
              c.add(e.label, where + ": branch " + std::to_string(o.branch) + " but the task's target is '" + t.targets[std::size_t(o.branch)] + "'");
            for (std::size_t gi = 0; gi < o.grasps.size(); ++gi)
              checkGrasp(c, e.label, where + ".grasps[" + std::to_string(gi) + "]", o.grasps[gi], inst, o.instance, false, &info.camera, depth);
            for (std::size_t gi = 0; gi < o.target_grasps.size(); ++gi)
              checkGrasp(c, e.label, where + ".target_grasps[" + std::to_string(gi) + "]", o.target_grasps[gi], inst,
                         o.instance, true, &info.camera, depth);
            for (std::size_t gi = 0; gi < o.good_grasps.size(); ++gi)
              checkGrasp(c, e.good_grasps, "good grasp of " + o.object_id, o.good_grasps[gi], inst, o.instance, true,
                         &info.camera, depth, good_lines[oi][gi]);
          }
          for (int b = 0; b < 2 && !(t.targets[0].empty() && t.targets[1].empty()); ++b)
            if (!d.target(b)) c.add(e.label, "objects: no object with branch " + std::to_string(b) + "; expected o1 and o2 in every example");
        }
        ++done;
        if (progress) prog.update(done);
      }
    }
  }
  if (progress) prog.finish();
  return report;
}

}  // namespace fewgrasp::dataset
