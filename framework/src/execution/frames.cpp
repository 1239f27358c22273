#include "fewgrasp/execution/frames.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/draw_text.h"

namespace fewgrasp::execution {

void drawGrasp(cv::Mat& rgb, const PlanarGrasp& g, const cv::Scalar& colour, const std::string& label) {
  const double a = g.angle_deg * M_PI / 180.0;
  const cv::Point2d d(std::cos(a) * g.width_px / 2, -std::sin(a) * g.width_px / 2);
  const cv::Point2d c(g.x, g.y);
  cv::line(rgb, c - d, c + d, colour, 2, cv::LINE_AA);
  cv::circle(rgb, c, 5, colour, 2, cv::LINE_AA);
  if (!label.empty())
    cv::putText(rgb, label, c + cv::Point2d(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
}

void drawMarker(cv::Mat& rgb, const Eigen::Vector2d& px, const cv::Scalar& colour, const std::string& label) {
  const cv::Point2d c(px.x(), px.y());
  cv::drawMarker(rgb, c, colour, cv::MARKER_CROSS, 14, 2, cv::LINE_AA);
  if (!label.empty())
    cv::putText(rgb, label, c + cv::Point2d(8, 12), cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
}

void drawCaption(cv::Mat& rgb, const std::string& text) {
  cv::rectangle(rgb, cv::Rect(0, 0, rgb.cols, 18), cv::Scalar(20, 20, 20), cv::FILLED);
  putTextFitted(rgb, text, cv::Point(4, 13), rgb.cols - 8, 0.4, cv::Scalar(240, 240, 240));
}

}  // namespace fewgrasp::execution
