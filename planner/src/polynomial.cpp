#include "wpg/planner/polynomial.h"

#include <string>

#include "wpg/error.h"

namespace wpg::planner {

double Polynomial::evaluate(double tau, int derivative) const {
  if (derivative < 0) {
    throw InvalidArgumentError("Polynomial::evaluate: derivative order " + std::to_string(derivative) + " is negative");
  }
  if (derivative == 0) return value(tau);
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

Polynomial Polynomial::shifted(double delta) const {
  if (delta == 0.0 || isConstant()) return *this;
  // Repeated synthetic division by (tau - delta) (Horner's scheme for the Taylor shift).
  Coefficients c = c_;
  for (int k = 0; k < kMaxDegree; ++k) {
    for (int j = kMaxDegree - 1; j >= k; --j) c[j] += delta * c[j + 1];
  }
  return Polynomial(c);
}

Polynomial Polynomial::combination(double a, const Polynomial& p, double b, const Polynomial& q) {
  Coefficients c{};
  for (int k = 0; k <= kMaxDegree; ++k) c[k] = a * p.c_[k] + b * q.c_[k];
  return Polynomial(c);
}

void Polynomial::throwNonPositiveLength(const char* where) {
  throw InvalidArgumentError(std::string("Polynomial::") + where + ": segment length h must be > 0");
}

}  // namespace wpg::planner
