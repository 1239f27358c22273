#include "fewgrasp/core/grasp_maps.h"

#include <sstream>

#include "fewgrasp/core/error.h"

namespace fewgrasp {

void GraspMaps::validate() const {
  if (branches.empty()) throw UsageError("GraspMaps: no branches");
  const int expected = encoding == MapEncoding::GraspPrimitives ? layout.channels() : 4;
  const cv::Size size = branches[0].empty() ? cv::Size() : branches[0][0].size();
  for (std::size_t b = 0; b < branches.size(); ++b) {
    if (int(branches[b].size()) != expected) {
      std::ostringstream s;
      s << "GraspMaps: branch " << b << " has " << branches[b].size() << " channels, expected "
        << expected;
      throw UsageError(s.str());
    }
    for (const cv::Mat& m : branches[b])
      if (m.type() != CV_32FC1 || m.size() != size || m.empty())
        throw UsageError("GraspMaps: every map must be a non-empty CV_32FC1 of one size");
  }
  if (image_size.width <= 0 || image_size.height <= 0)
    throw UsageError("GraspMaps: image_size is not set");
}

}  // namespace fewgrasp
