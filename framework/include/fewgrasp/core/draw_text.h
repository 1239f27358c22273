#pragma once
/// @file Text in PNG pictures that stays inside the room it is given.
#include <string>

#include <opencv2/core.hpp>

namespace fewgrasp {

/// cv::putText with FONT_HERSHEY_SIMPLEX at `scale`, shrunk as far as needed (down to 60 % of
/// `scale`) for the text to end within `max_width` pixels of `origin`; text still too long is
/// cut and ends in "..". Long names and captions used to run off the picture's edge.
void putTextFitted(cv::Mat& image, const std::string& text, cv::Point origin, int max_width, double scale,
                   const cv::Scalar& colour, int thickness = 1);

}  // namespace fewgrasp
