#include "fewgrasp/collision/heightmap.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "fewgrasp/core/error.h"

namespace fewgrasp::collision {

void HeightmapOptions::validate() const {
  auto fail = [](const std::string& option, double value, const std::string& constraint) {
    std::ostringstream s;
    s << "heightmap option " << option << " = " << value << "; expected " << constraint;
    throw InputError(s.str());
  };
  if (!(cell > 1e-4 && cell < 1.0)) fail("cell", cell, "a cell side in (0.0001, 1) m");
  if (!(x_range[1] > x_range[0])) fail("x_range max", x_range[1], "> x_range min");
  if (!(y_range[1] > y_range[0])) fail("y_range max", y_range[1], "> y_range min");
  if (!(min_height >= 0)) fail("min_height", min_height, ">= 0");
  if (!(merge_tolerance >= 0)) fail("merge_tolerance", merge_tolerance, ">= 0");
  if (pixel_stride < 1) fail("pixel_stride", pixel_stride, ">= 1");
  if ((x_range[1] - x_range[0]) / cell * (y_range[1] - y_range[0]) / cell > 4e6)
    fail("cell", cell, "at most 4 million cells over the mapped region");
}

void Heightmap::clearRectangle(const Eigen::Vector2d& centre, double yaw, const Eigen::Vector2d& half) {
  const Eigen::Rotation2Dd to_local(-yaw);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const Eigen::Vector2d p = to_local * (cellCentre(ix, iy) - centre);
      if (std::abs(p.x()) <= half.x() && std::abs(p.y()) <= half.y()) at(ix, iy) = 0;
    }
}

Heightmap buildHeightmap(const RgbdImage& image, const HeightmapOptions& o) {
  o.validate();
  image.validate();
  Heightmap m;
  m.cell = o.cell;
  m.origin = {o.x_range[0], o.y_range[0]};
  m.nx = int(std::ceil((o.x_range[1] - o.x_range[0]) / o.cell - 1e-9));
  m.ny = int(std::ceil((o.y_range[1] - o.y_range[0]) / o.cell - 1e-9));
  m.height.assign(std::size_t(m.nx) * m.ny, 0.0f);
  const CameraModel& cam = image.camera;
  for (int v = 0; v < image.depth.rows; v += o.pixel_stride) {
    const float* row = image.depth.ptr<float>(v);
    for (int u = 0; u < image.depth.cols; u += o.pixel_stride) {
      const float z = row[u];
      if (!(z > 0) || !std::isfinite(z)) continue;
      const Eigen::Vector3d p = cam.pixelToRobot(u, v, z);
      const int ix = int(std::floor((p.x() - m.origin.x()) / o.cell));
      const int iy = int(std::floor((p.y() - m.origin.y()) / o.cell));
      if (ix < 0 || iy < 0 || ix >= m.nx || iy >= m.ny) continue;
      float& h = m.at(ix, iy);
      h = std::max(h, float(p.z()));
    }
  }
  return m;
}

std::vector<BoxObstacle> heightmapBoxes(const Heightmap& m, const HeightmapOptions& o) {
  std::vector<BoxObstacle> boxes;
  std::vector<char> used(m.height.size(), 0);
  auto free = [&](int ix, int iy, float h0) {
    const std::size_t k = std::size_t(iy) * m.nx + ix;
    const float h = m.height[k];
    return !used[k] && h > o.min_height && std::abs(h - h0) <= o.merge_tolerance;
  };
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      const float h0 = m.at(ix, iy);
      if (used[std::size_t(iy) * m.nx + ix] || !(h0 > o.min_height)) continue;
      int x1 = ix;  // grow along x, then along y while the whole span qualifies
      while (x1 + 1 < m.nx && free(x1 + 1, iy, h0)) ++x1;
      int y1 = iy;
      for (;;) {
        if (y1 + 1 >= m.ny) break;
        bool ok = true;
        for (int x = ix; x <= x1 && ok; ++x) ok = free(x, y1 + 1, h0);
        if (!ok) break;
        ++y1;
      }
      float top = 0;
      for (int y = iy; y <= y1; ++y)
        for (int x = ix; x <= x1; ++x) {
          used[std::size_t(y) * m.nx + x] = 1;
          top = std::max(top, m.at(x, y));
        }
      const Eigen::Vector2d lo = m.origin + m.cell * Eigen::Vector2d(ix, iy);
      const Eigen::Vector2d hi = m.origin + m.cell * Eigen::Vector2d(x1 + 1, y1 + 1);
      const Eigen::Vector2d c = 0.5 * (lo + hi);
      boxes.push_back(makeBox("scene_" + std::to_string(boxes.size()), {c.x(), c.y(), 0.5 * top},
                              {hi.x() - lo.x(), hi.y() - lo.y(), double(top)}));
    }
  }
  return boxes;
}

}  // namespace fewgrasp::collision
