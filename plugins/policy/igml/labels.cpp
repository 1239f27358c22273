#include "labels.h"

#include <algorithm>
#include <cmath>

#include "fewgrasp/core/error.h"

namespace fewgrasp::igml {

std::vector<int> orientationBins(double angle_deg, const LabelGeometry& g) {
  const int n = g.layout.orientations;
  std::vector<int> bins;
  int nearest = 0;
  double best = 1e9;
  for (int i = 0; i < n; ++i) {
    const double d = graspAngleDistanceDeg(angle_deg, g.layout.orientationDeg(i));
    if (d < best) { best = d; nearest = i; }
  }
  for (int i = 0; i < n; ++i)
    if (i == nearest || graspAngleDistanceDeg(angle_deg, g.layout.orientationDeg(i)) <= g.angle_tolerance_deg + 1e-9)
      bins.push_back(i);
  return bins;
}

int widthClass(double width_px, const LabelGeometry& g) {
  const double step = g.layout.max_width_px / g.layout.widths;
  const int j = int(std::lround(width_px / step)) - 1;
  return std::clamp(j, 0, g.layout.widths - 1);
}

std::vector<cv::Point> labelCells(double x, double y, int rows, int cols, const LabelGeometry& g) {
  std::vector<cv::Point> cells;
  const double cx = x / g.stride, cy = y / g.stride;  // in cells
  const int c0 = int(std::floor(cx)), r0 = int(std::floor(cy));
  const int reach = int(std::ceil(g.radius_cells)) + 1;
  for (int r = r0 - reach; r <= r0 + reach; ++r)
    for (int c = c0 - reach; c <= c0 + reach; ++c) {
      if (r < 0 || c < 0 || r >= rows || c >= cols) continue;
      const bool own = r == r0 && c == c0;
      if (own || std::hypot(c + 0.5 - cx, r + 0.5 - cy) <= g.radius_cells) cells.emplace_back(c, r);
    }
  return cells;
}

torch::Tensor makeLabels(const std::vector<std::optional<BranchLabel>>& branches, cv::Size size,
                         const LabelGeometry& g) {
  if (size.width % g.stride || size.height % g.stride)
    throw UsageError("IGML labels: image " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                     " is not a multiple of the stride " + std::to_string(g.stride));
  const int rows = size.height / g.stride, cols = size.width / g.stride;
  const int per = g.layout.channels(), n = g.layout.orientations;
  const int nb = int(branches.size());
  torch::Tensor y = torch::zeros({nb * per, rows, cols}, torch::kFloat32);
  auto a = y.accessor<float, 3>();
  for (int b = 0; b < nb; ++b) {
    // Other targets first, so that a cell shared with this branch's grasp ends up positive.
    for (int o = 0; o < nb; ++o) {
      if (o == b || !branches[o]) continue;
      for (const PlanarGrasp& gr : branches[o]->grasps)
        for (const cv::Point& cell : labelCells(gr.x, gr.y, rows, cols, g))
          for (int ch = 0; ch < per; ++ch) a[b * per + ch][cell.y][cell.x] = -1.0f;
    }
    if (!branches[b]) continue;
    for (const PlanarGrasp& gr : branches[b]->grasps) {
      const auto bins = orientationBins(gr.angle_deg, g);
      const int wc = widthClass(gr.width_px, g);
      for (const cv::Point& cell : labelCells(gr.x, gr.y, rows, cols, g)) {
        for (int ch = 0; ch < per; ++ch) {
          float& v = a[b * per + ch][cell.y][cell.x];
          if (!branches[b]->pose_known) v = 1.0f;
          else if (v < 0) v = 0.0f;  // a wrong pose of the target is background, not "other object"
        }
        if (!branches[b]->pose_known) continue;
        for (int bin : bins) a[b * per + bin][cell.y][cell.x] = 1.0f;
        a[b * per + n + wc][cell.y][cell.x] = 1.0f;
      }
    }
  }
  return y;
}

}  // namespace fewgrasp::igml
