#pragma once
/// @file The decoder kind: grasp maps to pixel and robot-frame grasps.
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/plugin/plugin_api.h"

namespace fewgrasp {

/// Turns a policy's maps into grasps. Decoders are stateless after construction and may be
/// called from several threads.
class Decoder : public plugin::PluginBase {
 public:
  using Interface = Decoder;
  ~Decoder() override;
  /// Grasps found in `maps` for the observation `image` (whose camera converts pixels to the
  /// robot frame), best first within each branch. Throws UsageError if the map encoding is not
  /// one this decoder reads.
  virtual std::vector<DecodedGrasp> decode(const GraspMaps& maps, const RgbdImage& image) const = 0;
};

}  // namespace fewgrasp

namespace fewgrasp::plugin {
template <> struct KindOf<Decoder> { static constexpr PluginKind value = PluginKind::Decoder; };
}  // namespace fewgrasp::plugin
