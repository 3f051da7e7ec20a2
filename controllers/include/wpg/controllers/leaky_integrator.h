#pragma once
// A leaky integrator with a bound: x' = u - x / T, |x| <= limit (the norm, for vectors), and the
// gain of a first-order filter.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace wpg::controllers {

/// The gain a of one explicit step dt [s] of the first-order filter x' = (u - x) / T, x += a (u - x):
/// a = min(1, dt / T); T = 0 [s] is no filter (a = 1, x takes u).
inline double filterGain(double dt, double T) { return T > 0.0 ? std::min(1.0, dt / T) : 1.0; }

/// x' = u - x / T integrated with explicit Euler, then clamped to |x| <= limit. T > 0 [s]; the
/// unit of x is that of u times s.
template <class Value>
class LeakyIntegrator {
 public:
  LeakyIntegrator(double leakTime, double limit, Value zero) : leakTime_(leakTime), limit_(limit), x_(zero) {}

  /// Adds dt (u - x / T) and returns the clamped state.
  const Value& add(const Value& u, double dt) {
    x_ = clamp(x_ + dt * (u - x_ / leakTime_));
    return x_;
  }
  /// Sets the state (clamped), e.g. to hold it against a one-sided bound.
  void set(const Value& x) { x_ = clamp(x); }
  const Value& value() const { return x_; }
  double limit() const { return limit_; }

 private:
  Value clamp(const Value& x) const {
    if constexpr (std::is_arithmetic_v<Value>) {
      return std::clamp(x, -limit_, limit_);
    } else {
      const double n = x.norm();
      return n > limit_ ? Value(x * (limit_ / n)) : x;
    }
  }
  double leakTime_, limit_;
  Value x_;
};

}  // namespace wpg::controllers
