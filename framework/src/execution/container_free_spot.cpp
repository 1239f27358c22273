#include "fewgrasp/execution/container_free_spot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fewgrasp/execution/grasp_command.h"

namespace fewgrasp::execution {

std::optional<ContainerSpot> freeSpotInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                 const Eigen::Vector2d& half_extent_m, const FreeSpotOptions& o) {
  if (!(inside.inner_length_m > 0) || !(o.cell_m > 0)) return std::nullopt;
  const Eigen::Vector2d across(std::cos(inside.across_yaw_rad), std::sin(inside.across_yaw_rad));
  const Eigen::Vector2d along(-across.y(), across.x());
  const double floor_z = inside.centre.z();
  const double rim_z = std::max(floor_z, inside.wall_height_m);  // the wall's height is above the table
  const double half_a = inside.inner_length_m / 2, half_b = inside.inner_along_m / 2;

  // Surface height over the inside on a grid in the container's frame (i across, j along).
  const int na = std::max(1, int(std::floor(2 * half_a / o.cell_m)) + 1);
  const int nb = std::max(1, int(std::floor(2 * half_b / o.cell_m)) + 1);
  auto coord = [&](int i, int n, double half) { return n == 1 ? 0.0 : -half + 2 * half * i / double(n - 1); };
  std::vector<double> height(std::size_t(na * nb), std::numeric_limits<double>::infinity());
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < na; ++i) {
      const Eigen::Vector2d p = inside.centre.head<2>() + coord(i, na, half_a) * across + coord(j, nb, half_b) * along;
      const Eigen::Vector2d px = view.camera.robotToPixel(Eigen::Vector3d(p.x(), p.y(), floor_z));
      if (px.x() < 0 || px.y() < 0 || px.x() > view.width() - 1 || px.y() > view.height() - 1) continue;
      if (const auto h = surfaceHeight(view, px.x(), px.y(), 2.0)) height[std::size_t(j * na + i)] = *h;
    }

  // Candidate centroids: the object's rectangle (plus the wall margin) within the inner walls.
  const double ra = half_extent_m.x() + o.wall_margin_m, rb = half_extent_m.y() + o.wall_margin_m;
  if (ra > half_a + 1e-9 || (nb > 1 && rb > half_b + 1e-9)) return std::nullopt;
  const double ca = half_extent_m.x() + o.object_margin_m, cb = half_extent_m.y() + o.object_margin_m;
  std::optional<ContainerSpot> floor_spot, top_spot;
  double floor_key_b = 0, floor_key_a = 0, lowest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < nb; ++j) {
    const double b = coord(j, nb, half_b);
    if (nb > 1 && std::abs(b) > half_b - rb + 1e-9) continue;
    for (int i = 0; i < na; ++i) {
      const double a = coord(i, na, half_a);
      if (std::abs(a) > half_a - ra + 1e-9) continue;
      // The highest surface under the rectangle (with the object margin): what the object rests on.
      double rest = -std::numeric_limits<double>::infinity();
      for (int jj = 0; jj < nb; ++jj) {
        if (std::abs(coord(jj, nb, half_b) - b) > cb) continue;
        for (int ii = 0; ii < na; ++ii)
          if (std::abs(coord(ii, na, half_a) - a) <= ca) rest = std::max(rest, height[std::size_t(jj * na + ii)]);
      }
      if (!std::isfinite(rest)) continue;  // unknown depth under it
      ContainerSpot spot;
      spot.xy = inside.centre.head<2>() + a * across + b * along;
      spot.rest_height_m = std::max(rest, floor_z);
      if (rest <= floor_z + o.floor_tolerance_m) {
        // Nearest an end wall (|b| largest), then nearest the grasped wall (a smallest: across
        // points from the grasped wall to the opposite one).
        const double key_b = -std::abs(b), key_a = a;
        if (!floor_spot || key_b < floor_key_b - 1e-9 || (std::abs(key_b - floor_key_b) <= 1e-9 && key_a < floor_key_a)) {
          floor_spot = spot;
          floor_key_b = key_b;
          floor_key_a = key_a;
        }
      } else if (rest < lowest) {
        lowest = rest;
        spot.on_floor = false;
        top_spot = spot;
      }
    }
  }
  if (floor_spot) return floor_spot;
  if (top_spot && top_spot->rest_height_m < rim_z - o.rim_margin_m) return top_spot;
  return std::nullopt;
}

}  // namespace fewgrasp::execution
