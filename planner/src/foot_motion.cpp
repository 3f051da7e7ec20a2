#include "wpg/planner/foot_motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "wpg/error.h"

namespace wpg::planner {

double maxFootRotation(double stepLength) {
  const double argument = 0.1 * stepLength;
  if (!(std::abs(argument) <= 1.0)) {
    throw InvalidArgumentError("maxFootRotation: step length " + std::to_string(stepLength) + " m is beyond 10 m");
  }
  return std::asin(argument);
}

double toeAngleForStepLength(double stepLength, double footLength) {
  const double length = std::abs(stepLength);
  if (length < 2.0 * footLength) return 0.0;
  return M_PI / 18.0 * (length - footLength) / (0.8 - footLength);
}

double toeAngleForStepUp(double heightChange) { return std::max(3.0 * heightChange, 0.0); }

double maxToeAngle(double stepLength, double heightChange, double footLength) {
  if (heightChange < 0.0) return 0.0;
  return toeAngleForStepLength(stepLength, footLength) + toeAngleForStepUp(heightChange);
}

TerrainAlongSwing terrainAlongSwing(const FootPose& from, const FootPose& to, const std::vector<TerrainBox>& terrain,
                                    const FootGeometry& foot) {
  const Eigen::Vector2d a = from.position.head<2>(), b = to.position.head<2>();
  const double length = (b - a).norm();
  const double heading = length > 1e-9 ? std::atan2(b.y() - a.y(), b.x() - a.x()) : from.yaw;
  const Eigen::Vector2d u(std::cos(heading), std::sin(heading)), n(-u.y(), u.x());
  // The swept sole as a rectangle along u: the larger half extents, along u and n, of the sole
  // turned to either foothold's yaw (the yaw turns while the foot travels).
  double alongU = 0.0, alongN = 0.0;
  for (double yaw : {from.yaw, to.yaw}) {
    const double c = std::abs(std::cos(yaw - heading)), s = std::abs(std::sin(yaw - heading));
    alongU = std::max(alongU, 0.5 * (c * foot.length + s * foot.width));
    alongN = std::max(alongN, 0.5 * (s * foot.length + c * foot.width));
  }
  const Eigen::Vector2d centre = 0.5 * (a + b);
  const double halfU = 0.5 * length + alongU, halfN = alongN;
  TerrainAlongSwing along;
  for (std::size_t i = 0; i < terrain.size(); ++i) {
    const TerrainBox& box = terrain[i];
    // Separating axes of the rectangle and the axis-aligned box: x, y, u, n.
    const Eigen::Vector2d d = box.center.head<2>() - centre, h = 0.5 * box.size.head<2>();
    const double reachX = halfU * std::abs(u.x()) + halfN * std::abs(n.x());
    const double reachY = halfU * std::abs(u.y()) + halfN * std::abs(n.y());
    const bool apart = std::abs(d.x()) > reachX + h.x() || std::abs(d.y()) > reachY + h.y() ||
                       std::abs(d.dot(u)) > halfU + h.x() * std::abs(u.x()) + h.y() * std::abs(u.y()) ||
                       std::abs(d.dot(n)) > halfN + h.x() * std::abs(n.x()) + h.y() * std::abs(n.y());
    if (apart) continue;
    along.highest = std::max(along.highest, box.top());
    along.boxes.push_back(i);
    // The rectangle inside the box's footprint: no edge of this box under the path.
    along.edge = along.edge || std::abs(d.x()) + reachX > h.x() || std::abs(d.y()) + reachY > h.y();
  }
  return along;
}

double footRotationCompensation(double maxRotation, double footLength) {
  return 0.5 * footLength * std::sin(std::abs(maxRotation));
}

double maxFootHeight(double zFrom, double zTo, double stepHeight, double compensation) {
  return std::max(zFrom, zTo) + stepHeight + compensation;
}

Eigen::Vector3d FootTrajectory::position(double t, int derivative) const {
  return {x.evaluate(t, derivative), y.evaluate(t, derivative), z.evaluate(t, derivative)};
}

Eigen::Quaterniond FootTrajectory::orientation(double t) const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw.evaluate(t), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(phi_F.evaluate(t) - phi_T.evaluate(t), Eigen::Vector3d::UnitY()));
}

