#include "wpg/config/yaml_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace wpg::config {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;

planner::RobotParameters lola() { return loadRobotParameters(kRoot + "/models/lola/robot.yaml"); }

TEST(RobotYaml, ShippedLolaParameters) {
  const auto r = lola();
  EXPECT_EQ(r.torsoMass, 54.0);
  EXPECT_EQ(r.footMass, 3.0);
  EXPECT_EQ(r.gravity, 9.81);
  EXPECT_EQ(r.totalMass(), 60.0);
  EXPECT_EQ(r.foot.length, 0.276);
  EXPECT_NEAR(r.foot.toeLength(), 0.080, 1e-12);
  EXPECT_EQ(r.leg.l[4], 0.44);
  EXPECT_LT(r.leg.knee.min, r.leg.knee.max);
  EXPECT_EQ(r.torsoInertia(1, 1), 3.6);
  EXPECT_EQ(r.torsoInertia(0, 1), 0.0);
}

TEST(ScenarioYaml, ShippedFlatScenario) {
  const auto s = loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", lola()).plan;
  EXPECT_EQ(s.name, "flat_10_steps");
  ASSERT_EQ(s.steps.size(), 10u);
  EXPECT_EQ(s.steps[0].side, planner::Side::kRight);
  EXPECT_EQ(s.steps[1].target.position.x(), 0.45);
  EXPECT_EQ(s.steps[1].target.position.z(), 0.0);  // z omitted: on the ground
  EXPECT_EQ(s.steps[9].duration, 0.8);
  EXPECT_EQ(s.stepHeight, 0.03);
  EXPECT_EQ(s.collocation, planner::CollocationMode::kQuintic);
  EXPECT_TRUE(s.terrain.empty());
}

const char* kGood = R"(format: wpg-scenario 1
name: test
step_height: 0.03
final_double_support: 1.0
start:
  left: {x: 0.0, y: 0.1}
  right: {x: 0.0, y: -0.1}
steps:
  - {side: right, x: 0.3, y: -0.1, duration: 0.8}
  - {side: left, x: 0.6, y: 0.1, duration: 0.8}
terrain:
  - {name: platform, center: [1.0, 0.0, 0.0625], size: [0.6, 1.0, 0.125]}
expect:
  max_torso_error_deg: 2.5
)";

/// Replaces the first occurrence of `from` in the good scenario and expects a ConfigError
/// whose message contains every fragment.
void expectError(const std::string& from, const std::string& to, const std::vector<std::string>& fragments) {
  std::string text = kGood;
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    parseScenario(text, "bad.yaml", lola());
    FAIL() << "no error for " << to;
  } catch (const ConfigError& e) {
    for (const auto& fragment : fragments) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what() << "\n  lacks: " << fragment;
    }
  }
}

TEST(ScenarioYaml, TheGoodTextParses) {
  const ScenarioFile file = parseScenario(kGood, "good.yaml", lola());
  ASSERT_EQ(file.plan.terrain.size(), 1u);
  EXPECT_EQ(file.plan.terrain[0].top(), 0.125);
  ASSERT_EQ(file.world.terrain.size(), 1u);
  EXPECT_EQ(file.world.terrain[0].center, file.plan.terrain[0].center) << "no error given: where the plan thinks";
  EXPECT_TRUE(file.world.disturbances.empty());
  for (const auto mode : {planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic}) {
    EXPECT_EQ(file.expectFor(mode).at("max_torso_error_deg"), 2.5) << "one block serves both modes";
    EXPECT_EQ(file.expectFor(mode).size(), 1u);
  }
}

