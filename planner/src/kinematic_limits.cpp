#include "wpg/planner/kinematic_limits.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include "wpg/error.h"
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

/// The hip's bounds on xi = sin(gamma) for a torso inclination phi_t in the leg's plane:
/// phi_H = -gamma - phi_t in [hip.min, hip.max]  <=>  gamma in [-phi_t - max, -phi_t - min].
struct HipBounds {
  HipBounds(const LegModel& model, double phi_t)
      : possible(-phi_t - model.hip.max <= M_PI_2 && -phi_t - model.hip.min >= -M_PI_2),
        xiMin(std::sin(std::clamp(-phi_t - model.hip.max, -M_PI_2, M_PI_2))),
        xiMax(std::sin(std::clamp(-phi_t - model.hip.min, -M_PI_2, M_PI_2))) {}
  bool possible;
  double xiMin, xiMax;
};

/// What depends on the leg model only, once per plan: sin and cos of the knee's and the ankle's
/// limits, a = l5 / l6, the knee bounds' amplitude and phase (below) and the hip's bounds for an
/// upright torso.
struct LimitTrig {
  explicit LimitTrig(const LegModel& model)
      : sinKneeMin(std::sin(model.knee.min)),
        cosKneeMin(std::cos(model.knee.min)),
        sinKneeMax(std::sin(model.knee.max)),
        cosKneeMax(std::cos(model.knee.max)),
        sinAnkleMin(std::sin(model.ankle.min)),
        cosAnkleMin(std::cos(model.ankle.min)),
        sinAnkleMax(std::sin(model.ankle.max)),
        cosAnkleMax(std::cos(model.ankle.max)),
        a(model.l[4] / model.l[5]),
        kneeR{std::hypot(a + cosKneeMin, sinKneeMin), std::hypot(a + cosKneeMax, sinKneeMax)},
        kneeDelta{std::atan2(sinKneeMin, a + cosKneeMin), std::atan2(sinKneeMax, a + cosKneeMax)},
        upright(model, 0.0) {}
  double sinKneeMin, cosKneeMin, sinKneeMax, cosKneeMax;
  double sinAnkleMin, cosAnkleMin, sinAnkleMax, cosAnkleMax;
  double a;
  double kneeR[2], kneeDelta[2];  ///< [min, max]
  HipBounds upright;
};

/// sin and cos of a leg's fixed angles: phi_F, alpha = phi_F - phi_T and phi_t.
struct LegAngles {
  explicit LegAngles(const SagittalLeg& leg)
      : LegAngles(std::sin(leg.phi_F), std::cos(leg.phi_F), std::sin(leg.phi_F - leg.phi_T),
                  std::cos(leg.phi_F - leg.phi_T), std::sin(leg.phi_t), std::cos(leg.phi_t)) {}
  LegAngles(double sinF, double cosF, double sinAlpha, double cosAlpha, double sinT, double cosT)
      : sinF(sinF), cosF(cosF), sinAlpha(sinAlpha), cosAlpha(cosAlpha), sinT(sinT), cosT(cosT) {}
  double sinF, cosF, sinAlpha, cosAlpha, sinT, cosT;
};

/// One leg's eqs. (1)-(3) as functions of beta = alpha - phi_A given by (beta, sin beta, cos beta),
/// with the limits as bounds on xi = sin(gamma) (no asin):
///   xi(beta) = c0 + a sin(beta), a = l5 / l6,   z_t(beta) = z_A + l5 cos(beta) + l6 sqrt(1 - xi^2) + l7 cos(phi_t).
class LegEquations {
 public:
  LegEquations(const SagittalLeg& leg, const LegAngles& angles, const LegModel& model, const LimitTrig& trig)
      : model_(model), trig_(trig), hip_(leg.phi_t == 0.0 ? trig.upright : HipBounds(model, leg.phi_t)) {
    const auto& l = model.l;
    alpha_ = leg.phi_F - leg.phi_T;
    sinAlpha_ = angles.sinAlpha;
    cosAlpha_ = angles.cosAlpha;
    const double sinF = angles.sinF, cosF = angles.cosF;
    const double x_A = leg.x_F + l[0] * sinF - l[1] * cosF - l[2] * cosAlpha_ + l[3] * sinAlpha_;
    z_A_ = leg.z_F + l[0] * cosF + l[1] * sinF + l[2] * sinAlpha_ + l[3] * cosAlpha_;
    a_ = trig.a;
    c0_ = (x_A - leg.x_t) / l[5] + l[6] / l[5] * angles.sinT;
    torsoTop_ = l[6] * angles.cosT;
  }

