#pragma once
/// @file The `single` decoder: the paper's three-step inference (§III-F) on grasp-primitive
/// maps, one grasp per branch or several instances by peaks and non-maximum suppression,
/// with a confidence threshold for pick-or-skip decisions; pixels to robot frame by the camera.
#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::decoders {

/// Grasp-primitive maps to at most max_instances grasps per branch with score >= threshold.
class SingleDecoder : public Decoder {
 public:
  static plugin::ParamSchema schema();
  explicit SingleDecoder(const plugin::Params& params);
  std::vector<DecodedGrasp> decode(const GraspMaps& maps, const RgbdImage& image) const override;

 private:
  double threshold_;
  int max_instances_;
  double min_distance_cells_;
  double branch_separation_cells_;
  double depth_search_px_;
};

}  // namespace fewgrasp::decoders
