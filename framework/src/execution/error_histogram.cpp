#include "fewgrasp/execution/error_histogram.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace fewgrasp::execution {
namespace {

constexpr int kPanelW = 460, kPanelH = 280, kBins = 20, kTitleH = 36;

void drawPanel(cv::Mat& img, const cv::Rect& at, const HistogramPanel& p) {
  const cv::Scalar ink(30, 30, 30), grey(200, 200, 200);
  cv::rectangle(img, at, grey, 1);
  const cv::Rect plot(at.x + 50, at.y + 30, at.width - 70, at.height - 80);
  // The range covers 95 % of the values (and the tolerance): a few gross errors (a head read
  // at the wrong end, 180 degrees) would otherwise squeeze the rest into the first bin.
  std::size_t n = 0;
  std::vector<double> all;
  for (const auto& s : p.series) {
    n = std::max(n, s.values.size());
    for (const double v : s.values)
      if (std::isfinite(v)) all.push_back(v);
  }
  std::sort(all.begin(), all.end());
  double top = p.tolerance.value_or(0);
  if (!all.empty()) top = std::max(top, 1.2 * all[std::min(all.size() - 1, std::size_t(0.95 * double(all.size())))]);
  if (!(top > 0)) top = all.empty() || !(all.back() > 0) ? 1 : all.back();
  const double bin = top / kBins;
  std::vector<std::vector<int>> counts(p.series.size(), std::vector<int>(kBins, 0));
  int most = 1;
  for (std::size_t k = 0; k < p.series.size(); ++k)
    for (const double v : p.series[k].values) {
      if (!std::isfinite(v)) continue;
      const int b = std::clamp(int(v / bin), 0, kBins - 1);
      most = std::max(most, ++counts[k][std::size_t(b)]);
    }
  const std::size_t beyond = std::size_t(std::count_if(all.begin(), all.end(), [&](double v) { return v >= top; }));
  cv::putText(img, fmt::format("{} ({}), {} episodes{}", p.title, p.unit, n,
                               beyond ? fmt::format("; {} at or over {:.1f} in the last bin", beyond, top) : std::string()),
              {at.x + 8, at.y + 20},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  const double bw = double(plot.width) / kBins;
  const double sub = bw / double(std::max<std::size_t>(1, p.series.size()));
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const cv::Vec3b c = p.series[k].colour;
    for (int b = 0; b < kBins; ++b) {
      const int h = int(std::lround(double(counts[k][std::size_t(b)]) / most * plot.height));
      if (h == 0) continue;
      const int x0 = plot.x + int(b * bw + k * sub);
      cv::rectangle(img, cv::Rect(x0, plot.y + plot.height - h, std::max(1, int(sub) - 1), h),
                    cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    }
    cv::putText(img, fmt::format("{}", p.series[k].label), {plot.x + plot.width - 120, plot.y + 14 + 16 * int(k)},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(c[0], c[1], c[2]), 1, cv::LINE_AA);
  }
  cv::line(img, {plot.x, plot.y + plot.height}, {plot.x + plot.width, plot.y + plot.height}, ink, 1);
  cv::line(img, {plot.x, plot.y}, {plot.x, plot.y + plot.height}, ink, 1);
  for (int i = 0; i <= 4; ++i) {
    const double v = top * i / 4;
    const int x = plot.x + int(plot.width * i / 4.0);
    cv::line(img, {x, plot.y + plot.height}, {x, plot.y + plot.height + 4}, ink, 1);
    cv::putText(img, fmt::format("{:.1f}", v), {x - 12, plot.y + plot.height + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                ink, 1, cv::LINE_AA);
  }
  cv::putText(img, fmt::format("{}", most), {at.x + 8, plot.y + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  cv::putText(img, "0", {at.x + 30, plot.y + plot.height}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  if (p.tolerance) {
    const int x = plot.x + int(*p.tolerance / top * plot.width);
    cv::line(img, {x, plot.y}, {x, plot.y + plot.height}, cv::Scalar(210, 40, 40), 1);
    cv::putText(img, fmt::format("tolerance {:.1f}", *p.tolerance), {x + 3, plot.y + plot.height - 6},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(210, 40, 40), 1, cv::LINE_AA);
  }
}

}  // namespace

cv::Mat drawHistograms(const std::string& title, const std::vector<HistogramPanel>& panels) {
  const int cols = panels.size() > 1 ? 2 : 1, rows = int((panels.size() + 1) / 2);
  cv::Mat img(kTitleH + std::max(1, rows) * kPanelH, cols * kPanelW, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  for (std::size_t i = 0; i < panels.size(); ++i)
    drawPanel(img, cv::Rect(int(i % 2) * kPanelW, kTitleH + int(i / 2) * kPanelH, kPanelW, kPanelH), panels[i]);
  return img;
}

}  // namespace fewgrasp::execution
