#include "wpg/controllers/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "wpg/config/yaml_config.h"

namespace wpg::controllers {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;

struct Plan {
  planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  planner::Scenario scenario;
  explicit Plan(const std::string& yaml) { scenario = config::parseScenario(yaml, "test.yaml", robot); }
};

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
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  const planner::Scenario scenario = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot);
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  sim::Simulation sim(kRoot + "/models/lola/lola.xml", {});
  // Put the robot's feet where the plan starts, then let the IK converge on the first sample.
  const Eigen::Vector3d mid = 0.5 * (sim.sitePosition("left_sole_site") + sim.sitePosition("right_sole_site"));
  sim.translateRobot(Eigen::Vector3d(-mid.x(), -mid.y(), 0.0));
  ResolvedRateIk ik(sim.model(), sim.data(), {});
  auto targetsAt = [&](double t, bool moving) {
    const planner::PatternSample s = pattern.sample(t);
    IkTargets x;
    x.leftFoot = {s.left.motion.position, s.left.orientation,
                  moving ? s.left.motion.velocity : Eigen::Vector3d::Zero()};
    x.rightFoot = {s.right.motion.position, s.right.orientation,
                   moving ? s.right.motion.velocity : Eigen::Vector3d::Zero()};
    x.com = s.com.position;
    x.comVelocity = moving ? s.com.velocity : Eigen::Vector3d::Zero();
    x.leftToe = s.left.phi_T;
    x.rightToe = s.right.phi_T;
    return x;
  };
  for (int k = 0; k < 2000; ++k) ik.step(targetsAt(0.0, false), 0.001);
  EXPECT_LT(ik.errors(targetsAt(0.0, false)).com, 1e-3) << "converged at the start";
  double foot = 0.0, com = 0.0, orientation = 0.0;
  for (double t = 0.0; t <= pattern.endTime(); t += 0.001) {
    const IkTargets x = targetsAt(t, true);
    ik.step(x, 0.001);
    const auto e = ik.errors(x);
    foot = std::max(foot, e.foot);
    com = std::max(com, e.com);
    orientation = std::max(orientation, e.orientation);
  }
  EXPECT_LT(foot, 0.01) << "m";
  EXPECT_LT(com, 0.02) << "m";
  EXPECT_LT(orientation, 0.05) << "rad";
  RecordProperty("max_foot_error_m", std::to_string(foot));
  RecordProperty("max_com_error_m", std::to_string(com));
}

// Closed loop, no stabiliser yet: one step in place completes without a fall.
TEST(ClosedLoop, OneStepInPlaceDoesNotFall) {
  const Plan s(kStepInPlace);
  const planner::WalkingPattern pattern = planner::planWalkingPattern(s.scenario, s.robot, {});
  sim::Simulation sim(kRoot + "/models/lola/lola.xml", {});
  const ClosedLoopSummary r = runClosedLoop(pattern, s.robot, sim, {});
  EXPECT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
  EXPECT_NEAR(r.simulatedTime, pattern.endTime() + 1.0, 0.01);
  EXPECT_LT(r.maxTorsoPitchError, 0.1);
  EXPECT_LT(r.maxTorsoRollError, 0.1);
}

}  // namespace
}  // namespace wpg::controllers

namespace wpg::controllers {
namespace {

// Falls are regressions: every shipped scenario, both collocation modes, the shipped controller
// file; the run completes without a fall and meets the bounds written in the scenario's `expect`.
class ShippedScenarioClosedLoop : public ::testing::TestWithParam<std::tuple<std::string, planner::CollocationMode>> {};

TEST_P(ShippedScenarioClosedLoop, CompletesWithoutAFallWithinItsExpectations) {
  const auto& [name, mode] = GetParam();
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  const planner::Scenario scenario = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot);
  const ClosedLoopOptions options = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
  planner::PlannerOptions plannerOptions;
  plannerOptions.collocation = mode;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, plannerOptions);
  sim::Simulation sim(kRoot + "/models/lola/lola.xml", scenario.terrain);
  const ClosedLoopSummary r = runClosedLoop(pattern, robot, sim, options);
  ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
  EXPECT_NEAR(r.simulatedTime, pattern.endTime() + options.holdTime, 0.01) << "s";

