#include "fewgrasp/execution/container_locator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fewgrasp/execution/grasp_command.h"

namespace fewgrasp::execution {

namespace {

/// Surface heights along a line through the image, k = -K..K pixels from its origin; NaN
/// where unknown (outside the picture, no depth).
class HeightProfile {
 public:
  HeightProfile(const RgbdImage& view, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, int K)
      : K_(K), h_(std::size_t(2 * K + 1), std::nan("")) {
    for (int k = -K; k <= K; ++k) {
      const Eigen::Vector2d q = origin + k * dir;
      if (q.x() < 0 || q.y() < 0 || q.x() > view.width() - 1 || q.y() > view.height() - 1) continue;
      if (auto z = surfaceHeight(view, q.x(), q.y(), 2.0)) h_[std::size_t(k + K)] = *z;
    }
  }
  double at(int k) const { return h_[std::size_t(k + K_)]; }
  /// The first k from `start` in steps of `side` (±1) whose surface is at least `level` high;
  /// nullopt when the line ends or passes an unknown height first.
  std::optional<int> firstAtLeast(int start, int side, double level) const {
    for (int k = start; k >= -K_ && k <= K_; k += side) {
      if (std::isnan(at(k))) return std::nullopt;
      if (at(k) >= level) return k;
    }
    return std::nullopt;
  }

 private:
  int K_;
  std::vector<double> h_;
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::optional<ContainerInterior> locateContainerInterior(const RgbdImage& view, const PlanarGrasp& g,
                                                         double max_length_m, double min_floor_m) {
  const float centre_depth = view.depthAt(g.x, g.y);
  if (!(centre_depth > 0)) return std::nullopt;
  const int K = int(std::ceil(view.camera.metresToPixels(max_length_m, centre_depth)));
  const double a = g.angle_deg * M_PI / 180.0;
  const Eigen::Vector2d dir(std::cos(a), -std::sin(a));  // image: v grows downwards
  const Eigen::Vector2d along(-dir.y(), dir.x());
  const Eigen::Vector2d p(g.x, g.y);
  const HeightProfile across(view, p, dir, K);
  // The wall: the highest surface within about a map cell of the grasp point.
  const int near = std::min(K, 24);
  double wall = 0;
  int wall_k = 0;
  for (int k = -near; k <= near; ++k)
    if (across.at(k) > wall) { wall = across.at(k); wall_k = k; }
  if (!(wall > 0.01)) return std::nullopt;
  const double half = 0.5 * wall;
  auto high = [&](int k) { return across.at(k) >= half; };  // NaN compares false: low
  int lo = wall_k, hi = wall_k;
  while (lo - 1 >= -K && high(lo - 1)) --lo;
  while (hi + 1 <= K && high(hi + 1)) ++hi;

  std::optional<ContainerInterior> best;
  int best_gap = 0;
  for (int side : {1, -1}) {
    const int start = side > 0 ? hi + 1 : lo - 1;
    if (start < -K || start > K) continue;
    const std::optional<int> opposite = across.firstAtLeast(start, side, half);
    if (!opposite || *opposite == start) continue;  // no opposite wall on this side
    const int gap = std::abs(*opposite - start);
    std::vector<double> floor;
    for (int j = start; j != *opposite; j += side) floor.push_back(across.at(j));
    // A box has a floor above the table; bare table between two objects is not an inside.
    if (median(floor) < min_floor_m) continue;
    if (best && gap >= best_gap) continue;  // the nearer of two insides
    Eigen::Vector2d c = p + (start + (*opposite - side - start) / 2.0) * dir;
    // Along the walls, centre between the end walls too, when both are in sight: a grasp near
    // one end of a long wall would otherwise put the object against the end wall.
    const HeightProfile lengthwise(view, c, along, K);
    const auto end_a = lengthwise.firstAtLeast(0, 1, half), end_b = lengthwise.firstAtLeast(0, -1, half);
    double inner_along_px = 0;
    if (end_a && end_b && *end_a != 0 && *end_b != 0) {
      c += (*end_a + *end_b) / 2.0 * along;
      inner_along_px = *end_a - *end_b - 1;
    }
    const float d = view.depthAt(c.x(), c.y());
    if (!(d > 0)) continue;
    ContainerInterior ci;
    ci.centre = view.camera.pixelToRobot(c.x(), c.y(), d);
    ci.across_yaw_rad = view.camera.imageAngleToRobotYaw(side > 0 ? g.angle_deg : g.angle_deg + 180.0, c.x(), c.y(), d);
    ci.inner_length_m = view.camera.pixelsToMetres(gap, d);
    ci.inner_along_m = view.camera.pixelsToMetres(inner_along_px, d);
    ci.wall_height_m = wall;
    best = ci;
    best_gap = gap;
  }
  return best;
}

}  // namespace fewgrasp::execution
