#include "wpg/planner/kinematic_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wpg/planner/error.h"
#include "wpg/planner/spline_interpolation.h"
#include "wpg/planner/torso_orientation.h"

namespace wpg::planner {

LegPose legPoseFromAnkle(const SagittalLeg& leg, const LegModel& model, double phi_A) {
  const auto& l = model.l;
  const double alpha = leg.phi_F - leg.phi_T, beta = alpha - phi_A;
  const double x_A = leg.x_F + l[0] * std::sin(leg.phi_F) - l[1] * std::cos(leg.phi_F) - l[2] * std::cos(alpha) +
                     l[3] * std::sin(alpha);
  const double xi = (x_A - leg.x_t) / l[5] + l[4] / l[5] * std::sin(beta) + l[6] / l[5] * std::sin(leg.phi_t);
  LegPose pose;
  pose.phi_A = phi_A;
  if (!(std::abs(xi) <= 1.0)) return pose;
  pose.reachable = true;
  pose.phi_K = beta + std::asin(xi);  // eq. (3)
  const double gamma = pose.phi_K - beta;
  pose.phi_H = beta - pose.phi_K - leg.phi_t;
  pose.z_t = leg.z_F + l[0] * std::cos(leg.phi_F) + l[1] * std::sin(leg.phi_F) + l[2] * std::sin(alpha) +
             l[3] * std::cos(alpha) + l[4] * std::cos(beta) + l[5] * std::cos(gamma) + l[6] * std::cos(leg.phi_t);
  return pose;
}

namespace {

/// Eqs. (1)-(3) evaluated along a uniform grid of ankle angles, cheaply: sin and cos of beta by
/// rotation steps, the knee and hip limits as bounds on xi = sin(gamma) instead of asin.
class AnkleSweep {
 public:
  AnkleSweep(const SagittalLeg& leg, const LegModel& model) : leg_(leg), model_(model) {
    const auto& l = model.l;
    alpha_ = leg.phi_F - leg.phi_T;
    const double x_A = leg.x_F + l[0] * std::sin(leg.phi_F) - l[1] * std::cos(leg.phi_F) - l[2] * std::cos(alpha_) +
                       l[3] * std::sin(alpha_);
    z_A_ = leg.z_F + l[0] * std::cos(leg.phi_F) + l[1] * std::sin(leg.phi_F) + l[2] * std::sin(alpha_) +
           l[3] * std::cos(alpha_);
    xiOffset_ = (x_A - leg.x_t) / l[5] + l[6] / l[5] * std::sin(leg.phi_t);
    torsoTop_ = l[6] * std::cos(leg.phi_t);
    // Hip: phi_H = -gamma - phi_t in [hip.min, hip.max]  <=>  gamma in [-phi_t - max, -phi_t - min].
    xiHipMin_ = clampedSine(-leg.phi_t - model.hip.max);
    xiHipMax_ = clampedSine(-leg.phi_t - model.hip.min);
    hipPossible_ = -leg.phi_t - model.hip.max <= M_PI_2 && -leg.phi_t - model.hip.min >= -M_PI_2;
    sinKneeMin_ = std::sin(model.knee.min);
    cosKneeMin_ = std::cos(model.knee.min);
    sinKneeMax_ = std::sin(model.knee.max);
    cosKneeMax_ = std::cos(model.knee.max);
  }

  /// z_t at the ankle angle phi_A; NaN where a limit is violated.
  double at(double phi_A) const {
    const double beta = alpha_ - phi_A;
    return heightAt(beta, std::sin(beta), std::cos(beta), model_.l);
  }

