#pragma once
/// @file Fitting a confidence calibration (Platt scaling or isotonic regression) on scores with
/// their outcomes, the expected calibration error, and the reliability diagram.
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/core/score_calibration.h"

namespace fewgrasp::evaluation {

/// Platt scaling on the logit of the scores: the a, b maximising the likelihood of `correct`
/// (Newton's method on the two parameters, with a small ridge so that separable data stays
/// finite). Throws InputError for empty or unequal lists or a score outside [0, 1].
ScoreCalibration fitPlatt(const std::vector<double>& scores, const std::vector<bool>& correct);

/// Isotonic regression (pool adjacent violators): the non-decreasing step map of score to the
/// frequency of `correct`, one knot per pooled block at its mean score. Same errors as fitPlatt.
ScoreCalibration fitIsotonic(const std::vector<double>& scores, const std::vector<bool>& correct);

/// One bin of a reliability diagram.
struct ReliabilityBin {
  double lower = 0, upper = 0;  ///< score range [lower, upper)
  std::size_t count = 0;
  double mean_score = 0;        ///< mean confidence of the bin's examples
  double accuracy = 0;          ///< fraction of them correct
};
/// Equal-width bins over [0, 1] (the last includes 1).
std::vector<ReliabilityBin> reliabilityBins(const std::vector<double>& scores, const std::vector<bool>& correct,
                                            int bins = 10);

/// Expected calibration error: the count-weighted mean of |accuracy - mean score| over the bins.
double expectedCalibrationError(const std::vector<double>& scores, const std::vector<bool>& correct, int bins = 10);

/// A reliability diagram (BGR, about 480 x 480): per bin, accuracy against mean confidence for
/// the raw scores (grey) and the calibrated ones (blue), the diagonal, and both ECEs.
cv::Mat reliabilityDiagram(const std::vector<double>& raw, const std::vector<double>& calibrated,
                           const std::vector<bool>& correct, int bins = 10);

}  // namespace fewgrasp::evaluation
