#pragma once
// The parameters of the simulated robot's side of the closed loop, without MuJoCo: config/ fills
// these from models/lola/controller.yaml and models/lola/sensors.yaml. SI units throughout.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "wpg/controllers/parameters.h"
#include "wpg/planner/scenario.h"

namespace wpg::sim {

/// | field           | unit | meaning                                         |
/// |-----------------|------|-------------------------------------------------|
/// | minPelvisHeight | m    | the pelvis below this counts as a fall          |
/// | maxTilt         | rad  | the torso tilted more than this counts as a fall |
struct FallCriteria {
  double minPelvisHeight = 0.6;
  double maxTilt = 0.6;
};

/// The drives of the series-elastic leg joints as the simulation runs them (Simulation::setDrives):
/// the gear's friction on the motor side, play in the spring, and the motor's torque-speed limit.
/// The rigid model (no springs) has no drive model: it is the ideal robot.
///
/// | field           | unit      | meaning                                                            |
/// |-----------------|-----------|--------------------------------------------------------------------|
/// | coulombFriction | N m       | dry friction of the gear on the motor side, at the link (0: none)   |
/// | viscousFriction | N m s/rad | viscous friction of the gear and bearings, at the link              |
/// | backlash        | rad       | total play of the gear: the spring carries no torque within +-b/2   |
/// | noLoadSpeed     | rad/s     | link speed at which the motor's torque reaches 0 (0: no limit)      |
/// | cornerSpeed     | rad/s     | up to this speed the peak torque (forcerange) is available; above, |
/// |                 |           | driving torque falls linearly to 0 at noLoadSpeed (braking: peak)   |
/// | velocityFeedforward | 1     | share of the targets' rate fed to the servos' velocity loop (0: the |
/// |                 |           | velocity loop damps the motion; 1: a cascaded servo's speed reference) |
struct DriveParameters {
  double coulombFriction = 0.0;
  double viscousFriction = 0.0;
  double backlash = 0.0;
  double noLoadSpeed = 0.0;
  double cornerSpeed = 0.0;
  double velocityFeedforward = 0.0;  // the servo's structure, not an imperfection: ideal drives keep it
};

/// Elastomer pads under the soles (Simulation::setSolePads): under each sole segment the pad's
/// spring k = E A / h (E the compression modulus, A the segment's area, h the thickness; free to
/// bulge) and its damper c = eta k / omega (the loss factor at the pad mode's frequency,
/// omega = sqrt(k_foot / (m / 2)), half the robot's mass on one foot's pads), between the segment
/// and a plate under it, in series with the sole's contact. The segment sinks uniformly: its tilt is
/// the contact's, not the pad's. modulus 0: the plates locked, the sole's contact alone (a lumped,
/// critically damped pad).
///
/// | field      | unit | meaning                                     |
/// |------------|------|---------------------------------------------|
/// | modulus    | Pa   | compression modulus E of the pad (0: off)   |
/// | thickness  | m    | pad thickness h                             |
/// | lossFactor | 1    | loss factor eta (twice the damping ratio)   |
struct SolePads {
  double modulus = 0.0;
  double thickness = 0.01;
  double lossFactor = 0.0;
};

/// The sensor model between the simulated robot and its controller (sensor_model.h), and the
/// drives (DriveParameters). White noise is Gaussian, independent per channel and drawn from one
/// generator seeded by `seed`; the per-run errors (biases, offsets, misalignment) are drawn once,
/// at the start, from a second generator seeded by the same seed: each is N(0, std) per axis.
///
/// | field               | unit        | meaning                                                   |
/// |---------------------|-------------|-----------------------------------------------------------|
/// | seed                | -           | seed of the noise generator                               |
/// | encoderResolution   | rad         | one encoder count: angles are quantised to it (0: off)    |
/// | encoderNoise        | rad         | std of the angle noise                                    |
/// | encoderRateNoise    | rad/s       | std of the joint velocity noise                           |
/// | encoderOffset       | rad         | std of each joint's calibration offset, per run           |
/// | attitudeNoise       | rad         | std of the IMU attitude noise, per axis                   |
/// | attitudeBias        | rad         | std of the roll and pitch bias, per run                   |
/// | attitudeBiasWalk    | rad/sqrt(s) | random walk of the roll and pitch bias                    |
/// | misalignment        | rad         | std of the IMU's mounting rotation, per axis, per run     |
/// | gyroNoise           | rad/s       | std of the gyro noise                                     |
/// | gyroBiasWalk        | rad/s/sqrt(s) | gyro bias random walk; its vertical part drifts the yaw |
/// | accelerometerNoise  | m/s^2       | std of the accelerometer noise                            |
/// | accelerometerBias   | m/s^2       | std of the accelerometer bias, per axis, per run          |
/// | forceNoise          | N           | std of the F/T force noise                                |
/// | torqueNoise         | N m         | std of the F/T torque noise                               |
/// | forceOffset         | N           | std of the F/T force zero offset, per axis, per run       |
/// | torqueOffset        | N m         | std of the F/T torque zero offset, per axis, per run      |
/// | forceDrift          | N/sqrt(s)   | random walk of the F/T force zero                         |
/// | torqueDrift         | N m/sqrt(s) | random walk of the F/T torque zero                        |
/// | ftCutoff            | Hz          | first-order low-pass of the F/T signals (0: none)         |
/// | switchForce         | N           | a contact switch closes above this normal force           |
/// | sensorDelay         | ticks       | readings reach the controller this many ticks late        |
/// | actuatorDelay       | ticks       | commands reach the servos this many ticks late            |
/// | drives              | -           | DriveParameters                                           |
/// | solePads            | -           | SolePads                                                  |
struct SensorModelParameters {
  std::uint64_t seed = 1;
  double encoderResolution = 0.0;
  double encoderNoise = 0.0;
  double encoderRateNoise = 0.0;
  double encoderOffset = 0.0;
  double attitudeNoise = 0.0;
  double attitudeBias = 0.0;
  double attitudeBiasWalk = 0.0;
  double misalignment = 0.0;
  double gyroNoise = 0.0;
  double gyroBiasWalk = 0.0;
  double accelerometerNoise = 0.0;
  double accelerometerBias = 0.0;
  double forceNoise = 0.0;
  double torqueNoise = 0.0;
  double forceOffset = 0.0;
  double torqueOffset = 0.0;
  double forceDrift = 0.0;
  double torqueDrift = 0.0;
  double ftCutoff = 0.0;
  double switchForce = 10.0;
  int sensorDelay = 0;
  int actuatorDelay = 0;
  DriveParameters drives;
  SolePads solePads;

