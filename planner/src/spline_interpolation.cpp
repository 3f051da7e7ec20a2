#include "wpg/planner/spline_interpolation.h"

#include <string>

#include "spline_equations.h"
#include "wpg/error.h"
#include "wpg/planner/banded_lu.h"
#include "wpg/planner/block_tridiagonal.h"

namespace wpg::planner {
namespace {

void checkValues(const char* where, const std::vector<double>& knots, const std::vector<double>& values) {
  if (values.size() != knots.size()) {
    throw InvalidArgumentError(std::string(where) + ": " + std::to_string(knots.size()) + " knots but " +
                               std::to_string(values.size()) + " values");
  }
  if (detail::allFinite(values)) return;
  for (std::size_t i = 0; i < values.size(); ++i) {
    detail::checkFinite(where, values[i], [i] { return "value " + std::to_string(i); });
  }
}

void checkEnds(const char* where, const BoundaryTriple& start, const BoundaryTriple& end, bool second) {
  detail::checkFinite(where, start.derivative, "start derivative");
  detail::checkFinite(where, end.derivative, "end derivative");
  if (second) {
    detail::checkFinite(where, start.second, "start second derivative");
    detail::checkFinite(where, end.second, "end second derivative");
  }
}

}  // namespace

PiecewisePolynomial interpolateQuintic(const std::vector<double>& knots, const std::vector<double>& values,
                                       const BoundaryTriple& start, const BoundaryTriple& end) {
  constexpr const char* kWhere = "interpolateQuintic";
  detail::checkKnots(kWhere, knots, 2);
  checkValues(kWhere, knots, values);
  checkEnds(kWhere, start, end, true);

  const std::size_t n = knots.size() - 1;  // segments
  std::vector<double> inverseLength(n);    // 1 / h_i
  for (std::size_t i = 0; i < n; ++i) inverseLength[i] = 1.0 / (knots[i + 1] - knots[i]);
  // Scaled first and second derivatives (D_i, A_i) of the interior knots, see below.
  std::vector<double> x;
  if (n >= 2) {
    // Unknowns per interior knot i: (D_i, A_i) = (h_{i-1} F'_i, h_{i-1}^2 F''_i); rows: the jumps
    // of F''' and F'''' at t_i (quinticKnotJumps in spline_equations.h) scaled by h_{i-1}^3 and
    // h_{i-1}^4. With the ratios rho = h_{i-1} / h_i and sigma = h_{i-1} / h_{i-2} the blocks are
    //   L = [-24 sigma, -3 sigma^2; -168 sigma, -24 sigma^2],
    //   D = [36 (rho^2 - 1), 9 (1 + rho); -192 (1 + rho^3), 36 (1 - rho^2)],
    //   U = [24 rho^3, -3 rho^3; -168 rho^4, 24 rho^4],
    //   b = [60 (y_{i-1} - (1 + rho^3) y_i + rho^3 y_{i+1}); 360 (y_{i-1} - (1 - rho^4) y_i - rho^4 y_{i+1})],
    // with the known end derivatives moved to b. These rows are, up to sign, order and scale, the
    // gradient of the energy integral of F''' in the unknowns (integrating by parts, the jumps of
    // F''' and F'''' are what the variation leaves at a knot), and the C4 spline is its minimiser:
    // the matrix is SPD up to row scaling and swaps, so kBlockLuSpd needs no pivoting and no check.
    const double hFirst = knots[1] - knots[0], hLast = knots[n] - knots[n - 1];

    auto assembleKnot = [&](std::size_t row, BlockRow& e) {
      const std::size_t i = row + 1;
      const double hLeft = knots[i] - knots[i - 1];
      const double rho = hLeft * inverseLength[i], rho2 = rho * rho, rho3 = rho2 * rho, rho4 = rho3 * rho;
      e.D(0, 0) = 36.0 * (rho2 - 1.0);
      e.D(0, 1) = 9.0 * (1.0 + rho);
      e.D(1, 0) = -192.0 * (1.0 + rho3);
      e.D(1, 1) = 36.0 * (1.0 - rho2);
      e.b(0) = 60.0 * (values[i - 1] - (1.0 + rho3) * values[i] + rho3 * values[i + 1]);
      e.b(1) = 360.0 * (values[i - 1] - (1.0 - rho4) * values[i] - rho4 * values[i + 1]);
      if (i == 1) {
        // Known F'_0, F''_0, scaled with h_0 like the unknowns of knot 1.
        const double D0 = hFirst * start.derivative, A0 = hFirst * hFirst * start.second;
        e.b(0) += 24.0 * D0 + 3.0 * A0;
        e.b(1) += 168.0 * D0 + 24.0 * A0;
      } else {
        const double sigma = hLeft * inverseLength[i - 2], sigma2 = sigma * sigma;
        e.L(0, 0) = -24.0 * sigma;
        e.L(0, 1) = -3.0 * sigma2;
        e.L(1, 0) = -168.0 * sigma;
        e.L(1, 1) = -24.0 * sigma2;
      }
      if (i == n - 1) {
        // Known F'_n, F''_n, scaled with h_{n-1} like the unknowns of knot n.
        const double Dn = hLast * end.derivative, An = hLast * hLast * end.second;
        e.b(0) -= rho3 * (24.0 * Dn - 3.0 * An);
        e.b(1) -= rho4 * (-168.0 * Dn + 24.0 * An);
      } else {
        e.U(0, 0) = 24.0 * rho3;
        e.U(0, 1) = -3.0 * rho3;
        e.U(1, 0) = -168.0 * rho4;
        e.U(1, 1) = 24.0 * rho4;
      }
    };
    x = solveBlockTridiagonal(n - 1, assembleKnot, BlockTridiagonalSolver::kBlockLuSpd).x;
  }

  // Segment i from the triples of knots i and i + 1 (F'_i = D_i / h_{i-1}, F''_i = A_i / h_{i-1}^2).
  std::vector<Polynomial> segments;
  segments.reserve(n);
  double d0 = start.derivative, a0 = start.second;
  for (std::size_t i = 0; i < n; ++i) {
    double d1 = end.derivative, a1 = end.second;
    if (i + 1 < n) {
      d1 = x[2 * i] * inverseLength[i];
      a1 = x[2 * i + 1] * inverseLength[i] * inverseLength[i];
    }
    segments.push_back(Polynomial::quinticHermite(knots[i + 1] - knots[i], inverseLength[i], values[i], d0, a0,
                                                  values[i + 1], d1, a1));
    d0 = d1;
    a0 = a1;
  }
  return PiecewisePolynomial(knots, std::move(segments));
}

PiecewisePolynomial interpolateCubic(const std::vector<double>& knots, const std::vector<double>& values,
                                     const BoundaryTriple& start, const BoundaryTriple& end) {
  constexpr const char* kWhere = "interpolateCubic";
  detail::checkKnots(kWhere, knots, 2);
  checkValues(kWhere, knots, values);
  checkEnds(kWhere, start, end, false);

  // Unknown moments M_i = s''(t_i), i = 0..n. Rows: clamped start, C1 at interior knots (scaled
  // by 6 / (h_{i-1} + h_i), diagonal 2), clamped end.
  const std::size_t n = knots.size() - 1;
  BandedSystem<1, 1> system(n + 1);
  const double h0 = knots[1] - knots[0];
  system.add(0, 0, -2.0);
  system.add(0, 1, -1.0);
  system.addRhs(0, 6.0 / h0 * (start.derivative - (values[1] - values[0]) / h0));
  for (std::size_t i = 1; i < n; ++i) {
    const double l = knots[i] - knots[i - 1], r = knots[i + 1] - knots[i];
    system.add(i, i - 1, l / (l + r));
    system.add(i, i, 2.0);
    system.add(i, i + 1, r / (l + r));
    system.addRhs(i, 6.0 / (l + r) * ((values[i + 1] - values[i]) / r - (values[i] - values[i - 1]) / l));
  }
  const double hn = knots[n] - knots[n - 1];
  system.add(n, n - 1, 1.0);
  system.add(n, n, 2.0);
  system.addRhs(n, 6.0 / hn * (end.derivative - (values[n] - values[n - 1]) / hn));
  const std::vector<double> moments = system.solve();

  std::vector<Polynomial> segments;
  segments.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    segments.push_back(
        Polynomial::cubicFromMoments(knots[i + 1] - knots[i], values[i], values[i + 1], moments[i], moments[i + 1]));
  }
  return PiecewisePolynomial(knots, std::move(segments));
}

}  // namespace wpg::planner
