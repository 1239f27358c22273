#pragma once
/// @file Pose-relevant two-point decoding (paper §IV-F): o1's branch gives the grasping
/// point p1, o2's branch the second point p2; p1 -> p2 gives the object orientation in [0, 360).
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::two_point {

/// Where the gripper's closing direction comes from.
enum class ClosingSource {
  Maps,           ///< the orientation primitive with the highest score at p1 (paper §III-F)
  Perpendicular,  ///< across v_p = p1 -> p2 (e.g. a bottle grasped across its body)
  Parallel,       ///< along v_p
};

/// Settings of the two-point decoder.
struct TwoPointOptions {
  double threshold = 0.0;  ///< both points need at least this confidence, else no grasp
  bool refine = true;      ///< sub-cell peak position by a three-point fit along u and v
  bool refine_angle = true;   ///< closing angle between bins by a three-point fit over the bins at p1 (paper: the bin)
  ClosingSource closing = ClosingSource::Maps;
  int point_branch = 0;    ///< branch giving p1 (o1)
  int second_branch = 1;   ///< branch giving p2 (o2)
  /// p2 is looked for only within this distance of p1 (metres at p1's depth), because both
  /// lie on one object; 0 searches the whole image, as the paper's independent argmax does.
  double second_point_within_m = 0.0;
  /// p2 is looked for only on the raised surface (over 8 mm above the table in the depth
  /// image) connected to p1 (execution::raisedSurfaceAt); objects touching p1's object count
  /// as part of it.
  bool second_point_on_object = false;
};


/// The paper's confidence map of one branch: the mean of the per-cell maximum over the
/// orientation maps and the per-cell maximum over the width maps.
cv::Mat confidenceMap(const GraspMaps& maps, int branch);

/// The confidence peak of a branch in (possibly fractional) map cells, and its value.
struct Peak {
  cv::Point cell;
  cv::Point2d refined;  ///< = cell unless refined
  double confidence = 0;
};
Peak findPeak(const cv::Mat& confidence, bool refine);

/// Offset in [-0.5, 0.5] of a maximum from the middle of three equally spaced samples, by a
/// parabola through them (on their logarithm when all are positive, exact for a Gaussian).
double parabolicPeakOffset(double left, double centre, double right);

/// Orientation of the vector p1 -> p2 in [0, 360): counter-clockwise from +u as seen.
double objectAngleDeg(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2);

/// Decodes GraspPrimitives maps with at least two branches into one pose-relevant grasp
/// (branch point_branch, at p1, with second_point_px and object_angle_deg) followed by the
/// grasp of the second branch at p2 (its own primitives, also carrying the object angle).
/// Nothing is returned when either peak is below the threshold. With second_point_within_m
/// set, p2 is branch second_branch's peak among the cells within that distance of p1.
class TwoPointDecoder : public Decoder {
 public:
  explicit TwoPointDecoder(const plugin::Params& params);
  explicit TwoPointDecoder(const TwoPointOptions& options) : o_(options) {}
  static plugin::ParamSchema schema();
  std::vector<DecodedGrasp> decode(const GraspMaps& maps, const RgbdImage& image) const override;

 private:
  TwoPointOptions o_;
};

}  // namespace fewgrasp::two_point
