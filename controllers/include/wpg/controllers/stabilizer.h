#pragma once
// ZMP force feedback of the SIK layer: the control laws of control_laws.h applied in order to the
// IK targets of a planned sample, from the estimated state (never the simulator's):
//   1. torso-inclination feedback moves the desired ZMP (torsoInclinationZmpShift);
//   2. the desired ZMP and the centres of pressure per foot (distributeZmp);
//   3. foot admittance on the loaded feet (FootAdmittance);
//   4. force difference control in double support (ForceDifferenceControl);
//   5. landing: an early-loaded swing foot gives way (LandingControl);
//   6. early and late contact: a foot stops where it touches early, goes on down when late, and
//      the CoM follows the ground its feet found (TouchdownControl, updateTouchdown), until a
//      replan from the landed foothold takes the offset and GroundFrame's delta over (footholdMoved);
//   7. re-anchoring of the plan to the estimated feet (PlanAnchor), and in height to the ground
//      the landed feet were measured on (GroundFrame);
//   8. CoM-ZMP feedback on the CoM target (ComZmpFeedback).
// Gains and bounds: StabilizerParameters (parameters.h).

#include <Eigen/Geometry>
#include <array>

#include "wpg/controllers/control_laws.h"
#include "wpg/controllers/estimated_state.h"
#include "wpg/controllers/inverse_kinematics.h"
#include "wpg/controllers/parameters.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::controllers {

class Stabilizer {
 public:
  /// gravity [m/s^2] > 0, for the weight compensation of the feet in the measured ZMP.
  Stabilizer(const planner::RobotParameters& robot, const StabilizerParameters& parameters, double gravity);

  /// Modifies `targets` (planned for `sample`) from the estimated state; once per control step
  /// of length dt [s].
  void update(const planner::PatternSample& sample, const EstimatedState& state, double dt, IkTargets& targets);

  /// The desired ZMP of the last update (x, y) [m]: the planned ZMP moved with the estimated
  /// loaded feet and by the torso-inclination feedback — what the force feedback makes the ZMP follow.
  const Eigen::Vector2d& desiredZmp() const { return distribution_.zmp; }
  /// The ZMP measured by the F/T sensors in the estimated world frame (empty without load).
  const std::optional<Eigen::Vector2d>& measuredZmp() const { return measuredZmp_; }
  /// A foot's early/late contact height offset dz [m] (0 left, 1 right).
  double touchdownOffset(int foot) const { return touchdown_[foot].offset(); }
  /// The ground foot `foot` is believed to stand on, beyond its plan's and its touchdown offset:
  /// measured from the other foot once it landed (GroundFrame) [m].
  double groundError(int foot) const { return ground_.error(foot); }
  /// From this tick on the plan has foot `foot` dz [m] higher (a replan from where it landed,
  /// planner::FootholdCorrection): GroundFrame gives back the part of dz its delta held and the
  /// touchdown offset the rest (the plan's CoM rose by the share of dz, replanWalkingPattern).
  void footholdMoved(int foot, double dz);
  /// Foot `foot`'s next planned touchdown is at height z [m] on the planned terrain box `box`
  /// (planner::boxUnder, -1 none), set at its lift-off; while it stands flat, where it stands
  /// (GroundFrame).
  void setFoothold(int foot, double z, int box) { foothold_[foot] = {z, box}; }
  /// From the next update on (`lower` true), the CoM follows the lower of the grounds its feet
  /// found, not their load-weighted mean: standing on two levels after a stop at a blocked foot
  /// (trip_stop.h), where the lower leg limits the height, as Stage 3.2's bounds do in a plan; false
  /// when a plan that knows both levels takes over (the walk on).
  void followLowerFoot(bool lower) { followLower_ = lower; }

 private:
  /// Step 6: the feet's heights by their early/late contact offsets, the CoM by the
  /// load-weighted mean of them.
  void updateTouchdown(const planner::PatternSample& sample, const EstimatedState& state, double dt,
                       IkTargets& targets);
  /// Step 7's heights: the feet's and the CoM's shifts from the ground the landed feet were
  /// measured on (GroundFrame).
  void updateGround(const planner::PatternSample& sample, const EstimatedState& state, double dt, IkTargets& targets);

  const planner::RobotParameters& robot_;
  StabilizerParameters k_;
  double gravity_;
  std::array<FootAdmittance, 2> admittance_;
  ForceDifferenceControl forceDifference_;
  std::array<LandingControl, 2> landing_;
  std::array<TouchdownControl, 2> touchdown_;
  PlanAnchor anchor_;
  GroundFrame ground_;
  struct Foothold {
    double z = 0.0;  // [m]
    int box = -1;    // planner::boxUnder
  };
  std::array<Foothold, 2> foothold_;
  ComZmpFeedback comZmp_;
  ZmpDistribution distribution_;
  std::optional<Eigen::Vector2d> measuredZmp_;
  bool followLower_ = false;
};

}  // namespace wpg::controllers
