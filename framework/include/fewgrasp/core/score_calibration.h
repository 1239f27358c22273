#pragma once
/// @file A monotone map from a policy's raw grasp confidence to the probability that the grasp
/// is right, fitted on held-out training examples (`fewgrasp calibrate`) and kept in a small
/// YAML file beside the checkpoint (`igml_p.pt` -> `igml_p.calibration.yaml`). Policies attach
/// it to their maps when the file is present; decoders apply it to the scores they return.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fewgrasp {

/// The fitted map.
struct ScoreCalibration {
  enum class Method { Platt, Isotonic };
  Method method = Method::Platt;
  /// Platt scaling on the logit: p = 1 / (1 + exp(-(a * logit(s) + b))); a = 1, b = 0 is the identity.
  double a = 1, b = 0;
  /// Isotonic regression: non-decreasing probabilities at increasing scores; linear between
  /// knots, constant beyond the first and the last.
  std::vector<double> knot_scores, knot_probabilities;
  std::string command;        ///< the command line that fitted it (provenance)
  std::size_t examples = 0;   ///< held-out training examples it was fitted on
  double ece_before = 0, ece_after = 0;  ///< expected calibration error on them, before and after

  /// The calibrated probability of a raw score in [0, 1]; non-decreasing in `score`.
  double apply(double score) const;
};

/// `checkpoint` with its extension replaced: `models/igml_p.pt` -> `models/igml_p.calibration.yaml`.
std::filesystem::path calibrationSidecarOf(const std::filesystem::path& checkpoint);

/// Writes `c` as YAML to `path` (through a temporary file).
void writeCalibration(const std::filesystem::path& path, const ScoreCalibration& c);

/// Reads a calibration file. Throws InputError naming the file, the line, the key, the value
/// and what was expected for a malformed one.
ScoreCalibration readCalibration(const std::filesystem::path& path);

/// The sidecar of `checkpoint`, when that file exists; nullopt otherwise (or for an empty path).
std::optional<ScoreCalibration> loadCalibrationSidecar(const std::filesystem::path& checkpoint);

}  // namespace fewgrasp
