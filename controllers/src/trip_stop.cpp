#include "wpg/controllers/trip_stop.h"

#include <algorithm>
#include <cmath>

#include "wpg/controllers/control_laws.h"
#include "wpg/error.h"

namespace wpg::controllers {
namespace {

/// The quintic with stationary ends, w(u) for u in [0, 1], and its first two derivatives in u.
struct Quintic {
  double w, dw, ddw;
};

constexpr double kRampTime = 0.05;  // [s] the descent's rate from 0 to lowerSpeed

Quintic quintic(double u) {
  if (u <= 0.0 || u >= 1.0) return {u <= 0.0 ? 0.0 : 1.0, 0.0, 0.0};
  return {u * u * u * (10.0 + u * (-15.0 + 6.0 * u)), 30.0 * u * u * (1.0 - u) * (1.0 - u),
          60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)};
}

planner::FootSample& footOf(planner::PatternSample& s, int f) { return f == 0 ? s.left : s.right; }
const planner::FootSample& footOf(const planner::PatternSample& s, int f) { return f == 0 ? s.left : s.right; }

}  // namespace

TripStop::TripStop(const TripParameters& parameters, double gravity) : p_(parameters), gravity_(gravity) {
  const bool positive = p_.force > 0.0 && p_.minSpeed > 0.0 && p_.liftTime > 0.0 && p_.overTime > 0.0 &&
                        p_.lowerSpeed > 0.0 && p_.shiftTime > 0.0 && gravity > 0.0;
  if (!positive || !(p_.time >= 0.0) || !(p_.retreat >= 0.0) || !(p_.lift >= 0.0)) {
    throw InvalidArgumentError(
        "TripStop: gravity, force, minSpeed, lowerSpeed and the times of the legs and the shift must be > 0; time, "
        "retreat, lift "
        ">= 0");
  }
}

bool TripStop::detect(const planner::PatternSample& planned, const EstimatedState& state, double dt) {
  if (!p_.enabled || trip_) return false;
  const int f = !planned.left.inContact ? 0 : !planned.right.inContact ? 1 : -1;
  bool blocked = false;
  if (f >= 0) {
    const Eigen::Vector2d v = footOf(planned, f).motion.velocity.head<2>();
    const Eigen::Vector3d& force = state.feet[f].wrench.force;
    const double against = v.norm() >= p_.minSpeed ? -force.head<2>().dot(v.normalized()) : 0.0;
    blocked = against > p_.force && against > std::abs(force.z());
    force_ = force.head<2>();
  }
  if (!blocked) {
    blocked_ = 0.0, foot_ = -1;
    return false;
  }
  if (foot_ != f) {  // the first blocked tick: where the foot's target was when it touched
    foot_ = f, blocked_ = 0.0;
    touched_ = footOf(planned, f).motion.position;
  }
  blocked_ += dt;
  return blocked_ >= p_.time - 1e-12;
}

void TripStop::begin(const planner::PatternSample& planned, const planner::FootSample& foothold) {
  if (foot_ < 0) throw InvalidArgumentError("TripStop::begin: no foot is blocked");
  const int f = foot_;
  at_ = planned;
  trip_ = Trip{planned.t, f, force_};
  const planner::FootSample& stance = footOf(at_, 1 - f);
  omega_ = std::sqrt(gravity_ / std::max(0.1, at_.com.position.z() - stance.motion.position.z()));
  c0_ = at_.com.position.head<2>();
  v0_ = at_.com.velocity.head<2>();
  xi_ = c0_ + v0_ / omega_;
  const Eigen::Vector3d& on = foothold.motion.position;
  Eigen::Vector3d back = touched_;
  back.head<2>() += p_.retreat * force_.normalized();
  back.z() = on.z() + p_.lift;
  path_ = {touched_, back, Eigen::Vector3d(on.x(), on.y(), back.z()), on};
  flat_ = Eigen::AngleAxisd(yawOf(foothold.orientation), Eigen::Vector3d::UnitZ());
  middle_ = 0.5 * (on.head<2>() + stance.motion.position.head<2>());
  // On the foothold's height when apex - v (t - T_0 - T_1 - kRampTime / 2) = z_on.
  touchdown_ = p_.liftTime + p_.overTime + 0.5 * kRampTime + (path_[2].z() - on.z()) / p_.lowerSpeed;
}

