#pragma once
// Stage 1 of the paper: foot motion between the footholds of a scenario.
//
// Time line: step i occupies [t_i, t_{i+1}], T_step,i = t_{i+1} - t_i, with double support (DS)
// in its first 20 % and single support (SS) in the rest; the scenario's final double support
// follows the last step. Every trajectory is piecewise quintic with stationary control points
// (zero velocity and acceleration), hence C2 (Fig. 4).
//
// Conventions (those of eqs. (1)-(3)). A foot's reference point is the centre of its sole
// rectangle; x forward, y left, z up in the foot frame. Pitch angles are right-handed about the
// foot's y axis: positive lowers the toes (raises the heel). phi_F is the toe-segment
// inclination; the heel segment, which carries the ankle and the reference point, is pitched by
// alpha = phi_F - phi_T, so phi_T, the toe-joint angle, is negative in toe-off (heel raised
// above the flat toe); phi_T,max of the heuristic is its magnitude.
//
// Per step the swing foot (paper's heuristics, Sec. IV Stage 1):
//   DS:  toe-off, phi_T: 0 -> -phi_T,max (heel segment turns about the toe joint, toe flat);
//   SS:  phi_T: -phi_T,max -> 0 by mid-SS; phi_F: 0 -> -phi_F,max (toes up: heel strike on an
//        early contact) at 75 % of SS -> 0 at 90 % (flat for the vertical descent: back to 0 only
//        at touchdown, the heel would dip below the ground before it); x, y: lift-off -> foothold by 90 % of
//        SS, then the foot comes down vertically (a real foot touching down early still lands on
//        its foothold: the closed loop needs this); yaw: lift-off -> foothold;
//        z: lift-off -> z_F,max at mid-SS -> foothold height. Onto a higher foothold the foot
//        rises first (z_F,max at 40 % of SS, x, y from 25 %), onto a lower one it travels first
//        (x, y done at 75 %, z_F,max at 60 %), so the sole clears the edge in between.
// In DS the reference point moves on the chord of its toe-off arc about the toe joint (radius
// r ~ 6 cm for LOLA), with the same quintic time scaling as phi_T: it deviates from the arc by at
// most r (1 - cos(phi_T,max / 2)), 0.2 mm at 10 degrees of toe-off, 2 mm at 30 degrees.

#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "wpg/planner/piecewise_polynomial.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"

namespace wpg::planner {

/// phi_F,max,i = asin(0.1 rad/m * L_step,i) [rad]; L_step [m] is the horizontal travel of the
/// swing foot in single support. Requires |0.1 L_step| <= 1.
double maxFootRotation(double stepLength);

/// Delta phi_T,i,<-> = pi/18 (|L_step| - L_foot) / (0.8 m - L_foot) for |L_step| >= 2 L_foot, else 0.
double toeAngleForStepLength(double stepLength, double footLength);

/// Delta phi_T,i,^ = max(3 rad/m (z_F,i+1 - z_F,i), 0).
double toeAngleForStepUp(double heightChange);

/// phi_T,max,i = Delta phi_T,<-> + Delta phi_T,^, and 0 when stepping down (no toe use for
/// stepping down, as in the paper).
double maxToeAngle(double stepLength, double heightChange, double footLength);

/// Delta z_F,comp,i = (L_foot / 2) sin(phi_F,max,i): how far the heel of a foot pitched by
/// phi_F,max hangs below its reference point.
double footRotationCompensation(double maxRotation, double footLength);

/// z_F,max,i = max(z_F,i, z_F,i+1) + Delta z_step + Delta z_F,comp,i [m].
double maxFootHeight(double zFrom, double zTo, double stepHeight, double compensation);

/// The terrain boxes under the sole's path from `from` to `to`: the sole swept along the straight
/// line between the footholds, turned to either foothold's yaw.
struct TerrainAlongSwing {
  double highest = -std::numeric_limits<double>::infinity();  ///< the highest top, -inf if none [m]
  bool edge = false;               ///< a box's edge is under the path (not inside every box it meets)
  std::vector<std::size_t> boxes;  ///< the boxes the path meets (indices into the terrain)
};
/// planFootMotion uses it twice: where the path crosses an edge, the swing foot travels only while
/// its sole is 1 cm above every edge under it; where the highest top is above both footholds, the
/// swing clears it as it clears an edge stepping up.
TerrainAlongSwing terrainAlongSwing(const FootPose& from, const FootPose& to, const std::vector<TerrainBox>& terrain,
                                    const FootGeometry& foot);

/// The heuristic values of one step (for diagnostics and Fig. 4).
struct StepHeuristics {
  double stepLength = 0.0;       ///< L_step,i [m]
  double maxFootRotation = 0.0;  ///< phi_F,max,i [rad]
  double maxToeAngle = 0.0;      ///< phi_T,max,i [rad]
  double maxFootHeight = 0.0;    ///< z_F,max,i [m]
};

/// One foot's planned motion; every member is C2 in time.
struct FootTrajectory {
  PiecewisePolynomial x, y, z;  ///< reference point [m]
  PiecewisePolynomial yaw;      ///< about z [rad]
  PiecewisePolynomial phi_F;    ///< toe-segment inclination [rad]
  PiecewisePolynomial phi_T;    ///< toe-joint angle [rad], <= 0 (toe-off)

