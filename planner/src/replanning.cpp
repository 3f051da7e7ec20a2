#include "wpg/planner/replanning.h"

#include <algorithm>
#include <string>
#include <utility>

#include "pipeline.h"
#include "wpg/error.h"

namespace wpg::planner {
namespace {

constexpr double kAfter = 1e-9;  // [s]: the old ZMP's velocity just after t_r, a control point

BoundaryTriple tripleAt(const PiecewisePolynomial& f, double t) {
  return {f.evaluate(t), f.evaluate(t, 1), f.evaluate(t, 2)};
}

/// The scenario of the walk's remainder: `scenario` from step k on, starting from the footholds
/// the feet of `current` stand on at t_r, without a weight shift.
Scenario remainder(const WalkingPattern& current, const Scenario& scenario, std::size_t k, double t_r,
                   const std::optional<FootholdCorrection>& correction) {
  Scenario rest = scenario;
  rest.steps.assign(scenario.steps.begin() + static_cast<long>(k), scenario.steps.end());
  rest.initialDoubleSupport = 0.0;
  for (int side = 0; side < 2; ++side) {
    const FootTrajectory& foot = side == 0 ? current.feet().left : current.feet().right;
    FootPose& pose = side == 0 ? rest.startLeft : rest.startRight;
    pose.position = foot.position(t_r);
    pose.yaw = foot.yaw.evaluate(t_r);
  }
  if (correction) (correction->side == Side::kLeft ? rest.startLeft : rest.startRight).position.z() += correction->dz;
  return rest;
}

/// Entries of `old` before t_r and those of `rest` shifted by t_r.
template <class T>
std::vector<T> joined(const std::vector<double>& oldTimes, const std::vector<T>& old, const std::vector<T>& rest,
                      double t_r) {
  std::vector<T> out;
  for (std::size_t i = 0; i < old.size() && oldTimes[i] < t_r - PiecewisePolynomial::kDomainTolerance; ++i) {
    out.push_back(old[i]);
  }
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

std::vector<double> shiftedTimes(std::vector<double> times, double dt) {
  for (double& t : times) t += dt;
  return times;
}

PiecewisePolynomial splicedAt(const PiecewisePolynomial& before, const PiecewisePolynomial& rest, double t_r) {
  return spliced(before, shiftedInTime(rest, t_r), t_r);
}

FootMotion splicedFeet(const FootMotion& old, const FootMotion& rest, std::size_t k, double t_r) {
  FootMotion f;
  for (int side = 0; side < 2; ++side) {
    const FootTrajectory &a = side == 0 ? old.left : old.right, &b = side == 0 ? rest.left : rest.right;
    FootTrajectory& out = side == 0 ? f.left : f.right;
    out.x = splicedAt(a.x, b.x, t_r), out.y = splicedAt(a.y, b.y, t_r), out.z = splicedAt(a.z, b.z, t_r);
    out.yaw = splicedAt(a.yaw, b.yaw, t_r);
    out.phi_F = splicedAt(a.phi_F, b.phi_F, t_r), out.phi_T = splicedAt(a.phi_T, b.phi_T, t_r);
  }
  const auto held = static_cast<long>(k - old.firstStep);  // the old plan's boundaries before k
  f.firstStep = old.firstStep;
  f.stepTimes.assign(old.stepTimes.begin(), old.stepTimes.begin() + held);
  for (double t : rest.stepTimes) f.stepTimes.push_back(t + t_r);
  std::vector<double> phaseStarts;
  for (const SupportPhase& p : old.phases) phaseStarts.push_back(p.start);
  std::vector<SupportPhase> restPhases = rest.phases;
  for (SupportPhase& p : restPhases) {
    p.start += t_r, p.end += t_r;
    if (p.step >= 0) p.step += static_cast<int>(k);
  }
  f.phases = joined(phaseStarts, old.phases, restPhases, t_r);
  f.heuristics.assign(old.heuristics.begin(), old.heuristics.begin() + held);
  f.heuristics.insert(f.heuristics.end(), rest.heuristics.begin(), rest.heuristics.end());
  f.endTime = rest.endTime + t_r;
  for (const FootholdCorrection& c : old.corrections) {
    if (c.t < t_r - PiecewisePolynomial::kDomainTolerance) f.corrections.push_back(c);
  }
  return f;
}

ZmpPlan splicedZmp(const ZmpPlan& old, const ZmpPlan& rest, const FootMotion& oldFeet, double t_r) {
  ZmpPlan z;
  z.x = splicedAt(old.x, rest.x, t_r), z.y = splicedAt(old.y, rest.y, t_r), z.z = splicedAt(old.z, rest.z, t_r);
  z.controlTimes = joined(old.controlTimes, old.controlTimes, shiftedTimes(rest.controlTimes, t_r), t_r);
  z.controlPoints = joined(old.controlTimes, old.controlPoints, rest.controlPoints, t_r);
  std::vector<double> phaseStarts;
  for (const SupportPhase& p : oldFeet.phases) phaseStarts.push_back(p.start);
  z.supportPolygons = joined(phaseStarts, old.supportPolygons, rest.supportPolygons, t_r);
  return z;
}

TorsoHeight splicedHeight(const TorsoHeight& old, const TorsoHeight& rest, double t_r) {
  TorsoHeight h;
  h.z_t = splicedAt(old.z_t, rest.z_t, t_r);
  h.controlTimes = joined(old.controlTimes, old.controlTimes, shiftedTimes(rest.controlTimes, t_r), t_r);
  h.zMin = joined(old.controlTimes, old.zMin, rest.zMin, t_r);
  h.zMax = joined(old.controlTimes, old.zMax, rest.zMax, t_r);
  h.controlValues = joined(old.controlTimes, old.controlValues, rest.controlValues, t_r);
  h.overlapping = joined(old.controlTimes, old.overlapping, rest.overlapping, t_r);
  return h;
}

HorizontalMotion splicedHorizontal(const HorizontalMotion& old, const HorizontalMotion& rest, double t_r) {
  HorizontalMotion m = rest;
  m.x_t = splicedAt(old.x_t, rest.x_t, t_r);
  m.y_t = splicedAt(old.y_t, rest.y_t, t_r);
  m.knots = joined(old.knots, old.knots, shiftedTimes(rest.knots, t_r), t_r);
  m.zmpStartShift = old.zmpStartShift;
  return m;
}

}  // namespace

WalkingPattern replanWalkingPattern(const WalkingPattern& current, const Scenario& scenario, std::size_t k,
                                    const RobotParameters& robot, const PlannerOptions& options,
                                    const std::optional<FootholdCorrection>& correction) {
  const std::size_t n = current.feet().stepCount(), j = std::max<std::size_t>(current.feet().firstStep, 1);
  if (k < j || k >= n || k >= scenario.steps.size()) {
    throw InvalidArgumentError("replanWalkingPattern: step " + std::to_string(k) +
                               " is not a step boundary inside the plan (" + std::to_string(j) + " .. " +
                               std::to_string(n - 1) + ")");
  }
  if (!scenario.torsoLean.upright() || !current.torsoLean().upright()) {
    throw InvalidArgumentError("replanWalkingPattern: a leaning torso is not replanned yet");
  }
  const double t_r = current.feet().stepTime(k);
  detail::PlanStart from;  // in the remainder's own time, which starts at 0
  from.zmp = {current.zmp().position(t_r), current.zmp().velocity(t_r + kAfter)};
  from.z_t = tripleAt(current.torsoHeight().z_t, t_r);
  if (correction) {  // z_t rises at once by the foot's load share of dz, which the stabiliser gives back
    const double left = leftLoadShare(current.sample(t_r));
    from.z_t.value += (correction->side == Side::kLeft ? left : 1.0 - left) * correction->dz;
  }
  from.rmt.x = tripleAt(current.horizontal().x_t, t_r);
  from.rmt.y = tripleAt(current.horizontal().y_t, t_r);
  const WalkingPattern rest =
      detail::planStages(remainder(current, scenario, k, t_r, correction), robot, options, &from);

  std::array<PiecewisePolynomial, 3> com;
  for (int axis = 0; axis < 3; ++axis) com[axis] = splicedAt(current.com(axis), rest.com(axis), t_r);
  FootMotion feet = splicedFeet(current.feet(), rest.feet(), k, t_r);
  if (correction && correction->dz != 0.0) {
    feet.corrections.push_back(*correction);
    feet.corrections.back().t = t_r;
  }
  return WalkingPattern(std::move(feet), splicedZmp(current.zmp(), rest.zmp(), current.feet(), t_r),
                        splicedHeight(current.torsoHeight(), rest.torsoHeight(), t_r),
                        splicedHorizontal(current.horizontal(), rest.horizontal(), t_r), std::move(com),
                        rest.stageTimes(), current.torsoLean());
}

}  // namespace wpg::planner
