#include "fewgrasp/world/task_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include <spdlog/spdlog.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/world/camera_jitter.h"

namespace fewgrasp::world {
namespace {

// A target's demonstrated grasp must lie this far inside the image (and the turned copies of
// a symmetric point too), so that a grasp centred on it has pixels around it.
constexpr int kLabelBorderPx = 4;

// Whether pixel (u, v) lies at least kLabelBorderPx inside an image of `size`.
bool clearOfBorder(const cv::Size& size, int u, int v) {
  return u >= kLabelBorderPx && v >= kLabelBorderPx && u < size.width - kLabelBorderPx && v < size.height - kLabelBorderPx;
}

}  // namespace

std::string toString(ExampleRole r) {
  switch (r) {
    case ExampleRole::Support: return "support";
    case ExampleRole::Query: return "query";
    case ExampleRole::Training: return "training";
    case ExampleRole::HeldOut: return "held_out";
  }
  return "?";
}

namespace {

std::string numbered(const char* prefix, int i, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%0*d", prefix, digits, i);
  return buf;
}

// Target slots for a split: every pool object once (shuffled) before any repeats, and never
// the same object twice in one task.
std::vector<std::array<std::size_t, 2>> dealTargets(const std::vector<std::size_t>& pool, int tasks, Rng& rng) {
  std::vector<std::size_t> slots;
  while (slots.size() < std::size_t(2 * tasks))
    for (auto i : rng.permutation(pool.size())) slots.push_back(pool[i]);
  slots.resize(std::size_t(2 * tasks));
  for (std::size_t i = 0; i + 1 < slots.size(); i += 2) {
    if (slots[i] != slots[i + 1]) continue;
    for (std::size_t j = 0; j < slots.size(); ++j) {
      if (j / 2 == i / 2) continue;
      const std::size_t partner = slots[j % 2 ? j - 1 : j + 1];
      if (slots[j] != slots[i] && partner != slots[i + 1]) {
        std::swap(slots[i + 1], slots[j]);
        break;
      }
    }
  }
  std::vector<std::array<std::size_t, 2>> out;
  for (std::size_t i = 0; i + 1 < slots.size(); i += 2) out.push_back({slots[i], slots[i + 1]});
  return out;
}

}  // namespace

WorldPlan WorldPlan::make(const WorldConfig& config) {
  config.validate();
  WorldPlan w;
  w.config = config;
  const Rng master(config.seed);
  w.catalogue = std::make_shared<const Catalogue>(Catalogue::generate(config.catalogue, master.fork(1)));
  int maxDistractors = 0;
  for (auto c : {Clutter::NonCluttered, Clutter::Cluttered, Clutter::Dense})
    maxDistractors = std::max(maxDistractors, config.arrangement.distractors(c)[1]);
  for (std::size_t si = 0; si < config.splits.size(); ++si) {
    const SplitConfig& s = config.splits[si];
    Rng splitRng = master.fork(100 + si);
    const std::vector<std::size_t> pool = w.catalogue->pool(s.pool);
    if (pool.size() < 2)
      throw InputError("splits." + s.name + ": the " + toString(s.pool) + " pool has " + std::to_string(pool.size()) +
                       " objects; expected at least 2");
    const auto targets = dealTargets(pool, s.tasks, splitRng);
    for (int t = 0; t < s.tasks; ++t) {
      Rng taskRng = splitRng.fork(std::uint64_t(t));
      TaskPlan p;
      p.split = s.name;
      p.id = numbered("task_", t, 3);
      p.targets = targets[std::size_t(t)];
      for (int b = 0; b < 2; ++b)
        p.points[b] = int(taskRng.integer(0, std::int64_t(w.catalogue->at(p.targets[b]).model->points.size()) - 1));
      p.clutter = s.clutter_cycle[std::size_t(t) % s.clutter_cycle.size()];
      p.noise = s.noise;
      p.look_variation = s.look_variation;
      p.camera_height_jitter_m = s.camera_height_jitter_m;
      p.camera_tilt_jitter_deg = s.camera_tilt_jitter_deg;
      p.query_distractors = s.query_distractors;
      for (auto i : pool)
        if (i != p.targets[0] && i != p.targets[1]) p.distractor_pool.push_back(i);
      if (s.query_distractors == QueryDistractors::FromSupport) {
        // A smaller set, so the support scenes show the distractors the queries will hold.
        const std::size_t keep = std::min(p.distractor_pool.size(), std::size_t(maxDistractors + 4));
        const auto perm = taskRng.permutation(p.distractor_pool.size());
        std::vector<std::size_t> sub;
        for (std::size_t i = 0; i < keep; ++i) sub.push_back(p.distractor_pool[perm[i]]);
        std::sort(sub.begin(), sub.end());
        p.distractor_pool = sub;
      }
      std::uint64_t stream = 0;
      if (s.training > 0) {
        for (int e = 0; e < s.training; ++e)
          p.examples.push_back({numbered("e", e, 3), ExampleRole::Training, taskRng.fork(stream++).next()});
        for (int e = 0; e < s.query; ++e)
          p.examples.push_back({numbered("h", e, 2), ExampleRole::HeldOut, taskRng.fork(stream++).next()});
      } else {
        for (int e = 0; e < s.support; ++e)
          p.examples.push_back({numbered("s", e, 2), ExampleRole::Support, taskRng.fork(stream++).next()});
        for (int e = 0; e < s.query; ++e)
          p.examples.push_back({numbered("q", e, 2), ExampleRole::Query, taskRng.fork(stream++).next()});
      }
      w.tasks.push_back(std::move(p));
    }
  }
  return w;
}

std::vector<const TaskPlan*> WorldPlan::tasksOf(const std::string& split) const {
  std::vector<const TaskPlan*> out;
  for (const auto& t : tasks)
    if (t.split == split) out.push_back(&t);
  return out;
}

std::vector<ObjectTruth> labelScene(const Scene& scene, const RenderResult& render, const CameraModel& camera,
                                    const std::array<std::string, 2>& target_ids,
                                    const std::array<int, 2>& target_points) {
  std::vector<ObjectTruth> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    ObjectTruth t;
    t.scene_index = i;
    t.object_id = scene.objects[i].model->id;
    t.family = scene.objects[i].model->family;
    for (int b = 0; b < 2; ++b)
      if (t.object_id == target_ids[b]) t.branch = b;
    // A label the camera cannot see is not a label: an object at the image border keeps only
    // the designated grasps (and second points) that lie inside the image. Targets are kept
    // fully inside by the arrangement (see targetProblem).
    const cv::Size size = render.instances.size();
    auto inside = [&](const Eigen::Vector2d& p) {
      return size.width <= 0 || (p.x() >= 0 && p.y() >= 0 && p.x() <= size.width - 1 && p.y() <= size.height - 1);
    };
    // A symmetric object's turned copies of a point (turn > 0) are labels only where the
    // picture shows them: on this object, clear of the image border, not under another
    // object. (The arrangement keeps the designated turn of a target clear; the other turns
    // it does not look at.)
    auto shown = [&](const ImageGrasp& g) {
      if (g.turn == 0 || render.instances.empty()) return true;
      const int u = int(std::lround(g.grasp.x)), v = int(std::lround(g.grasp.y));
      return clearOfBorder(size, u, v) && render.instances.at<std::uint8_t>(v, u) == i + 1;
    };
    for (ImageGrasp& g : objectGrasps(scene, i, camera)) {
      if (!inside({g.grasp.x, g.grasp.y}) || !shown(g)) continue;
      if (g.second_point_px && !inside(*g.second_point_px)) g.second_point_px.reset();
      t.grasps.push_back(std::move(g));
    }
    if (t.branch >= 0)
      for (ImageGrasp& g : pointGrasps(scene, i, target_points[t.branch], camera)) {
        if (g.turn > 0 && (!shown(g) || (g.second_point_px && !inside(*g.second_point_px)))) continue;
        t.target_grasps.push_back(std::move(g));
      }
    if (i < render.visibility.size()) t.visible_fraction = render.visibility[i].fraction();
    out.push_back(std::move(t));
  }
  return out;
}

