#include "wpg/controllers/control_laws.h"

#include <algorithm>
#include <cmath>

namespace wpg::controllers {
namespace {

Eigen::Vector2d clampNorm(const Eigen::Vector2d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector2d(v * (limit / n)) : v;
}

}  // namespace

double yawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

Eigen::Vector2d torsoInclinationZmpShift(const Eigen::Quaterniond& torso, const Eigen::Quaterniond& planned,
                                         const Eigen::Vector3d& rate, const StabilizerParameters& k) {
  const Eigen::AngleAxisd tilt(torso * planned.conjugate());
  const Eigen::Vector3d e = tilt.angle() * tilt.axis();
  return clampNorm(
      k.torsoTiltGain * Eigen::Vector2d(e.y(), -e.x()) + k.torsoRateGain * Eigen::Vector2d(rate.y(), -rate.x()),
      k.maxZmpShift);
}

ZmpDistribution distributeZmp(const planner::PatternSample& sample, const std::array<Eigen::Vector2d, 2>& footOffset,
                              const Eigen::Vector2d& tiltShift, const planner::FootGeometry& geometry) {
  const planner::FootSample* planned[2] = {&sample.left, &sample.right};
  ZmpDistribution d;
  d.leftShare = planner::leftLoadShare(sample);
  const Eigen::Vector2d p = sample.zmp.head<2>() + tiltShift;
  d.zmp = p + d.leftShare * footOffset[0] + (1.0 - d.leftShare) * footOffset[1];
  const double a = 0.5 * geometry.length, b = 0.5 * geometry.width;
  for (int f = 0; f < 2; ++f) {
    // The sole is a rectangle about the reference point: clamp in the foot frame.
    const Eigen::Rotation2Dd R(yawOf(planned[f]->orientation));
    const Eigen::Vector2d centre = planned[f]->motion.position.head<2>();
    const Eigen::Vector2d local = R.inverse() * (p - centre);
    d.cop[f] = centre + R * Eigen::Vector2d(std::clamp(local.x(), -a, a), std::clamp(local.y(), -b, b)) + footOffset[f];
  }
  return d;
}

const Eigen::Vector2d& FootAdmittance::update(const Wrench& measured, const Eigen::Vector2d& cop, double soleHeight,
                                              bool loaded, double dt) {
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  if (loaded) {
    const Eigen::Vector3d arm(cop.x() - measured.point.x(), cop.y() - measured.point.y(),
                              soleHeight - measured.point.z());
    const Eigen::Vector3d desired = arm.cross(measured.force);
    u = gain_ * (measured.torque - desired).head<2>();
  }
  return rotation_.add(u, dt);
}

Eigen::Quaterniond FootAdmittance::apply(const Eigen::Quaterniond& orientation) const {
  const Eigen::Vector2d& r = rotation_.value();
  return Eigen::Quaterniond(Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY())) *
         orientation;
}

double ForceDifferenceControl::update(double leftForce, double rightForce, double leftShare, bool active, double dt) {
  double u = 0.0;
  if (active) {
    const double measured = leftForce - rightForce;
    const double desired = (2.0 * leftShare - 1.0) * (leftForce + rightForce);
    u = gain_ * (measured - desired);
  }
  return height_.add(u, dt);
}

const Eigen::Vector2d& ComZmpFeedback::update(const Eigen::Vector2d& comTarget, const Eigen::Vector2d& comEstimated,
                                              const std::optional<Eigen::Vector2d>& zmpMeasured,
                                              const Eigen::Vector2d& zmpDesired, double dt) {
  Eigen::Vector2d u = comGain_ * (comTarget - comEstimated);
  if (zmpMeasured) u += zmpGain_ * (*zmpMeasured - zmpDesired);
  return shift_.add(u, dt);
}

double LandingControl::update(double normalForce, bool plannedContact, double dt) {
  const double u = !plannedContact && normalForce > minLoad_ ? gain_ * normalForce : 0.0;
  lift_.set(std::max(0.0, lift_.add(u, dt)));
  return lift_.value();
}

