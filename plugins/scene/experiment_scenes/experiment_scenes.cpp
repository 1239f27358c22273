#include "experiment_scenes.h"

#include <algorithm>
#include <functional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/world/families.h"
#include "fewgrasp/world/labels.h"
#include "fewgrasp/world/synthetic_environment.h"
#include "fewgrasp/world/task_plan.h"

namespace fewgrasp::experiment_scenes {
namespace {

using ModelPtr = std::shared_ptr<const world::ObjectModel>;

const std::vector<std::string>& defaultFamilies(Scenario s) {
  // Targets small enough for the gripper and, for pick and place, for the box.
  static const std::vector<std::string> pick = {"fruit", "ball", "light_bulb", "peg", "mug"};
  static const std::vector<std::string> single = {"hammer", "shuttlecock", "bottle", "mug", "light_bulb",
                                                  "toy_animal", "toy_airplane", "peg", "fruit", "ball",
                                                  "screwdriver", "spatula"};
  static const std::vector<std::string> upright = {"bottle", "bottle", "bottle", "mug"};
  static const std::vector<std::string> insertion = {"peg"};
  switch (s) {
    case Scenario::PickPlace: return pick;
    case Scenario::Upright: return upright;
    case Scenario::Insertion: return insertion;
    case Scenario::Single:
    case Scenario::Clutter: return single;
  }
  return single;
}

ModelPtr build(const std::string& family, const std::string& id, Rng& rng) {
  return std::make_shared<const world::ObjectModel>(world::family(family).build(id, rng));
}

double halfExtent(const world::Part& p, bool along_x) {
  double lo = 1e9, hi = -1e9;
  for (const auto& v : p.outline) { lo = std::min(lo, along_x ? v.x() : v.y()); hi = std::max(hi, along_x ? v.x() : v.y()); }
  return (hi - lo) / 2;
}

// Whether `object` can lie inside `box` (its floor part is the inside) with `margin` to spare
// on each axis: its short side across the box, its long side along it.
bool fitsInside(const world::ObjectModel& object, const world::ObjectModel& box, double margin) {
  const int floor = box.partIndex("floor");
  if (floor < 0) return false;
  const world::Part& f = box.parts[std::size_t(floor)];
  const Eigen::Vector2d o = object.extentSize(), b(2 * halfExtent(f, true), 2 * halfExtent(f, false));
  return o.minCoeff() + margin <= b.minCoeff() && o.maxCoeff() + margin <= b.maxCoeff();
}

// A box and targets of `families` (ids from `id_of`) that each fit inside it on their own: the
// families' size ranges overlap the box's, so an unlucky draw (a 7 cm fruit in a box 6 cm wide
// inside) could not be put away at all. Each target is drawn again up to a limit, then the box
// too; throws if no draw fits.
std::pair<ModelPtr, std::vector<ModelPtr>> buildBoxAndTargets(const std::vector<std::string>& families,
                                                               const std::function<std::string(std::size_t)>& id_of,
                                                               Rng& rng) {
  constexpr int kBoxTries = 100, kTargetTries = 20;
  constexpr double kMargin = 0.01;
  for (int b = 0; b < kBoxTries; ++b) {
    ModelPtr box = build("box", "box_o2", rng);
    std::vector<ModelPtr> targets;
    for (std::size_t k = 0; k < families.size(); ++k) {
      for (int t = 0; t < kTargetTries && targets.size() == k; ++t) {
        ModelPtr m = build(families[k], id_of(k), rng);
        if (fitsInside(*m, *box, kMargin)) targets.push_back(m);
      }
      if (targets.size() == k) break;
    }
    if (targets.size() == families.size()) return {box, targets};
  }
  throw InputError(fmt::format("experiment_scenes: no box and {} drawn in {} x {} tries fit together ({} m to spare "
                               "on each side); take the family that does not fit out of `families` for pick_place",
                               fmt::join(families, ", "), kBoxTries, kTargetTries, kMargin / 2));
}

// What one episode is made of.
struct Setup {
  std::vector<ModelPtr> targets;      // placed first, kept graspable
  std::vector<int> points;
  std::vector<ModelPtr> pool;         // distractor candidates
  int distractors = 0;
  std::array<std::string, 2> ids{"", ""};
  std::array<int, 2> id_points{0, 0};
  std::vector<std::array<std::string, 2>> sequence;  // ordered: the (o1, o2) ids of each task in turn
  bool two_point = false;
  std::string label;
};

// The branch-1 demonstration of a two-point task: the o1 object's p2, as a grasp there.
void addSecondPoint(world::RenderedExample& ex) {
  for (const auto& o : ex.objects) {
    if (o.branch != 0 || o.target_grasps.empty() || !o.target_grasps.front().second_point_px) continue;
    world::ObjectTruth p2 = o;
    p2.branch = 1;
    const Eigen::Vector2d second = *o.target_grasps.front().second_point_px;  // checked above
    world::ImageGrasp g = o.target_grasps.front();
    g.grasp.x = second.x();
    g.grasp.y = second.y();
    g.second_point_px.reset();
    p2.target_grasps = {g};
    ex.objects.push_back(p2);
    return;
  }
}

}  // namespace

plugin::ParamSchema ExperimentScenes::schema() {
  plugin::ParamSchema s;
  s.text("scenario", std::nullopt, "which experiment's scenes")
      .oneOf({"pick_place", "single", "clutter", "upright", "insertion"});
  s.integer("episodes", 10, "number of episodes (scenes)").range(1, 100000);
  s.integer("seed", 1, "world seed: objects and arrangements (the pipeline seed varies them too)").atLeast(0);
  s.texts("families", std::vector<std::string>{},
          "target families, cycled over episodes (empty: the scenario's own; clutter: the families drawn from)");
  s.integer("objects", 0,
            "single: distinct objects; episode i shows object i % objects at a new random pose (0: a new object "
            "every episode)")
      .range(0, 100000);
  s.integer("support", 5, "support examples rendered per episode").range(0, 20);
  s.integer("copies", 2, "pick_place: identical copies of the target kind in the scene").range(1, 6);
  s.integer("distractors", -1,
            "distractor objects (-1: the scenario's default: pick_place 6, single 0, clutter 20 objects, upright 2, "
            "insertion 3)")
      .range(-1, 60);
  s.text("clutter", std::string(""), "arrangement of distractors: N, C or D (empty: the scenario's default)")
      .oneOf({"", "N", "C", "D"});
  s.flag("noise", false, "shadows, depth noise and holes, lighting changes (the paper's noise scenes)");
  s.flag("ordered", false,
         "pick_place: every episode holds one target of each of `families` and its box, to be picked in that "
         "order (pick and place 2), with demonstrations per target; false: one family per episode");
  return s;
}

ExperimentScenes::ExperimentScenes(const plugin::Params& p)
    : scenario_name_(p.get<std::string>("scenario")), episodes_(p.get<int>("episodes")),
      objects_(p.get<int>("objects")), support_(p.get<int>("support")), copies_(p.get<int>("copies")), distractors_(p.get<int>("distractors")),
      world_seed_(std::uint64_t(p.get<std::int64_t>("seed"))), noise_(p.get<bool>("noise")),
      ordered_(p.get<bool>("ordered")) {
  const std::string& s = scenario_name_;
  scenario_ = s == "pick_place" ? Scenario::PickPlace
              : s == "single"   ? Scenario::Single
              : s == "clutter"  ? Scenario::Clutter
              : s == "upright"  ? Scenario::Upright
                                : Scenario::Insertion;
  families_ = p.get<std::vector<std::string>>("families");
  if (families_.empty()) families_ = defaultFamilies(scenario_);
  for (const auto& f : families_) world::family(f);  // InputError naming the known families
  if (ordered_ && scenario_ != Scenario::PickPlace)
    throw InputError("experiment_scenes: ordered = true needs scenario pick_place, not '" + s + "'");
  if (distractors_ < 0)
    distractors_ = scenario_ == Scenario::PickPlace ? 6
                   : scenario_ == Scenario::Single  ? 0
                   : scenario_ == Scenario::Clutter ? 20
                   : scenario_ == Scenario::Upright ? 2
                                                    : 3;
  const std::string c = p.get<std::string>("clutter");
  if (c.empty()) clutter_ = scenario_ == Scenario::Clutter ? world::Clutter::Dense
                            : scenario_ == Scenario::PickPlace ? world::Clutter::Cluttered
                                                               : world::Clutter::NonCluttered;
  else world::parseClutter(c, clutter_);
  renderer_ = std::make_shared<const world::Renderer>(world::defaultCamera());
}

std::unique_ptr<Environment> ExperimentScenes::open(std::size_t index, std::uint64_t seed) {
  if (index >= std::size_t(episodes_))
    throw UsageError(fmt::format("experiment_scenes: episode {} of {}", index, episodes_));
  Rng rng = Rng(world_seed_ * 0x9E3779B97F4A7C15ULL ^ seed).fork(index);
  Rng objects = rng.fork(1);
  // With a fixed object set (single), the object depends only on the world seed and its
  // number, so every pose of one object shows the same instance.
  const std::size_t object_number = objects_ > 0 ? index % std::size_t(objects_) : index;
  const std::string& kind = families_[object_number % families_.size()];
  Rng target_rng = objects_ > 0 ? Rng(world_seed_ * 0x9E3779B97F4A7C15ULL).fork(1000 + object_number) : objects;
  Setup s;
  // Distractors from families other than the targets'.
  auto pool = [&](int n, const std::vector<std::string>& exclude) {
    std::vector<std::string> fams;
    for (const auto& f : world::familyNames())
      if (std::find(exclude.begin(), exclude.end(), f) == exclude.end()) fams.push_back(f);
    for (int k = 0; k < n; ++k) {
      const std::string& f = fams[std::size_t(objects.integer(0, std::int64_t(fams.size()) - 1))];
      s.pool.push_back(build(f, fmt::format("d{:02d}_{}", k, f), objects));
    }
  };
  switch (scenario_) {
    case Scenario::PickPlace: {
      if (ordered_) {
        // One target per family, all in one scene with one box; the tasks name them in order.
        const auto [box, targets] = buildBoxAndTargets(
            families_, [&](std::size_t k) { return fmt::format("{}_{}", k + 1, families_[k]); }, objects);
        std::vector<std::string> exclude = {"box", "hole_block"};
        for (std::size_t k = 0; k < families_.size(); ++k) {
          const ModelPtr& t = targets[k];
          s.targets.push_back(t);
          s.sequence.push_back({t->id, box->id});
          exclude.push_back(families_[k]);
        }
        s.targets.push_back(box);
        s.points.assign(s.targets.size(), 0);
        pool(std::max(12, 2 * distractors_), exclude);
        s.ids = s.sequence.front();
        s.label = "ordered";
        break;
      }
      const auto [box, fitting] = buildBoxAndTargets({kind}, [&](std::size_t) { return kind + "_target"; }, objects);
      const ModelPtr target = fitting.front();
      s.targets = {target, box};
      for (int k = 1; k < copies_; ++k) s.targets.push_back(target);  // identical instances
      s.points.assign(s.targets.size(), 0);
      pool(std::max(12, 2 * distractors_), {kind, "box", "hole_block"});
      s.ids = {target->id, box->id};
      s.label = kind;
      break;
    }
    case Scenario::Single:
    case Scenario::Upright: {
      const ModelPtr target = build(kind, objects_ > 0 ? fmt::format("{}_{:02d}", kind, object_number) : kind + "_target",
                                    scenario_ == Scenario::Single ? target_rng : objects);
      s.targets = {target};
      s.points = {0};
      pool(std::max(8, 2 * distractors_), {kind, "box"});
      s.ids = {target->id, ""};
      s.two_point = scenario_ == Scenario::Upright;
      s.label = kind;
      break;
    }
    case Scenario::Clutter: {
      for (int k = 0; k < distractors_; ++k) {
        const std::string& f = families_[std::size_t(objects.integer(0, std::int64_t(families_.size()) - 1))];
        s.pool.push_back(build(f, fmt::format("o{:02d}_{}", k, f), objects));
      }
      s.label = fmt::format("{}_objects", distractors_);
      break;
    }
    case Scenario::Insertion: {
      // A peg and a hole it fits: redraw until the peg is at least 1 mm narrower than the hole.
      ModelPtr peg, block;
      for (int attempt = 0; attempt < 100; ++attempt) {
        peg = build(kind, kind + "_target", objects);
        block = build("hole_block", "hole_block", objects);
        const int shaft = peg->partIndex("shaft"), side = block->partIndex("side_near");
        if (shaft < 0 || side < 0) break;
        if (halfExtent(peg->parts[std::size_t(shaft)], false) + 0.0005 < halfExtent(block->parts[std::size_t(side)], true))
          break;
      }
      s.targets = {peg, block};
      s.points = {0, 0};
      pool(std::max(8, 2 * distractors_), {kind, "hole_block", "box"});
      s.ids = {peg->id, ""};
      s.two_point = true;
      s.label = kind;
      break;
    }
  }

  world::NoiseOptions noise;
  if (noise_) {
    noise.shadows = true;
    noise.depth_noise_m = 0.001;
    noise.depth_hole_fraction = 0.01;
    noise.lighting = 0.1;
  }
  auto arrangeOnce = [&](Rng& r) {
    world::ArrangementRequest req;
    req.targets = s.targets;
    req.target_points = s.points;
    req.distractor_pool = s.pool;
    req.clutter = clutter_;
    req.distractors = std::min<int>(distractors_, int(s.pool.size()));
    for (int attempt = 0; attempt < 20; ++attempt) {
      world::Arrangement a = world::arrange(req, arrangement_, renderer_->camera(), r);
      if (a.status == world::ArrangementStatus::Placed) return a.scene;
    }
    throw InputError(fmt::format("experiment_scenes: the {} targets of scenario '{}' did not fit on the table",
                                 s.targets.size(), scenario_name_));
  };

  // Demonstrations of one task: support_ arrangements of the targets, labelled for `ids`.
  auto renderSupport = [&](const std::array<std::string, 2>& ids, std::uint64_t stream) {
    std::vector<world::RenderedExample> support;
    if (s.targets.empty()) return support;
    for (int k = 0; k < support_; ++k) {
      Rng r = rng.fork(stream + std::uint64_t(k));
      world::RenderedExample ex;
      ex.id = fmt::format("s{:02d}", k);
      ex.role = world::ExampleRole::Support;
      ex.clutter = clutter_;
      ex.noise = noise_;
      ex.scene = arrangeOnce(r);
      Rng nr = r.fork(7);
      ex.render = noise_ ? renderer_->render(ex.scene, noise, nr) : renderer_->render(ex.scene);
      ex.objects = world::labelScene(ex.scene, ex.render, renderer_->camera(), ids, s.id_points);
      if (s.two_point) addSecondPoint(ex);
      support.push_back(std::move(ex));
    }
    return support;
  };
  std::vector<world::SceneTask> tasks;
  if (s.sequence.empty()) {
    tasks.push_back({renderSupport(s.ids, 100), s.ids, s.id_points});
  } else {
    for (std::size_t t = 0; t < s.sequence.size(); ++t)
      tasks.push_back({renderSupport(s.sequence[t], 100 + 100 * t), s.sequence[t], s.id_points});
  }
  Rng scene_rng = rng.fork(2);
  world::Scene scene = arrangeOnce(scene_rng);
  const std::string id = fmt::format("{}/{:03d}_{}", scenario_name_, index, s.label);
  return std::make_unique<world::SyntheticEnvironment>(id, renderer_, std::move(tasks), std::move(scene), noise,
                                                       rng.fork(3).next());
}

}  // namespace fewgrasp::experiment_scenes
