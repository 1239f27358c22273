#pragma once
/// @file Training labels on the map grid (paper §III-C): for the o1 branch, o1 at the correct
/// pose is 1, o2 is -1, everything else 0; the same for o2.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>
#include <torch/types.h>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"

namespace fewgrasp::igml {

/// How grasps become grid labels.
struct LabelGeometry {
  PrimitiveLayout layout;            ///< n orientations, m widths, W_max
  int stride = 16;                   ///< image pixels per map cell
  /// Cells whose centre lies within this many cells of the grasp point are labelled, besides
  /// the cell containing it (0.75 lights a 4-neighbour when the point is near their edge).
  double radius_cells = 0.75;
  /// Orientation bins within this many degrees of the grasp angle are lit (the nearest bin
  /// always is); 15 lights both bins only for an angle midway between them.
  double angle_tolerance_deg = 15.0;
};

/// The labelled grasps of one branch: any of `grasps` is correct. With pose_known == false
/// only the location is known and every channel at its cells is positive.
struct BranchLabel {
  std::vector<PlanarGrasp> grasps;
  bool pose_known = true;
};

/// Orientation bins lit by an angle (degrees, any range).
std::vector<int> orientationBins(double angle_deg, const LabelGeometry& g);
/// Width class of an opening: nearest of W_max/m * (j + 1), clamped to [0, m - 1].
int widthClass(double width_px, const LabelGeometry& g);
/// Cells (row, col) lit by a point.
std::vector<cv::Point> labelCells(double x, double y, int rows, int cols, const LabelGeometry& g);

/// Labels [branches * (n + m), H / stride, W / stride] in {-1, 0, 1} for an image of `size`;
/// branches[b] == nullopt means the target of branch b is absent from the image.
torch::Tensor makeLabels(const std::vector<std::optional<BranchLabel>>& branches, cv::Size size,
                         const LabelGeometry& g);

}  // namespace fewgrasp::igml