// expect: may hold a block per mode instead, both of them, with the same keys; anything else is
// an error naming the section.
TEST(ScenarioYaml, ExpectMayHoldABlockPerMode) {
  const std::string both = "expect:\n  max_torso_error_deg: 2.5\n";
  std::string text = kGood;
  text.replace(text.find(both), both.size(),
               "expect:\n  quintic: {max_torso_error_deg: 2.0}\n  cubic: {max_torso_error_deg: 3.0}\n");
  const ScenarioFile file = parseScenario(text, "modes.yaml", lola());
  EXPECT_EQ(file.expectFor(planner::CollocationMode::kQuintic).at("max_torso_error_deg"), 2.0);
  EXPECT_EQ(file.expectFor(planner::CollocationMode::kCubic).at("max_torso_error_deg"), 3.0);
  expectError(both, "expect:\n  quintic: {max_torso_error_deg: 2.0}\n", {"expect", "quintic: and cubic:"});
  expectError(both, "expect:\n  quintic: {max_torso_error_deg: 2.0}\n  cubic: {min_knee_reserve_rad: 0.1}\n",
              {"expect", "the same metrics"});
  expectError(both,
              "expect:\n  quintic: {max_torso_error_deg: 2.0}\n  cubic: {max_torso_error_deg: 2.0}\n"
              "  max_landing_error_mm: 9\n",
              {"expect", "max_landing_error_mm", "unknown field"});
  expectError(both, "expect:\n  quintic: {max_torso_error_deg: 2.0, spin: 1}\n  cubic: {max_torso_error_deg: 2.0}\n",
              {"expect.quintic", "spin"});
  EXPECT_TRUE(parseScenario(text.substr(0, text.find("expect:")), "none.yaml", lola())
                  .expectFor(planner::CollocationMode::kCubic)
                  .empty());
}

TEST(ScenarioYaml, ATerrainBoxMayBeElsewhereThanPlanned) {
  std::string text = kGood;
  const std::string box = "size: [0.6, 1.0, 0.125]}";
  text.replace(text.find(box), box.size(), "size: [0.6, 1.0, 0.125], error: [0.01, 0.0, -0.02]}");
  const ScenarioFile file = parseScenario(text, "good.yaml", lola());
  EXPECT_LT((file.world.terrain[0].center - file.plan.terrain[0].center - Eigen::Vector3d(0.01, 0.0, -0.02)).norm(),
            1e-15)
      << "m: the world's box is moved by the error";
  EXPECT_EQ(file.plan.terrain[0].top(), 0.125) << "the planner's top is the nominal one";
  EXPECT_NEAR(file.world.terrain[0].top(), 0.105, 1e-12) << "m";
  expectError(box, "size: [0.6, 1.0, 0.125], error: [0.0, 0.02]}", {"terrain[0].error", "3 numbers"});
  expectError(box, "size: [0.6, 1.0, 0.125], error: [0.0, 0.0, 0.9]}", {"terrain[0].error", "0.5 m"});
}

