#pragma once
/// @file Pictures of what the arm did, for reports: grasps drawn onto an observation.
#include <string>

#include <opencv2/core.hpp>

#include "fewgrasp/core/grasp.h"

namespace fewgrasp::execution {

/// Colours (R-G-B) used for outcomes in frames.
inline const cv::Scalar kColourSuccess{40, 200, 40}, kColourFailure{230, 40, 40}, kColourInfo{40, 120, 230},
    kColourTarget{250, 200, 30};

/// Draws a 4-DoF grasp as the paper's Fig. 3: a circle at the centre and a bar of the opening
/// width along the closing direction, with an optional label beside it.
void drawGrasp(cv::Mat& rgb, const PlanarGrasp& grasp, const cv::Scalar& colour, const std::string& label = {});
/// Draws a marker (cross) at a pixel with a label.
void drawMarker(cv::Mat& rgb, const Eigen::Vector2d& px, const cv::Scalar& colour, const std::string& label = {});
/// Writes a caption line at the top of the picture on a dark band.
void drawCaption(cv::Mat& rgb, const std::string& text);

}  // namespace fewgrasp::execution
