#include "fewgrasp/evaluation/compare_figure.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/draw_text.h"
#include "fewgrasp/evaluation/primitive_decoding.h"

namespace fewgrasp::evaluation {
namespace {

constexpr int kCell = 256;    // side of one image cell
constexpr int kTitle = 26;    // caption bar above each cell
const cv::Scalar kBranchColour[] = {{230, 40, 40}, {40, 90, 255}, {240, 200, 0}, {200, 0, 200}};  // RGB
const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0), kGreen(20, 170, 40), kRed(210, 30, 30);

cv::Scalar branchColour(std::size_t b) { return kBranchColour[b % 4]; }

cv::Mat fit(const cv::Mat& rgb) {
  cv::Mat out;
  cv::resize(rgb, out, cv::Size(kCell, kCell), 0, 0, cv::INTER_AREA);
  return out;
}

void caption(cv::Mat& canvas, cv::Rect cell, const std::string& text, const cv::Scalar& colour = kBlack) {
  putTextFitted(canvas, text, cv::Point(cell.x + 6, cell.y - 8), cell.width - 12, 0.5, colour, 1);
}

/// A heat overlay of `conf` (any size, [0, 1]) on a greyed copy of the query.
cv::Mat overlay(const cv::Mat& query_rgb, const cv::Mat& conf) {
  cv::Mat grey, grey3;
  cv::cvtColor(fit(query_rgb), grey, cv::COLOR_RGB2GRAY);
  cv::cvtColor(grey, grey3, cv::COLOR_GRAY2RGB);
  if (conf.empty()) return grey3;
  cv::Mat c8, heat, up;
  cv::resize(conf, up, cv::Size(kCell, kCell), 0, 0, cv::INTER_NEAREST);
  up.convertTo(c8, CV_8UC1, 255.0);
  cv::applyColorMap(c8, heat, cv::COLORMAP_JET);  // BGR
  cv::cvtColor(heat, heat, cv::COLOR_BGR2RGB);
  cv::Mat out;
  cv::addWeighted(grey3, 0.45, heat, 0.55, 0.0, out);
  return out;
}

}  // namespace

cv::Mat displayConfidence(const GraspMaps& maps, int branch) {
  if (branch < 0 || branch >= int(maps.branches.size())) return {};
  cv::Mat c;
  if (maps.encoding == MapEncoding::GraspPrimitives) c = primitiveConfidence(maps, branch);
  else c = maps.branches[branch][0].clone();
  cv::min(c, 1.0, c);
  cv::max(c, 0.0, c);
  return c;
}

void drawGrasp(cv::Mat& image, const PlanarGrasp& g, const cv::Scalar& colour, double s, int thickness) {
  const double a = g.angle_deg * M_PI / 180.0;
  const cv::Point2d along(std::cos(a), -std::sin(a)), across(std::sin(a), std::cos(a));
  const cv::Point2d c(g.x * s, g.y * s);
  const double half = std::max(3.0, g.width_px * s / 2), jaw = std::max(3.0, g.width_px * s / 5);
  const cv::Point2d p1 = c + along * half, p2 = c - along * half;
  cv::line(image, p1, p2, colour, thickness, cv::LINE_AA);
  cv::line(image, p1 + across * jaw, p1 - across * jaw, colour, thickness + 1, cv::LINE_AA);
  cv::line(image, p2 + across * jaw, p2 - across * jaw, colour, thickness + 1, cv::LINE_AA);
  cv::circle(image, c, thickness + 1, colour, -1, cv::LINE_AA);
}

cv::Mat renderTaskFigure(const TaskFigure& f) {
  std::size_t branches = f.truths.size();
  for (const FigureRow& r : f.rows) branches = std::max(branches, r.maps.branches.size());
  branches = std::max<std::size_t>(branches, 1);
  const int cols = int(branches) + 1, rows = int(f.rows.size()) + 1;
  const int top = 34;
  cv::Mat canvas(top + rows * (kCell + kTitle), cols * kCell, CV_8UC3, cv::Scalar(245, 245, 245));
  putTextFitted(canvas, f.title, cv::Point(8, 24), canvas.cols - 16, 0.7, kBlack, 2);
  const auto cellRect = [&](int row, int col) { return cv::Rect(col * kCell, top + row * (kCell + kTitle) + kTitle, kCell, kCell); };
  const double ss = f.support.rgb.empty() ? 1.0 : double(kCell) / f.support.rgb.cols;
  const double sq = f.query.rgb.empty() ? 1.0 : double(kCell) / f.query.rgb.cols;

  // Header: the support image with its demonstrations, the query with the true grasps.
  if (!f.support.rgb.empty()) {
    cv::Mat s = fit(f.support.rgb);
    for (std::size_t b = 0; b < f.demonstrations.size(); ++b)
      if (f.demonstrations[b]) drawGrasp(s, *f.demonstrations[b], branchColour(b), ss, 2);
    s.copyTo(canvas(cellRect(0, 0)));
    caption(canvas, cellRect(0, 0), "support (o1 red, o2 blue)");
  }
  if (!f.query.rgb.empty() && cols > 1) {
    cv::Mat q = fit(f.query.rgb);
    for (std::size_t b = 0; b < f.truths.size(); ++b)
      for (const PlanarGrasp& g : f.truths[b]) drawGrasp(q, g, branchColour(b), sq, 2);
    q.copyTo(canvas(cellRect(0, 1)));
    caption(canvas, cellRect(0, 1), "query: true grasps");
  }
  for (int c = 2; c < cols; ++c) {
    const cv::Rect r = cellRect(0, c);
    putTextFitted(canvas, "rows: confidence map (blue 0 .. red 1)", cv::Point(r.x + 6, r.y + 30), r.width - 12, 0.42,
              kBlack, 1);
    putTextFitted(canvas, "thick: predicted, thin white: true", cv::Point(r.x + 6, r.y + 52), r.width - 12, 0.42, kBlack, 1);
  }

  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    const FigureRow& row = f.rows[i];
    for (std::size_t b = 0; b < branches; ++b) {
      const cv::Rect r = cellRect(int(i) + 1, int(b));
      const int map_branch = row.maps.branches.size() > b ? int(b) : 0;  // one-branch policies: same map
      cv::Mat cell = overlay(f.query.rgb, displayConfidence(row.maps, map_branch));
      if (b < f.truths.size())
        for (const PlanarGrasp& g : f.truths[b]) drawGrasp(cell, g, kWhite, sq, 1);
      const bool has = b < row.predictions.size() && row.predictions[b].has_value();
      if (has) drawGrasp(cell, *row.predictions[b], branchColour(b), sq, 3);
      cell.copyTo(canvas(r));
      const bool ok = b < row.correct.size() && row.correct[b];
      caption(canvas, r, row.label + " o" + std::to_string(b + 1) + (has ? (ok ? "  right" : "  wrong") : "  none"),
              ok ? kGreen : kRed);
    }
    const cv::Rect v = cellRect(int(i) + 1, int(branches));
    const std::string verdict = row.success ? "SUCCESS" : "FAILURE";
    putTextFitted(canvas, row.label, cv::Point(v.x + 10, v.y + 40), v.width - 20, 0.6, kBlack, 2);
    cv::putText(canvas, verdict, cv::Point(v.x + 10, v.y + 90), cv::FONT_HERSHEY_SIMPLEX, 1.0,
                row.success ? kGreen : kRed, 2, cv::LINE_AA);
  }
  return canvas;
}

}  // namespace fewgrasp::evaluation
