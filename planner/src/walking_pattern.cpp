#include "wpg/planner/walking_pattern.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "pipeline.h"
#include "wpg/error.h"

namespace wpg::planner {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

PointMotion pointMotion(const PiecewisePolynomial& x, const PiecewisePolynomial& y, const PiecewisePolynomial& z,
                        double t) {
  PointMotion m;
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3d v(x.evaluate(t, d), y.evaluate(t, d), z.evaluate(t, d));
    (d == 0 ? m.position : d == 1 ? m.velocity : m.acceleration) = v;
  }
  return m;
}

}  // namespace

WalkingPattern::WalkingPattern(FootMotion feet, ZmpPlan zmp, TorsoHeight torsoHeight, HorizontalMotion horizontal,
                               std::array<PiecewisePolynomial, 3> com, StageTimes times, TorsoLean lean)
    : feet_(std::move(feet)),
      zmp_(std::move(zmp)),
      torsoHeight_(std::move(torsoHeight)),
      horizontal_(std::move(horizontal)),
      com_(std::move(com)),
      times_(times),
      lean_(lean) {}

double WalkingPattern::startTime() const {
  double start = 0.0;
  const auto later = [&start](const PiecewisePolynomial& f) { start = std::max(start, f.startTime()); };
  for (const FootTrajectory* foot : {&feet_.left, &feet_.right}) {
    for (const PiecewisePolynomial* f : {&foot->x, &foot->y, &foot->z, &foot->yaw, &foot->phi_F, &foot->phi_T})
      later(*f);
  }
  for (const PiecewisePolynomial* f :
       {&zmp_.x, &zmp_.y, &zmp_.z, &torsoHeight_.z_t, &horizontal_.x_t, &horizontal_.y_t})
    later(*f);
  for (const PiecewisePolynomial& f : com_) later(f);
  return start;
}

namespace {

/// The entries of `values` from the last of `times` at or before t on (all of them if none is).
template <class T>
std::vector<T> fromTime(const std::vector<double>& times, const std::vector<T>& values, double t) {
  const auto after = std::upper_bound(times.begin(), times.end(), t + PiecewisePolynomial::kDomainTolerance);
  const long first = std::max(0L, static_cast<long>(after - times.begin()) - 1);
  return std::vector<T>(values.begin() + first, values.end());
}

FootTrajectory trimmedFoot(const FootTrajectory& f, double t) {
  return {trimmedBefore(f.x, t),   trimmedBefore(f.y, t),     trimmedBefore(f.z, t),
          trimmedBefore(f.yaw, t), trimmedBefore(f.phi_F, t), trimmedBefore(f.phi_T, t)};
}

/// The index of the first phase that ends after t (the one under way at t).
std::size_t firstPhaseAfter(const std::vector<SupportPhase>& phases, double t) {
  std::size_t i = 0;
  while (i + 1 < phases.size() && phases[i].end <= t + PiecewisePolynomial::kDomainTolerance) ++i;
  return i;
}

/// The feet from t on: the trajectories, and the steps and phases from the one under way at t.
FootMotion trimmedFeet(const FootMotion& f, double t) {
  FootMotion out;
  out.left = trimmedFoot(f.left, t), out.right = trimmedFoot(f.right, t);
  const auto after =
      std::upper_bound(f.stepTimes.begin(), f.stepTimes.end(), t + PiecewisePolynomial::kDomainTolerance);
  const std::size_t j = static_cast<std::size_t>(std::max(0L, static_cast<long>(after - f.stepTimes.begin()) - 1));
  out.stepTimes.assign(f.stepTimes.begin() + static_cast<long>(j), f.stepTimes.end());
  out.heuristics.assign(f.heuristics.begin() + static_cast<long>(std::min(j, f.heuristics.size())), f.heuristics.end());
  out.phases.assign(f.phases.begin() + static_cast<long>(firstPhaseAfter(f.phases, t)), f.phases.end());
  out.endTime = f.endTime;
  out.firstStep = f.firstStep + j;
  for (const FootholdCorrection& c : f.corrections) {
    if (c.t >= t - PiecewisePolynomial::kDomainTolerance) out.corrections.push_back(c);
  }
  return out;
}

}  // namespace

