// The Demonstrate page's API: browse the served folders, read frames, upload, save support sets.
#include <fstream>

#include <unistd.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/serve/demonstration.h"
#include "fewgrasp/serve/image_upload.h"
#include "fewgrasp/serve/recording.h"
#include "server_state.h"

namespace fs = std::filesystem;

namespace fewgrasp::serve::detail {
namespace {

constexpr double kStrokeM = 0.085;  // the gripper's full opening (docs/dataset-format.md)

Json cameraJson(const CameraModel& c) {
  const auto& k = c.intrinsics();
  return {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}};
}

// A folder's listing, and its frames when it is a recording.
Json listing(const ServerState& s, std::size_t root, const std::string& rel) {
  const fs::path dir = s.paths.resolveForReading(root, rel);
  if (!fs::is_directory(dir)) throw InputError("path '" + rel + "' is not a folder");
  Json entries = Json::array();
  std::vector<fs::directory_entry> sorted(fs::directory_iterator(dir), fs::directory_iterator{});
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
  for (const auto& e : sorted) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec;
    entries.push_back({{"name", name}, {"dir", e.is_directory(ec)}, {"dataset", fs::exists(e.path() / "dataset.yaml", ec)}});
  }
  Json out = {{"root", root}, {"path", rel}, {"entries", entries}, {"dataset", fs::exists(dir / "dataset.yaml")}};
  try {
    const Recording r = Recording::open(dir);
    Json frames = Json::array();
    for (const auto& f : r.frames())
      frames.push_back({{"stem", f.stem}, {"rgb", fs::relative(f.rgb, s.paths.readRoots()[root]).string()},
                        {"instances", bool(f.instances)}, {"label", bool(f.label)}});
    out["recording"] = {{"camera", cameraJson(r.camera())}, {"in_dataset", r.inDataset()}, {"frames", frames}};
  } catch (const InputError& e) {
    out["recording"] = nullptr;
    out["not_recording"] = e.what();
  }
  return out;
}

ClickedGrasp graspOf(const Json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected an object with x, y, angle, width");
  ClickedGrasp g;
  g.x = field<double>(j, "x", where);
  g.y = field<double>(j, "y", where);
  g.angle_deg = field<double>(j, "angle", where);
  g.width_px = field<double>(j, "width", where);
  if (!(g.angle_deg >= 0 && g.angle_deg < 180)) throw InputError(where + ": angle " + std::to_string(g.angle_deg) + "; expected [0, 180) degrees");
  if (!(g.width_px > 0 && g.width_px <= 200)) throw InputError(where + ": width " + std::to_string(g.width_px) + "; expected (0, 200] pixels");
  if (const auto p2 = j.find("p2"); p2 != j.end() && !p2->is_null()) {
    if (!p2->is_array() || p2->size() != 2 || !(*p2)[0].is_number() || !(*p2)[1].is_number())
      throw InputError(where + ": p2 = " + p2->dump() + "; expected [x, y]");
    g.p2 = Eigen::Vector2d((*p2)[0].get<double>(), (*p2)[1].get<double>());
  }
  return g;
}

