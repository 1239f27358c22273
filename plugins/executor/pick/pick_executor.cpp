#include "pick_executor.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/container_locator.h"
#include "fewgrasp/execution/episode.h"
#include "fewgrasp/execution/grasp_command_params.h"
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
  s.integer("max_attempts", 10, "grasps tried per target of the episode's sequence at most (executed or refused by the planner)").range(1, 1000);
  s.integer("max_failures", 3, "consecutive failed grasps after which the episode stops").range(1, 1000);
  s.number("exclusion_px", 24.0, "after a failed grasp, skip candidates this close to it while the scene is unchanged")
      .atLeast(0.0);
  s.integer("frames", 6, "PNG frames written per episode at most (0 = none)").range(0, 1000);
  addGraspCommandParams(s);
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
    drawCaption(pic, fmt::format("episode {} attempt {}: {}", ctx.episode_index, tries, what));
    frame_paths.push_back(ctx.report.addFigure(fmt::format("pick_e{:03d}_{:02d}", ctx.episode_index, frames++), pic).string());
  }
};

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
  int targets = 0, settled = 0, true_picks = 0, in_row = 0;
  const int first_try = tally.tries;  // max_attempts counts this target's tries
  for (const auto& o : w.scene().objects) targets += isTarget(*o.model) ? 1 : 0;
  std::vector<Eigen::Vector2d> failed_px;
  std::string stop = "attempt limit reached";
  auto insideContainer = [&](int object) {
    if (place_ != PlaceMode::Container || object < 0) return false;
    const int ci = w.scene().find(container_id);
    return ci >= 0 && ci != object && containment(w.scene(), std::size_t(ci), std::size_t(object)) == Containment::Inside;
  };
  auto frame = [&](const RgbdImage& view, const DecodedGrasp& g, const cv::Scalar& colour, const std::string& what,
                   const EpisodeTally::PlaceMark& mark = {}) { tally.frame(ctx, view, g, colour, what, frames_, mark); };

  while (tally.tries - first_try < max_attempts_) {
    if (targets > 0 && settled >= targets) { stop = "every target placed"; break; }
    const Perception per = perceive(w, ctx.policy, ctx.decoder);
    const DecodedGrasp* g = bestGrasp(per.grasps, branch_, threshold_, failed_px, exclusion_px_);
    if (!g) { stop = fmt::format("no grasp at or above the threshold {:.2f}", threshold_); break; }
    ++tally.tries;
    const Eigen::Vector2d g_px(g->pixel.x, g->pixel.y);
    const auto cmd = graspCommand(*g, per.view, gripper_, command_);
    if (!cmd) { failed_px.push_back(g_px); ++tally.outcomes["no_depth"]; continue; }

    // Where the object will go: the container's inside seen in this view, or the bin.
    Eigen::Vector2d place_xy = bin_xy_;
    double place_yaw = cmd->yaw_rad;
    EpisodeTally::PlaceMark mark;
    if (place_ == PlaceMode::Container) {
      const ContainerSighting seen = sightContainer(per, container_branch_, container_threshold_);
      mark.container = seen.grasp;
      if (!seen.inside) {
        stop = seen.candidates == 0
                   ? fmt::format("no container grasp at or above the container threshold {:.2f}", container_threshold_)
                   : fmt::format("none of the {} container grasps at or above {:.2f} shows a container interior",
                                 seen.candidates, container_threshold_);
        // A frame of why it stopped: the grasp it would have made and the best container grasp.
        frame(per.view, *g, kColourTarget, "stopped: " + stop, mark);
        --tally.tries;
        break;
      }
      place_xy = seen.inside->centre.head<2>();
      mark.place_px = per.view.camera.robotToPixel(seen.inside->centre);
      // Close along the box's across direction, so an object held across its length lies
      // along the box; of the two equivalent yaws take the one nearer the grasp's.
      const double a = seen.inside->across_yaw_rad;
      place_yaw = std::abs(std::remainder(a - cmd->yaw_rad, 2 * M_PI)) <= M_PI / 2 ? a : a + M_PI;
    }
    // The place point is for the object's middle: shift the gripper by where the object lies
    // relative to it (a bulb held by its base would otherwise hang over the box's wall).
    if (const auto footprint = heldFootprint(per.view, g->pixel, *cmd)) place_xy = tcpForObjectAt(place_xy, place_yaw, *footprint);

    if (const auto plan = planPick(ctx.planner, *cmd, per.view, Eigen::Vector3d(place_xy.x(), place_xy.y(), 0.15),
                                   ctx.seed * 1000 + std::uint64_t(tally.tries));
        plan && !plan->ok()) {
      ++tally.plan_failures;
      failed_px.push_back(g_px);
      const std::string why = fmt::format("plan failed ({}{}): {}", planning::toString(plan->status),
                                          plan->failed_leg.empty() ? "" : ", leg " + plan->failed_leg, plan->reason);
      ++tally.outcomes["plan_" + planning::toString(plan->status)];
      frame(per.view, *g, kColourFailure, why, mark);
      tally.last_failure = why;
      if (++in_row >= max_failures_) { stop = fmt::format("{} failed attempts in a row", in_row); break; }
      continue;
    }

    ++tally.attempts;
    // Whether the object about to be lifted already lies in the container (the outcome model
    // is deterministic, so evaluating first names the object the arm will lift).
    const bool from_container = insideContainer(evaluateGrasp(w.scene(), gripper_, *cmd).object);
    const GraspOutcome out = arm.grasp(w.scene(), *cmd);
    ++tally.outcomes[toString(out.status)];
    if (!out.held()) {
      failed_px.push_back(g_px);
      frame(per.view, *g, kColourFailure, toString(out.status) + ": " + out.reason, mark);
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
        where = fmt::format("the container {} itself was lifted and set down", container_id);
      } else {
        const Containment c = ci < 0 ? Containment::Outside : containment(w.scene(), std::size_t(ci), placed.index);
        placed_ok = c == Containment::Inside;
        where = fmt::format("placed {} {}", toString(c), container_id);
      }
    }
    if (correct && placed_ok) ++settled;
    frame(per.view, *g, correct && !from_container ? kColourSuccess : kColourTarget,
          fmt::format("{} {} ({}), {}", from_container ? "REPICKED from the container" : correct ? "picked" : "WRONG object",
                      model->id, out.part, where),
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
  SimulatedArm arm(gripper_);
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
  const double precision = total_true_ + total_false_ > 0 ? total_true_ / (total_true_ + total_false_) : 0.0;
  const double recall = total_targets_ > 0 ? total_true_ / total_targets_ : 0.0;
  spdlog::info("pick: so far precision {:.1f}% ({}/{} picks of targets), recall {:.1f}% ({}/{} targets picked), "
               "{} placed; frames: {}",
               100 * precision, total_true_, total_true_ + total_false_, 100 * recall, total_true_, total_targets_,
               total_placed_, frame_paths.empty() ? std::string("none") : frame_paths.back());
  ctx.report.setSummary("precision", total_true_ + total_false_ > 0
                                         ? fmt::format("{:.1f} % ({}/{} lifted objects were targets)", 100 * precision,
                                                       total_true_, total_true_ + total_false_)
                                         : std::string("undefined (nothing was lifted)"));
  ctx.report.setSummary("recall", fmt::format("{:.1f} % ({}/{} targets picked)", 100 * recall, total_true_,
                                              total_targets_));
  ctx.report.setSummary("placed", fmt::format("{}/{} targets where they belong", total_placed_, total_targets_));
  writeTextAtomically(ctx.report.outputDir() / "precision_recall.csv",
                      fmt::format("episodes,true_picks,false_picks,targets,placed,precision,recall\n{},{},{},{},{},{:.4f},{:.4f}\n",
                                  ctx.episode_index + 1, total_true_, total_false_, total_targets_, total_placed_,
                                  precision, recall));

  EpisodeResult r;
  r.success = targets > 0 && settled == targets && false_picks == 0;
  r.metrics = {{"targets", double(targets)},       {"attempts", double(attempts)},
               {"true_picks", double(picked_targets)}, {"false_picks", double(false_picks)},
               {"placed", double(settled)}, {"repicks", double(repicks)},
               {"plan_failures", double(plan_failures)}};
  for (const auto& [k, v] : outcomes) r.metrics.emplace_back("grasp_" + k, double(v));
  r.message = fmt::format("{}/{} targets picked, {} placed, {} wrong, {} repicked, {} attempts; stopped: {}{}",
                          picked_targets, targets, settled, false_picks, repicks, attempts, stop,
                          last_failure.empty() ? "" : "; last failure: " + last_failure);
  return r;
}

}  // namespace fewgrasp::pick
