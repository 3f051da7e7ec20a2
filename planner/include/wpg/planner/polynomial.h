#pragma once
// One polynomial segment of degree <= 5 in local time tau = t - t_start.

#include <array>

namespace wpg::planner {

/// p(tau) = sum_{k=0..5} c_k tau^k, the building block of every spline in the planner.
class Polynomial {
 public:
  static constexpr int kMaxDegree = 5;
  using Coefficients = std::array<double, kMaxDegree + 1>;

  Polynomial() : c_{} {}
  explicit Polynomial(const Coefficients& coefficients) : c_(coefficients) {}

  /// d^derivative p / d tau^derivative at tau; derivative in 0..5 (higher ones are 0).
  /// Throws InvalidArgumentError for a negative derivative order.
  double evaluate(double tau, int derivative = 0) const;

  /// p, p', p'' at tau in one Horner pass.
  std::array<double, 3> evaluateUpToSecond(double tau) const;

  const Coefficients& coefficients() const { return c_; }

  /// Quintic Hermite segment on [0, h] with p(0) = y0, p'(0) = d0, p''(0) = a0 and
  /// p(h) = y1, p'(h) = d1, p''(h) = a1. Requires h > 0.
  static Polynomial quinticHermite(double h, double y0, double d0, double a0, double y1, double d1, double a1);

  /// Cubic segment on [0, h] with values y0, y1 and second derivatives (moments) m0, m1.
  static Polynomial cubicFromMoments(double h, double y0, double y1, double m0, double m1);

 private:
  Coefficients c_;
};

}  // namespace wpg::planner
