// The closed loop on the simulated robot: the controller on its own (IK), the boundary (replay,
// invariance), and every shipped scenario with LOLA's sensor model.
#include "wpg/sim/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/planner/online_input.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
const std::string kModel = kRoot + "/models/lola/lola.xml";  // nominal: rigid joints
// What `wpg` simulates by default (--joints elastic): series-elastic leg joints.
const std::string kElasticModel = kRoot + "/models/lola/lola_elastic.xml";

planner::RobotParameters lola() { return config::loadRobotParameters(kRoot + "/models/lola/robot.yaml"); }
planner::WalkingPattern plan(const planner::Scenario& scenario, const planner::RobotParameters& robot,
                             planner::CollocationMode mode) {
  planner::PlannerOptions options;
  options.collocation = mode;
  return planner::planWalkingPattern(scenario, robot, options);
}
ClosedLoopOptions shippedOptions(bool lolaSensors) {
  ClosedLoopOptions o;
  o.parameters = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
  if (lolaSensors) o.sensors = config::loadSensorParameters(kRoot + "/models/lola/sensors.yaml");
  o.controllerModel = kModel;  // the controller's nominal model, whatever is simulated
  return o;
}

const char* kStepInPlace = R"(format: wpg-scenario 1
name: step_in_place
step_height: 0.03
final_double_support: 1.0
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: right, x: 0.0, y: -0.10, duration: 1.0}
)";

// The IK alone (its own configuration, no physics) follows the flat-walking plan.
TEST(ResolvedRateIk, TracksThePlanKinematically) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  controllers::RobotModel model(kModel);
  controllers::ModelData start(model.get());
  mj_resetDataKeyframe(&model.get(), &start.get(), model.id(mjOBJ_KEY, "home"));
  mj_kinematics(&model.get(), &start.get());
  // Put the robot's feet where the plan starts, then let the IK converge on the first sample.
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(start.get().qpos, model.get().nq);
  const int l = model.id(mjOBJ_SITE, "left_sole_site"), r = model.id(mjOBJ_SITE, "right_sole_site");
  for (int i = 0; i < 2; ++i) q[i] -= 0.5 * (start.get().site_xpos[3 * l + i] + start.get().site_xpos[3 * r + i]);
  controllers::ResolvedRateIk ik(model, q, {});
  auto targetsAt = [&](double t, bool moving) {
    controllers::IkTargets x = controllers::plannedTargets(pattern.sample(t), moving);
    x.torso = Eigen::Quaterniond::Identity();
    return x;
  };
  for (int k = 0; k < 2000; ++k) ik.step(targetsAt(0.0, false), 0.001);
  EXPECT_LT(ik.errors(targetsAt(0.0, false)).com, 1e-3) << "converged at the start";
  double foot = 0.0, com = 0.0, orientation = 0.0;
  for (double t = 0.0; t <= pattern.endTime(); t += 0.001) {
    const controllers::IkTargets x = targetsAt(t, true);
    ik.step(x, 0.001);
    const auto e = ik.errors(x);
    foot = std::max(foot, e.foot);
    com = std::max(com, e.com);
    orientation = std::max(orientation, e.orientation);
  }
  EXPECT_LT(foot, 0.01) << "m";
  EXPECT_LT(com, 0.02) << "m";
  EXPECT_LT(orientation, 0.05) << "rad";
}

// Closed loop, no stabiliser: one step in place completes without a fall.
TEST(ClosedLoop, OneStepInPlaceDoesNotFall) {
  const planner::RobotParameters robot = lola();
  const planner::Scenario scenario = config::parseScenario(kStepInPlace, "test.yaml", robot).plan;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  Simulation sim(kModel, {});
  ClosedLoopOptions options;
  options.parameters.controller.stabilize = false;
  const RunSummary r = runClosedLoop(pattern, robot, sim, options);
  EXPECT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
  EXPECT_NEAR(r.simulatedTime, pattern.endTime() + 1.0, 0.01);
  EXPECT_LT(r.maxTorsoPitchError, 0.1);
  EXPECT_LT(r.maxTorsoRollError, 0.1);
}

// Latency (issue 29): sensor and actuator delays of any number of ticks run in the loop. The
// delay line starts empty: the controller waits for its first reading (stamped 0) while the
// servos hold the starting posture; from then on each reading is d ticks older than without delay
// (the loop's own tick of I/O latency comes on top), each command reaches the servos d ticks later.
// The flat walk walks with either delay (3 ticks).
TEST(Latency, EachDelayKindRunsInTheLoopByWholeTicks) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot);
  const planner::WalkingPattern pattern = planner::planWalkingPattern(file.plan, robot, {});
  struct Delays {
    int sensor, actuator;
  };
  for (const Delays d : {Delays{0, 0}, Delays{3, 0}, Delays{0, 3}}) {
    Simulation sim(kElasticModel, file.world, {}, robotStart(file.plan));
    ClosedLoopOptions o = shippedOptions(true);
    o.sensors.sensorDelay = d.sensor, o.sensors.actuatorDelay = d.actuator;
    const Eigen::VectorXd start = sim.targets();
    std::vector<double> age;  // simulated time - the reading's time stamp [s], per controller tick
    std::vector<Eigen::VectorXd> commanded, atServos;
    o.onTick = [&](const controllers::SensorReadings& r, const controllers::JointCommands& c) {
      age.push_back(sim.time() - r.t);
      atServos.push_back(sim.targets());  // the last tick's
      commanded.push_back(c.position);
    };
    const RunSummary r = runClosedLoop(pattern, robot, sim, o);
    const std::string what = "sensor " + std::to_string(d.sensor) + ", actuator " + std::to_string(d.actuator);
    ASSERT_FALSE(r.fall.fallen()) << what << ": " << r.fall.detail << " at " << r.fall.time << " s";
    ASSERT_GT(age.size(), 1000u);
    const double dt = sim.timestep();  // one physics step per tick here
    for (std::size_t k = 1; k < age.size(); ++k) ASSERT_NEAR(age[k], (1 + d.sensor) * dt, 1e-9) << what << " " << k;
    EXPECT_NEAR(age[0], (1 + d.sensor) * dt, 1e-9) << what << ": the first reading is the state at time 0";
    for (std::size_t k = 1; k < commanded.size(); ++k) {
      const Eigen::VectorXd& expected = k >= static_cast<std::size_t>(d.actuator) + 1
                                            ? commanded[k - 1 - static_cast<std::size_t>(d.actuator)]
                                            : start;
      ASSERT_EQ(atServos[k], expected) << what << " " << k;
    }
  }
}

