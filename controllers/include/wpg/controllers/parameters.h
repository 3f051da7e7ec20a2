#pragma once
// Every parameter of the SIK layer (estimation, stabiliser, inverse kinematics), without MuJoCo:
// config/ fills these from models/lola/controller.yaml. The defaults are the shipped values. SI
// units throughout.

namespace wpg::controllers {

/// Resolved-rate inverse kinematics (inverse_kinematics.h).
///
/// | field             | unit      | meaning                                                 |
/// |-------------------|-----------|---------------------------------------------------------|
/// | footGain          | 1/s       | feedback gain on the foot position/orientation error     |
/// | comGain           | 1/s       | feedback gain on the CoM error                           |
/// | torsoGain         | 1/s       | feedback gain on the torso orientation error             |
/// | damping           | 1         | lambda of the damped least squares                       |
/// | postureGain       | 1/s       | null-space pull towards the home posture                 |
/// | limitGain         | rad/s     | null-space push away from a joint limit, at the limit    |
/// | limitMargin       | rad       | distance to a limit where that push starts               |
/// | armMomentumGain   | 1         | k_arms, share of L_z the arms cancel per step (0: off)   |
/// | armRegularisation | (N m s)^2 | mu, keeps the arm rates bounded for small a              |
struct IkParameters {
  double footGain = 200.0;
  double comGain = 200.0;
  double torsoGain = 30.0;
  double damping = 0.02;
  double postureGain = 2.0;
  double limitGain = 1.0;
  double limitMargin = 0.1;
  double armMomentumGain = 0.5;
  double armRegularisation = 0.01;
};

/// The stabiliser's control laws (control_laws.h, stabilizer.h).
///
/// | field           | unit        | meaning                                                |
/// |-----------------|-------------|--------------------------------------------------------|
/// | torsoTiltGain   | m/rad       | K_phi, desired ZMP shift per torso tilt error           |
/// | torsoRateGain   | m s/rad     | K_omega, desired ZMP shift per torso tilt rate          |
/// | maxZmpShift     | m           | bound of the torso feedback's ZMP shift                 |
/// | admittance      | rad/(N m s) | K_a, foot rotation rate per torque error                |
/// | admittanceLeak  | s           | T_a, the rotation's return to the plan                  |
/// | forceGain       | m/(N s)     | K_f, foot height rate per normal-force error            |
/// | forceLeak       | s           | T_f                                                     |
/// | landingGain     | m/(N s)     | K_land, rise rate of a swing foot loaded early          |
/// | lateContactDepth | m          | a late foot goes on down at most this far below the plan |
/// | touchdownRelease | s          | an early/late offset's return to 0 in the next descent (0: kept) |
/// | edgeContactSpeed | m/s        | faster (the plan's foot, horizontally): the F/T alone means touching (0: never) |
/// | zmpGain         | 1/s         | K_zmp, CoM target rate per ZMP error                    |
/// | comGain         | 1/s         | K_com, CoM target rate per CoM error (> K_zmp)          |
/// | zmpLeak         | s           | T_c                                                     |
/// | maxRotation     | rad         | bound of the foot rotation modification                 |
/// | maxComShift     | m           | bound of the CoM modification                           |
/// | maxHeightShift  | m           | bound of the feet's height difference (DS)              |
/// | minLoad         | N           | a foot with less normal force is not force controlled   |
/// | anchorTime      | s           | filter of the re-anchoring to the estimated feet, position and yaw (0: off) |
/// | swingAnchorTime | s           | a swing foot's anchor decays with it (0: keeps it)      |
/// | anchorOwnYaw    | -           | a foot on the ground turns with its own yaw offset, not |
/// |                 |             | the load-weighted one (PlanAnchor)                  |
/// | swingAimStanceYaw | -         | a swing foot aims at the planned step turned by the stance foot's |
/// |                 |             | yaw offset, not at its foothold in the world (PlanAnchor) |
/// | groundDeadband  | m           | a landed foot's ground measured from the other foot further off |
/// |                 |             | its believed one corrects the belief; a swing foot to other planned height or |
/// |                 |             | terrain box aims at its planned height in the world (0: off; GroundFrame) |
/// | groundSettleTime | s          | the landed foot in contact and flat this long before that measurement |
struct StabilizerParameters {
  double torsoTiltGain = 0.1;
  double torsoRateGain = 0.02;
  double maxZmpShift = 0.05;
  double admittance = 0.002;
  double admittanceLeak = 0.5;
  double forceGain = 1e-4;
  double forceLeak = 0.5;
  double landingGain = 2e-3;
  double lateContactDepth = 0.04;
  double touchdownRelease = 0.1;
  double edgeContactSpeed = 0.5;
  double zmpGain = 1.0;
  double comGain = 4.0;
  double zmpLeak = 1.0;
  double maxRotation = 0.15;
  double maxComShift = 0.05;
  double maxHeightShift = 0.02;
  double minLoad = 50.0;
  double anchorTime = 0.3;
  double swingAnchorTime = 0.2;
  bool anchorOwnYaw = true;
  bool swingAimStanceYaw = true;
  double groundDeadband = 0.005;
  double groundSettleTime = 0.05;
};

/// State estimation from the sensor readings (state_estimator.h).
///
/// | field          | unit | meaning                                                          |
/// |----------------|------|------------------------------------------------------------------|
/// | contactForce   | N    | a foot is in contact above this normal force ...                  |
/// | switchForce    | N    | ... or above this one with at least one contact switch closed     |
/// | handoverBand   | 1    | load shares within 1/2 +- band/2 blend the feet's leg odometry    |
/// | yawTime        | s    | time constant of the yaw correction from the standing feet (0: off) |
/// | tiltTime       | s    | time constant of the roll/pitch correction from the feet flat on the ground (0: off) |
/// | velocityFusionTime | s  | the IMU's velocity prediction pulled towards the leg odometry's, time constant |
/// |                |      | (0: the odometry's alone while a foot is in contact; in the air the IMU's always) |
struct EstimatorParameters {
  double contactForce = 60.0;
  double switchForce = 20.0;
  double handoverBand = 0.2;
  double yawTime = 0.0;
  double tiltTime = 2.0;
  double velocityFusionTime = 0.02;
};

/// Replanning while walking (online_planner.h).
///
/// | field        | unit | meaning                                                               |
/// |--------------|------|-----------------------------------------------------------------------|
/// | period       | s    | the WPG is triggered at every step's start and at least this often    |
/// | latency      | s    | deterministic: a plan comes into force this long after its trigger;   |
/// |              |      | both modes: its splice lies at least this far (+ 2 ticks) ahead       |
/// | asynchronous | -    | true: a plan comes into force when it is ready (wall clock, runs vary) |
/// | fromLandedFootholds | - | replan when a foot stands where the plan does not have it (issue 30) |
/// | minFootholdCorrection | m | ... by more than this in height (smaller: the touchdown control's) |
struct ReplanningParameters {
  double period = 0.6;
  double latency = 0.01;
  bool asynchronous = false;
  bool fromLandedFootholds = false;
  double minFootholdCorrection = 0.005;
};

/// A swing foot blocked by an obstacle the plan does not know (trip_stop.h): it steps over it onto
/// its planned foothold, the robot stops there and stands.
///
/// | field     | unit | meaning                                                                  |
/// |-----------|------|--------------------------------------------------------------------------|
/// | enabled   | -    | false: a blocked swing foot is not detected                              |
/// | minSpeed  | m/s  | a swing foot moving this fast at least (mid-swing) trips when ...        |
/// | force     | N    | ... its F/T force against that motion exceeds this and its vertical one ... |
/// | time      | s    | ... for this long                                                        |
/// | retreat   | m    | the foot backs off this far along that force ...                          |
/// | lift      | m    | ... while it rises to this height above its planned foothold ...         |
/// | liftTime  | s    | ... in this time                                                         |
/// | overTime  | s    | then it moves over its foothold in this time                             |
/// | lowerSpeed | m/s | and comes down onto it this fast (its early contact finds a top)         |
/// | shiftTime | s    | then the CoM and ZMP move to the middle of the feet in this time          |
/// | walkOn    | -    | then the rest of the walk is planned from standing where the feet are ... |
/// | walkOnDelay | s  | ... this long after the shift ...                                        |
/// | walkOnBlend | s  | ... and the reference blends from the stop's to that plan's start in this time |
struct TripParameters {
  bool enabled = true;
  double minSpeed = 1.0;
  double force = 200.0;
  double time = 0.003;
  double retreat = 0.03;
  double lift = 0.16;
  double liftTime = 0.15;
  double overTime = 0.25;
  double lowerSpeed = 0.25;
  double shiftTime = 2.0;
  bool walkOn = true;
  double walkOnDelay = 0.5;
  double walkOnBlend = 0.5;
};

/// | field      | unit | meaning                                                          |
/// |------------|------|------------------------------------------------------------------|
/// | replanning | -    | the online WPG's timing (used when the closed loop replans)       |
/// | trip       | -    | the stop at a swing foot blocked mid-step (TripParameters)        |
/// | settleTime | s    | blend from the start pose to the plan's first pose before walking |
/// | stabilize  | -    | false: the plan is replayed through the IK without force feedback |
struct ControllerParameters {
  IkParameters ik;
  StabilizerParameters stabilizer;
  EstimatorParameters estimator;
  ReplanningParameters replanning;
  TripParameters trip;
  double settleTime = 1.5;
  bool stabilize = true;
};

}  // namespace wpg::controllers
