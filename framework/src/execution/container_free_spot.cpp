#include "fewgrasp/execution/container_free_spot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fewgrasp/execution/grasp_command.h"

namespace fewgrasp::execution {

std::optional<ContainerSpot> freeSpotInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                 const Eigen::Vector2d& half_extent_m, const FreeSpotOptions& o) {
  return freeSpotInContainer(view, inside, -half_extent_m.cwiseAbs(), half_extent_m.cwiseAbs(), o);
}

namespace {

/// The inside read from depth once: surface heights on a grid in the container's frame (i
/// across, j along) and the prefix sums of the cells that are not bare floor, so that each
/// object orientation is searched without reading the depth again.
struct InsideGrid {
  Eigen::Vector2d centre, across, along, nadir;
  double floor_z = 0, rim_z = 0, half_a = 0, half_b = 0;
  int na = 1, nb = 1;
  std::vector<double> height;
  std::vector<int> covered;  // covered[(j+1)(na+1) + i+1]: not-floor cells below and left

  double coord(int i, int n, double half) const { return n == 1 ? 0.0 : -half + 2 * half * i / double(n - 1); }
  int coveredIn(int i0, int i1, int j0, int j1) const {  // inclusive cell ranges, clamped
    i0 = std::max(i0, 0); j0 = std::max(j0, 0); i1 = std::min(i1, na - 1); j1 = std::min(j1, nb - 1);
    if (i0 > i1 || j0 > j1) return 0;
    return covered[std::size_t((j1 + 1) * (na + 1) + i1 + 1)] - covered[std::size_t(j0 * (na + 1) + i1 + 1)] -
           covered[std::size_t((j1 + 1) * (na + 1) + i0)] + covered[std::size_t(j0 * (na + 1) + i0)];
  }
};

std::optional<InsideGrid> readInside(const RgbdImage& view, const ContainerInterior& inside, const FreeSpotOptions& o) {
  if (!(inside.inner_length_m > 0) || !(o.cell_m > 0)) return std::nullopt;
  InsideGrid g;
  g.centre = inside.centre.head<2>();
  g.across = Eigen::Vector2d(std::cos(inside.across_yaw_rad), std::sin(inside.across_yaw_rad));
  g.along = Eigen::Vector2d(-g.across.y(), g.across.x());
  g.nadir = view.camera.robotFromCamera().translation().head<2>();
  g.floor_z = inside.centre.z();
  g.rim_z = std::max(g.floor_z, inside.wall_height_m);  // the wall's height is above the table
  g.half_a = inside.inner_length_m / 2;
  g.half_b = inside.inner_along_m / 2;
  g.na = std::max(1, int(std::floor(2 * g.half_a / o.cell_m)) + 1);
  g.nb = std::max(1, int(std::floor(2 * g.half_b / o.cell_m)) + 1);
  const int na = g.na, nb = g.nb;
  g.height.assign(std::size_t(na * nb), std::numeric_limits<double>::infinity());
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < na; ++i) {
      const Eigen::Vector2d p = g.centre + g.coord(i, na, g.half_a) * g.across + g.coord(j, nb, g.half_b) * g.along;
      const Eigen::Vector2d px = view.camera.robotToPixel(Eigen::Vector3d(p.x(), p.y(), g.floor_z));
      if (px.x() < 0 || px.y() < 0 || px.x() > view.width() - 1 || px.y() > view.height() - 1) continue;
      if (const auto h = surfaceHeight(view, px.x(), px.y(), 2.0)) g.height[std::size_t(j * na + i)] = *h;
    }
  g.covered.assign(std::size_t((na + 1) * (nb + 1)), 0);
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < na; ++i) {
      const double h = g.height[std::size_t(j * na + i)];
      const int c = std::isfinite(h) && h <= g.floor_z + o.floor_tolerance_m ? 0 : 1;
      g.covered[std::size_t((j + 1) * (na + 1) + i + 1)] = c + g.covered[std::size_t(j * (na + 1) + i + 1)] +
                                                           g.covered[std::size_t((j + 1) * (na + 1) + i)] -
                                                           g.covered[std::size_t(j * (na + 1) + i)];
    }
  return g;
}

