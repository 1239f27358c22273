#include "insertion_executor.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/depth_search.h"
#include "fewgrasp/execution/episode.h"
#include "fewgrasp/execution/frames.h"
#include "fewgrasp/execution/grasp_candidates.h"
#include "fewgrasp/execution/grasp_command_params.h"
#include "fewgrasp/physics/physics_choice.h"
#include "fewgrasp/execution/in_hand_estimate.h"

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
  s.flag("refine_pose", true,
         "refine p1, p2 and the peg's axis in depth, grasp across the refined axis and refuse a pose the depth "
         "contradicts; false: the decoded grasp as it is, the TCP straight over the hole");
  s.number("min_elongation", 1.5, "the peg's outline in depth must be at least this much longer than wide")
      .range(1.0, 20.0);
  s.flag("tip_by_width", true,
         "the clearly narrower end in depth (the tip beside the knob) is the tip, whichever end the decoder's p2 is at");
  s.number("max_axis_disagreement_deg", 30.0, "largest angle between the decoded p1 -> p2 and the axis in depth")
      .range(0.0, 180.0);
  s.integer("grasp_candidates", 5, "grasps along the refined shaft tried in turn when the planner refuses one")
      .range(1, 20);
  s.number("candidate_step_m", 0.008, "spacing of those grasps along the axis").range(0.001, 0.05);
  s.number("search_time_s", 15.0, "longest compliant spiral search on contact (0 = one push, no search)")
      .range(0.0, 120.0);
  s.number("search_radius_m", 0.006, "the spiral goes at most this far from where the tip came down").range(0.0, 0.03);
  s.number("spiral_pitch_m", 0.0015, "the spiral's radius grows by this each turn").range(0.0002, 0.01);
  s.number("search_speed_m_s", 0.005, "sliding speed along the spiral").range(0.0005, 0.1);
  s.number("contact_force_n", 10.0, "force threshold that stops the descent on contact and presses the search")
      .range(0.5, 100.0);
  s.integer("frames", 2, "PNG frames written per episode (0 = none)").range(0, 10);
  addGraspCommandParams(s);
  physics::addPhysicsParam(s);
  return s;
}

InsertionExecutor::InsertionExecutor(const plugin::Params& p)
    : shots_(p.get<int>("shots")), branch_(p.get<int>("branch")), frames_(p.get<int>("frames")),
      grasp_candidates_(p.get<int>("grasp_candidates")), adapt_(p.get<bool>("adapt")),
      refine_pose_(p.get<bool>("refine_pose")), threshold_(p.get<double>("threshold")),
      max_hole_radius_m_(p.get<double>("max_hole_radius_m")), candidate_step_m_(p.get<double>("candidate_step_m")) {
  tolerance_.position_m = p.get<double>("position_tolerance_m");
  tolerance_.angle_deg = p.get<double>("angle_tolerance_deg");
  search_.max_time_s = p.get<double>("search_time_s");
  search_.max_radius_m = p.get<double>("search_radius_m");
  search_.spiral_pitch_m = p.get<double>("spiral_pitch_m");
  search_.speed_m_s = p.get<double>("search_speed_m_s");
  search_.contact_force_n = p.get<double>("contact_force_n");
  pose_options_.min_elongation = p.get<double>("min_elongation");
  pose_options_.max_axis_disagreement_deg = p.get<double>("max_axis_disagreement_deg");
  pose_options_.head_end.by_width = p.get<bool>("tip_by_width");
  readGraspCommandParams(p, gripper_, command_);
  physics_ = physics::graspEvaluatorFrom(p);
}

EpisodeResult InsertionExecutor::run(ExecutionContext& ctx) {
  EpisodeResult r = attempt(ctx);
  log_.addOutcome(r.success);
  log_.publish(ctx.report);
  return r;
}

