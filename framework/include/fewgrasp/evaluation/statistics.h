#pragma once
/// @file Interval estimates and paired tests for success rates of repeated episodes.
///
/// Every rate that a report gives (clutter cleared, precision, recall, success of a pose task)
/// is a count of successes in n independent trials. Ten or twenty episodes cannot tell a real
/// change from noise, so rates carry the Wilson score interval, which stays inside [0, 1] and
/// is honest at 0 % and 100 % (the normal approximation is not). Two policies or settings run
/// on the same scenes are compared with McNemar's exact test on the discordant pairs.
#include <cstddef>
#include <string>
#include <vector>

namespace fewgrasp::evaluation {

/// A rate with its two-sided confidence interval, all in [0, 1].
struct RateInterval {
  std::size_t successes = 0;
  std::size_t trials = 0;
  double rate = 0;   ///< successes / trials (0 when there are no trials)
  double lower = 0;  ///< lower bound of the interval
  double upper = 1;  ///< upper bound of the interval
};

/// The Wilson score interval of `successes` in `trials` at the two-sided level whose normal
/// quantile is `z` (1.959964 for 95 %). No trials give [0, 1]. Throws InputError when
/// successes > trials or z is not finite and positive.
RateInterval wilsonInterval(std::size_t successes, std::size_t trials, double z = 1.959963984540054);

/// "81.0 % [72.2, 87.5] (81 / 100)": the rate and its interval in percent, one decimal.
std::string formatRate(const RateInterval& interval);

/// The outcome of a paired comparison of A against B on the same trials.
struct PairedComparison {
  std::size_t trials = 0;
  std::size_t a_only = 0;  ///< trials A got right and B wrong
  std::size_t b_only = 0;  ///< trials B got right and A wrong
  double p_value = 1;      ///< two-sided exact McNemar (binomial on the discordant pairs)
};

/// McNemar's exact test on paired outcomes; `a` and `b` hold one success flag per trial, in
/// the same order. Throws InputError when the two lists differ in length.
PairedComparison mcnemarExact(const std::vector<bool>& a, const std::vector<bool>& b);

}  // namespace fewgrasp::evaluation
