#include "wpg/planner/polynomial.h"

#include <string>

#include "wpg/planner/error.h"

namespace wpg::planner {

double Polynomial::evaluate(double tau, int derivative) const {
  if (derivative < 0) {
    throw InvalidArgumentError("Polynomial::evaluate: derivative order " + std::to_string(derivative) + " is negative");
  }
  if (derivative > kMaxDegree) return 0.0;
  // Horner on the coefficients of the derivative: c_k k!/(k-d)! tau^(k-d).
  double result = 0.0;
  for (int k = kMaxDegree; k >= derivative; --k) {
    double factor = 1.0;
    for (int j = k - derivative + 1; j <= k; ++j) factor *= j;
    result = result * tau + factor * c_[k];
  }
  return result;
}

std::array<double, 3> Polynomial::evaluateUpToSecond(double tau) const {
  double p = c_[5], dp = 0.0, ddp = 0.0;
  for (int k = 4; k >= 0; --k) {
    ddp = ddp * tau + 2.0 * dp;
    dp = dp * tau + p;
    p = p * tau + c_[k];
  }
  return {p, dp, ddp};
}

Polynomial Polynomial::quinticHermite(double h, double y0, double d0, double a0, double y1, double d1, double a1) {
  if (!(h > 0.0)) throw InvalidArgumentError("Polynomial::quinticHermite: segment length h must be > 0");
  // Coefficients of s = tau/h with D = h d and A = h^2 a, then rescaled to tau.
  const double D0 = h * d0, D1 = h * d1, A0 = h * h * a0, A1 = h * h * a1;
  const double dy = y1 - y0;
  const double s3 = 10.0 * dy - 6.0 * D0 - 4.0 * D1 - 1.5 * A0 + 0.5 * A1;
  const double s4 = -15.0 * dy + 8.0 * D0 + 7.0 * D1 + 1.5 * A0 - A1;
  const double s5 = 6.0 * dy - 3.0 * D0 - 3.0 * D1 - 0.5 * A0 + 0.5 * A1;
  const double g = 1.0 / h, g3 = g * g * g;
  return Polynomial({y0, d0, 0.5 * a0, s3 * g3, s4 * g3 * g, s5 * g3 * g * g});
}

Polynomial Polynomial::cubicFromMoments(double h, double y0, double y1, double m0, double m1) {
  if (!(h > 0.0)) throw InvalidArgumentError("Polynomial::cubicFromMoments: segment length h must be > 0");
  const double slope0 = (y1 - y0) / h - h * (2.0 * m0 + m1) / 6.0;
  return Polynomial({y0, slope0, 0.5 * m0, (m1 - m0) / (6.0 * h), 0.0, 0.0});
}

}  // namespace wpg::planner