namespace {

// Objects showing fewer pixels than this are removed from a scene (see renderTask).
constexpr int kMinVisiblePx = 30;

// Why an example cannot be used, or "" if its targets are fine: the demonstrated grasp of
// each target lies inside the image, on the visible target, which shows enough of itself.
std::string targetProblem(const RenderedExample& ex, double min_visible) {
  const cv::Size size = ex.render.instances.size();
  int found = 0;
  for (const auto& o : ex.objects) {
    if (o.branch < 0) continue;
    ++found;
    if (o.visible_fraction < min_visible)
      return o.object_id + " shows " + std::to_string(o.visible_fraction) + " of itself";
    for (const auto& g : o.target_grasps) {
      const int u = int(std::lround(g.grasp.x)), v = int(std::lround(g.grasp.y));
      if (!clearOfBorder(size, u, v)) return o.object_id + " grasp outside the image";
      if (ex.render.instances.at<std::uint8_t>(v, u) != o.scene_index + 1) return o.object_id + " grasp pixel shows another object";
      if (g.second_point_px) {
        const auto& p2 = *g.second_point_px;
        if (p2.x() < 0 || p2.y() < 0 || p2.x() >= size.width || p2.y() >= size.height) return o.object_id + " p2 outside the image";
      }
    }
  }
  return found == 2 ? "" : "a target is missing";
}

}  // namespace