  Eigen::Vector3d position(double t, int derivative = 0) const;
  /// Orientation of the heel segment: Rz(yaw) Ry(phi_F - phi_T). Because yaw turns about the
  /// fixed z axis, this is SLERP between the footholds' orientations driven by the quintic yaw
  /// time scaling.
  Eigen::Quaterniond orientation(double t) const;
};

/// Which feet carry the robot in [start, end).
struct SupportPhase {
  double start = 0.0, end = 0.0;  ///< [s]
  bool doubleSupport = true;
  Side stance = Side::kLeft;  ///< SS: the foot on the ground; DS: the foot that stays (front)
  int step = -1;              ///< index of the step, -1 for the final double support
};

/// A foothold moved by a replan at time t (replanWalkingPattern with a FootholdCorrection): from t
/// on the standing foot's planned height is dz higher than before it, a step in the plan that the
/// controller takes over from its own height offset at the same instant.
struct FootholdCorrection {
  Side side = Side::kLeft;
  double dz = 0.0;  ///< [m]
  double t = 0.0;   ///< [s], a step boundary
};

struct FootMotion {
  FootTrajectory left, right;
  std::vector<double> stepTimes;           ///< t_j .. t_n [s] (j = firstStep)
  std::vector<SupportPhase> phases;        ///< DS, SS, DS, SS, ..., final DS (from step j's on)
  std::vector<StepHeuristics> heuristics;  ///< one per step, from step j on
  double endTime = 0.0;                    ///< [s]
  /// j: the walk's index of stepTimes[0] and heuristics[0]; the steps before it are trimmed
  /// (trimmedBefore: a long walk replanned online keeps only its recent past). 0 for a plan.
  std::size_t firstStep = 0;
  /// The footholds moved by replans, in time order (the trimmed past's dropped).
  std::vector<FootholdCorrection> corrections;

  const FootTrajectory& foot(Side side) const { return side == Side::kLeft ? left : right; }
  /// t_k [s] for the walk's step boundary k, j <= k <= n (InvalidArgumentError otherwise).
  double stepTime(std::size_t k) const;
  /// n: the walk's number of steps, the trimmed ones included.
  std::size_t stepCount() const { return firstStep + stepTimes.size() - 1; }
};

/// Stage 1: both feet's trajectories for the scenario's foothold sequence.
FootMotion planFootMotion(const Scenario& scenario, const RobotParameters& robot);

}  // namespace wpg::planner
