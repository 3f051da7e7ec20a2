#pragma once
// What the controller knows of the robot: its state as estimated from the sensor readings and
// its nominal model, in the estimated world frame (the plan's frame: the estimator starts with
// the feet where the plan starts). SI units.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <optional>

namespace wpg::controllers {

/// A wrench [N, N m] in world coordinates, the moment taken about `point` [m].
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// One foot as the controller sees it.
struct FootState {
  Eigen::Vector3d sole = Eigen::Vector3d::Zero();    ///< centre of the sole [m]
  Eigen::Vector3d toeTip = Eigen::Vector3d::Zero();  ///< the toe segment's front end on its sole plane [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< heel segment in the world
  Wrench wrench;                                  ///< F/T reading in the world frame, about the sensor's origin
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< CoM of the part below the sensor (nominal) [m]
  double mass = 0.0;                              ///< its nominal mass [kg]
  std::array<bool, 4> switches = {false, false, false, false};
  bool contact = false;   ///< from the F/T normal force and the switches
  bool anchored = false;  ///< carries the leg odometry
};

/// Whether any of the foot's contact switches is closed.
inline bool anySwitchClosed(const FootState& foot) {
  return foot.switches[0] || foot.switches[1] || foot.switches[2] || foot.switches[3];
}

struct EstimatedState {
  double t = 0.0;                                             ///< time stamp of the readings [s]
  Eigen::Quaterniond torso = Eigen::Quaterniond::Identity();  ///< IMU body (torso) in the world
  Eigen::Vector3d torsoRate = Eigen::Vector3d::Zero();        ///< its angular velocity, world frame [rad/s]
  Eigen::Quaterniond base = Eigen::Quaterniond::Identity();   ///< pelvis (floating base) in the world
  Eigen::Vector3d basePosition = Eigen::Vector3d::Zero();     ///< [m]
  Eigen::Vector3d baseVelocity = Eigen::Vector3d::Zero();     ///< [m/s]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();              ///< full-body CoM of the nominal model [m]
  std::array<FootState, 2> feet;                              ///< left, right
};

/// The point on the plane z = height where the horizontal moment of a contact wrench (force,
/// moment about the origin) vanishes [m]; empty when the vertical force is below 1 N.
std::optional<Eigen::Vector2d> zmpOnPlane(const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double height);

/// The ZMP on the plane z = height from two foot wrenches, each foot's weight m g added at its
/// CoM (static compensation of the part below the sensor): the point where the horizontal
/// moment of the total contact wrench vanishes. Empty when the vertical force is below 1 N.
/// gravity [m/s^2] > 0.
std::optional<Eigen::Vector2d> zmpFromFootWrenches(const std::array<Wrench, 2>& wrenches,
                                                   const std::array<Eigen::Vector3d, 2>& footCom,
                                                   const std::array<double, 2>& footMass, double gravity,
                                                   double height);

/// The same for the estimated state.
std::optional<Eigen::Vector2d> estimatedZmp(const EstimatedState& s, double gravity, double height);

/// The lowest of a foot's sole centre and its toe tip [m]: on the ground under a foot flat on it
/// and under one rolling on its toe (toe-off).
inline double lowestSolePoint(const FootState& foot) { return std::min(foot.sole.z(), foot.toeTip.z()); }

/// Foot f's sole height [m] measured from the other foot o, whose ground is at `otherGround` [m]:
///   otherGround + (z_f - z_o)
/// of the estimated soles. The leg kinematics between the feet do not drift; the estimate's own
/// height does on long walks (the leg odometry integrates it).
inline double soleHeightFromOtherFoot(const EstimatedState& s, int f, double otherGround) {
  return otherGround + (s.feet[f].sole.z() - s.feet[1 - f].sole.z());
}

}  // namespace wpg::controllers
