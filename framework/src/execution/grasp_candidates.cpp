#include "fewgrasp/execution/grasp_candidates.h"

#include <algorithm>
#include <cmath>

namespace fewgrasp::execution {

std::vector<double> graspOffsetsAlongAxis(const RefinedPose& pose, int count, double step, double end_margin) {
  std::vector<double> out{0.0};
  std::vector<double> widths = pose.section_width;
  if (widths.empty() || count <= 1) return out;
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  const double typical = widths[widths.size() / 2];
  const double t1 = pose.p1T();
  const int reach = int(std::ceil(2 * pose.half_length_m / step));
  for (int k = 1; k <= reach && int(out.size()) < count; ++k)
    for (const double sign : {1.0, -1.0}) {
      const double along = sign * k * step, t = t1 + along;
      if (std::abs(t) > pose.half_length_m - end_margin) continue;
      const double w = pose.widthAt(t);
      if (w < 0.75 * typical || w > 1.25 * typical) continue;
      if (int(out.size()) < count) out.push_back(along);
    }
  return out;
}

}  // namespace fewgrasp::execution