/// The readings and commands of every control tick of a run.
struct Recording {
  std::vector<controllers::SensorReadings> readings;
  std::vector<Eigen::VectorXd> commands;
};

Recording record(const planner::WalkingPattern& pattern, const planner::RobotParameters& robot, const World& world,
                 const WorldPlacement& placement, double until) {
  Simulation sim(kModel, world, placement);
  ClosedLoopOptions options = shippedOptions(true);
  options.until = until;
  Recording out;
  options.onTick = [&](const controllers::SensorReadings& r, const controllers::JointCommands& c) {
    out.readings.push_back(r);
    out.commands.push_back(c.position);
  };
  runClosedLoop(pattern, robot, sim, options);
  return out;
}

// The controller's commands are a function of its readings alone: readings recorded from a run
// with LOLA's sensor model (noise, delay), fed to a fresh controller, give the same commands bit
// for bit. And the readings do not depend on where the world lies: yawing every IMU attitude by a
// constant (what a turned world changes in the readings) gives the same commands up to rounding.
TEST(Boundary, RecordedReadingsReplayBitForBitAndAYawedWorldGivesTheSameCommands) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/platform_12_5cm.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  const Recording run = record(pattern, robot, file.world, {}, 4.0);
  ASSERT_GT(run.readings.size(), 5000u);  // settling (1.5 s) and 4 s of walking at 1 kHz
  const controllers::ControllerParameters parameters = shippedOptions(true).parameters.controller;

  controllers::WalkingController replay(kModel, pattern, robot, parameters);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < run.readings.size(); ++k) {
    const Eigen::VectorXd& c = replay.step(run.readings[k]).position;
    if (!(c.array() == run.commands[k].array()).all()) ++differing;
  }
  EXPECT_EQ(differing, 0u) << "ticks whose commands differ from the recorded ones";

  controllers::WalkingController turned(kModel, pattern, robot, parameters);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitZ()));
  double worst = 0.0;
  for (std::size_t k = 0; k < run.readings.size(); ++k) {
    controllers::SensorReadings r = run.readings[k];
    r.imu.orientation = yaw * r.imu.orientation;
    worst = std::max(worst, (turned.step(r).position - run.commands[k]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9) << "rad";
  RecordProperty("yawed_readings_max_command_difference_rad", std::to_string(worst));
}

// The same world, robot and terrain together, shifted by (3, -2) m and turned by 0.7 rad in
// MuJoCo: the readings, and so the commands, are the same. While the robot stands (the 1.5 s of
// settling) they agree to rounding (1e-12 rad). Once it walks, the physics itself is only
// invariant to its solver's tolerance: the contact forces of the two worlds differ by 1e-5 N
// while standing, a contact that begins a tick apart makes that 1e-3 N, and an encoder count
// (4.8e-5 rad) that flips in one world and not in the other passes it on. Over the first second
// of walking the commands stay within 1e-3 rad of each other; a controller that used where the
// world is (an absolute yaw of 0.7 rad, a position 3.6 m away) would differ by tenths of a radian.
TEST(Boundary, AShiftedAndYawedWorldGivesTheSameCommands) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/platform_12_5cm.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  const Recording here = record(pattern, robot, file.world, {}, 1.0);
  WorldPlacement away;
  away.offset = {3.0, -2.0};
  away.yaw = 0.7;
  const Recording there = record(pattern, robot, file.world, away, 1.0);
  ASSERT_EQ(here.commands.size(), there.commands.size());
  const std::size_t settling = 1500;
  ASSERT_GT(here.commands.size(), settling + 900);
  double standing = 0.0, walking = 0.0;
  for (std::size_t k = 0; k < here.commands.size(); ++k) {
    const double d = (here.commands[k] - there.commands[k]).cwiseAbs().maxCoeff();
    (k < settling ? standing : walking) = std::max(k < settling ? standing : walking, d);
  }
  EXPECT_LT(standing, 1e-12) << "rad";
  EXPECT_LT(walking, 1e-3) << "rad";
  RecordProperty("placed_world_standing_max_difference_rad", std::to_string(standing));
  RecordProperty("placed_world_walking_max_difference_rad", std::to_string(walking));
}

