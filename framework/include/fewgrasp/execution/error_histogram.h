#pragma once
/// @file Histograms of per-episode errors (pose, hole, in-hand) drawn into one PNG image, so
/// that a run's report shows how the errors spread and where the tolerance lies.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fewgrasp::execution {

/// One set of values in a panel (e.g. "decoded" and "refined").
struct HistogramSeries {
  std::string label;
  std::vector<double> values;
  cv::Vec3b colour{40, 120, 210};  ///< R, G, B
};

/// One histogram: its title, the unit of its values, the series overlaid bar by bar, and an
/// optional tolerance drawn as a vertical line.
struct HistogramPanel {
  std::string title;
  std::string unit;
  std::vector<HistogramSeries> series;
  std::optional<double> tolerance;
};

/// The panels side by side in rows of two, 20 bins each over [0, 1.2 times the 95th
/// percentile of the panel's values, or the tolerance if larger]; values above that go into
/// the last bin, and the panel's title says how many. RGB, 8 bits.
cv::Mat drawHistograms(const std::string& title, const std::vector<HistogramPanel>& panels);

}  // namespace fewgrasp::execution
