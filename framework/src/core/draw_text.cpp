#include "fewgrasp/core/draw_text.h"

#include <opencv2/imgproc.hpp>

namespace fewgrasp {

void putTextFitted(cv::Mat& image, const std::string& text, cv::Point origin, int max_width, double scale,
                   const cv::Scalar& colour, int thickness) {
  int baseline = 0;
  const int w = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline).width;
  if (w > max_width && w > 0 && max_width > 0) scale *= double(max_width) / w;
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

}  // namespace fewgrasp
