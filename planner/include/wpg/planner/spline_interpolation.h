#pragma once
// Spline interpolation through knot values with first and second derivatives given at the ends.

#include <vector>

#include "wpg/planner/piecewise_polynomial.h"

namespace wpg::planner {

/// Value, first and second time derivative of a function at one instant.
struct BoundaryTriple {
  double value = 0.0;       ///< F(t)
  double derivative = 0.0;  ///< F'(t)
  double second = 0.0;      ///< F''(t)
};

/// C4 quintic spline s with s(t_i) = y_i for i = 0..n, (s', s'')(t_0) = (start.derivative,
/// start.second) and (s', s'')(t_n) = (end.derivative, end.second); `start.value` and
/// `end.value` are ignored (the knot values y_0 and y_n are used).
///
/// Each segment is the quintic Hermite polynomial of its end triples (s, s', s''), so C2 holds
/// by construction; the unknown s'_i, s''_i at the interior knots follow from C3 and C4
/// continuity, a banded system (kl = ku = 3) solved in O(n) (Seiwald & Rixen, cf. paper [5];
/// Mund, Hallet & Hennart, paper [33]). Requires >= 2 finite, strictly increasing knots
/// (n >= 1 segments; one segment is a single Hermite quintic) and finite values.
PiecewisePolynomial interpolateQuintic(const std::vector<double>& knots, const std::vector<double>& values,
                                       const BoundaryTriple& start, const BoundaryTriple& end);

/// C2 cubic spline s with s(t_i) = y_i and clamped ends s'(t_0) = start.derivative,
/// s'(t_n) = end.derivative (the `value` and `second` fields are ignored). Unknowns are the
/// moments s''(t_i), i = 0..n, from the tridiagonal C1 conditions, O(n).
PiecewisePolynomial interpolateCubic(const std::vector<double>& knots, const std::vector<double>& values,
                                     const BoundaryTriple& start, const BoundaryTriple& end);

}  // namespace wpg::planner