namespace {

/// Control points (t_k, value_k) joined by stationary quintics: zero velocity and acceleration
/// at every control point, so the spline is C2. Consecutive equal times are not allowed.
class StationarySpline {
 public:
  explicit StationarySpline(std::size_t capacity = 0) { reserve(capacity); }
  void reserve(std::size_t n) {
    times_.reserve(n);
    values_.reserve(n);
  }
  void add(double t, double value) {
    if (!times_.empty() && !(t > times_.back())) {
      // Same instant: the later value must agree (the trajectory holds still).
      if (t == times_.back() && value == values_.back()) return;
      throw InvalidArgumentError("planFootMotion: control points out of order at t = " + std::to_string(t) + " s");
    }
    times_.push_back(t);
    values_.push_back(value);
  }
  PiecewisePolynomial build() const {
    std::vector<Polynomial> segments;
    for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
      segments.push_back(
          Polynomial::quinticHermite(times_[i + 1] - times_[i], values_[i], 0.0, 0.0, values_[i + 1], 0.0, 0.0));
    }
    return PiecewisePolynomial(times_, std::move(segments));
  }
  double lastTime() const { return times_.back(); }
  /// The spline at t, with unitStep the stationary quintic from 0 to 1 on [0, 1] (each segment is
  /// v_k + (v_k+1 - v_k) unitStep((t - t_k) / (t_k+1 - t_k))); the end values outside.
  double evaluate(double t, const Polynomial& unitStep) const {
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
    if (k == 0) return values_.front();
    if (k == times_.size()) return values_.back();
    const double s = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
    return values_[k - 1] + (values_[k] - values_[k - 1]) * unitStep.evaluate(s);
  }
  /// Adds the other spline's control points after this one's.
  void append(const StationarySpline& other) {
    for (std::size_t k = 0; k < other.times_.size(); ++k) add(other.times_[k], other.values_[k]);
  }
  double lastValue() const { return values_.back(); }

 private:
  std::vector<double> times_, values_;
};

struct FootSplines {
  StationarySpline x, y, z, yaw, phi_F, phi_T;

  void reserve(std::size_t n) {
    for (StationarySpline* s : {&x, &y, &z, &yaw, &phi_F, &phi_T}) s->reserve(n);
  }
  /// Holds the current values at time t (a control point equal to the last one).
  void hold(double t) {
    for (StationarySpline* s : {&x, &y, &z, &yaw, &phi_F, &phi_T}) s->add(t, s->lastValue());
  }
  FootTrajectory build() const { return {x.build(), y.build(), z.build(), yaw.build(), phi_F.build(), phi_T.build()}; }
};

/// yaw_to expressed within pi of yaw_from, so the foot turns the short way.
double unwrapNear(double yawFrom, double yawTo) { return yawFrom + std::remainder(yawTo - yawFrom, 2.0 * M_PI); }

/// How deep the sole's lowest point lies below the reference point (sole centre) of a foot whose
/// heel segment is pitched by phi_F - phi_T and toe segment by phi_F (R_y, positive: toes down) [m].
double soleDepth(double phi_F, double phi_T, const FootGeometry& foot) {
  const double heelPitch = phi_F - phi_T, joint = foot.heelLength - 0.5 * foot.length;
  const double heelEnd = -0.5 * foot.length * std::sin(heelPitch), toeJoint = joint * std::sin(heelPitch);
  return std::max({0.0, heelEnd, toeJoint, toeJoint + foot.toeLength() * std::sin(phi_F)});
}

constexpr double kEdgeClearance = 0.012;  // m: 1 cm over every edge, 2 mm for the sampling

/// One swing's vertical profile: the reference point's height and the sole's two angles.
struct SwingProfile {
  StationarySpline z{3}, phi_F{4}, phi_T{3};
};

/// The straight travel of a swing in the horizontal plane: from a to b and from yaw0 to yaw1, in
/// the window [start, end] with a stationary quintic time scaling.
struct Travel {
  Eigen::Vector2d a, b;
  double yaw0 = 0.0, yaw1 = 0.0, start = 0.0, end = 0.0;
  double cos0 = std::cos(yaw0), sin0 = std::sin(yaw0);  ///< of yaw0, kept while the yaw stays
};

