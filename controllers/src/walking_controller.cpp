#include "wpg/controllers/walking_controller.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "wpg/error.h"
#include "wpg/planner/online_input.h"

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

/// The quintic with stationary ends at u in [0, 1] (clamped).
double quintic(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

/// a + w (b - a) at rest, both feet down: the walk on's blend from the stop's reference to its
/// plan's first sample (positions, the torso by SLERP, the stated load share to the plan's).
planner::PatternSample blendSamples(const planner::PatternSample& a, const planner::PatternSample& b, double w) {
  planner::PatternSample s = b;
  s.t = a.t;
  auto at = [w](const planner::PointMotion& p, const planner::PointMotion& q) {
    return planner::PointMotion{p.position + w * (q.position - p.position), Eigen::Vector3d::Zero(),
                                Eigen::Vector3d::Zero()};
  };
  s.com = at(a.com, b.com), s.rmt = at(a.rmt, b.rmt);
  s.zmp = a.zmp + w * (b.zmp - a.zmp);
  for (auto [f, g, h] : {std::tuple{&s.left, &a.left, &b.left}, std::tuple{&s.right, &a.right, &b.right}}) {
    f->motion = at(g->motion, h->motion);
    f->orientation = g->orientation.slerp(w, h->orientation);
    f->phi_F = 0.0, f->phi_T = 0.0, f->inContact = true;
  }
  s.torsoOrientation = a.torsoOrientation.slerp(w, b.torsoOrientation);
  s.torsoAngularVelocity.setZero(), s.torsoAngularAcceleration.setZero();
  const double left = a.loadShare.value_or(planner::leftLoadShare(a));
  s.loadShare = left + w * (planner::leftLoadShare(b) - left);
  s.doubleSupport = true;
  return s;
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
      robot_(robot),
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
    sample_ = first_;
    targets_ = blend(start_, initial_, quintic(1.0 + static_cast<double>(k) / settleTicks_));  // 0 -> 1
  } else {
    sample_ = reference();
    const bool stopped = trip_.stopped() && !walkedOn_;
    targets_ = plannedTargets(sample_, stopped || planTime_ < pattern_->endTime());
    if (!stopped) takeOverCorrections(planTime_ - dt_, planTime_);
    if (parameters_.stabilize) stabilizer_.update(sample_, estimator_.state(), dt_, targets_);
    updateLandedFootholds();
  }
  ik_->step(targets_, dt_);
  commands_.position = ik_->actuatorTargets();
  return commands_;
}

// The reference at the last tick's plan time t: the plan's; after a trip the stop's (trip_stop.h);
// after the walk on (walkOn) the stop's blended into its plan's first sample, then that plan.
planner::PatternSample WalkingController::reference() {
  const double t = planTime_;
  if (walkedOn_ && t < walkedOn_->startTime()) {
    const double u = 1.0 - (walkedOn_->startTime() - t) / parameters_.trip.walkOnBlend;
    return blendSamples(trip_.sample(t), walkedOn_->sample(walkedOn_->startTime()), quintic(u));
  }
  planner::PatternSample s = pattern_->sample(std::min(t, pattern_->endTime()));
  if (walkedOn_) return s;
  if (trip_.detect(s, estimator_.state(), dt_)) {
    tripFoothold_ = plannedFoothold(trip_.blockedFoot());
    tripStep_ = pattern_->stepAt(t);
    trip_.begin(s, tripFoothold_);
    stabilizer_.followLowerFoot(true);
  }
  if (!trip_.stopped()) return s;
  trip_.update(t, estimator_.state(), believed_[1 - trip_.trip()->foot]);
  s = trip_.sample(t);
  const TripParameters& p = parameters_.trip;
  if (p.walkOn && walkOnScenario_ && !walkOnTried_ && t >= trip_.restTime() + p.walkOnDelay) walkOn(s);
  return s;
}

