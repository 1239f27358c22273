#include "fewgrasp/execution/container_locator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fewgrasp/execution/grasp_command.h"

namespace fewgrasp::execution {

std::optional<ContainerInterior> locateContainerInterior(const RgbdImage& view, const PlanarGrasp& g,
                                                         double max_length_m) {
  const float centre_depth = view.depthAt(g.x, g.y);
  if (!(centre_depth > 0)) return std::nullopt;
  const int K = int(std::ceil(view.camera.metresToPixels(max_length_m, centre_depth)));
  const double a = g.angle_deg * M_PI / 180.0;
  const Eigen::Vector2d dir(std::cos(a), -std::sin(a));  // image: v grows downwards
  const Eigen::Vector2d p(g.x, g.y);
  // Heights along the closing line, k = -K..K pixels; NaN where unknown (outside, no depth).
  std::vector<double> h(std::size_t(2 * K + 1), std::nan(""));
  for (int k = -K; k <= K; ++k) {
    const Eigen::Vector2d q = p + k * dir;
    if (q.x() < 0 || q.y() < 0 || q.x() > view.width() - 1 || q.y() > view.height() - 1) continue;
    if (auto z = surfaceHeight(view, q.x(), q.y(), 2.0)) h[std::size_t(k + K)] = *z;
  }
  auto at = [&](int k) { return h[std::size_t(k + K)]; };
  // The wall: the highest surface within about a map cell of the grasp point.
  const int near = std::min(K, 24);
  double wall = 0;
  int wall_k = 0;
  for (int k = -near; k <= near; ++k)
    if (at(k) > wall) { wall = at(k); wall_k = k; }
  if (!(wall > 0.01)) return std::nullopt;
  auto high = [&](int k) { return at(k) >= 0.5 * wall; };  // NaN compares false: low
  int lo = wall_k, hi = wall_k;
  while (lo - 1 >= -K && high(lo - 1)) --lo;
  while (hi + 1 <= K && high(hi + 1)) ++hi;

  std::optional<ContainerInterior> best;
  double best_score = -1e9;
  for (int side : {1, -1}) {
    const int start = side > 0 ? hi + 1 : lo - 1;
    int k = start;
    bool unknown = false;
    while (k >= -K && k <= K && !high(k)) { unknown = unknown || std::isnan(at(k)); k += side; }
    if (k < -K || k > K || unknown || k == start) continue;  // no opposite wall on this side
    const int gap = std::abs(k - start);
    std::vector<double> floor;
    for (int j = start; j != k; j += side) floor.push_back(at(j));
    std::nth_element(floor.begin(), floor.begin() + long(floor.size() / 2), floor.end());
    const double floor_z = floor[floor.size() / 2];
    // Prefer a raised floor (a box's) over bare table between two objects, then the nearer.
    const double score = (floor_z > 0.002 ? 1000.0 : 0.0) - gap;
    if (score <= best_score) continue;
    best_score = score;
    const Eigen::Vector2d c = p + (start + (k - side - start) / 2.0) * dir;
    const float d = view.depthAt(c.x(), c.y());
    if (!(d > 0)) continue;
    ContainerInterior ci;
    ci.centre = view.camera.pixelToRobot(c.x(), c.y(), d);
    ci.across_yaw_rad = view.camera.imageAngleToRobotYaw(side > 0 ? g.angle_deg : g.angle_deg + 180.0, c.x(), c.y(), d);
    ci.inner_length_m = view.camera.pixelsToMetres(gap, d);
    ci.wall_height_m = wall;
    best = ci;
  }
  return best;
}

}  // namespace fewgrasp::execution
