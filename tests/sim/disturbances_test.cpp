// Disturbances (issue 15): pushes act on their body in their window only, sensor faults reach the
// readings, friction patches take over the soles' contact friction, and the closed loop reports
// per disturbance whether the robot recovered.
#include "wpg/sim/disturbances.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "wpg/config/yaml_config.h"
#include "wpg/sim/closed_loop.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
const std::string kElastic = kRoot + "/models/lola/lola_elastic.xml";

// A push sets the body's external force (at its CoM, in the scenario's frame) for t in
// [time, time + duration) and clears it after; two pushes on one body add up.
TEST(DisturbanceSchedule, PushesActInTheirWindowOnly) {
  Simulation sim(kElastic, {}, WorldPlacement{{0.3, -0.2}, 0.5});
  SensorModel sensors(sim, SensorModelParameters::ideal());
  Disturbances d;
  d.pushes = {{1.0, 0.1, "torso", Eigen::Vector3d(10.0, 20.0, 0.0)}, {1.05, 0.1, "torso", {0.0, 5.0, 0.0}}};
  DisturbanceSchedule schedule(d, sim);
  const int torso = mj_name2id(&sim.model(), mjOBJ_BODY, "torso");
  auto force = [&] {
    const mjtNum* f = sim.data().xfrc_applied + 6 * torso;
    return Eigen::Vector3d(f[0], f[1], f[2]);
  };
  schedule.apply(0.999, sim, sensors);
  EXPECT_EQ(force().norm(), 0.0);
  schedule.apply(1.0, sim, sensors);
  EXPECT_NEAR(force().norm(), std::hypot(10.0, 20.0), 1e-12);  // turned into MuJoCo's frame, same size
  EXPECT_NEAR(force().x(), std::cos(0.5) * 10.0 - std::sin(0.5) * 20.0, 1e-12);
  schedule.apply(1.06, sim, sensors);
  EXPECT_NEAR(force().norm(), std::hypot(10.0, 25.0), 1e-12);
  schedule.apply(1.2, sim, sensors);
  EXPECT_EQ(force().norm(), 0.0);
  Disturbances bad;
  bad.pushes = {{1.0, 0.1, "tail", Eigen::Vector3d::UnitX()}};
  EXPECT_THROW(DisturbanceSchedule(bad, sim), InputError);
}

// An F/T dropout zeroes that foot's force and torque; an IMU bias step adds to the gyro and turns
// the attitude by its rotation vector (ideal sensors otherwise: the ideal readings plus the fault).
TEST(DisturbanceSchedule, SensorFaultsReachTheReadings) {
  Simulation sim(kElastic, {});
  for (int k = 0; k < 50; ++k) sim.step();
  SensorModel sensors(sim, SensorModelParameters::ideal());
  Disturbances d;
  d.dropouts = {{0.0, 1.0, 1}};
  d.biases = {{0.0, Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(0.0, 0.02, 0.0)}};
  DisturbanceSchedule schedule(d, sim);
  schedule.apply(0.5, sim, sensors);
  const controllers::SensorReadings ideal = sensors.ideal(sim);
  const controllers::SensorReadings& r = *sensors.read(sim);
  EXPECT_GT(ideal.feet[1].force.norm(), 50.0) << "N: the right foot carries weight";
  EXPECT_EQ(r.feet[1].force.norm(), 0.0);
  EXPECT_EQ(r.feet[1].torque.norm(), 0.0);
  EXPECT_NEAR((r.feet[0].force - ideal.feet[0].force).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.imu.gyro - ideal.imu.gyro - Eigen::Vector3d(0.01, -0.02, 0.03)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(ideal.imu.orientation.angularDistance(r.imu.orientation), 0.02, 1e-9);
  schedule.apply(1.5, sim, sensors);  // the dropout is over, the bias stays
  const controllers::SensorReadings& later = *sensors.read(sim);
  EXPECT_GT(later.feet[1].force.norm(), 50.0);
  EXPECT_NEAR((later.imu.gyro - sensors.ideal(sim).imu.gyro).norm(), std::sqrt(0.0014), 1e-12);
}

// A friction patch is a 2 mm sheet whose contacts carry its friction, not the soles' (its priority
// above the soles'):
// the robot started on it stands on it with friction 0.3 in every contact.
TEST(FrictionPatch, ItsFrictionTakesOverTheSoles) {
  FrictionPatch ice{"ice", Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d(1.0, 1.0), 0.3};
  RobotStart start;
  start.midSole = Eigen::Vector3d(0.5, 0.0, FrictionPatch::kThickness);
  World world;
  world.disturbances.patches = {ice};
  Simulation sim(kElastic, world, {}, start);
  const int geom = mj_name2id(&sim.model(), mjOBJ_GEOM, "patch_ice");
  ASSERT_GE(geom, 0);
  EXPECT_GT(sim.model().geom_priority[geom],
            sim.model().geom_priority[mj_name2id(&sim.model(), mjOBJ_GEOM, "left_heel_geom")]);
  EXPECT_NEAR(sim.model().geom_size[3 * geom + 2], 0.5 * FrictionPatch::kThickness, 1e-15);
  for (int k = 0; k < 200; ++k) sim.step();
  int onPatch = 0;
  for (int c = 0; c < sim.data().ncon; ++c) {
    const mjContact& contact = sim.data().contact[c];
    EXPECT_TRUE(contact.geom[0] == geom || contact.geom[1] == geom)
        << "a contact off the patch: " << mj_id2name(&sim.model(), mjOBJ_GEOM, contact.geom[0]) << " - "
        << mj_id2name(&sim.model(), mjOBJ_GEOM, contact.geom[1]);
    if (contact.geom[0] == geom || contact.geom[1] == geom) {
      EXPECT_NEAR(contact.friction[0], 0.3, 1e-12);
      ++onPatch;
    }
  }
  EXPECT_GE(onPatch, 4) << "both soles stand on the patch";
}

struct Loop {
  planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot);
  planner::Scenario scenario = file.plan;
  ClosedLoopOptions options;
  Loop() {
    options.parameters = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
    options.sensors = config::loadSensorParameters(kRoot + "/models/lola/sensors.yaml");
    options.controllerModel = kRoot + "/models/lola/lola.xml";
    options.until = 4.0;
  }
  RunSummary run(const Disturbances& d) {
    ClosedLoopOptions o = options;
    Simulation sim(kElastic, World{file.world.terrain, d}, {}, robotStart(scenario));
    return runScenario(scenario, robot, {}, sim, o, false);
  }
};