// The controller knows only its nominal model: a simulated robot whose upper body is 3 kg heavier
// with its CoM 3 cm further forward (24 -> 27 kg at x = 0 -> 0.0267 m in the torso) is what the
// estimator gets wrong. Its CoM estimate is then off by about the shift of the true CoM, 27 kg *
// 2.67 cm / 63 kg = 1.1 cm forward and 3 kg * 35 cm / 63 kg = 1.7 cm up relative to the feet
// (tolerance: half of it), while the nominal robot's is within 1 cm; the heavier robot still walks.
TEST(ModelError, TheControllerSeesItsNominalModelNotTheSimulatedOne) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  ModelError heavy;  // 24 -> 27 kg, CoM 2.67 cm forward
  heavy.source = "test";
  heavy.bodies.push_back({"torso", 27.0 / 24.0, Eigen::Vector3d(0.0267, 0.0, 0.0)});
  const double expected = std::hypot(27.0 * 0.0267 / 63.0, 3.0 * 0.35 / 63.0);
  for (const bool changed : {false, true}) {
    Simulation sim(kModel, file.world);
    if (changed) sim.applyModelError(heavy);
    ClosedLoopOptions options = shippedOptions(true);
    options.controllerModel = kModel;  // the nominal file, whatever the simulation was changed to
    const RunSummary r = runClosedLoop(pattern, robot, sim, options);
    EXPECT_FALSE(r.fall.fallen()) << (changed ? "heavy" : "nominal");
    if (changed) {
      EXPECT_NEAR(r.comEstimation.rms, expected, 0.5 * expected) << "m";
    } else {
      EXPECT_LT(r.comEstimation.rms, 0.01) << "m";
    }
    RecordProperty(changed ? "heavy_com_error_mm" : "nominal_com_error_mm", std::to_string(r.comEstimation.rms * 1e3));
  }
}

// The terrain is not where the plan thinks: the platform 2 cm higher and 2 cm lower than planned
// (the feet meet it early or late), both modes, LOLA's sensors, elastic joints: the robot walks
// to the end.
class TerrainErrorClosedLoop : public ::testing::TestWithParam<std::tuple<double, planner::CollocationMode>> {};

TEST_P(TerrainErrorClosedLoop, ThePlatformTwoCentimetresOffStillWalks) {
  const auto& [dz, mode] = GetParam();
  const planner::RobotParameters robot = lola();
  config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/platform_12_5cm.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  ASSERT_EQ(file.world.terrain.size(), 1u);
  file.world.terrain[0].center.z() += dz;  // the world's box, not the plan's
  const planner::WalkingPattern pattern = plan(scenario, robot, mode);
  Simulation sim(kElasticModel, file.world, {}, robotStart(scenario));
  const RunSummary r = runClosedLoop(pattern, robot, sim, shippedOptions(true));
  EXPECT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
  EXPECT_NEAR(r.simulatedTime, pattern.endTime() + 1.0, 0.01) << "s";
  RecordProperty("zmp_tracking_rms_mm", std::to_string(r.zmpTrackingRms * 1e3));
}

INSTANTIATE_TEST_SUITE_P(Platform, TerrainErrorClosedLoop,
                         ::testing::Combine(::testing::Values(0.02, -0.02),
                                            ::testing::Values(planner::CollocationMode::kQuintic,
                                                              planner::CollocationMode::kCubic)));

// The shipped model error (upper body 5 % heavier, its CoM 2 cm forward): flat and platform
// walk in both modes, and the estimator's CoM is off by what the error moves (7-20 mm; the
// nominal robot's is below 10 mm on these scenarios).
class ModelErrorClosedLoop : public ::testing::TestWithParam<std::tuple<std::string, planner::CollocationMode>> {};

TEST_P(ModelErrorClosedLoop, AHeavierForwardTorsoStillWalks) {
  const auto& [name, mode] = GetParam();
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot);
  const planner::Scenario& scenario = file.plan;
  const planner::WalkingPattern pattern = plan(scenario, robot, mode);
  Simulation sim(kElasticModel, file.world, {}, robotStart(scenario));
  sim.applyModelError(config::loadModelError(kRoot + "/models/lola/model_errors/heavy_torso.yaml"));
  const RunSummary r = runClosedLoop(pattern, robot, sim, shippedOptions(true));
  EXPECT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
  EXPECT_GT(r.comEstimation.rms, 0.007) << "m";
  EXPECT_LT(r.comEstimation.rms, 0.02) << "m";
}

INSTANTIATE_TEST_SUITE_P(HeavyTorso, ModelErrorClosedLoop,
                         ::testing::Combine(::testing::Values("flat_10_steps", "platform_12_5cm"),
                                            ::testing::Values(planner::CollocationMode::kQuintic,
                                                              planner::CollocationMode::kCubic)));

// Falls are regressions: every shipped scenario, both collocation modes, the shipped controller
// file, LOLA's sensor model and the compliant robot (elastic joints, as `wpg` simulates by
// default); the run completes without a fall and meets the bounds written in
// the scenario's `expect`.
class ShippedScenarioClosedLoop : public ::testing::TestWithParam<std::tuple<std::string, planner::CollocationMode>> {};

