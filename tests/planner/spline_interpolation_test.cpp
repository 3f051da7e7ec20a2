#include "wpg/planner/spline_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/spline_checks.h"
#include "wpg/planner/error.h"

namespace wpg::planner {
namespace {

using testing::grid;
using testing::maxAtBreakpoints;
using testing::maxJump;

/// Knots on [-1, 1] with random segment lengths varying by up to a factor of 20.
std::vector<double> randomKnots(std::mt19937& rng, std::size_t segments) {
  std::uniform_real_distribution<double> length(0.02, 0.4);
  std::vector<double> t{0.0};
  for (std::size_t i = 0; i < segments; ++i) t.push_back(t.back() + length(rng));
  const double span = t.back();
  for (double& ti : t) ti = -1.0 + 2.0 * ti / span;
  t.back() = 1.0;
  return t;
}

BoundaryTriple tripleOf(const Polynomial& p, double t) { return {p.evaluate(t), p.evaluate(t, 1), p.evaluate(t, 2)}; }

// A quintic spline reproduces every quintic polynomial given its own end derivatives.
TEST(InterpolateQuintic, ReproducesQuinticPolynomialsExactly) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  for (std::size_t segments : {1u, 2u, 3u, 10u, 60u}) {
    for (int draw = 0; draw < 5; ++draw) {
      Polynomial::Coefficients c;
      for (double& v : c) v = coefficient(rng);
      const Polynomial p(c);
      const auto t = randomKnots(rng, segments);
      std::vector<double> y;
      for (double ti : t) y.push_back(p.evaluate(ti));
      const auto s = interpolateQuintic(t, y, tripleOf(p, t.front()), tripleOf(p, t.back()));
      for (double x : grid(t.front(), t.back(), 400)) {
        ASSERT_NEAR(s.evaluate(x), p.evaluate(x), 1e-10) << segments << " segments, t = " << x;
        ASSERT_NEAR(s.evaluate(x, 1), p.evaluate(x, 1), 1e-8) << segments << " segments, t = " << x;
      }
    }
  }
}

TEST(InterpolateQuintic, IsC4AndMeetsItsData) {
  std::mt19937 rng(3);
  const auto t = randomKnots(rng, 30);
  std::vector<double> y;
  for (double ti : t) y.push_back(std::sin(3.0 * ti) + 0.2 * ti);
  const BoundaryTriple start{0.0, 1.5, -2.0}, end{0.0, -0.5, 4.0};
  const auto s = interpolateQuintic(t, y, start, end);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(s.evaluate(t[i]), y[i], 1e-12);
  EXPECT_NEAR(s.evaluate(t.front(), 1), start.derivative, 1e-10);
  EXPECT_NEAR(s.evaluate(t.front(), 2), start.second, 1e-9);
  EXPECT_NEAR(s.evaluate(t.back(), 1), end.derivative, 1e-10);
  EXPECT_NEAR(s.evaluate(t.back(), 2), end.second, 1e-9);
  for (int d = 0; d <= 4; ++d) {
    EXPECT_LT(maxJump(s, d), 1e-9 * (1.0 + maxAtBreakpoints(s, d))) << "derivative " << d;
  }
  // The fifth derivative is piecewise constant and does jump: the check above can fail.
  EXPECT_GT(maxJump(s, 5), 1e-3 * maxAtBreakpoints(s, 5));
}

TEST(InterpolateCubic, ReproducesCubicsAndIsC2) {
  std::mt19937 rng(5);
  const Polynomial p({0.5, -1.0, 2.0, 0.7});
  for (std::size_t segments : {1u, 2u, 25u}) {
    const auto t = randomKnots(rng, segments);
    std::vector<double> y;
    for (double ti : t) y.push_back(p.evaluate(ti));
    const auto s = interpolateCubic(t, y, tripleOf(p, t.front()), tripleOf(p, t.back()));
    for (double x : grid(t.front(), t.back(), 300)) ASSERT_NEAR(s.evaluate(x), p.evaluate(x), 1e-11);
  }
  const auto t = randomKnots(rng, 25);
  std::vector<double> y;
  for (double ti : t) y.push_back(std::cos(2.0 * ti));
  const auto s = interpolateCubic(t, y, {0.0, 0.3, 0.0}, {0.0, -1.0, 0.0});
  EXPECT_NEAR(s.evaluate(t.front(), 1), 0.3, 1e-11);
  EXPECT_NEAR(s.evaluate(t.back(), 1), -1.0, 1e-11);
  for (int d = 0; d <= 2; ++d) EXPECT_LT(maxJump(s, d), 1e-10 * (1.0 + maxAtBreakpoints(s, d)));
  EXPECT_GT(maxJump(s, 3), 1e-3 * maxAtBreakpoints(s, 3));
}

// Interpolation error of a smooth function: O(h^6) quintic, O(h^4) cubic, measured.
TEST(Interpolation, ConvergesAtTheExpectedOrder) {
  auto f = [](double t) { return std::sin(2.0 * t) + 0.3 * std::cos(5.0 * t); };
  auto df = [](double t) { return 2.0 * std::cos(2.0 * t) - 1.5 * std::sin(5.0 * t); };
  auto ddf = [](double t) { return -4.0 * std::sin(2.0 * t) - 7.5 * std::cos(5.0 * t); };
  auto error = [&](std::size_t n, bool quintic) {
    const auto t = testing::knots(0.0, 2.0, n, false);
    std::vector<double> y;
    for (double ti : t) y.push_back(f(ti));
    const BoundaryTriple a{f(0.0), df(0.0), ddf(0.0)}, b{f(2.0), df(2.0), ddf(2.0)};
    const auto s = quintic ? interpolateQuintic(t, y, a, b) : interpolateCubic(t, y, a, b);
    double e = 0.0;
    for (double x : grid(0.0, 2.0, 2001)) e = std::max(e, std::abs(s.evaluate(x) - f(x)));
    return e;
  };
  const double quinticOrder = std::log2(error(16, true) / error(32, true));
  const double cubicOrder = std::log2(error(32, false) / error(64, false));
  EXPECT_GT(quinticOrder, 5.5);
  EXPECT_GT(cubicOrder, 3.7);
}

TEST(Interpolation, RejectsBadInput) {
  const BoundaryTriple z{};
  EXPECT_THROW(interpolateQuintic({0.0}, {1.0}, z, z), InvalidArgumentError);
  EXPECT_THROW(interpolateQuintic({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}, z, z), InvalidArgumentError);
  EXPECT_THROW(interpolateQuintic({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}, z, z), InvalidArgumentError);
  EXPECT_THROW(interpolateQuintic({0.0, 1.0}, {1.0}, z, z), InvalidArgumentError);
  EXPECT_THROW(interpolateQuintic({0.0, 1.0}, {1.0, NAN}, z, z), InvalidArgumentError);
  EXPECT_THROW(interpolateQuintic({0.0, INFINITY}, {1.0, 2.0}, z, z), InvalidArgumentError);
  EXPECT_THROW(interpolateQuintic({0.0, 1.0}, {1.0, 2.0}, {0.0, NAN, 0.0}, z), InvalidArgumentError);
  EXPECT_THROW(interpolateCubic({0.0, 1.0}, {1.0, 2.0}, z, {0.0, INFINITY, 0.0}), InvalidArgumentError);
  EXPECT_THROW(interpolateCubic({1.0, 0.0}, {1.0, 2.0}, z, z), InvalidArgumentError);
  try {
    interpolateQuintic({0.0, 1.0, 0.5}, {1.0, 2.0, 3.0}, z, z);
    FAIL() << "no exception";
  } catch (const InvalidArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("increase strictly"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wpg::planner
