#include "fewgrasp/evaluation/calibration_fit.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {

namespace {
void check(const std::vector<double>& s, const std::vector<bool>& c, const char* what) {
  if (s.empty() || s.size() != c.size())
    throw InputError(fmt::format("{}: {} scores and {} outcomes; expected as many of each, at least one", what,
                                 s.size(), c.size()));
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!(s[i] >= 0 && s[i] <= 1))
      throw InputError(fmt::format("{}: score {} = {}; expected a confidence in [0, 1]", what, i, s[i]));
}
double logit(double s) {
  const double c = std::clamp(s, 1e-6, 1 - 1e-6);
  return std::log(c / (1 - c));
}
}  // namespace

ScoreCalibration fitPlatt(const std::vector<double>& scores, const std::vector<bool>& correct) {
  check(scores, correct, "Platt scaling");
  std::vector<double> x(scores.size());
  std::transform(scores.begin(), scores.end(), x.begin(), logit);
  double a = 1, b = 0;
  constexpr double kRidge = 1e-3;  // keeps a, b finite when the outcomes are separable
  for (int it = 0; it < 100; ++it) {
    double ga = kRidge * (a - 1), gb = kRidge * b, haa = kRidge, hab = 0, hbb = kRidge;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double p = 1 / (1 + std::exp(-(a * x[i] + b)));
      const double r = p - (correct[i] ? 1.0 : 0.0), w = std::max(p * (1 - p), 1e-12);
      ga += r * x[i];
      gb += r;
      haa += w * x[i] * x[i];
      hab += w * x[i];
      hbb += w;
    }
    const double det = haa * hbb - hab * hab;
    if (!(std::abs(det) > 1e-18)) break;
    const double da = (hbb * ga - hab * gb) / det, db = (haa * gb - hab * ga) / det;
    a -= da;
    b -= db;
    if (std::abs(da) + std::abs(db) < 1e-10) break;
  }
  ScoreCalibration c;
  c.method = ScoreCalibration::Method::Platt;
  // A non-positive slope would reverse the ranking of grasps: the scores then carry no
  // information the data can confirm, and the best one can do keeping the order is flat.
  if (a > 1e-6) {
    c.a = a;
    c.b = b;
  } else {
    const double rate = double(std::count(correct.begin(), correct.end(), true)) / double(correct.size());
    c.a = 1e-6;
    c.b = logit(rate);
  }
  c.examples = scores.size();
  return c;
}

ScoreCalibration fitIsotonic(const std::vector<double>& scores, const std::vector<bool>& correct) {
  check(scores, correct, "isotonic regression");
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return scores[i] < scores[j]; });
  struct Block { double sum_score = 0, sum_correct = 0, n = 0; };
  std::vector<Block> blocks;
  for (const std::size_t i : order) {
    blocks.push_back({scores[i], correct[i] ? 1.0 : 0.0, 1});
    // Pool while the previous block's frequency exceeds this one's; equal scores always pool.
    while (blocks.size() > 1) {
      Block& cur = blocks.back();
      const Block& prev = blocks[blocks.size() - 2];
      const bool same_score = prev.sum_score / prev.n == cur.sum_score / cur.n;
      if (!same_score && prev.sum_correct / prev.n <= cur.sum_correct / cur.n) break;
      Block merged{prev.sum_score + cur.sum_score, prev.sum_correct + cur.sum_correct, prev.n + cur.n};
      blocks.pop_back();
      blocks.back() = merged;
    }
  }
  ScoreCalibration c;
  c.method = ScoreCalibration::Method::Isotonic;
  for (const Block& k : blocks) {
    const double s = k.sum_score / k.n;
    if (!c.knot_scores.empty() && s <= c.knot_scores.back()) continue;  // keeps the knots strictly increasing
    c.knot_scores.push_back(s);
    c.knot_probabilities.push_back(k.sum_correct / k.n);
  }
  c.examples = scores.size();
  return c;
}

std::vector<ReliabilityBin> reliabilityBins(const std::vector<double>& scores, const std::vector<bool>& correct,
                                            int bins) {
  check(scores, correct, "reliability bins");
  std::vector<ReliabilityBin> out(std::size_t(std::max(1, bins)));
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].lower = double(k) / double(out.size());
    out[k].upper = double(k + 1) / double(out.size());
  }
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const std::size_t k = std::min(out.size() - 1, std::size_t(scores[i] * double(out.size())));
    out[k].count += 1;
    out[k].mean_score += scores[i];
    out[k].accuracy += correct[i] ? 1 : 0;
  }
  for (auto& b : out)
    if (b.count) { b.mean_score /= double(b.count); b.accuracy /= double(b.count); }
  return out;
}

double expectedCalibrationError(const std::vector<double>& scores, const std::vector<bool>& correct, int bins) {
  double e = 0;
  for (const auto& b : reliabilityBins(scores, correct, bins)) e += double(b.count) * std::abs(b.accuracy - b.mean_score);
  return e / double(scores.size());
}

cv::Mat reliabilityDiagram(const std::vector<double>& raw, const std::vector<double>& calibrated,
                           const std::vector<bool>& correct, int bins) {
  constexpr int kSize = 480, kMargin = 50, kPlot = kSize - 2 * kMargin;
  cv::Mat img(kSize, kSize, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto at = [&](double conf, double acc) {
    return cv::Point(kMargin + int(std::lround(conf * kPlot)), kSize - kMargin - int(std::lround(acc * kPlot)));
  };
  cv::rectangle(img, at(0, 0), at(1, 1), cv::Scalar(0, 0, 0), 1);
  cv::line(img, at(0, 0), at(1, 1), cv::Scalar(160, 160, 160), 1, cv::LINE_AA);
  for (int t = 0; t <= 10; t += 2) {
    cv::putText(img, fmt::format("{:.1f}", t / 10.0), at(t / 10.0, 0) + cv::Point(-12, 18), cv::FONT_HERSHEY_SIMPLEX,
                0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::putText(img, fmt::format("{:.1f}", t / 10.0), at(0, t / 10.0) + cv::Point(-35, 4), cv::FONT_HERSHEY_SIMPLEX,
                0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  const auto curve = [&](const std::vector<double>& s, const cv::Scalar& colour, int dy, const std::string& label) {
    std::vector<cv::Point> pts;
    for (const auto& b : reliabilityBins(s, correct, bins)) {
      if (!b.count) continue;
      pts.push_back(at(b.mean_score, b.accuracy));
      cv::circle(img, pts.back(), 2 + int(std::min<std::size_t>(6, b.count / 20)), colour, cv::FILLED, cv::LINE_AA);
    }
    if (pts.size() > 1) cv::polylines(img, pts, false, colour, 2, cv::LINE_AA);
    cv::putText(img, fmt::format("{}: ECE {:.3f}", label, expectedCalibrationError(s, correct, bins)),
                cv::Point(kMargin + 8, kMargin + dy), cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1, cv::LINE_AA);
  };
  curve(raw, cv::Scalar(110, 110, 110), 20, "raw");
  if (!calibrated.empty()) curve(calibrated, cv::Scalar(200, 90, 0), 42, "calibrated");
  cv::putText(img, fmt::format("confidence (x) against accuracy (y), {} examples, {} bins", correct.size(), bins),
              cv::Point(kMargin, kSize - 12), cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return img;
}

}  // namespace fewgrasp::evaluation
