#pragma once
// A spline: polynomial segments of degree <= 5 joined at increasing breakpoints.

#include <array>
#include <cstddef>
#include <vector>

#include "wpg/planner/polynomial.h"

namespace wpg::planner {

/// f(t) = p_i(t - t_i) for t in [t_i, t_{i+1}], i = 0..n-1, with breakpoints t_0 < ... < t_n.
/// At an interior breakpoint the right-hand segment is used (the last segment owns t_n).
class PiecewisePolynomial {
 public:
  PiecewisePolynomial() = default;

  /// Requires breakpoints.size() == segments.size() + 1 >= 2, all finite and strictly
  /// increasing; throws InvalidArgumentError otherwise.
  PiecewisePolynomial(std::vector<double> breakpoints, std::vector<Polynomial> segments);

  std::size_t segmentCount() const { return segments_.size(); }
  bool empty() const { return segments_.empty(); }
  double startTime() const { return breakpoints_.front(); }
  double endTime() const { return breakpoints_.back(); }
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  const Polynomial& segment(std::size_t i) const { return segments_[i]; }

  /// Index i of the segment with t_i <= t < t_{i+1} by binary search, O(log n).
  /// Requires t_0 <= t <= t_n (up to kDomainTolerance); throws InvalidArgumentError otherwise.
  std::size_t segmentIndex(double t) const;

  /// d^derivative f / dt^derivative at t (derivative 0..5), O(log n).
  double evaluate(double t, int derivative = 0) const;

  /// Values at the nondecreasing times `times`, amortised O(1) per sample.
  std::vector<double> sample(const std::vector<double>& times, int derivative = 0) const;

  /// Times slightly outside [t_0, t_n] that still count as inside (rounding of sample grids), s.
  static constexpr double kDomainTolerance = 1e-9;

 private:
  std::vector<double> breakpoints_;
  std::vector<Polynomial> segments_;
};

/// sum_j weights[j] f_j on the common domain of the f_j (all must have the same start and end),
/// exactly: piecewise on the union of their breakpoints.
PiecewisePolynomial linearCombination(const std::vector<double>& weights,
                                      const std::vector<const PiecewisePolynomial*>& functions);

/// f(t - dt): the same segments on the breakpoints moved by dt [s] (their local times are unchanged).
PiecewisePolynomial shiftedInTime(const PiecewisePolynomial& f, double dt);

/// f from t on: its segments from the one that holds t (t inside f's domain, InvalidArgumentError
/// otherwise), the same function there on a domain that starts at that segment's start.
PiecewisePolynomial trimmedBefore(const PiecewisePolynomial& f, double t);

/// `before` up to t and `after` from t on, where `after` starts (within kDomainTolerance) and t is
/// inside `before`'s domain: a replan's splice. Continuous where both agree at t. Throws
/// InvalidArgumentError otherwise.
PiecewisePolynomial spliced(const PiecewisePolynomial& before, const PiecewisePolynomial& after, double t);

/// Evaluates a PiecewisePolynomial along nondecreasing times in amortised O(1): it remembers
/// the last segment and walks forward (a time before the last one costs a binary search).
/// Holds a reference; the spline must outlive it.
class MonotoneEvaluator {
 public:
  explicit MonotoneEvaluator(const PiecewisePolynomial& spline);

  /// d^derivative f / dt^derivative at t; requires t within the spline's domain.
  double evaluate(double t, int derivative = 0) {
    const double tau = advanceTo(t);
    return derivative == 0 ? segment_->value(tau) : segment_->evaluate(tau, derivative);
  }

  /// f, f', f'' at t; same requirement as evaluate(). A constant segment (a standing foot) is
  /// answered without Horner's scheme.
  std::array<double, 3> evaluateUpToSecond(double t) {
    const double tau = advanceTo(t);
    if (constant_) return {segment_->coefficients()[0], 0.0, 0.0};
    return segment_->evaluateUpToSecond(tau);
  }

 private:
  /// The local time t - t_i in the segment containing t. (Inline: it is called in the planner's
  /// inner loops; a time in the current segment, not before the last one, is the common case.)
  double advanceTo(double t) {
    if (!(t >= lastTime_ && t < segmentEnd_)) moveTo(t);
    lastTime_ = t;
    return t - segmentStart_;
  }
  /// Checks the domain and finds the segment of t (binary search backwards, walk forwards).
  void moveTo(double t);
  [[noreturn]] void throwOutOfDomain(double t) const;

  const PiecewisePolynomial& spline_;
  std::size_t index_ = 0;
  const Polynomial* segment_ = nullptr;
  double segmentStart_ = 0.0;
  double segmentEnd_;  ///< the next breakpoint; the domain's end (with tolerance) for the last segment
  bool constant_ = false;
  double lastTime_;
};

}  // namespace wpg::planner
