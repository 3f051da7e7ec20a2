#pragma once
// The walking-pattern generator: Stages 1-5 of the paper in the order of Fig. 3, and the ideal
// task-space trajectories they produce, sampled at any time.

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "wpg/planner/foot_motion.h"
#include "wpg/planner/kinematic_limits.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"
#include "wpg/planner/torso_motion.h"
#include "wpg/planner/torso_orientation.h"
#include "wpg/planner/zmp.h"

namespace wpg::planner {

/// | field                 | unit | meaning                                           |
/// |-----------------------|------|---------------------------------------------------|
/// | collocation           |      | Stage 4 method (the scenario's by default)        |
/// | provisionalSpacing    | s    | knot spacing of Stage 4.1 (paper: 0.2 s)          |
/// | collocationSpacing    | s    | knot spacing of Stage 4.2 (paper: 0.1 s)          |
/// | controlPointSpacing   | s    | z_t control points of Stage 3.2 (paper: 0.1 s)    |
/// | residualSamples       |      | residual samples per knot interval of Stage 4.2   |
/// |                       |      | (midpoints of equal parts; 2: at 1/4 and 3/4)     |
/// | zmpEnds               |      | Stage 4 may correct the ZMP at the ends (default) |
/// | refineAbove           | m    | Stage 4.2 splits knot intervals whose model-ZMP   |
/// |                       |      | deviation exceeds this (at the residual samples)  |
/// | vertical              |      | Stage 3.2's bounds: the exact kinematic limits    |
/// |                       |      | (default) or the previous method's stretched knee |
///
/// The residual vanishes at the knots (the collocation sites), so in between it peaks near the
/// middle: samples at 1/4 and 3/4 see about 3/4 of a parabola's peak. With 2 samples and 10 mm the
/// shipped plans keep their model ZMP within 12.6 mm of the planned one every 1 ms (with 4 samples
/// within 10.1 mm, at a third more work for the whole plan; see the README's runtime section).
struct PlannerOptions {
  CollocationMode collocation = CollocationMode::kQuintic;
  double provisionalSpacing = 0.2;
  double collocationSpacing = 0.1;
  double controlPointSpacing = 0.1;
  int residualSamples = 2;
  ZmpEnds zmpEnds = ZmpEnds::kCorrected;
  double refineAbove = 0.01;
  VerticalBounds vertical = VerticalBounds::kLimits;
  /// The paper's Stage 4 (`--zmp-ends as-planned`): Stage 2's ZMP as it is, no boundary
  /// corrections and no knot refinement.
  void useZmpAsPlanned() {
    zmpEnds = ZmpEnds::kAsPlanned;
    refineAbove = std::numeric_limits<double>::infinity();
  }
};

/// Wall-clock time of each stage of one plan [s], in the paper's order.
struct StageTimes {
  double footMotion = 0.0;              ///< Stage 1
  double zmp = 0.0;                     ///< Stage 2
  double torsoHeightDesired = 0.0;      ///< Stage 3.1
  double provisionalCollocation = 0.0;  ///< Stage 4.1
  double torsoHeightLimits = 0.0;       ///< Stage 3.2
  double collocation = 0.0;             ///< Stage 4.2
  double com = 0.0;                     ///< Stage 5
  double total() const {
    return footMotion + zmp + torsoHeightDesired + provisionalCollocation + torsoHeightLimits + collocation + com;
  }
};

/// Position, velocity and acceleration of a point [m, m/s, m/s^2].
struct PointMotion {
  Eigen::Vector3d position, velocity, acceleration;
};

struct FootSample {
  PointMotion motion;                                               ///< reference point (sole centre)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< heel segment
  double phi_F = 0.0;                                               ///< toe-segment inclination [rad]
  double phi_T = 0.0;                                               ///< toe-joint angle [rad]
  bool inContact = false;                                           ///< planned ground contact
};

/// The ideal task-space trajectories at one instant.
struct PatternSample {
  double t = 0.0;
  FootSample left, right;
  /// torsoRotation: turned about z by the torso yaw psi_t (the mean of both feet's yaw), leaning
  /// by the scenario's pitch and roll.
  Eigen::Quaterniond torsoOrientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d torsoAngularVelocity = Eigen::Vector3d::Zero();      ///< world frame [rad/s]
  Eigen::Vector3d torsoAngularAcceleration = Eigen::Vector3d::Zero();  ///< world frame [rad/s^2]
  PointMotion rmt;                                                     ///< reduced model torso
  PointMotion com;                                                     ///< centre of mass of the three-mass model
  Eigen::Vector3d zmp;                                                 ///< reference ZMP [m]
  bool doubleSupport = true;
  Side stance = Side::kLeft;
  const Polygon* supportPolygon = nullptr;  ///< of the current phase (owned by the pattern)
  /// The left foot's share of the normal force, where a sample states it (not the plan's: the SIK's
  /// stop at a blocked foot, whose ZMP lies ahead of the stance foot, controllers/trip_stop.h).
  std::optional<double> loadShare;
};

/// The left foot's share of the normal force: the sample's loadShare if it states one, else by the
/// plan: in double support where the planned ZMP p
/// lies between the planned feet l, r, clamp((p - r).(l - r) / |l - r|^2, 0, 1); in single
/// support 1 or 0. (The stabiliser's split, controllers::distributeZmp, and a replan's torso lift
/// for a moved foothold, replanWalkingPattern.)
double leftLoadShare(const PatternSample& sample);

/// The three-mass model's ZMP of a planned sample: eq. (4), point masses m_t at the RMT and m_F
/// at each foot's reference point, and the torso's rotation (torsoMomentRate, L' =
/// Theta_w omega' + omega x Theta_w omega), on the plane z = z_ZMP of the planned ZMP:
///   x = [sum_i m_i (x_i (z''_i + g) - (z_i - z_ZMP) x''_i) - L'_y] / sum_i m_i (z''_i + g),
///   y = [sum_i m_i (y_i (z''_i + g) - (z_i - z_ZMP) y''_i) + L'_x] / sum_i m_i (z''_i + g).
Eigen::Vector2d modelZmp(const PatternSample& sample, const RobotParameters& robot);

/// How far the plan's ZMP is from the ZMP its own motion produces (modelZmp), sampled every dt.
struct ModelZmpCheck {
  double maxDeviation = 0.0;   ///< largest |model - planned| [m]
  double timeOfMax = 0.0;      ///< where [s]
  double rms = 0.0;            ///< RMS of the deviation [m]
  bool leavesSupport = false;  ///< the model ZMP leaves the phase's support polygon (the soles,
                               ///< not shrunk by the ZMP margin) somewhere
  double firstOutside = 0.0;   ///< the first such time [s]
  double rmsInside = 0.0;      ///< RMS without the first and the last 0.1 s [m]
  double maxInside = 0.0;      ///< largest deviation without them [m]
};

class WalkingPattern {
 public:
  WalkingPattern(FootMotion feet, ZmpPlan zmp, TorsoHeight torsoHeight, HorizontalMotion horizontal,
                 std::array<PiecewisePolynomial, 3> com, StageTimes times, TorsoLean lean = {});