  // Every shipped scenario states all its bounds.
  const auto& e = scenario.expectations;
  for (const char* key : {"max_torso_error_deg", "max_landing_error_mm", "max_zmp_tracking_rms_mm",
                          "min_knee_reserve_rad", "min_ankle_reserve_rad"}) {
    ASSERT_TRUE(e.count(key)) << name << " has no expectation " << key;
  }
  constexpr double kDegrees = 180.0 / M_PI;
  EXPECT_LE(r.maxTorsoRollError * kDegrees, e.at("max_torso_error_deg")) << "roll";
  EXPECT_LE(r.maxTorsoPitchError * kDegrees, e.at("max_torso_error_deg")) << "pitch";
  EXPECT_LE(r.maxLandingError * 1e3, e.at("max_landing_error_mm"));
  EXPECT_LE(r.zmpTrackingRms * 1e3, e.at("max_zmp_tracking_rms_mm"));
  EXPECT_GE(r.minKneeReserve, e.at("min_knee_reserve_rad"));
  EXPECT_GE(r.minAnkleReserve, e.at("min_ankle_reserve_rad"));
  // The arms' null-space motion lowers the commanded vertical angular momentum (turning in place
  // asks for the body's yaw rotation itself, which the arms must not undo entirely).
  EXPECT_LT(r.maxVerticalMomentum, r.maxVerticalMomentumWithoutArms) << "N m s";
  RecordProperty("max_torso_error_deg", std::to_string(std::max(r.maxTorsoRollError, r.maxTorsoPitchError) * kDegrees));
  RecordProperty("real_time_factor", std::to_string(r.realTimeFactor));
}

std::string scenarioTestName(const ::testing::TestParamInfo<std::tuple<std::string, planner::CollocationMode>>& info) {
  return std::get<0>(info.param) +
         (std::get<1>(info.param) == planner::CollocationMode::kQuintic ? "_quintic" : "_cubic");
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenarioClosedLoop,
                         ::testing::Combine(::testing::Values("flat_10_steps", "long_steps", "lateral_steps",
                                                              "platform_12_5cm", "turn_in_place", "stairs_up_down"),
                                            ::testing::Values(planner::CollocationMode::kQuintic,
                                                              planner::CollocationMode::kCubic)),
                         scenarioTestName);

// The walking does not hang on the exact gains: seeded random draws scale six gains of the
// shipped controller file by up to +-5 % each; the platform and the stairs (the scenarios with the
// least margin) still complete without a fall.
TEST(ShippedScenarioClosedLoop, SurvivesPerturbedGains) {
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> scale(0.95, 1.05);
  for (int draw = 0; draw < 2; ++draw) {
    ClosedLoopOptions options = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
    for (double* gain : {&options.ik.footGain, &options.ik.comGain, &options.stabilizer.zmpGain,
                         &options.stabilizer.comGain, &options.stabilizer.admittance, &options.ik.armMomentumGain}) {
      *gain *= scale(rng);
    }
    for (const char* name : {"platform_12_5cm", "stairs_up_down"}) {
      const planner::Scenario scenario = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot);
      const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
      sim::Simulation sim(kRoot + "/models/lola/lola.xml", scenario.terrain);
      const ClosedLoopSummary r = runClosedLoop(pattern, robot, sim, options);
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
  const std::set<std::string> tested = {"flat_10_steps",   "long_steps",    "lateral_steps",
                                        "platform_12_5cm", "turn_in_place", "stairs_up_down"};
  EXPECT_EQ(files, tested);
}

}  // namespace
}  // namespace wpg::controllers
