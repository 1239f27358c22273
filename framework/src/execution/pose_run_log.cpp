#include "fewgrasp/execution/pose_run_log.h"

#include <algorithm>

#include <fmt/format.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/evaluation/statistics.h"
#include "fewgrasp/execution/error_histogram.h"

namespace fewgrasp::execution {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

const cv::Vec3b kDecoded{230, 140, 40}, kRefined{40, 120, 210}, kOther{60, 160, 70};

}  // namespace

std::string PoseRunLog::addPoseOf(const DecodedPose& decoded, const std::optional<RefinedPose>& refined,
                                  const world::PlacedObject& object, std::vector<std::pair<std::string, double>>& metrics) {
  const PoseError de = poseError(decoded.p1, decoded.p2, decoded.head_yaw_rad, object);
  std::optional<PoseError> re;
  if (refined) re = poseError(refined->p1.head<2>(), refined->p2.head<2>(), refined->head_yaw_rad, object);
  addPose(de, re);
  metrics.insert(metrics.end(), {{"decoded_p1_error_mm", de.p1_mm}, {"decoded_p2_error_mm", de.p2_mm},
                                 {"decoded_axis_error_deg", de.axis_deg}});
  std::string line = "pose decoded " + describe(de);
  if (re) {
    metrics.insert(metrics.end(), {{"p1_error_mm", re->p1_mm}, {"p2_error_mm", re->p2_mm}, {"axis_error_deg", re->axis_deg}});
    line += ", refined " + describe(*re);
  }
  return line;
}

std::string describe(const PoseError& e) {
  return fmt::format("p1 {:.1f} mm, p2 {:.1f} mm, axis {:.1f} deg", e.p1_mm, e.p2_mm, e.axis_deg);
}

void PoseRunLog::addPose(const PoseError& decoded, const std::optional<PoseError>& refined) {
  decoded_.push_back(decoded);
  if (refined) refined_.push_back(*refined);
}

void PoseRunLog::addValue(const std::string& panel, const std::string& unit, double value,
                          std::optional<double> tolerance) {
  for (auto& p : panels_)
    if (p.title == panel) {
      p.values.push_back(value);
      return;
    }
  panels_.push_back({panel, unit, {value}, tolerance});
}

void PoseRunLog::publish(Report& report) {
  auto series = [&](const std::vector<PoseError>& v, double PoseError::*field, const char* label, cv::Vec3b colour) {
    HistogramSeries s{label, {}, colour};
    for (const auto& e : v) s.values.push_back(e.*field);
    return s;
  };
  std::vector<HistogramPanel> panels;
  for (const auto& [title, field, unit] : {std::tuple{"p1 error", &PoseError::p1_mm, "mm"},
                                          std::tuple{"p2 error", &PoseError::p2_mm, "mm"},
                                          std::tuple{"axis error", &PoseError::axis_deg, "deg"}}) {
    HistogramPanel p{title, unit, {series(decoded_, field, "decoded", kDecoded)}, std::nullopt};
    if (!refined_.empty()) p.series.push_back(series(refined_, field, "refined", kRefined));
    panels.push_back(p);
  }
  for (const auto& p : panels_) panels.push_back({p.title, p.unit, {{"", p.values, kOther}}, p.tolerance});
  const cv::Mat img = drawHistograms(fmt::format("{}: errors against the world's truth", task_), panels);
  if (!figure_) figure_ = report.addFigure(task_ + "_errors", img);
  else writePngAtomically(*figure_, img);

  report.setSummary(task_ + " success", evaluation::formatRate(evaluation::wilsonInterval(successes_, episodes_)));
  auto medians = [&](const std::vector<PoseError>& v) {
    std::vector<double> a, b, c;
    for (const auto& e : v) { a.push_back(e.p1_mm); b.push_back(e.p2_mm); c.push_back(e.axis_deg); }
    return fmt::format("p1 {:.1f} mm, p2 {:.1f} mm, axis {:.1f} deg", median(a), median(b), median(c));
  };
  if (!decoded_.empty()) report.setSummary("median pose error, decoded", medians(decoded_));
  if (!refined_.empty()) report.setSummary("median pose error, refined in depth", medians(refined_));
  for (const auto& p : panels_)
    report.setSummary("median " + p.title, fmt::format("{:.2f} {}", median(p.values), p.unit));
}

}  // namespace fewgrasp::execution
