#include "fewgrasp/execution/depth_search.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/execution/grasp_command.h"

namespace fewgrasp::execution {
namespace {

// Robot-frame height of every pixel (NaN without depth).
cv::Mat heights(const RgbdImage& view) {
  cv::Mat h(view.depth.size(), CV_32FC1);
  for (int v = 0; v < h.rows; ++v)
    for (int u = 0; u < h.cols; ++u) {
      const float d = view.depth.at<float>(v, u);
      h.at<float>(v, u) = d > 0 ? float(view.camera.pixelToRobot(u, v, d).z()) : std::nanf("");
    }
  return h;
}

}  // namespace

std::optional<Eigen::Vector2d> freeSpot(const RgbdImage& view, const Eigen::Vector2d& preferred, double radius,
                                        double max_height) {
  std::vector<Eigen::Vector2d> candidates;
  for (double x = 0.25; x <= 0.65 + 1e-9; x += 0.005)
    for (double y = -0.20; y <= 0.20 + 1e-9; y += 0.005) candidates.emplace_back(x, y);
  std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
    return (a - preferred).squaredNorm() < (b - preferred).squaredNorm();
  });
  for (const auto& c : candidates) {
    bool free = true;
    for (int ring = 0; ring <= 3 && free; ++ring) {
      const double r = radius * ring / 3.0;
      const int n = ring == 0 ? 1 : 8 * ring;
      for (int k = 0; k < n && free; ++k) {
        const double a = 2 * M_PI * k / n;
        const Eigen::Vector3d p(c.x() + r * std::cos(a), c.y() + r * std::sin(a), 0.0);
        const Eigen::Vector2d px = view.camera.robotToPixel(p);
        if (px.x() < 0 || px.y() < 0 || px.x() > view.width() - 1 || px.y() > view.height() - 1) { free = false; break; }
        const auto z = surfaceHeight(view, px.x(), px.y(), 2.0);
        free = z && *z < max_height;
      }
    }
    if (free) return c;
  }
  return std::nullopt;
}

