#include "wpg/sim/statistics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wpg/error.h"

namespace wpg::sim {

Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) {
    s.mean = NAN;
    return s;
  }
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  if (s.n < 2) return s;
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / (s.n - 1));
  return s;
}

double tQuantile975(int dof) { return tQuantileTwoSided(0.05, dof); }

PairedDifference pairedDifference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw InvalidArgumentError("pairedDifference: " + std::to_string(a.size()) + " against " +
                               std::to_string(b.size()) + " values");
  }
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = b[i] - a[i];
  const Spread s = spreadOf(d);
  PairedDifference p{s.mean, s.sd, s.mean, s.mean, s.n};
  if (s.n >= 2) {
    const double half = tQuantile975(s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
    p.low = s.mean - half, p.high = s.mean + half;
  }
  return p;
}

namespace {

// The continued fraction of the incomplete beta function (modified Lentz).
double betaFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    for (int even = 0; even < 2; ++even) {
      const double num = even == 0 ? m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m))
                                   : -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
      d = 1.0 + num * d;
      d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
      c = 1.0 + num / c;
      if (std::abs(c) < kTiny) c = kTiny;
      h *= d * c;
      if (even == 1 && std::abs(d * c - 1.0) < kEps) return h;
    }
  }
  return h;
}

// I_x(a, b), the regularized incomplete beta function.
double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(1.0 - x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaFraction(a, b, x) / a;
  return 1.0 - front * betaFraction(b, a, 1.0 - x) / b;
}

}  // namespace

double tTwoSidedP(double t, int dof) {
  if (dof < 1) throw InvalidArgumentError("tTwoSidedP: " + std::to_string(dof) + " degrees of freedom, need >= 1");
  const double v = dof;
  return incompleteBeta(0.5 * v, 0.5, v / (v + t * t));
}

double pValue(const PairedDifference& d) {
  if (d.n < 2) return 1.0;
  if (d.sd == 0.0) return d.mean == 0.0 ? 1.0 : 0.0;
  return tTwoSidedP(d.mean / (d.sd / std::sqrt(static_cast<double>(d.n))), d.n - 1);
}

double tQuantileTwoSided(double alpha, int dof) {
  if (!(alpha > 0.0 && alpha < 1.0) || dof < 1) {
    throw InvalidArgumentError("tQuantileTwoSided: level " + std::to_string(alpha) + " and " + std::to_string(dof) +
                               " degrees of freedom, need 0 < level < 1 and >= 1");
  }
  double low = 0.0, high = 1.0;
  while (tTwoSidedP(high, dof) > alpha) high *= 2.0;
  while (high - low > 1e-10 * std::max(1.0, high)) {
    const double mid = 0.5 * (low + high);
    (tTwoSidedP(mid, dof) > alpha ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

PairedDifference withLevel(const PairedDifference& d, double alpha) {
  if (d.n < 2) return d;
  PairedDifference out = d;
  const double half = tQuantileTwoSided(alpha, d.n - 1) * d.sd / std::sqrt(static_cast<double>(d.n));
  out.low = d.mean - half, out.high = d.mean + half;
  return out;
}

std::vector<double> holmLevels(const std::vector<double>& p, double alpha) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  const std::size_t m = p.size();
  std::size_t r = 0;  // rejected, in the step-down
  while (r < m && p[order[r]] < alpha / static_cast<double>(m - r)) ++r;
  std::vector<double> level(m);
  for (std::size_t j = 0; j < m; ++j) level[order[j]] = alpha / static_cast<double>(m - std::min(j, r));
  return level;
}

std::vector<double> holmAdjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size());
  double running = 0.0;
  const double m = static_cast<double>(p.size());
  for (std::size_t j = 0; j < order.size(); ++j) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(j)) * p[order[j]]));
    adjusted[order[j]] = running;
  }
  return adjusted;
}

}  // namespace wpg::sim