  /// How far beta is inside all limits: the least of the margins of the reach (1 - |xi|), of the
  /// knee and the hip (in xi) and of the knee's branch conditions (in rad); >= 0 exactly where the
  /// pose is within every limit.
  double margin(double beta, double s, double c) const {
    if (!hip_.possible) return -1.0;
    const double xi = c0_ + a_ * s;
    const double lower = model_.knee.min - beta, upper = model_.knee.max - beta;
    double m = std::min({1.0 - std::abs(xi), M_PI_2 - lower, upper + M_PI_2, xi - hip_.xiMin, hip_.xiMax - xi});
    // Knee: phi_K = beta + gamma in [min, max]  <=>  xi = sin(gamma) in [sin(min - beta), sin(max - beta)].
    if (lower > -M_PI_2) m = std::min(m, xi - (trig_.sinKneeMin * c - trig_.cosKneeMin * s));
    if (upper < M_PI_2) m = std::min(m, (trig_.sinKneeMax * c - trig_.cosKneeMax * s) - xi);
    return m;
  }

  double height(double s, double c) const {
    const double xi = c0_ + a_ * s;
    return z_A_ + model_.l[4] * c + model_.l[5] * std::sqrt(std::max(0.0, 1.0 - xi * xi)) + torsoTop_;
  }

  double alpha() const { return alpha_; }
  double sinAlpha() const { return sinAlpha_; }
  double cosAlpha() const { return cosAlpha_; }
  double a() const { return a_; }
  double c0() const { return c0_; }
  double xiHipMin() const { return hip_.xiMin; }
  double xiHipMax() const { return hip_.xiMax; }

 private:
  const LegModel& model_;
  const LimitTrig& trig_;
  HipBounds hip_;
  double alpha_, sinAlpha_, cosAlpha_, z_A_, a_, c0_, torsoTop_;
};

/// The extrema of z_t over the feasible ankle angles, from their candidates.
class Extrema {
 public:
  Extrema(const LegEquations& leg, const LegModel& model) : leg_(leg), model_(model) {}

  /// Candidate beta (sin s, cos c): kept if its phi_A = alpha - beta, moved by whole turns, lies
  /// in the ankle range and the pose is within every limit (to 1e-12: the boundary points are
  /// roots of a limit).
  void offer(double beta, double s, double c) {
    double phi_A = leg_.alpha() - beta;
    // phi_A += 2 pi ceil(turns); the ceiling is 0 or 1 for the candidates of a real leg.
    const double turns = (model_.ankle.min - phi_A) / (2.0 * M_PI) - 1e-12;
    if (turns > 0.0 && turns <= 1.0) {
      phi_A += 2.0 * M_PI;
    } else if (!(turns <= 0.0 && turns > -1.0)) {
      phi_A += 2.0 * M_PI * std::ceil(turns);
    }
    if (phi_A > model_.ankle.max + 1e-12) return;
    phi_A = std::clamp(phi_A, model_.ankle.min, model_.ankle.max);
    if (!(leg_.margin(leg_.alpha() - phi_A, s, c) >= -1e-12)) return;
    const double z = leg_.height(s, c);
    if (!limits.feasible || z > limits.zMax) limits.zMax = z, limits.phi_AAtMax = phi_A, sineAtMax_ = s;
    if (!limits.feasible || z < limits.zMin) limits.zMin = z, limits.phi_AAtMin = phi_A, sineAtMin_ = s;
    limits.feasible = true;
  }