EpisodeResult InsertionExecutor::attempt(ExecutionContext& ctx) {
  world::SyntheticEnvironment& w = syntheticWorld(ctx.environment, "insertion");
  if (!adapt_) ctx.policy.reset();
  else if (ctx.policy.info().needs_support) ctx.policy.adapt(w.support(shots_));
  EpisodeResult r;
  std::string pose_line;
  auto fail = [&](const std::string& status, const std::string& why) {
    r.success = false;
    r.metrics.emplace_back(status, 1.0);
    r.message = pose_line.empty() ? why : why + "; " + pose_line;
    return r;
  };

  const Perception per = perceive(w, ctx.policy, ctx.decoder);
  const DecodedGrasp* g = bestGrasp(per.grasps, branch_, threshold_);
  if (!g) return fail("not_found", fmt::format("no grasp of branch {} at or above {:.2f}", branch_, threshold_));
  if (!g->object_angle_deg || !g->second_point_px)
    throw UsageError("insertion needs the peg's orientation (p1 -> tip p2) from the decoder; "
                     "use a two-point decoder such as two_point");

  // The peg's pose: as decoded, refined in depth, and both against the world's truth.
  const DecodedPose dec = decodedPose(*g, per.view);
  const int truth = nearestInstance(w.scene(), w.targetIds()[0], dec.p1);
  std::optional<RefinedPose> pose;
  PoseRefinement refined;
  if (refine_pose_) {
    refined = refinePose(per.view, *g, pose_options_);
    if (refined.pose) pose = refined.pose;
    if (pose) r.metrics.emplace_back("tip_turned", pose->head_turned ? 1.0 : 0.0);
  }
  if (truth >= 0 && hasSecondPoint(*w.scene().objects[std::size_t(truth)].model)) {
    pose_line = log_.addPoseOf(dec, pose, w.scene().objects[std::size_t(truth)], r.metrics);
  }
  if (refine_pose_ && !refined.ok()) return fail(toString(refined.refusal), "refused before moving: " + refined.reason);

  auto hole = locateHole(per.view, max_hole_radius_m_);
  if (hole)
    if (const auto rim = refineHoleRim(per.view, *hole, max_hole_radius_m_)) hole = rim;
  cv::Mat pic = per.view.rgb.clone();
  auto figure = [&](const std::string& name, cv::Mat image, const std::string& caption, int index) {
    if (frames_ <= index) return;
    drawCaption(image, fmt::format("episode {}: {}", ctx.episode_index, caption));
    ctx.report.addFigure(fmt::format("insertion_e{:03d}_{}", ctx.episode_index, name), image);
  };
  if (hole) drawMarker(pic, per.view.camera.robotToPixel(hole->centre), kColourTarget, "hole");
  if (!hole) {
    drawGrasp(pic, g->pixel, kColourInfo, fmt::format("{:.2f}", g->pixel.score));
    figure("seen", pic, "no hole found", 0);
    return fail("no_hole", "no hole found in the depth image");
  }
  const Eigen::Vector2d hole_xy = hole->centre.head<2>();

  // Grasps to try: across the refined axis at p1, then along the shaft either side of it.
  std::vector<DecodedGrasp> tries;
  if (pose)
    for (const double along : graspOffsetsAlongAxis(*pose, grasp_candidates_, candidate_step_m_))
      tries.push_back(refinedGrasp(*g, *pose, per.view, along));
  else
    tries.push_back(*g);
  std::optional<InstanceGrasp> cmd;
  DecodedGrasp chosen;
  int turn = 1;
  Eigen::Vector2d tcp_target = hole_xy;
  std::string refused;
  int candidate = 0;
  for (std::size_t k = 0; k < tries.size() && !cmd; ++k) {
    const auto c = graspCommand(tries[k], per.view, gripper_, command_);
    if (!c) continue;
    // The tip direction the robot believes; turn so that it points down.
    Eigen::Vector2d tip_dir = pose ? pose->axis : Eigen::Vector2d::Zero();
    if (!pose) {
      const float d = per.view.depthAt(g->pixel.x, g->pixel.y);
      const double yaw = per.view.camera.imageAngleToRobotYaw(*g->object_angle_deg, g->pixel.x, g->pixel.y, d);
      tip_dir = {std::cos(yaw), std::sin(yaw)};
    }
    const Eigen::Vector2d left(-std::sin(c->yaw_rad), std::cos(c->yaw_rad));
    const int t = tip_dir.dot(left) > 0 ? -1 : +1;
    // Bring the predicted tip, not the TCP, over the hole.
    const Eigen::Vector2d target =
        pose ? Eigen::Vector2d(hole_xy - estimateTurnedSecondPoint(*pose, *c, t).turned_offset.head<2>()) : hole_xy;
    const auto plan = planPick(ctx.planner, *c, per.view, Eigen::Vector3d(target.x(), target.y(), 0.15), ctx.seed);
    if (plan && !plan->ok()) {
      refused = fmt::format("plan failed ({}{}): {}", planning::toString(plan->status),
                            plan->failed_leg.empty() ? "" : ", leg " + plan->failed_leg, plan->reason);
      continue;
    }
    cmd = c;
    chosen = tries[k];
    turn = t;
    tcp_target = target;
    candidate = int(k);
  }
  if (!cmd) {
    drawGrasp(pic, tries.front().pixel, kColourFailure, fmt::format("{:.2f}", g->pixel.score));
    figure("seen", pic, refused.empty() ? "no depth" : "plan failed", 0);
    if (refused.empty()) return fail("no_depth", "no depth reading at the grasp point");
    return fail("plan_failed", fmt::format("{} grasp(s) along the peg refused; the last: {}", tries.size(), refused));
  }
  r.metrics.emplace_back("grasp_candidate", candidate);
  drawGrasp(pic, chosen.pixel, kColourInfo, fmt::format("{:.2f}", g->pixel.score));
  if (chosen.second_point_px) drawMarker(pic, *chosen.second_point_px, kColourInfo, "p2 (tip)");

  SimulatedArm arm(gripper_, physics_);
  const GraspOutcome out = arm.grasp(w.scene(), *cmd);
  figure("seen", pic, toString(out.status), 0);
  if (!out.held()) return fail("grasp_" + toString(out.status), toString(out.status) + ": " + out.reason);
  const auto model = arm.held().model;
  if (model->id != w.targetIds()[0]) {
    arm.place(w.scene(), tcp_target, cmd->yaw_rad);
    return fail("wrong_object", fmt::format("lifted {} instead of the peg {}", model->id, w.targetIds()[0]));
  }
  // Which object really has the hole: the one whose designated p2 lies nearest the estimate.
  int block = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < w.scene().objects.size(); ++i) {
    const auto& o = w.scene().objects[i];
    for (const auto& pt : o.model->points)
      if (pt.second_point && o.model->family != model->family) {
        const double e = (o.pose.toRobot(*pt.second_point).head<2>() - hole_xy).norm();
        if (e < nearest) { nearest = e; block = int(i); }
      }
  }
  if (block < 0 || nearest > 0.03) {
    arm.place(w.scene(), tcp_target, cmd->yaw_rad);
    return fail("no_hole_there", "the hole found in depth belongs to no object with a hole");
  }
  log_.addValue("hole centre error", "mm", nearest * 1000);
  r.metrics.emplace_back("hole_estimate_error_mm", nearest * 1000);
  // How far the predicted tip is from where it really sits in the hand.
  for (const auto& pt : model->points)
    if (pt.second_point && pose) {
      const Eigen::Vector3d real = arm.turnedOffset(*pt.second_point, turn);
      const Eigen::Vector3d guess = estimateTurnedSecondPoint(*pose, *cmd, turn).turned_offset;
      const double e = (real - guess).head<2>().norm() * 1000;
      log_.addValue("in-hand tip error", "mm", e);
      r.metrics.emplace_back("in_hand_error_mm", e);
      break;
    }
  const InsertResult ins = arm.insert(w.scene(), std::size_t(block), tcp_target, turn, tolerance_, search_);
  log_.addValue("tip from the hole's centre at contact", "mm", ins.contact_error_m * 1000, tolerance_.position_m * 1000);
  figure("after", w.observe().rgb.clone(), toString(ins.status), 1);
  r.success = ins.ok();
  r.metrics.insert(r.metrics.begin(), {toString(ins.status), 1.0});
  r.metrics.insert(r.metrics.end(), {{"position_error_mm", ins.position_error_m * 1000},
                                     {"contact_error_mm", ins.contact_error_m * 1000},
                                     {"tilt_deg", ins.tilt_deg},
                                     {"search_time_s", ins.search_time_s}});
  r.message = pose_line.empty() ? ins.reason : ins.reason + "; " + pose_line;
  return r;
}

}  // namespace fewgrasp::insertion
