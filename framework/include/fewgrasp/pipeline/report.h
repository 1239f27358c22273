#pragma once
/// @file The output folder of a run: figures, tables and the Markdown report.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace fewgrasp {

/// Collects what a run produces in its output folder; every file is written atomically.
class Report {
 public:
  /// Starts a run's output in `output_dir`; the figures/ folder an earlier run left there is
  /// removed (the other files are replaced when this run writes them).
  explicit Report(std::filesystem::path output_dir);
  const std::filesystem::path& outputDir() const { return dir_; }
  /// Writes figures/<name>.png (RGB order) and remembers it for the report; returns the path.
  std::filesystem::path addFigure(const std::string& name, const cv::Mat& rgb);
  /// Adds a line to the report's notes section.
  void addNote(const std::string& line);
  /// Sets a headline figure of the whole run (e.g. "precision" -> "93.4 % (57/61)"), shown at
  /// the top of report.md and printed by `fewgrasp run`; setting a name again replaces its
  /// value, so an executor can keep a running total up to date after every episode.
  void setSummary(const std::string& name, const std::string& value);
  const std::vector<std::filesystem::path>& figures() const { return figures_; }
  const std::vector<std::string>& notes() const { return notes_; }
  /// Headline figures in the order they were first set.
  const std::vector<std::pair<std::string, std::string>>& summary() const { return summary_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> figures_;
  std::vector<std::string> notes_;
  std::vector<std::pair<std::string, std::string>> summary_;
};

}  // namespace fewgrasp
