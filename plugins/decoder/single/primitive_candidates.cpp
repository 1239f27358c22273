#include "primitive_candidates.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "fewgrasp/core/error.h"

namespace fewgrasp::decoders {

bool sameCandidate(const GraspMaps& maps, const PlanarGrasp& a, const PlanarGrasp& b, double min_distance_cells,
                   double min_angle_deg) {
  const double cells = std::hypot((a.x - b.x) / maps.cellWidthPx(), (a.y - b.y) / maps.cellHeightPx());
  return cells < min_distance_cells && graspAngleDistanceDeg(a.angle_deg, b.angle_deg) < min_angle_deg;
}

std::vector<PlanarGrasp> primitiveCandidates(const GraspMaps& maps, int branch, const CandidateOptions& o) {
  if (maps.encoding != MapEncoding::GraspPrimitives)
    throw UsageError("grasp candidates: they are read from grasp-primitive maps (IGML); these are quality/angle/width maps");
  if (branch < 0 || branch >= int(maps.branches.size()))
    throw UsageError("grasp candidates: branch " + std::to_string(branch) + " of maps with " +
                     std::to_string(maps.branches.size()) + " branch(es)");
  const auto& ch = maps.branches[std::size_t(branch)];
  const int n = maps.layout.orientations, m = maps.layout.widths;
  struct Item { float score; int row, col, bin, width; };
  std::vector<Item> items;
  for (int r = 0; r < maps.rows(); ++r)
    for (int c = 0; c < maps.cols(); ++c) {
      int bw = 0;
      for (int j = 1; j < m; ++j)
        if (ch[std::size_t(n + j)].at<float>(r, c) > ch[std::size_t(n + bw)].at<float>(r, c)) bw = j;
      const float w = ch[std::size_t(n + bw)].at<float>(r, c);
      for (int i = 0; i < n; ++i) {
        const float s = 0.5f * (ch[std::size_t(i)].at<float>(r, c) + w);
        if (s >= o.threshold) items.push_back({s, r, c, i, bw});
      }
    }
  // Best first; equal scores in reading order, then by bin, so the order never depends on
  // the sort's stability.
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.row != b.row) return a.row < b.row;
    if (a.col != b.col) return a.col < b.col;
    return a.bin < b.bin;
  });
  std::vector<PlanarGrasp> kept;
  for (const Item& it : items) {
    if (int(kept.size()) >= o.count) break;
    PlanarGrasp g;
    g.x = (it.col + 0.5) * maps.cellWidthPx();
    g.y = (it.row + 0.5) * maps.cellHeightPx();
    g.angle_deg = maps.layout.orientationDeg(it.bin);
    g.width_px = maps.layout.widthPx(it.width);
    g.score = double(it.score);
    const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](const PlanarGrasp& k) {
      return sameCandidate(maps, g, k, o.min_distance_cells, o.min_angle_deg);
    });
    if (!suppressed) kept.push_back(g);
  }
  return kept;
}

}  // namespace fewgrasp::decoders
