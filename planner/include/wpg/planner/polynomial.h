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

  /// q(tau) = p(tau + delta) (Taylor shift): the same polynomial in a local time starting delta later.
  Polynomial shifted(double delta) const;

  /// a p + b q.
  static Polynomial combination(double a, const Polynomial& p, double b, const Polynomial& q);

  /// p, p', p'' at tau in one Horner pass. (Inline: the planner's inner loops call it.)
  std::array<double, 3> evaluateUpToSecond(double tau) const {
    double p = c_[5], dp = 0.0, ddp = 0.0;
    for (int k = 4; k >= 0; --k) {
      ddp = ddp * tau + 2.0 * dp;
      dp = dp * tau + p;
      p = p * tau + c_[k];
    }
    return {p, dp, ddp};
  }

  /// p(tau) by Horner's scheme.
  double value(double tau) const {
    return c_[0] + tau * (c_[1] + tau * (c_[2] + tau * (c_[3] + tau * (c_[4] + tau * c_[5]))));
  }

  const Coefficients& coefficients() const { return c_; }

  /// Whether p is a constant (c_1 .. c_5 zero): a standing foot, a flat ZMP height.
  bool isConstant() const { return c_[1] == 0.0 && c_[2] == 0.0 && c_[3] == 0.0 && c_[4] == 0.0 && c_[5] == 0.0; }

  /// Quintic Hermite segment on [0, h] with p(0) = y0, p'(0) = d0, p''(0) = a0 and
  /// p(h) = y1, p'(h) = d1, p''(h) = a1. Requires h > 0.
  /// Inline: spline builders call it once per segment, and a result that stays in registers
  /// avoids a store-forwarding stall per segment.
  static Polynomial quinticHermite(double h, double y0, double d0, double a0, double y1, double d1, double a1) {
    if (!(h > 0.0)) throwNonPositiveLength("quinticHermite");
    return quinticHermite(h, 1.0 / h, y0, d0, a0, y1, d1, a1);
  }

  /// The same with 1 / h given (spline builders that already have it skip a division).
  static Polynomial quinticHermite(double h, double inverseH, double y0, double d0, double a0, double y1, double d1,
                                   double a1) {
    // Coefficients of s = tau/h with D = h d and A = h^2 a, then rescaled to tau.
    const double D0 = h * d0, D1 = h * d1, A0 = h * h * a0, A1 = h * h * a1;
    const double dy = y1 - y0;
    const double s3 = 10.0 * dy - 6.0 * D0 - 4.0 * D1 - 1.5 * A0 + 0.5 * A1;
    const double s4 = -15.0 * dy + 8.0 * D0 + 7.0 * D1 + 1.5 * A0 - A1;
    const double s5 = 6.0 * dy - 3.0 * D0 - 3.0 * D1 - 0.5 * A0 + 0.5 * A1;
    const double g = inverseH, g3 = g * g * g;
    return Polynomial(FromScalars{}, y0, d0, 0.5 * a0, s3 * g3, s4 * g3 * g, s5 * g3 * g * g);
  }

  /// Cubic segment on [0, h] with values y0, y1 and second derivatives (moments) m0, m1.
  static Polynomial cubicFromMoments(double h, double y0, double y1, double m0, double m1) {
    if (!(h > 0.0)) throwNonPositiveLength("cubicFromMoments");
    const double slope0 = (y1 - y0) / h - h * (2.0 * m0 + m1) / 6.0;
    return Polynomial(FromScalars{}, y0, slope0, 0.5 * m0, (m1 - m0) / (6.0 * h), 0.0, 0.0);
  }

 private:
  // Six scalars instead of an array: the segment builders' results then stay in registers. The tag
  // keeps a braced list of six numbers meaning Coefficients.
  struct FromScalars {};
  Polynomial(FromScalars, double c0, double c1, double c2, double c3, double c4, double c5)
      : c_{c0, c1, c2, c3, c4, c5} {}
  [[noreturn]] static void throwNonPositiveLength(const char* where);

  Coefficients c_;
};

}  // namespace wpg::planner
