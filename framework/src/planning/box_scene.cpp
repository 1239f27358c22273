#include "fewgrasp/planning/box_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace fewgrasp::planning {

std::vector<collision::BoxObstacle> generateBoxScene(Rng& rng, const robot::RobotConfig& config,
                                                     const BoxSceneOptions& o) {
  const int n = int(rng.integer(o.min_boxes, o.max_boxes));
  std::vector<collision::BoxObstacle> boxes;
  std::vector<std::pair<Eigen::Vector2d, double>> circles;
  for (int attempt = 0; attempt < 400 && int(boxes.size()) < n; ++attempt) {
    const double a = rng.uniform(o.min_short_side, o.max_short_side);
    const double b = std::max(a, rng.uniform(o.min_long_side, o.max_long_side));
    const double h = rng.uniform(o.min_height, o.max_height);
    const double r = 0.5 * std::hypot(a, b);
    const Eigen::Vector2d c(rng.uniform(config.workspace_x[0] + r, config.workspace_x[1] - r),
                            rng.uniform(config.workspace_y[0] + r, config.workspace_y[1] - r));
    const double yaw = rng.uniform(-M_PI, M_PI);
    bool clear = true;
    for (const auto& [cc, rr] : circles) clear = clear && (c - cc).norm() > r + rr + o.min_gap;
    if (!clear) continue;
    circles.emplace_back(c, r);
    // Short side along the box's local x.
    boxes.push_back(collision::makeBox("object_" + std::to_string(boxes.size()), {c.x(), c.y(), h / 2}, {a, b, h}, yaw));
  }
  return boxes;
}

RgbdImage renderBoxes(const std::vector<collision::BoxObstacle>& boxes, const CameraModel& camera) {
  const auto& k = camera.intrinsics();
  RgbdImage img;
  img.camera = camera;
  img.depth = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(0));
  img.rgb = cv::Mat(k.height, k.width, CV_8UC3, cv::Scalar(150, 150, 150));
  const Eigen::Isometry3d& rc = camera.robotFromCamera();
  const Eigen::Vector3d o = rc.translation();
  struct Local {
    Eigen::Isometry3d inv;
    Eigen::Vector3d half;
  };
  std::vector<Local> local;
  for (const auto& b : boxes) local.push_back({b.pose.inverse(), 0.5 * b.size});
  for (int v = 0; v < k.height; ++v) {
    float* drow = img.depth.ptr<float>(v);
    cv::Vec3b* crow = img.rgb.ptr<cv::Vec3b>(v);
    for (int u = 0; u < k.width; ++u) {
      // Ray with unit camera-z component, so the ray parameter is the depth.
      const Eigen::Vector3d d = rc.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double best = d.z() < 0 ? -o.z() / d.z() : std::numeric_limits<double>::infinity();
      int hit = -1;
      for (std::size_t i = 0; i < local.size(); ++i) {
        const Eigen::Vector3d lo = local[i].inv * o, ld = local[i].inv.linear() * d;
        double t0 = 0, t1 = best;
        for (int a = 0; a < 3 && t0 <= t1; ++a) {
          if (std::abs(ld[a]) < 1e-15) {
            if (std::abs(lo[a]) > local[i].half[a]) t0 = t1 + 1;
            continue;
          }
          double ta = (-local[i].half[a] - lo[a]) / ld[a], tb = (local[i].half[a] - lo[a]) / ld[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (t0 <= t1 && t0 < best) {
          best = t0;
          hit = int(i);
        }
      }
      if (!std::isfinite(best)) continue;
      drow[u] = float(best);
      if (hit >= 0) crow[u] = cv::Vec3b(uchar(60 + 37 * hit % 180), uchar(90 + 53 * hit % 150), uchar(200 - 29 * hit % 150));
    }
  }
  return img;
}

InstanceGrasp graspAcross(const collision::BoxObstacle& box, double depth) {
  InstanceGrasp g;
  const double top = box.pose.translation().z() + 0.5 * box.size.z();
  g.position = box.pose.translation();
  g.position.z() = std::max(0.01, top - std::min(depth, 0.5 * box.size.z()));
  const Eigen::Vector3d x = box.pose.linear().col(0);
  g.yaw_rad = std::atan2(x.y(), x.x());
  g.width_m = box.size.x();
  g.score = 1.0;
  return g;
}

HeldObject heldBox(const collision::BoxObstacle& box, const InstanceGrasp& grasp) {
  HeldObject h;
  const Eigen::Vector2d offset = (box.pose.translation() - grasp.position).head<2>();
  h.centre_xy = Eigen::Rotation2Dd(-grasp.yaw_rad) * offset;
  // Every corner of the box's footprint, about its centre, whatever its yaw.
  h.radius = 0.5 * box.size.head<2>().norm();
  h.bottom_z = box.pose.translation().z() - 0.5 * box.size.z() - grasp.position.z();
  h.top_z = box.pose.translation().z() + 0.5 * box.size.z() - grasp.position.z();
  return h;
}

}  // namespace fewgrasp::planning