bool touchingEarly(const FootState& foot, double plannedHorizontalSpeed, const StabilizerParameters& k) {
  const bool edge = k.edgeContactSpeed > 0.0 && plannedHorizontalSpeed > k.edgeContactSpeed;
  return (anySwitchClosed(foot) || edge) && foot.wrench.force.z() > k.minLoad;
}

double TouchdownControl::update(double t, double z, double zdot, bool plannedContact, bool touching, bool contact,
                                double soleZ, double dt) {
  if (!plannedContact) {
    if (wasPlanned_) held_ = false;
    if (wasPlanned_ || z >= apexZ_) apexZ_ = z, apexT_ = t;  // lift-off, then the highest point so far
    if (zdot < 0.0 && touching) {
      if (!held_) dz_ = std::max(dz_, soleZ - z);  // early: the target up to where the foot touched ...
      held_ = true;
      dz_ -= zdot * dt;  // ... and it stops descending
    } else if (zdot < 0.0 && release_ > 0.0) {
      dz_ -= std::min(1.0, dt / release_) * dz_;
    }
    found_ = false;
  } else {
    if (!wasPlanned_) {  // planned touchdown
      descentSpeed_ = t > apexT_ ? std::max(0.0, (apexZ_ - z) / (t - apexT_)) : 0.0;
      found_ = contact;
    }
    found_ = found_ || contact;
    if (!found_) dz_ = std::max(-depth_, dz_ - descentSpeed_ * dt);  // late: go on down
  }
  wasPlanned_ = plannedContact;
  return dz_;
}

void PlanAnchor::update(const std::array<Eigen::Vector2d, 2>& footOffset, const std::array<double, 2>& footYawOffset,
                        double leftShare, bool loaded, const std::array<bool, 2>& plannedContact,
                        const std::array<Eigen::Vector2d, 2>& plannedSole, double dt) {
  const bool filtering = time_ > 0.0 && loaded;
  const double a = filtering ? filterGain(dt, time_) : 0.0;  // the filters' gain, this tick
  if (filtering) {
    anchor_ += a * (leftShare * footOffset[0] + (1.0 - leftShare) * footOffset[1] - anchor_);
    yaw_ += a * (leftShare * footYawOffset[0] + (1.0 - leftShare) * footYawOffset[1] - yaw_);
  }
  const auto anchored = [&](int f) { return plannedContact[f] || swingTime_ <= 0.0; };
  for (int f = 0; f < 2; ++f) {
    if (!anchored(f)) continue;
    footAnchor_[f] = anchor_;
    if (!ownYaw_) {
      footYaw_[f] = yaw_;
    } else if (plannedContact[f] && filtering) {
      footYaw_[f] += a * (footYawOffset[f] - footYaw_[f]);  // psi_f; a kept swing foot keeps its own
    }
  }
  for (int f = 0; f < 2; ++f) {  // after the stance foot's psi_o of this tick
    if (anchored(f)) continue;
    const int o = 1 - f;
    const Eigen::Vector2d arm = plannedSole[f] - plannedSole[o];
    const Eigen::Vector2d aim = stanceYawAim_ && plannedContact[o]
                                    ? Eigen::Vector2d(Eigen::Rotation2Dd(footYaw_[o]) * arm - arm)
                                    : Eigen::Vector2d::Zero();
    const double decay = filterGain(dt, swingTime_);
    footAnchor_[f] += decay * (aim - footAnchor_[f]);
    footYaw_[f] -= decay * footYaw_[f];
  }
}

void GroundFrame::measure(const std::array<Foot, 2>& feet, double dt) {
  for (int f = 0; f < 2; ++f) {
    const Foot& x = feet[f];
    if (x.plannedContact && x.flat) {
      ground_[f] = x.planned + x.offset, plannedGround_[f] = x.planned, plannedBox_[f] = x.box;
    }
  }
  for (int f = 0; f < 2; ++f) {
    const int o = 1 - f;
    if (!feet[f].plannedContact) {
      measured_[f] = false, delta_[f] = 0.0, settled_[f] = 0.0;
      continue;
    }
    if (measured_[f]) continue;
    settled_[f] = feet[f].flat && feet[f].contact ? settled_[f] + dt : 0.0;
    if (settled_[f] + 1e-9 < settleTime_) continue;
    const bool stands = feet[o].contact;  // else: where o last stood
    const double groundO = stands ? ground_[o] + delta_[o] : stoodGround_[o];
    const double lowestO = stands ? feet[o].lowest : stoodLowest_[o];
    const double e = groundO + (feet[f].lowest - lowestO) - ground_[f];
    delta_[f] = std::abs(e) > deadband_ ? e : 0.0;
    measured_[f] = true;
  }
  for (int f = 0; f < 2; ++f) {
    if (feet[f].contact && feet[f].plannedContact)
      stoodGround_[f] = ground_[f] + delta_[f], stoodLowest_[f] = feet[f].lowest;
  }
}

