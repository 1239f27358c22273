#pragma once
/// @file Text in PNG pictures that stays inside the room it is given.
#include <string>

#include <opencv2/core.hpp>

namespace fewgrasp {

/// cv::putText with FONT_HERSHEY_SIMPLEX at `scale`, shrunk as far as needed for the text to
/// end within `max_width` pixels of `origin` (long names and captions were clipped at the
/// picture's edge).
void putTextFitted(cv::Mat& image, const std::string& text, cv::Point origin, int max_width, double scale,
                   const cv::Scalar& colour, int thickness = 1);

}  // namespace fewgrasp
