#pragma once
// Equations shared by interpolation and collocation (internal to wpg::planner).

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "wpg/error.h"

namespace wpg::planner::detail {

/// Jumps of F''' and F'''' at an interior knot t_i, (left limit) - (right limit), as linear
/// functions of the knot triples (F, F', F'') at t_{i-1}, t_i, t_{i+1} of two quintic Hermite
/// segments of lengths 1 / inverseLeft and 1 / inverseRight:
///   jump[r] = sum_{k=0..2} sum_{d=0..2} coefficient[r][3 k + d] * F^(d)(t_{i-1+k}),
/// r = 0 for F''' and r = 1 for F''''.
struct QuinticKnotJumps {
  std::array<std::array<double, 9>, 2> coefficient;
};

inline QuinticKnotJumps quinticKnotJumps(double inverseLeft, double inverseRight) {
  // One Hermite segment of length h with data (y0, d0, a0, y1, d1, a1):
  //   F'''(0+)  = (-60 y0 + 60 y1 - 36 h d0 - 24 h d1 -  9 h^2 a0 +  3 h^2 a1) / h^3
  //   F'''(h-)  = (-60 y0 + 60 y1 - 24 h d0 - 36 h d1 -  3 h^2 a0 +  9 h^2 a1) / h^3
  //   F''''(0+) = (360 y0 - 360 y1 + 192 h d0 + 168 h d1 + 36 h^2 a0 - 24 h^2 a1) / h^4
  //   F''''(h-) = (-360 y0 + 360 y1 - 168 h d0 - 192 h d1 - 24 h^2 a0 + 36 h^2 a1) / h^4
  const double l1 = inverseLeft, l2 = l1 * l1, l3 = l2 * l1, l4 = l3 * l1;
  const double r1 = inverseRight, r2 = r1 * r1, r3 = r2 * r1, r4 = r3 * r1;
  QuinticKnotJumps j{};
  // Third derivative: right end of the left segment minus left end of the right segment.
  j.coefficient[0] = {-60.0 * l3,       -24.0 * l2,       -3.0 * l1,        // knot i-1
                      60.0 * (l3 + r3), 36.0 * (r2 - l2), 9.0 * (l1 + r1),  // knot i
                      -60.0 * r3,       24.0 * r2,        -3.0 * r1};       // knot i+1
  // Fourth derivative: same.
  j.coefficient[1] = {-360.0 * l4,       -168.0 * l3,        -24.0 * l2,        // knot i-1
                      360.0 * (l4 - r4), -192.0 * (l3 + r3), 36.0 * (l2 - r2),  // knot i
                      360.0 * r4,        -168.0 * r3,        24.0 * r2};        // knot i+1
  return j;
}

/// 1 / (t_{i+1} - t_i) for every segment, and the reference length s_i of every knot with its
/// inverse: the scales that make the blocks of the spline systems of similar magnitude. s_i is the
/// length of the segment left of knot i (s_0 = h_0), so that its inverse costs no division.
struct KnotScales {
  std::vector<double> inverseLength, scale, inverseScale;
};

inline KnotScales knotScales(const std::vector<double>& t) {
  const std::size_t n = t.size() - 1;
  KnotScales k{std::vector<double>(n), std::vector<double>(n + 1), std::vector<double>(n + 1)};
  for (std::size_t i = 0; i < n; ++i) {
    const double h = t[i + 1] - t[i];
    k.inverseLength[i] = 1.0 / h;
    k.scale[i + 1] = h;
    k.inverseScale[i + 1] = k.inverseLength[i];
  }
  k.scale[0] = k.scale[1];
  k.inverseScale[0] = k.inverseScale[1];
  return k;
}

/// The jumps of F''' and F'''' at interior knot i (see quinticKnotJumps) with the rows scaled by
/// s_i^3 and s_i^4, the scaling every quintic spline system of the planner uses.
inline QuinticKnotJumps scaledQuinticKnotJumps(const KnotScales& k, std::size_t i) {
  QuinticKnotJumps j = quinticKnotJumps(k.inverseLength[i - 1], k.inverseLength[i]);
  const double s = k.scale[i], s3 = s * s * s;
  const double rowScale[2] = {s3, s3 * s};
  for (int r = 0; r < 2; ++r) {
    for (double& c : j.coefficient[r]) c *= rowScale[r];
  }
  return j;
}

/// True if t_0 < t_1 < ... < t_{n-1} and all are finite. One branch-free pass: a NaN fails its
/// comparison, and an infinite value inside a strictly increasing sequence must be an end.
inline bool finiteAndStrictlyIncreasing(const std::vector<double>& t) {
  if (t.empty()) return true;
  bool ok = std::isfinite(t.front()) & std::isfinite(t.back());
  for (std::size_t i = 1; i < t.size(); ++i) ok &= t[i] > t[i - 1];
  return ok;
}

/// True if every value is finite, in one branch-free pass of independent comparisons (x - x is
/// NaN exactly for NaN and inf, and NaN == 0 is false).
inline bool allFinite(const std::vector<double>& v) {
  bool finite = true;
  for (double x : v) finite &= x - x == 0.0;
  return finite;
}

/// Throws InvalidArgumentError unless there are >= minKnots finite, strictly increasing knots.
inline void checkKnots(const char* where, const std::vector<double>& knots, std::size_t minKnots) {
  if (knots.size() >= minKnots && finiteAndStrictlyIncreasing(knots)) return;
  if (knots.size() < minKnots) {
    throw InvalidArgumentError(std::string(where) + ": need at least " + std::to_string(minKnots) + " knots (" +
                               std::to_string(minKnots - 1) + " segments), got " + std::to_string(knots.size()));
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) {
      throw InvalidArgumentError(std::string(where) + ": knot " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(knots[i] > knots[i - 1])) {
      throw InvalidArgumentError(std::string(where) + ": knots must increase strictly, but t_" + std::to_string(i) +
                                 " <= t_" + std::to_string(i - 1));
    }
  }
}

/// Throws InvalidArgumentError if `value` is NaN or infinite. The message is built only then,
/// so the check costs nothing in the loops that call it.
template <class Describe>
inline void checkFinite(const char* where, double value, Describe describe) {
  if (!std::isfinite(value)) throw InvalidArgumentError(std::string(where) + ": " + describe() + " is not finite");
}
inline void checkFinite(const char* where, double value, const char* what) {
  checkFinite(where, value, [what] { return std::string(what); });
}

}  // namespace wpg::planner::detail