bool GroundFrame::aimsAtOtherGround(const std::array<Foot, 2>& feet, int f) const {
  const int o = 1 - f;
  if (feet[f].plannedContact || !feet[o].plannedContact) return false;
  return std::abs(feet[f].foothold - plannedGround_[o]) > deadband_ || feet[f].box != plannedBox_[o];
}

double GroundFrame::giveToPlan(int f, double d) {
  if (delta_[f] * d <= 0.0) return 0.0;  // nothing measured, or a correction against it
  const double x = std::abs(delta_[f]) < std::abs(d) ? delta_[f] : d;
  delta_[f] -= x, shift_[f] -= x;
  com_ -= (f == 0 ? leftShare_ : 1.0 - leftShare_) * x;
  return x;
}

void GroundFrame::update(const std::array<Foot, 2>& feet, double leftShare, double dt) {
  if (!(deadband_ > 0.0)) return;
  leftShare_ = leftShare;
  measure(feet, dt);
  // Weighted by the plan's load shares s_f of the feet in planned contact; the CoM's filtered.
  double e = 0.0, com = 0.0, weight = 0.0;
  for (int f = 0; f < 2; ++f) {
    if (!feet[f].plannedContact) continue;
    const double w = f == 0 ? leftShare : 1.0 - leftShare;
    e += w * (shift_[f] - delta_[f]);
    com += w * shift_[f];
    weight += w;
  }
  const std::array<bool, 2> other = {aimsAtOtherGround(feet, 0), aimsAtOtherGround(feet, 1)};
  if (weight > 0.0) {
    frame_ = e / weight;
    // A swing foot aiming at its planned height in the world takes the body down with it, never up.
    const double target = other[0] || other[1] ? std::min(com / weight, frame_) : com / weight;
    com_ += filterGain(dt, comTime_) * (target - com_);
  }
  const double a = filterGain(dt, swingTime_);
  for (int f = 0; f < 2; ++f) {
    const int o = 1 - f;
    if (feet[f].plannedContact || !feet[o].plannedContact) continue;
    shift_[f] += a * ((other[f] ? frame_ : shift_[o]) - shift_[f]);
  }
}

std::optional<Eigen::Vector2d> zmpFromFootWrenches(const std::array<Wrench, 2>& wrenches,
                                                   const std::array<Eigen::Vector3d, 2>& footCom,
                                                   const std::array<double, 2>& footMass, double gravity,
                                                   double height) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int f = 0; f < 2; ++f) {
    const Wrench& w = wrenches[f];
    const Eigen::Vector3d weight(0.0, 0.0, footMass[f] * gravity);
    force += w.force + weight;
    moment += w.torque + w.point.cross(w.force) + footCom[f].cross(weight);
  }
  return zmpOnPlane(force, moment, height);
}

std::optional<Eigen::Vector2d> zmpOnPlane(const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double height) {
  if (!(force.z() > 1.0)) return std::nullopt;
  return Eigen::Vector2d((height * force.x() - moment.y()) / force.z(), (moment.x() + height * force.y()) / force.z());
}

std::optional<Eigen::Vector2d> estimatedZmp(const EstimatedState& s, double gravity, double height) {
  return zmpFromFootWrenches({s.feet[0].wrench, s.feet[1].wrench}, {s.feet[0].com, s.feet[1].com},
                             {s.feet[0].mass, s.feet[1].mass}, gravity, height);
}

}  // namespace wpg::controllers
