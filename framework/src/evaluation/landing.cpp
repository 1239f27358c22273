#include "fewgrasp/evaluation/landing.h"

#include <cmath>
#include <limits>

#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {

std::string toString(GraspLanding landing) {
  switch (landing) {
    case GraspLanding::NoPrediction: return "no prediction";
    case GraspLanding::OwnTarget: return "own target";
    case GraspLanding::OtherTarget: return "other target";
    case GraspLanding::SameFamilyDistractor: return "same-family distractor";
    case GraspLanding::OtherDistractor: return "other distractor";
    case GraspLanding::Table: return "table";
  }
  return "unknown";
}

namespace {

/// Squared distance from (x, y) to the nearest set pixel of `mask` within `r` pixels, or
/// infinity when there is none (or the mask is empty).
double nearestMaskPixelSq(const cv::Mat& mask, int x, int y, int r) {
  double best = std::numeric_limits<double>::infinity();
  if (mask.empty()) return best;
  const int x0 = std::max(0, x - r), x1 = std::min(mask.cols - 1, x + r);
  const int y0 = std::max(0, y - r), y1 = std::min(mask.rows - 1, y + r);
  for (int v = y0; v <= y1; ++v) {
    const auto* row = mask.ptr<std::uint8_t>(v);
    for (int u = x0; u <= x1; ++u)
      if (row[u]) best = std::min(best, double(u - x) * (u - x) + double(v - y) * (v - y));
  }
  return best;
}

}  // namespace

GraspLanding landingOf(const std::optional<PlanarGrasp>& prediction, int branch, const dataset::ExampleData& example,
                       double snap_px) {
  if (branch < 0) throw UsageError("landingOf: branch " + std::to_string(branch) + ", expected 0 (o1) or more");
  if (!(snap_px >= 0)) throw UsageError("landingOf: snap_px " + std::to_string(snap_px) + ", expected >= 0");
  if (!prediction) return GraspLanding::NoPrediction;
  const int x = int(std::lround(prediction->x)), y = int(std::lround(prediction->y));
  const int r = int(std::ceil(snap_px));
  // The object on the centre pixel has distance 0 and wins; masks do not overlap (one
  // instance map), so ties beyond that are between equally near objects and the first is kept.
  const dataset::ObjectLabel* nearest = nullptr;
  double nearest_sq = std::numeric_limits<double>::infinity();
  for (const dataset::ObjectLabel& o : example.objects) {
    const double d = nearestMaskPixelSq(o.mask, x, y, r);
    if (d <= snap_px * snap_px && d < nearest_sq) {
      nearest_sq = d;
      nearest = &o;
    }
  }
  if (!nearest) return GraspLanding::Table;
  if (nearest->branch == branch) return GraspLanding::OwnTarget;
  if (nearest->branch >= 0) return GraspLanding::OtherTarget;
  const dataset::ObjectLabel* own = example.target(branch);
  return own && own->family == nearest->family ? GraspLanding::SameFamilyDistractor : GraspLanding::OtherDistractor;
}

}  // namespace fewgrasp::evaluation
