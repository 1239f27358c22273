#pragma once
/// @file Loss curves of a training run: a CSV table and a PNG plot drawn with OpenCV.
#include <filesystem>
#include <string>
#include <vector>

namespace fewgrasp::learning {

/// Round tick values inside [lo, hi] for a plot axis, so that labels read 200, 400 rather
/// than 180.8, 360.6. Linear: multiples of 1, 2 or 5 x 10^k, 3 to 8 of them. Log (lo > 0):
/// 1, 2 and 5 x 10^k, or only the powers of ten when those would be more than 8. Empty when
/// hi <= lo.
std::vector<double> axisTicks(double lo, double hi, bool log_scale);

/// Rows of (step, value per column); NaN marks a value not measured at that step
/// (e.g. validation every 100 steps). Kept in memory; written atomically.
class LossCurve {
 public:
  explicit LossCurve(std::vector<std::string> columns);
  const std::vector<std::string>& columns() const { return columns_; }
  /// Appends a row; throws UsageError if values.size() differs from the column count.
  void add(double step, const std::vector<double>& values);
  std::size_t size() const { return steps_.size(); }
  double step(std::size_t row) const { return steps_.at(row); }
  double value(std::size_t row, std::size_t column) const { return values_.at(row).at(column); }
  /// Drops rows with step > `step` (used when resuming from an earlier checkpoint).
  void truncateAfter(double step);
  /// "step,<columns...>" then one line per row; NaN written as an empty field.
  std::string toCsv() const;
  void writeCsv(const std::filesystem::path& path) const;
  /// Reads a file written by writeCsv; throws InputError naming the file and line otherwise.
  static LossCurve readCsv(const std::filesystem::path& path);
  /// One panel per column group: a line plot of every column against step, with axes,
  /// tick labels and a legend; `log_y` plots log10 of positive values. Columns whose name holds
  /// "success" are rates in [0, 1], drawn on a linear percentage axis on the right.
  void writePng(const std::filesystem::path& path, const std::string& title, bool log_y = true) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> steps_;
  std::vector<std::vector<double>> values_;
};

}  // namespace fewgrasp::learning
