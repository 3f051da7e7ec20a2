#pragma once
// The closed loop of Fig. 2: the planned ideal task-space trajectories drive the simulated robot
// through the inverse kinematics at the simulation's rate (1 kHz).

#include <functional>
#include <string>

#include "wpg/controllers/inverse_kinematics.h"
#include "wpg/controllers/stabilizer.h"
#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/simulation.h"

namespace wpg::controllers {

/// | field       | unit | meaning                                                          |
/// |-------------|------|------------------------------------------------------------------|
/// | settleTime  | s    | blend from the start pose to the plan's first pose before walking |
/// | holdTime    | s    | standing on after the plan's end                                 |
/// What one control step saw and did, for logs (world frame, SI units).
struct StepRecord {
  double t = 0.0;  ///< plan time [s]
  const planner::PatternSample* plan = nullptr;
  const IkTargets* targets = nullptr;           ///< after the stabiliser
  const sim::Simulation* simulation = nullptr;  ///< measured state after the step
};

struct ClosedLoopOptions {
  double settleTime = 1.5;
  double holdTime = 1.0;
  IkParameters ik;
  StabilizerParameters stabilizer;
  bool stabilize = true;  ///< false: the plan is replayed through the IK without force feedback
  sim::FallCriteria fall;
  double until = -1.0;                            ///< stop at this plan time [s] (negative: the plan's end + holdTime)
  std::function<void(const StepRecord&)> onStep;  ///< called after every step of the plan, if set
};

struct ClosedLoopSummary {
  sim::FallStatus fall;                ///< reason kNone: completed
  double simulatedTime = 0.0;          ///< [s], from the start of the plan
  double realTimeFactor = 0.0;         ///< simulated / wall-clock time
  double maxTorsoRollError = 0.0;      ///< IMU vs planned (upright) [rad]
  double maxTorsoPitchError = 0.0;     ///< [rad]
  double zmpTrackingRms = 0.0;         ///< measured (F/T) vs planned ZMP, world frame [m]
  double zmpTrackingRmsDesired = 0.0;  ///< measured vs the stabiliser's desired ZMP [m] (stabilised runs)
  double maxIkFootError = 0.0;         ///< [m]
  double maxIkComError = 0.0;          ///< [m]
  double minKneeReserve = 0.0;         ///< least distance of a knee to its flexion limits [rad]
  double minAnkleReserve = 0.0;        ///< least distance of an ankle pitch to its limits [rad]
  double maxLandingError = 0.0;        ///< largest horizontal distance of a landed foot from its foothold [m]
  /// Largest vertical angular momentum about the CoM of the commanded motion, with the arms' null-
  /// space motion and as it would be without [N m s].
  double maxVerticalMomentum = 0.0, maxVerticalMomentumWithoutArms = 0.0;
  double maxFootYawTorque = 0.0;  ///< largest |yaw torque| measured at a loaded foot [N m]
};

/// Runs `pattern` on `simulation` (placed so that its feet stand where the plan starts).
ClosedLoopSummary runClosedLoop(const planner::WalkingPattern& pattern, const planner::RobotParameters& robot,
                                sim::Simulation& simulation, const ClosedLoopOptions& options);

}  // namespace wpg::controllers
