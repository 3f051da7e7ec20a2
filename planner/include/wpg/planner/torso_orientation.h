#pragma once
// The torso's planned orientation (not in the paper, which walks straight and upright): its yaw
// follows the feet, its lean (pitch, roll) is the scenario's.

#include <Eigen/Core>
#include <array>

#include "wpg/planner/foot_motion.h"
#include "wpg/planner/scenario.h"

namespace wpg::planner {

/// The torso yaw psi_t(t) [rad] and its first two derivatives: the mean of both feet's yaw,
///   psi_t = (psi_l + psi_r) / 2 (Stage 1 keeps both feet's yaw within pi of each other),
/// as smooth as the feet's yaw (C2: quintic time scalings with zero rate and acceleration at the
/// step boundaries; constant while both feet stand).
std::array<double, 3> torsoYaw(const FootMotion& feet, double t);

/// The torso's rotation at one instant: R (torso to world), and the angular velocity omega and
/// acceleration omega' in the world frame [rad/s, rad/s^2].
struct TorsoRotation {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d omegaDot = Eigen::Vector3d::Zero();
};

/// R = Rz(psi_t) Ry(theta) Rx(phi): the torso yaw psi_t (torsoYaw), then the lean, pitch theta
/// about the torso's y axis (positive: forward, the top towards +x of the torso) and roll phi
/// about its x axis. The lean rises from upright to `lean` over the first double support (the
/// robot stands there) by the quintic 10 s^3 - 15 s^4 + 6 s^5, s = t / T_DS, with zero rate and
/// acceleration at both ends, and is held after. With
/// omega = psi' z + Rz theta' y + Rz Ry phi' x, omega' follows by differentiating each term
/// (d/dt (Q v) = w_Q x Q v + Q v' for a frame Q turning at w_Q).
TorsoRotation torsoRotation(const FootMotion& feet, const TorsoLean& lean, double t);

/// The rate of the torso's angular momentum about its centre [N m], the rotational part of
/// eq. (4): Theta_w omega' + omega x Theta_w omega with Theta_w = R Theta_t R^T (Theta_t in the
/// torso frame). For an upright torso turning about z (a principal axis) it is vertical.
Eigen::Vector3d torsoMomentRate(const TorsoRotation& rotation, const Eigen::Matrix3d& inertia);

}  // namespace wpg::planner
