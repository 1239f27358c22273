#pragma once
/// @file Per-task comparison figures in the spirit of the paper's Fig. 2 and Fig. 4.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::evaluation {

/// One method's row of a figure.
struct FigureRow {
  std::string label;                                   ///< "IGML-P 5-shot"
  GraspMaps maps;                                      ///< its maps for the shown query
  std::vector<std::optional<PlanarGrasp>> predictions; ///< per branch
  std::vector<bool> correct;                           ///< per branch
  bool success = false;
};

/// Everything a task figure shows.
struct TaskFigure {
  std::string title;                                   ///< "test1/task_003 (C)"
  RgbdImage support;                                   ///< first support image
  std::vector<std::optional<PlanarGrasp>> demonstrations;  ///< per branch, on the support image
  RgbdImage query;
  std::vector<std::vector<PlanarGrasp>> truths;        ///< per branch, on the query
  std::vector<FigureRow> rows;
};

/// The confidence map shown for a branch, in [0, 1] at map resolution: the paper's
/// confidence (mean of orientation and width maxima) for grasp primitives, the quality map
/// (clamped) for QualityAngleWidth. A branch the maps lack gives an empty Mat.
cv::Mat displayConfidence(const GraspMaps& maps, int branch);

/// Draws a grasp as a closing line of its width with the two jaws across its ends (pixels of
/// `image`, which may be scaled by `scale` relative to the grasp's frame).
void drawGrasp(cv::Mat& image, const PlanarGrasp& grasp, const cv::Scalar& colour, double scale, int thickness = 2);

/// Layout: a header row with the support image (demonstrations drawn, o1 red, o2 blue) and
/// the query (true grasps drawn); then per method one row with, per branch, the confidence
/// map as a heat overlay on the query with the predicted grasp (thick, branch colour) and the
/// true grasps (thin, white), and a verdict cell (✓/✗ per branch). RGB, 8-bit.
cv::Mat renderTaskFigure(const TaskFigure& figure);

}  // namespace fewgrasp::evaluation
