#include "fewgrasp/dataset/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::dataset {
namespace {

const cv::Scalar kBranchColour[2] = {cv::Scalar(255, 40, 40), cv::Scalar(40, 110, 255)};  // R-G-B

void drawGrasp(cv::Mat& img, const PlanarGrasp& g, const cv::Scalar& colour, int thickness) {
  const double a = g.angle_deg * M_PI / 180.0;
  // Image angles are counter-clockwise as seen, towards -v.
  const cv::Point2d d(std::cos(a), -std::sin(a)), n(-d.y, d.x);
  const cv::Point2d c(g.x, g.y);
  const cv::Point2d p0 = c - d * (g.width_px / 2), p1 = c + d * (g.width_px / 2);
  cv::line(img, p0, p1, colour, thickness, cv::LINE_AA);
  for (const auto& p : {p0, p1}) cv::line(img, p - n * 7, p + n * 7, colour, thickness + 1, cv::LINE_AA);
}

}  // namespace

cv::Mat drawExample(const ExampleData& e, bool all_objects, bool good_grasps) {
  cv::Mat img = e.image.rgb.clone();
  if (img.empty()) throw UsageError("drawExample: example '" + e.id + "' has no RGB image");
  if (good_grasps)
    for (const auto& o : e.objects)
      for (const auto& g : o.good_grasps) {
        // A full line per grasp would hide the object under hundreds of them: a 10 px tick.
        const double a = g.grasp.angle_deg * M_PI / 180.0;
        const cv::Point2d c(g.grasp.x, g.grasp.y), d(5 * std::cos(a), -5 * std::sin(a));
        cv::line(img, c - d, c + d, cv::Scalar(40, 200, 60), 1, cv::LINE_AA);
      }
  if (all_objects)
    for (const auto& o : e.objects)
      if (o.branch < 0)
        for (const auto& g : o.grasps) drawGrasp(img, g.grasp, cv::Scalar(235, 235, 235), 1);
  for (int b = 0; b < 2; ++b) {
    const ObjectLabel* t = e.target(b);
    if (!t || t->target_grasps.empty()) continue;
    const GraspLabel& g = t->target_grasps.front();
    drawGrasp(img, g.grasp, kBranchColour[b], 2);
    cv::circle(img, cv::Point2d(g.grasp.x, g.grasp.y), 6, kBranchColour[b], 2, cv::LINE_AA);
    if (g.second_point_px) {
      const cv::Point2d p2(g.second_point_px->x(), g.second_point_px->y());
      cv::line(img, cv::Point2d(g.grasp.x, g.grasp.y), p2, kBranchColour[b], 1, cv::LINE_AA);
      cv::circle(img, p2, 4, kBranchColour[b], cv::FILLED, cv::LINE_AA);
    }
  }
  return img;
}

cv::Mat contactSheet(const std::vector<ExampleData>& examples, const ContactSheetOptions& o) {
  if (examples.empty()) throw UsageError("contactSheet: no examples");
  if (o.columns < 1 || o.tile_px < 32)
    throw UsageError("contactSheet: columns = " + std::to_string(o.columns) + ", tile_px = " + std::to_string(o.tile_px) +
                     "; expected columns >= 1 and tile_px >= 32");
  const int cols = std::min<int>(o.columns, int(examples.size()));
  const int rows = (int(examples.size()) + cols - 1) / cols;
  const int caption = 18;
  cv::Mat sheet(rows * (o.tile_px + caption), cols * o.tile_px, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < examples.size(); ++i) {
    const int r = int(i) / cols, c = int(i) % cols;
    cv::Mat tile;
    cv::resize(drawExample(examples[i], o.all_objects, o.good_grasps), tile, {o.tile_px, o.tile_px}, 0, 0, cv::INTER_AREA);
    tile.copyTo(sheet(cv::Rect(c * o.tile_px, r * (o.tile_px + caption), o.tile_px, o.tile_px)));
    std::string text = examples[i].id + " " + toString(examples[i].clutter) + (examples[i].noise ? " noise" : "");
    cv::putText(sheet, text, {c * o.tile_px + 4, r * (o.tile_px + caption) + o.tile_px + 13}, cv::FONT_HERSHEY_SIMPLEX,
                0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return sheet;
}

}  // namespace fewgrasp::dataset
