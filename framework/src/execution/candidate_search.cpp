#include "fewgrasp/execution/candidate_search.h"

#include "fewgrasp/execution/held_footprint.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace fewgrasp::execution {

std::vector<const DecodedGrasp*> rankedGrasps(const std::vector<DecodedGrasp>& grasps, int branch, double threshold,
                                              const std::vector<Eigen::Vector2d>& excluded, double exclusion_px) {
  std::vector<const DecodedGrasp*> out;
  for (const auto& g : grasps) {
    if (g.branch != branch || g.pixel.score < threshold) continue;
    const Eigen::Vector2d px(g.pixel.x, g.pixel.y);
    const bool skip = std::any_of(excluded.begin(), excluded.end(),
                                  [&](const Eigen::Vector2d& e) { return (px - e).norm() < exclusion_px; });
    if (!skip) out.push_back(&g);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const DecodedGrasp* a, const DecodedGrasp* b) { return a->pixel.score > b->pixel.score; });
  return out;
}

std::string Refinement::describe() const {
  std::vector<std::string> parts;
  if (turn_deg != 0) parts.push_back(fmt::format("turned {:+.0f} deg", turn_deg));
  if (across_m != 0) parts.push_back(fmt::format("moved {:+.0f} mm across", 1000 * across_m));
  if (along_m != 0) parts.push_back(fmt::format("moved {:+.0f} mm along", 1000 * along_m));
  if (parts.empty()) return "as decoded";
  std::string s = parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i) s += ", " + parts[i];
  return s;
}

std::vector<Refinement> defaultRefinements() {
  return {{0, 0, 12}, {0, 0, -12}, {0, 0.008, 0}, {0, -0.008, 0}, {0, 0, 20},
          {0, 0, -20}, {0, 0.016, 0}, {0, -0.016, 0}, {0.005, 0, 0}, {-0.005, 0, 0}};
}

namespace {

/// The depth at (u, v), or the nearest valid reading within `radius` px; 0 if none.
double nearestDepth(const RgbdImage& view, double u, double v, double radius) {
  const int cu = int(std::lround(u)), cv_ = int(std::lround(v));
  const int r = int(std::ceil(std::max(0.0, radius)));
  double best = 0, best_d2 = 1e18;
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      const int x = cu + du, y = cv_ + dv;
      if (x < 0 || y < 0 || x >= view.depth.cols || y >= view.depth.rows) continue;
      const double d2 = double(du * du + dv * dv);
      if (d2 > radius * radius + 1e-9 || d2 >= best_d2) continue;
      const float d = view.depth.at<float>(y, x);
      if (d > 0) { best = d; best_d2 = d2; }
    }
  return best;
}

}  // namespace

std::optional<DecodedGrasp> refineGrasp(const DecodedGrasp& g, const Refinement& r, const RgbdImage& view,
                                        double depth_search_px) {
  if (view.depth.empty()) return std::nullopt;
  const double d0 = nearestDepth(view, g.pixel.x, g.pixel.y, depth_search_px);
  if (!(d0 > 0)) return std::nullopt;
  // The image angle runs counter-clockwise as seen, with v pointing down.
  const double a = g.pixel.angle_deg * M_PI / 180.0;
  const Eigen::Vector2d along(std::cos(a), -std::sin(a)), across(std::sin(a), std::cos(a));
  const Eigen::Vector2d px = Eigen::Vector2d(g.pixel.x, g.pixel.y) +
                             view.camera.metresToPixels(r.along_m, d0) * along +
                             view.camera.metresToPixels(r.across_m, d0) * across;
  if (px.x() < 0 || px.y() < 0 || px.x() > view.width() - 1 || px.y() > view.height() - 1) return std::nullopt;
  const double d = nearestDepth(view, px.x(), px.y(), depth_search_px);
  if (!(d > 0)) return std::nullopt;
  DecodedGrasp out = g;
  out.pixel.x = px.x();
  out.pixel.y = px.y();
  out.pixel.angle_deg = wrapGraspAngleDeg(g.pixel.angle_deg + r.turn_deg);
  out.robot.position = view.camera.pixelToRobot(px.x(), px.y(), d);
  out.robot.yaw_rad = view.camera.imageAngleToRobotYaw(out.pixel.angle_deg, px.x(), px.y(), d);
  return out;
}

CandidateSearch findFeasibleGrasp(const std::vector<const DecodedGrasp*>& candidates, const RgbdImage& view,
                                  const GripperModel& gripper, const CommandOptions& command,
                                  const MotionPlanner* planner, const PlaceFor& place, double place_z,
                                  std::uint64_t seed, const FeasibilityOptions& o) {
  CandidateSearch s;
  // One pose: "" when feasible, else the cause, with the reason in `why`.
  const auto test = [&](const DecodedGrasp& g, std::optional<FeasibleGrasp>& ok, std::string& why) -> std::string {
    const auto cmd = graspCommand(g, view, gripper, command);
    if (!cmd) {
      why = "no depth reading near the grasp";
      return "no_depth";
    }
    if (o.check_fingers && !clearOpening(view, *cmd, gripper, command.finger_clearance_m, command.finger_margin_m)) {
      why = fmt::format("no opening within the {:.0f} mm stroke keeps both fingers off the surface seen in depth",
                        1000 * gripper.stroke_m);
      return "fingers_blocked";
    }
    const PlaceTarget target = place(g, *cmd);
    if (planner) {
      planning::PickPlaceRequest r;
      r.grasp = *cmd;
      r.scene = &view;
      r.place = Eigen::Vector3d(target.xy.x(), target.xy.y(), place_z);
      r.seed = seed + std::uint64_t(s.plans++);
      r.held_object = heldObject(view, g.pixel, *cmd);  // transport and place check what it carries
      const planning::PickPlacePlan plan = planner->planPickPlace(r);
      if (!plan.ok()) {
        why = fmt::format("plan failed ({}{}): {}", planning::toString(plan.status),
                          plan.failed_leg.empty() ? "" : ", leg " + plan.failed_leg, plan.reason);
        return "plan_" + planning::toString(plan.status);
      }
    }
    FeasibleGrasp f;
    f.grasp = g;
    f.command = *cmd;
    f.place = target;
    ok = f;
    return "";
  };
  const int n = std::min<int>(int(candidates.size()), std::max(0, o.max_candidates));
  for (int k = 0; k < n; ++k) {
    const DecodedGrasp& g = *candidates[std::size_t(k)];
    std::optional<FeasibleGrasp> ok;
    std::string why;
    const std::string cause = test(g, ok, why);
    if (cause.empty()) {
      ok->rank = k;
      s.chosen = ok;
      return s;
    }
    if (o.refine && cause != "no_depth")
      for (const Refinement& r : o.refinements) {
        const auto refined = refineGrasp(g, r, view, command.depth_search_px);
        if (!refined) continue;
        std::string ignored;
        if (test(*refined, ok, ignored).empty()) {
          ok->rank = k;
          ok->refinement = r;
          s.chosen = ok;
          return s;
        }
      }
    s.refusals.push_back({k, cause, why});
  }
  return s;
}

}  // namespace fewgrasp::execution