TEST_P(ShippedScenarioClosedLoop, CompletesWithoutAFallWithinItsExpectations) {
  const auto& [name, mode] = GetParam();
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot);
  const planner::Scenario& scenario = file.plan;
  ClosedLoopOptions options = shippedOptions(true);
  planner::PlannerOptions planning;
  planning.collocation = mode;
  Simulation sim(kElasticModel, file.world, {}, robotStart(scenario));
  // Planned once, or with the WPG online for the scenarios with events, a command or a horizon.
  const RunSummary r = runScenario(scenario, robot, planning, sim, options, false);
  ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
  EXPECT_NEAR(r.simulatedTime, r.plannedTime + options.parameters.holdTime, 0.01) << "s";
  EXPECT_EQ(r.replanning, planner::needsReplanning(scenario));
  for (const DisturbanceOutcome& d : r.disturbances) {  // each met and recovered from
    EXPECT_TRUE(d.happened && d.recovered) << name << ": " << d.what;
  }

  // Every shipped scenario states all its bounds.
  const auto& e = file.expectFor(mode);
  for (const char* key : {"max_torso_error_deg", "max_landing_error_mm", "max_zmp_tracking_rms_mm",
                          "min_knee_reserve_rad", "min_ankle_reserve_rad"}) {
    ASSERT_TRUE(e.count(key)) << name << " has no expectation " << key;
  }
  constexpr double kDegrees = 180.0 / M_PI;
  // The bounds as `wpg sim` and `wpg check` judge them (metrics.h; the drift-free metrics).
  for (const Violation& v : expectationViolations(r, e)) ADD_FAILURE() << name << ": " << describe(v);
  // The arms' null-space motion lowers the commanded vertical angular momentum (turning in place
  // asks for the body's yaw rotation itself, which the arms must not undo entirely).
  EXPECT_LT(r.maxVerticalMomentum, r.maxVerticalMomentumWithoutArms) << "N m s";
  RecordProperty("max_torso_error_deg", std::to_string(std::max(r.maxTorsoRollError, r.maxTorsoPitchError) * kDegrees));
  RecordProperty("zmp_tracking_rms_mm", std::to_string(r.zmpTrackingRms * 1e3));
  RecordProperty("com_estimation_rms_mm", std::to_string(r.comEstimation.rms * 1e3));
  RecordProperty("real_time_factor", std::to_string(r.realTimeFactor));
}

std::string scenarioTestName(const ::testing::TestParamInfo<std::tuple<std::string, planner::CollocationMode>>& info) {
  return std::get<0>(info.param) +
         (std::get<1>(info.param) == planner::CollocationMode::kQuintic ? "_quintic" : "_cubic");
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, ShippedScenarioClosedLoop,
    ::testing::Combine(::testing::Values("flat_10_steps", "long_steps", "lateral_steps", "platform_12_5cm",
                                         "turn_in_place", "stairs_up_down", "start_on_box", "curve_r1_2", "turn_180",
                                         "s_curve", "leaning_curve", "events_shorten_stop", "events_unannounced_box",
                                         "command_walk", "push_recovery", "unknown_box_under_foot", "missing_box",
                                         "unknown_step_up", "unknown_step_down", "unknown_platform"),
                       ::testing::Values(planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic)),
    scenarioTestName);

// The torso verdicts do not hang on the physics time step: the compliant robot on flat ground and
// on the platform (quintic, LOLA's sensors, the controller at 1 kHz either way) with the physics
// at 1 ms and at 0.5 ms. The largest torso error moves by less than 0.1 deg (cubic and quintic
// differ by 0.3 deg there, and the stiffness study resolves 0.1 deg). The ZMP tracking RMS is
// not converged at 1 ms (flat 19.7 / 18.5 mm, platform 27.3 / 26.0 mm at 1 / 0.5 ms on
// 2026-12-18, MuJoCo 4.0.1); recorded here, reported in the README.
TEST(ElasticClosedLoop, HalvingThePhysicsStepKeepsTheVerdicts) {
  const planner::RobotParameters robot = lola();
  for (const char* name : {"flat_10_steps", "platform_12_5cm"}) {
    const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot);
    const planner::Scenario& scenario = file.plan;
    const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
    RunSummary r[2];
    for (int k = 0; k < 2; ++k) {
      Simulation sim(kElasticModel, file.world, {}, robotStart(scenario));
      if (k == 1) sim.setTimestep(0.0005);
      r[k] = runClosedLoop(pattern, robot, sim, shippedOptions(true));
      ASSERT_FALSE(r[k].fall.fallen()) << name << (k ? " at 0.5 ms" : " at 1 ms");
    }
    constexpr double kDegrees = 180.0 / M_PI;
    const double torso[2] = {std::max(r[0].maxTorsoRollError, r[0].maxTorsoPitchError) * kDegrees,
                             std::max(r[1].maxTorsoRollError, r[1].maxTorsoPitchError) * kDegrees};
    EXPECT_LT(std::abs(torso[1] - torso[0]), 0.1) << name << ": " << torso[0] << " vs " << torso[1] << " deg";
    RecordProperty(std::string(name) + "_torso_deg_1ms_05ms",
                   std::to_string(torso[0]) + " " + std::to_string(torso[1]));
    RecordProperty(std::string(name) + "_zmp_mm_1ms_05ms",
                   std::to_string(r[0].zmpTrackingRms * 1e3) + " " + std::to_string(r[1].zmpTrackingRms * 1e3));
  }
}

