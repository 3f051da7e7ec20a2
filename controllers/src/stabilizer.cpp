#include "wpg/controllers/stabilizer.h"

#include <algorithm>
#include <cmath>

namespace wpg::controllers {

Stabilizer::Stabilizer(const planner::RobotParameters& robot, const StabilizerParameters& parameters, double gravity)
    : robot_(robot),
      k_(parameters),
      gravity_(gravity),
      admittance_{FootAdmittance(parameters), FootAdmittance(parameters)},
      forceDifference_(parameters),
      landing_{LandingControl(parameters), LandingControl(parameters)},
      touchdown_{TouchdownControl(parameters), TouchdownControl(parameters)},
      anchor_(parameters),
      ground_(parameters),
      comZmp_(parameters) {}

void Stabilizer::update(const planner::PatternSample& sample, const EstimatedState& state, double dt,
                        IkTargets& targets) {
  const planner::FootSample* planned[2] = {&sample.left, &sample.right};
  PoseTarget* foot[2] = {&targets.leftFoot, &targets.rightFoot};
  const double force[2] = {state.feet[0].wrench.force.z(), state.feet[1].wrench.force.z()};
  const bool loaded = std::max(0.0, force[0]) + std::max(0.0, force[1]) > k_.minLoad;
  const std::array<Eigen::Vector2d, 2> footOffset = {
      Eigen::Vector2d(state.feet[0].sole.head<2>() - planned[0]->motion.position.head<2>()),
      Eigen::Vector2d(state.feet[1].sole.head<2>() - planned[1]->motion.position.head<2>())};

  std::array<double, 2> footYawOffset;
  for (int f = 0; f < 2; ++f) {
    const double e = yawOf(state.feet[f].orientation) - yawOf(planned[f]->orientation);
    footYawOffset[f] = std::atan2(std::sin(e), std::cos(e));
  }

  const Eigen::Vector2d tiltShift = torsoInclinationZmpShift(state.torso, sample.torsoOrientation, state.torsoRate, k_);
  distribution_ = distributeZmp(sample, footOffset, tiltShift, robot_.foot);

  for (int f = 0; f < 2; ++f) {
    const double share = f == 0 ? distribution_.leftShare : 1.0 - distribution_.leftShare;
    // The CoP lies on the estimated sole: the arm from the sensor to it is the foot's own geometry,
    // which does not drift as the estimate's height does.
    admittance_[f].update(state.feet[f].wrench, distribution_.cop[f], state.feet[f].sole.z(),
                          force[f] > k_.minLoad && share > 0.0, dt);
    foot[f]->orientation = admittance_[f].apply(foot[f]->orientation);
  }
  const double dz =
      forceDifference_.update(force[0], force[1], distribution_.leftShare, sample.doubleSupport && loaded, dt);
  targets.leftFoot.position.z() += 0.5 * dz;
  targets.rightFoot.position.z() -= 0.5 * dz;
  for (int f = 0; f < 2; ++f) foot[f]->position.z() += landing_[f].update(force[f], planned[f]->inContact, dt);
  updateTouchdown(sample, state, dt, targets);

  anchor_.update(
      footOffset, footYawOffset, distribution_.leftShare, loaded, {sample.left.inContact, sample.right.inContact},
      {Eigen::Vector2d(planned[0]->motion.position.head<2>()), Eigen::Vector2d(planned[1]->motion.position.head<2>())},
      dt);
  for (int f = 0; f < 2; ++f) {
    foot[f]->position.head<2>() += anchor_.foot(f);
    foot[f]->orientation = Eigen::AngleAxisd(anchor_.footYaw(f), Eigen::Vector3d::UnitZ()) * foot[f]->orientation;
  }
  targets.com.head<2>() += anchor_.offset();
  updateGround(sample, state, dt, targets);

  // On the plane of the estimated soles, load-shared: in the estimate's frame, as the wrenches are.
  const double zmpPlane =
      distribution_.leftShare * state.feet[0].sole.z() + (1.0 - distribution_.leftShare) * state.feet[1].sole.z();
  measuredZmp_ = estimatedZmp(state, gravity_, zmpPlane);
  if (!loaded) measuredZmp_.reset();
  targets.com.head<2>() +=
      comZmp_.update(targets.com.head<2>(), state.com.head<2>(), measuredZmp_, distribution_.zmp, dt);
}

void Stabilizer::updateTouchdown(const planner::PatternSample& sample, const EstimatedState& state, double dt,
                                 IkTargets& targets) {
  const planner::FootSample* planned[2] = {&sample.left, &sample.right};
  PoseTarget* foot[2] = {&targets.leftFoot, &targets.rightFoot};
  double dz[2];
  for (int f = 0; f < 2; ++f) {
    const planner::PointMotion& m = planned[f]->motion;
    const FootState& s = state.feet[f];
    const bool touching = touchingEarly(s, m.velocity.head<2>().norm(), k_);
    // The sole's height measured from the other foot, whose ground is its plan's plus its offset,
    // in the frame of the targets: their shifts (GroundFrame) taken out of it.
    const int o = 1 - f;
    const double soleZ =
        soleHeightFromOtherFoot(state, f, planned[o]->motion.position.z() + touchdown_[o].offset() + ground_.foot(o)) -
        ground_.foot(f);
    dz[f] = touchdown_[f].update(sample.t, m.position.z(), m.velocity.z(), planned[f]->inContact, touching,
                                 touching || s.contact, soleZ, dt);
    foot[f]->position.z() += dz[f];
  }
  // The body follows the ground its feet stand on.
  targets.com.z() +=
      followLower_ ? std::min(dz[0], dz[1]) : distribution_.leftShare * dz[0] + (1.0 - distribution_.leftShare) * dz[1];
}

void Stabilizer::updateGround(const planner::PatternSample& sample, const EstimatedState& state, double dt,
                              IkTargets& targets) {
  const planner::FootSample* planned[2] = {&sample.left, &sample.right};
  PoseTarget* foot[2] = {&targets.leftFoot, &targets.rightFoot};
  std::array<GroundFrame::Foot, 2> ground;
  for (int f = 0; f < 2; ++f) {
    ground[f] = {planned[f]->motion.position.z(),
                 touchdown_[f].offset(),
                 lowestSolePoint(state.feet[f]),
                 foothold_[f].z,
                 foothold_[f].box,
                 planned[f]->inContact,
                 planned[f]->phi_F == 0.0 && planned[f]->phi_T == 0.0,
                 state.feet[f].contact};
  }
  ground_.update(ground, distribution_.leftShare, dt);
  for (int f = 0; f < 2; ++f) foot[f]->position.z() += ground_.foot(f);
  targets.com.z() += ground_.com();
}

void Stabilizer::footholdMoved(int foot, double dz) { touchdown_[foot].giveToPlan(dz - ground_.giveToPlan(foot, dz)); }

}  // namespace wpg::controllers
