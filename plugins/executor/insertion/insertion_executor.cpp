#include "insertion_executor.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/depth_search.h"
#include "fewgrasp/execution/episode.h"
#include "fewgrasp/execution/grasp_command_params.h"
#include "fewgrasp/execution/frames.h"

namespace fewgrasp::insertion {

using namespace fewgrasp::execution;

plugin::ParamSchema InsertionExecutor::schema() {
  plugin::ParamSchema s;
  s.integer("shots", 5, "support examples used for fast adaptation (the policy's inner_steps sets the steps)")
      .range(1, 50);
  s.flag("adapt", true, "adapt on the support set before looking");
  s.integer("branch", 0, "branch whose decoded grasp (with its second point p2, the tip) is the peg").range(0, 15);
  s.number("threshold", 0.0, "confidence the grasp needs; below it the episode fails without moving").range(0.0, 1.0);
  s.number("position_tolerance_m", 0.002, "largest distance of the tip from the hole's centre").range(0.0, 0.05);
  s.number("angle_tolerance_deg", 5.0, "largest angle of the peg's axis from vertical").range(0.0, 90.0);
  s.number("max_hole_radius_m", 0.025, "holes are looked for up to this radius in the depth image").range(0.002, 0.1);
  s.integer("frames", 2, "PNG frames written per episode (0 = none)").range(0, 10);
  addGraspCommandParams(s);
  return s;
}

InsertionExecutor::InsertionExecutor(const plugin::Params& p)
    : shots_(p.get<int>("shots")), branch_(p.get<int>("branch")), frames_(p.get<int>("frames")),
      adapt_(p.get<bool>("adapt")), threshold_(p.get<double>("threshold")),
      max_hole_radius_m_(p.get<double>("max_hole_radius_m")) {
  tolerance_.position_m = p.get<double>("position_tolerance_m");
  tolerance_.angle_deg = p.get<double>("angle_tolerance_deg");
  readGraspCommandParams(p, gripper_, command_);
}

EpisodeResult InsertionExecutor::run(ExecutionContext& ctx) {
  world::SyntheticEnvironment& w = syntheticWorld(ctx.environment, "insertion");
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
    throw UsageError("insertion needs the peg's orientation (p1 -> tip p2) from the decoder; "
                     "use a two-point decoder such as two_point");
  const auto cmd = graspCommand(*g, per.view, gripper_, command_);
  if (!cmd) return fail("no_depth", "no depth reading at the grasp point");
  const auto hole = locateHole(per.view, max_hole_radius_m_);
  cv::Mat pic = per.view.rgb.clone();
  drawGrasp(pic, g->pixel, kColourInfo, fmt::format("{:.2f}", g->pixel.score));
  if (g->second_point_px) drawMarker(pic, *g->second_point_px, kColourInfo, "p2 (tip)");
  if (hole) drawMarker(pic, per.view.camera.robotToPixel(hole->centre), kColourTarget, "hole");
  auto figure = [&](const std::string& name, cv::Mat image, const std::string& caption, int index) {
    if (frames_ <= index) return;
    drawCaption(image, fmt::format("episode {}: {}", ctx.episode_index, caption));
    ctx.report.addFigure(fmt::format("insertion_e{:03d}_{}", ctx.episode_index, name), image);
  };
  if (!hole) {
    figure("seen", pic, "no hole found", 0);
    return fail("no_hole", "no hole found in the depth image");
  }

  // The tip direction the robot believes; turn so that it points down.
  const float d = per.view.depthAt(g->pixel.x, g->pixel.y);
  const double tip_yaw = per.view.camera.imageAngleToRobotYaw(*g->object_angle_deg, g->pixel.x, g->pixel.y, d);
  const Eigen::Vector2d tip(std::cos(tip_yaw), std::sin(tip_yaw));
  const Eigen::Vector2d left(-std::sin(cmd->yaw_rad), std::cos(cmd->yaw_rad));
  const int turn = tip.dot(left) > 0 ? -1 : +1;
  const Eigen::Vector2d over_hole = hole->centre.head<2>();

  if (const auto plan = planPick(ctx.planner, *cmd, per.view, Eigen::Vector3d(over_hole.x(), over_hole.y(), 0.15), ctx.seed);
      plan && !plan->ok()) {
    figure("seen", pic, "plan failed", 0);
    return fail("plan_failed", fmt::format("plan failed ({}{}): {}", planning::toString(plan->status),
                                           plan->failed_leg.empty() ? "" : ", leg " + plan->failed_leg, plan->reason));
  }
  SimulatedArm arm(gripper_);
  const GraspOutcome out = arm.grasp(w.scene(), *cmd);
  figure("seen", pic, toString(out.status), 0);
  if (!out.held()) return fail("grasp_" + toString(out.status), toString(out.status) + ": " + out.reason);
  const auto model = arm.held().model;
  if (model->id != w.targetIds()[0]) {
    arm.place(w.scene(), over_hole, cmd->yaw_rad);
    return fail("wrong_object", fmt::format("lifted {} instead of the peg {}", model->id, w.targetIds()[0]));
  }
  // Which object really has the hole: the one whose designated p2 lies nearest the estimate.
  int block = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < w.scene().objects.size(); ++i) {
    const auto& o = w.scene().objects[i];
    for (const auto& pt : o.model->points)
      if (pt.second_point && o.model->family != model->family) {
        const double e = (o.pose.toRobot(*pt.second_point).head<2>() - over_hole).norm();
        if (e < nearest) { nearest = e; block = int(i); }
      }
  }
  if (block < 0 || nearest > 0.03) {
    arm.place(w.scene(), over_hole, cmd->yaw_rad);
    return fail("no_hole_there", "the hole found in depth belongs to no object with a hole");
  }
  const InsertResult ins = arm.insert(w.scene(), std::size_t(block), over_hole, turn, tolerance_);
  figure("after", w.observe().rgb.clone(), toString(ins.status), 1);
  r.success = ins.ok();
  r.metrics = {{toString(ins.status), 1.0},
               {"position_error_mm", ins.position_error_m * 1000},
               {"tilt_deg", ins.tilt_deg},
               {"hole_estimate_error_mm", nearest * 1000}};
  r.message = ins.reason;
  return r;
}

}  // namespace fewgrasp::insertion