/// The spot search of freeSpotInContainer over an inside already read.
std::optional<ContainerSpot> spotIn(const InsideGrid& g, const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                                    const FreeSpotOptions& o) {
  if (!(lo_m.x() <= 0 && lo_m.y() <= 0 && hi_m.x() >= 0 && hi_m.y() >= 0)) return std::nullopt;
  const int na = g.na, nb = g.nb;
  const double half_a = g.half_a, half_b = g.half_b, floor_z = g.floor_z, rim_z = g.rim_z;
  // Candidate centroids: the object's rectangle (plus the wall margin) within the inner walls.
  const Eigen::Vector2d wall_lo = lo_m.array() - o.wall_margin_m, wall_hi = hi_m.array() + o.wall_margin_m;
  if (wall_hi.x() - wall_lo.x() > 2 * half_a + 1e-9 || (nb > 1 && wall_hi.y() - wall_lo.y() > 2 * half_b + 1e-9))
    return std::nullopt;
  const double step_a = na > 1 ? 2 * half_a / (na - 1) : 1.0, step_b = nb > 1 ? 2 * half_b / (nb - 1) : 1.0;
  // The rectangle with the object margin, in cells about the candidate (rounded outwards).
  const int a_lo = int(std::ceil((-lo_m.x() + o.object_margin_m) / step_a));
  const int a_hi = int(std::ceil((hi_m.x() + o.object_margin_m) / step_a));
  const int b_lo = nb > 1 ? int(std::ceil((-lo_m.y() + o.object_margin_m) / step_b)) : 0;
  const int b_hi = nb > 1 ? int(std::ceil((hi_m.y() + o.object_margin_m) / step_b)) : 0;
  auto withinWalls = [&](double v, double half, double lo, double hi) { return v + lo >= -half - 1e-9 && v + hi <= half + 1e-9; };
  std::optional<ContainerSpot> floor_spot, top_spot;
  double floor_key = 0, lowest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < nb; ++j) {
    const double b = g.coord(j, nb, half_b);
    if (nb > 1 && !withinWalls(b, half_b, wall_lo.y(), wall_hi.y())) continue;
    for (int i = 0; i < na; ++i) {
      const double a = g.coord(i, na, half_a);
      if (!withinWalls(a, half_a, wall_lo.x(), wall_hi.x())) continue;
      ContainerSpot spot;
      spot.xy = g.centre + a * g.across + b * g.along;
      if (g.coveredIn(i - a_lo, i + a_hi, j - b_lo, j + b_hi) == 0) {
        // Farthest from the point under the camera: the floor just behind an object (seen from
        // the camera) is hidden by it and reads as covered, so filling from the far corner
        // towards the camera keeps those hidden strips where the floor is already full.
        spot.rest_height_m = floor_z;
        const double key = -(spot.xy - g.nadir).squaredNorm();
        if (!floor_spot || key < floor_key - 1e-12) {
          floor_spot = spot;
          floor_key = key;
        }
        continue;
      }
      if (floor_spot || (i % 2) || (j % 2)) continue;  // on top of earlier objects: only while no floor is found
      // The highest surface under the rectangle: what the object would rest on.
      double rest = -std::numeric_limits<double>::infinity();
      for (int jj = std::max(0, j - b_lo); jj <= std::min(nb - 1, j + b_hi); ++jj)
        for (int ii = std::max(0, i - a_lo); ii <= std::min(na - 1, i + a_hi); ++ii)
          rest = std::max(rest, g.height[std::size_t(jj * na + ii)]);
      if (!std::isfinite(rest) || rest >= lowest) continue;  // unknown depth under it, or not lower
      lowest = rest;
      spot.rest_height_m = rest;
      spot.on_floor = false;
      top_spot = spot;
    }
  }
  if (floor_spot) return floor_spot;
  if (top_spot && top_spot->rest_height_m < rim_z - o.rim_margin_m) return top_spot;
  return std::nullopt;
}

}  // namespace

std::optional<ContainerSpot> freeSpotInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                 const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                                                 const FreeSpotOptions& o) {
  const auto grid = readInside(view, inside, o);
  return grid ? spotIn(*grid, lo_m, hi_m, o) : std::nullopt;
}

std::optional<ContainerPlacement> placeInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                   const HeldFootprint& f, double preferred_yaw_rad,
                                                   const FreeSpotOptions& options) {
  // A gripper-frame point q lies at (across, along) = R(turn) q in the box's frame, for the
  // gripper turned by `turn` from the across direction.
  // The footprint's rectangle in the box's frame for the gripper turned by `turn` from the
  // across direction: a gripper-frame point q lies at (across, along) = R(turn) q.
  struct Orientation {
    double turn;
    Eigen::Vector2d lo, hi;
  };
  std::vector<Orientation> orientations;
  for (const double turn : {0.0, M_PI, M_PI / 2, -M_PI / 2}) {
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(turn).toRotationMatrix();
    Orientation o{turn, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // the centroid is inside
    for (const double x : {f.extent_lo_m.x(), f.extent_hi_m.x()})
      for (const double y : {f.extent_lo_m.y(), f.extent_hi_m.y()}) {
        const Eigen::Vector2d c = r * Eigen::Vector2d(x, y);
        o.lo = o.lo.cwiseMin(c);
        o.hi = o.hi.cwiseMax(c);
      }
    orientations.push_back(o);
  }
  // Objects side by side along the box like books on a shelf: the orientation that takes the
  // least of the box's length first (its long side across the box, where it fits), then the
  // one nearer the preferred yaw (less turning of the wrist).
  auto off = [&](double turn) { return std::abs(std::remainder(inside.across_yaw_rad + turn - preferred_yaw_rad, 2 * M_PI)); };
  std::stable_sort(orientations.begin(), orientations.end(), [&](const Orientation& a, const Orientation& b) {
    const double la = a.hi.y() - a.lo.y(), lb = b.hi.y() - b.lo.y();
    if (std::abs(la - lb) > 1e-6) return la < lb;
    return off(a.turn) < off(b.turn);
  });
  const auto grid = readInside(view, inside, options);  // once for every orientation
  if (!grid) return std::nullopt;
  std::optional<ContainerPlacement> on_top;
  for (const Orientation& o : orientations) {
    const auto spot = spotIn(*grid, o.lo, o.hi, options);
    if (!spot) continue;
    const ContainerPlacement p{*spot, std::remainder(inside.across_yaw_rad + o.turn, 2 * M_PI)};
    if (spot->on_floor) return p;
    if (!on_top) on_top = p;
  }
  return on_top;
}

}  // namespace fewgrasp::execution