RenderedTask renderTask(const WorldPlan& world, const TaskPlan& task, const Renderer& renderer, int max_examples) {
  RenderedTask out;
  const Catalogue& cat = *world.catalogue;
  const SplitConfig* split = world.config.split(task.split);
  const int supportCount = split ? split->support : 0;
  std::set<std::size_t> dsup;
  const std::array<std::string, 2> ids = {cat.at(task.targets[0]).model->id, cat.at(task.targets[1]).model->id};
  int done = 0;
  for (std::size_t ei = 0; ei < task.examples.size(); ++ei) {
    if (max_examples >= 0 && done >= max_examples) break;
    const ExamplePlan& ep = task.examples[ei];
    // The first `support` examples (support or first training ones) define d_sup.
    const bool definesSupport = int(ei) < supportCount;
    const bool fromSupport = task.query_distractors == QueryDistractors::FromSupport && !definesSupport;
    ArrangementRequest req;
    req.targets = {cat.at(task.targets[0]).model, cat.at(task.targets[1]).model};
    req.target_points = {task.points[0], task.points[1]};
    req.clutter = task.clutter;
    std::vector<std::size_t> poolIdx = fromSupport ? std::vector<std::size_t>(dsup.begin(), dsup.end()) : task.distractor_pool;
    for (auto i : poolIdx) req.distractor_pool.push_back(cat.at(i).model);
    Rng rng(ep.seed);
    // A training example of varied look is drawn from a stream of its own, so the scenes of
    // a split without look variation are the same as before it existed.
    const bool noisy = task.noise || (task.look_variation > 0 && Rng(ep.seed).fork(78).bernoulli(task.look_variation));
    // So is a varied camera pose: the scene is arranged in, drawn through and labelled by the
    // example's own camera, whose pose the label records.
    const bool ownCamera = task.camera_height_jitter_m > 0 || task.camera_tilt_jitter_deg > 0;
    std::optional<Renderer> jittered;
    if (ownCamera) {
      Rng cameraRng = Rng(ep.seed).fork(79);
      jittered.emplace(jitterCamera(renderer.camera(), task.camera_height_jitter_m, task.camera_tilt_jitter_deg, cameraRng));
    }
    const Renderer& view = jittered ? *jittered : renderer;
    bool ok = false;
    for (int attempt = 0; attempt < 25 && !ok; ++attempt) {
      Arrangement a = arrange(req, world.config.arrangement, view.camera(), rng);
      if (a.status != ArrangementStatus::Placed) {
        spdlog::debug("{}/{}/{} attempt {}: the targets did not fit", task.split, task.id, ep.id, attempt);
        continue;
      }
      RenderedExample ex;
      ex.id = ep.id;
      ex.role = ep.role;
      ex.clutter = task.clutter;
      ex.noise = noisy;
      ex.own_camera = ownCamera;
      ex.scene = std::move(a.scene);
      ex.scene.table.pattern_seed = std::uint32_t(rng.next());
      Rng noiseRng = rng.fork(77);
      ex.render = noisy ? view.render(ex.scene, world.config.noise, noiseRng) : view.render(ex.scene);
      // A distractor buried under others would be labelled without a single visible pixel:
      // take such objects off the table and draw the scene again.
        bool removed = false;
      for (std::size_t i = ex.scene.objects.size(); i-- > 2;) {
        if (ex.render.visibility[i].visible_px < kMinVisiblePx) {
          ex.scene.remove(i);
          removed = true;
        }
      }
      if (removed) {
        Rng again = rng.fork(77);
        ex.render = noisy ? view.render(ex.scene, world.config.noise, again) : view.render(ex.scene);
      }
      ex.objects = labelScene(ex.scene, ex.render, view.camera(), ids, task.points);
      const std::string problem = targetProblem(ex, world.config.min_target_visible);
      if (!problem.empty()) {
        spdlog::debug("{}/{}/{} attempt {}: {}", task.split, task.id, ep.id, attempt, problem);
        continue;
      }
      if (definesSupport)
        for (auto d : a.distractors)
          if (ex.scene.find(cat.at(poolIdx[d]).model->id) >= 0) dsup.insert(poolIdx[d]);
      out.examples.push_back(std::move(ex));
      ok = true;
    }
    if (!ok) out.status = TaskRenderStatus::Incomplete;
    ++done;
  }
  for (auto i : dsup) out.support_distractors.push_back(cat.at(i).model->id);
  std::sort(out.support_distractors.begin(), out.support_distractors.end());
  return out;
}

}  // namespace fewgrasp::world