// Events, a horizon and a velocity command: what parses, and the errors naming the field.
TEST(ScenarioYaml, EventsHorizonAndCommand) {
  const std::string at = "terrain:";
  const std::string event =
      "events:\n  - {name: longer, t: 0.5, from_step: 1, steps: [{side: left, x: 0.7, y: 0.1, duration: 0.8}]}\n";
  std::string text = kGood;
  text.replace(text.find(at), at.size(), event + "horizon: 3\nterrain:");
  const auto s = parseScenario(text, "good.yaml", lola()).plan;
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].fromStep, 1u);
  EXPECT_EQ(s.events[0].steps[0].target.position.x(), 0.7);
  EXPECT_EQ(s.horizon, 3);
  expectError(at, "horizon: 1\nterrain:", {"horizon", "[2, 1000]"});
  expectError(at, "horizon: 2.5\nterrain:", {"horizon", "whole number"});
  expectError(
      at,
      "events:\n  - {name: far, t: 0.5, from_step: 5, steps: [{side: left, x: 0.7, y: 0.1, duration: 0.8}]}\nterrain:",
      {"events[0].from_step", "2 steps"});
  expectError(
      at,
      "events:\n  - {name: jump, t: 0.5, from_step: 1, steps: [{side: left, x: 1.6, y: 0.1, duration: 0.8}]}\nterrain:",
      {"events[0].steps[0]", "out of leg reach"});
  expectError(
      at, "events:\n  - {name: none, t: 0.5, from_step: 1, steps: []}\nterrain:", {"events[0].steps", "at least one"});

  const std::string steps =
      "steps:\n  - {side: right, x: 0.3, y: -0.1, duration: 0.8}\n  - {side: left, x: 0.6, y: 0.1, duration: 0.8}\n";
  const std::string command =
      "horizon: 4\ncommand:\n  step_duration: 0.8\n  width: 0.2\n  max_turn: 0.2\n  max_acceleration: 0.1\n"
      "  max_angular_acceleration: 0.1\n  velocities:\n    - {t: 0.0, vx: 0.2, vy: 0.0, omega: 0.0}\n"
      "    - {t: 3.0, vx: 0.0, vy: 0.0, omega: 0.0}\n";
  text = kGood;
  text.replace(text.find(steps), steps.size(), command);
  const auto c = parseScenario(text, "good.yaml", lola()).plan;
  EXPECT_TRUE(c.steps.empty());
  ASSERT_EQ(c.command.commands.size(), 2u);
  EXPECT_EQ(c.command.commands[0].vx, 0.2);
  expectError(steps, command + steps, {"steps", "steps or a command"});
  std::string stopless = command;
  stopless.replace(stopless.find("vx: 0.0, vy: 0.0"), 7, "vx: 0.1");
  expectError(steps, stopless, {"command.velocities", "last command must be zero"});
  expectError(steps, command.substr(command.find("command:")), {"missing field 'horizon'"});
}

TEST(ScenarioYaml, TheTorsoLeanAndTheWeightShift) {
  EXPECT_TRUE(parseScenario(kGood, "good.yaml", lola()).plan.torsoLean.upright()) << "upright unless asked";
  EXPECT_EQ(parseScenario(kGood, "good.yaml", lola()).plan.initialDoubleSupport,
            planner::Scenario{}.initialDoubleSupport);
  std::string text = kGood;
  const std::string at = "step_height: 0.03";
  text.replace(text.find(at), at.size(),
               "step_height: 0.03\ntorso: {pitch: 0.1, roll: -0.05}\ninitial_double_support: 0.5");
  const auto s = parseScenario(text, "good.yaml", lola()).plan;
  EXPECT_EQ(s.torsoLean.pitch, 0.1);
  EXPECT_EQ(s.torsoLean.roll, -0.05);
  EXPECT_EQ(s.initialDoubleSupport, 0.5);
  expectError(at, "step_height: 0.03\ntorso: {pitch: 0.5}", {"torso.pitch", "[-0.3, 0.3]"});
  expectError(at, "step_height: 0.03\ntorso: {yaw: 0.1}", {"torso", "unknown field 'yaw'"});
  expectError(at, "step_height: 0.03\ninitial_double_support: -1", {"initial_double_support", "[0, 10]"});
}

