#pragma once
/// @file Obstacles from a depth image: a heightmap over the table, merged into boxes.
#include <vector>

#include <Eigen/Core>

#include "fewgrasp/collision/box_obstacle.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::collision {

/// How a depth image becomes a heightmap and boxes.
struct HeightmapOptions {
  Eigen::Vector2d x_range{0.25, 0.65};  ///< region of the table to map (m, robot frame)
  Eigen::Vector2d y_range{-0.20, 0.20};
  double cell = 0.005;          ///< cell side (m)
  double min_height = 0.004;    ///< lower points are table (noise, the table itself)
  double merge_tolerance = 0.01;///< cells merge into one box if heights differ by at most this
  int pixel_stride = 1;         ///< use every n-th pixel in u and v
  /// Throws InputError naming the option, its value and the constraint.
  void validate() const;
};

/// Height above the table (m) of each cell: the highest point seen in it, 0 if only table
/// (or nothing) was seen. Cells are row-major, x fastest.
struct Heightmap {
  int nx = 0, ny = 0;
  double cell = 0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< (x, y) of the corner of cell (0, 0)
  std::vector<float> height;
  float at(int ix, int iy) const { return height[std::size_t(iy) * nx + ix]; }
  float& at(int ix, int iy) { return height[std::size_t(iy) * nx + ix]; }
  Eigen::Vector2d cellCentre(int ix, int iy) const {
    return origin + cell * Eigen::Vector2d(ix + 0.5, iy + 0.5);
  }
  /// Sets to 0 every cell whose centre lies in the rectangle centred at `centre`, turned by
  /// `yaw`, with half sides `half` (e.g. the object the gripper now holds).
  void clearRectangle(const Eigen::Vector2d& centre, double yaw, const Eigen::Vector2d& half);
};

/// Back-projects every valid depth pixel through the image's camera into the robot frame.
/// Pixels with depth 0 (no reading) are skipped: the map treats unseen cells as free.
Heightmap buildHeightmap(const RgbdImage& image, const HeightmapOptions& options);

/// Greedy merge of occupied cells into axis-aligned boxes standing on the table. Each box is
/// as high as its highest cell, so the boxes cover every occupied cell (conservative).
std::vector<BoxObstacle> heightmapBoxes(const Heightmap& map, const HeightmapOptions& options);

}  // namespace fewgrasp::collision
