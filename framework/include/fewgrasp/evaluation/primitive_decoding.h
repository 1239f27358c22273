#pragma once
/// @file The paper's three-step inference on grasp-primitive maps (§III-F), torch-free.
///
/// 1. Per cell, the maximum over the n orientation maps and the maximum over the m width maps.
/// 2. Their average is the confidence map; its argmax (or its peaks) locates the grasp.
/// 3. At that cell, orientation = 180/n * argmax over orientation maps and
///    width = W_max/m * (argmax over width maps + 1). The score S is the confidence there.
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"

namespace fewgrasp::evaluation {

/// The confidence map of a branch (CV_32FC1, map resolution). Throws UsageError if the maps
/// are not grasp primitives or the branch does not exist.
cv::Mat primitiveConfidence(const GraspMaps& maps, int branch);

/// The grasp read at map cell (row, col) of a branch, with the pixel at the cell's centre.
PlanarGrasp primitiveGraspAt(const GraspMaps& maps, int branch, int row, int col);

/// The single best grasp of a branch (argmax of the confidence map; ties go to the first
/// cell in row-major order).
PlanarGrasp bestPrimitiveGrasp(const GraspMaps& maps, int branch);

/// The best grasp of every branch when the branches name different objects (o1 and o2 of a
/// task): where two branches' argmax cells lie less than `min_separation_cells` apart
/// (Euclidean, in cells), the branch scoring higher there keeps its cell and the other takes
/// its best cell at least that far from every kept one. Branches are settled best score first.
/// 0 gives bestPrimitiveGrasp per branch. Throws UsageError for a negative separation.
std::vector<PlanarGrasp> separatedBestPrimitiveGrasps(const GraspMaps& maps, double min_separation_cells);

/// Several instances: local maxima of the confidence map with score >= threshold, best
/// first, each at least `min_distance_cells` (Euclidean, in cells) from every better one
/// (non-maximum suppression); at most max_count (0 = no limit).
std::vector<PlanarGrasp> primitivePeaks(const GraspMaps& maps, int branch, double threshold,
                                        double min_distance_cells, int max_count);

}  // namespace fewgrasp::evaluation
