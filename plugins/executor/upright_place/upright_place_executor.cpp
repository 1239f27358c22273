#include "upright_place_executor.h"

#include <cmath>

#include <fmt/format.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/depth_search.h"
#include "fewgrasp/execution/episode.h"
#include "fewgrasp/execution/frames.h"
#include "fewgrasp/execution/grasp_candidates.h"
#include "fewgrasp/execution/grasp_command_params.h"
#include "fewgrasp/physics/physics_choice.h"
#include "fewgrasp/execution/simulated_arm.h"
#include "fewgrasp/execution/standing.h"

namespace fewgrasp::upright_place {

using namespace fewgrasp::execution;

plugin::ParamSchema UprightPlaceExecutor::schema() {
  plugin::ParamSchema s;
  s.integer("shots", 5, "support examples used for fast adaptation").range(1, 50);
  s.flag("adapt", true, "adapt on the support set before looking");
  s.integer("branch", 0, "branch whose decoded grasp (with its second point p2) is the target").range(0, 15);
  s.number("threshold", 0.0, "confidence the grasp needs; below it the episode fails without moving").range(0.0, 1.0);
  s.number("tolerance_deg", 15.0, "largest tilt from upright that still stands (head up)").range(0.0, 90.0);
  s.numbers("place_xy", std::vector<double>{0.55, 0.12},
            "preferred robot-frame x, y to stand the object on; the nearest free spot in view is used");
  s.flag("refine_pose", true,
         "refine p1, p2 and the object's axis in depth, grasp across the refined axis and refuse a pose the depth "
         "contradicts; false: the decoded grasp as it is");
  s.number("min_elongation", 1.5, "the object's outline in depth must be at least this much longer than wide")
      .range(1.0, 20.0);
  s.flag("head_by_width", true,
         "the clearly narrower end in depth (a bottle's neck) is the head, whichever end the decoder's p2 is at");
  s.flag("head_by_rim_band", true,
         "where the ends are as wide (a mug), the end with a band of another colour (the mug's rim) is the head");
  s.number("max_axis_disagreement_deg", 30.0, "largest angle between the decoded p1 -> p2 and the axis in depth")
      .range(0.0, 180.0);
  s.integer("grasp_candidates", 13, "grasps along the refined body tried in turn when the planner refuses one")
      .range(1, 20);
  s.number("candidate_step_m", 0.006, "spacing of those grasps along the axis").range(0.001, 0.05);
  s.number("raise_tips_m", 0.008,
           "when every grasp along the body is refused, try them again with the finger tips this much higher "
           "(at most to 3/4 of the surface's height; 0 = never)")
      .range(0.0, 0.05);
  s.integer("max_attempts", 3, "stands tried per episode: an object that fell over is grasped again").range(1, 10);
  s.integer("frames", 2, "PNG frames written per attempt: the grasp (with p2 marked), the result (0 = none)")
      .range(0, 10);
  addGraspCommandParams(s);
  physics::addPhysicsParam(s);
  return s;
}

UprightPlaceExecutor::UprightPlaceExecutor(const plugin::Params& p)
    : shots_(p.get<int>("shots")), branch_(p.get<int>("branch")), frames_(p.get<int>("frames")),
      max_attempts_(p.get<int>("max_attempts")), grasp_candidates_(p.get<int>("grasp_candidates")),
      adapt_(p.get<bool>("adapt")), refine_pose_(p.get<bool>("refine_pose")),
      threshold_(p.get<double>("threshold")), tolerance_deg_(p.get<double>("tolerance_deg")),
      candidate_step_m_(p.get<double>("candidate_step_m")), raise_tips_m_(p.get<double>("raise_tips_m")) {
  const auto xy = p.get<std::vector<double>>("place_xy");
  if (xy.size() != 2)
    throw InputError(fmt::format("upright_place: place_xy has {} values; expected 2 (x, y in metres)", xy.size()));
  place_xy_ = {xy[0], xy[1]};
  pose_options_.min_elongation = p.get<double>("min_elongation");
  pose_options_.max_axis_disagreement_deg = p.get<double>("max_axis_disagreement_deg");
  pose_options_.head_end.by_width = p.get<bool>("head_by_width");
  pose_options_.head_end.by_band = p.get<bool>("head_by_rim_band");
  readGraspCommandParams(p, gripper_, command_);
  physics_ = physics::graspEvaluatorFrom(p);
}

EpisodeResult UprightPlaceExecutor::run(ExecutionContext& ctx) {
  EpisodeResult r = attempts(ctx);
  log_.addOutcome(r.success);
  log_.publish(ctx.report);
  return r;
}

EpisodeResult UprightPlaceExecutor::attempts(ExecutionContext& ctx) {
  world::SyntheticEnvironment& w = syntheticWorld(ctx.environment, "upright_place");
  if (!adapt_) ctx.policy.reset();
  else if (ctx.policy.info().needs_support) ctx.policy.adapt(w.support(shots_));
  EpisodeResult r;
  std::string pose_line;
  int attempt = 0;
  auto fail = [&](const std::string& status, const std::string& why) {
    r.success = false;
    r.metrics.emplace_back(status, 1.0);
    r.metrics.emplace_back("attempts", attempt + 1);
    r.metrics.emplace_back("regrasps", attempt);
    r.message = (attempt > 0 ? fmt::format("attempt {}: ", attempt + 1) : std::string()) + why +
                (pose_line.empty() ? "" : "; " + pose_line);
    return r;
  };
  const std::string target = w.targetIds()[0];

  for (;; ++attempt) {
    const Perception per = perceive(w, ctx.policy, ctx.decoder);
    const DecodedGrasp* g = bestGrasp(per.grasps, branch_, threshold_);
    if (!g) return fail("not_found", fmt::format("no grasp of branch {} at or above {:.2f}", branch_, threshold_));
    if (!g->object_angle_deg || !g->second_point_px)
      throw UsageError("upright_place needs the object's orientation (p1 -> p2) from the decoder; "
                       "use a two-point decoder such as two_point");

    // The pose: as decoded, refined in depth, and both against the world's truth (first look only).
    const DecodedPose dec = decodedPose(*g, per.view);
    std::optional<RefinedPose> pose;
    PoseRefinement refined;
    if (refine_pose_) {
      refined = refinePose(per.view, *g, pose_options_);
      pose = refined.pose;
      if (pose && attempt == 0) r.metrics.emplace_back("head_turned", pose->head_turned ? 1.0 : 0.0);
    }
    if (const int truth = nearestInstance(w.scene(), target, dec.p1);
        truth >= 0 && attempt == 0 && hasSecondPoint(*w.scene().objects[std::size_t(truth)].model)) {
      pose_line = log_.addPoseOf(dec, pose, w.scene().objects[std::size_t(truth)], r.metrics);
    }
    if (refine_pose_ && !refined.ok()) return fail(toString(refined.refusal), "refused before moving: " + refined.reason);

    const auto spot = freeSpot(per.view, place_xy_, 0.045);
    if (!spot) return fail("no_free_spot", "no free spot on the table to stand the object on");

    // Grasps to try: across the refined axis at p1, then along the body either side of it.
    std::vector<DecodedGrasp> tries;
    if (pose)
      for (const double along : graspOffsetsAlongAxis(*pose, grasp_candidates_, candidate_step_m_))
        tries.push_back(refinedGrasp(*g, *pose, per.view, along));
    else
      tries.push_back(*g);
    std::optional<InstanceGrasp> cmd;
    DecodedGrasp chosen;
    std::string refused;
    int turn = 1, planned = 0;
    // First every grasp along the body with the tips half-way down, then again with the tips
    // raised: an obstacle under a finger that is lower than the body (a mug's handle, a low
    // neighbour) is then cleared.
    const std::vector<double> raises = pose && raise_tips_m_ > 0 ? std::vector<double>{0.0, raise_tips_m_}
                                                                 : std::vector<double>{0.0};
    for (std::size_t pass = 0; pass < raises.size() && !cmd; ++pass)
      for (std::size_t k = 0; k < tries.size() && !cmd; ++k) {
        auto c = graspCommand(tries[k], per.view, gripper_, command_);
        if (!c) continue;
        if (raises[pass] > 0) {
          const auto top = surfaceHeight(per.view, tries[k].pixel.x, tries[k].pixel.y, command_.depth_search_px);
          const double z = top ? std::min(c->position.z() + raises[pass], 0.75 * *top) : c->position.z();
          if (z <= c->position.z() + 1e-4) continue;
          c->position.z() = z;
          if (command_.widen_to_clear)
            if (const auto w = clearOpening(per.view, *c, gripper_, command_.finger_clearance_m, command_.finger_margin_m))
              c->width_m = std::max(c->width_m, *w);
        }
        ++planned;
        if (const auto plan = planPick(ctx.planner, *c, per.view, Eigen::Vector3d(spot->x(), spot->y(), 0.20), ctx.seed);
            plan && !plan->ok()) {
          refused = fmt::format("plan failed ({}{}): {}", planning::toString(plan->status),
                                plan->failed_leg.empty() ? "" : ", leg " + plan->failed_leg, plan->reason);
          continue;
        }
        // The head direction the robot believes; the turn that brings it up.
        Eigen::Vector2d head = pose ? pose->axis : Eigen::Vector2d::Zero();
        if (!pose) {
          const float d = per.view.depthAt(g->pixel.x, g->pixel.y);
          const double yaw = per.view.camera.imageAngleToRobotYaw(*g->object_angle_deg, g->pixel.x, g->pixel.y, d);
          head = {std::cos(yaw), std::sin(yaw)};
        }
        const Eigen::Vector2d left(-std::sin(c->yaw_rad), std::cos(c->yaw_rad));  // z x closing
        turn = head.dot(left) > 0 ? +1 : -1;
        cmd = c;
        chosen = tries[k];
        if (attempt == 0) {
          r.metrics.emplace_back("grasp_candidate", double(k));
          r.metrics.emplace_back("tips_raised_mm", raises[pass] * 1000);
        }
      }
    if (!cmd) {
      if (refused.empty()) return fail("no_depth", "no depth reading at the grasp point");
      return fail("plan_failed", fmt::format("{} grasp(s) along the object refused; the last: {}", planned, refused));
    }

    SimulatedArm arm(gripper_, physics_);
    const GraspOutcome out = arm.grasp(w.scene(), *cmd);
    if (frames_ > 0) {
      cv::Mat before = per.view.rgb.clone();
      drawGrasp(before, chosen.pixel, out.held() ? kColourSuccess : kColourFailure, fmt::format("{:.2f}", g->pixel.score));
      if (chosen.second_point_px) drawMarker(before, *chosen.second_point_px, kColourInfo, "p2 (head)");
      drawCaption(before, fmt::format("episode {}, attempt {}: {}", ctx.episode_index, attempt + 1, toString(out.status)));
      ctx.report.addFigure(fmt::format("upright_e{:03d}_grasp{}", ctx.episode_index,
                                       attempt ? fmt::format("_{}", attempt + 1) : std::string()), before);
    }
    if (!out.held()) return fail("grasp_" + toString(out.status), toString(out.status) + ": " + out.reason);
    const auto model = arm.held().model;
    if (model->id != target) {
      arm.place(w.scene(), *spot, cmd->yaw_rad);
      return fail("wrong_object", fmt::format("lifted {} instead of the target {}", model->id, target));
    }
    const UprightResult u = arm.placeUpright(w.scene(), *spot, turn, tolerance_deg_);
    if (frames_ > 1) {
      cv::Mat after = w.observe().rgb.clone();
      drawCaption(after, fmt::format("episode {}, attempt {}: {} ({:.0f} deg)", ctx.episode_index, attempt + 1,
                                     toString(u.status), u.tilt_deg));
      ctx.report.addFigure(fmt::format("upright_e{:03d}_placed{}", ctx.episode_index,
                                       attempt ? fmt::format("_{}", attempt + 1) : std::string()), after);
    }
    // Fallen over, it lies on the table again: look and grasp it again.
    if (u.status == UprightStatus::Toppled && attempt + 1 < max_attempts_) continue;
    r.success = u.ok();
    r.metrics.insert(r.metrics.begin(), {toString(u.status), 1.0});
    r.metrics.emplace_back("tilt_deg", u.tilt_deg);
    r.metrics.emplace_back("attempts", attempt + 1);
    r.metrics.emplace_back("regrasps", attempt);
    r.message = (attempt > 0 ? fmt::format("attempt {}: ", attempt + 1) : std::string()) + u.reason +
                (pose_line.empty() ? "" : "; " + pose_line);
    return r;
  }
}

}  // namespace fewgrasp::upright_place
