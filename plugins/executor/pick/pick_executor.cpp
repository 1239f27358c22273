#include "pick_executor.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/statistics.h"
#include "fewgrasp/execution/candidate_search.h"
#include "fewgrasp/execution/clear_the_way.h"
#include "fewgrasp/execution/container_free_spot.h"
#include "fewgrasp/execution/container_locator.h"
#include "fewgrasp/execution/depth_search.h"
#include "fewgrasp/execution/episode.h"
#include "fewgrasp/execution/grasp_command_params.h"
#include "fewgrasp/physics/physics_choice.h"
#include "fewgrasp/execution/frames.h"
#include "fewgrasp/execution/grasp_outcome.h"
#include "fewgrasp/execution/held_footprint.h"
#include "fewgrasp/execution/placement.h"
#include "fewgrasp/execution/simulated_arm.h"

namespace fewgrasp::pick {

using namespace fewgrasp::execution;

plugin::ParamSchema PickExecutor::schema() {
  plugin::ParamSchema s;
  s.integer("shots", 5, "support examples used for fast adaptation").range(1, 50);
  s.flag("adapt", true, "adapt on the support set; false: use the policy as it is (meta-policy, indiscriminate)");
  s.integer("branch", 0, "policy branch of the objects to pick (0 = o1)").range(0, 15);
  s.number("threshold", 0.8, "confidence a grasp needs to be executed (the paper: 0.8)").range(0.0, 1.0);
  s.number("container_threshold", 0.1,
           "confidence a container-branch grasp needs to be tried as the container; the depth image must then "
           "show the container's inside there, most confident first")
      .range(0.0, 1.0);
  s.text("targets", std::string("instance"),
         "which lifted objects count as correct: the task's o1 instance, any of its family, or any object")
      .oneOf({"instance", "family", "any"});
  s.text("place", std::string("container"),
         "where lifted objects go: into the container found by container_branch, or into the bin at bin_xy")
      .oneOf({"container", "bin"});
  s.integer("container_branch", 1, "policy branch that finds the container (o2)").range(0, 15);
  s.numbers("bin_xy", std::vector<double>{0.45, -0.40}, "robot-frame x, y of the bin beside the table (m)");
  s.integer("max_attempts", 10,
            "executed grasps per target of the episode's sequence at most (the arm moved; refused candidates do not count)")
      .range(1, 1000);
  s.integer("max_failures", 3, "consecutive failed executed grasps after which the episode stops").range(1, 1000);
  s.integer("max_candidates", 8,
            "candidates of one look tested for feasibility before the arm moves (depth, then the planner), most "
            "confident first; 1 = only the best")
      .range(1, 200);
  s.flag("move_blockers", true,
         "when no candidate of the target is feasible, set the neighbour under the best one's finger down "
         "elsewhere on the table and look again (not with targets: any, where every object is a target)");
  s.integer("max_moves", 3, "neighbours moved aside per target at most").range(0, 100);
  s.flag("check_fingers", true,
         "refuse a candidate when no opening within the stroke keeps both fingers off the surface seen in depth");
  s.flag("refine", true,
         "before refusing a candidate, try it turned by 12 and 20 degrees and moved 5-16 mm (within the success "
         "metric's tolerance)");
  s.number("exclusion_px", 24.0, "after a failed grasp, skip candidates this close to it while the scene is unchanged")
      .atLeast(0.0);
  s.integer("frames", 6, "PNG frames written per episode at most (0 = none)").range(0, 1000);
  addGraspCommandParams(s);
  physics::addPhysicsParam(s);
  return s;
}

PickExecutor::PickExecutor(const plugin::Params& p)
    : shots_(p.get<int>("shots")), branch_(p.get<int>("branch")), container_branch_(p.get<int>("container_branch")),
      max_attempts_(p.get<int>("max_attempts")), max_failures_(p.get<int>("max_failures")),
      frames_(p.get<int>("frames")), adapt_(p.get<bool>("adapt")), threshold_(p.get<double>("threshold")),
      container_threshold_(p.get<double>("container_threshold")),
      exclusion_px_(p.get<double>("exclusion_px")) {
  const std::string place = p.get<std::string>("place"), targets = p.get<std::string>("targets");
  place_ = place == "bin" ? PlaceMode::Bin : PlaceMode::Container;
  rule_ = targets == "any" ? TargetRule::Any : targets == "family" ? TargetRule::Family : TargetRule::Instance;
  const auto bin = p.get<std::vector<double>>("bin_xy");
  if (bin.size() != 2)
    throw InputError(fmt::format("pick: bin_xy has {} values; expected 2 (x, y in metres)", bin.size()));
  bin_xy_ = {bin[0], bin[1]};
  if (place_ == PlaceMode::Container && container_branch_ == branch_)
    throw InputError(fmt::format("pick: container_branch = branch = {}; the container needs its own branch", branch_));
  readGraspCommandParams(p, gripper_, command_);
  physics_ = physics::graspEvaluatorFrom(p);
  feasibility_.max_candidates = p.get<int>("max_candidates");
  feasibility_.check_fingers = p.get<bool>("check_fingers");
  feasibility_.refine = p.get<bool>("refine");
  move_blockers_ = p.get<bool>("move_blockers");
  max_moves_ = move_blockers_ ? p.get<int>("max_moves") : 0;
}

namespace {

/// The container as one look shows it: the grasp of the container branch it was found from
/// and its inside, or no inside when none of the `candidates` grasps shows one.
struct ContainerSighting {
  const DecodedGrasp* grasp = nullptr;
  std::optional<ContainerInterior> inside;
  int candidates = 0;
};

/// Tries the grasps of `branch` at or above `threshold`, most confident first, until one shows
/// a container's inside in the depth image. Branch o2 only localizes the container, so its
/// second or third peak is as good as the first once the depth image confirms a box there.
ContainerSighting sightContainer(const Perception& per, int branch, double threshold) {
  std::vector<const DecodedGrasp*> candidates;
  for (const auto& g : per.grasps)
    if (g.branch == branch && g.pixel.score >= threshold) candidates.push_back(&g);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const DecodedGrasp* a, const DecodedGrasp* b) { return a->pixel.score > b->pixel.score; });
  ContainerSighting seen;
  seen.candidates = int(candidates.size());
  if (!candidates.empty()) seen.grasp = candidates.front();
  for (const DecodedGrasp* c : candidates) {
    std::optional<ContainerInterior> inside;
    if (c->second_point_px) {
      // Two-point decoding names the inside directly: p2 is the box's middle.
      const float d = per.view.depthAt(c->second_point_px->x(), c->second_point_px->y());
      if (d > 0) {
        ContainerInterior ci;
        ci.centre = per.view.camera.pixelToRobot(c->second_point_px->x(), c->second_point_px->y(), d);
        ci.across_yaw_rad = c->robot.yaw_rad;
        inside = ci;
      }
    } else {
      inside = locateContainerInterior(per.view, c->pixel);
    }
    if (inside) {
      seen.grasp = c;
      seen.inside = inside;
      break;
    }
  }
  return seen;
}

}  // namespace