/// The sole's axis-aligned bounding box at time t of the travel: its centre and half extents [m].
struct SoleBox {
  Eigen::Vector2d centre, half;
};
SoleBox soleBoxAt(const Travel& travel, const Polynomial& scaling, const FootGeometry& foot, double t) {
  const double f = scaling.evaluate(std::clamp((t - travel.start) / (travel.end - travel.start), 0.0, 1.0));
  double c = std::abs(travel.cos0), s = std::abs(travel.sin0);
  if (travel.yaw1 != travel.yaw0) {
    const double yaw = travel.yaw0 + f * (travel.yaw1 - travel.yaw0);
    c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  }
  return {travel.a + f * (travel.b - travel.a),
          Eigen::Vector2d(0.5 * (c * foot.length + s * foot.width), 0.5 * (s * foot.length + c * foot.width))};
}

/// The highest top under the sole's box where an edge is under it (the surface differs between
/// 5 x 3 points of the box), -inf where none is: a box that neither contains the sole's box nor
/// misses it is needed for an edge.
double topOverEdge(const SoleBox& sole, const std::vector<const TerrainBox*>& boxes) {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  const bool partly = std::any_of(boxes.begin(), boxes.end(), [&](const TerrainBox* box) {
    const Eigen::Vector2d d = (box->center.head<2>() - sole.centre).cwiseAbs(), h = 0.5 * box->size.head<2>();
    const bool misses = d.x() > h.x() + sole.half.x() || d.y() > h.y() + sole.half.y();
    const bool contains = d.x() + sole.half.x() <= h.x() && d.y() + sole.half.y() <= h.y();
    return !misses && !contains;
  });
  if (!partly) return kNone;
  double highest = kNone, lowest = std::numeric_limits<double>::infinity();
  for (double u : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    for (double w : {-1.0, 0.0, 1.0}) {
      const Eigen::Vector2d q = sole.centre + Eigen::Vector2d(u * sole.half.x(), w * sole.half.y());
      double surface = kNone;
      for (const TerrainBox* box : boxes) {
        const Eigen::Vector2d d = (box->center.head<2>() - q).cwiseAbs(), h = 0.5 * box->size.head<2>();
        if (d.x() <= h.x() && d.y() <= h.y()) surface = std::max(surface, box->top());
      }
      highest = std::max(highest, surface), lowest = std::min(lowest, surface);
    }
  }
  return highest > lowest + 1e-9 ? highest : kNone;
}

/// The parts of the travel (as fractions f of it, 0 to 1) where a box's edge can lie under the sole's
/// box: on some axis the distance between the centres is within the sole's largest half extent of
/// the box's half extent. topOverEdge is -inf everywhere else.
std::vector<std::pair<double, double>> edgeWindows(const Travel& travel, const std::vector<const TerrainBox*>& boxes,
                                                   const FootGeometry& foot) {
  // Half extents: exact while the yaw stays, else their bound 0.5 sqrt(L^2 + W^2).
  const double turning = 0.5 * std::hypot(foot.length, foot.width);
  const double c = std::abs(travel.cos0), s = std::abs(travel.sin0);
  const Eigen::Vector2d e = travel.yaw1 != travel.yaw0 ? Eigen::Vector2d(turning, turning)
                                                       : Eigen::Vector2d(0.5 * (c * foot.length + s * foot.width),
                                                                         0.5 * (s * foot.length + c * foot.width));
  const Eigen::Vector2d delta = travel.b - travel.a;
  constexpr double kPad = 1e-9;  // m
  std::vector<std::pair<double, double>> windows;
  for (const TerrainBox* box : boxes) {
    for (int k = 0; k < 2; ++k) {
      // The distance d(f) = alpha - f beta; the window is lo <= |d| <= hi.
      const double alpha = box->center(k) - travel.a(k), beta = delta(k);
      const double lo = 0.5 * box->size(k) - e(k) - kPad, hi = 0.5 * box->size(k) + e(k) + kPad;
      if (std::abs(beta) < 1e-12) {
        if (std::abs(alpha) >= lo && std::abs(alpha) <= hi) windows.emplace_back(0.0, 1.0);
        continue;
      }
      for (double sign : {1.0, -1.0}) {  // d = sign * [lo, hi]
        const double f0 = (alpha - sign * lo) / beta, f1 = (alpha - sign * hi) / beta;
        const double from = std::max(0.0, std::min(f0, f1)), to = std::min(1.0, std::max(f0, f1));
        if (from <= to) windows.emplace_back(from, to);
      }
    }
  }
  return windows;
}