// At rest after the stop: the steps after the blocked one planned from standing where the stop's
// reference `stop` has the feet, the planned box under the blocked foot's foothold moved to the
// height the foot found, with the later footholds on its top (planner::walkOnInput), to start
// walkOnBlend from now. A walk the planner refuses (out of reach, no fixed steps) leaves the robot
// standing, and walkOnRefusal() says why.
void WalkingController::walkOn(const planner::PatternSample& stop) {
  walkOnTried_ = true;  // once: a refused walk on leaves the robot standing
  const planner::FootSample& found = trip_.trip()->foot == 0 ? stop.left : stop.right;
  const Eigen::Vector3d& planned = tripFoothold_.motion.position;
  const std::size_t k = static_cast<std::size_t>(tripStep_ + 1);
  std::vector<planner::MovedBox> moves;
  const int box = planner::boxUnder(walkOnScenario_->terrain, planned);
  if (box >= 0) moves.push_back({box, found.motion.position.z() - planned.z(), k});
  auto pose = [](const planner::FootSample& f) { return planner::FootPose{f.motion.position, yawOf(f.orientation)}; };
  try {
    if (tripStep_ < 0) throw InvalidArgumentError("the stop came after the last step");
    const planner::Scenario rest = planner::walkOnInput(*walkOnScenario_, k, pose(stop.left), pose(stop.right), moves);
    walkedOn_ = std::make_unique<planner::WalkingPattern>(planner::shiftedInTime(
        planner::planWalkingPattern(rest, robot_, walkOnOptions_), planTime_ + parameters_.trip.walkOnBlend));
    plannedTerrain_ = rest.terrain, standingBox_ = {};
  } catch (const InputError& e) {
    walkOnRefusal_ = *e.what() ? e.what() : "refused";
    return;
  }
  pattern_ = walkedOn_.get();
  walkedOnAt_ = planTime_;
  stabilizer_.followLowerFoot(false);
}

// Foot f where the plan has it stand next after the last tick: now if it is down, else at the end
// of the phase under way (its swing's: the touchdown). One sample (a lift-off's, a trip's).
planner::FootSample WalkingController::plannedFoothold(int f) const {
  const double t = std::min(planTime_, pattern_->endTime());
  const std::vector<planner::SupportPhase>& phases = pattern_->feet().phases;
  const auto p = std::upper_bound(phases.begin(), phases.end(), t,
                                  [](double time, const planner::SupportPhase& q) { return time < q.end; });
  const planner::Side side = f == 0 ? planner::Side::kLeft : planner::Side::kRight;
  const bool down = p == phases.end() || p->doubleSupport || p->stance == side;
  const planner::PatternSample s = pattern_->sample(down ? t : p->end);
  return f == 0 ? s.left : s.right;
}

// The planned terrain box a foothold stands on (planner::boxUnder) in the plan's terrain (allowWalkOn's
// scenario's, after a walk on its rest's with the box moved); -1 on none, or without that scenario.
int WalkingController::plannedBox(const Eigen::Vector3d& foothold) const {
  return planner::boxUnder(plannedTerrain_, foothold);
}

// A replan's foothold step in (from, to] is the stabiliser's offset no longer.
void WalkingController::takeOverCorrections(double from, double to) {
  for (const planner::FootholdCorrection& c : pattern_->feet().corrections) {
    if (c.t > from + 1e-9 && c.t <= to + 1e-9) {
      stabilizer_.footholdMoved(c.side == planner::Side::kLeft ? 0 : 1, c.dz);
      standingBox_ = {};  // looked up again at the moved foothold
    }
  }
}

void WalkingController::updateLandedFootholds() {
  const planner::FootSample* planned[2] = {&sample_.left, &sample_.right};
  const EstimatedState& s = estimator_.state();
  for (int f = 0; f < 2; ++f) {
    const bool flat = planned[f]->phi_F == 0.0 && planned[f]->phi_T == 0.0;  // its sole centre on the ground
    const bool standing = planned[f]->inContact && flat;
    if (standing) {
      const Eigen::Vector3d& p = planned[f]->motion.position;
      believed_[f] = p.z() + stabilizer_.touchdownOffset(f) + stabilizer_.groundError(f);
      if (!standingBox_[f]) standingBox_[f] = plannedBox(p);  // a stance's box is found once
      stabilizer_.setFoothold(f, p.z(), *standingBox_[f]);
    }
    if (!standing) standingBox_[f].reset();
    // At a lift-off, where the plan puts the foot down (GroundFrame; used from the next tick on).
    if (!planned[f]->inContact && !inAir_[f]) {
      const Eigen::Vector3d p = plannedFoothold(f).motion.position;
      stabilizer_.setFoothold(f, p.z(), plannedBox(p));
    }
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