/// What one episode did, summed over the targets of its sequence.
struct PickExecutor::EpisodeTally {
  int tries = 0, attempts = 0, true_picks = 0, false_picks = 0, repicks = 0, plan_failures = 0, frames = 0;
  int lower_ranked = 0, refined = 0;      // executed grasps that were not the best candidate as decoded
  int moved_aside = 0, move_failures = 0;  // neighbours set down elsewhere to clear a target's grasp
  std::map<std::string, int> refusals;    // candidates refused before moving, by cause
  int targets = 0, settled = 0;
  std::map<std::string, int> outcomes;
  std::vector<std::string> stops, frame_paths;
  std::string last_failure;

  /// Where an attempt meant to put the object: the container grasp it was found from (if any)
  /// and the place point, both drawn into the attempt's frame.
  struct PlaceMark {
    const DecodedGrasp* container = nullptr;
    std::optional<Eigen::Vector2d> place_px;
  };

  /// Writes a PNG frame of an attempt while the episode's frame budget lasts.
  void frame(ExecutionContext& ctx, const RgbdImage& view, const DecodedGrasp& g, const cv::Scalar& colour,
             const std::string& what, int budget, const PlaceMark& mark) {
    if (frames >= budget) return;
    cv::Mat pic = view.rgb.clone();
    if (mark.container) drawGrasp(pic, mark.container->pixel, kColourInfo, fmt::format("box {:.2f}", mark.container->pixel.score));
    if (mark.place_px) drawMarker(pic, *mark.place_px, kColourInfo, "place");
    drawGrasp(pic, g.pixel, colour, fmt::format("{:.2f}", g.pixel.score));
    drawCaption(pic, fmt::format("episode {} look {}: {}", ctx.episode_index, tries, what));
    frame_paths.push_back(ctx.report.addFigure(fmt::format("pick_e{:03d}_{:02d}", ctx.episode_index, frames++), pic).string());
  }
};