/// Narrows the travel window until the sole clears every edge under it by kEdgeClearance (every
/// 5 ms of [liftOff, touchDown]): a failure before the peak starts the travel later, one after it
/// ends the travel earlier, by 2 % of the swing each time, down to a window of 20 % of the swing.
void clearEdges(Travel& travel, const SwingProfile& v, const std::vector<const TerrainBox*>& boxes,
                const FootGeometry& foot, double liftOff, double touchDown, double tPeak) {
  const Polynomial scaling = Polynomial::quinticHermite(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0);
  const auto lowestSole = [&](double t) {
    return v.z.evaluate(t, scaling) - soleDepth(v.phi_F.evaluate(t, scaling), v.phi_T.evaluate(t, scaling), foot);
  };
  // Before and after the travel the sole stands over its footholds: where no edge is under them
  // (the usual case), the samples there need no look.
  const bool homeClear = !std::isfinite(topOverEdge(soleBoxAt(travel, scaling, foot, liftOff), boxes));
  const bool targetClear = !std::isfinite(topOverEdge(soleBoxAt(travel, scaling, foot, touchDown), boxes));
  const std::vector<std::pair<double, double>> windows = edgeWindows(travel, boxes, foot);
  double highest = -std::numeric_limits<double>::infinity();  // a sole above it passes every edge
  for (const TerrainBox* box : boxes) highest = std::max(highest, box->top());
  const auto firstFailure = [&]() {
    for (double t = liftOff; t <= touchDown + 1e-9; t += 0.005) {
      if ((homeClear && t <= travel.start) || (targetClear && t >= travel.end)) continue;
      const double f = scaling.evaluate(std::clamp((t - travel.start) / (travel.end - travel.start), 0.0, 1.0));
      const auto inside = [f](const std::pair<double, double>& w) { return f >= w.first && f <= w.second; };
      if (std::none_of(windows.begin(), windows.end(), inside)) continue;
      const double lowest = lowestSole(t);
      if (lowest >= highest + kEdgeClearance) continue;
      const double top = topOverEdge(soleBoxAt(travel, scaling, foot, t), boxes);
      if (std::isfinite(top) && lowest < top + kEdgeClearance) return t;
    }
    return -1.0;
  };
  const double ss = touchDown - liftOff;
  while (travel.end - travel.start > 0.2 * ss) {
    const double failed = firstFailure();
    if (failed < 0.0) return;
    (failed < tPeak ? travel.start : travel.end) += (failed < tPeak ? 0.02 : -0.02) * ss;
  }
}

constexpr double kDoubleSupportShare = 0.2;  // DS = 0.2 T_step (paper)
constexpr double kEdgeRise = 0.01;           // m: smaller height changes count as flat

/// Toe-off: the heel segment turns up by phi_T,max about the toe joint; the reference point moves
/// from c to j + R_y(phi_T,max) (c - j) in the foot's sagittal plane. Where it is at lift-off [m].
Eigen::Vector3d liftOffPoint(const FootPose& from, double maxToeAngle, const RobotParameters& robot) {
  const Eigen::Vector2d toeJoint(robot.foot.heelLength - 0.5 * robot.foot.length, robot.leg.l[0]);
  const double c = std::cos(maxToeAngle), s = std::sin(maxToeAngle);
  const Eigen::Vector2d r = -toeJoint;  // reference point relative to the joint (x, z)
  const Eigen::Vector2d lifted = toeJoint + Eigen::Vector2d(c * r.x() + s * r.y(), -s * r.x() + c * r.y());
  return from.position + Eigen::Vector3d(std::cos(from.yaw) * lifted.x(), std::sin(from.yaw) * lifted.x(), lifted.y());
}

std::vector<const TerrainBox*> boxesOf(const TerrainAlongSwing& along, const std::vector<TerrainBox>& terrain) {
  std::vector<const TerrainBox*> boxes;
  for (std::size_t k : along.boxes) boxes.push_back(&terrain[k]);
  return boxes;
}

