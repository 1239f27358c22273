#include "fewgrasp/core/draw_text.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace fewgrasp {

namespace {
int textWidth(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline).width;
}
}  // namespace

void putTextFitted(cv::Mat& image, const std::string& text, cv::Point origin, int max_width, double scale,
                   const cv::Scalar& colour, int thickness) {
  // Shrink down to 60 % of the asked size; below that text is unreadable, so cut it instead.
  const int w = textWidth(text, scale, thickness);
  std::string shown = text;
  if (w > max_width && w > 0 && max_width > 0) {
    const double fitted = scale * double(max_width) / w, smallest = 0.6 * scale;
    scale = std::max(fitted, smallest);
    while (shown.size() > 1 && textWidth(shown + "..", scale, thickness) > max_width) shown.pop_back();
    if (shown.size() < text.size()) shown += "..";
  }
  cv::putText(image, shown, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

}  // namespace fewgrasp
