#include "wpg/planner/polynomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/spline_checks.h"
#include "wpg/error.h"
#include "wpg/planner/piecewise_polynomial.h"

namespace wpg::planner {
namespace {

TEST(Polynomial, DerivativesMatchTheMonomialFormula) {
  const Polynomial p({1.0, -2.0, 3.0, 0.5, -0.25, 0.125});
  const double x = 0.7;
  // d^d/dx^d sum c_k x^k = sum_{k>=d} c_k k!/(k-d)! x^(k-d)
  for (int d = 0; d <= 5; ++d) {
    double expected = 0.0;
    for (int k = d; k <= 5; ++k) {
      double factor = 1.0;
      for (int j = k - d + 1; j <= k; ++j) factor *= j;
      expected += p.coefficients()[k] * factor * std::pow(x, k - d);
    }
    EXPECT_NEAR(p.evaluate(x, d), expected, 1e-13) << "derivative " << d;
  }
  EXPECT_EQ(p.evaluate(x, 6), 0.0);
  EXPECT_THROW(p.evaluate(x, -1), InvalidArgumentError);
}

TEST(Polynomial, DerivativesAgreeWithCentralDifferences) {
  const Polynomial p({0.3, 1.1, -0.7, 2.0, -1.5, 0.9});
  const double step = 1e-5;
  for (double x : {-0.5, 0.0, 0.4, 1.3}) {
    for (int d = 1; d <= 5; ++d) {
      const double fd = (p.evaluate(x + step, d - 1) - p.evaluate(x - step, d - 1)) / (2 * step);
      EXPECT_NEAR(p.evaluate(x, d), fd, 1e-6 * (1 + std::abs(fd))) << "x " << x << " derivative " << d;
    }
  }
}

TEST(Polynomial, EvaluateUpToSecondMatchesEvaluate) {
  const Polynomial p({0.3, 1.1, -0.7, 2.0, -1.5, 0.9});
  for (double x : {-1.0, 0.0, 0.25, 2.0}) {
    const auto v = p.evaluateUpToSecond(x);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(v[d], p.evaluate(x, d), 1e-12);
  }
}

TEST(Polynomial, QuinticHermiteMeetsItsEndTriples) {
  const double h = 0.37;
  const Polynomial p = Polynomial::quinticHermite(h, 1.0, -2.0, 3.0, 0.5, 4.0, -6.0);
  EXPECT_NEAR(p.evaluate(0.0, 0), 1.0, 1e-12);
  EXPECT_NEAR(p.evaluate(0.0, 1), -2.0, 1e-12);
  EXPECT_NEAR(p.evaluate(0.0, 2), 3.0, 1e-12);
  EXPECT_NEAR(p.evaluate(h, 0), 0.5, 1e-11);
  EXPECT_NEAR(p.evaluate(h, 1), 4.0, 1e-10);
  EXPECT_NEAR(p.evaluate(h, 2), -6.0, 1e-9);
  EXPECT_THROW(Polynomial::quinticHermite(0.0, 0, 0, 0, 0, 0, 0), InvalidArgumentError);
}

TEST(Polynomial, CubicFromMomentsMeetsValuesAndMoments) {
  const double h = 0.8;
  const Polynomial p = Polynomial::cubicFromMoments(h, 1.0, 2.0, -3.0, 5.0);
  EXPECT_NEAR(p.evaluate(0.0), 1.0, 1e-14);
  EXPECT_NEAR(p.evaluate(h), 2.0, 1e-14);
  EXPECT_NEAR(p.evaluate(0.0, 2), -3.0, 1e-14);
  EXPECT_NEAR(p.evaluate(h, 2), 5.0, 1e-13);
  EXPECT_EQ(p.evaluate(0.3, 4), 0.0);
}

TEST(PiecewisePolynomial, RejectsMalformedBreakpoints) {
  const std::vector<Polynomial> two(2);
  EXPECT_THROW(PiecewisePolynomial({0.0, 1.0}, two), InvalidArgumentError);
  EXPECT_THROW(PiecewisePolynomial({0.0, 1.0, 1.0}, two), InvalidArgumentError);
  EXPECT_THROW(PiecewisePolynomial({0.0, NAN, 2.0}, two), InvalidArgumentError);
  EXPECT_THROW(PiecewisePolynomial({}, {}), InvalidArgumentError);
}

TEST(PiecewisePolynomial, SegmentLookupAndDomain) {
  const PiecewisePolynomial f({0.0, 1.0, 2.5, 3.0}, {Polynomial({1.0}), Polynomial({2.0}), Polynomial({3.0})});
  EXPECT_EQ(f.segmentIndex(0.0), 0u);
  EXPECT_EQ(f.segmentIndex(0.999), 0u);
  EXPECT_EQ(f.segmentIndex(1.0), 1u);  // the right-hand segment owns an interior breakpoint
  EXPECT_EQ(f.segmentIndex(2.7), 2u);
  EXPECT_EQ(f.segmentIndex(3.0), 2u);
  EXPECT_EQ(f.evaluate(2.5), 3.0);
  EXPECT_THROW(f.evaluate(-0.1), InvalidArgumentError);
  EXPECT_THROW(f.evaluate(3.1), InvalidArgumentError);
  EXPECT_THROW(f.evaluate(NAN), InvalidArgumentError);
}

TEST(PiecewisePolynomial, MonotoneEvaluationEqualsBinarySearch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0), length(0.05, 0.3);
  std::vector<double> breaks{0.0};
  std::vector<Polynomial> segments;
  for (int i = 0; i < 40; ++i) {
    Polynomial::Coefficients c;
    for (double& v : c) v = coefficient(rng);
    segments.emplace_back(c);
    breaks.push_back(breaks.back() + length(rng));
  }
  const PiecewisePolynomial f(breaks, segments);
  const auto times = testing::grid(f.startTime(), f.endTime(), 1001);
  for (int d = 0; d <= 3; ++d) {
    const auto sampled = f.sample(times, d);
    for (std::size_t i = 0; i < times.size(); ++i) ASSERT_EQ(sampled[i], f.evaluate(times[i], d));
  }
  // Going back in time is allowed (a binary search) and gives the same values.
  MonotoneEvaluator evaluator(f);
  EXPECT_EQ(evaluator.evaluate(3.0), f.evaluate(3.0));
  EXPECT_EQ(evaluator.evaluate(0.5, 1), f.evaluate(0.5, 1));
  EXPECT_EQ(evaluator.evaluate(0.7), f.evaluate(0.7));
  EXPECT_THROW(evaluator.evaluate(f.endTime() + 1.0), InvalidArgumentError);
}

TEST(PiecewisePolynomial, MonotoneEvaluationOfConstantSegments) {
  // A standing foot: constant segments between moving ones, read forwards and backwards.
  const PiecewisePolynomial f({0.0, 0.4, 1.0, 1.5, 2.0},
                              {Polynomial(Polynomial::Coefficients{0.2, 0, 0, 0, 0, 0}),
                               Polynomial(Polynomial::Coefficients{0.2, 0.1, -0.3, 0.5, 0.2, -0.1}),
                               Polynomial(Polynomial::Coefficients{-0.7, 0, 0, 0, 0, 0}),
                               Polynomial(Polynomial::Coefficients{-0.7, 0, 0, 1e-300, 0, 0})});
  EXPECT_TRUE(f.segment(0).isConstant());
  EXPECT_FALSE(f.segment(1).isConstant());
  EXPECT_FALSE(f.segment(3).isConstant());
  MonotoneEvaluator evaluator(f);
  std::vector<double> times = testing::grid(0.0, 2.0, 401);
  const std::vector<double> back = {1.9, 1.2, 0.5, 0.1, 1.7};
  times.insert(times.end(), back.begin(), back.end());
  for (double t : times) {
    const auto v = evaluator.evaluateUpToSecond(t);
    for (int d = 0; d <= 2; ++d) ASSERT_NEAR(v[static_cast<std::size_t>(d)], f.evaluate(t, d), 1e-13) << "t " << t;
    if (f.segment(f.segmentIndex(t)).isConstant()) {
      EXPECT_EQ(v[0], f.evaluate(t));
      EXPECT_EQ(v[1], 0.0);
      EXPECT_EQ(v[2], 0.0);
    }
  }
  // The Taylor shift of a constant is the constant.
  EXPECT_EQ(f.segment(2).shifted(0.3).coefficients(), f.segment(2).coefficients());
}

// A splice takes the first spline up to t (cutting the segment that contains it) and the second
// from t on; shifting in time moves the breakpoints and keeps the segments.
TEST(PiecewisePolynomial, SplicedAndShiftedInTime) {
  const PiecewisePolynomial a({0.0, 1.0, 2.0}, {Polynomial(Polynomial::Coefficients{1, 2, 0, 0, 0, 0}),
                                                Polynomial(Polynomial::Coefficients{3, -1, 0.5, 0, 0, 0})});
  const PiecewisePolynomial b({0.0, 0.7}, {Polynomial(Polynomial::Coefficients{-2, 0.3, 0, 1, 0, 0})});
  const PiecewisePolynomial later = shiftedInTime(b, 1.3);
  EXPECT_EQ(later.startTime(), 1.3);
  EXPECT_NEAR(later.evaluate(1.5, 1), b.evaluate(0.2, 1), 1e-12);
  const PiecewisePolynomial s = spliced(a, later, 1.3);
  EXPECT_EQ(s.segmentCount(), 3u);
  EXPECT_EQ(s.endTime(), 2.0);
  for (double t : {0.0, 0.5, 1.0, 1.2}) EXPECT_EQ(s.evaluate(t), a.evaluate(t)) << t;
  for (double t : {1.3, 1.6, 2.0}) EXPECT_EQ(s.evaluate(t, 2), later.evaluate(t, 2)) << t;
  EXPECT_THROW(spliced(a, later, 1.0), InvalidArgumentError);                  // the second does not start there
  EXPECT_THROW(spliced(a, shiftedInTime(b, 2.5), 2.5), InvalidArgumentError);  // outside the first
}

}  // namespace
}  // namespace wpg::planner
