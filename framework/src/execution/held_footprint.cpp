#include "fewgrasp/execution/held_footprint.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace fewgrasp::execution {

std::optional<RaisedSurface> raisedSurfaceAt(const RgbdImage& view, const Eigen::Vector2d& pixel, const cv::Rect& roi_in,
                                             const FootprintOptions& o) {
  const cv::Rect roi = roi_in & cv::Rect(0, 0, view.width(), view.height());
  if (roi.empty()) return std::nullopt;
  const int cu = int(std::lround(pixel.x())), cv_ = int(std::lround(pixel.y()));

  // Heights above the table; anything not raised (or without depth) is pushed far below so
  // that the fill, which follows bounded height steps only, cannot cross it.
  constexpr float kNotRaised = -1e9f;
  RaisedSurface r;
  r.roi = roi;
  r.points.assign(std::size_t(roi.area()), Eigen::Vector3d::Zero());
  cv::Mat height(roi.size(), CV_32F);
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x) {
      const float d = view.depth.at<float>(roi.y + y, roi.x + x);
      float h = kNotRaised;
      if (d > 0) {
        const Eigen::Vector3d p = view.camera.pixelToRobot(roi.x + x, roi.y + y, d);
        r.points[std::size_t(y * roi.width + x)] = p;
        if (p.z() >= o.min_height_m) h = float(p.z());
      }
      height.at<float>(y, x) = h;
    }

  // The seed: the pixel, or the nearest raised pixel (a grasp across a handle's gap).
  std::optional<cv::Point> seed;
  const int s = int(std::ceil(o.seed_search_px));
  double best = 1e18;
  for (int dy = -s; dy <= s; ++dy)
    for (int dx = -s; dx <= s; ++dx) {
      const int x = cu - roi.x + dx, y = cv_ - roi.y + dy;
      if (x < 0 || y < 0 || x >= roi.width || y >= roi.height || height.at<float>(y, x) == kNotRaised) continue;
      const double d2 = dx * dx + dy * dy;
      if (d2 <= o.seed_search_px * o.seed_search_px + 1e-9 && d2 < best) { best = d2; seed = cv::Point(x, y); }
    }
  if (!seed) return std::nullopt;

  cv::Mat mask = cv::Mat::zeros(roi.height + 2, roi.width + 2, CV_8U);
  const auto step = cv::Scalar(o.max_step_m);
  cv::floodFill(height, mask, *seed, cv::Scalar(), nullptr, step, step, 4 | cv::FLOODFILL_MASK_ONLY | (1 << 8));
  r.mask = mask(cv::Rect(1, 1, roi.width, roi.height)).clone();
  return r;
}

std::optional<HeldFootprint> heldFootprint(const RgbdImage& view, const PlanarGrasp& pixel,
                                           const InstanceGrasp& command, const FootprintOptions& o) {
  const float centre_depth = view.depthAt(pixel.x, pixel.y);
  const double depth_guess = centre_depth > 0 ? centre_depth : view.camera.depthOf(command.position);
  const int r = std::max(1, int(std::ceil(view.camera.metresToPixels(o.max_radius_m, depth_guess))));
  const int cu = int(std::lround(pixel.x)), cv_ = int(std::lround(pixel.y));
  const auto surface =
      raisedSurfaceAt(view, Eigen::Vector2d(pixel.x, pixel.y), cv::Rect(cu - r, cv_ - r, 2 * r + 1, 2 * r + 1), o);
  if (!surface) return std::nullopt;

  // Centroid and radius of the filled pixels' robot-frame positions, within the search circle.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> xy;
  double top = 0;
  const Eigen::Vector2d tcp = command.position.head<2>();
  for (int y = 0; y < surface->roi.height; ++y)
    for (int x = 0; x < surface->roi.width; ++x) {
      if (!surface->mask.at<uchar>(y, x)) continue;
      const Eigen::Vector3d& p3 = surface->points[std::size_t(y * surface->roi.width + x)];
      const Eigen::Vector2d p = p3.head<2>();
      if ((p - tcp).norm() > o.max_radius_m) continue;
      xy.push_back(p);
      top = std::max(top, p3.z());
      sum += p;
    }
  if (xy.empty()) return std::nullopt;
  HeldFootprint f;
  const Eigen::Vector2d centroid = sum / double(xy.size());
  const Eigen::Rotation2Dd to_gripper(-command.yaw_rad);
  for (const auto& p : xy) {
    f.radius_m = std::max(f.radius_m, (p - centroid).norm());
    const Eigen::Vector2d q = to_gripper * (p - centroid);
    f.extent_lo_m = f.extent_lo_m.cwiseMin(q);
    f.extent_hi_m = f.extent_hi_m.cwiseMax(q);
  }
  f.centre_m = to_gripper * (centroid - tcp);
  f.top_m = top;
  return f;
}

std::optional<planning::HeldObject> heldObject(const RgbdImage& view, const PlanarGrasp& pixel,
                                               const InstanceGrasp& command, const FootprintOptions& options) {
  const auto f = heldFootprint(view, pixel, command, options);
  if (!f) return std::nullopt;
  planning::HeldObject h;
  h.centre_xy = f->centre_m;
  h.radius = f->radius_m + kHeldObjectMargin;
  // It stood on the table (z = 0): everything from there up to its top comes along.
  h.bottom_z = -command.position.z();
  h.top_z = std::max(f->top_m, command.position.z() + 1e-3) - command.position.z();
  return h;
}

Eigen::Vector2d tcpForObjectAt(const Eigen::Vector2d& object_xy, double place_yaw_rad, const HeldFootprint& f) {
  return object_xy - Eigen::Rotation2Dd(place_yaw_rad) * f.centre_m;
}

}  // namespace fewgrasp::execution