/// One step's swing, from `from` to `to`, in [tStart, tStart + T): appends its control points to
/// the swing foot's splines and returns the step's heuristics and its liftoff time.
std::pair<StepHeuristics, double> addSwing(FootSplines& sw, const FootPose& from, const FootPose& to, double tStart,
                                           double T, const Scenario& scenario, const RobotParameters& robot) {
  StepHeuristics h;
  h.stepLength = (to.position.head<2>() - from.position.head<2>()).norm();
  h.maxFootRotation = maxFootRotation(h.stepLength);
  const double rise = to.position.z() - from.position.z();
  h.maxToeAngle = maxToeAngle(h.stepLength, rise, robot.foot.length);
  // A box between the footholds higher than both is cleared as the higher foothold would be.
  const TerrainAlongSwing along = terrainAlongSwing(from, to, scenario.terrain, robot.foot);
  const double top = std::max({along.highest, from.position.z(), to.position.z()});
  const bool over = along.highest > std::max(from.position.z(), to.position.z()) + kEdgeRise;
  h.maxFootHeight = maxFootHeight(top, to.position.z(), scenario.stepHeight,
                                  footRotationCompensation(h.maxFootRotation, robot.foot.length));

  const double tLiftOff = tStart + kDoubleSupportShare * T, ss = (1.0 - kDoubleSupportShare) * T;
  const double tMid = tLiftOff + 0.5 * ss, tHeelStrike = tLiftOff + 0.75 * ss, tEnd = tStart + T;
  // Onto a higher foothold the foot rises first (peak at 40 % of SS, horizontal motion from
  // 25 %), onto a lower one it travels first (horizontal motion done at 75 %, peak at 60 %).
  // Otherwise the horizontal motion ends at 90 % and the foot comes down onto its foothold
  // vertically: a real foot that touches down early (a sagging leg, the heel first) then still
  // lands where planned instead of short. Over a box higher than both footholds it rises first
  // and travels first (25 % to 75 %). Where the path crosses an edge, the travel (and the turn)
  // is narrowed until the sole passes every edge under it 1 cm above (clearEdges).
  const double tPeak = over                ? tMid
                       : rise > kEdgeRise  ? tLiftOff + 0.4 * ss
                       : rise < -kEdgeRise ? tLiftOff + 0.6 * ss
                                           : tMid;
  double tTravelStart = rise > kEdgeRise || over ? tLiftOff + 0.25 * ss : tLiftOff;
  double tTravelEnd = rise < -kEdgeRise || over ? tLiftOff + 0.75 * ss : tLiftOff + 0.9 * ss;

  const Eigen::Vector3d liftOff = liftOffPoint(from, h.maxToeAngle, robot);

  // Toes up for a heel strike on an early contact, flat again when the foot starts its vertical
  // descent (90 % of SS): turning back only at touchdown would put the heel below the ground
  // before it (z and phi_F both approach their end values like (t_end - t)^3, phi_F on half the
  // time scale, and L_heel phi_F,max 8 > z_F,max for LOLA's steps).
  SwingProfile v;
  v.z.add(tLiftOff, liftOff.z()), v.z.add(tPeak, h.maxFootHeight), v.z.add(tEnd, to.position.z());
  v.phi_T.add(tLiftOff, -h.maxToeAngle), v.phi_T.add(tMid, 0.0), v.phi_T.add(tEnd, 0.0);
  v.phi_F.add(tLiftOff, 0.0), v.phi_F.add(tHeelStrike, -h.maxFootRotation);
  v.phi_F.add(tLiftOff + 0.9 * ss, 0.0), v.phi_F.add(tEnd, 0.0);
  double tTurnStart = tLiftOff, tTurnEnd = tEnd;
  if (along.edge) {
    Travel travel{liftOff.head<2>(), to.position.head<2>(), from.yaw, to.yaw, tTravelStart, tTravelEnd};
    clearEdges(travel, v, boxesOf(along, scenario.terrain), robot.foot, tLiftOff, tEnd, tPeak);
    tTravelStart = tTurnStart = travel.start, tTravelEnd = tTurnEnd = travel.end;
  }

  sw.hold(tStart);
  sw.x.add(tLiftOff, liftOff.x()), sw.y.add(tLiftOff, liftOff.y());
  sw.x.add(tTravelStart, liftOff.x()), sw.y.add(tTravelStart, liftOff.y());
  sw.x.add(tTravelEnd, to.position.x()), sw.y.add(tTravelEnd, to.position.y());
  sw.x.add(tEnd, to.position.x()), sw.y.add(tEnd, to.position.y());
  sw.z.append(v.z), sw.phi_T.append(v.phi_T), sw.phi_F.append(v.phi_F);
  sw.yaw.add(tTurnStart, from.yaw), sw.yaw.add(tTurnEnd, to.yaw), sw.yaw.add(tEnd, to.yaw);
  return {h, tLiftOff};
}

}  // namespace

