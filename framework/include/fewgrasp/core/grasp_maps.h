#pragma once
/// @file Dense grasp maps produced by a policy for each object branch.
#include <opencv2/core.hpp>
#include <vector>

namespace fewgrasp {

/// How the channels of a branch are to be read.
enum class MapEncoding {
  /// IGML: n orientation maps then m width maps, each a sigmoid confidence (paper §III-A).
  GraspPrimitives,
  /// GR-ConvNet: quality, cos 2θ, sin 2θ, width / width_scale_px.
  QualityAngleWidth,
};

/// The layout of grasp-primitive maps; n = 6, m = 3 and W_max = 96 px by default.
struct PrimitiveLayout {
  int orientations = 6;
  int widths = 3;
  double max_width_px = 96.0;
  /// Orientation of bin i in degrees: 180 / n * i.
  double orientationDeg(int i) const { return 180.0 / orientations * i; }
  /// Opening width of class j in pixels: W_max / m * (j + 1).
  double widthPx(int j) const { return max_width_px / widths * (j + 1); }
  int channels() const { return orientations + widths; }
};

/// Per-branch stacks of CV_32FC1 maps of equal size covering an image of image_size.
struct GraspMaps {
  MapEncoding encoding = MapEncoding::GraspPrimitives;
  PrimitiveLayout layout;          ///< meaningful for GraspPrimitives
  double width_scale_px = 150.0;   ///< meaningful for QualityAngleWidth
  cv::Size image_size;             ///< pixel frame the maps cover (e.g. 448 x 448)
  std::vector<std::vector<cv::Mat>> branches;  ///< branches[b][c]

  int rows() const { return branches.empty() || branches[0].empty() ? 0 : branches[0][0].rows; }
  int cols() const { return branches.empty() || branches[0].empty() ? 0 : branches[0][0].cols; }
  /// Image pixels per map cell along x and y.
  double cellWidthPx() const { return cols() ? double(image_size.width) / cols() : 0.0; }
  double cellHeightPx() const { return rows() ? double(image_size.height) / rows() : 0.0; }
  /// Throws UsageError if channel counts, sizes or types are inconsistent with the encoding.
  void validate() const;
};

}  // namespace fewgrasp