  double endTime() const { return feet_.endTime; }
  /// Where the trajectories begin: 0, or later for a pattern trimmedBefore [s].
  double startTime() const;
  /// The trajectories at t in [startTime(), endTime()].
  PatternSample sample(double t) const;

  const FootMotion& feet() const { return feet_; }
  const ZmpPlan& zmp() const { return zmp_; }
  const TorsoHeight& torsoHeight() const { return torsoHeight_; }
  const HorizontalMotion& horizontal() const { return horizontal_; }
  const PiecewisePolynomial& com(int axis) const { return com_[axis]; }
  const StageTimes& stageTimes() const { return times_; }
  const TorsoLean& torsoLean() const { return lean_; }

  /// Smallest distance of z_t to z_t,min or z_t,max over the control points where the limits
  /// do not overlap [m] (negative: a limit is exceeded).
  double minimumLimitDistance() const;
  /// The step (index into the scenario's steps) under way at time t; -1 in the final double support.
  int stepAt(double t) const;

 private:
  std::size_t phaseAt(double t) const;

  FootMotion feet_;
  ZmpPlan zmp_;
  TorsoHeight torsoHeight_;
  HorizontalMotion horizontal_;
  std::array<PiecewisePolynomial, 3> com_;
  StageTimes times_;
  TorsoLean lean_;
};

/// The pattern from t on (startTime() <= t < endTime()), for a plan that only the present and the
/// future read: every trajectory from its segment that holds t (trimmedBefore), z_t's control points
/// and the collocation knots from the last one at or before t; the feet's step times, phases and
/// heuristics and the ZMP's control points and support polygons whole (a few numbers per step,
/// indexed by step and phase). The online WPG keeps its plan in force so: memory and replanning
/// time independent of the walk's length (online_planner.h).
WalkingPattern trimmedBefore(const WalkingPattern& pattern, double t);

/// The pattern p(t - dt): every trajectory, step time, phase, control point time, knot and
/// foothold correction moved by dt [s] (finite; InvalidArgumentError otherwise). A walk planned
/// from standing to start at plan time dt (the walk on after a stop, trip_stop.h).
WalkingPattern shiftedInTime(const WalkingPattern& pattern, double dt);

/// Samples the pattern every dt [s] (> 0; InvalidArgumentError otherwise).
ModelZmpCheck checkModelZmp(const WalkingPattern& pattern, const RobotParameters& robot, double dt);

/// How far the model ZMP may be from the planned ZMP in a plan that is consistent with its model [m].
constexpr double kModelZmpTolerance = 0.025;

/// How messages name step k of a scenario: "steps[k]" (the file's field), and "the final double
/// support" for -1.
std::string stepName(int step);

/// A limit or consistency condition a plan breaks, where.
struct PlanViolation {
  double time = 0.0;  ///< [s]
  int step = -1;      ///< the step at `time` (-1: the final double support)
  std::string what;   ///< the limit, with the numbers
};

/// The conditions `pattern` breaks: the model ZMP farther than kModelZmpTolerance from the planned
/// ZMP (the worst time) or outside the support polygon (the first time) by `check`, z_t beyond
/// z_t,min or z_t,max or the two crossing at a control point (the worst one). Empty: none. The
/// paper's Stage 4 (ZmpEnds::kAsPlanned) breaks the first at its ends (planner.md).
std::vector<PlanViolation> planViolations(const WalkingPattern& pattern, const ModelZmpCheck& check);

/// The largest jump of the lateral CoM jerk d^3 y_CoM/dt^3 at a breakpoint of its spline [m/s^3]:
/// zero for C4-smooth quintic collocation between foot-motion control points, not for cubic (Fig. 8).
double lateralJerkJump(const WalkingPattern& pattern);

/// The plan's consistency with its model and its limits by name with unit, in the order `wpg plan
/// --summary` writes them (Python's Plan.diagnostics): end_time[s], knots, the eq. (5) residual
/// RMS, the z_t limits' least distance and overlaps, `check`'s model-ZMP deviations [mm]
/// (model_zmp_leaves_support 1 or 0) and lateral_jerk_jump[m/s3].
std::vector<std::pair<std::string, double>> planDiagnostics(const WalkingPattern& pattern, const ModelZmpCheck& check);

/// Stages 1, 2, 3.1, 4.1, 3.2, 4.2, 5 (Fig. 3), each timed.
WalkingPattern planWalkingPattern(const Scenario& scenario, const RobotParameters& robot,
                                  const PlannerOptions& options);

}  // namespace wpg::planner
