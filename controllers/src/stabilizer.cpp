#include "wpg/controllers/stabilizer.h"

#include <algorithm>
#include <cmath>

namespace wpg::controllers {
namespace {

Eigen::Vector2d clampNorm(const Eigen::Vector2d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector2d(v * (limit / n)) : v;
}

}  // namespace

void Stabilizer::update(const planner::PatternSample& sample, const sim::Simulation& simulation, double dt,
                        IkTargets& targets) {
  const StabilizerParameters& k = parameters_;
  const sim::Wrench wrench[2] = {simulation.footWrench(planner::Side::kLeft),
                                 simulation.footWrench(planner::Side::kRight)};
  const planner::FootSample* planned[2] = {&sample.left, &sample.right};
  PoseTarget* foot[2] = {&targets.leftFoot, &targets.rightFoot};
  const double totalLoad = std::max(0.0, wrench[0].force.z()) + std::max(0.0, wrench[1].force.z());

  // Share of the normal force for the left foot: where the planned ZMP lies between the feet.
  double leftShare = sample.stance == planner::Side::kLeft ? 1.0 : 0.0;
  if (sample.doubleSupport) {
    const Eigen::Vector2d l = planned[0]->motion.position.head<2>(), r = planned[1]->motion.position.head<2>();
    leftShare = std::clamp((sample.zmp.head<2>() - r).dot(l - r) / (l - r).squaredNorm(), 0.0, 1.0);
  }
  // The contact references relative to the feet where they really are: the planned ZMP moved by
  // the offset of the real (loaded) feet from the planned ones, so foot placement errors do not
  // show up as ZMP errors.
  const Eigen::Vector2d realSole[2] = {simulation.soleCenter(planner::Side::kLeft).head<2>(),
                                       simulation.soleCenter(planner::Side::kRight).head<2>()};
  const Eigen::Vector2d footOffset[2] = {realSole[0] - planned[0]->motion.position.head<2>(),
                                         realSole[1] - planned[1]->motion.position.head<2>()};
  // Torso-inclination feedback: a torso leaning ahead of its planned orientation moves the desired
  // ZMP the same way, whose contact moment rights it: dp = K_phi (e_y, -e_x) + K_omega (w_y, -w_x)
  // with e the rotation vector of the tilt error and w the torso's angular velocity, both in the
  // world frame (a positive rotation about y leans forward, about x leans to -y).
  const sim::ImuReading imu = simulation.imu();
  const Eigen::AngleAxisd tilt(imu.orientation * sample.torsoOrientation.conjugate());
  const Eigen::Vector3d e = tilt.angle() * tilt.axis();
  const Eigen::Vector3d w = imu.orientation * imu.gyro;
  const Eigen::Vector2d tiltShift =
      clampNorm(k.torsoTiltGain * Eigen::Vector2d(e.y(), -e.x()) + k.torsoRateGain * Eigen::Vector2d(w.y(), -w.x()),
                k.maxZmpShift);
  const Eigen::Vector2d zmp =
      sample.zmp.head<2>() + leftShare * footOffset[0] + (1.0 - leftShare) * footOffset[1] + tiltShift;
  desiredZmp_ = zmp;

  for (int f = 0; f < 2; ++f) {
    const double share = f == 0 ? leftShare : 1.0 - leftShare;
    const bool loaded = wrench[f].force.z() > k.minLoad && share > 0.0;
    Eigen::Vector2d rate = -footRotation_[f] / k.admittanceLeak;
    if (loaded) {
      // Desired centre of pressure: the point of this sole closest to the planned ZMP.
      const Eigen::Vector3d& position = planned[f]->motion.position;
      const double yaw = std::atan2(2.0 * (planned[f]->orientation.w() * planned[f]->orientation.z() +
                                           planned[f]->orientation.x() * planned[f]->orientation.y()),
                                    1.0 - 2.0 * (planned[f]->orientation.y() * planned[f]->orientation.y() +
                                                 planned[f]->orientation.z() * planned[f]->orientation.z()));
      // (the sole is a rectangle about the reference point: clamp in the foot frame)
      const Eigen::Rotation2Dd R(yaw);
      const Eigen::Vector2d local = R.inverse() * (sample.zmp.head<2>() + tiltShift - position.head<2>());
      const double a = 0.5 * robot_.foot.length, b = 0.5 * robot_.foot.width;
      const Eigen::Vector2d cop = position.head<2>() +
                                  R * Eigen::Vector2d(std::clamp(local.x(), -a, a), std::clamp(local.y(), -b, b)) +
                                  footOffset[f];
      const Eigen::Vector3d arm(cop.x() - wrench[f].point.x(), cop.y() - wrench[f].point.y(),
                                position.z() - wrench[f].point.z());
      const Eigen::Vector3d desired = arm.cross(wrench[f].force);
      rate += k.admittance * (wrench[f].torque - desired).head<2>();
    }
    footRotation_[f] = clampNorm(footRotation_[f] + dt * rate, k.maxRotation);
    // Roll about world x, pitch about world y, applied on top of the planned orientation.
    const Eigen::Quaterniond modification(Eigen::AngleAxisd(footRotation_[f].x(), Eigen::Vector3d::UnitX()) *
                                          Eigen::AngleAxisd(footRotation_[f].y(), Eigen::Vector3d::UnitY()));
    foot[f]->orientation = modification * foot[f]->orientation;
  }

  // Double support: the normal forces follow the planned split by raising one foot, lowering the other.
  double heightRate = -footHeight_ / k.forceLeak;
  if (sample.doubleSupport && totalLoad > k.minLoad) {
    const double measured = wrench[0].force.z() - wrench[1].force.z();
    const double desired = (2.0 * leftShare - 1.0) * totalLoad;
    heightRate += k.forceGain * (measured - desired);
  }
  footHeight_ = std::clamp(footHeight_ + dt * heightRate, -k.maxHeightShift, k.maxHeightShift);
  // An overloaded left foot (measured > desired) is raised, the right one lowered.
  targets.leftFoot.position.z() += 0.5 * footHeight_;
  targets.rightFoot.position.z() -= 0.5 * footHeight_;

  // Landing: a swing foot that takes load before its planned touchdown (heel first, a sagging
  // stance leg) gives way upwards at K_land F_z, leaking back with T_f, instead of pushing the
  // robot over onto the other foot.
  for (int f = 0; f < 2; ++f) {
    double rate = -landingLift_[f] / k.forceLeak;
    if (!planned[f]->inContact && wrench[f].force.z() > k.minLoad) rate += k.landingGain * wrench[f].force.z();
    landingLift_[f] = std::clamp(landingLift_[f] + dt * rate, 0.0, k.maxHeightShift);
    foot[f]->position.z() += landingLift_[f];
  }

  // Re-anchoring: the plan follows where the loaded feet really are (low-pass filtered), so a
  // foot placed short does not leave the CoM behind its support.
  if (k.anchorTime > 0.0 && totalLoad > k.minLoad) {
    const Eigen::Vector2d offset = leftShare * footOffset[0] + (1.0 - leftShare) * footOffset[1];
    anchor_ += std::min(1.0, dt / k.anchorTime) * (offset - anchor_);
  }
  // A swing foot lets go of the anchor on its way (time constant swingAnchorTime), so that it
  // lands on its foothold in the world (terrain edges are there), not where the anchor would put it.
  for (int f = 0; f < 2; ++f) {
    if (planned[f]->inContact || k.swingAnchorTime <= 0.0) {
      footAnchor_[f] = anchor_;
    } else {
      footAnchor_[f] -= std::min(1.0, dt / k.swingAnchorTime) * footAnchor_[f];
    }
    foot[f]->position.head<2>() += footAnchor_[f];
  }
  targets.com.head<2>() += anchor_;

  // CoM-ZMP feedback (Kajita et al. 2010): the CoM target moves at
  //   ds/dt = K_zmp (p_measured - p_desired) + K_com (c_desired - c_measured) - s / T_c.
  // For an inverted pendulum of frequency omega the CoM error e then obeys
  // (K_zmp / omega^2) e'' + e' + (K_com - K_zmp) e = 0: stable for K_com > K_zmp > 0. (The ZMP
  // term alone, K_com = 0, is unstable: a CoM behind its plan puts the ZMP behind, which moves
  // the target further back.)
  Eigen::Vector2d comRate = -comShift_ / k.zmpLeak;
  const Eigen::Vector2d comError = targets.com.head<2>() - simulation.centerOfMass().head<2>();
  comRate += k.comGain * comError;
  if (const auto measured = simulation.measuredZmp(sample.zmp.z()); measured && totalLoad > k.minLoad) {
    comRate += k.zmpGain * (*measured - zmp);
  }
  comShift_ = clampNorm(comShift_ + dt * comRate, k.maxComShift);
  targets.com.head<2>() += comShift_;
}

}  // namespace wpg::controllers