Demonstration demonstrationOf(const Json& j) {
  Demonstration d;
  d.name = field<std::string>(j, "name", "support set");
  if (j.contains("split")) d.split = field<std::string>(j, "split", "support set");
  if (j.contains("clutter")) {
    const std::string c = field<std::string>(j, "clutter", "support set");
    if (!dataset::parseClutter(c, d.clutter)) throw InputError("support set: clutter '" + c + "'; expected N, C or D");
  }
  const Json targets = field<Json>(j, "targets", "support set");
  if (!targets.is_array() || targets.size() != 2) throw InputError("support set: targets; expected a list of two (o1, o2)");
  for (int b = 0; b < 2; ++b) {
    const std::string where = "support set: targets[" + std::to_string(b) + "]";
    d.targets[b].object_id = field<std::string>(targets[b], "object", where);
    d.targets[b].family = field<std::string>(targets[b], "family", where);
    if (targets[b].contains("part")) d.targets[b].part = field<std::string>(targets[b], "part", where);
    if (targets[b].contains("point")) d.targets[b].point = field<int>(targets[b], "point", where);
  }
  const Json shots = field<Json>(j, "shots", "support set");
  if (!shots.is_array() || shots.empty()) throw InputError("support set: shots; expected a list of at least one demonstrated frame");
  if (shots.size() > 5) throw InputError("support set: " + std::to_string(shots.size()) + " shots; expected at most 5 (k-shot, k = 1..5)");
  for (std::size_t i = 0; i < shots.size(); ++i) {
    const std::string where = "support set: shots[" + std::to_string(i) + "]";
    ShotClicks c;
    c.stem = field<std::string>(shots[i], "stem", where);
    c.targets[0] = graspOf(field<Json>(shots[i], "o1", where), where + ".o1");
    c.targets[1] = graspOf(field<Json>(shots[i], "o2", where), where + ".o2");
    d.shots.push_back(c);
  }
  return d;
}

// Problems found in a staged folder, named as they will be once it is in place.
Json problemsJson(const dataset::CheckReport& report, const fs::path& staged, const std::string& name) {
  Json out = Json::array();
  for (const auto& p : report.problems) {
    std::string line = p.format();
    for (std::size_t at; (at = line.find(staged.string())) != std::string::npos;) line.replace(at, staged.string().size(), name);
    out.push_back(line);
  }
  return out;
}

}  // namespace

