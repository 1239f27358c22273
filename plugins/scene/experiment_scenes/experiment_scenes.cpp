#include "experiment_scenes.h"

#include <algorithm>
#include <functional>
#include <optional>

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

// The inside a box needs to hold every footprint (length >= width each) side by side with
// `gap` between them and the walls: the footprints, longest first, dealt in turn to 1, 2, ...
// rows along the box's length; the smallest inside within the largest box, or nullopt.
std::optional<Eigen::Vector2d> insideFor(std::vector<Eigen::Vector2d> footprints, double gap) {
  std::sort(footprints.begin(), footprints.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() > b.x(); });
  std::optional<Eigen::Vector2d> best;
  for (std::size_t rows = 1; rows <= footprints.size(); ++rows) {
    std::vector<double> length(rows, gap), width(rows, 0);
    for (std::size_t k = 0; k < footprints.size(); ++k) {
      length[k % rows] += footprints[k].x() + gap;
      width[k % rows] = std::max(width[k % rows], footprints[k].y());
    }
    Eigen::Vector2d inside(*std::max_element(length.begin(), length.end()), gap);
    for (double w : width) inside.y() += w + gap;
    if (inside.y() > inside.x()) std::swap(inside.x(), inside.y());  // the long walls along the length
    if (inside.x() > world::kMaxContainerInnerLength || inside.y() > world::kMaxContainerInnerWidth) continue;
    if (!best || inside.prod() < best->prod()) best = inside;
  }
  return best;
}

// The box for a set of targets: an inside that holds one layer of them (targets dealt in
// turn to 1, 2 or 3 layers until the largest layer fits the largest inside), and walls high
// enough for the layers, so that every target of the scene can be inside the box at once.
std::optional<std::pair<Eigen::Vector2d, double>> boxFor(const std::vector<ModelPtr>& targets, int copies, double gap,
                                                          std::size_t max_layers) {
  std::vector<Eigen::Vector2d> footprints;
  double tallest = 0;
  for (const ModelPtr& t : targets) {
    const Eigen::Vector2d e = t->extentSize();
    for (int c = 0; c < copies; ++c) footprints.emplace_back(e.maxCoeff(), e.minCoeff());
    tallest = std::max(tallest, t->height());
  }
  std::sort(footprints.begin(), footprints.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.prod() > b.prod(); });
  for (std::size_t layers = 1; layers <= max_layers && layers <= footprints.size(); ++layers) {
    std::vector<Eigen::Vector2d> first;  // the largest layer: every layers-th footprint from the largest
    for (std::size_t k = 0; k < footprints.size(); k += layers) first.push_back(footprints[k]);
    const double walls = layers == 1 ? 0.0 : double(layers) * tallest + gap;
    if (walls > world::kMaxContainerWallHeight) break;
    if (const auto inside = insideFor(first, gap)) return std::make_pair(*inside, walls);
  }
  return std::nullopt;
}

// Targets of `families` (ids from `id_of`), each `copies` times, and a box that holds all of
// them at once (containers large enough for every target of the scene: one dropped onto an
// earlier one above the rim is not in the box). Targets are drawn again, up to a limit, until
// they fit one box together (first in one layer). When no draw does: with `largest_if_none` the last draw and the
// largest box (inside kMaxContainerInner*, walls for two layers), else InputError.
std::pair<ModelPtr, std::vector<ModelPtr>> buildBoxAndTargets(const std::vector<std::string>& families,
                                                               const std::function<std::string(std::size_t)>& id_of,
                                                               int copies, bool largest_if_none, Rng& rng) {
  constexpr int kTries = 100;
  constexpr double kGap = 0.015;  // between footprints and walls: room for the placing's margins and what depth cannot see
  std::vector<ModelPtr> targets;
  // One layer where some draw fits it (a deep bin looks unlike the boxes the policies learnt),
  // else up to three.
  for (int t = 0; t < 2 * kTries; ++t) {
    targets.clear();
    for (std::size_t k = 0; k < families.size(); ++k) targets.push_back(build(families[k], id_of(k), rng));
    if (const auto box = boxFor(targets, copies, kGap, t < kTries ? 1 : 3))
      return {std::make_shared<const world::ObjectModel>(
                  world::containerBox("box_o2", box->first.x(), box->first.y(), rng, box->second)),
              targets};
  }
  if (largest_if_none) {
    double tallest = 0;
    for (const ModelPtr& t : targets) tallest = std::max(tallest, t->height());
    const double walls = std::min(world::kMaxContainerWallHeight, 2 * tallest + kGap);
    return {std::make_shared<const world::ObjectModel>(world::containerBox(
                "box_o2", world::kMaxContainerInnerLength, world::kMaxContainerInnerWidth, rng, walls)),
            targets};
  }
  throw InputError(fmt::format("experiment_scenes: no draw of {} ({} of each) in {} tries fits one box of at most {} x {} m "
                               "inside, {} m deep; ask for fewer copies or take a family out of `families` for pick_place",
                               fmt::join(families, ", "), copies, 2 * kTries, world::kMaxContainerInnerLength,
                               world::kMaxContainerInnerWidth, world::kMaxContainerWallHeight));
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
         "order (pick and place 2), with demonstrations per target; false: one family per episode. The box "
         "holds every target at once where one box within the table can (copies side by side, or two layers in "
         "deeper walls, at most 0.16 m); five targets of the default families need more, so an ordered scene gets the largest "
         "box (0.20 x 0.14 m inside), and what finds no room in it lies on the rim");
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
            families_, [&](std::size_t k) { return fmt::format("{}_{}", k + 1, families_[k]); }, 1, true, objects);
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
      const auto [box, fitting] = buildBoxAndTargets({kind}, [&](std::size_t) { return kind + "_target"; }, copies_, false, objects);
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
    // The largest target (a box that holds all the others) first: placed last it rarely finds
    // room among the others on the table.
    std::vector<std::size_t> order(s.targets.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return s.targets[a]->extentRadius() > s.targets[b]->extentRadius();
    });
    for (std::size_t k : order) {
      req.targets.push_back(s.targets[k]);
      req.target_points.push_back(s.points[k]);
    }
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
