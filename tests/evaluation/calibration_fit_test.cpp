// Confidence calibration: Platt scaling and isotonic regression recover a known map from
// synthetic scores, the ECE falls, and the sidecar file round-trips and rejects bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/score_calibration.h"
#include "fewgrasp/evaluation/calibration_fit.h"

using namespace fewgrasp;
using namespace fewgrasp::evaluation;

namespace {

double sigmoid(double x) { return 1 / (1 + std::exp(-x)); }
double logit(double s) { return std::log(s / (1 - s)); }

/// The true probability of a right grasp at raw score s: over-confident low, under-confident
/// high, as a Platt map with a = 2, b = -1.
double truth(double s) { return sigmoid(2 * logit(s) - 1); }

struct Samples {
  std::vector<double> scores;
  std::vector<bool> correct;
};
Samples draw(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.02, 0.98), coin(0, 1);
  Samples s;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = u(rng);
    s.scores.push_back(x);
    s.correct.push_back(coin(rng) < truth(x));
  }
  return s;
}

std::filesystem::path dir() {
  const auto d = std::filesystem::path(FEWGRASP_BINARY_DIR) / "test-out" / "calibration";
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(Calibration, PlattScalingRecoversAKnownMapFromSyntheticScores) {
  const Samples s = draw(20000, 3);
  const ScoreCalibration c = fitPlatt(s.scores, s.correct);
  EXPECT_NEAR(c.a, 2.0, 0.1);
  EXPECT_NEAR(c.b, -1.0, 0.1);
  for (double x : {0.1, 0.3, 0.5, 0.7, 0.9}) EXPECT_NEAR(c.apply(x), truth(x), 0.02) << x;
}

TEST(Calibration, IsotonicRegressionRecoversAKnownMapAndIsMonotone) {
  const Samples s = draw(20000, 4);
  const ScoreCalibration c = fitIsotonic(s.scores, s.correct);
  for (double x : {0.2, 0.4, 0.5, 0.6, 0.8}) EXPECT_NEAR(c.apply(x), truth(x), 0.05) << x;
  double last = -1;
  for (double x = 0; x <= 1.0; x += 0.01) {
    EXPECT_GE(c.apply(x), last);
    last = c.apply(x);
  }
}

TEST(Calibration, CalibratedScoresHaveASmallerExpectedCalibrationError) {
  const Samples fit = draw(5000, 5), held = draw(5000, 6);
  const ScoreCalibration c = fitPlatt(fit.scores, fit.correct);
  std::vector<double> after;
  for (double x : held.scores) after.push_back(c.apply(x));
  const double before_ece = expectedCalibrationError(held.scores, held.correct);
  const double after_ece = expectedCalibrationError(after, held.correct);
  EXPECT_GT(before_ece, 0.05);
  EXPECT_LT(after_ece, 0.03);
  // A threshold t on calibrated scores selects grasps right with frequency of about t or more.
  std::size_t picked = 0, right = 0;
  for (std::size_t i = 0; i < after.size(); ++i)
    if (after[i] >= 0.8) { ++picked; right += held.correct[i]; }
  ASSERT_GT(picked, 100u);
  EXPECT_GT(double(right) / double(picked), 0.8);
  const cv::Mat diagram = reliabilityDiagram(held.scores, after, held.correct);
  EXPECT_EQ(diagram.type(), CV_8UC3);
  EXPECT_GT(diagram.rows, 100);
}

TEST(Calibration, ExpectedCalibrationErrorOfAPerfectlyCalibratedBinIsZero) {
  // Bin [0.7, 0.8): four at 0.75, three right -> |0.75 - 0.75| = 0; bin [0.2, 0.3): two at 0.25, none right.
  const std::vector<double> s = {0.75, 0.75, 0.75, 0.75, 0.25, 0.25};
  const std::vector<bool> c = {true, true, true, false, false, false};
  EXPECT_NEAR(expectedCalibrationError(s, c), (4 * 0.0 + 2 * 0.25) / 6, 1e-12);
  EXPECT_THROW(expectedCalibrationError({0.5, 1.5}, {true, false}), InputError);
  EXPECT_THROW(fitPlatt({}, {}), InputError);
}

TEST(Calibration, TheSidecarRoundTripsBesideTheCheckpoint) {
  EXPECT_EQ(calibrationSidecarOf("models/igml_p.pt"), std::filesystem::path("models/igml_p.calibration.yaml"));
  const Samples s = draw(2000, 7);
  for (ScoreCalibration c : {fitPlatt(s.scores, s.correct), fitIsotonic(s.scores, s.correct)}) {
    c.command = "fewgrasp calibrate --dataset d --policy igml_p --checkpoint m.pt";
    const auto file = dir() / "roundtrip.calibration.yaml";
    writeCalibration(file, c);
    const ScoreCalibration r = readCalibration(file);
    EXPECT_EQ(r.command, c.command);
    EXPECT_EQ(r.examples, c.examples);
    for (double x : {0.05, 0.33, 0.5, 0.81, 0.99}) EXPECT_NEAR(r.apply(x), c.apply(x), 1e-6) << x;
  }
  EXPECT_FALSE(loadCalibrationSidecar(dir() / "no_such_model.pt").has_value());
}

TEST(Calibration, AMalformedSidecarIsAnInputErrorNamingFileLineKeyAndValue) {
  const auto file = dir() / "bad.calibration.yaml";
  writeTextAtomically(file, "method: platt\na: -2\nb: 0\n");
  try {
    readCalibration(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.calibration.yaml:2: a = '-2'; expected a positive slope"), std::string::npos)
        << e.what();
  }
  writeTextAtomically(file, "method: spline\n");
  EXPECT_THROW(readCalibration(file), InputError);
  writeTextAtomically(file, "method: isotonic\nscores: [0.2, 0.1]\nprobabilities: [0.1, 0.2]\n");
  EXPECT_THROW(readCalibration(file), InputError);
  writeTextAtomically(file, "method: platt\na: 1\nb: 0\nslope: 3\n");
  EXPECT_THROW(readCalibration(file), InputError);
}
