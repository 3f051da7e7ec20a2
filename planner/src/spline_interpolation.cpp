#include "wpg/planner/spline_interpolation.h"

#include <string>

#include "spline_equations.h"
#include "wpg/planner/banded_lu.h"
#include "wpg/planner/block_tridiagonal.h"
#include "wpg/planner/error.h"

namespace wpg::planner {
namespace {

void checkValues(const char* where, const std::vector<double>& knots, const std::vector<double>& values) {
  if (values.size() != knots.size()) {
    throw InvalidArgumentError(std::string(where) + ": " + std::to_string(knots.size()) + " knots but " +
                               std::to_string(values.size()) + " values");
  }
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
  std::vector<double> d(n + 1), a(n + 1);
  d[0] = start.derivative;
  a[0] = start.second;
  d[n] = end.derivative;
  a[n] = end.second;

  if (n >= 2) {
    // Unknowns per interior knot i: (D_i, A_i) = (s_i F'_i, s_i^2 F''_i) with the reference length
    // s_i = h_{i-1}; rows: C3 and C4 continuity scaled by s_i^3 and s_i^4, so every block has
    // entries of similar magnitude.
    const detail::KnotScales scales = detail::knotScales(knots);
    const std::vector<double>& inverseScale = scales.inverseScale;

    // Block row i - 1 holds the C3 and C4 rows of interior knot i.
    auto assembleKnot = [&](std::size_t row, BlockRow& equations) {
      const std::size_t i = row + 1;
      const auto jumps = detail::scaledQuinticKnotJumps(scales, i);
      Eigen::Vector2d& rhs = equations.b;
      for (int offset = -1; offset <= 1; ++offset) {
        const std::size_t k = i + offset;
        const bool known = k == 0 || k == n;
        const double inv = inverseScale[k];
        for (int r = 0; r < 2; ++r) {
          const double* c = &jumps.coefficient[r][3 * (offset + 1)];
          rhs(r) -= c[0] * values[k];
          if (known) {
            rhs(r) -= c[1] * d[k] + c[2] * a[k];
          } else {
            Eigen::Matrix2d& block = equations.block(offset);
            block(r, 0) += c[1] * inv;
            block(r, 1) += c[2] * inv * inv;
          }
        }
      }
    };
    const std::vector<double> x = solveBlockTridiagonal(n - 1, assembleKnot).x;
    for (std::size_t i = 1; i < n; ++i) {
      d[i] = x[2 * (i - 1)] * inverseScale[i];
      a[i] = x[2 * (i - 1) + 1] * inverseScale[i] * inverseScale[i];
    }
  }

  std::vector<Polynomial> segments;
  segments.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    segments.push_back(
        Polynomial::quinticHermite(knots[i + 1] - knots[i], values[i], d[i], a[i], values[i + 1], d[i + 1], a[i + 1]));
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
