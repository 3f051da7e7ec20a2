#include "wpg/planner/spline_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/spline_checks.h"
#include "wpg/error.h"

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

/// The integral of F'''(t)^2 over the spline, exact: on each segment F''' is quadratic, so its
/// square is quartic and 3-point Gauss-Legendre quadrature integrates it exactly.
double thirdDerivativeEnergy(const PiecewisePolynomial& s) {
  const double node = std::sqrt(0.6), weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0}, nodes[3] = {-node, 0.0, node};
  double energy = 0.0;
  for (std::size_t i = 0; i < s.segmentCount(); ++i) {
    const double h = s.breakpoints()[i + 1] - s.breakpoints()[i];
    for (int k = 0; k < 3; ++k) {
      const double f3 = s.segment(i).evaluate(0.5 * h * (1.0 + nodes[k]), 3);
      energy += 0.5 * h * weights[k] * f3 * f3;
    }
  }
  return energy;
}

/// The spline rebuilt from its knot triples with (F'_i, F''_i) of the interior knots moved by
/// (delta[2 i - 2], delta[2 i - 1]): still C2 and through the same data, no longer C4.
PiecewisePolynomial withMovedDerivatives(const PiecewisePolynomial& s, const std::vector<double>& delta) {
  const auto& t = s.breakpoints();
  const std::size_t n = s.segmentCount();
  std::vector<double> y(n + 1), d(n + 1), a(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    const std::size_t seg = i < n ? i : n - 1;
    const double tau = t[i] - t[seg];
    y[i] = s.segment(seg).evaluate(tau);
    d[i] = s.segment(seg).evaluate(tau, 1) + (i > 0 && i < n ? delta[2 * i - 2] : 0.0);
    a[i] = s.segment(seg).evaluate(tau, 2) + (i > 0 && i < n ? delta[2 * i - 1] : 0.0);
  }
  std::vector<Polynomial> segments;
  for (std::size_t i = 0; i < n; ++i) {
    segments.push_back(Polynomial::quinticHermite(t[i + 1] - t[i], y[i], d[i], a[i], y[i + 1], d[i + 1], a[i + 1]));
  }
  return PiecewisePolynomial(t, segments);
}

// The C4 quintic spline is the minimiser of the integral of F'''^2 over all C2 piecewise quintics
// with the same data (interpolateQuintic relies on this: its equations are the gradient of that
// quadratic energy, hence SPD up to scaling, and need no pivoting). Seeded random check: moving
// any interior derivative raises the energy, by a second-order amount (the gradient vanishes).
TEST(InterpolateQuintic, MinimisesTheThirdDerivativeEnergy) {
  std::mt19937 rng(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int draw = 0; draw < 20; ++draw) {
    const auto t = randomKnots(rng, 12);
    std::vector<double> y;
    for (std::size_t i = 0; i < t.size(); ++i) y.push_back(normal(rng));
    const auto s = interpolateQuintic(t, y, {0.0, normal(rng), normal(rng)}, {0.0, normal(rng), normal(rng)});
    const double energy = thirdDerivativeEnergy(s);
    std::vector<double> direction(2 * (t.size() - 2));
    for (double& v : direction) v = normal(rng);
    for (double step : {1e-2, 1e-3}) {
      std::vector<double> plus = direction, minus = direction;
      for (std::size_t k = 0; k < direction.size(); ++k) {
        plus[k] *= step;
        minus[k] *= -step;
      }
      const double up = thirdDerivativeEnergy(withMovedDerivatives(s, plus)) - energy;
      const double down = thirdDerivativeEnergy(withMovedDerivatives(s, minus)) - energy;
      EXPECT_GT(up, 0.0) << "draw " << draw << ", step " << step;
      EXPECT_GT(down, 0.0) << "draw " << draw << ", step " << step;
      // Zero gradient: the first-order part (up - down) / 2 is small next to the second-order part.
      EXPECT_LT(std::abs(up - down), 1e-6 * (up + down)) << "draw " << draw << ", step " << step;
    }
  }
}

/// max over interior knots of |jump of F^(d)| / (the rounding scale of F^(d) there), the rounding
/// scale being sum over both adjacent segments of |y| / h^d + |F'| / h^(d-1) + |F''| / h^(d-2) at
/// their ends: the size of the terms that cancel when F^(d) is formed from the knot triples.
double maxRelativeJump(const PiecewisePolynomial& s, int d) {
  double worst = 0.0;
  auto scaleOf = [&](std::size_t seg) {
    const double h = s.breakpoints()[seg + 1] - s.breakpoints()[seg];
    double scale = 0.0;
    for (double tau : {0.0, h}) {
      scale += std::abs(s.segment(seg).evaluate(tau)) / std::pow(h, d) +
               std::abs(s.segment(seg).evaluate(tau, 1)) / std::pow(h, d - 1) +
               std::abs(s.segment(seg).evaluate(tau, 2)) / std::pow(h, d - 2);
    }
    return scale;
  };
  for (std::size_t i = 1; i < s.segmentCount(); ++i) {
    const double h = s.breakpoints()[i] - s.breakpoints()[i - 1];
    const double jump = std::abs(s.segment(i - 1).evaluate(h, d) - s.segment(i).evaluate(0.0, d));
    worst = std::max(worst, jump / (scaleOf(i - 1) + scaleOf(i)));
  }
  return worst;
}

// Neighbouring segments differing in length by up to a factor of 1000: the spline still meets its
// defining equations (data and C3, C4 continuity) to rounding, measured against the size of the
// terms that cancel in them (a plain relative jump would be dominated by that cancellation).
TEST(InterpolateQuintic, IsC4OnStronglyGradedKnots) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> logLength(std::log(1e-3), 0.0);
  double worst = 0.0;
  for (int draw = 0; draw < 20; ++draw) {
    std::vector<double> t{0.0}, y{0.0};
    for (int i = 0; i < 40; ++i) {
      t.push_back(t.back() + std::exp(logLength(rng)));
      y.push_back(std::sin(t.back()));
    }
    const BoundaryTriple start{0.0, 1.0, 0.0}, end{0.0, std::cos(t.back()), -std::sin(t.back())};
    const auto s = interpolateQuintic(t, y, start, end);
    for (std::size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(s.evaluate(t[i]), y[i], 1e-12) << "draw " << draw;
    EXPECT_NEAR(s.evaluate(t.back(), 2), end.second, 1e-9 * (1.0 + maxAtBreakpoints(s, 2)));
    for (int d = 1; d <= 4; ++d) worst = std::max(worst, maxRelativeJump(s, d));
  }
  EXPECT_LT(worst, 5e-13);  // about 2000 unit roundoffs; measured 5.2e-14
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
