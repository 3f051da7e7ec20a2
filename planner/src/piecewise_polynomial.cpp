#include "wpg/planner/piecewise_polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "spline_equations.h"
#include "wpg/error.h"

namespace wpg::planner {
namespace {

[[noreturn]] void throwOutOfDomain(const char* where, double t, double t0, double tn) {
  std::ostringstream msg;
  msg.precision(17);
  msg << where << ": time " << t << " s is outside the spline's domain [" << t0 << ", " << tn << "] s";
  throw InvalidArgumentError(msg.str());
}

/// sum += w q, coefficient by coefficient.
void addScaled(Polynomial::Coefficients& sum, double w, const Polynomial& q) {
  const Polynomial::Coefficients& c = q.coefficients();
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += w * c[k];
}

}  // namespace

PiecewisePolynomial::PiecewisePolynomial(std::vector<double> breakpoints, std::vector<Polynomial> segments)
    : breakpoints_(std::move(breakpoints)), segments_(std::move(segments)) {
  if (segments_.empty() || breakpoints_.size() != segments_.size() + 1) {
    throw InvalidArgumentError("PiecewisePolynomial: need n >= 1 segments and n + 1 breakpoints, got " +
                               std::to_string(segments_.size()) + " segments and " +
                               std::to_string(breakpoints_.size()) + " breakpoints");
  }
  if (detail::finiteAndStrictlyIncreasing(breakpoints_)) return;
  for (std::size_t i = 0; i < breakpoints_.size(); ++i) {
    if (!std::isfinite(breakpoints_[i])) {
      throw InvalidArgumentError("PiecewisePolynomial: breakpoint " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(breakpoints_[i] > breakpoints_[i - 1])) {
      throw InvalidArgumentError("PiecewisePolynomial: breakpoints must increase strictly, but t_" + std::to_string(i) +
                                 " <= t_" + std::to_string(i - 1));
    }
  }
}

std::size_t PiecewisePolynomial::segmentIndex(double t) const {
  const double t0 = breakpoints_.front(), tn = breakpoints_.back();
  if (!(t >= t0 - kDomainTolerance && t <= tn + kDomainTolerance)) {
    throwOutOfDomain("PiecewisePolynomial::segmentIndex", t, t0, tn);
  }
  // First breakpoint > t, minus one, clamped to a valid segment.
  const auto upper = std::upper_bound(breakpoints_.begin() + 1, breakpoints_.end() - 1, t);
  return static_cast<std::size_t>(upper - breakpoints_.begin()) - 1;
}

double PiecewisePolynomial::evaluate(double t, int derivative) const {
  const std::size_t i = segmentIndex(t);
  return segments_[i].evaluate(t - breakpoints_[i], derivative);
}

std::vector<double> PiecewisePolynomial::sample(const std::vector<double>& times, int derivative) const {
  std::vector<double> values;
  values.reserve(times.size());
  MonotoneEvaluator evaluator(*this);
  for (double t : times) values.push_back(evaluator.evaluate(t, derivative));
  return values;
}

PiecewisePolynomial linearCombination(const std::vector<double>& weights,
                                      const std::vector<const PiecewisePolynomial*>& functions) {
  if (functions.empty() || weights.size() != functions.size()) {
    throw InvalidArgumentError("linearCombination: need as many weights as functions, at least one");
  }
  const double t0 = functions.front()->startTime(), tn = functions.front()->endTime();
  const auto sameBreakpoints = [&](const PiecewisePolynomial* f) {
    return f->breakpoints() == functions.front()->breakpoints();
  };
  if (std::all_of(functions.begin(), functions.end(), sameBreakpoints)) {
    // One set of segments (the responses of one collocation): segment by segment.
    std::vector<Polynomial> segments;
    segments.reserve(functions.front()->segmentCount());
    for (std::size_t i = 0; i < functions.front()->segmentCount(); ++i) {
      Polynomial::Coefficients sum{};
      for (std::size_t j = 0; j < functions.size(); ++j) addScaled(sum, weights[j], functions[j]->segment(i));
      segments.emplace_back(sum);
    }
    return PiecewisePolynomial(functions.front()->breakpoints(), std::move(segments));
  }
  std::vector<double> breaks, scratch;
  for (const auto* f : functions) {
    if (std::abs(f->startTime() - t0) > PiecewisePolynomial::kDomainTolerance ||
        std::abs(f->endTime() - tn) > PiecewisePolynomial::kDomainTolerance) {
      throw InvalidArgumentError("linearCombination: the functions have different domains");
    }
    // Each function's breakpoints are sorted: merge them in.
    scratch.resize(breaks.size() + f->breakpoints().size());
    std::merge(breaks.begin(), breaks.end(), f->breakpoints().begin(), f->breakpoints().end(), scratch.begin());
    breaks.swap(scratch);
  }
  // Merge breakpoints closer than the domain tolerance.
  std::vector<double> merged{t0};
  merged.reserve(breaks.size());
  for (double b : breaks) {
    if (b - merged.back() > PiecewisePolynomial::kDomainTolerance) merged.push_back(b);
  }
  merged.back() = tn;
  std::vector<Polynomial> segments;
  segments.reserve(merged.size() - 1);
  std::vector<std::size_t> index(functions.size(), 0);  // each function's segment, walked forward
  for (std::size_t i = 0; i + 1 < merged.size(); ++i) {
    const double middle = 0.5 * (merged[i] + merged[i + 1]);
    Polynomial::Coefficients sum{};
    for (std::size_t j = 0; j < functions.size(); ++j) {
      const PiecewisePolynomial& f = *functions[j];
      std::size_t& k = index[j];
      while (k + 1 < f.segmentCount() && f.breakpoints()[k + 1] <= middle) ++k;
      const double offset = merged[i] - f.breakpoints()[k];
      addScaled(sum, weights[j], offset == 0.0 ? f.segment(k) : f.segment(k).shifted(offset));
    }
    segments.emplace_back(sum);
  }
  return PiecewisePolynomial(std::move(merged), std::move(segments));
}

PiecewisePolynomial shiftedInTime(const PiecewisePolynomial& f, double dt) {
  std::vector<double> breaks = f.breakpoints();
  for (double& b : breaks) b += dt;
  std::vector<Polynomial> segments;
  segments.reserve(f.segmentCount());
  for (std::size_t i = 0; i < f.segmentCount(); ++i) segments.push_back(f.segment(i));
  return PiecewisePolynomial(std::move(breaks), std::move(segments));
}

PiecewisePolynomial trimmedBefore(const PiecewisePolynomial& f, double t) {
  const std::size_t first = f.segmentIndex(t);
  std::vector<double> breaks(f.breakpoints().begin() + static_cast<long>(first), f.breakpoints().end());
  std::vector<Polynomial> segments;
  segments.reserve(f.segmentCount() - first);
  for (std::size_t i = first; i < f.segmentCount(); ++i) segments.push_back(f.segment(i));
  return PiecewisePolynomial(std::move(breaks), std::move(segments));
}

PiecewisePolynomial spliced(const PiecewisePolynomial& before, const PiecewisePolynomial& after, double t) {
  constexpr double tol = PiecewisePolynomial::kDomainTolerance;
  if (!(std::abs(after.startTime() - t) <= tol) || !(t > before.startTime() + tol && t <= before.endTime() + tol)) {
    throw InvalidArgumentError(
        "spliced: the second spline must start at the splice time, inside the first one's domain");
  }
  const std::vector<double>& b = before.breakpoints();
  std::vector<double> breaks;
  std::vector<Polynomial> segments;
  for (std::size_t i = 0; i < before.segmentCount() && b[i] < t - tol; ++i) {
    breaks.push_back(b[i]);
    segments.push_back(before.segment(i));  // the last one kept is cut at t
  }
  for (std::size_t i = 0; i < after.segmentCount(); ++i) {
    breaks.push_back(i == 0 ? t : after.breakpoints()[i]);
    segments.push_back(after.segment(i));
  }
  breaks.push_back(after.endTime());
  return PiecewisePolynomial(std::move(breaks), std::move(segments));
}

MonotoneEvaluator::MonotoneEvaluator(const PiecewisePolynomial& spline)
    : spline_(spline),
      segmentEnd_(-std::numeric_limits<double>::infinity()),
      lastTime_(-std::numeric_limits<double>::infinity()) {
  if (spline.empty()) throw InvalidArgumentError("MonotoneEvaluator: the spline has no segments");
}

void MonotoneEvaluator::moveTo(double t) {
  const std::vector<double>& breaks = spline_.breakpoints();
  const double tn = breaks.back() + PiecewisePolynomial::kDomainTolerance;
  if (!(t >= breaks.front() - PiecewisePolynomial::kDomainTolerance && t <= tn)) throwOutOfDomain(t);
  std::size_t i = t < lastTime_ ? spline_.segmentIndex(t) : index_;
  const std::size_t last = spline_.segmentCount() - 1;
  while (i < last && t >= breaks[i + 1]) ++i;
  index_ = i;
  segment_ = &spline_.segment(i);
  segmentStart_ = breaks[i];
  segmentEnd_ = i < last ? breaks[i + 1] : tn;
  constant_ = segment_->isConstant();
}

void MonotoneEvaluator::throwOutOfDomain(double t) const {
  wpg::planner::throwOutOfDomain("MonotoneEvaluator", t, spline_.startTime(), spline_.endTime());
}

}  // namespace wpg::planner