std::optional<bool> PickExecutor::moveBlocker(ExecutionContext& ctx, world::SyntheticEnvironment& w, SimulatedArm& arm,
                                              const RgbdImage& view, const DecodedGrasp& target,
                                              EpisodeTally& tally) const {
  const auto cmd = graspCommand(target, view, gripper_, command_);
  if (!cmd) return std::nullopt;
  const auto blocker = findBlocker(view, target, *cmd, gripper_, command_);
  if (!blocker) return std::nullopt;
  // Away from the target, on bare table seen in this view, far enough that it is not in the
  // way again.
  const Eigen::Vector2d away = blocker->centre_xy - cmd->position.head<2>();
  const Eigen::Vector2d preferred =
      blocker->centre_xy + (away.norm() > 1e-6 ? away.normalized() : Eigen::Vector2d(0, 1)) * 0.12;
  const auto spot = freeSpot(view, preferred, blocker->radius_m + 0.015);
  if (!spot) return std::nullopt;
  const PlaceFor placeFor = [&](const DecodedGrasp& g, const InstanceGrasp& c) {
    PlaceTarget t{*spot, c.yaw_rad};
    if (const auto footprint = heldFootprint(view, g.pixel, c)) t.xy = tcpForObjectAt(t.xy, t.yaw_rad, *footprint);
    return t;
  };
  const CandidateSearch search = findFeasibleGrasp({&blocker->grasp}, view, gripper_, command_, ctx.planner, placeFor,
                                                   0.15, ctx.seed * 1000003 + std::uint64_t(tally.tries) * 1000 + 500,
                                                   feasibility_);
  if (!search.chosen) return std::nullopt;
  ++tally.attempts;  // the arm moves
  const GraspOutcome out = arm.grasp(w.scene(), search.chosen->command);
  ++tally.outcomes[toString(out.status)];
  if (!out.held()) {
    ++tally.move_failures;
    tally.frame(ctx, view, search.chosen->grasp, kColourFailure,
                fmt::format("moving a neighbour aside failed: {}: {}", toString(out.status), out.reason), frames_, {});
    return false;
  }
  const std::string id = arm.held().model->id;
  arm.place(w.scene(), search.chosen->place.xy, search.chosen->place.yaw_rad);
  ++tally.moved_aside;
  EpisodeTally::PlaceMark mark;
  mark.place_px = view.camera.robotToPixel(Eigen::Vector3d(spot->x(), spot->y(), 0));
  tally.frame(ctx, view, search.chosen->grasp, kColourInfo, fmt::format("moved {} aside: it blocked the target", id),
              frames_, mark);
  return true;
}