WalkingPattern trimmedBefore(const WalkingPattern& p, double t) {
  if (!(t >= p.startTime() && t < p.endTime())) {
    throw InvalidArgumentError("trimmedBefore: t = " + std::to_string(t) + " s is outside the pattern's [" +
                               std::to_string(p.startTime()) + ", " + std::to_string(p.endTime()) + ") s");
  }
  FootMotion feet = trimmedFeet(p.feet(), t);
  const ZmpPlan& z = p.zmp();
  ZmpPlan zmp{trimmedBefore(z.x, t),
              trimmedBefore(z.y, t),
              trimmedBefore(z.z, t),
              fromTime(z.controlTimes, z.controlTimes, t),
              fromTime(z.controlTimes, z.controlPoints, t),
              {}};
  if (z.supportPolygons.size() == p.feet().phases.size()) {  // one per phase
    zmp.supportPolygons.assign(z.supportPolygons.begin() + static_cast<long>(firstPhaseAfter(p.feet().phases, t)),
                               z.supportPolygons.end());
  }
  const TorsoHeight& h = p.torsoHeight();
  TorsoHeight height{trimmedBefore(h.z_t, t),
                     fromTime(h.controlTimes, h.controlTimes, t),
                     fromTime(h.controlTimes, h.zMin, t),
                     fromTime(h.controlTimes, h.zMax, t),
                     fromTime(h.controlTimes, h.controlValues, t),
                     fromTime(h.controlTimes, h.overlapping, t)};
  HorizontalMotion horizontal = p.horizontal();
  horizontal.x_t = trimmedBefore(horizontal.x_t, t), horizontal.y_t = trimmedBefore(horizontal.y_t, t);
  horizontal.knots = fromTime(horizontal.knots, horizontal.knots, t);
  std::array<PiecewisePolynomial, 3> com{trimmedBefore(p.com(0), t), trimmedBefore(p.com(1), t),
                                         trimmedBefore(p.com(2), t)};
  return WalkingPattern(std::move(feet), std::move(zmp), std::move(height), std::move(horizontal), std::move(com),
                        p.stageTimes(), p.torsoLean());
}

namespace {

std::vector<double> shifted(std::vector<double> times, double dt) {
  for (double& t : times) t += dt;
  return times;
}

FootTrajectory shiftedFoot(const FootTrajectory& f, double dt) {
  return {shiftedInTime(f.x, dt),   shiftedInTime(f.y, dt),     shiftedInTime(f.z, dt),
          shiftedInTime(f.yaw, dt), shiftedInTime(f.phi_F, dt), shiftedInTime(f.phi_T, dt)};
}

}  // namespace

WalkingPattern shiftedInTime(const WalkingPattern& p, double dt) {
  if (!std::isfinite(dt)) throw InvalidArgumentError("shiftedInTime: dt is not finite");
  FootMotion feet = p.feet();
  feet.left = shiftedFoot(feet.left, dt), feet.right = shiftedFoot(feet.right, dt);
  feet.stepTimes = shifted(feet.stepTimes, dt);
  for (SupportPhase& phase : feet.phases) phase.start += dt, phase.end += dt;
  for (FootholdCorrection& c : feet.corrections) c.t += dt;
  feet.endTime += dt;
  ZmpPlan zmp = p.zmp();
  zmp.x = shiftedInTime(zmp.x, dt), zmp.y = shiftedInTime(zmp.y, dt), zmp.z = shiftedInTime(zmp.z, dt);
  zmp.controlTimes = shifted(zmp.controlTimes, dt);
  TorsoHeight height = p.torsoHeight();
  height.z_t = shiftedInTime(height.z_t, dt);
  height.controlTimes = shifted(height.controlTimes, dt);
  HorizontalMotion horizontal = p.horizontal();
  horizontal.x_t = shiftedInTime(horizontal.x_t, dt), horizontal.y_t = shiftedInTime(horizontal.y_t, dt);
  horizontal.knots = shifted(horizontal.knots, dt);
  std::array<PiecewisePolynomial, 3> com{shiftedInTime(p.com(0), dt), shiftedInTime(p.com(1), dt),
                                         shiftedInTime(p.com(2), dt)};
  return WalkingPattern(std::move(feet), std::move(zmp), std::move(height), std::move(horizontal), std::move(com),
                        p.stageTimes(), p.torsoLean());
}