// `--joints rigid` stays a robot that walks: the platform on the rigid model, both modes, within
// the scenario's bounds on torso error and ZMP tracking.
TEST(RigidJointsClosedLoop, ThePlatformWalks) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/platform_12_5cm.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  for (const auto mode : {planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic}) {
    const planner::WalkingPattern pattern = plan(scenario, robot, mode);
    Simulation sim(kModel, file.world, {}, robotStart(scenario));
    ASSERT_FALSE(sim.elastic());
    const RunSummary r = runClosedLoop(pattern, robot, sim, shippedOptions(true));
    EXPECT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
    EXPECT_LE(std::max(r.maxTorsoRollError, r.maxTorsoPitchError) * 180.0 / M_PI,
              file.expectFor(mode).at("max_torso_error_deg"));
    EXPECT_LE(r.zmpTrackingRmsWalking * 1e3, file.expectFor(mode).at("max_zmp_tracking_rms_mm"));
  }
}

// The walking does not hang on the exact gains: seeded random draws scale six gains of the
// shipped controller file by up to +-5 % each; the platform and the stairs (the scenarios with the
// least margin) still complete without a fall, with LOLA's sensors.
TEST(ShippedScenarioClosedLoop, SurvivesPerturbedGains) {
  const planner::RobotParameters robot = lola();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> scale(0.95, 1.05);
  for (int draw = 0; draw < 2; ++draw) {
    ClosedLoopOptions options = shippedOptions(true);
    controllers::ControllerParameters& c = options.parameters.controller;
    for (double* gain : {&c.ik.footGain, &c.ik.comGain, &c.stabilizer.zmpGain, &c.stabilizer.comGain,
                         &c.stabilizer.admittance, &c.ik.armMomentumGain}) {
      *gain *= scale(rng);
    }
    options.sensors.seed = 100 + draw;
    for (const char* name : {"platform_12_5cm", "stairs_up_down"}) {
      const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot);
      const planner::Scenario& scenario = file.plan;
      const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
      Simulation sim(kElasticModel, file.world, {}, robotStart(scenario));
      const RunSummary r = runClosedLoop(pattern, robot, sim, options);
      EXPECT_FALSE(r.fall.fallen()) << name << ", draw " << draw << ": " << r.fall.detail << " at " << r.fall.time
                                    << " s";
    }
  }
}

// Every scenario file in scenarios/ is in the list above.
TEST(ShippedScenarioClosedLoop, CoversEveryScenarioFile) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kRoot + "/scenarios")) {
    if (entry.path().extension() == ".yaml") files.insert(entry.path().stem().string());
  }
  const std::set<std::string> tested = {"flat_10_steps",
                                        "long_steps",
                                        "lateral_steps",
                                        "platform_12_5cm",
                                        "turn_in_place",
                                        "stairs_up_down",
                                        "start_on_box",
                                        "curve_r1_2",
                                        "turn_180",
                                        "s_curve",
                                        "leaning_curve",
                                        "events_shorten_stop",
                                        "events_unannounced_box",
                                        "command_walk",
                                        "push_recovery",
                                        "unknown_box_under_foot",
                                        "missing_box",
                                        "unknown_step_up",
                                        "unknown_step_down",
                                        "unknown_platform"};
  EXPECT_EQ(files, tested);
}

}  // namespace
}  // namespace wpg::sim