  /// How far phi_A is inside all limits: the least of the margins of eq. (3)'s reach (1 - |xi|),
  /// of the knee and the hip (in xi = sin(gamma)) and of the branch conditions (in rad); >= 0
  /// exactly where at(phi_A) is a number. Continuous in phi_A, for root finding.
  double margin(double phi_A) const {
    if (!hipPossible_) return -1.0;
    const auto& l = model_.l;
    const double beta = alpha_ - phi_A, s = std::sin(beta), c = std::cos(beta);
    const double xi = xiOffset_ + l[4] / l[5] * s;
    const double lower = model_.knee.min - beta, upper = model_.knee.max - beta;
    double m = std::min({1.0 - std::abs(xi), M_PI_2 - lower, upper + M_PI_2, xi - xiHipMin_, xiHipMax_ - xi});
    if (lower > -M_PI_2) m = std::min(m, xi - (sinKneeMin_ * c - cosKneeMin_ * s));
    if (upper < M_PI_2) m = std::min(m, (sinKneeMax_ * c - cosKneeMax_ * s) - xi);
    return m;
  }

  /// z_t at `count` ankle angles from `first` in steps of `step`; NaN where a limit is violated.
  void sweep(double first, double step, int count, double* z) const {
    const auto& l = model_.l;
    double beta = alpha_ - first;
    double s = std::sin(beta), c = std::cos(beta);
    const double sd = std::sin(step), cd = std::cos(step);  // beta decreases by `step`
    for (int i = 0; i < count; ++i, beta -= step) {
      z[i] = heightAt(beta, s, c, l);
      const double sNext = s * cd - c * sd, cNext = c * cd + s * sd;
      s = sNext;
      c = cNext;
    }
  }

 private:
  /// sin of an angle clamped to [-pi/2, pi/2], the range of gamma = asin(xi).
  static double clampedSine(double angle) { return std::sin(std::clamp(angle, -M_PI_2, M_PI_2)); }

  double heightAt(double beta, double s, double c, const std::array<double, 7>& l) const {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    if (!hipPossible_) return kNaN;
    const double xi = xiOffset_ + l[4] / l[5] * s;
    if (!(std::abs(xi) <= 1.0)) return kNaN;
    // Knee: phi_K = beta + gamma in [min, max]  <=>  gamma in [min - beta, max - beta].
    const double lower = model_.knee.min - beta, upper = model_.knee.max - beta;
    if (lower > M_PI_2 || upper < -M_PI_2) return kNaN;
    const double xiKneeMin = lower <= -M_PI_2 ? -1.0 : sinKneeMin_ * c - cosKneeMin_ * s;
    const double xiKneeMax = upper >= M_PI_2 ? 1.0 : sinKneeMax_ * c - cosKneeMax_ * s;
    if (xi < std::max(xiKneeMin, xiHipMin_) || xi > std::min(xiKneeMax, xiHipMax_)) return kNaN;
    return z_A_ + l[4] * c + l[5] * std::sqrt(1.0 - xi * xi) + torsoTop_;
  }

