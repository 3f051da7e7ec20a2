#include "wpg/planner/torso_orientation.h"

#include <Eigen/Geometry>

namespace wpg::planner {

std::array<double, 3> torsoYaw(const FootMotion& feet, double t) {
  const PiecewisePolynomial &l = feet.left.yaw, &r = feet.right.yaw;
  return {0.5 * (l.evaluate(t) + r.evaluate(t)), 0.5 * (l.evaluate(t, 1) + r.evaluate(t, 1)),
          0.5 * (l.evaluate(t, 2) + r.evaluate(t, 2))};
}

TorsoRotation torsoRotation(const FootMotion& feet, const TorsoLean& lean, double t) {
  const std::array<double, 3> psi = torsoYaw(feet, t);
  // The ramp's share s in [0, 1] and its first two time derivatives.
  const double T = feet.phases.front().end - feet.phases.front().start;
  double s = 1.0, ds = 0.0, dds = 0.0;
  if (t < feet.phases.front().end) {
    const double u = std::max(0.0, t - feet.phases.front().start) / T;
    s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    ds = 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
    dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T);
  }
  const double theta[3] = {lean.pitch * s, lean.pitch * ds, lean.pitch * dds};
  const double phi[3] = {lean.roll * s, lean.roll * ds, lean.roll * dds};
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(psi[0], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Rzy = Rz * Eigen::AngleAxisd(theta[0], Eigen::Vector3d::UnitY()).toRotationMatrix();
  TorsoRotation r;
  r.R = Rzy * Eigen::AngleAxisd(phi[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d pitchRate = Rz * (theta[1] * Eigen::Vector3d::UnitY());
  const Eigen::Vector3d rollRate = Rzy * (phi[1] * Eigen::Vector3d::UnitX());
  const Eigen::Vector3d omegaZ = psi[1] * z, omegaZY = omegaZ + pitchRate;
  r.omega = omegaZY + rollRate;
  r.omegaDot = psi[2] * z + omegaZ.cross(pitchRate) + Rz * (theta[2] * Eigen::Vector3d::UnitY()) +
               omegaZY.cross(rollRate) + Rzy * (phi[2] * Eigen::Vector3d::UnitX());
  return r;
}

Eigen::Vector3d torsoMomentRate(const TorsoRotation& rotation, const Eigen::Matrix3d& inertia) {
  const Eigen::Matrix3d world = rotation.R * inertia * rotation.R.transpose();
  return world * rotation.omegaDot + rotation.omega.cross(world * rotation.omega);
}

}  // namespace wpg::planner