namespace wpg::sim {
namespace {

// The paper's 12.5 cm platform, unannounced (issue 30): the 5th step's foot runs into its riser
// mid-swing. The SIK steps it over onto the platform, stops the walk and stands, then walks on with
// the rest of the walk planned from standing, the platform where the foot found it. In both modes:
// - walking on (with the plan made once, and with the online WPG replanning it: `--replan`), the
//   robot does not fall and keeps the scenario's bounds; it went on after the stop;
//   its left foot stood on the platform's top (its lowest loaded sole 12.5 cm within 5 mm), and
//   both feet end on the floor beyond the far edge at their planned footholds (within 3 cm), the
//   CoM at rest over the last second (it moves less than 1 cm); the blend into the walk on's plan
//   is at rest (zero CoM velocity and acceleration in the reference: before, they were left
//   uninitialised, and the sanitizer build landed the walk on's first step 53 mm off);
// - without the walk on it stands: the right foot on the top at its planned foothold, the left one
//   on the floor in front of the riser, both carrying at least a fifth of the weight, at rest;
// - without the stop the same walk falls.
class TripStopClosedLoop : public ::testing::TestWithParam<planner::CollocationMode> {};

TEST_P(TripStopClosedLoop, StepsOntoTheUnannouncedPlatformStopsAndWalksOn) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/unknown_platform.yaml", robot);
  planner::PlannerOptions planning;
  planning.collocation = GetParam();
  enum class Variant { kWalkOn, kWalkOnReplanning, kStand, kNoStop };
  for (const Variant v : {Variant::kWalkOn, Variant::kWalkOnReplanning, Variant::kStand, Variant::kNoStop}) {
    const bool walkOn = v == Variant::kWalkOn || v == Variant::kWalkOnReplanning;
    ClosedLoopOptions options = shippedOptions(true);
    options.parameters.controller.trip.enabled = v != Variant::kNoStop;
    options.parameters.controller.trip.walkOn = walkOn;
    Simulation sim(kElasticModel, file.world, {}, robotStart(file.plan));
    double minLoad = 1e9, leftOnTop = 1e9;
    int blendTicks = 0, movingInBlend = 0;  // the blend into the walk on's plan is at rest
    std::optional<Eigen::Vector3d> comBefore;
    options.onStep = [&](const StepRecord& r) {
      const std::optional<double>& on = r.controller->walkedOnAt();
      if (on && r.t > *on + 1e-9 && r.t < *on + options.parameters.controller.trip.walkOnBlend - 1e-9) {
        ++blendTicks;
        const planner::PointMotion& c = r.plan->com;
        if (!(c.velocity.norm() == 0.0 && c.acceleration.norm() == 0.0)) ++movingInBlend;
      }
      const Eigen::Vector3d left = r.simulation->soleCenter(planner::Side::kLeft);
      const bool loaded = r.simulation->footWrench(planner::Side::kLeft).force.z() > 200.0;
      if (loaded && left.x() > 1.5 && left.x() < 2.3) leftOnTop = std::min(leftOnTop, left.z());
      if (r.t < r.end - 1.0) return;
      if (!comBefore) comBefore = r.simulation->centerOfMass();
      for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
        minLoad = std::min(minLoad, r.simulation->footWrench(side).force.z());
      }
    };
    const RunSummary r = runScenario(file.plan, robot, planning, sim, options, v == Variant::kWalkOnReplanning);
    if (v == Variant::kNoStop) {
      EXPECT_TRUE(r.fall.fallen()) << "without the stop";
      EXPECT_EQ(r.stops, 0);
      continue;
    }
    ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
    EXPECT_EQ(r.stops, 1);
    EXPECT_EQ(r.stoppedFoot, planner::Side::kRight);
    const Eigen::Vector3d right = sim.soleCenter(planner::Side::kRight), left = sim.soleCenter(planner::Side::kLeft);
    ASSERT_TRUE(comBefore.has_value());
    EXPECT_LT((sim.centerOfMass() - *comBefore).norm(), 0.01) << "m: standing at the end";
    if (walkOn) {
      ASSERT_TRUE(r.walkedOnAt.has_value()) << r.walkOnRefusal;
      EXPECT_GT(r.simulatedTime, *r.walkedOnAt + 5.0) << "s: the walk on's 5 steps and its standing end";
      EXPECT_GT(blendTicks, 400);
      EXPECT_EQ(movingInBlend, 0) << "ticks of the blend with a CoM velocity or acceleration";
      EXPECT_GT(*r.walkedOnAt, r.stoppedAt);
      EXPECT_TRUE(expectationViolations(r, file.expectFor(GetParam())).empty()) << verdictLine(r);
      EXPECT_NEAR(leftOnTop, 0.125, 0.005) << "m: the left foot stood on the platform's top";
      EXPECT_NEAR((left - Eigen::Vector3d(2.70, 0.10, 0.0)).norm(), 0.0, 0.03) << "m: its last foothold";
      EXPECT_NEAR((right - Eigen::Vector3d(2.55, -0.10, 0.0)).norm(), 0.0, 0.03) << "m: its last foothold";
      continue;
    }
    EXPECT_FALSE(r.walkedOnAt.has_value());
    EXPECT_NEAR(right.z(), 0.125, 0.005) << "m: on the platform's top";
    EXPECT_NEAR(right.x(), 1.35, 0.03) << "m: at its planned foothold";
    EXPECT_LT(left.x() + 0.14, 1.2) << "m: the left toe in front of the riser";
    EXPECT_NEAR(left.z(), 0.0, 0.005) << "m: on the floor";
    EXPECT_GT(minLoad, 0.2 * robot.gravity * robot.totalMass()) << "N: both feet carry the robot";
  }
}

// A walk whose steps are not fixed (a receding horizon: the online WPG plans it) cannot be planned
// again from standing by the SIK: the walk on is refused, the robot stands, and the summary says why.
TEST(TripStopClosedLoop, AWalkOnThatCannotBePlannedLeavesTheRobotStandingAndSaysWhy) {
  const planner::RobotParameters robot = lola();
  config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/unknown_platform.yaml", robot);
  file.plan.horizon = 4;
  ClosedLoopOptions options = shippedOptions(true);
  Simulation sim(kElasticModel, file.world, {}, robotStart(file.plan));
  const RunSummary r = runScenario(file.plan, robot, {}, sim, options, false);
  ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
  EXPECT_EQ(r.stops, 1);
  EXPECT_FALSE(r.walkedOnAt.has_value());
  EXPECT_NE(r.walkOnRefusal.find("not fixed"), std::string::npos) << r.walkOnRefusal;
  EXPECT_EQ(afterStop(r).rfind("standing (walk on refused: ", 0), 0u) << afterStop(r);
  EXPECT_NEAR(sim.soleCenter(planner::Side::kRight).z(), 0.125, 0.005) << "m: on the platform's top";
}

INSTANTIATE_TEST_SUITE_P(BothModes, TripStopClosedLoop,
                         ::testing::Values(planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic),
                         [](const auto& info) {
                           return std::string(info.param == planner::CollocationMode::kQuintic ? "quintic" : "cubic");
                         });