namespace {

/// The support phase under way at t (the last one from its end on).
std::size_t phaseIndex(const FootMotion& feet, double t) {
  const auto it = std::upper_bound(feet.phases.begin(), feet.phases.end(), t,
                                   [](double time, const SupportPhase& p) { return time < p.end; });
  return it == feet.phases.end() ? feet.phases.size() - 1 : static_cast<std::size_t>(it - feet.phases.begin());
}

/// `v` with `digits` decimals.
std::string number(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

/// Refuses a walk where the legs cannot reach the footholds: z_t,min above z_t,max (without the
/// safety distances) at a control point of Stage 3.2, no torso height fits both legs there.
void requireReachableHeights(const TorsoHeight& h, const FootMotion& feet) {
  for (std::size_t k = 0; k < h.controlTimes.size(); ++k) {
    if (h.zMin[k] <= h.zMax[k]) continue;
    const int step = feet.phases[phaseIndex(feet, h.controlTimes[k])].step;
    throw UnreachableError(stepName(step) + ", t = " + number(h.controlTimes[k], 3) +
                           " s: the legs cannot reach the footholds (Stage 3.2: z_t,min " + number(h.zMin[k], 4) +
                           " m above z_t,max " + number(h.zMax[k], 4) + " m)");
  }
}

}  // namespace

std::size_t WalkingPattern::phaseAt(double t) const { return phaseIndex(feet_, t); }

std::string stepName(int step) {
  return step >= 0 ? "steps[" + std::to_string(step) + "]" : "the final double support";
}

int WalkingPattern::stepAt(double t) const { return feet_.phases[phaseAt(t)].step; }

double leftLoadShare(const PatternSample& s) {
  if (s.loadShare) return *s.loadShare;
  if (!s.doubleSupport) return s.stance == Side::kLeft ? 1.0 : 0.0;
  const Eigen::Vector2d l = s.left.motion.position.head<2>(), r = s.right.motion.position.head<2>();
  return std::clamp((s.zmp.head<2>() - r).dot(l - r) / (l - r).squaredNorm(), 0.0, 1.0);
}

Eigen::Vector2d modelZmp(const PatternSample& sample, const RobotParameters& robot) {
  const PointMotion* bodies[3] = {&sample.rmt, &sample.left.motion, &sample.right.motion};
  const double masses[3] = {robot.torsoMass, robot.footMass, robot.footMass};
  const double g = robot.gravity, z0 = sample.zmp.z();
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  double force = 0.0;
  for (int i = 0; i < 3; ++i) {
    const PointMotion& b = *bodies[i];
    const double w = masses[i] * (b.acceleration.z() + g);
    moment += w * b.position.head<2>() - masses[i] * (b.position.z() - z0) * b.acceleration.head<2>();
    force += w;
  }
  TorsoRotation rotation;
  rotation.R = sample.torsoOrientation.toRotationMatrix();
  rotation.omega = sample.torsoAngularVelocity;
  rotation.omegaDot = sample.torsoAngularAcceleration;
  const Eigen::Vector3d L = torsoMomentRate(rotation, robot.torsoInertia);
  moment += Eigen::Vector2d(-L.y(), L.x());
  return moment / force;
}

namespace {

/// The control point where z_t is farthest beyond z_t,min or z_t,max (Stage 3.2's limits without
/// their safety distances; 1 um of tolerance), if any: where the two cross, no torso height fits.
void torsoHeightViolations(const WalkingPattern& p, std::vector<PlanViolation>& out) {
  const TorsoHeight& h = p.torsoHeight();
  double worst = 1e-6;
  std::optional<std::size_t> at;
  for (std::size_t k = 0; k < h.controlTimes.size(); ++k) {
    const double z = h.z_t.evaluate(h.controlTimes[k]), beyond = std::max(h.zMin[k] - z, z - h.zMax[k]);
    if (beyond > worst) worst = beyond, at = k;
  }
  if (!at) return;
  const std::size_t k = *at;
  const double z = h.z_t.evaluate(h.controlTimes[k]);
  const std::string what =
      h.zMin[k] > h.zMax[k]
          ? "the torso-height limits cross (z_t,min " + number(h.zMin[k], 4) + " m above z_t,max " +
                number(h.zMax[k], 4) + " m): no torso height fits both legs"
          : "z_t = " + number(z, 4) + " m is " + number(worst * 1e3, 1) + " mm " +
                (z < h.zMin[k] ? "below z_t,min " + number(h.zMin[k], 4) : "above z_t,max " + number(h.zMax[k], 4)) +
                " m (Stage 3.2's limits)";
  out.push_back({h.controlTimes[k], p.stepAt(h.controlTimes[k]), what});
}

}  // namespace

std::vector<PlanViolation> planViolations(const WalkingPattern& p, const ModelZmpCheck& z) {
  std::vector<PlanViolation> out;
  if (z.maxDeviation > kModelZmpTolerance) {
    out.push_back({z.timeOfMax, p.stepAt(z.timeOfMax),
                   "the model ZMP is " + number(z.maxDeviation * 1e3, 1) + " mm from the planned ZMP, beyond " +
                       number(kModelZmpTolerance * 1e3, 0) + " mm"});
  }
  if (z.leavesSupport) {
    out.push_back({z.firstOutside, p.stepAt(z.firstOutside), "the model ZMP leaves the support polygon"});
  }
  torsoHeightViolations(p, out);
  return out;
}

double lateralJerkJump(const WalkingPattern& pattern) {
  const PiecewisePolynomial& y = pattern.com(1);
  double jump = 0.0;
  for (std::size_t k = 1; k < y.segmentCount(); ++k) {
    const double h = y.breakpoints()[k] - y.breakpoints()[k - 1];
    jump = std::max(jump, std::abs(y.segment(k - 1).evaluate(h, 3) - y.segment(k).evaluate(0.0, 3)));
  }
  return jump;
}

std::vector<std::pair<std::string, double>> planDiagnostics(const WalkingPattern& p, const ModelZmpCheck& z) {
  int overlapping = 0;
  for (bool o : p.torsoHeight().overlapping) overlapping += o;
  return {{"end_time[s]", p.endTime()},
          {"knots", static_cast<double>(p.horizontal().knots.size())},
          {"residual_rms_x[N m]", p.horizontal().residualRmsX},
          {"residual_rms_y[N m]", p.horizontal().residualRmsY},
          {"min_limit_distance[m]", p.minimumLimitDistance()},
          {"limits_overlapping", static_cast<double>(overlapping)},
          {"control_points", static_cast<double>(p.torsoHeight().controlTimes.size())},
          {"model_zmp_max[mm]", z.maxDeviation * 1e3},
          {"model_zmp_max_time[s]", z.timeOfMax},
          {"model_zmp_rms[mm]", z.rms * 1e3},
          {"model_zmp_max_inside[mm]", z.maxInside * 1e3},
          {"model_zmp_rms_inside[mm]", z.rmsInside * 1e3},
          {"model_zmp_leaves_support", z.leavesSupport ? 1.0 : 0.0},
          {"lateral_jerk_jump[m/s3]", lateralJerkJump(p)}};
}

ModelZmpCheck checkModelZmp(const WalkingPattern& pattern, const RobotParameters& robot, double dt) {
  if (!(dt > 0.0)) throw InvalidArgumentError("checkModelZmp: dt = " + std::to_string(dt) + " s, expected > 0");
  ModelZmpCheck c;
  double squares = 0.0, squaresInside = 0.0;
  long n = 0, nInside = 0;
  const double end = pattern.endTime(), start = pattern.startTime();
  for (long k = static_cast<long>(std::ceil(start / dt - 1e-9)); k * dt <= end + 1e-12; ++k) {
    const double t = std::min(k * dt, end);
    const PatternSample s = pattern.sample(t);
    const Eigen::Vector2d model = modelZmp(s, robot);
    const double e = (model - s.zmp.head<2>()).norm();
    squares += e * e;
    ++n;
    if (e > c.maxDeviation) c.maxDeviation = e, c.timeOfMax = t;
    if (t >= 0.1 && t <= end - 0.1) {
      squaresInside += e * e;
      ++nInside;
      c.maxInside = std::max(c.maxInside, e);
    }
    // The support polygons are shrunk by the ZMP margin: within the margin of them is inside the soles.
    if (!c.leavesSupport && !polygonContains(*s.supportPolygon, model, robot.zmpSafety + 1e-9))
      c.leavesSupport = true, c.firstOutside = t;
  }
  c.rms = std::sqrt(squares / static_cast<double>(n));
  c.rmsInside = nInside > 0 ? std::sqrt(squaresInside / static_cast<double>(nInside)) : 0.0;
  return c;
}

PatternSample WalkingPattern::sample(double t) const {
  if (!(t >= 0.0 && t <= endTime() + PiecewisePolynomial::kDomainTolerance)) {
    throw InvalidArgumentError("WalkingPattern::sample: t = " + std::to_string(t) + " s is outside [0, " +
                               std::to_string(endTime()) + "] s");
  }
  PatternSample s;
  s.t = t;
  const std::size_t phase = phaseAt(t);
  s.doubleSupport = feet_.phases[phase].doubleSupport;
  s.stance = feet_.phases[phase].stance;
  s.supportPolygon = &zmp_.supportPolygons[phase];
  for (Side side : {Side::kLeft, Side::kRight}) {
    const FootTrajectory& f = feet_.foot(side);
    FootSample& out = side == Side::kLeft ? s.left : s.right;
    out.motion = pointMotion(f.x, f.y, f.z, t);
    out.orientation = f.orientation(t);
    out.phi_F = f.phi_F.evaluate(t);
    out.phi_T = f.phi_T.evaluate(t);
    out.inContact = s.doubleSupport || side == s.stance;
  }
  const TorsoRotation rotation = torsoRotation(feet_, lean_, t);
  s.torsoOrientation = Eigen::Quaterniond(rotation.R);
  s.torsoAngularVelocity = rotation.omega;
  s.torsoAngularAcceleration = rotation.omegaDot;
  s.rmt = pointMotion(horizontal_.x_t, horizontal_.y_t, torsoHeight_.z_t, t);
  s.com = pointMotion(com_[0], com_[1], com_[2], t);
  s.zmp = zmp_.position(t);
  return s;
}

double WalkingPattern::minimumLimitDistance() const {
  double least = std::numeric_limits<double>::infinity();
  const TorsoHeight& h = torsoHeight_;
  for (std::size_t k = 0; k < h.controlTimes.size(); ++k) {
    if (h.overlapping[k]) continue;
    const double z = h.z_t.evaluate(h.controlTimes[k]);
    least = std::min({least, z - h.zMin[k], h.zMax[k] - z});
  }
  return least;
}

namespace detail {

WalkingPattern planStages(const Scenario& scenario, const RobotParameters& robot, const PlannerOptions& options,
                          const PlanStart* from) {
  StageTimes times;
  auto start = Clock::now();
  FootMotion feet = planFootMotion(scenario, robot);
  times.footMotion = secondsSince(start);

  start = Clock::now();
  ZmpPlan zmp = from ? planZmp(scenario, feet, robot, from->zmp) : planZmp(scenario, feet, robot);
  times.zmp = secondsSince(start);

  start = Clock::now();
  const PiecewisePolynomial z_des = planTorsoHeight(scenario, feet, robot);
  times.torsoHeightDesired = secondsSince(start);

  // Stage 4 from rest (both ends standing, corrected) or from the start (only the end corrected).
  const auto stage4 = [&](const PiecewisePolynomial& z_t, double spacing, int samples, double refineAbove) {
    if (!from) {
      return collocateHorizontal(feet, zmp, z_t, robot, options.collocation, spacing, samples, options.zmpEnds,
                                 refineAbove, scenario.torsoLean);
    }
    return collocateHorizontalFrom(from->rmt, collocationKnots(feet, spacing), feet, zmp, z_t, robot,
                                   options.collocation, samples, refineAbove, scenario.torsoLean, options.zmpEnds);
  };
  start = Clock::now();
  // The provisional run only feeds Stage 3.2: no residual.
  const HorizontalMotion provisional =
      stage4(z_des, options.provisionalSpacing, 0, std::numeric_limits<double>::infinity());
  times.provisionalCollocation = secondsSince(start);

  start = Clock::now();
  TorsoHeight height =
      planTorsoHeightWithinLimits(feet, provisional, z_des, robot, options.controlPointSpacing, scenario.torsoLean,
                                  options.vertical, from ? std::optional<BoundaryTriple>(from->z_t) : std::nullopt);
  times.torsoHeightLimits = secondsSince(start);
  requireReachableHeights(height, feet);

  start = Clock::now();
  HorizontalMotion horizontal =
      stage4(height.z_t, options.collocationSpacing, options.residualSamples, options.refineAbove);
  shiftZmpAtBoundaries(zmp, horizontal.zmpStartShift, horizontal.zmpEndShift, from != nullptr);
  times.collocation = secondsSince(start);

  // Stage 5: r_CoM = (m_t r_t + m_F (r_F,right + r_F,left)) / m, exactly, as piecewise polynomials.
  start = Clock::now();
  const double m = robot.totalMass(), wt = robot.torsoMass / m, wf = robot.footMass / m;
  std::array<PiecewisePolynomial, 3> com{
      linearCombination({wt, wf, wf}, {&horizontal.x_t, &feet.left.x, &feet.right.x}),
      linearCombination({wt, wf, wf}, {&horizontal.y_t, &feet.left.y, &feet.right.y}),
      linearCombination({wt, wf, wf}, {&height.z_t, &feet.left.z, &feet.right.z})};
  times.com = secondsSince(start);

  return WalkingPattern(std::move(feet), std::move(zmp), std::move(height), std::move(horizontal), std::move(com),
                        times, scenario.torsoLean);
}

}  // namespace detail

WalkingPattern planWalkingPattern(const Scenario& scenario, const RobotParameters& robot,
                                  const PlannerOptions& options) {
  return detail::planStages(scenario, robot, options, nullptr);
}

}  // namespace wpg::planner