  /// No noise, bias, offset, quantisation, filter or delay, ideal drives (the switches keep their
  /// force threshold).
  static SensorModelParameters ideal() { return {}; }
};

/// How the simulated robot differs from the nominal model the planner and the controller use
/// (file format wpg-model-error 1).
///
/// | field     | unit | meaning                                                        |
/// |-----------|------|----------------------------------------------------------------|
/// | body      | -    | the MJCF body                                                  |
/// | massScale | 1    | its mass and inertia are multiplied by this                    |
/// | comOffset | m    | its centre of mass moves by this, in the body frame            |
struct BodyError {
  std::string body;
  double massScale = 1.0;
  Eigen::Vector3d comOffset = Eigen::Vector3d::Zero();
};
struct ModelError {
  std::vector<BodyError> bodies;
  double jointStiffnessScale = 1.0;  ///< [1] scales the stiffness of every series-elastic joint
  std::string source;                ///< the file, for messages
  bool empty() const { return bodies.empty() && jointStiffnessScale == 1.0; }
};

/// What a scenario's `disturbances:` section does to the simulated robot while it walks (the
/// planner and the controller know none of it). Times are plan times.
///
/// | struct        | field    | unit  | meaning                                                    |
/// |---------------|----------|-------|------------------------------------------------------------|
/// | Push          | time     | s     | start                                                      |
/// |               | duration | s     | the force acts this long                                   |
/// |               | body     | -     | MJCF body it acts on, at its CoM                           |
/// |               | force    | N     | in the scenario's frame                                    |
/// | FtDropout     | time, duration | s | a foot's F/T sensor reads zero force and torque         |
/// | ImuBiasStep   | time     | s     | from then on the IMU reads biased                          |
/// |               | gyro     | rad/s | added to the gyro                                          |
/// |               | attitude | rad   | rotation vector added to the attitude output (IMU frame)   |
/// | FrictionPatch | center, size | m | a 2 mm sheet on the floor, axis-aligned, horizontal extents |
/// |               | friction | 1     | its sliding friction (the floor's: 1), taken over the sole's |
struct Push {
  double time = 0.0, duration = 0.0;
  std::string body;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};
struct FtDropout {
  double time = 0.0, duration = 0.0;
  int foot = 0;  ///< 0 left, 1 right
};
struct ImuBiasStep {
  double time = 0.0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();
};
struct FrictionPatch {
  std::string name;
  Eigen::Vector2d center = Eigen::Vector2d::Zero(), size = Eigen::Vector2d::Zero();
  double friction = 1.0;
  static constexpr double kThickness = 0.002;  ///< [m]
};
struct Disturbances {
  std::vector<Push> pushes;
  std::vector<FtDropout> dropouts;
  std::vector<ImuBiasStep> biases;
  std::vector<FrictionPatch> patches;
  bool empty() const { return pushes.empty() && dropouts.empty() && biases.empty() && patches.empty(); }
};

/// The world a run happens in, as it is (the planner's view of it is planner::Scenario::terrain).
///
/// | field        | unit | meaning                                                              |
/// |--------------|------|----------------------------------------------------------------------|
/// | terrain      | m    | boxes where they really are: the planned ones moved by their `error:` |
/// | disturbances | -    | pushes, F/T dropouts, IMU bias steps, friction patches               |
struct World {
  std::vector<planner::TerrainBox> terrain;
  Disturbances disturbances;
};

/// The height of the world's ground at (x, y) [m]: the top of the highest terrain box over it, else
/// the floor's 0.
double groundHeight(const World& world, double x, double y);

/// A scenario's `expect:` bounds by name (docs/scenarios.md), each on one metric of the run
/// (metrics.h: expectedMetric); the names and their units. max_stops alone has a default, 0: a
/// walk stopped by a blocked foot is a violation unless its scenario expects it.
using Expectations = std::map<std::string, double>;
inline const std::map<std::string, std::string> kExpectationUnits = {
    {"max_torso_error_deg", "deg"},  {"max_landing_error_mm", "mm"},   {"max_zmp_tracking_rms_mm", "mm"},
    {"min_knee_reserve_rad", "rad"}, {"min_ankle_reserve_rad", "rad"}, {"max_stops", "stops"}};

/// What makes a run that did not fall one that walked with violations (metrics.h), besides its
/// scenario's `expect:` bounds.
///
/// | field           | unit | meaning                                                              |
/// |-----------------|------|----------------------------------------------------------------------|
/// | rangeMargin     | rad  | a joint's link side further than this beyond its range               |
/// | torqueLimitTime | s    | a drive at its torque limit (forcerange) longer than this without a break |
struct ViolationCriteria {
  double rangeMargin = 1e-3;
  double torqueLimitTime = 0.05;
};

/// What models/lola/controller.yaml configures: the controller's parameters and the host's.
///
/// | field    | unit | meaning                                   |
/// |----------|------|-------------------------------------------|
/// | holdTime | s    | the run goes on this long after the plan's end |
struct ClosedLoopParameters {
  controllers::ControllerParameters controller;
  double holdTime = 1.0;
  FallCriteria fall;
  ViolationCriteria violations;
};

}  // namespace wpg::sim
