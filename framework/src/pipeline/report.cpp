#include "fewgrasp/pipeline/report.h"

#include "fewgrasp/core/atomic_file.h"

namespace fewgrasp {

Report::Report(std::filesystem::path output_dir) : dir_(std::move(output_dir)) {
  // Frames of an earlier run into the same folder would sit beside this run's under the same
  // names (pick_e004_03.png from a run that made more attempts) and mislead whoever looks.
  std::filesystem::remove_all(dir_ / "figures");
}

std::filesystem::path Report::addFigure(const std::string& name, const cv::Mat& rgb) {
  const auto path = dir_ / "figures" / (name + ".png");
  writePngAtomically(path, rgb);
  figures_.push_back(path);
  return path;
}

void Report::addNote(const std::string& line) { notes_.push_back(line); }

void Report::setSummary(const std::string& name, const std::string& value) {
  for (auto& [k, v] : summary_)
    if (k == name) {
      v = value;
      return;
    }
  summary_.emplace_back(name, value);
}

}  // namespace fewgrasp
