#include "fewgrasp/execution/clear_the_way.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "fewgrasp/execution/candidate_search.h"
#include "fewgrasp/execution/held_footprint.h"

namespace fewgrasp::execution {

namespace {
cv::Rect around(const RgbdImage& view, const Eigen::Vector2d& px, double radius_m, double depth) {
  const int r = std::max(1, int(std::ceil(view.camera.metresToPixels(radius_m, depth))));
  const int u = int(std::lround(px.x())), v = int(std::lround(px.y()));
  return cv::Rect(u - r, v - r, 2 * r + 1, 2 * r + 1) & cv::Rect(0, 0, view.width(), view.height());
}
}  // namespace

std::optional<Blocker> findBlocker(const RgbdImage& view, const DecodedGrasp& target, const InstanceGrasp& cmd,
                                   const GripperModel& gripper, const CommandOptions& o) {
  const double tcp_depth = view.camera.depthOf(cmd.position);
  if (view.depth.empty() || !(tcp_depth > 0)) return std::nullopt;
  FootprintOptions fo;
  const Eigen::Vector2d target_px(target.pixel.x, target.pixel.y);
  const auto own = raisedSurfaceAt(view, target_px, around(view, target_px, fo.max_radius_m, tcp_depth), fo);
  const auto onTarget = [&](int u, int v) {
    if (!own) return false;
    const int x = u - own->roi.x, y = v - own->roi.y;
    return x >= 0 && y >= 0 && x < own->roi.width && y < own->roi.height && own->mask.at<std::uint8_t>(y, x) != 0;
  };
  // The fingers' sweep over the whole stroke, as clearOpening() checks it.
  const Eigen::Vector2d tcp = cmd.position.head<2>();
  const Eigen::Vector2d along(std::cos(cmd.yaw_rad), std::sin(cmd.yaw_rad)), across(-along.y(), along.x());
  const double half_width = 0.5 * gripper.finger_width_m + o.finger_margin_m;
  const double reach = 0.5 * gripper.stroke_m + gripper.finger_thickness_m + 2 * o.finger_margin_m;
  const double too_high = cmd.position.z() + o.finger_clearance_m;
  const cv::Rect sweep = around(view, view.camera.robotToPixel(cmd.position), reach + 0.01, tcp_depth);
  std::optional<Eigen::Vector2d> nearest;
  double nearest_d = 1e9;
  for (int v = sweep.y; v < sweep.y + sweep.height; ++v)
    for (int u = sweep.x; u < sweep.x + sweep.width; ++u) {
      const float d = view.depth.at<float>(v, u);
      if (!(d > 0)) continue;
      const Eigen::Vector3d p = view.camera.pixelToRobot(u, v, d);
      if (p.z() <= too_high || onTarget(u, v)) continue;
      const Eigen::Vector2d q = p.head<2>() - tcp;
      if (std::abs(q.dot(across)) > half_width || std::abs(q.dot(along)) > reach) continue;
      if (q.norm() < nearest_d) { nearest_d = q.norm(); nearest = Eigen::Vector2d(u, v); }
    }
  if (!nearest) return std::nullopt;
  const auto surface = raisedSurfaceAt(view, *nearest, around(view, *nearest, fo.max_radius_m, tcp_depth), fo);
  if (!surface) return std::nullopt;
  // The footprint's centroid and principal axes in the table plane; the top's height.
  std::vector<Eigen::Vector3d> pts;
  for (int y = 0; y < surface->roi.height; ++y)
    for (int x = 0; x < surface->roi.width; ++x)
      if (surface->mask.at<std::uint8_t>(y, x)) {
        const Eigen::Vector3d& p = surface->points[std::size_t(y * surface->roi.width + x)];
        if (p != Eigen::Vector3d::Zero()) pts.push_back(p);
      }
  if (pts.size() < 5) return std::nullopt;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pts) c += p.head<2>();
  c /= double(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) cov += (p.head<2>() - c) * (p.head<2>() - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const auto extent = [&](const Eigen::Vector2d& axis) {
    double lo = 1e9, hi = -1e9;
    for (const auto& p : pts) { const double t = (p.head<2>() - c).dot(axis); lo = std::min(lo, t); hi = std::max(hi, t); }
    return hi - lo;
  };
  Blocker b;
  b.centre_xy = c;
  for (const auto& p : pts) b.radius_m = std::max(b.radius_m, (p.head<2>() - c).norm());
  Eigen::Vector2d closing = eig.eigenvectors().col(0);  // the minor axis: smallest spread
  double width = extent(closing);
  if (width + o.opening_margin_m > gripper.stroke_m) {
    closing = eig.eigenvectors().col(1);
    width = extent(closing);
    if (width + o.opening_margin_m > gripper.stroke_m) return std::nullopt;
  }
  double top = 0;
  for (const auto& p : pts) top = std::max(top, p.z());
  const Eigen::Vector3d centre(c.x(), c.y(), top);
  const Eigen::Vector2d px = view.camera.robotToPixel(centre);
  const Eigen::Vector2d px_ahead = view.camera.robotToPixel(centre + Eigen::Vector3d(closing.x(), closing.y(), 0) * 0.01);
  DecodedGrasp g;
  g.branch = target.branch;
  g.pixel.x = px.x();
  g.pixel.y = px.y();
  // Image angle counter-clockwise as seen (v points down).
  g.pixel.angle_deg = wrapGraspAngleDeg(std::atan2(-(px_ahead.y() - px.y()), px_ahead.x() - px.x()) * 180.0 / M_PI);
  g.pixel.width_px = view.camera.metresToPixels(width, view.camera.depthOf(centre));
  const auto placed = refineGrasp(g, Refinement{}, view, o.depth_search_px);
  if (!placed) return std::nullopt;
  b.grasp = *placed;
  b.grasp.robot.width_m = width;
  b.grasp.robot.score = b.grasp.pixel.score = 0;
  return b;
}

}  // namespace fewgrasp::execution
