#pragma once
// Stages 3.1 and 4 of the paper: desired torso height and horizontal torso (RMT) motion from the
// three-mass model by spline collocation (Stage 5, the CoM, is linearCombination in walking_pattern.cpp).

#include <limits>
#include <vector>

#include "wpg/planner/collocation.h"
#include "wpg/planner/foot_motion.h"
#include "wpg/planner/piecewise_polynomial.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"
#include "wpg/planner/zmp.h"

namespace wpg::planner {

/// Stage 3.1: z_t,des(t), piecewise quintic with stationary control points at the step
/// boundaries t_0..t_n and at the end, each chosen so that the CoM of the three-mass model,
/// z_CoM = (m_t z_t + m_F (z_F,left + z_F,right)) / m, stands robot.comHeight above the stance
/// foot of the step that begins there (the last moved foot at t_n and at the end).
PiecewisePolynomial planTorsoHeight(const Scenario& scenario, const FootMotion& feet, const RobotParameters& robot);

/// The horizontal RMT motion of one collocation run.
struct HorizontalMotion {
  PiecewisePolynomial x_t, y_t;  ///< [m]
  double residualRmsX = 0.0;     ///< RMS of the residual of eq. (5), x axis [N m]
  double residualRmsY = 0.0;     ///< y axis [N m]
  std::vector<double> knots;     ///< collocation knots [s]
  /// Amplitudes (x, y) [m] of the ZMP's boundary corrections b_0 and b_n (zmpBoundaryShapes)
  /// that x_t, y_t were planned for; zero with ZmpEnds::kAsPlanned.
  Eigen::Vector2d zmpStartShift = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmpEndShift = Eigen::Vector2d::Zero();
};

/// Whether Stage 4 may move the ZMP near the ends to make the boundary conditions (6)
/// consistent with eq. (5) (the default), or collocates the ZMP of Stage 2 as it is (the paper).
enum class ZmpEnds { kCorrected, kAsPlanned };

/// Stage 4: x_t, y_t by collocation of eq. (5), alpha F'' + gamma F = tau with
///   alpha = m_t (z_t - z_ZMP),  gamma = -m_t (z''_t + g),
///   tau   = -F_ZMP m (z''_CoM + g) + sum_feet m_F [F_F (z''_F + g) - (z_F - z_ZMP) F''_F],
/// F = x or y: the moment balance of eq. (4) (upright torso, turning at most about z, whose
/// rotational terms Theta_t omega' + omega x Theta_t omega then have no x, y part) taken about the point
/// (0, 0, z_ZMP), where the contact force through the ZMP contributes exactly the paper's
/// T_cont,1 = y_ZMP m (z''_CoM + g), T_cont,2 = -x_ZMP m (z''_CoM + g), also when the ZMP is above
/// z = 0 (on the platform); with z_ZMP = 0 it is eq. (5) as printed. Exact, no linearisation.
/// Knots: collocationKnots(feet, dt_coll). Boundary conditions (6): standing still at both ends,
/// zero velocity and acceleration, and the position that balances the three-mass model over the
/// first and last ZMP (x_t = tau / gamma there).
///
/// These six conditions over-determine the BVP by two per axis: from rest, the unstable mode of
/// eq. (5) (time constant sqrt(z_t / g)) must be started by the ZMP itself, and at the end the
/// stable one must be stopped. A ZMP that simply starts towards the first stance foot cannot do
/// that, so collocation puts a large residual into the first and last interval (the model ZMP
/// 0.39 m off the plan on the platform). With ZmpEnds::kCorrected the ZMP gets two free amplitudes
/// per axis, c_0 b_0(t) + c_n b_n(t) (zmpBoundaryShapes, over the first and last double support):
/// tau is linear in the ZMP, so the motion is F_p + c_0 F_0 + c_n F_n from four collocations with
/// one set of coefficients, and (c_0, c_n) minimise the model-ZMP deviation within 1 s of the ends
/// (least squares). The result carries the amplitudes (zmpStartShift, zmpEndShift); the caller
/// moves the ZMP by them (shiftZmpAtBoundaries). The correction is what a robot at rest must do
/// anyway: move its ZMP away from where its CoM is to go, first.
///
/// With residualSamplesPerSegment > 0 the residual RMS is computed at that many samples per knot
/// interval, and every interval whose model-ZMP deviation |residual| / m (z''_CoM + g) exceeds
/// refineAbove [m] at its samples is split into ceil(deviation / refineAbove) parts (2 to 4) and the
/// whole collocated again with the amplitudes of the first knots, at most three times
/// (0 samples: no residual (NaN), no refinement). The deviation concentrates where tau is not
/// smooth (the ZMP's kinks, fast z_t): eq. (5) then asks for a jump of F''' that a C4 quintic
/// spline cannot make.
///
/// With a `lean`, tau also carries the torso's rotation (torsoMomentRate of torsoRotation):
/// tau_x -= L'_y, tau_y += L'_x.
HorizontalMotion collocateHorizontal(const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                                     const RobotParameters& robot, CollocationMode mode, double dt_coll,
                                     int residualSamplesPerSegment = 8, ZmpEnds ends = ZmpEnds::kCorrected,
                                     double refineAbove = std::numeric_limits<double>::infinity(),
                                     const TorsoLean& lean = {});

/// Where a replanned Stage 4 starts: the time t_r of the splice and the RMT's (F, F', F'') there,
/// per axis, from the plan being replaced [s, m, m/s, m/s^2].
struct HorizontalStart {
  double t = 0.0;
  BoundaryTriple x, y;
};

/// Stage 4 from a moving start, for replanning: eq. (5) collocated on `knots` (the first is
/// start.t, the last the end of the walk) with start.x, start.y as the boundary values at t_r and
/// standing still at the end (6). Quintic collocation takes F, F', F'' at t_r directly as the first
/// knot's triple, so the splice with the old plan is C2 by construction, and on the old plan's own
/// knots from t_r and with its inputs the remainder is the old solution itself (it satisfies every
/// equation of the shorter problem). Cubic collocation meets F, F', F'' at t_r as well (F' through
/// a virtual knot in the first interval) and reproduces its remainder too: the old spline is the
/// case without a break at that knot. Neither matches the third derivative at t_r: the splice is
/// C2, where a quintic plan is C4 elsewhere. With ZmpEnds::kAsPlanned (the default; a ZMP that
/// already carries its corrections, such as the plan's being replaced) the ZMP is taken as it is.
/// With kCorrected (a ZMP fresh from Stage 2 for changed steps) both corrections are fitted as in
/// collocateHorizontal, the start's with the moving shape of zmpBoundaryShapes: it sets the ZMP's
/// velocity at the splice to what the clamped start asks for (without it a changed next step
/// leaves the model ZMP up to 0.24 m off the plan just after the splice). Residual and refinement
/// as collocateHorizontal, except that the first knot interval is never split: knots crowded
/// against a clamped start make the quintic ring (0.6 m off in the unannounced-box scenario).
HorizontalMotion collocateHorizontalFrom(const HorizontalStart& start, std::vector<double> knots,
                                         const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                                         const RobotParameters& robot, CollocationMode mode,
                                         int residualSamplesPerSegment = 2,
                                         double refineAbove = std::numeric_limits<double>::infinity(),
                                         const TorsoLean& lean = {}, ZmpEnds end = ZmpEnds::kAsPlanned);

/// The collocation knots: every support phase of `feet` split into the fewest equal intervals
/// of at most dt_coll [s], so that the phase boundaries (the ZMP's control points, where tau has
/// kinks) are knots.
std::vector<double> collocationKnots(const FootMotion& feet, double dt_coll);

}  // namespace wpg::planner