double FootMotion::stepTime(std::size_t k) const {
  if (k < firstStep || k - firstStep >= stepTimes.size()) {
    throw InvalidArgumentError("FootMotion: step boundary " + std::to_string(k) + " is not held (the plan holds " +
                               std::to_string(firstStep) + " .. " + std::to_string(stepCount()) + ")");
  }
  return stepTimes[k - firstStep];
}

FootMotion planFootMotion(const Scenario& scenario, const RobotParameters& robot) {
  if (scenario.steps.empty()) throw InvalidArgumentError("planFootMotion: the scenario has no steps");
  if (!(scenario.finalDoubleSupport > 0.0)) {
    throw InvalidArgumentError("planFootMotion: the final double support must last > 0 s");
  }
  if (!(scenario.initialDoubleSupport >= 0.0 && std::isfinite(scenario.initialDoubleSupport))) {
    throw InvalidArgumentError("planFootMotion: the initial double support must last >= 0 s");
  }
  FootMotion motion;
  FootSplines splines[2];                                                   // [left, right]
  for (FootSplines& f : splines) f.reserve(6 * scenario.steps.size() + 2);  // at most 6 points per step
  FootPose pose[2] = {scenario.startLeft, scenario.startRight};
  // Both feet's yaw in one branch (within pi of each other), so that their mean is the torso's.
  pose[0].yaw = unwrapNear(pose[1].yaw, pose[0].yaw);
  for (int f = 0; f < 2; ++f) {
    splines[f].x.add(0.0, pose[f].position.x());
    splines[f].y.add(0.0, pose[f].position.y());
    splines[f].z.add(0.0, pose[f].position.z());
    splines[f].yaw.add(0.0, pose[f].yaw);
    splines[f].phi_F.add(0.0, 0.0);
    splines[f].phi_T.add(0.0, 0.0);
  }
  double t = 0.0;
  motion.stepTimes.push_back(t);
  for (std::size_t i = 0; i < scenario.steps.size(); ++i) {
    const Step& step = scenario.steps[i];
    if (!(step.duration > 0.0)) {
      throw InvalidArgumentError("planFootMotion: step " + std::to_string(i) + " has a duration <= 0 s");
    }
    const int swing = step.side == Side::kLeft ? 0 : 1;
    const Side stance = step.side == Side::kLeft ? Side::kRight : Side::kLeft;
    FootPose to = step.target;
    to.yaw = unwrapNear(pose[swing].yaw, to.yaw);
    // The first step's double support begins with the initial weight shift.
    const double shift = i == 0 ? scenario.initialDoubleSupport : 0.0, tEnd = t + shift + step.duration;
    const auto [h, tLiftOff] = addSwing(splines[swing], pose[swing], to, t + shift, step.duration, scenario, robot);
    motion.heuristics.push_back(h);
    motion.phases.push_back({t, tLiftOff, true, stance, static_cast<int>(i)});
    motion.phases.push_back({tLiftOff, tEnd, false, stance, static_cast<int>(i)});
    pose[swing] = to;
    t = tEnd;
    motion.stepTimes.push_back(t);
  }
  motion.endTime = t + scenario.finalDoubleSupport;
  const Side lastMoved = scenario.steps.back().side;
  motion.phases.push_back({t, motion.endTime, true, lastMoved, -1});
  for (FootSplines& f : splines) f.hold(motion.endTime);
  motion.left = splines[0].build();
  motion.right = splines[1].build();
  return motion;
}

}  // namespace wpg::planner
