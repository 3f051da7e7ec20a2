#pragma once
// The one place where configuration files become the parameter structs of the other layers. Every file is strict:
// unknown or missing fields, wrong types, NaN or out-of-range values are errors naming the file,
// the line and the field, e.g.
//   scenarios/flat.yaml:14:5: steps[2].duration: expected a number > 0 [s], got -0.8

#include <map>
#include <string>

#include "wpg/error.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"
#include "wpg/sim/parameters.h"

namespace wpg::config {

/// A configuration file that cannot be used.
class ConfigError : public wpg::InputError {
 public:
  explicit ConfigError(const std::string& what) : wpg::InputError(what) {}
};

/// Reads models/<robot>/robot.yaml (format "wpg-robot 1"). Throws ConfigError.
planner::RobotParameters loadRobotParameters(const std::string& path);
/// The same from text; `source` names it in messages.
planner::RobotParameters parseRobotParameters(const std::string& text, const std::string& source);

/// The bounds a closed-loop run of a scenario must keep (its `expect:` section), by name; every
/// run's verdict checks them. The names and their units: kExpectationUnits.
using Expectations = sim::Expectations;
using sim::kExpectationUnits;

/// One scenario file, split by who reads it (docs/scenarios.md):
///
/// | part   | reader         | what                                                                  |
/// |--------|----------------|-----------------------------------------------------------------------|
/// | plan   | the planner    | start, footholds, durations, lean, events, command, horizon; terrain as the plan
/// believes it | | world  | the simulation | terrain where it really is (`error:` applied), disturbances: pushes, F/T
/// dropouts, IMU bias steps, friction patches | | expect | every run's verdict | bounds on a closed-loop run, per mode
/// |
struct ScenarioFile {
  planner::Scenario plan;
  sim::World world;
  /// The `expect:` bounds of each collocation mode: one block for both, or a `quintic:` and a
  /// `cubic:` block (both, each with the same keys).
  std::map<planner::CollocationMode, Expectations> expect;
  /// The bounds of `mode` (none without an `expect:` section).
  const Expectations& expectFor(planner::CollocationMode mode) const;
};

/// Reads a scenario (format "wpg-scenario 1"), all of it, and checks it against the robot: feet
/// that overlap or cross, footholds beyond the reach in robot.yaml. Its `disturbances:` section
/// (none without it), e.g.
///   disturbances:
///     pushes: [{t: 3.0, duration: 0.1, body: torso, force: [0, 80, 0]}]
///     ft_dropouts: [{t: 4.0, duration: 0.2, foot: left}]
///     imu_bias_steps: [{t: 5.0, gyro: [0, 0, 0.01], attitude: [0.01, 0, 0]}]
///     friction_patches: [{name: ice, center: [1.0, 0.0], size: [0.6, 1.0], friction: 0.2}]
/// (the bodies are checked against the model when the run starts). Throws ConfigError.
ScenarioFile loadScenario(const std::string& path, const planner::RobotParameters& robot);
/// The same from text; `source` names it in messages.
ScenarioFile parseScenario(const std::string& text, const std::string& source, const planner::RobotParameters& robot);

/// Reads models/<robot>/controller.yaml (format "wpg-controller 1"): the gains and limits of the
/// IK, the stabiliser and the estimator, the closed loop's timing and the fall criteria. Throws
/// ConfigError.
sim::ClosedLoopParameters loadControllerParameters(const std::string& path);
/// The same from text; `source` names it in messages.
sim::ClosedLoopParameters parseControllerParameters(const std::string& text, const std::string& source);

/// Reads a sensor model, e.g. models/lola/sensors.yaml (format "wpg-sensors 1"): noise, bias
/// random walk, quantisation, F/T filter, switch force and delays. Throws ConfigError.
sim::SensorModelParameters loadSensorParameters(const std::string& path);
/// The same from text; `source` names it in messages.
sim::SensorModelParameters parseSensorParameters(const std::string& text, const std::string& source);

/// Reads a model error (format "wpg-model-error 1"): per body a mass scale in (0, 10] and a CoM
/// offset [m], e.g.
///   bodies:
///     torso: {mass_scale: 1.05, com_offset: [0.02, 0.0, 0.0]}
/// Throws ConfigError. (Whether the bodies exist is checked against the model when it is applied.)
sim::ModelError loadModelError(const std::string& path);
/// The same from text; `source` names it in messages.
sim::ModelError parseModelError(const std::string& text, const std::string& source);

}  // namespace wpg::config