// The blocked foot tau [s] after the trip: two quintic legs (lift and back off, over), then down at
// lowerSpeed (reached with a quintic rate over kRampTime) until it is on its foothold's height.
planner::FootSample TripStop::swingFoot(double tau) const {
  planner::FootSample foot = footOf(at_, trip_->foot);
  const double T[2] = {p_.liftTime, p_.overTime};
  const int leg = tau <= T[0] ? 0 : 1;
  const double start = leg == 0 ? 0.0 : T[0];
  const Quintic w = quintic((tau - start) / T[leg]);
  const Eigen::Vector3d d = path_[leg + 1] - path_[leg];
  foot.motion = {path_[leg] + w.w * d, w.dw / T[leg] * d, w.ddw / (T[leg] * T[leg]) * d};
  const double down = tau - T[0] - T[1];
  if (down > 0.0) {  // z = apex - v W(u) for u = down / kRampTime < 1, W' = w; then at v
    const double u = down / kRampTime, v = p_.lowerSpeed;
    const double fall = u < 1.0 ? v * kRampTime * u * u * u * u * (2.5 + u * (-3.0 + u)) : v * (down - 0.5 * kRampTime);
    const Quintic r = quintic(u);
    foot.motion.position.z() = std::max(path_[2].z() - fall, path_[3].z());
    const bool on = foot.motion.position.z() <= path_[3].z();
    foot.motion.velocity.z() = on ? 0.0 : -v * r.w;
    foot.motion.acceleration.z() = on ? 0.0 : -v * r.dw / kRampTime;
  }
  const double up = leg == 0 ? w.w : 1.0;  // turned flat while it lifts
  foot.orientation = footOf(at_, trip_->foot).orientation.slerp(up, flat_);
  foot.phi_F *= 1.0 - up;
  foot.phi_T *= 1.0 - up;
  foot.inContact = tau >= touchdown_;
  return foot;
}

void TripStop::update(double t, const EstimatedState& state, double otherGround) {
  if (!trip_) throw InvalidArgumentError("TripStop::update: not stopped");
  const double tau = t - trip_->t;
  if (tau >= touchdown_ || tau <= p_.liftTime + p_.overTime || !state.feet[trip_->foot].contact) return;
  path_[3].z() = soleHeightFromOtherFoot(state, trip_->foot, otherGround);  // found: it stays there
  touchdown_ = tau;
}

double TripStop::restTime() const {
  if (!trip_) throw InvalidArgumentError("TripStop::restTime: not stopped");
  return trip_->t + touchdown_ + p_.shiftTime;
}

planner::PatternSample TripStop::sample(double t) const {
  if (!trip_) throw InvalidArgumentError("TripStop::sample: not stopped");
  const int f = trip_->foot;
  planner::PatternSample s = at_;
  s.t = t;
  const double tau = std::max(0.0, t - trip_->t), e = std::exp(-omega_ * tau);
  footOf(s, f) = swingFoot(tau);
  const bool down = footOf(s, f).inContact;
  Eigen::Vector2d c = c0_ + (v0_ / omega_) * (1.0 - e), cd = v0_ * e, cdd = -omega_ * v0_ * e, p = xi_;
  if (down) {
    const double T = p_.shiftTime;
    const Quintic w = quintic((tau - touchdown_) / T);
    const Eigen::Vector2d d = middle_ - xi_;
    c += w.w * d, cd += w.dw / T * d, cdd += w.ddw / (T * T) * d;
    p += (w.w - w.ddw / (T * T * omega_ * omega_)) * d;
    s.loadShare = f == 0 ? 0.5 * w.w : 1.0 - 0.5 * w.w;  // from the stance foot alone to half each
  }
  for (planner::PointMotion* m : {&s.com, &s.rmt}) {
    m->position.head<2>() += c - c0_;
    m->velocity << cd, 0.0;
    m->acceleration << cdd, 0.0;
  }
  s.zmp.head<2>() = p;
  s.torsoAngularVelocity.setZero();
  s.torsoAngularAcceleration.setZero();
  planner::FootSample& stance = footOf(s, 1 - f);
  stance.motion.velocity.setZero(), stance.motion.acceleration.setZero();
  s.doubleSupport = down;
  s.stance = (down ? f : 1 - f) == 0 ? planner::Side::kLeft : planner::Side::kRight;
  s.supportPolygon = nullptr;
  return s;
}

}  // namespace wpg::controllers