void PickExecutor::pickTurn(ExecutionContext& ctx, world::SyntheticEnvironment& w, SimulatedArm& arm, int turn,
                            EpisodeTally& tally) const {
  w.selectInSequence(turn);
  if (!adapt_) ctx.policy.reset();
  else if (ctx.policy.info().needs_support) ctx.policy.adapt(w.support(shots_));

  const std::string o1_id = w.targetIds()[0];
  const std::string container_id = place_ == PlaceMode::Container ? w.targetIds()[std::size_t(container_branch_ > 1 ? 1 : container_branch_)] : "";
  std::string o1_family;
  if (const int i = w.scene().find(o1_id); i >= 0) o1_family = w.scene().objects[std::size_t(i)].model->family;
  auto isTarget = [&](const world::ObjectModel& m) {
    if (m.id == container_id) return false;
    switch (rule_) {
      case TargetRule::Instance: return m.id == o1_id;
      case TargetRule::Family: return !o1_family.empty() && m.family == o1_family;
      case TargetRule::Any: return true;
    }
    return false;
  };
  int targets = 0, settled = 0, true_picks = 0, in_row = 0, moves = 0;
  const int first_attempt = tally.attempts;  // max_attempts counts this target's executed grasps
  for (const auto& o : w.scene().objects) targets += isTarget(*o.model) ? 1 : 0;
  std::vector<Eigen::Vector2d> failed_px;
  std::optional<ContainerInterior> known_inside;  // the box's inside as first seen this turn
  std::string stop = "attempt limit reached";
  auto insideContainer = [&](int object) {
    if (place_ != PlaceMode::Container || object < 0) return false;
    const int ci = w.scene().find(container_id);
    return ci >= 0 && ci != object && containment(w.scene(), std::size_t(ci), std::size_t(object)) == Containment::Inside;
  };
  auto frame = [&](const RgbdImage& view, const DecodedGrasp& g, const cv::Scalar& colour, const std::string& what,
                   const EpisodeTally::PlaceMark& mark = {}) { tally.frame(ctx, view, g, colour, what, frames_, mark); };

  while (tally.attempts - first_attempt < max_attempts_) {
    if (targets > 0 && settled >= targets) { stop = "every target placed"; break; }
    const Perception per = perceive(w, ctx.policy, ctx.decoder);
    const std::vector<const DecodedGrasp*> ranked = rankedGrasps(per.grasps, branch_, threshold_, failed_px, exclusion_px_);
    if (ranked.empty()) { stop = fmt::format("no grasp at or above the threshold {:.2f}", threshold_); break; }
    ++tally.tries;

    // Where the object will go: the container's inside seen in this view, or the bin.
    EpisodeTally::PlaceMark mark;
    std::optional<ContainerInterior> inside;
    if (place_ == PlaceMode::Container) {
      const ContainerSighting seen = sightContainer(per, container_branch_, container_threshold_);
      mark.container = seen.grasp;
      if (!seen.inside) {
        stop = seen.candidates == 0
                   ? fmt::format("no container grasp at or above the container threshold {:.2f}", container_threshold_)
                   : fmt::format("none of the {} container grasps at or above {:.2f} shows a container interior",
                                 seen.candidates, container_threshold_);
        // A frame of why it stopped: the grasp it would have made and the best container grasp.
        frame(per.view, *ranked.front(), kColourTarget, "stopped: " + stop, mark);
        --tally.tries;
        break;
      }
      // The box stays where it is unless it is lifted itself: its inside as first seen (empty)
      // is kept, since objects put in it later can look like its opposite wall to the locator.
      if (!known_inside) known_inside = seen.inside;
      inside = known_inside;
      mark.place_px = per.view.camera.robotToPixel(inside->centre);
    }
    const PlaceFor placeFor = [&](const DecodedGrasp& g, const InstanceGrasp& cmd) {
      PlaceTarget t{bin_xy_, cmd.yaw_rad};
      if (inside) {
        t.xy = inside->centre.head<2>();
        // Close along the box's across direction, so an object held across its length lies
        // along the box; of the two equivalent yaws take the one nearer the grasp's.
        const double a = inside->across_yaw_rad;
        t.yaw_rad = std::abs(std::remainder(a - cmd.yaw_rad, 2 * M_PI)) <= M_PI / 2 ? a : a + M_PI;
      }
      // The place point is for the object's middle: shift the gripper by where the object lies
      // relative to it (a bulb held by its base would otherwise hang over the box's wall).
      if (const auto footprint = heldFootprint(per.view, g.pixel, cmd)) {
        // Beside what is in the box already, turned a quarter where it fits only so.
        if (inside)
          if (const auto spot = placeInContainer(per.view, *inside, *footprint, cmd.yaw_rad)) {
            t.xy = spot->spot.xy;
            t.yaw_rad = spot->yaw_rad;
          }
        t.xy = tcpForObjectAt(t.xy, t.yaw_rad, *footprint);
      }
      return t;
    };

    // Candidates in order until one is feasible; a refused candidate moves nothing.
    const CandidateSearch search = findFeasibleGrasp(ranked, per.view, gripper_, command_, ctx.planner, placeFor, 0.15,
                                                     ctx.seed * 1000003 + std::uint64_t(tally.tries) * 1000, feasibility_);
    for (const Refusal& r : search.refusals) {
      ++tally.refusals[r.cause];
      if (r.cause.rfind("plan_", 0) == 0) ++tally.plan_failures;
    }
    if (!search.chosen && rule_ != TargetRule::Any && moves < max_moves_) {
      // Nothing of the target is feasible: set the neighbour in the way of its best candidate
      // down elsewhere on the table, then look again (not a pick: it stays out of precision).
      if (const auto moved = moveBlocker(ctx, w, arm, per.view, *ranked.front(), tally)) {
        ++moves;
        if (*moved) { failed_px.clear(); continue; }
      }
    }
    if (!search.chosen) {
      const Refusal& first = search.refusals.front();
      const std::string why = fmt::format("{} candidate(s) refused before moving; the best: {}", search.refusals.size(), first.reason);
      frame(per.view, *ranked.front(), kColourFailure, "refused: " + why, mark);
      tally.last_failure = why;
      stop = fmt::format("no feasible candidate at or above the threshold {:.2f}", threshold_);
      break;
    }
    const FeasibleGrasp& chosen = *search.chosen;
    if (chosen.rank > 0) ++tally.lower_ranked;
    if (chosen.refinement) ++tally.refined;
    const DecodedGrasp* g = &chosen.grasp;
    const InstanceGrasp* cmd = &chosen.command;
    const Eigen::Vector2d g_px(ranked[std::size_t(chosen.rank)]->pixel.x, ranked[std::size_t(chosen.rank)]->pixel.y);
    const Eigen::Vector2d place_xy = chosen.place.xy;
    const double place_yaw = chosen.place.yaw_rad;
    const std::string how = chosen.rank == 0 && !chosen.refinement
                                ? std::string()
                                : fmt::format(" [candidate {}{}]", chosen.rank + 1,
                                              chosen.refinement ? ", " + chosen.refinement->describe() : "");

    ++tally.attempts;
    // Whether the object about to be lifted already lies in the container (the grasp physics
    // is deterministic, so evaluating first names the object the arm will lift).
    const bool from_container = insideContainer(arm.preview(w.scene(), *cmd).object);
    const GraspOutcome out = arm.grasp(w.scene(), *cmd);
    ++tally.outcomes[toString(out.status)];
    if (!out.held()) {
      failed_px.push_back(g_px);
      frame(per.view, *g, kColourFailure, toString(out.status) + how + ": " + out.reason, mark);
      tally.last_failure = toString(out.status) + ": " + out.reason;
      if (++in_row >= max_failures_) { stop = fmt::format("{} failed grasps in a row", in_row); break; }
      continue;
    }
    in_row = 0;
    failed_px.clear();  // the scene changed: earlier failures may now succeed
    const auto model = arm.held().model;
    const bool correct = isTarget(*model);
    if (from_container) {
      ++tally.repicks;
      if (correct) --settled;
    } else if (correct) {
      ++true_picks;
    } else {
      ++tally.false_picks;
    }
    const PlaceResult placed = arm.place(w.scene(), place_xy, place_yaw);
    bool placed_ok = true;
    std::string where = "into the bin";
    if (place_ == PlaceMode::Container) {
      const int ci = w.scene().find(container_id);
      if (model->id == container_id || ci == int(placed.index)) {
        // The container itself was lifted (a false pick): it was set down again, nothing is in it.
        placed_ok = false;
        known_inside.reset();  // it stands elsewhere now
        where = fmt::format("the container {} itself was lifted and set down", container_id);
      } else {
        const Containment c = ci < 0 ? Containment::Outside : containment(w.scene(), std::size_t(ci), placed.index);
        placed_ok = c == Containment::Inside;
        where = fmt::format("placed {} {}", toString(c), container_id);
      }
    }
    if (correct && placed_ok) ++settled;
    frame(per.view, *g, correct && !from_container ? kColourSuccess : kColourTarget,
          fmt::format("{} {} ({}), {}{}", from_container ? "REPICKED from the container" : correct ? "picked" : "WRONG object",
                      model->id, out.part, where, how),
          mark);
    tally.last_failure.clear();
  }
  // A target dropped beside the container stays on the table and may be picked again:
  // recall counts at most every target once.
  tally.targets += targets;
  tally.settled += settled;
  tally.true_picks += std::min(true_picks, targets);
  tally.stops.push_back(w.sequenceLength() > 1 ? fmt::format("target {} ({}): {}", turn + 1, o1_id, stop) : stop);
}

