#include "fewgrasp/execution/grasp_command.h"

#include <algorithm>
#include <cmath>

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

std::optional<InstanceGrasp> graspCommand(const DecodedGrasp& g, const RgbdImage& view, const GripperModel& gripper,
                                          const CommandOptions& o) {
  const auto surface = surfaceHeight(view, g.pixel.x, g.pixel.y, o.depth_search_px);
  if (!surface) return std::nullopt;
  InstanceGrasp cmd = g.robot;
  cmd.position.z() = graspTipHeight(*surface, o.finger_depth_m, o.min_tip_m);
  cmd.width_m = std::clamp(g.robot.width_m + o.opening_margin_m, 0.005, gripper.stroke_m);
  cmd.score = g.pixel.score;
  return cmd;
}

}  // namespace fewgrasp::execution