TEST(ScenarioYaml, BadInputNamesFileLineAndField) {
  expectError("duration: 0.8}\n  - {side: left", "duration: -0.8}\n  - {side: left",
              {"bad.yaml:9:", "steps[0].duration", "expected a number in [0.3, 10]"});
  expectError("duration: 0.8}\n  - {side: left", "duration: .nan}\n  - {side: left",
              {"bad.yaml:9:", "steps[0].duration", "finite"});
  expectError("x: 0.6", "x: far", {"bad.yaml:10:", "steps[1].x", "expected a number [m], got 'far'"});
  expectError("side: left", "side: middle", {"steps[1].side", "expected one of left, right"});
  expectError("step_height: 0.03", "step_hieght: 0.03", {"bad.yaml:3:", "unknown field 'step_hieght'"});
  expectError("name: test\n", "", {"missing field 'name'"});
  expectError("max_torso_error_deg: 2.5", "max_torso_eror_deg: 2.5", {"unknown field 'max_torso_eror_deg'"});
  expectError("max_torso_error_deg: 2.5", "max_torso_error_deg: -1", {"expect.max_torso_error_deg", "[deg]"});
  expectError("wpg-scenario 1", "wpg-scenario 2", {"bad.yaml:1:", "format", "expected 'wpg-scenario 1'"});
  expectError("x: 0.6", "x: 1.5", {"steps[1]", "out of leg reach"});
  expectError("{side: left, x: 0.6, y: 0.1", "{side: left, x: 0.6, y: -0.3",
              {"steps[1]", "would cross the stance foot"});
  expectError("{side: left, x: 0.6, y: 0.1", "{side: left, x: 0.4, y: -0.05", {"steps[1]", "the feet overlap"});
  expectError("size: [0.6, 1.0, 0.125]", "size: [0.6, 0.0, 0.125]", {"terrain[0].size", "positive"});
  expectError(
      "steps:\n  - {side: right, x: 0.3, y: -0.1, duration: 0.8}\n  - {side: left, x: 0.6, y: 0.1, duration: 0.8}\n",
      "steps: 3\n", {"bad.yaml:8:", "steps", "expected a list"});
  expectError("left: {x: 0.0, y: 0.1}", "left: {x: 0.0, y: 0.1", {"bad.yaml:", "YAML syntax error"});
}

TEST(ConfigFiles, MissingFileAndBadRobotFile) {
  EXPECT_THROW(loadRobotParameters(kRoot + "/no/such/robot.yaml"), ConfigError);
  try {
    parseRobotParameters("format: wpg-robot 1\nm_t: 54\n", "robot.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing field 'm_F'"), std::string::npos) << e.what();
  }
}

