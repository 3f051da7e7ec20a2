// The statistics of a comparison over seeds (issue 31): the t quantile against published values,
// the spread and the paired interval on hand-computed examples, and the interval's coverage on
// seeded normal samples.
#include "wpg/sim/statistics.h"

#include <gtest/gtest.h>

#include <random>

#include "wpg/error.h"

namespace wpg::sim {
namespace {

// Student's t, 0.975 quantiles (the usual tables, e.g. NIST/SEMATECH e-Handbook 1.3.6.7.2), within
// their 3 decimals.
TEST(Statistics, TQuantileMatchesThePublishedTable) {
  const std::pair<int, double> table[] = {{1, 12.706}, {2, 4.303},  {5, 2.571},  {7, 2.365},   {10, 2.228},
                                          {30, 2.042}, {40, 2.021}, {60, 2.000}, {100, 1.984}, {120, 1.980}};
  for (const auto& [dof, t] : table) EXPECT_NEAR(tQuantile975(dof), t, 1e-3) << dof;
  EXPECT_NEAR(tQuantile975(100000), 1.960, 1e-3);
  EXPECT_THROW(tQuantile975(0), InvalidArgumentError);
}

TEST(Statistics, SpreadAndPairedIntervalOnHandComputedExamples) {
  const Spread s = spreadOf({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, 1.290994, 1e-6);  // sqrt(5/3)
  EXPECT_EQ(spreadOf({7.0}).sd, 0.0);
  // Differences 0.1, 0.3, 0.2, 0.2: mean 0.2, sd sqrt(0.02/3), half-width t sd / 2 (t = 3.182446, the
  // 0.975 quantile with 3 dof to 7 digits).
  const PairedDifference p = pairedDifference({1.0, 2.0, 3.0, 4.0}, {1.1, 2.3, 3.2, 4.2});
  EXPECT_NEAR(p.mean, 0.2, 1e-12);
  EXPECT_NEAR(p.sd, 0.0816497, 1e-6);
  EXPECT_NEAR(p.low, 0.2 - 3.182446 * 0.0816497 / 2.0, 1e-6);
  EXPECT_NEAR(p.high, 0.2 + 3.182446 * 0.0816497 / 2.0, 1e-6);
  EXPECT_TRUE(p.significant());
  const PairedDifference zero = pairedDifference({0.0, 0.0, 0.0, 0.0}, {-1.0, 1.0, 0.5, -0.5});
  EXPECT_LT(zero.low, 0.0);
  EXPECT_GT(zero.high, 0.0);
  EXPECT_FALSE(zero.significant());
  EXPECT_FALSE(pairedDifference({1.0}, {2.0}).significant()) << "one pair: no interval";
  EXPECT_THROW(pairedDifference({1.0}, {1.0, 2.0}), InvalidArgumentError);
}

// 2000 comparisons of 8 seeds whose paired differences are normal (mean 0.3, sd 0.5; the pairs'
// common part, drawn too, cancels): the interval holds the true mean in 95 % of them, within 3
// binomial standard deviations (0.015).
TEST(Statistics, ThePairedIntervalCoversTheTrueDifference95PercentOfTheTime) {
  std::mt19937_64 generator(20261223);
  std::normal_distribution<double> common(2.0, 1.0), noise(0.0, 0.5);
  int covered = 0;
  constexpr int kTrials = 2000;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<double> a, b;
    for (int i = 0; i < 8; ++i) {
      const double c = common(generator);
      a.push_back(c);
      b.push_back(c + 0.3 + noise(generator));
    }
    const PairedDifference p = pairedDifference(a, b);
    covered += p.low <= 0.3 && 0.3 <= p.high;
  }
  EXPECT_NEAR(static_cast<double>(covered) / kTrials, 0.95, 0.015);
}

// The t distribution's two-sided p against published values (the table's quantiles give 0.05 and
// 0.01; t = 0 gives 1), within 1e-3 of the tables' rounding; Holm's adjustment on a hand-worked
// example (p = 0.01, 0.04, 0.03, 0.20 -> 0.04, 0.09, 0.09, 0.20); a paired difference's p.
TEST(Statistics, TheTDistributionsPAndHolmsAdjustment) {
  EXPECT_NEAR(tTwoSidedP(12.706, 1), 0.05, 1e-4);
  EXPECT_NEAR(tTwoSidedP(2.365, 7), 0.05, 1e-4);
  EXPECT_NEAR(tTwoSidedP(3.499, 7), 0.01, 1e-4);
  EXPECT_NEAR(tTwoSidedP(2.042, 30), 0.05, 1e-4);
  EXPECT_NEAR(tTwoSidedP(-2.042, 30), 0.05, 1e-4);
  EXPECT_DOUBLE_EQ(tTwoSidedP(0.0, 5), 1.0);
  EXPECT_NEAR(tTwoSidedP(1.96, 100000), 0.05, 1e-4);
  const std::vector<double> holm = holmAdjusted({0.01, 0.04, 0.03, 0.20});
  const double expected[] = {0.04, 0.09, 0.09, 0.20};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(holm[i], expected[i], 1e-12) << i;
  // Differences 0.1, 0.3, 0.2, 0.2: t = 0.2 / (0.0816497 / 2) = 4.899 with 3 dof, p = 0.0163.
  EXPECT_NEAR(pValue(pairedDifference({1.0, 2.0, 3.0, 4.0}, {1.1, 2.3, 3.2, 4.2})), 0.0163, 1e-3);
}

// The quantile for any level against the tables (0.995 quantiles: 7 dof 3.499, 30 dof 2.750); and the intervals at
// Holm's levels: on seeded random families of 2-40 paired samples (their own generator), an interval excludes zero
// exactly when Holm's adjusted p is below 0.05, and none is narrower than its unadjusted 95 % interval.
TEST(Statistics, IntervalsAtHolmsLevelsAgreeWithHolmsVerdicts) {
  EXPECT_NEAR(tQuantileTwoSided(0.01, 7), 3.499, 1e-3);
  EXPECT_NEAR(tQuantileTwoSided(0.01, 30), 2.750, 1e-3);
  EXPECT_NEAR(tTwoSidedP(tQuantileTwoSided(0.05 / 36, 7), 7), 0.05 / 36, 1e-9);
  EXPECT_THROW(tQuantileTwoSided(0.0, 3), InvalidArgumentError);
  EXPECT_THROW(tQuantileTwoSided(0.05, 0), InvalidArgumentError);
  const std::vector<double> levels = holmLevels({0.01, 0.04, 0.03, 0.20}, 0.05);  // rejects only 0.01
  const double expected[] = {0.05 / 4, 0.05 / 3, 0.05 / 3, 0.05 / 3};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(levels[i], expected[i], 1e-15) << i;

  std::mt19937 random(20261223);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> cells(2, 40), shift(0, 3);
  int rejected = 0, kept = 0;
  for (int family = 0; family < 200; ++family) {
    std::vector<PairedDifference> d;
    std::vector<double> p;
    for (int c = cells(random); c > 0; --c) {
      std::vector<double> a(8), b(8);
      const double effect = 0.6 * shift(random);  // 0 to 1.8 sd
      for (int i = 0; i < 8; ++i) a[i] = noise(random), b[i] = a[i] + effect + noise(random);
      d.push_back(pairedDifference(a, b));
      p.push_back(pValue(d.back()));
    }
    const std::vector<double> holm = holmAdjusted(p), level = holmLevels(p, 0.05);
    for (std::size_t c = 0; c < d.size(); ++c) {
      const PairedDifference adjusted = withLevel(d[c], level[c]);
      EXPECT_EQ(adjusted.significant(), holm[c] < 0.05) << "family " << family << ", cell " << c;
      EXPECT_LE(adjusted.low, d[c].low + 1e-12);
      EXPECT_GE(adjusted.high, d[c].high - 1e-12);
      (holm[c] < 0.05 ? rejected : kept) += 1;
    }
  }
  EXPECT_GT(rejected, 100);  // both outcomes are exercised
  EXPECT_GT(kept, 100);
}

}  // namespace
}  // namespace wpg::sim
