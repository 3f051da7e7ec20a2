#include "wpg/sim/statistics.h"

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

double tQuantile975(int dof) {
  static constexpr double kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                        2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                        2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) throw InvalidArgumentError("tQuantile975: " + std::to_string(dof) + " degrees of freedom, need >= 1");
  if (dof <= 30) return kTable[dof - 1];
  const double z = 1.959963985, v = dof;  // the normal's 0.975 quantile
  const double z2 = z * z;
  return z + z * (z2 + 1.0) / (4.0 * v) + z * (5.0 * z2 * z2 + 16.0 * z2 + 3.0) / (96.0 * v * v) +
         z * (3.0 * z2 * z2 * z2 + 19.0 * z2 * z2 + 17.0 * z2 - 15.0) / (384.0 * v * v * v);
}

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

}  // namespace wpg::sim