/// The shipped file at `path` with `from` replaced by `to` must fail to parse with a ConfigError
/// whose message contains every one of `parts`.
template <class Parse>
void expectEditedFileError(const std::string& path, const std::string& from, const std::string& to,
                           const std::vector<std::string>& parts, Parse&& parse) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    parse(text);
    FAIL() << "no error for " << to;
  } catch (const ConfigError& e) {
    for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ControllerYaml, ShippedGainsAndBadInput) {
  const std::string path = kRoot + "/models/lola/controller.yaml";
  const sim::ClosedLoopParameters o = loadControllerParameters(path);
  EXPECT_TRUE(o.controller.stabilize);
  EXPECT_GT(o.controller.ik.footGain, 0.0);
  EXPECT_GT(o.controller.stabilizer.admittance, 0.0);
  EXPECT_GT(o.controller.settleTime, 0.0);
  EXPECT_GT(o.controller.estimator.contactForce, o.controller.estimator.switchForce);
  EXPECT_GT(o.fall.maxTilt, 0.0);
  EXPECT_EQ(o.controller.replanning.period, 0.6);
  EXPECT_EQ(o.controller.replanning.latency, 0.01);
  EXPECT_FALSE(o.controller.replanning.asynchronous);
  EXPECT_TRUE(o.controller.stabilizer.anchorOwnYaw);
  EXPECT_TRUE(o.controller.stabilizer.swingAimStanceYaw);
  EXPECT_EQ(o.controller.stabilizer.groundDeadband, 0.005);
  EXPECT_EQ(o.controller.stabilizer.groundSettleTime, 0.05);

  auto expectControllerError = [&](const std::string& from, const std::string& to,
                                   const std::vector<std::string>& parts) {
    expectEditedFileError(path, from, to, parts,
                          [](const std::string& text) { parseControllerParameters(text, "ctl.yaml"); });
  };
  expectControllerError("foot_gain: 200.0", "foot_gain: -5", {"ctl.yaml:", "ik.foot_gain", "> 0"});
  expectControllerError("admittance: 0.002", "admitance: 0.002", {"unknown field 'admitance'"});
  expectControllerError("enabled: true", "enabled: yes please", {"stabilizer.enabled", "expected one of"});
  expectControllerError("max_tilt: 0.6", "max_tilt: .inf", {"fall.max_tilt", "finite"});
  expectControllerError("  hold_time: 1.0", "", {"closed_loop", "missing field 'hold_time'"});
  expectControllerError("mode: deterministic", "mode: soon", {"replanning.mode", "expected one of"});
  expectControllerError("period: 0.6", "period: 0", {"replanning.period", "[0.01, 10]"});
  expectControllerError("switch_force: 20.0", "switch_force: 200.0", {"estimator.switch_force", "contact_force"});
  expectControllerError("yaw_time: 0.0", "yaw_time: fast", {"estimator.yaw_time", "expected a number [s]"});
  expectControllerError("velocity_fusion_time: 0.02", "velocity_fusion_time: -0.1",
                        {"estimator.velocity_fusion_time", "[s]"});
  expectControllerError("anchor_yaw: own", "anchor_yaw: mine", {"stabilizer.anchor_yaw", "expected one of"});
  expectControllerError("swing_aim: stance_yaw", "swing_aim: stance", {"stabilizer.swing_aim", "expected one of"});
  expectControllerError("  swing_aim: stance_yaw", "", {"stabilizer", "missing field 'swing_aim'"});
  expectControllerError("ground_deadband: 0.005", "ground_deadband: -0.005", {"stabilizer.ground_deadband"});
  expectControllerError("ground_settle_time: 0.05", "ground_settle_time: 2", {"stabilizer.ground_settle_time"});
  expectControllerError("late_contact_depth: 0.04", "late_contact_depth: 0.5",
                        {"stabilizer.late_contact_depth", "[m]"});
  expectControllerError("  touchdown_release: 0.1 ", "  touchdown_releas: 0.1 ", {"unknown field 'touchdown_releas'"});
  expectControllerError("  edge_contact_speed: 0.5 ", "  edge_contact_speed: -1 ",
                        {"stabilizer.edge_contact_speed", "[m/s]"});
  expectControllerError("  lift: 0.16 ", "  lift: 0.6 ", {"trip.lift", "[m]"});
  expectControllerError("  min_speed: 1.0 ", "  min_sped: 1.0 ", {"unknown field 'min_sped'"});
  expectControllerError("  lower_speed: 0.25 ", "", {"trip", "missing field 'lower_speed'"});
  expectControllerError("  walk_on: true ", "  walk_on: yes ", {"trip.walk_on"});
  expectControllerError("  walk_on_blend: 0.5 ", "  walk_on_blend: 0 ", {"trip.walk_on_blend", "[s]"});
  expectControllerError("  walk_on_delay: 0.5 ", "", {"trip", "missing field 'walk_on_delay'"});

  // The defaults in controllers/parameters.h are the shipped values (early and late contact).
  const controllers::StabilizerParameters defaults;
  EXPECT_EQ(o.controller.stabilizer.lateContactDepth, defaults.lateContactDepth);
  EXPECT_EQ(o.controller.stabilizer.touchdownRelease, defaults.touchdownRelease);
  EXPECT_EQ(o.controller.stabilizer.edgeContactSpeed, defaults.edgeContactSpeed);
  EXPECT_EQ(o.controller.stabilizer.landingGain, defaults.landingGain);
  EXPECT_EQ(o.controller.stabilizer.swingAimStanceYaw, defaults.swingAimStanceYaw);
  EXPECT_EQ(o.controller.stabilizer.anchorOwnYaw, defaults.anchorOwnYaw);
  EXPECT_EQ(o.controller.estimator.velocityFusionTime, controllers::EstimatorParameters().velocityFusionTime);
  const controllers::TripParameters trip;  // the stop at a blocked foot
  EXPECT_EQ(o.controller.trip.enabled, trip.enabled);
  EXPECT_EQ(o.controller.trip.minSpeed, trip.minSpeed);
  EXPECT_EQ(o.controller.trip.force, trip.force);
  EXPECT_EQ(o.controller.trip.time, trip.time);
  EXPECT_EQ(o.controller.trip.retreat, trip.retreat);
  EXPECT_EQ(o.controller.trip.lift, trip.lift);
  EXPECT_EQ(o.controller.trip.liftTime, trip.liftTime);
  EXPECT_EQ(o.controller.trip.overTime, trip.overTime);
  EXPECT_EQ(o.controller.trip.lowerSpeed, trip.lowerSpeed);
  EXPECT_EQ(o.controller.trip.shiftTime, trip.shiftTime);
  EXPECT_EQ(o.controller.trip.walkOn, trip.walkOn);
  EXPECT_EQ(o.controller.trip.walkOnDelay, trip.walkOnDelay);
  EXPECT_EQ(o.controller.trip.walkOnBlend, trip.walkOnBlend);
}

