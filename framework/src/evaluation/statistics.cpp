#include "fewgrasp/evaluation/statistics.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {

RateInterval wilsonInterval(std::size_t successes, std::size_t trials, double z) {
  if (successes > trials)
    throw InputError(fmt::format("wilsonInterval: {} successes in {} trials; expected at most as many successes as trials",
                                 successes, trials));
  if (!std::isfinite(z) || z <= 0)
    throw InputError(fmt::format("wilsonInterval: z = {}; expected a finite number > 0", z));
  RateInterval out;
  out.successes = successes;
  out.trials = trials;
  if (trials == 0) return out;
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  out.rate = p;
  // The exact ends are 0 and 1 at p = 0 and p = 1; clamp the rounding of centre ± half there.
  out.lower = successes == 0 ? 0.0 : std::clamp(centre - half, 0.0, 1.0);
  out.upper = successes == trials ? 1.0 : std::clamp(centre + half, 0.0, 1.0);
  return out;
}

std::string formatRate(const RateInterval& r) {
  if (r.trials == 0) return "- (0 trials)";
  return fmt::format("{:.1f} % [{:.1f}, {:.1f}] ({} / {})", 100 * r.rate, 100 * r.lower, 100 * r.upper,
                     r.successes, r.trials);
}

namespace {
/// log C(n, k), exact enough for the binomial tails of a few thousand trials.
double logChoose(std::size_t n, std::size_t k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}
}  // namespace

PairedComparison mcnemarExact(const std::vector<bool>& a, const std::vector<bool>& b) {
  if (a.size() != b.size())
    throw InputError(fmt::format("mcnemarExact: {} outcomes for A and {} for B; expected one pair per trial",
                                 a.size(), b.size()));
  PairedComparison out;
  out.trials = a.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] && !b[i]) ++out.a_only;
    if (b[i] && !a[i]) ++out.b_only;
  }
  const std::size_t n = out.a_only + out.b_only;
  if (n == 0) return out;  // no discordant pair: no evidence of a difference, p = 1
  // Two-sided: twice the smaller binomial(n, 1/2) tail, at most 1.
  const std::size_t k = std::min(out.a_only, out.b_only);
  double tail = 0;
  for (std::size_t i = 0; i <= k; ++i) tail += std::exp(logChoose(n, i) - n * std::log(2.0));
  out.p_value = std::min(1.0, 2 * tail);
  return out;
}

}  // namespace fewgrasp::evaluation