  /// Both beta with sin(beta) = v, if |v| <= 1.
  void offerSine(double v) {
    if (!(std::abs(v) <= 1.0)) return;
    const double beta = std::asin(v), c = std::sqrt(1.0 - v * v);
    offer(beta, v, c);
    offer(M_PI - beta, v, -c);
  }

  /// Both beta = delta + theta with R sin(theta) = w, (sin, cos)(delta) = (sd, cd).
  void offerShiftedSine(double w, double R, double delta, double sd, double cd) {
    const double v = w / R;
    if (!(std::abs(v) <= 1.0)) return;
    const double theta = std::asin(v), ct = std::sqrt(1.0 - v * v);
    offer(delta + theta, sd * ct + cd * v, cd * ct - sd * v);
    offer(delta + M_PI - theta, -sd * ct + cd * v, -cd * ct - sd * v);
  }

  /// The extrema's z_t from their phi_A by legPoseFromAnkle where the leg is within 1e-6 of its
  /// reach (|xi| = 1): there z_t has an infinite slope, and two roundings of xi = 1 - delta give z_t
  /// 1e-8 m apart. A winner whose pose lies just outside a limit moves inwards by the least of
  /// 1e-13, 1e-11, 1e-9 rad that puts it inside.
  HeightLimits finish(const SagittalLeg& sagittal) {
    if (!limits.feasible) return limits;
    const auto nearReach = [&](double s) { return 1.0 - std::abs(leg_.c0() + leg_.a() * s) < 1e-6; };
    const bool check[2] = {nearReach(sineAtMax_), nearReach(sineAtMin_)};
    int which = -1;
    auto within = [&](const LegPose& p) {
      return p.reachable && p.phi_K >= model_.knee.min && p.phi_K <= model_.knee.max && p.phi_H >= model_.hip.min &&
             p.phi_H <= model_.hip.max;
    };
    for (auto [phi_A, z] : {std::pair{&limits.phi_AAtMax, &limits.zMax}, std::pair{&limits.phi_AAtMin, &limits.zMin}}) {
      if (!check[++which]) continue;
      for (double step = 0.0; step <= 1e-9; step = step == 0.0 ? 1e-13 : 100.0 * step) {
        bool placed = false;
        for (double sign : {1.0, -1.0}) {
          const double phi = std::clamp(*phi_A + sign * step, model_.ankle.min, model_.ankle.max);
          const LegPose p = legPoseFromAnkle(sagittal, model_, phi);
          if (within(p)) {
            *phi_A = phi, *z = p.z_t, placed = true;
            break;
          }
        }
        if (placed) break;
      }
    }
    return limits;
  }

  HeightLimits limits;

 private:
  const LegEquations& leg_;
  const LegModel& model_;
  double sineAtMax_ = 0.0, sineAtMin_ = 0.0;  ///< sin(beta) of the extrema
};

}  // namespace