// Model-error files: the shipped example and bad input.
TEST(ModelErrorYaml, ShippedExampleAndBadInput) {
  const std::string path = kRoot + "/models/lola/model_errors/heavy_torso.yaml";
  const sim::ModelError e = loadModelError(path);
  ASSERT_EQ(e.bodies.size(), 1u);
  EXPECT_EQ(e.bodies[0].body, "torso");
  EXPECT_EQ(e.bodies[0].massScale, 1.05);
  EXPECT_EQ(e.bodies[0].comOffset, Eigen::Vector3d(0.02, 0.0, 0.0));
  EXPECT_EQ(e.source, path);
  auto expectError = [&](const std::string& from, const std::string& to, const std::vector<std::string>& parts) {
    expectEditedFileError(path, from, to, parts, [](const std::string& text) { parseModelError(text, "me.yaml"); });
  };
  expectError("mass_scale: 1.05", "mass_scale: 0", {"me.yaml:", "bodies.torso.mass_scale", "> 0"});
  expectError("com_offset: [0.02, 0.0, 0.0]", "com_offset: [0.02, 0.0]", {"bodies.torso.com_offset", "3 numbers"});
  expectError("mass_scale: 1.05", "mass_scal: 1.05", {"unknown field 'mass_scal'"});
  expectError("  torso: {mass_scale: 1.05, com_offset: [0.02, 0.0, 0.0]}", "  - torso", {"bodies", "by name"});
  expectError("format: wpg-model-error 1", "format: wpg-model-error 2", {"format"});

  // The elastic joints' stiffness scale, alone or with bodies; > 0 and at most 100.
  const sim::ModelError soft = parseModelError("format: wpg-model-error 1\njoint_stiffness_scale: 0.5\n", "s.yaml");
  EXPECT_EQ(soft.jointStiffnessScale, 0.5);
  EXPECT_TRUE(soft.bodies.empty());
  EXPECT_FALSE(soft.empty());
  const sim::ModelError both = parseModelError(
      "format: wpg-model-error 1\njoint_stiffness_scale: 2\nbodies:\n  torso: {mass_scale: 1.1}\n", "b.yaml");
  EXPECT_EQ(both.jointStiffnessScale, 2.0);
  ASSERT_EQ(both.bodies.size(), 1u);
  EXPECT_EQ(e.jointStiffnessScale, 1.0) << "not given: the model's";
  for (const char* bad : {"0", "-1", "101", "soft"}) {
    try {
      parseModelError(std::string("format: wpg-model-error 1\njoint_stiffness_scale: ") + bad + "\n", "k.yaml");
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find("k.yaml:2"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("joint_stiffness_scale"), std::string::npos) << error.what();
    }
  }
}