std::optional<HoleEstimate> locateHole(const RgbdImage& view, double max_radius_m, double min_rim_m) {
  const cv::Mat h = heights(view);
  const float centre_depth = view.depthAt(view.width() / 2.0, view.height() / 2.0);
  const int R = int(std::ceil(view.camera.metresToPixels(max_radius_m, centre_depth > 0 ? centre_depth : 0.6)));
  constexpr int kRays = 16;
  cv::Mat mask = cv::Mat::zeros(h.size(), CV_8UC1);
  cv::Mat rim(h.size(), CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < h.rows; v += 2)
    for (int u = 0; u < h.cols; u += 2) {
      const float z = h.at<float>(v, u);
      if (std::isnan(z)) continue;
      float lowest_rim = 1e9f;
      bool enclosed = true;
      for (int k = 0; k < kRays && enclosed; ++k) {
        const double a = 2 * M_PI * k / kRays;
        bool hit = false;
        for (int s = 1; s <= R && !hit; ++s) {
          const int x = u + int(std::lround(s * std::cos(a))), y = v + int(std::lround(s * std::sin(a)));
          if (x < 0 || y < 0 || x >= h.cols || y >= h.rows) break;
          const float q = h.at<float>(y, x);
          if (q >= min_rim_m && q > 3 * z) { hit = true; lowest_rim = std::min(lowest_rim, q); }
        }
        enclosed = hit;
      }
      if (!enclosed) continue;
      mask.at<uchar>(v, u) = 255;
      rim.at<float>(v, u) = lowest_rim;
    }
  // Sampled every second pixel: close the grid so a hole is one component.
  cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, centroids;  // NOLINT
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = -1;
  for (int i = 1; i < n; ++i)
    if (best < 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  if (best < 0) return std::nullopt;
  // Seen in perspective, the visible floor of a hole is shifted away from the camera (one
  // inner wall shows, the other hides floor). The mouth is not: around the floor's centroid,
  // the nearest top-face point (placed in 3-D by its depth) in each of 36 directions traces
  // the mouth's edge, whose mean is its centre; twice, from the better centre.
  const cv::Rect box(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                     stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
  const cv::Rect window = cv::Rect(box.x - R, box.y - R, box.width + 2 * R, box.height + 2 * R) & cv::Rect(0, 0, h.cols, h.rows);
  float top = 0;
  for (int v = window.y; v < window.y + window.height; ++v)
    for (int u = window.x; u < window.x + window.width; ++u)
      if (!std::isnan(h.at<float>(v, u))) top = std::max(top, h.at<float>(v, u));
  std::vector<Eigen::Vector2d> rim_points;
  for (int v = window.y; v < window.y + window.height; ++v)
    for (int u = window.x; u < window.x + window.width; ++u)
      if (h.at<float>(v, u) >= 0.9f * top)
        rim_points.push_back(view.camera.pixelToRobot(u, v, view.depth.at<float>(v, u)).head<2>());
  const double cu = centroids.at<double>(best, 0), cv_ = centroids.at<double>(best, 1);
  const float d = view.depthAt(cu, cv_);
  if (!(d > 0) || rim_points.empty()) return std::nullopt;
  HoleEstimate e;
  e.centre = view.camera.pixelToRobot(cu, cv_, d);
  Eigen::Vector2d c = e.centre.head<2>();
  for (int pass = 0; pass < 2; ++pass) {
    constexpr int kBins = 36;
    std::vector<double> nearest(kBins, 1e9);
    std::vector<Eigen::Vector2d> edge(kBins);
    for (const auto& p : rim_points) {
      const Eigen::Vector2d r = p - c;
      const int bin = int(std::floor((std::atan2(r.y(), r.x()) + M_PI) / (2 * M_PI) * kBins)) % kBins;
      if (r.norm() < nearest[std::size_t(bin)]) { nearest[std::size_t(bin)] = r.norm(); edge[std::size_t(bin)] = p; }
    }
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n_edge = 0;
    for (int b = 0; b < kBins; ++b)
      if (nearest[std::size_t(b)] < 1e9) { sum += edge[std::size_t(b)]; ++n_edge; }
    if (n_edge < kBins / 2) break;  // not enclosed by the top face: keep the floor's centroid
    c = sum / n_edge;
  }
  e.centre.head<2>() = c;
  const double area_px = stats.at<int>(best, cv::CC_STAT_AREA);
  e.radius_m = view.camera.pixelsToMetres(std::sqrt(area_px / M_PI), d);
  e.rim_height_m = top;
  return e;
}

std::optional<HoleEstimate> refineHoleRim(const RgbdImage& view, const HoleEstimate& coarse, double max_radius_m) {
  const Eigen::Vector2d px = view.camera.robotToPixel(Eigen::Vector3d(coarse.centre.x(), coarse.centre.y(), coarse.rim_height_m));
  const double d = view.camera.depthOf(Eigen::Vector3d(coarse.centre.x(), coarse.centre.y(), coarse.rim_height_m));
  const int R = int(std::ceil(view.camera.metresToPixels(max_radius_m + 0.005, d))) + 2;
  const cv::Rect window =
      cv::Rect(int(px.x()) - R, int(px.y()) - R, 2 * R + 1, 2 * R + 1) & cv::Rect(0, 0, view.width(), view.height());
  if (window.empty()) return std::nullopt;
  // Heights in the window; the top face is within 3 mm of the rim's height.
  cv::Mat h(window.size(), CV_32FC1);
  std::vector<Eigen::Vector2d> xy(std::size_t(window.area()));
  for (int v = 0; v < window.height; ++v)
    for (int u = 0; u < window.width; ++u) {
      const float dd = view.depth.at<float>(window.y + v, window.x + u);
      if (!(dd > 0)) { h.at<float>(v, u) = std::nanf(""); continue; }
      const Eigen::Vector3d p = view.camera.pixelToRobot(window.x + u, window.y + v, dd);
      h.at<float>(v, u) = float(p.z());
      xy[std::size_t(v * window.width + u)] = p.head<2>();
    }
  const float top = float(coarse.rim_height_m);
  std::vector<Eigen::Vector2d> edge;
  for (int v = 1; v + 1 < window.height; ++v)
    for (int u = 1; u + 1 < window.width; ++u) {
      const float z = h.at<float>(v, u);
      if (std::isnan(z) || z < top - 0.003f) continue;
      bool lower = false;
      for (const auto& [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const float q = h.at<float>(v + dv, u + du);
        lower = lower || (!std::isnan(q) && q < top - 0.003f);  // off the top face
      }
      if (lower) edge.push_back(xy[std::size_t(v * window.width + u)]);
    }
  HoleEstimate e = coarse;
  Eigen::Vector2d c = coarse.centre.head<2>();
  constexpr int kBins = 72;
  for (int pass = 0; pass < 4; ++pass) {
    std::vector<double> nearest(kBins, max_radius_m);
    std::vector<std::optional<Eigen::Vector2d>> at(kBins);
    for (const auto& p : edge) {
      const Eigen::Vector2d r = p - c;
      const int bin = int(std::floor((std::atan2(r.y(), r.x()) + M_PI) / (2 * M_PI) * kBins)) % kBins;
      if (r.norm() < nearest[std::size_t(bin)]) { nearest[std::size_t(bin)] = r.norm(); at[std::size_t(bin)] = p; }
    }
    std::vector<Eigen::Vector2d> pts;
    for (const auto& p : at)
      if (p) pts.push_back(*p);
    if (int(pts.size()) < kBins / 2) return std::nullopt;
    // Kasa: x^2 + y^2 = 2 a x + 2 b y + k, linear least squares in (a, b, k), about c.
    Eigen::MatrixXd A(pts.size(), 3);
    Eigen::VectorXd rhs(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d q = pts[i] - c;
      A.row(Eigen::Index(i)) << 2 * q.x(), 2 * q.y(), 1.0;
      rhs(Eigen::Index(i)) = q.squaredNorm();
    }
    const Eigen::Vector3d sol = A.colPivHouseholderQr().solve(rhs);
    c += sol.head<2>();
    const double radius = std::sqrt(std::max(0.0, sol(2) + sol.head<2>().squaredNorm()));
    double ss = 0;
    for (const auto& p : pts) ss += std::pow((p - c).norm() - radius, 2);
    e.radius_m = radius;
    e.rim_points = int(pts.size());
    e.rim_residual_m = std::sqrt(ss / double(pts.size()));
  }
  e.centre.head<2>() = c;
  return e;
}

}  // namespace fewgrasp::execution
