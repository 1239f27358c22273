#include "upright_place_executor.h"

#include <cmath>

#include <fmt/format.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/depth_search.h"
#include "fewgrasp/execution/episode.h"
#include "fewgrasp/execution/grasp_command_params.h"
#include "fewgrasp/execution/frames.h"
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
  s.integer("frames", 2, "PNG frames written per episode (0 = none)").range(0, 10);
  addGraspCommandParams(s);
  return s;
}

UprightPlaceExecutor::UprightPlaceExecutor(const plugin::Params& p)
    : shots_(p.get<int>("shots")), branch_(p.get<int>("branch")), frames_(p.get<int>("frames")),
      adapt_(p.get<bool>("adapt")), threshold_(p.get<double>("threshold")),
      tolerance_deg_(p.get<double>("tolerance_deg")) {
  const auto xy = p.get<std::vector<double>>("place_xy");
  if (xy.size() != 2)
    throw InputError(fmt::format("upright_place: place_xy has {} values; expected 2 (x, y in metres)", xy.size()));
  place_xy_ = {xy[0], xy[1]};
  readGraspCommandParams(p, gripper_, command_);
}

EpisodeResult UprightPlaceExecutor::run(ExecutionContext& ctx) {
  world::SyntheticEnvironment& w = syntheticWorld(ctx.environment, "upright_place");
  if (!adapt_) ctx.policy.reset();
  else if (ctx.policy.info().needs_support) ctx.policy.adapt(w.support(shots_));
  EpisodeResult r;
  auto fail = [&](const std::string& status, const std::string& why) {
    r.success = false;
    r.metrics.emplace_back(status, 1.0);
    r.message = why;
    return r;
  };

  const Perception per = perceive(w, ctx.policy, ctx.decoder);
  const DecodedGrasp* g = bestGrasp(per.grasps, branch_, threshold_);
  if (!g) return fail("not_found", fmt::format("no grasp of branch {} at or above {:.2f}", branch_, threshold_));
  if (!g->object_angle_deg)
    throw UsageError("upright_place needs the object's orientation (p1 -> p2) from the decoder; "
                     "use a two-point decoder such as two_point");
  const auto cmd = graspCommand(*g, per.view, gripper_, command_);
  if (!cmd) return fail("no_depth", "no depth reading at the grasp point");
  // The head direction the robot believes, in the robot frame, from the decoded p1 -> p2.
  const float d = per.view.depthAt(g->pixel.x, g->pixel.y);
  const double head_yaw = per.view.camera.imageAngleToRobotYaw(*g->object_angle_deg, g->pixel.x, g->pixel.y, d);
  const Eigen::Vector2d head(std::cos(head_yaw), std::sin(head_yaw));
  const Eigen::Vector2d left(-std::sin(cmd->yaw_rad), std::cos(cmd->yaw_rad));  // z x closing
  const int turn = head.dot(left) > 0 ? +1 : -1;

  const auto spot = freeSpot(per.view, place_xy_, 0.045);
  if (!spot) return fail("no_free_spot", "no free spot on the table to stand the object on");
  if (const auto plan = planPick(ctx.planner, *cmd, per.view, Eigen::Vector3d(spot->x(), spot->y(), 0.20), ctx.seed);
      plan && !plan->ok())
    return fail("plan_failed", fmt::format("plan failed ({}{}): {}", planning::toString(plan->status),
                                           plan->failed_leg.empty() ? "" : ", leg " + plan->failed_leg, plan->reason));

  SimulatedArm arm(gripper_);
  const GraspOutcome out = arm.grasp(w.scene(), *cmd);
  cv::Mat before = per.view.rgb.clone();
  drawGrasp(before, g->pixel, out.held() ? kColourSuccess : kColourFailure, fmt::format("{:.2f}", g->pixel.score));
  if (g->second_point_px) drawMarker(before, *g->second_point_px, kColourInfo, "p2 (head)");
  drawCaption(before, fmt::format("episode {}: {}", ctx.episode_index, toString(out.status)));
  if (frames_ > 0) ctx.report.addFigure(fmt::format("upright_e{:03d}_grasp", ctx.episode_index), before);
  if (!out.held()) return fail("grasp_" + toString(out.status), toString(out.status) + ": " + out.reason);

  const std::string target = w.targetIds()[0];
  const auto model = arm.held().model;
  if (model->id != target) {
    arm.place(w.scene(), *spot, cmd->yaw_rad);
    return fail("wrong_object", fmt::format("lifted {} instead of the target {}", model->id, target));
  }
  const UprightResult u = arm.placeUpright(w.scene(), *spot, turn, tolerance_deg_);
  if (frames_ > 1) {
    cv::Mat after = w.observe().rgb.clone();
    drawCaption(after, fmt::format("episode {}: {} ({:.0f} deg)", ctx.episode_index, toString(u.status), u.tilt_deg));
    ctx.report.addFigure(fmt::format("upright_e{:03d}_placed", ctx.episode_index), after);
  }
  r.success = u.ok();
  r.metrics = {{toString(u.status), 1.0}, {"tilt_deg", u.tilt_deg}};
  r.message = u.reason;
  return r;
}

}  // namespace fewgrasp::upright_place
