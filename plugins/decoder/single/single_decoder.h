#pragma once
/// @file The `single` decoder: the paper's three-step inference (§III-F) on grasp-primitive
/// maps, one grasp per branch or several instances by peaks and non-maximum suppression,
/// with a confidence threshold for pick-or-skip decisions; pixels to robot frame by the camera.
#include "fewgrasp/decoder/decoder.h"
#include <memory>

#include "fewgrasp/core/score_calibration.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::decoders {

/// Grasp-primitive maps to at most max_instances grasps per branch with score >= threshold,
/// followed (with `candidates` > 0) by ranked, diverse candidates up to that many per branch.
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
  int candidates_;
  double candidate_distance_cells_, candidate_angle_deg_;
  std::shared_ptr<const ScoreCalibration> calibration_;  ///< null: raw confidence

  /// Fills branch b's `grasps` up to candidates_ with primitiveCandidates that no grasp of the
  /// list already covers (and, with separation, off the object a better branch holds).
  void addCandidates(const GraspMaps& maps, int b, const std::vector<PlanarGrasp>& best, bool separate,
                     std::vector<PlanarGrasp>& grasps) const;
};

}  // namespace fewgrasp::decoders
