#include "wpg/controllers/walking_controller.h"

#include <algorithm>
#include <cmath>

#include "wpg/error.h"

namespace wpg::controllers {
namespace {

constexpr double kSettleTime = 0.05;  // [s] both feet in contact before a landed foot's height is read

PoseTarget footTarget(const planner::FootSample& f, bool moving) {
  PoseTarget p;
  p.position = f.motion.position;
  p.orientation = f.orientation;
  if (moving) p.velocity = f.motion.velocity;
  return p;
}

/// a + w (b - a) for positions, SLERP for orientations.
IkTargets blend(const IkTargets& a, const IkTargets& b, double w) {
  IkTargets t = b;
  t.leftFoot.position = a.leftFoot.position + w * (b.leftFoot.position - a.leftFoot.position);
  t.rightFoot.position = a.rightFoot.position + w * (b.rightFoot.position - a.rightFoot.position);
  t.leftFoot.orientation = a.leftFoot.orientation.slerp(w, b.leftFoot.orientation);
  t.rightFoot.orientation = a.rightFoot.orientation.slerp(w, b.rightFoot.orientation);
  t.com = a.com + w * (b.com - a.com);
  t.torso = a.torso.slerp(w, b.torso);
  return t;
}

}  // namespace

IkTargets plannedTargets(const planner::PatternSample& s, bool moving) {
  IkTargets t;
  t.leftFoot = footTarget(s.left, moving);
  t.rightFoot = footTarget(s.right, moving);
  t.com = s.com.position;
  if (moving) t.comVelocity = s.com.velocity;
  t.torso = s.torsoOrientation;
  if (moving) t.torsoRate = s.torsoAngularVelocity;
  t.leftToe = s.left.phi_T;
  t.rightToe = s.right.phi_T;
  return t;
}

WalkingController::WalkingController(const std::string& modelPath, const planner::WalkingPattern& pattern,
                                     const planner::RobotParameters& robot, const ControllerParameters& parameters)
    : model_(modelPath),
      pattern_(&pattern),
      parameters_(parameters),
      dt_(model_.get().opt.timestep),
      estimator_(model_, parameters.estimator),
      stabilizer_(robot, parameters.stabilizer, -model_.get().opt.gravity[2]),
      trip_(parameters.trip, -model_.get().opt.gravity[2]) {
  if (!(parameters.settleTime > 0.0)) throw wpg::InvalidArgumentError("WalkingController: settleTime must be > 0 s");
  settleTicks_ = std::lround(parameters.settleTime / dt_);
  first_ = pattern.sample(0.0);
  believed_ = {first_.left.motion.position.z(), first_.right.motion.position.z()};
  initial_ = plannedTargets(first_, false);
  commands_.position.resize(model_.get().nu);
}

// The first readings: the estimated world frame is the plan's (the robot stands where the plan
// starts), the IK starts from the estimated configuration, the blend from the estimated pose.
void WalkingController::start(const SensorReadings& r) {
  const Eigen::Vector3d mid = 0.5 * (first_.left.motion.position + first_.right.motion.position);
  const double yaw = 0.5 * (yawOf(first_.left.orientation) + yawOf(first_.right.orientation));
  const EstimatedState& s = estimator_.initialise(r, mid, yaw);
  ik_ = std::make_unique<ResolvedRateIk>(model_, estimator_.configuration(), parameters_.ik);
  start_ = IkTargets();
  start_.leftFoot.position = s.feet[0].sole;
  start_.rightFoot.position = s.feet[1].sole;
  start_.leftFoot.orientation = s.feet[0].orientation;
  start_.rightFoot.orientation = s.feet[1].orientation;
  start_.com = s.com;
  start_.torso = s.torso;
}

const JointCommands& WalkingController::step(const SensorReadings& r) {
  if (ticks_ == 0) {
    start(r);
  } else {
    estimator_.update(r);
  }
  const long k = ticks_++ - settleTicks_;
  planTime_ = k * dt_;
  if (k < 0) {
    const double u = 1.0 + static_cast<double>(k) / settleTicks_;  // 0 -> 1
    const double w = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));   // quintic, stationary ends
    sample_ = first_;
    targets_ = blend(start_, initial_, w);
  } else {
    sample_ = pattern_->sample(std::min(planTime_, pattern_->endTime()));
    if (trip_.detect(sample_, estimator_.state(), dt_)) {
      trip_.begin(sample_, plannedFoothold(trip_.blockedFoot()));
      stabilizer_.followLowerFoot();
    }
    if (trip_.stopped()) {
      trip_.update(planTime_, estimator_.state(), believed_[1 - trip_.trip()->foot]);
      sample_ = trip_.sample(planTime_);
    }
    targets_ = plannedTargets(sample_, trip_.stopped() || planTime_ < pattern_->endTime());
    if (!trip_.stopped()) takeOverCorrections(planTime_ - dt_, planTime_);
    if (parameters_.stabilize) stabilizer_.update(sample_, estimator_.state(), dt_, targets_);
    updateLandedFootholds();
  }
  ik_->step(targets_, dt_);
  commands_.position = ik_->actuatorTargets();
  return commands_;
}

// Foot f at its next planned touchdown after the last tick (searched in 10 ms steps, at most 5 s
// ahead; the plan's end otherwise).
planner::FootSample WalkingController::plannedFoothold(int f) const {
  const double end = pattern_->endTime();
  double t = std::min(planTime_, end);
  planner::PatternSample s = pattern_->sample(t);
  while (!(f == 0 ? s.left : s.right).inContact && t < std::min(end, planTime_ + 5.0)) {
    t = std::min(end, t + 0.01);
    s = pattern_->sample(t);
  }
  return f == 0 ? s.left : s.right;
}

// A replan's foothold step in (from, to] is the stabiliser's offset no longer.
void WalkingController::takeOverCorrections(double from, double to) {
  for (const planner::FootholdCorrection& c : pattern_->feet().corrections) {
    if (c.t > from + 1e-9 && c.t <= to + 1e-9) stabilizer_.footholdMoved(c.side == planner::Side::kLeft ? 0 : 1, c.dz);
  }
}

void WalkingController::updateLandedFootholds() {
  const planner::FootSample* planned[2] = {&sample_.left, &sample_.right};
  const EstimatedState& s = estimator_.state();
  for (int f = 0; f < 2; ++f) {
    const bool flat = planned[f]->phi_F == 0.0 && planned[f]->phi_T == 0.0;  // its sole centre on the ground
    if (planned[f]->inContact && flat)
      believed_[f] = planned[f]->motion.position.z() + stabilizer_.touchdownOffset(f) + stabilizer_.groundError(f);
    // At a lift-off, where the plan puts the foot down (GroundFrame; used from the next tick on).
    if (!planned[f]->inContact && !inAir_[f]) stabilizer_.setFoothold(f, plannedFoothold(f).motion.position.z());
    inAir_[f] = !planned[f]->inContact;
    swung_[f] = swung_[f] || inAir_[f];
    const int o = 1 - f;
    const bool landed = sample_.doubleSupport && (sample_.stance == planner::Side::kLeft) == (f == 0) && swung_[f];
    landed_[f].reset();
    settled_[f] = landed && s.feet[f].contact && s.feet[o].contact ? settled_[f] + 1 : 0;
    if (settled_[f] * dt_ >= kSettleTime) {
      landed_[f] = soleHeightFromOtherFoot(s, f, planned[o]->motion.position.z());
    }
  }
}

}  // namespace wpg::controllers
