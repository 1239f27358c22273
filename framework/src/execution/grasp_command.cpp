#include "fewgrasp/execution/grasp_command.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fewgrasp/execution/grasp_outcome.h"

namespace fewgrasp::execution {

std::optional<double> surfaceHeight(const RgbdImage& view, double u, double v, double search_px) {
  const int cu = int(std::lround(u)), cv_ = int(std::lround(v));
  const int r = int(std::ceil(std::max(0.0, search_px)));
  double best_d2 = 1e18;
  std::optional<double> z;
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      const int x = cu + du, y = cv_ + dv;
      if (x < 0 || y < 0 || x >= view.depth.cols || y >= view.depth.rows) continue;
      const double d2 = double(du * du + dv * dv);
      if (d2 > search_px * search_px + 1e-9 || d2 >= best_d2) continue;
      const float depth = view.depth.at<float>(y, x);
      if (!(depth > 0)) continue;
      best_d2 = d2;
      z = view.camera.pixelToRobot(x, y, depth).z();
    }
  return z;
}

std::optional<double> clearOpening(const RgbdImage& view, const InstanceGrasp& cmd, const GripperModel& gripper,
                                   double clearance_m, double margin_m) {
  const Eigen::Vector2d tcp = cmd.position.head<2>();
  const Eigen::Vector2d along(std::cos(cmd.yaw_rad), std::sin(cmd.yaw_rad)), across(-along.y(), along.x());
  const double thickness = gripper.finger_thickness_m + 2 * margin_m, half_width = 0.5 * gripper.finger_width_m + margin_m;
  const double reach = 0.5 * gripper.stroke_m + thickness;
  // The pixels that can see the fingers' sweep: a square around the TCP, sized at the TCP's
  // depth (nearer surfaces look larger, but lie inside it too for the heights on a table).
  const double tcp_depth = view.camera.depthOf(cmd.position);
  if (!(tcp_depth > 0)) return std::nullopt;
  const Eigen::Vector2d c = view.camera.robotToPixel(cmd.position);
  const int r = int(std::ceil(view.camera.metresToPixels(reach + 0.01, tcp_depth)));
  // Distances from the TCP, along the closing direction, of surface too high for a finger,
  // per side (0: +along, 1: -along).
  std::vector<double> blocked[2];
  const double too_high = cmd.position.z() + clearance_m;
  for (int v = std::max(0, int(c.y()) - r); v <= std::min(view.depth.rows - 1, int(c.y()) + r); ++v)
    for (int u = std::max(0, int(c.x()) - r); u <= std::min(view.depth.cols - 1, int(c.x()) + r); ++u) {
      const float d = view.depth.at<float>(v, u);
      if (!(d > 0)) continue;
      const Eigen::Vector3d p = view.camera.pixelToRobot(u, v, d);
      if (p.z() <= too_high) continue;
      const Eigen::Vector2d q = p.head<2>() - tcp;
      const double a = q.dot(along), b = q.dot(across);
      if (std::abs(b) > half_width || std::abs(a) > reach) continue;
      blocked[a >= 0 ? 0 : 1].push_back(std::abs(a));
    }
  // Per side, the first pad position h >= the current half opening whose grown finger
  // [h - margin, h - margin + thickness] covers no blocked point; a pixel is about a
  // millimetre, so step a millimetre past each.
  constexpr double kPast = 0.001;
  double half = 0.5 * cmd.width_m;
  for (auto& side : blocked) {
    std::sort(side.begin(), side.end());
    double h = 0.5 * cmd.width_m;
    for (const double d : side) {
      if (d < h - margin_m) continue;
      if (d > h - margin_m + thickness) break;
      h = d + margin_m + kPast;
    }
    half = std::max(half, h);
  }
  if (2 * half > gripper.stroke_m + 1e-9) return std::nullopt;
  return 2 * half;
}

std::optional<InstanceGrasp> graspCommand(const DecodedGrasp& g, const RgbdImage& view, const GripperModel& gripper,
                                          const CommandOptions& o) {
  const auto surface = surfaceHeight(view, g.pixel.x, g.pixel.y, o.depth_search_px);
  if (!surface) return std::nullopt;
  InstanceGrasp cmd = g.robot;
  cmd.position.z() = graspTipHeight(*surface, o.finger_depth_m, o.min_tip_m);
  cmd.width_m = std::clamp(g.robot.width_m + o.opening_margin_m, 0.005, gripper.stroke_m);
  cmd.score = g.pixel.score;
  if (o.widen_to_clear) {
    auto clear = clearOpening(view, cmd, gripper, o.finger_clearance_m, o.finger_margin_m);
    if (!clear && o.raise_to_clear) {
      // The surface under a finger is higher than the tips on either side of every opening:
      // the part rests on something. Go only as deep as the depth image shows room for.
      // Raised tips keep 3 mm above what lies under the fingers, not the clearance's 2 mm
      // below: the pads must close above the supporting object, not graze it.
      constexpr double kStepUp = 0.003, kAbove = 0.003;
      const double highest = *surface - o.min_grip_depth_m;
      InstanceGrasp raised = cmd;
      for (raised.position.z() = cmd.position.z() + kStepUp; raised.position.z() <= highest + 1e-9;
           raised.position.z() += kStepUp)
        if ((clear = clearOpening(view, raised, gripper, -kAbove, o.finger_margin_m))) {
          cmd.position.z() = raised.position.z();
          break;
        }
    }
    if (clear) cmd.width_m = *clear;
  }
  return cmd;
}

}  // namespace fewgrasp::execution