// The sensor model file: the shipped one loads with its documented values, every field is
// checked (type, range, whole ticks, unknown fields), and messages name file, line and field.
TEST(SensorYaml, ShippedSensorsAndBadInput) {
  const std::string path = kRoot + "/models/lola/sensors.yaml";
  const sim::SensorModelParameters p = loadSensorParameters(path);
  EXPECT_EQ(p.seed, 1u);
  EXPECT_NEAR(p.encoderResolution, 2.0 * M_PI / 131072.0, 1e-7) << "17-bit encoder count [rad]";
  EXPECT_GT(p.gyroNoise, 0.0);
  EXPECT_GT(p.gyroBiasWalk, 0.0);
  EXPECT_GT(p.forceNoise, 0.0);
  EXPECT_GT(p.ftCutoff, 0.0);
  EXPECT_EQ(p.sensorDelay + p.actuatorDelay, 0) << "LOLA's I/O latency is below 1 ms: the loop's own tick";
  // Every per-run error, walk and drive imperfection is on by default (issue 29).
  for (double v : {p.encoderOffset, p.attitudeBias, p.attitudeBiasWalk, p.misalignment, p.accelerometerBias,
                   p.forceOffset, p.torqueOffset, p.forceDrift, p.torqueDrift, p.drives.coulombFriction,
                   p.drives.viscousFriction, p.drives.backlash, p.drives.noLoadSpeed}) {
    EXPECT_GT(v, 0.0);
  }
  EXPECT_NEAR(p.drives.backlash, M_PI / 180.0 / 60.0, 1e-5) << "rad: 1 arcmin";
  EXPECT_LT(p.drives.cornerSpeed, p.drives.noLoadSpeed);
  const sim::SensorModelParameters ideal = sim::SensorModelParameters::ideal();
  EXPECT_EQ(ideal.gyroNoise + ideal.forceNoise + ideal.encoderResolution + ideal.attitudeNoise, 0.0);
  EXPECT_EQ(ideal.sensorDelay + ideal.actuatorDelay, 0);

  auto expectError = [&](const std::string& from, const std::string& to, const std::vector<std::string>& parts) {
    expectEditedFileError(path, from, to, parts,
                          [](const std::string& text) { parseSensorParameters(text, "sensors.yaml"); });
  };
  expectError("format: wpg-sensors 1", "format: wpg-sensors 2", {"sensors.yaml:", "format"});
  expectError("actuator_ticks: 0", "actuator_ticks: 1.5", {"delay.actuator_ticks", "whole number"});
  expectError("actuator_ticks: 0", "actuator_ticks: -1", {"delay.actuator_ticks"});
  expectError("force_noise: 0.5", "force_noise: -0.5", {"force_torque.force_noise"});
  expectError("gyro_noise: 8.0e-4", "gyro_noise: .nan", {"imu.gyro_noise", "finite"});
  expectError("cutoff: 200.0", "cutof: 200.0", {"unknown field 'cutof'"});
  expectError("seed: 1", "seed: 1.5", {"seed", "whole number"});
  expectError("  force: 10.0", "", {"contact_switches"});
  expectError("  backlash: 2.9e-4", "  backlash: -1", {"drives.backlash"});
  expectError("  corner_speed: 5.0", "  corner_speed: 9.5", {"drives.corner_speed", "less than no_load_speed"});
  expectError("  misalignment: 8.7e-4 ", "", {"imu", "misalignment"});
  expectError("  force_drift: 0.1", "  force_drift: x", {"force_torque.force_drift"});
  expectError("  thickness: 0.01", "  thickness: 0", {"sole_pads.thickness", "> 0"});
  expectError("  velocity_feedforward: 0.0", "  velocity_feedforward: 1.5", {"drives.velocity_feedforward"});
  EXPECT_EQ(p.drives.velocityFeedforward, 0.0) << "the velocity loop damps the motion (sensors.yaml)";
  EXPECT_EQ(p.solePads.modulus, 4e5) << "LOLA's soles: sponge pads (docs/results.md, Sole pads)";
}

}  // namespace
}  // namespace wpg::config