// The closed loop's verdicts: a push of zero force changes nothing (bit for bit); 5 N s sideways
// in single support is recovered from, with a larger torso error than the undisturbed walk's;
// 30 N s is not (the fall is reported after the push); a push after the run's end is not reached.
TEST(DisturbedClosedLoop, ReportsWhetherTheRobotRecovered) {
  Loop loop;
  const RunSummary calm = loop.run({});
  Disturbances zero;
  zero.pushes = {{1.5, 0.1, "torso", Eigen::Vector3d::Zero()}, {9.0, 0.1, "torso", Eigen::Vector3d::UnitY()}};
  const RunSummary same = loop.run(zero);
  EXPECT_EQ(same.maxTorsoRollError, calm.maxTorsoRollError);
  EXPECT_EQ(same.zmpTrackingRms, calm.zmpTrackingRms);
  ASSERT_EQ(same.disturbances.size(), 2u);
  EXPECT_TRUE(same.disturbances[0].happened && same.disturbances[0].recovered);
  EXPECT_FALSE(same.disturbances[1].happened) << "after the run's end (4 s)";

  Disturbances small;
  small.pushes = {{1.5, 0.1, "torso", Eigen::Vector3d(0.0, 50.0, 0.0)}};
  const RunSummary pushed = loop.run(small);
  EXPECT_FALSE(pushed.fall.fallen());
  ASSERT_EQ(pushed.disturbances.size(), 1u);
  EXPECT_TRUE(pushed.disturbances[0].recovered);
  EXPECT_GT(pushed.disturbances[0].peakTorsoError, std::max(calm.maxTorsoRollError, calm.maxTorsoPitchError));

  Disturbances large;
  large.pushes = {{1.5, 0.1, "torso", Eigen::Vector3d(0.0, 300.0, 0.0)}};
  const RunSummary fell = loop.run(large);
  EXPECT_TRUE(fell.fall.fallen());
  ASSERT_EQ(fell.disturbances.size(), 1u);
  EXPECT_FALSE(fell.disturbances[0].recovered);
  EXPECT_GT(fell.disturbances[0].fellAfter, 0.0);
  EXPECT_NEAR(fell.disturbances[0].fellAfter, fell.fall.time - 1.5, 0.01) << "s";
}

// The scenario file's section: what parses, and errors naming the field.
TEST(DisturbancesYaml, ParsesAndNamesBadFields) {
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  const sim::Disturbances d = config::loadScenario(kRoot + "/scenarios/push_recovery.yaml", robot).world.disturbances;
  ASSERT_EQ(d.pushes.size(), 1u);
  EXPECT_EQ(d.pushes[0].body, "torso");
  EXPECT_EQ(d.pushes[0].force.y(), 50.0);
  ASSERT_EQ(d.dropouts.size(), 1u);
  EXPECT_EQ(d.dropouts[0].foot, 0);
  ASSERT_EQ(d.patches.size(), 1u);
  EXPECT_EQ(d.patches[0].friction, 0.3);
  EXPECT_TRUE(config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot).world.disturbances.empty());
  std::ifstream flat(kRoot + "/scenarios/flat_10_steps.yaml");
  const std::string head = std::string(std::istreambuf_iterator<char>(flat), {}) + "disturbances:\n";
  auto expectError = [&](const std::string& section, const std::string& fragment) {
    try {
      config::parseScenario(head + section, "d.yaml", robot);
      FAIL() << "no error for " << section;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError("  pushes: [{t: 1, duration: 0.1, body: torso, force: [0, 9000, 0]}]\n", "disturbances.pushes[0].force");
  expectError("  pushes: [{t: 1, duration: 0, body: torso, force: [0, 1, 0]}]\n", "duration");
  expectError("  ft_dropouts: [{t: 1, duration: 0.1, foot: middle}]\n", "foot");
  expectError("  imu_bias_steps: [{t: 1}]\n", "gyro [rad/s] or attitude");
  expectError("  winds: []\n", "unknown field 'winds'");
  expectError(
      "  friction_patches: [{name: a, center: [0, 0], size: [1, 1], friction: 0.2}, "
      "{name: a, center: [1, 0], size: [1, 1], friction: 0.2}]\n",
      "a second patch named 'a'");
}

}  // namespace
}  // namespace wpg::sim