void addDemonstrateRoutes(ServerState& s) {
  auto& http = s.http;
  http.Get("/api/config", [&s](const httplib::Request&, httplib::Response& res) {
    guarded(res, [&] {
      Json roots = Json::array();
      for (std::size_t i = 0; i < s.paths.readRoots().size(); ++i)
        roots.push_back({{"index", i}, {"path", s.paths.readRoots()[i].string()}, {"writable", i + 1 == s.paths.readRoots().size()}});
      Json policies = Json::array();
      for (const auto& p : s.policies) policies.push_back({{"label", p.label}, {"plugin", p.policy.plugin}, {"decoder", p.decoder.plugin}});
      replyJson(res, {{"roots", roots}, {"out", s.paths.readRoots().size() - 1}, {"policies", policies},
                      {"max_body_bytes", s.options.max_body_bytes}, {"stroke_m", kStrokeM}});
    });
  });

  http.Get("/api/list", [&s](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] { replyJson(res, listing(s, indexParam(req, "root"), req.has_param("path") ? req.get_param_value("path") : "")); });
  });

  // An image file of a served folder, unchanged (full resolution).
  http.Get("/api/file", [&s](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const std::string rel = param(req, "path");
      const fs::path file = s.paths.resolveForReading(indexParam(req, "root"), rel);
      const std::string ext = file.extension().string();
      if (!fs::is_regular_file(file) || (ext != ".png" && ext != ".jpg"))
        throw InputError("path '" + rel + "' refused: only PNG and JPEG files are served");
      res.set_content(readTextFile(file), ext == ".png" ? "image/png" : "image/jpeg");
    });
  });

  // What lies at a pixel of a frame: its depth, the widest opening there, the labelled object.
  http.Get("/api/probe", [&s](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const Recording r = Recording::open(s.paths.resolveForReading(indexParam(req, "root"), param(req, "path")));
      const std::string stem = param(req, "stem");
      const double x = numberParam(req, "x"), y = numberParam(req, "y");
      const RgbdImage img = r.image(stem);
      if (x < 0 || y < 0 || x > img.width() - 1 || y > img.height() - 1) throw InputError("probe: pixel outside the image");
      const double depth = img.depthAt(x, y);
      Json out = {{"depth_m", depth}, {"max_width_px", depth > 0 ? std::min(200.0, r.camera().metresToPixels(kStrokeM, depth)) : 200.0},
                  {"px_per_m", depth > 0 ? r.camera().metresToPixels(1.0, depth) : 0.0}, {"object", nullptr}};
      if (const auto ex = r.labelled(stem))
        for (const auto& o : ex->objects)
          if (o.mask.at<std::uint8_t>(int(std::lround(y)), int(std::lround(x))))
            out["object"] = {{"id", o.object_id}, {"family", o.family}, {"branch", o.branch},
                             {"part", o.target_grasps.empty() ? "" : o.target_grasps.front().part}};
      replyJson(res, out);
    });
  });

  // One file into a recording folder under --out/recordings/FOLDER, checked first.
  http.Post("/api/upload", [&s](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const std::string folder = param(req, "folder"), name = param(req, "file");
      if (!dataset::isPlainIdentifier(folder)) throw InputError("upload: folder '" + folder + "' is not a plain name (letters, digits, '_', '-', '.')");
      const UploadRole role = uploadRoleOf(name);
      const std::lock_guard<std::mutex> lock(s.write_mutex);
      const fs::path target = s.paths.resolveForWriting("recordings/" + folder + "/" + name);
      if (role == UploadRole::Camera) {
        if (req.body.size() > 65536) throw InputError("upload 'camera.yaml' refused: over 64 KiB");
        (void)parseCamera(req.body, name);
        writeTextAtomically(target, req.body);
      } else {
        UploadLimits limits;
        limits.max_bytes = s.options.max_body_bytes;
        (void)checkImageUpload(req.body, name, role, limits);
        writeTextAtomically(target, req.body);  // the bytes as sent: they decoded as the right kind of image
      }
      replyJson(res, {{"saved", "recordings/" + folder + "/" + name}, {"root", s.paths.readRoots().size() - 1}});
    });
  });

  // Saves a demonstration as a one-task dataset, kept only if `dataset check` accepts it.
  http.Post("/api/support", [&s](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const Json body = jsonBody(req);
      const Json source = field<Json>(body, "source", "support set");
      const Recording r = Recording::open(s.paths.resolveForReading(field<std::size_t>(source, "root", "support set: source"),
                                                                    field<std::string>(source, "path", "support set: source")));
      const Demonstration demo = demonstrationOf(body);
      if (!dataset::isPlainIdentifier(demo.name))
        throw InputError("support set: name '" + demo.name + "' is not a plain name (letters, digits, '_', '-', '.')");
      const std::lock_guard<std::mutex> lock(s.write_mutex);
      const fs::path final_dir = s.paths.resolveForWriting(demo.name);
      if (fs::exists(final_dir)) throw InputError("support set: '" + demo.name + "' already exists in the output folder; choose another name");
      const dataset::SupportDatasetSpec spec = supportSpecOf(demo, r);
      const fs::path staged = s.paths.resolveForWriting("." + demo.name + ".checking-" + std::to_string(::getpid()));
      fs::remove_all(staged);
      try {
        dataset::writeSupportDataset(spec, staged);
        const dataset::CheckReport report = dataset::check(staged);
        if (!report.ok()) {
          fs::remove_all(staged);
          replyJson(res, {{"error", "support set '" + demo.name + "' not saved: dataset check found " + std::to_string(report.problems.size()) +
                                        " problem(s)"},
                          {"problems", problemsJson(report, staged, demo.name)}},
                    400);
          return;
        }
        fs::rename(staged, final_dir);
      } catch (...) {
        fs::remove_all(staged);
        throw;
      }
      replyJson(res, {{"saved", demo.name}, {"root", s.paths.readRoots().size() - 1}, {"examples", spec.support.size()},
                      {"check", "ok (1 task, " + std::to_string(spec.support.size()) + " examples)"}});
    });
  });
}

}  // namespace fewgrasp::serve::detail