// A shipped scenario with each `from` of `edits` replaced by its `to` (each must be found: the test
// then still edits what it says), loaded from a copy in the test's temporary directory.
config::ScenarioFile editedScenario(const std::string& name,
                                    const std::vector<std::pair<std::string, std::string>>& edits,
                                    const planner::RobotParameters& robot) {
  std::ifstream in(kRoot + "/scenarios/" + name + ".yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  for (const auto& [from, to] : edits) {
    const auto at = yaml.find(from);
    if (at == std::string::npos) throw std::runtime_error("the shipped " + name + " changed: no '" + from + "'");
    yaml.replace(at, from.size(), to);
  }
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / (name + "_edited.yaml");
  std::ofstream(path) << yaml;
  config::ScenarioFile file = config::loadScenario(path.string(), robot);
  std::filesystem::remove(path);
  return file;
}

// `file` walked closed loop on the elastic robot in `mode` with `options`.
RunSummary walkElastic(const config::ScenarioFile& file, planner::CollocationMode mode,
                       const ClosedLoopOptions& options) {
  planner::PlannerOptions planning;
  planning.collocation = mode;
  Simulation sim(kElasticModel, file.world, {}, robotStart(file.plan));
  return runScenario(file.plan, lola(), planning, sim, options, false);
}

// The run's largest torso error, max(|roll|, |pitch|) [deg].
double torsoErrorDegrees(const RunSummary& r) {
  return std::max(r.maxTorsoRollError, r.maxTorsoPitchError) * 180.0 / M_PI;
}

// An unannounced 3 cm box under the 4th step (unknown_box_under_foot's box 1 cm higher), quintic,
// sensor seed 5: the left heel meets the box's front edge mid-swing at 3.26 s, 10 cm before its
// foothold, the plan moving the foot at 1.4 m/s, where no contact switch closes. Counted as
// touching on the F/T alone (edge_contact_speed), the foot stops descending there and slides on
// onto the box: the walk ends without a fall or a stop, within issue 30's 3 deg (1.24 deg). With a
// switch required (edge_contact_speed 0) the foot is pressed onto the edge (625 N down, -419 N
// along the walk at 3.30 s), stops 5.6 cm short on the box, the torso pitches to 3.5 deg, and the
// robot stops at 5.4 s and falls at 7.7 s (2026-12-25, swing_aim stance_yaw and the planned box in
// GroundFrame's aim; over seeds 1-24 quintic 23 and cubic 14 show the same; seed 14 quintic, this
// test's seed before, walks either way now, as cubic seeds 7 and 4 did on earlier controllers).
TEST(EdgeContactClosedLoop, AHeelOnABoxEdgeMidSwingSlidesOntoTheBoxWithin3Degrees) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file =
      editedScenario("unknown_box_under_foot",
                     {{"center: [1.05, 0.12, -0.01], size: [0.40, 0.24, 0.02], error: [0, 0, 0.02]",
                       "center: [1.05, 0.12, -0.015], size: [0.40, 0.24, 0.03], error: [0, 0, 0.03]"}},
                     robot);
  for (const double edgeSpeed : {0.5, 0.0}) {
    ClosedLoopOptions options = shippedOptions(true);
    options.sensors.seed = 5;
    ASSERT_EQ(options.parameters.controller.stabilizer.edgeContactSpeed, 0.5) << "m/s: the shipped value";
    options.parameters.controller.stabilizer.edgeContactSpeed = edgeSpeed;
    const RunSummary r = walkElastic(file, planner::CollocationMode::kQuintic, options);
    const double torso = torsoErrorDegrees(r);
    if (edgeSpeed > 0.0) {
      ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
      EXPECT_EQ(r.stops, 0);
      EXPECT_LT(torso, 3.0) << "deg";
    } else {
      EXPECT_TRUE(r.fall.fallen() || torso > 3.0) << "with a switch required: " << torso << " deg";
    }
  }
}

// An unannounced 4 cm box under the 4th step (the largest early contact of issue 30's targets),
// sensor seed 6, both modes. The left foot stops where it touched the box, and GroundFrame measures
// it some 2 cm above its belief. The next foothold, on the floor beside the box, has the planned
// height of the left one but no planned box: the right foot aims at its planned height in the
// world, so at its planned touchdown its true sole is within the ground deadband (5 mm) of the
// floor: 0.8 / 0.5 mm (quintic / cubic), torso 2.1 / 1.7 deg (swing_aim stance_yaw, shipped, and
// the body going down with the swing foot; 1.2 / 0.9 mm before that; with world 1.5 / 1.6 mm).
// Aimed as the left foot stands (the rule before), it was still 13.7 / 13.9 mm above the floor then
// (with world), landed late, and the torso pitched to 2.6 deg (2026-12-25).
TEST(GroundFrameClosedLoop, TheFootOffAnUnknownBoxLandsOnTheFloorAtItsPlannedTouchdown) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file =
      editedScenario("unknown_box_under_foot",
                     {{"center: [1.05, 0.12, -0.01], size: [0.40, 0.24, 0.02], error: [0, 0, 0.02]",
                       "center: [1.05, 0.12, -0.02], size: [0.40, 0.24, 0.04], error: [0, 0, 0.04]"}},
                     robot);
  for (const auto mode : {planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic}) {
    ClosedLoopOptions options = shippedOptions(true);
    options.sensors.seed = 6;
    const double deadband = options.parameters.controller.stabilizer.groundDeadband;
    std::optional<double> atTouchdown;  // the true right sole's height at its planned touchdown at x = 1.35 m [m]
    bool wasInAir = false;
    options.onStep = [&](const StepRecord& r) {
      const planner::FootSample& right = r.plan->right;
      if (wasInAir && right.inContact && std::abs(right.motion.position.x() - 1.35) < 0.01 && !atTouchdown)
        atTouchdown = r.simulation->soleCenter(planner::Side::kRight).z();
      wasInAir = !right.inContact;
    };
    const RunSummary r = walkElastic(file, mode, options);
    ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
    EXPECT_EQ(r.stops, 0);
    ASSERT_TRUE(atTouchdown.has_value());
    EXPECT_LT(std::abs(*atTouchdown), deadband) << "m above the floor at the planned touchdown";
    EXPECT_LT(torsoErrorDegrees(r), 3.0) << "deg";
  }
}

