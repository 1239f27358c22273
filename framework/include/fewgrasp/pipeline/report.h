#pragma once
/// @file The output folder of a run: figures, tables and the Markdown report.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fewgrasp {

/// Collects what a run produces in its output folder; every file is written atomically.
class Report {
 public:
  explicit Report(std::filesystem::path output_dir);
  const std::filesystem::path& outputDir() const { return dir_; }
  /// Writes figures/<name>.png (RGB order) and remembers it for the report; returns the path.
  std::filesystem::path addFigure(const std::string& name, const cv::Mat& rgb);
  /// Adds a line to the report's notes section.
  void addNote(const std::string& line);
  const std::vector<std::filesystem::path>& figures() const { return figures_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> figures_;
  std::vector<std::string> notes_;
};

}  // namespace fewgrasp