namespace {

HeightLimits heightLimits(const SagittalLeg& leg, const LegAngles& angles, const LegModel& model,
                          const LimitTrig& trig) {
  const LegEquations e(leg, angles, model, trig);
  Extrema x(e, model);
  // z_t is smooth inside the feasible set; dz/dbeta = 0 where sin(beta + gamma) = 0: the stretched
  // knee, xi = -sin(beta) (phi_K = 0), or xi = sin(beta) (phi_K = +-pi). Every other extremum is at
  // the boundary of the feasible set: an end of the ankle range, or a root of one limit.
  const double a = e.a(), c0 = e.c0();
  x.offerSine(-c0 / (1.0 + a));
  if (std::abs(1.0 - a) > 1e-12) x.offerSine(c0 / (1.0 - a));
  for (int end = 0; end < 2; ++end) {  // beta = alpha - phi_A
    const double phi_A = end == 0 ? model.ankle.min : model.ankle.max;
    const double sp = end == 0 ? trig.sinAnkleMin : trig.sinAnkleMax,
                 cp = end == 0 ? trig.cosAnkleMin : trig.cosAnkleMax;
    x.offer(e.alpha() - phi_A, e.sinAlpha() * cp - e.cosAlpha() * sp, e.cosAlpha() * cp + e.sinAlpha() * sp);
  }
  // Reach |xi| = 1 and the hip's bounds on xi: c0 + a sin(beta) = xi.
  for (double xi : {-1.0, 1.0, e.xiHipMin(), e.xiHipMax()}) x.offerSine((xi - c0) / a);
  for (int limit = 0; limit < 2; ++limit) {
    const double k = limit == 0 ? model.knee.min : model.knee.max;
    // The knee's bound xi = sin(k - beta): (a + cos k) sin(beta) - sin(k) cos(beta) = -c0,
    // i.e. R sin(beta - delta) = -c0 with R cos(delta) = a + cos k, R sin(delta) = sin k.
    const double sk = limit == 0 ? trig.sinKneeMin : trig.sinKneeMax,
                 ck = limit == 0 ? trig.cosKneeMin : trig.cosKneeMax;
    const double R = trig.kneeR[limit];
    if (R > 1e-12) x.offerShiftedSine(-c0, R, trig.kneeDelta[limit], sk / R, (a + ck) / R);
    // Its branch conditions, k - beta = +-pi/2.
    x.offer(k - M_PI_2, -ck, sk);
    x.offer(k + M_PI_2, ck, -sk);
  }
  return x.finish(leg);
}

}  // namespace

HeightLimits torsoHeightLimits(const SagittalLeg& leg, const LegModel& model) {
  return heightLimits(leg, LegAngles(leg), model, LimitTrig(model));
}

namespace {

HeightLimits stretchedKnee(const SagittalLeg& leg, const LegAngles& angles, const LegModel& model,
                           const LimitTrig& trig) {
  const LegEquations e(leg, angles, model, trig);
  HeightLimits limits;
  const double s = -e.c0() / (1.0 + e.a());  // sin(beta)
  if (!(std::abs(s) <= 1.0)) return limits;
  const double beta = std::asin(s);
  limits.feasible = true;
  limits.zMax = e.height(s, std::sqrt(1.0 - s * s));
  limits.phi_AAtMax = e.alpha() - beta;
  limits.zMin = -std::numeric_limits<double>::infinity();
  limits.phi_AAtMin = limits.phi_AAtMax;
  return limits;
}

}  // namespace

HeightLimits stretchedKneeLimits(const SagittalLeg& leg, const LegModel& model) {
  return stretchedKnee(leg, LegAngles(leg), model, LimitTrig(model));
}

namespace {

/// A foot's state at one instant.
struct FootState {
  double x, y, z, yaw, phi_F, phi_T;
};

/// sin and cos of a foot's yaw, heel-segment pitch alpha = phi_F - phi_T and phi_F.
struct FootTrig {
  explicit FootTrig(const FootState& foot)
      : ux(std::cos(foot.yaw)),
        uy(std::sin(foot.yaw)),
        ca(std::cos(foot.phi_F - foot.phi_T)),
        sa(std::sin(foot.phi_F - foot.phi_T)),
        cf(std::cos(foot.phi_F)),
        sf(std::sin(foot.phi_F)) {}
  double ux, uy, ca, sa, cf, sf;
};

SagittalLeg sagittalLegOf(const FootState& foot, const FootTrig& trig, double x_t, double y_t,
                          const RobotParameters& robot, const Eigen::Vector3d& torsoAxis) {
  const double ux = trig.ux, uy = trig.uy, ca = trig.ca, sa = trig.sa, cf = trig.cf, sf = trig.sf;
  const FootGeometry& f = robot.foot;
  // Toe tip = reference + heel segment to the toe joint + toe segment to its tip (on the sole),
  // each a sagittal vector (x, z) pitched about the foot's y axis: (x cos + z sin, -x sin + z cos).
  const double hx = f.heelLength - 0.5 * f.length, hz = robot.leg.l[0], tx = f.toeLength(), tz = -robot.leg.l[0];
  const double tipX = hx * ca + hz * sa + tx * cf + tz * sf, tipZ = -hx * sa + hz * ca - tx * sf + tz * cf;
  SagittalLeg leg;
  leg.x_F = foot.x * ux + foot.y * uy + tipX;
  leg.z_F = foot.z + tipZ;
  leg.phi_F = foot.phi_F;
  leg.phi_T = foot.phi_T;
  const double inPlane = torsoAxis.x() * ux + torsoAxis.y() * uy;
  leg.phi_t = inPlane == 0.0 && torsoAxis.z() > 0.0 ? 0.0 : std::atan2(inPlane, torsoAxis.z());
  leg.x_t = x_t * ux + y_t * uy;
  return leg;
}

/// A foot's splines read along increasing times, with the sines and cosines of its angles (kept
/// while they do not change: a standing foot).
class FootReader {
 public:
  explicit FootReader(const FootTrajectory& f)
      : x_(f.x), y_(f.y), z_(f.z), yaw_(f.yaw), phi_F_(f.phi_F), phi_T_(f.phi_T), trig_(last_) {}
  const FootState& at(double t) {
    state_ = {x_.evaluate(t), y_.evaluate(t), z_.evaluate(t), yaw_.evaluate(t), phi_F_.evaluate(t), phi_T_.evaluate(t)};
    if (state_.yaw != last_.yaw || state_.phi_F != last_.phi_F || state_.phi_T != last_.phi_T) {
      last_ = state_;
      trig_ = FootTrig(last_);
    }
    return state_;
  }
  const FootTrig& trig() const { return trig_; }

