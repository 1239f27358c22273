// Specifies the rate intervals and the paired test that reports give with every success rate.
#include "fewgrasp/evaluation/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {
namespace {

TEST(WilsonInterval, MatchesPublishedValues) {
  // Wilson (1927) at 95 %: 81 of 100 gives [0.7222, 0.8749]; 0 of 10 gives [0, 0.2775].
  const RateInterval r = wilsonInterval(81, 100);
  EXPECT_DOUBLE_EQ(r.rate, 0.81);
  EXPECT_NEAR(r.lower, 0.7222, 5e-4);
  EXPECT_NEAR(r.upper, 0.8749, 5e-4);
  const RateInterval none = wilsonInterval(0, 10);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 0.2775, 5e-4);
  const RateInterval all = wilsonInterval(20, 20);
  EXPECT_EQ(all.upper, 1.0);
  EXPECT_NEAR(all.lower, 0.8389, 5e-4);
}

TEST(WilsonInterval, NarrowsWithMoreTrials) {
  const RateInterval small = wilsonInterval(8, 10);
  const RateInterval large = wilsonInterval(80, 100);
  EXPECT_LT(large.upper - large.lower, small.upper - small.lower);
  EXPECT_LT(small.lower, 0.8);
  EXPECT_GT(small.upper, 0.8);
}

TEST(WilsonInterval, NoTrialsIsTheWholeRange) {
  const RateInterval r = wilsonInterval(0, 0);
  EXPECT_EQ(r.lower, 0.0);
  EXPECT_EQ(r.upper, 1.0);
  EXPECT_EQ(formatRate(r), "- (0 trials)");
}

TEST(WilsonInterval, RefusesMoreSuccessesThanTrialsAndABadQuantile) {
  EXPECT_THROW(wilsonInterval(3, 2), InputError);
  EXPECT_THROW(wilsonInterval(1, 2, 0.0), InputError);
  EXPECT_THROW(wilsonInterval(1, 2, std::nan("")), InputError);
}

TEST(WilsonInterval, FormatsInPercentWithTheCounts) {
  EXPECT_EQ(formatRate(wilsonInterval(81, 100)), "81.0 % [72.2, 87.5] (81 / 100)");
}

TEST(McNemarExact, CountsDiscordantPairsAndGivesTheBinomialTail) {
  // A right where B is wrong 9 times, the reverse once: p = 2 * (1 + 10) / 2^10 = 0.021484375.
  std::vector<bool> a, b;
  for (int i = 0; i < 9; ++i) { a.push_back(true); b.push_back(false); }
  a.push_back(false); b.push_back(true);
  for (int i = 0; i < 30; ++i) { a.push_back(i % 2 == 0); b.push_back(i % 2 == 0); }
  const PairedComparison c = mcnemarExact(a, b);
  EXPECT_EQ(c.trials, 40u);
  EXPECT_EQ(c.a_only, 9u);
  EXPECT_EQ(c.b_only, 1u);
  EXPECT_NEAR(c.p_value, 0.021484375, 1e-12);
}

TEST(McNemarExact, IdenticalOutcomesGiveNoEvidence) {
  const std::vector<bool> a{true, false, true};
  EXPECT_EQ(mcnemarExact(a, a).p_value, 1.0);
  EXPECT_THROW(mcnemarExact(a, {true}), InputError);
}

}  // namespace
}  // namespace fewgrasp::evaluation