EpisodeResult PickExecutor::run(ExecutionContext& ctx) {
  world::SyntheticEnvironment& w = syntheticWorld(ctx.environment, "pick");
  SimulatedArm arm(gripper_, physics_);
  // An episode may ask for several targets in a predefined order (pick and place 2): the
  // policy adapts to each in turn, and lifting a target out of its turn is a false pick.
  EpisodeTally tally;
  for (int turn = 0; turn < w.sequenceLength(); ++turn) pickTurn(ctx, w, arm, turn, tally);
  const int attempts = tally.attempts, false_picks = tally.false_picks;
  const int repicks = tally.repicks, plan_failures = tally.plan_failures, targets = tally.targets;
  const int settled = tally.settled, picked_targets = tally.true_picks;
  const std::string stop = fmt::format("{}", fmt::join(tally.stops, "; "));
  const std::string& last_failure = tally.last_failure;
  std::vector<std::string>& frame_paths = tally.frame_paths;
  const std::map<std::string, int>& outcomes = tally.outcomes;
  if (frames_ > 0) {
    cv::Mat end = w.observe().rgb.clone();
    drawCaption(end, fmt::format("episode {} end: {}", ctx.episode_index, stop));
    frame_paths.push_back(ctx.report.addFigure(fmt::format("pick_e{:03d}_end", ctx.episode_index), end).string());
  }

  total_true_ += picked_targets;
  total_false_ += false_picks;
  total_targets_ += targets;
  total_placed_ += settled;
  total_attempts_ += attempts;
  total_held_ += outcomes.count("held") ? outcomes.at("held") : 0;
  int refusals = 0;
  for (const auto& [cause, n] : tally.refusals) refusals += n;
  total_refusals_ += refusals;
  ++total_episodes_;
  if (targets > 0 && settled == targets && false_picks == 0) ++total_successes_;
  using evaluation::formatRate;
  using evaluation::wilsonInterval;
  const auto count = [](double x) { return std::size_t(std::llround(x)); };
  const auto precision = wilsonInterval(count(total_true_), count(total_true_ + total_false_));
  const auto recall = wilsonInterval(count(total_true_), count(total_targets_));
  const auto placed = wilsonInterval(count(total_placed_), count(total_targets_));
  const auto grasped = wilsonInterval(count(total_held_), count(total_attempts_));
  spdlog::info("pick: so far precision {}, recall {}, placed {}; {} executed grasps, {} refused before moving; "
               "frames: {}",
               formatRate(precision), formatRate(recall), formatRate(placed), total_attempts_, total_refusals_,
               frame_paths.empty() ? std::string("none") : frame_paths.back());
  // Rates with Wilson 95 % intervals; lifts of one run are not quite independent trials (one
  // scene gives several), so the intervals are a little optimistic for precision and recall.
  ctx.report.setSummary("precision", total_true_ + total_false_ > 0
                                         ? formatRate(precision) + " of lifted objects were targets"
                                         : std::string("undefined (nothing was lifted)"));
  ctx.report.setSummary("recall", formatRate(recall) + " of targets picked");
  ctx.report.setSummary("placed", formatRate(placed) + " of targets where they belong");
  ctx.report.setSummary("grasp success", total_attempts_ > 0 ? formatRate(grasped) + " of executed grasps held"
                                                             : std::string("undefined (no grasp was executed)"));
  ctx.report.setSummary("attempts", fmt::format("{} executed (the arm moved), {:.2f} per target; {} candidates "
                                                "refused before moving (not attempts)",
                                                total_attempts_, total_targets_ > 0 ? total_attempts_ / total_targets_ : 0.0,
                                                total_refusals_));
  ctx.report.setSummary("episodes succeeded", formatRate(wilsonInterval(total_successes_, total_episodes_)));
  writeTextAtomically(ctx.report.outputDir() / "precision_recall.csv",
                      fmt::format("episodes,true_picks,false_picks,targets,placed,precision,recall,precision_low,"
                                  "precision_high,recall_low,recall_high,attempts,held,refusals\n"
                                  "{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{}\n",
                                  ctx.episode_index + 1, total_true_, total_false_, total_targets_, total_placed_,
                                  precision.rate, recall.rate, precision.lower, precision.upper, recall.lower,
                                  recall.upper, total_attempts_, total_held_, total_refusals_));

  EpisodeResult r;
  r.success = targets > 0 && settled == targets && false_picks == 0;
  r.metrics = {{"targets", double(targets)},       {"attempts", double(attempts)},
               {"true_picks", double(picked_targets)}, {"false_picks", double(false_picks)},
               {"placed", double(settled)}, {"repicks", double(repicks)},
               {"plan_failures", double(plan_failures)}, {"refusals", double(refusals)},
               {"lower_ranked", double(tally.lower_ranked)}, {"refined", double(tally.refined)},
               {"moved_aside", double(tally.moved_aside)}};
  for (const auto& [k, v] : outcomes) r.metrics.emplace_back("grasp_" + k, double(v));
  for (const auto& [k, v] : tally.refusals) r.metrics.emplace_back("refused_" + k, double(v));
  r.message = fmt::format("{}/{} targets picked, {} placed, {} wrong, {} repicked, {} attempts, {} refused; stopped: {}{}",
                          picked_targets, targets, settled, false_picks, repicks, attempts, refusals, stop,
                          last_failure.empty() ? "" : "; last failure: " + last_failure);
  return r;
}

}  // namespace fewgrasp::pick
