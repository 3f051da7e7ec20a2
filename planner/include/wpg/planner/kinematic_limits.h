#pragma once
// Stage 3.2 of the paper: limits of the torso height from the simplified sagittal leg model
// (Fig. 6 left, eqs. (1)-(3)), and z_t(t) projected into them.

#include <optional>
#include <vector>

#include "wpg/planner/foot_motion.h"
#include "wpg/planner/piecewise_polynomial.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/torso_motion.h"

namespace wpg::planner {

/// The sagittal-plane data of one leg at one instant (paper symbols, SI units): toe tip
/// (x_F, z_F), toe-segment inclination phi_F, toe-joint angle phi_T, torso inclination phi_t and
/// the torso's horizontal position x_t, all in the leg's sagittal plane.
struct SagittalLeg {
  double x_F = 0.0, z_F = 0.0, phi_F = 0.0, phi_T = 0.0, phi_t = 0.0, x_t = 0.0;
};

/// The joint angles and torso height for ankle flexion phi_A, if the leg reaches x_t.
struct LegPose {
  bool reachable = false;                        ///< |xi| <= 1 in eq. (3)
  double phi_A = 0.0, phi_K = 0.0, phi_H = 0.0;  ///< [rad]
  double z_t = 0.0;                              ///< eq. (2) [m]
};

/// Eqs. (1)-(3): with alpha = phi_F - phi_T, beta = alpha - phi_A, gamma = phi_K - beta,
///   phi_K = beta + asin(xi),  xi = (x_A - x_t) / l6 + (l5 / l6) sin(beta) + (l7 / l6) sin(phi_t),
///   z_t = z_F + l1 cos(phi_F) + l2 sin(phi_F) + l3 sin(alpha) + l4 cos(alpha) + l5 cos(beta)
///         + l6 cos(gamma) + l7 cos(phi_t),
/// with x_A = x_F + l1 sin(phi_F) - l2 cos(phi_F) - l3 cos(alpha) + l4 sin(alpha) the ankle, and
/// phi_H = beta - phi_K - phi_t.
LegPose legPoseFromAnkle(const SagittalLeg& leg, const LegModel& model, double phi_A);

/// z_t,min and z_t,max over the ankle angles whose knee and hip angles are within their limits,
/// exactly (the paper samples phi_A): z_t(phi_A) is smooth where the leg reaches, and its only
/// stationary points are the stretched knee (phi_K = 0; dz_t / dbeta = 0 <=> sin(phi_K) = 0), so
/// the extrema are there or on the boundary of the feasible set: an end of the ankle range, or
/// a root of a limit (reach |xi| = 1, the hip's and the knee's bounds on xi, the knee's branch),
/// each in closed form. `feasible` is false when no ankle angle is within all limits.
struct HeightLimits {
  double zMin = 0.0, zMax = 0.0;              ///< [m]
  double phi_AAtMin = 0.0, phi_AAtMax = 0.0;  ///< the ankle angles where they are attained [rad]
  bool feasible = false;
};
HeightLimits torsoHeightLimits(const SagittalLeg& leg, const LegModel& model);

/// The previous method's bound (Buschmann et al., as the paper describes it): z_t,max of the leg
/// with its knee fully stretched (phi_K = 0), at whatever ankle angle that takes and ignoring the
/// joints' ranges, and no lower bound (zMin = -inf). With the knee stretched gamma = -beta, so
/// xi = -sin(beta) = c0 + (l5 / l6) sin(beta) fixes beta (the hip straight above or beside the
/// ankle), and z_t = z_A + (l5 + l6) cos(beta) + l7 cos(phi_t). Infeasible where even the
/// stretched leg does not reach x_t. An approximation of that method, whose parametric torso-height
/// optimisation the paper does not give in full.
HeightLimits stretchedKneeLimits(const SagittalLeg& leg, const LegModel& model);

/// Which bounds Stage 3.2 projects z_t,des into: the paper's exact kinematic limits, or the
/// previous method's stretched-knee upper bound (stretchedKneeLimits).
enum class VerticalBounds { kLimits, kStretched };

/// The result of Stage 3.2, with the diagnostics of Fig. 7.
struct TorsoHeight {
  PiecewisePolynomial z_t;            ///< C4 quintic [m]
  std::vector<double> controlTimes;   ///< t_k, every 0.1 s [s]
  std::vector<double> zMin, zMax;     ///< combined limits of both legs at t_k [m]
  std::vector<double> controlValues;  ///< z_t(t_k) after projection and gradient limit [m]
  std::vector<bool> overlapping;      ///< the limits (with safety) overlap at t_k
};

/// The sagittal data of `foot` at time t for the torso at horizontal position (x_t, y_t) with its
/// z axis along `torsoAxis` (world; upright by default), expressed in the foot's vertical plane
/// along its yaw: phi_t is the torso axis's inclination projected onto that plane.
SagittalLeg sagittalLeg(const FootTrajectory& foot, double t, double x_t, double y_t, const RobotParameters& robot,
                        const Eigen::Vector3d& torsoAxis = Eigen::Vector3d::UnitZ());

/// Stage 3.2: control points every dt (0.1 s in the paper) from z_t,des (for each leg with the
/// torso's inclination of torsoRotation(feet, lean, t_k) in its plane), projected into
/// [z_t,min + z_t,safety, z_t,max - z_t,safety] (the mean of the limits where they overlap),
/// the change between neighbours limited to g dt^2 / 2 (so z_t never has to fall faster than
/// gravity allows), interpolated by a C4 quintic spline with z_t,des's end values and zero end
/// velocity and acceleration. With VerticalBounds::kStretched the limits are stretchedKneeLimits.
/// With `start` (a replan's splice: the old plan's z_t, z_t', z_t'' at the first control point
/// [m, m/s, m/s^2]) the spline starts with that state instead of standing at z_t,des, so the
/// splice is C2.
TorsoHeight planTorsoHeightWithinLimits(const FootMotion& feet, const HorizontalMotion& provisional,
                                        const PiecewisePolynomial& z_t_des, const RobotParameters& robot, double dt,
                                        const TorsoLean& lean = {}, VerticalBounds bounds = VerticalBounds::kLimits,
                                        const std::optional<BoundaryTriple>& start = std::nullopt);

}  // namespace wpg::planner