  const SagittalLeg& leg_;
  const LegModel& model_;
  double alpha_, z_A_, xiOffset_, torsoTop_;
  double xiHipMin_, xiHipMax_;
  bool hipPossible_;
  double sinKneeMin_, cosKneeMin_, sinKneeMax_, cosKneeMax_;
};

/// z at one ankle angle (NaN where a limit is violated).
double heightAt(const AnkleSweep& sweep, double phi_A) { return sweep.at(phi_A); }

/// The feasible point nearest to the boundary between `inside` (feasible) and `outside` (not):
/// the root of AnkleSweep::margin by the Illinois variant of regula falsi, which keeps a bracket
/// and converges superlinearly; stops at a margin below 1e-13 (where eq. (3)'s reach limit puts
/// z_t within l6 sqrt(2e-13) < 1 um of the boundary's) or a bracket of 1e-12 rad.
double boundaryOfFeasibleSet(const AnkleSweep& sweep, double inside, double outside) {
  double marginInside = sweep.margin(inside);
  double gIn = marginInside, gOut = sweep.margin(outside);  // gIn, gOut: halved by Illinois
  int side = 0;
  for (int iteration = 0; iteration < 60 && marginInside > 1e-13 && std::abs(outside - inside) > 1e-12; ++iteration) {
    const double x = inside + (outside - inside) * gIn / (gIn - gOut);
    const double g = sweep.margin(x);
    if (g >= 0.0) {
      inside = x, gIn = marginInside = g;
      if (side == 1) gOut *= 0.5;  // the same end kept twice: its value is halved
      side = 1;
    } else {
      outside = x, gOut = g;
      if (side == -1) gIn *= 0.5;
      side = -1;
    }
  }
  return inside;
}

struct Extremum {
  double z = std::numeric_limits<double>::quiet_NaN();
  double phi_A = 0.0;
};

/// Best z (largest when `maximum`, else smallest) by multi-level sampling and boundary bisection.
Extremum refine(const AnkleSweep& sweep, const Range& ankle, bool maximum, const double* coarse, int coarseCount,
                double coarseStep) {
  auto better = [maximum](double a, double b) {
    return !std::isnan(a) && (std::isnan(b) || (maximum ? a > b : a < b));
  };
  int best = -1;
  for (int i = 0; i < coarseCount; ++i) {
    if (better(coarse[i], best < 0 ? std::numeric_limits<double>::quiet_NaN() : coarse[best])) best = i;
  }
  Extremum result;
  if (best < 0) return result;
  const double bestAngle = ankle.min + best * coarseStep;
  result = {coarse[best], bestAngle};

  // The boundary of the feasible set next to the best sample, by bisection.
  for (int side : {-1, 1}) {
    const int neighbour = best + side;
    if (neighbour < 0 || neighbour >= coarseCount || !std::isnan(coarse[neighbour])) continue;
    const double inside = boundaryOfFeasibleSet(sweep, bestAngle, ankle.min + neighbour * coarseStep);
    const double z = heightAt(sweep, inside);
    if (better(z, result.z)) result = {z, inside};
  }

  // Refinement around the best sample for optima inside the feasible set.
  double center = bestAngle, step = coarseStep;
  constexpr int kFine = 8;
  for (int level = 0; level < 3; ++level) {
    const double lo = std::max(ankle.min, center - step), hi = std::min(ankle.max, center + step);
    const double fineStep = (hi - lo) / (kFine - 1);
    double z[kFine];
    sweep.sweep(lo, fineStep, kFine, z);
    for (int i = 0; i < kFine; ++i) {
      if (better(z[i], result.z)) result = {z[i], lo + i * fineStep};
    }
    center = result.phi_A;
    step = fineStep;
  }
  return result;
}

}  // namespace

HeightLimits torsoHeightLimits(const SagittalLeg& leg, const LegModel& model) {
  constexpr int kCoarse = 16;
  const AnkleSweep sweep(leg, model);
  const double step = (model.ankle.max - model.ankle.min) / (kCoarse - 1);
  double z[kCoarse];
  sweep.sweep(model.ankle.min, step, kCoarse, z);
  const Extremum high = refine(sweep, model.ankle, true, z, kCoarse, step);
  const Extremum low = refine(sweep, model.ankle, false, z, kCoarse, step);
  HeightLimits limits;
  limits.feasible = !std::isnan(high.z);
  limits.zMax = high.z;
  limits.zMin = low.z;
  limits.phi_AAtMax = high.phi_A;
  limits.phi_AAtMin = low.phi_A;
  return limits;
}

SagittalLeg sagittalLeg(const FootTrajectory& foot, double t, double x_t, double y_t, const RobotParameters& robot,
                        const Eigen::Vector3d& torsoAxis) {
  const double yaw = foot.yaw.evaluate(t), ux = std::cos(yaw), uy = std::sin(yaw);
  const double phi_F = foot.phi_F.evaluate(t), phi_T = foot.phi_T.evaluate(t), alpha = phi_F - phi_T;
  // Pitch about the foot's y axis of a sagittal vector (x, z).
  auto pitch = [](double angle, double x, double z) {
    return Eigen::Vector2d(x * std::cos(angle) + z * std::sin(angle), -x * std::sin(angle) + z * std::cos(angle));
  };
  const FootGeometry& f = robot.foot;
  // Toe tip = reference + heel segment to the toe joint + toe segment to its tip (on the sole).
  const Eigen::Vector2d tip =
      pitch(alpha, f.heelLength - 0.5 * f.length, robot.leg.l[0]) + pitch(phi_F, f.toeLength(), -robot.leg.l[0]);
  SagittalLeg leg;
  leg.x_F = foot.x.evaluate(t) * ux + foot.y.evaluate(t) * uy + tip.x();
  leg.z_F = foot.z.evaluate(t) + tip.y();
  leg.phi_F = phi_F;
  leg.phi_T = phi_T;
  leg.phi_t = std::atan2(torsoAxis.x() * ux + torsoAxis.y() * uy, torsoAxis.z());
  leg.x_t = x_t * ux + y_t * uy;
  return leg;
}

TorsoHeight planTorsoHeightWithinLimits(const FootMotion& feet, const HorizontalMotion& provisional,
                                        const PiecewisePolynomial& z_t_des, const RobotParameters& robot, double dt,
                                        const TorsoLean& lean) {
  if (!(dt > 0.0)) throw InvalidArgumentError("planTorsoHeightWithinLimits: dt must be > 0 s");
  const double T = feet.endTime;
  const auto count = static_cast<std::size_t>(std::max(2.0, std::round(T / dt)));
  TorsoHeight result;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k <= count; ++k) {
    const double t = k == count ? T : T * k / count;
    result.controlTimes.push_back(t);
    const double x_t = provisional.x_t.evaluate(t), y_t = provisional.y_t.evaluate(t);
    double zMin = -inf, zMax = inf;
    const Eigen::Vector3d axis =
        lean.upright() ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(torsoRotation(feet, lean, t).R.col(2));
    for (const FootTrajectory* foot : {&feet.left, &feet.right}) {
      const HeightLimits limits = torsoHeightLimits(sagittalLeg(*foot, t, x_t, y_t, robot, axis), robot.leg);
      zMin = std::max(zMin, limits.feasible ? limits.zMin : inf);
      zMax = std::min(zMax, limits.feasible ? limits.zMax : -inf);
    }
    result.zMin.push_back(zMin);
    result.zMax.push_back(zMax);
    const double desired = z_t_des.evaluate(t);
    const double lo = zMin + robot.torsoHeightSafety, hi = zMax - robot.torsoHeightSafety;
    const bool overlap = !(lo <= hi);
    result.overlapping.push_back(overlap);
    double value = desired;
    if (!overlap) {
      value = std::clamp(desired, lo, hi);
    } else if (std::isfinite(zMin) && std::isfinite(zMax)) {
      value = 0.5 * (zMin + zMax);  // closest to both limits
    }
    result.controlValues.push_back(value);
  }
  // The ends are the standing poses; then the change between neighbours is limited so that the
  // torso never needs to fall faster than under gravity between control points.
  result.controlValues.front() = z_t_des.evaluate(0.0);
  result.controlValues.back() = z_t_des.evaluate(T);
  const double maxChange = 0.5 * robot.gravity * dt * dt;
  for (std::size_t k = 1; k < result.controlValues.size(); ++k) {
    const double previous = result.controlValues[k - 1];
    result.controlValues[k] = std::clamp(result.controlValues[k], previous - maxChange, previous + maxChange);
  }
  result.z_t = interpolateQuintic(result.controlTimes, result.controlValues, {result.controlValues.front(), 0.0, 0.0},
                                  {result.controlValues.back(), 0.0, 0.0});
  return result;
}

}  // namespace wpg::planner
