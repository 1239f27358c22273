#pragma once
/// @file What the pose tasks (upright placement, insertion) keep over a run: each episode's
/// pose errors against the world's truth (as decoded and as refined in depth) and other
/// errors in mm, drawn as one histogram PNG in the report, and the success rate with its
/// Wilson 95 % interval as the report's headline.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/execution/pose_refinement.h"
#include "fewgrasp/pipeline/report.h"

namespace fewgrasp::execution {

class PoseRunLog {
 public:
  /// `task` names the figure (`<task>_errors.png`) and the headline ("upright", "insertion").
  explicit PoseRunLog(std::string task) : task_(std::move(task)) {}
  /// One episode's pose errors: as decoded, and as refined (absent when not refined).
  void addPose(const PoseError& decoded, const std::optional<PoseError>& refined);
  /// One value of another error panel ("hole centre", "in-hand tip", ...), in `unit`, with an
  /// optional tolerance line; panels appear in the order first added.
  void addValue(const std::string& panel, const std::string& unit, double value,
                std::optional<double> tolerance = std::nullopt);
  /// Judges one episode's decoded pose and, when there is one, its refined pose against the
  /// truth of `object`; adds both to the log and their errors to `metrics` (decoded_*_error_*
  /// and *_error_*), and returns the report line's part "pose decoded ..., refined ...".
  std::string addPoseOf(const DecodedPose& decoded, const std::optional<RefinedPose>& refined,
                        const world::PlacedObject& object, std::vector<std::pair<std::string, double>>& metrics);
  /// One episode's outcome.
  void addOutcome(bool success) { ++episodes_; successes_ += success ? 1 : 0; }
  /// Rewrites the histogram figure (added to the report the first time) and sets the
  /// headlines: "<task> success" with its Wilson 95 % interval, and the median pose errors.
  void publish(Report& report);

 private:
  struct Panel {
    std::string title, unit;
    std::vector<double> values;
    std::optional<double> tolerance;
  };
  std::string task_;
  std::size_t episodes_ = 0, successes_ = 0;
  std::vector<PoseError> decoded_, refined_;
  std::vector<Panel> panels_;
  std::optional<std::filesystem::path> figure_;
};

/// "p1 1.2 mm, p2 3.4 mm, axis 0.8 deg": one pose error for an episode's report line.
std::string describe(const PoseError& error);

}  // namespace fewgrasp::execution
