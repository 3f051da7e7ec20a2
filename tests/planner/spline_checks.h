#pragma once
// Numerical checks on splines shared by the planner tests.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "wpg/planner/piecewise_polynomial.h"

namespace wpg::planner::testing {

/// max over interior breakpoints of |p_{i-1}^{(d)}(h_{i-1}) - p_i^{(d)}(0)|: the jump of the
/// d-th derivative, from the two adjacent segments.
inline double maxJump(const PiecewisePolynomial& f, int derivative) {
  double jump = 0.0;
  for (std::size_t i = 1; i < f.segmentCount(); ++i) {
    const double h = f.breakpoints()[i] - f.breakpoints()[i - 1];
    const double left = f.segment(i - 1).evaluate(h, derivative);
    const double right = f.segment(i).evaluate(0.0, derivative);
    jump = std::max(jump, std::abs(left - right));
  }
  return jump;
}

/// max |f^{(d)}| over the breakpoints (both one-sided values): a scale for jump tolerances.
inline double maxAtBreakpoints(const PiecewisePolynomial& f, int derivative) {
  double scale = 0.0;
  for (std::size_t i = 0; i < f.segmentCount(); ++i) {
    const double h = f.breakpoints()[i + 1] - f.breakpoints()[i];
    scale = std::max(
        {scale, std::abs(f.segment(i).evaluate(0.0, derivative)), std::abs(f.segment(i).evaluate(h, derivative))});
  }
  return scale;
}

/// `count` equally spaced times covering [t0, tn] including both ends.
inline std::vector<double> grid(double t0, double tn, std::size_t count) {
  std::vector<double> t(count);
  for (std::size_t i = 0; i < count; ++i) t[i] = t0 + (tn - t0) * static_cast<double>(i) / (count - 1);
  t.back() = tn;
  return t;
}

/// Uniform knots on [t0, tn] (n segments), or graded by x -> x + 0.15 sin(2 pi x) / (2 pi), which
/// keeps the ratio of neighbouring segment lengths near 1 but varies h by a factor 1.35.
inline std::vector<double> knots(double t0, double tn, std::size_t n, bool uniform) {
  std::vector<double> t(n + 1);
  const double pi = 3.14159265358979323846;
  for (std::size_t i = 0; i <= n; ++i) {
    const double x = static_cast<double>(i) / n;
    const double y = uniform ? x : x + 0.15 * std::sin(2.0 * pi * x) / (2.0 * pi);
    t[i] = t0 + (tn - t0) * y;
  }
  t.front() = t0;
  t.back() = tn;
  return t;
}

}  // namespace wpg::planner::testing