// The shipped unknown 2 cm box, sensor seed 1, both modes: the left foot stands on it, 16 mm above
// the ground it believes once GroundFrame has measured it (its touchdown offset holds the other
// 5 mm), and the right foot swings off it to the floor, aiming at its planned height in the world.
// The body goes down with it: from the right foot's planned touchdown at x = 1.35 m through the
// double support after it (0.16 s) the true CoM stays within the ground deadband (5 mm) of where
// flat_10_steps has it at the same times (the same plan and seed): at most 3.9 / 3.8 mm
// (quintic / cubic). Left where the stance foot carried it (the law before), it was 17.2 /
// 16.9 mm higher at the touchdown, and the swing knee's least reserve in the walk was 0.400 /
// 0.406 rad, against 0.437 / 0.447 rad now and flat ground's 0.454 / 0.451 rad (2026-12-25).
TEST(GroundFrameClosedLoop, TheBodyGoesDownWithTheFootThatStepsOffAnUnknownBox) {
  const planner::RobotParameters robot = lola();
  const int n = 160;  // control steps of 1 ms: the double support
  for (const auto mode : {planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic}) {
    std::array<std::vector<double>, 2> com;  // the true CoM's height from the touchdown on [m]: box, flat
    for (int run = 0; run < 2; ++run) {
      ClosedLoopOptions options = shippedOptions(true);
      options.sensors.seed = 1;
      bool wasInAir = false;
      options.onStep = [&](const StepRecord& r) {
        const planner::FootSample& right = r.plan->right;
        const bool touchdown = wasInAir && right.inContact && std::abs(right.motion.position.x() - 1.35) < 0.01;
        if ((touchdown && com[run].empty()) || (!com[run].empty() && com[run].size() < n))
          com[run].push_back(r.simulation->centerOfMass().z());
        wasInAir = !right.inContact;
      };
      const RunSummary r =
          walkElastic(editedScenario(run == 0 ? "unknown_box_under_foot" : "flat_10_steps", {}, robot), mode, options);
      ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
      ASSERT_EQ(com[run].size(), static_cast<std::size_t>(n));
    }
    double worst = 0.0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(com[0][i] - com[1][i]));
    const double deadband = shippedOptions(true).parameters.controller.stabilizer.groundDeadband;
    EXPECT_LT(worst, deadband) << "m: the CoM above the floor beside the box vs flat ground's, after the touchdown";
  }
}

// The planned box of missing_box 4 cm high instead of 2 (the largest late contact of issue 30's
// targets), quintic, sensor seed 2: the left foot lands 4 cm low. With the IMU's velocity pulled
// towards the leg odometry's (velocity_fusion_time 0.02 s) the robot walks within issue 30's 3 deg
// and the estimated CoM stays within 2 cm of the truth (the stabiliser's ZMP margin: 2 cm inside
// each side of the 16 cm sole; 12.9 mm measured with swing_aim world). With the odometry's velocity alone (0) on the
// ground, a foot's velocity taken at the late landing carries into the estimate: 35.2 mm off
// (2026-12-25, with GroundFrame measuring a late foot from where the other stood; before that the
// 5 cm box's bounces, seed 4, lost 10 cm, and with it that run no longer bounces).
TEST(VelocityFusionClosedLoop, TheMissing4cmBoxsLateLandingDoesNotLoseTheEstimate) {
  const planner::RobotParameters robot = lola();
  const config::ScenarioFile file =
      editedScenario("missing_box",
                     {{"z: 0.02, duration", "z: 0.04, duration"},
                      {"center: [1.05, 0.12, 0.01], size: [0.40, 0.24, 0.02], error: [0, 0, -0.02]",
                       "center: [1.05, 0.12, 0.02], size: [0.40, 0.24, 0.04], error: [0, 0, -0.04]"}},
                     robot);
  for (const double tau : {0.02, 0.0}) {
    ClosedLoopOptions options = shippedOptions(true);
    options.sensors.seed = 2;
    ASSERT_EQ(options.parameters.controller.estimator.velocityFusionTime, 0.02) << "s: the shipped value";
    options.parameters.controller.estimator.velocityFusionTime = tau;
    const RunSummary r = walkElastic(file, planner::CollocationMode::kQuintic, options);
    if (tau > 0.0) {
      ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
      EXPECT_EQ(r.stops, 0);
      EXPECT_LT(torsoErrorDegrees(r), 3.0) << "deg";
      EXPECT_LT(r.comEstimation.max, 0.02) << "m";
    } else {
      EXPECT_GT(r.comEstimation.max, 0.02) << "m, with the odometry's velocity alone: beyond the ZMP margin";
    }
  }
}

}  // namespace
}  // namespace wpg::sim
