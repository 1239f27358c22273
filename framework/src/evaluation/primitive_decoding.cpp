#include "fewgrasp/evaluation/primitive_decoding.h"

#include <algorithm>
#include <cmath>

#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {
namespace {

void check(const GraspMaps& maps, int branch) {
  if (maps.encoding != MapEncoding::GraspPrimitives)
    throw UsageError("grasp-primitive decoding: the maps are not grasp primitives (quality/angle/width maps need another decoder)");
  maps.validate();
  if (branch < 0 || branch >= int(maps.branches.size()))
    throw UsageError("grasp-primitive decoding: branch " + std::to_string(branch) + " of " +
                     std::to_string(maps.branches.size()));
}

}  // namespace

cv::Mat primitiveConfidence(const GraspMaps& maps, int branch) {
  check(maps, branch);
  const auto& ch = maps.branches[branch];
  const int n = maps.layout.orientations, m = maps.layout.widths;
  cv::Mat best_o = ch[0].clone(), best_w = ch[n].clone();
  for (int i = 1; i < n; ++i) best_o = cv::max(best_o, ch[i]);
  for (int j = 1; j < m; ++j) best_w = cv::max(best_w, ch[n + j]);
  return 0.5 * (best_o + best_w);
}

PlanarGrasp primitiveGraspAt(const GraspMaps& maps, int branch, int row, int col) {
  check(maps, branch);
  if (row < 0 || col < 0 || row >= maps.rows() || col >= maps.cols())
    throw UsageError("grasp-primitive decoding: cell (" + std::to_string(row) + ", " + std::to_string(col) +
                     ") outside the " + std::to_string(maps.rows()) + "x" + std::to_string(maps.cols()) + " maps");
  const auto& ch = maps.branches[branch];
  const int n = maps.layout.orientations, m = maps.layout.widths;
  int bo = 0, bw = 0;
  float vo = ch[0].at<float>(row, col), vw = ch[n].at<float>(row, col);
  for (int i = 1; i < n; ++i)
    if (ch[i].at<float>(row, col) > vo) { vo = ch[i].at<float>(row, col); bo = i; }
  for (int j = 1; j < m; ++j)
    if (ch[n + j].at<float>(row, col) > vw) { vw = ch[n + j].at<float>(row, col); bw = j; }
  PlanarGrasp g;
  g.x = (col + 0.5) * maps.cellWidthPx();
  g.y = (row + 0.5) * maps.cellHeightPx();
  g.angle_deg = maps.layout.orientationDeg(bo);
  g.width_px = maps.layout.widthPx(bw);
  g.score = 0.5 * (double(vo) + double(vw));
  return g;
}

PlanarGrasp bestPrimitiveGrasp(const GraspMaps& maps, int branch) {
  const cv::Mat conf = primitiveConfidence(maps, branch);
  int br = 0, bc = 0;
  float best = conf.at<float>(0, 0);
  for (int r = 0; r < conf.rows; ++r)
    for (int c = 0; c < conf.cols; ++c)
      if (conf.at<float>(r, c) > best) { best = conf.at<float>(r, c); br = r; bc = c; }
  return primitiveGraspAt(maps, branch, br, bc);
}

std::vector<PlanarGrasp> separatedBestPrimitiveGrasps(const GraspMaps& maps, double min_separation_cells) {
  if (!(min_separation_cells >= 0))
    throw UsageError("grasp-primitive decoding: min_separation_cells = " + std::to_string(min_separation_cells) +
                     "; expected a value >= 0");
  const int branches = int(maps.branches.size());
  std::vector<cv::Mat> conf;
  for (int b = 0; b < branches; ++b) conf.push_back(primitiveConfidence(maps, b));
  struct Cell { float v = 0; int r = -1, c = -1; };
  // Best cell of branch b at least min_separation_cells from every cell in `kept` (ties:
  // first in row-major order, as bestPrimitiveGrasp).
  const auto best = [&](int b, const std::vector<Cell>& kept) {
    Cell out;
    for (int r = 0; r < conf[b].rows; ++r)
      for (int c = 0; c < conf[b].cols; ++c) {
        const float v = conf[b].at<float>(r, c);
        if (out.r >= 0 && v <= out.v) continue;
        bool far = true;
        for (const Cell& k : kept) far = far && std::hypot(double(r - k.r), double(c - k.c)) >= min_separation_cells;
        if (far) out = {v, r, c};
      }
    return out;
  };
  std::vector<Cell> chosen(static_cast<std::size_t>(branches)), kept;
  std::vector<bool> settled(std::size_t(branches), false);
  for (int round = 0; round < branches; ++round) {
    // Of the branches not yet settled, the one whose best remaining cell scores highest
    // takes it; the others look again away from it.
    int pick = -1;
    Cell pick_cell;
    for (int b = 0; b < branches; ++b) {
      if (settled[std::size_t(b)]) continue;
      const Cell c = best(b, kept);
      if (c.r < 0) continue;  // the separation leaves this branch no cell
      if (pick < 0 || c.v > pick_cell.v) { pick = b; pick_cell = c; }
    }
    if (pick < 0) break;
    settled[std::size_t(pick)] = true;
    chosen[std::size_t(pick)] = pick_cell;
    kept.push_back(pick_cell);
  }
  std::vector<PlanarGrasp> out;
  for (int b = 0; b < branches; ++b) {
    const Cell& c = chosen[std::size_t(b)];
    // A branch left without a cell (a separation wider than the map) keeps its own argmax.
    out.push_back(c.r >= 0 ? primitiveGraspAt(maps, b, c.r, c.c) : bestPrimitiveGrasp(maps, b));
  }
  return out;
}

std::vector<PlanarGrasp> primitivePeaks(const GraspMaps& maps, int branch, double threshold,
                                        double min_distance_cells, int max_count) {
  const cv::Mat conf = primitiveConfidence(maps, branch);
  struct Cell { float v; int r, c; };
  std::vector<Cell> candidates;
  for (int r = 0; r < conf.rows; ++r)
    for (int c = 0; c < conf.cols; ++c) {
      const float v = conf.at<float>(r, c);
      if (v < threshold) continue;
      bool is_max = true;  // 8-neighbourhood local maximum (plateaus keep their first cell)
      for (int dr = -1; dr <= 1 && is_max; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if ((dr || dc) && rr >= 0 && cc >= 0 && rr < conf.rows && cc < conf.cols) {
            const float u = conf.at<float>(rr, cc);
            if (u > v || (u == v && (rr < r || (rr == r && cc < c)))) { is_max = false; break; }
          }
        }
      if (is_max) candidates.push_back({v, r, c});
    }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Cell& a, const Cell& b) { return a.v > b.v; });
  std::vector<Cell> kept;
  for (const Cell& k : candidates) {
    bool far = true;
    for (const Cell& o : kept)
      if (std::hypot(double(k.r - o.r), double(k.c - o.c)) < min_distance_cells) { far = false; break; }
    if (!far) continue;
    kept.push_back(k);
    if (max_count > 0 && int(kept.size()) >= max_count) break;
  }
  std::vector<PlanarGrasp> out;
  for (const Cell& k : kept) out.push_back(primitiveGraspAt(maps, branch, k.r, k.c));
  return out;
}

}  // namespace fewgrasp::evaluation
