#include "fewgrasp/learning/loss_curve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/csv.h"
#include "fewgrasp/core/draw_text.h"
#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {
namespace {

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Tick labels: whole numbers in full (1500, not 1.5e+03), others to three significant digits.
std::string formatTick(double v) {
  char buf[32];
  if (std::abs(v) < 1e7 && v == std::round(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

std::vector<double> axisTicks(double lo, double hi, bool log_scale) {
  std::vector<double> out;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  if (log_scale && lo > 0) {
    for (const bool every_mantissa : {true, false}) {
      out.clear();
      for (int k = int(std::floor(std::log10(lo))); k <= int(std::ceil(std::log10(hi))); ++k)
        for (const double m : {1.0, 2.0, 5.0}) {
          const double v = m * std::pow(10.0, k);
          if ((every_mantissa || m == 1.0) && v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12)) out.push_back(v);
        }
      if (out.size() <= 8) break;
    }
    if (out.size() >= 2) return out;
    out.clear();  // under a decade and no round value inside: fall back to linear ticks
  }
  // The smallest 1-2-5 step of at least a seventh of the range: 3 to 8 ticks.
  const double raw = (hi - lo) / 7.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * decade;
  for (const double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) { step = m * decade; break; }
  // Each tick as index * step (not a running sum), so 0.0125 does not come out as 0.012500000001.
  for (double i = std::ceil(lo / step - 1e-9); i * step <= hi + 1e-9 * step; i += 1) out.push_back(i * step);
  return out;
}

LossCurve::LossCurve(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw UsageError("LossCurve: no columns");
}

void LossCurve::add(double step, const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw UsageError("LossCurve::add: " + std::to_string(values.size()) + " values for " +
                     std::to_string(columns_.size()) + " columns");
  steps_.push_back(step);
  values_.push_back(values);
}

void LossCurve::truncateAfter(double step) {
  std::size_t keep = 0;
  while (keep < steps_.size() && steps_[keep] <= step) ++keep;
  steps_.resize(keep);
  values_.resize(keep);
}

std::string LossCurve::toCsv() const {
  std::ostringstream s;
  s << "step";
  for (const auto& c : columns_) s << "," << c;
  s << "\n";
  for (std::size_t r = 0; r < steps_.size(); ++r) {
    s << formatNumber(steps_[r]);
    for (double v : values_[r]) s << "," << (std::isnan(v) ? "" : formatNumber(v));
    s << "\n";
  }
  return s.str();
}

void LossCurve::writeCsv(const std::filesystem::path& path) const { writeTextAtomically(path, toCsv()); }

LossCurve LossCurve::readCsv(const std::filesystem::path& path) {
  std::istringstream in(readTextFile(path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + ": empty loss-curve file");
  auto header = splitCsvLine(line);
  if (header.size() < 2 || header[0] != "step")
    throw InputError(path.string() + ":1: expected a header 'step,<columns>', got '" + line + "'");
  LossCurve curve(std::vector<std::string>(header.begin() + 1, header.end()));
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    auto cells = splitCsvLine(line);
    if (cells.size() != header.size())
      throw InputError(path.string() + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                       " fields, expected " + std::to_string(header.size()));
    std::vector<double> values;
    double step = 0;
    try {
      step = std::stod(cells[0]);
      for (std::size_t i = 1; i < cells.size(); ++i)
        values.push_back(cells[i].empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(cells[i]));
    } catch (const std::exception&) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": not a number in '" + line + "'");
    }
    curve.add(step, values);
  }
  return curve;
}

void LossCurve::writePng(const std::filesystem::path& path, const std::string& title, bool log_y) const {
  const int width = 900, height = 520, left = 80, right = 230, top = 40, bottom = 60;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect plot(left, top, width - left - right, height - top - bottom);
  // Columns named "...success..." are rates in [0, 1]: they get their own linear axis on the
  // right (on the loss's log axis a 0 % validation would vanish, and 5 % would sit among losses).
  auto isRate = [&](std::size_t c) { return columns_[c].find("success") != std::string::npos; };
  bool any_rate = false;
  for (std::size_t c = 0; c < columns_.size(); ++c) any_rate = any_rate || isRate(c);
  auto transform = [&](double v) { return log_y ? std::log10(v) : v; };
  double x0 = 0, x1 = 1, y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  if (!steps_.empty()) {
    x0 = steps_.front();
    x1 = std::max(steps_.back(), x0 + 1);
  }
  for (const auto& row : values_)
    for (std::size_t c = 0; c < row.size(); ++c) {
      const double v = row[c];
      if (!isRate(c) && std::isfinite(v) && (!log_y || v > 0)) {
        y0 = std::min(y0, transform(v));
        y1 = std::max(y1, transform(v));
      }
    }
  if (!std::isfinite(y0)) { y0 = 0; y1 = 1; }
  if (y1 - y0 < 1e-9) { y0 -= 0.5; y1 += 0.5; }
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  auto xOf = [&](double step) { return int(plot.x + (step - x0) / (x1 - x0) * plot.width); };
  auto px = [&](double step, double v) {
    return cv::Point(xOf(step), int(plot.y + plot.height - (transform(v) - y0) / (y1 - y0) * plot.height));
  };
  auto pxRate = [&](double step, double v) {
    return cv::Point(xOf(step), int(plot.y + plot.height - std::clamp(v, 0.0, 1.0) * plot.height));
  };
  const cv::Scalar black(0, 0, 0), grey(220, 220, 220);
  // Grid lines and labels at round values (axisTicks); y labels show the value, not its log.
  for (const double v : axisTicks(log_y ? std::pow(10.0, y0) : y0, log_y ? std::pow(10.0, y1) : y1, log_y)) {
    const int yy = px(x0, v).y;
    cv::line(img, {plot.x, yy}, {plot.x + plot.width, yy}, grey, 1);
    cv::putText(img, formatTick(v), {4, yy + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  if (any_rate)
    for (int i = 0; i <= 5; ++i) {
      const int yy = pxRate(x0, 0.2 * i).y;
      cv::line(img, {plot.x + plot.width, yy}, {plot.x + plot.width + 4, yy}, black, 1);
      cv::putText(img, std::to_string(20 * i) + "%", {plot.x + plot.width + 6, yy + 4}, cv::FONT_HERSHEY_SIMPLEX,
                  0.4, black, 1, cv::LINE_AA);
    }
  for (const double fx : axisTicks(x0, x1, false)) {
    const int xx = xOf(fx);
    cv::line(img, {xx, plot.y + plot.height}, {xx, plot.y + plot.height + 5}, black, 1);
    cv::putText(img, formatTick(fx), {xx - 12, plot.y + plot.height + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1,
                cv::LINE_AA);
  }
  cv::rectangle(img, plot, black, 1);
  cv::putText(img, title, {left, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  cv::putText(img, "step", {plot.x + plot.width / 2 - 15, height - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
              cv::LINE_AA);
  // Legend text shrinks to fit the margin (long column names were clipped at the edge).
  auto legendText = [&](const std::string& text, int y) {
    const int x = width - right + 85;
    putTextFitted(img, text, {x, y}, width - x - 4, 0.45, black);
  };
  static const cv::Scalar palette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                                       {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127}};
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const cv::Scalar colour = palette[c % 8];  // R-G-B order, as writePngAtomically expects
    const bool rate = isRate(c);
    std::optional<cv::Point> prev;
    for (std::size_t r = 0; r < steps_.size(); ++r) {
      const double v = values_[r][c];
      if (!std::isfinite(v) || (!rate && log_y && v <= 0)) continue;  // unmeasured rows leave a gap-free line
      const cv::Point p = rate ? pxRate(steps_[r], v) : px(steps_[r], v);
      if (prev) cv::line(img, *prev, p, colour, rate ? 2 : 1, cv::LINE_AA);
      if (!prev || rate) cv::circle(img, p, rate ? 3 : 2, colour, -1);  // rates are sparse: mark each
      prev = p;
    }
    const int ly = top + 20 + int(c) * 22;
    cv::line(img, {width - right + 55, ly}, {width - right + 80, ly}, colour, 2);
    legendText(columns_[c], ly + 4);
  }
  // Which axis is which, under the legend entries.
  const int ly = top + 20 + int(columns_.size()) * 22 + 10;
  legendText(std::string("left axis: loss") + (log_y ? ", log" : ""), ly);
  if (any_rate) legendText("right axis: success", ly + 20);
  writePngAtomically(path, img);
}

}  // namespace fewgrasp::learning