 private:
  MonotoneEvaluator x_, y_, z_, yaw_, phi_F_, phi_T_;
  FootState state_{}, last_{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  FootTrig trig_;
};

}  // namespace

namespace {

/// The band a control point k must stay in: [z_t,min + safety, z_t,max - safety]; where the limits
/// come closer than twice the safety, between the limits themselves; where they cross, between
/// them [m] (-inf, inf where a limit is not finite).
std::pair<double, double> bandOf(const TorsoHeight& h, std::size_t k, double safety) {
  const double a = h.zMin[k] + safety, b = h.zMax[k] - safety;
  if (!std::isfinite(a) || !std::isfinite(b))
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  if (a <= b) return {a, b};
  return {std::min(h.zMin[k], h.zMax[k]), std::max(h.zMin[k], h.zMax[k])};
}

/// Limits the change of h.controlValues between neighbours to maxChange [m] keeping the ends, each
/// point within its band (bandOf), narrowed by a forward and a backward pass to the values from which the
/// neighbours' bands can be reached (so that a drop of the limits is anticipated). Where no value
/// fits, the change limit wins (the violation is reported by planViolations).
void limitChangeWithinBands(TorsoHeight& h, double safety, double maxChange) {
  std::vector<double>& v = h.controlValues;
  const std::size_t n = v.size() - 1;
  std::vector<double> lo(n + 1), hi(n + 1);
  for (std::size_t k = 0; k <= n; ++k) std::tie(lo[k], hi[k]) = bandOf(h, k, safety);
  lo[0] = hi[0] = v[0], lo[n] = hi[n] = v[n];
  for (std::size_t k = 1; k <= n; ++k) {
    lo[k] = std::max(lo[k], lo[k - 1] - maxChange), hi[k] = std::min(hi[k], hi[k - 1] + maxChange);
  }
  for (std::size_t k = n; k-- > 0;) {
    lo[k] = std::max(lo[k], lo[k + 1] - maxChange), hi[k] = std::min(hi[k], hi[k + 1] + maxChange);
  }
  for (std::size_t k = 1; k < n; ++k) {
    double low = v[k - 1] - maxChange, high = v[k - 1] + maxChange;
    if (lo[k] <= hi[k] && std::max(low, lo[k]) <= std::min(high, hi[k]))
      low = std::max(low, lo[k]), high = std::min(high, hi[k]);
    v[k] = std::clamp(v[k], low, high);
  }
  v[n] = std::clamp(v[n], v[n - 1] - maxChange, v[n - 1] + maxChange);
}

/// The torso's vertical acceleration the control points may ask for, a share of g: their second
/// differences, and the change of those between neighbours, stay below kMaxBendAcceleration g dt^2.
constexpr double kMaxBendAcceleration = 0.3;

/// One sweep of projections of h.controlValues onto the slabs |sum_j c_j z_k+j| <= limit, k from
/// held - 1 on: each violated one moves its free points (from `held` on, the end held) along c by
/// the excess, then back into their bands (bandOf). The largest excess met [m].
template <std::size_t W>
double projectOntoSlabs(TorsoHeight& h, const std::array<double, W>& c, double limit, double safety, std::size_t held) {
  std::vector<double>& v = h.controlValues;
  const std::size_t n = v.size() - 1;
  const auto free = [&](std::size_t i) { return i >= held && i != n; };
  double worst = 0.0;
  for (std::size_t k = held - 1; k + W <= n + 1; ++k) {
    double value = 0.0;
    for (std::size_t j = 0; j < W; ++j) value += c[j] * v[k + j];
    if (std::abs(value) <= limit) continue;
    worst = std::max(worst, std::abs(value) - limit);
    double norm = 0.0;
    for (std::size_t j = 0; j < W; ++j) norm += free(k + j) ? c[j] * c[j] : 0.0;
    if (norm == 0.0) continue;
    const double excess = value - std::copysign(limit, value);
    for (std::size_t j = 0; j < W; ++j) {
      const std::size_t i = k + j;
      if (!free(i)) continue;
      v[i] -= excess * c[j] / norm;
      const auto [lo, hi] = bandOf(h, i, safety);
      v[i] = std::clamp(v[i], lo, hi);
    }
  }
  return worst;
}

/// Limits the bends of h.controlValues (second differences |z_k-1 - 2 z_k + z_k+1|) and the bends'
/// changes (third differences) to maxBend [m], so that the interpolating quintic does not ring,
/// keeping each point within its band (bandOf) and the change between neighbours within maxChange:
/// cyclic projections onto each constraint's slab (along (1, -2, 1), (-1, 3, -3, 1), (-1, 1)) and
/// the bands, until nothing exceeds its limit by 0.1 mm or after 100 sweeps; the bands win where
/// all cannot hold. The first `held` (>= 1) points and the end stay.
void limitBendWithinBands(TorsoHeight& h, double safety, double maxBend, double maxChange, std::size_t held) {
  for (int sweep = 0; sweep < 100; ++sweep) {
    const double bends = projectOntoSlabs<3>(h, {1.0, -2.0, 1.0}, maxBend, safety, held);
    const double jolts = projectOntoSlabs<4>(h, {-1.0, 3.0, -3.0, 1.0}, maxBend, safety, held);
    const double changes = projectOntoSlabs<2>(h, {-1.0, 1.0}, maxChange, safety, held);
    if (std::max({bends, jolts, changes}) < 1e-4) break;
  }
}

}  // namespace

SagittalLeg sagittalLeg(const FootTrajectory& foot, double t, double x_t, double y_t, const RobotParameters& robot,
                        const Eigen::Vector3d& torsoAxis) {
  const FootState state{foot.x.evaluate(t),   foot.y.evaluate(t),     foot.z.evaluate(t),
                        foot.yaw.evaluate(t), foot.phi_F.evaluate(t), foot.phi_T.evaluate(t)};
  return sagittalLegOf(state, FootTrig(state), x_t, y_t, robot, torsoAxis);
}

TorsoHeight planTorsoHeightWithinLimits(const FootMotion& feet, const HorizontalMotion& provisional,
                                        const PiecewisePolynomial& z_t_des, const RobotParameters& robot, double dt,
                                        const TorsoLean& lean, VerticalBounds bounds,
                                        const std::optional<BoundaryTriple>& start) {
  if (start && !(std::isfinite(start->value) && std::isfinite(start->derivative) && std::isfinite(start->second))) {
    throw InvalidArgumentError("planTorsoHeightWithinLimits: the start state is not finite");
  }
  if (!(dt > 0.0)) throw InvalidArgumentError("planTorsoHeightWithinLimits: dt must be > 0 s");
  const double T = feet.endTime;
  const auto count = static_cast<std::size_t>(std::max(2.0, std::round(T / dt)));
  TorsoHeight result;
  const double inf = std::numeric_limits<double>::infinity();
  MonotoneEvaluator xt(provisional.x_t), yt(provisional.y_t), desired(z_t_des);
  FootReader left(feet.left), right(feet.right);
  const LimitTrig trig(robot.leg);
  for (std::size_t k = 0; k <= count; ++k) {
    const double t = k == count ? T : T * k / count;
    result.controlTimes.push_back(t);
    const double x_t = xt.evaluate(t), y_t = yt.evaluate(t);
    double zMin = -inf, zMax = inf;
    const Eigen::Vector3d axis =
        lean.upright() ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(torsoRotation(feet, lean, t).R.col(2));
    for (FootReader* foot : {&left, &right}) {
      const FootState& state = foot->at(t);
      const FootTrig& f = foot->trig();
      const SagittalLeg leg = sagittalLegOf(state, f, x_t, y_t, robot, axis);
      // alpha and phi_F as in sagittalLegOf; phi_t = 0 for an upright torso.
      const LegAngles angles = leg.phi_t == 0.0 ? LegAngles(f.sf, f.cf, f.sa, f.ca, 0.0, 1.0) : LegAngles(leg);
      const HeightLimits limits = bounds == VerticalBounds::kLimits ? heightLimits(leg, angles, robot.leg, trig)
                                                                    : stretchedKnee(leg, angles, robot.leg, trig);
      zMin = std::max(zMin, limits.feasible ? limits.zMin : inf);
      zMax = std::min(zMax, limits.feasible ? limits.zMax : -inf);
    }
    result.zMin.push_back(zMin);
    result.zMax.push_back(zMax);
    const double zDesired = desired.evaluate(t);
    const double lo = zMin + robot.torsoHeightSafety, hi = zMax - robot.torsoHeightSafety;
    const bool overlap = !(lo <= hi);
    result.overlapping.push_back(overlap);
    double value = zDesired;
    if (!overlap) {
      value = std::clamp(zDesired, lo, hi);
    } else if (std::isfinite(zMin) && std::isfinite(zMax)) {
      value = 0.5 * (zMin + zMax);  // closest to both limits
    }
    result.controlValues.push_back(value);
  }
  // The start is the standing pose (or the given start state), the end the standing pose, each
  // within its limits (feet at different heights may not allow z_t,des there: a walk on from
  // standing with one foot on a platform); between them the
  // change between neighbours is limited so that the torso never needs to fall faster than under
  // gravity between control points, looking ahead to the limits (limitChangeWithinBands).
  const std::size_t n = result.controlValues.size() - 1;
  auto standing = [&](std::size_t k, double z) {
    return result.overlapping[k]
               ? z
               : std::clamp(z, result.zMin[k] + robot.torsoHeightSafety, result.zMax[k] - robot.torsoHeightSafety);
  };
  result.controlValues.front() = start ? start->value : standing(0, z_t_des.evaluate(0.0));
  result.controlValues.back() = standing(n, z_t_des.evaluate(T));
  limitChangeWithinBands(result, robot.torsoHeightSafety, 0.5 * robot.gravity * dt * dt);
  // After a moving start (a replan) the first 0.3 s keep their values: the start's z'' fixes the
  // bend there, and Stage 4 never splits the first knot interval after such a start.
  limitBendWithinBands(result, robot.torsoHeightSafety, kMaxBendAcceleration * robot.gravity * dt * dt,
                       0.5 * robot.gravity * dt * dt, start ? 4 : 1);
  result.z_t = interpolateQuintic(result.controlTimes, result.controlValues,
                                  start ? *start : BoundaryTriple{result.controlValues.front(), 0.0, 0.0},
                                  {result.controlValues.back(), 0.0, 0.0});
  return result;
}

}  // namespace wpg::planner
