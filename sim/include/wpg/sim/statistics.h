#pragma once
// Statistics over sensor-noise seeds (issue 31): the spread of a metric and the paired difference
// of two methods run with the same seeds, with its 95 % confidence interval. Paired t interval: the
// runs of one seed share their noise, so the per-seed differences are the sample; with the 2-16
// seeds a comparison affords, a bootstrap interval is too coarse (it cannot be wider than the
// sample's range) and the t interval's normality assumption is the lesser error.

#include <vector>

namespace wpg::sim {

/// Mean and sample standard deviation (n - 1) of n values; sd 0 for n < 2, NaN mean for n = 0.
struct Spread {
  double mean = 0.0, sd = 0.0;
  int n = 0;
};
Spread spreadOf(const std::vector<double>& values);

/// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom (the half-width factor of
/// a two-sided 95 % interval): tQuantileTwoSided(0.05, dof). InvalidArgumentError for dof < 1.
double tQuantile975(int dof);

/// The paired difference b_i - a_i: its mean, standard deviation and two-sided 95 % t interval
///   mean -+ t_{0.975, n-1} sd / sqrt(n);
/// without an interval (low = high = mean) for n < 2. InvalidArgumentError for sizes that differ.
struct PairedDifference {
  double mean = 0.0, sd = 0.0, low = 0.0, high = 0.0;
  int n = 0;
  /// The interval excludes zero.
  bool significant() const { return n >= 2 && (low > 0.0 || high < 0.0); }
};
PairedDifference pairedDifference(const std::vector<double>& a, const std::vector<double>& b);

/// The two-sided p-value of a t statistic with `dof` >= 1 degrees of freedom,
///   p = I_{dof / (dof + t^2)}(dof / 2, 1 / 2)
/// (the regularized incomplete beta function, by its continued fraction; within 1e-10).
double tTwoSidedP(double t, int dof);

/// The p-value of a paired difference's mean against zero (1 without an interval, n < 2; 0 when
/// every difference is the same non-zero value).
double pValue(const PairedDifference& d);

/// The t value whose two-sided p-value (tTwoSidedP) is `alpha` in (0, 1): the 1 - alpha / 2
/// quantile of Student's t with `dof` >= 1 degrees of freedom (by bisection on tTwoSidedP, which
/// falls with |t|; within 1e-9). InvalidArgumentError otherwise.
double tQuantileTwoSided(double alpha, int dof);

/// d with its interval at the two-sided level `alpha`: mean -+ t(alpha, n - 1) sd / sqrt(n)
/// (tQuantileTwoSided); d itself for n < 2.
PairedDifference withLevel(const PairedDifference& d, double alpha);

/// The level of each of m p-values' intervals that agrees with Holm's step-down test at `alpha`:
/// the i-th smallest p, rejected at step i, gets alpha / (m - i + 1); every p not rejected gets
/// alpha / (m - r), r the number rejected. An interval at its level excludes zero exactly when Holm
/// rejects (each p rejected below its level, each p not rejected at least alpha / (m - r)); each is at
/// least as wide as the unadjusted one. They are not simultaneous intervals (Bonferroni's, at
/// alpha / m, would be). In the input's order.
std::vector<double> holmLevels(const std::vector<double>& p, double alpha);

/// Holm's step-down adjustment of m p-values for testing them together (the family-wise error at
/// most the level): the i-th smallest becomes max over j <= i of min(1, (m - j + 1) p_(j)); in the
/// input's order.
std::vector<double> holmAdjusted(const std::vector<double>& p);

}  // namespace wpg::sim
