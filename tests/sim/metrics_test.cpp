// The run's metrics (issue 28): the drift-free ones see the walk, not where it is.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "wpg/config/yaml_config.h"
#include "wpg/sim/closed_loop.h"
#include "wpg/sim/metrics.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;

TEST(GroundFrame, ExpressesPointsInItsOriginAndHeading) {
  const GroundFrame f{{1.0, 2.0}, M_PI / 2};  // x axis along the world's y
  const Eigen::Vector2d p = f.local({1.0, 2.5});
  EXPECT_NEAR(p.x(), 0.5, 1e-15);  // m
  EXPECT_NEAR(p.y(), 0.0, 1e-15);
  const Eigen::Vector2d q = f.local({0.7, 2.0});  // 0.3 m along the world's -x, the frame's +y
  EXPECT_NEAR(q.x(), 0.0, 1e-15);
  EXPECT_NEAR(q.y(), 0.3, 1e-15);
}

TEST(GroundFrame, MidwayTakesTheMeanPositionAndTheShorterMeanYaw) {
  const GroundFrame m = GroundFrame::midway({{0.0, 0.2}, 3.1}, {{0.4, -0.2}, -3.1});
  EXPECT_NEAR(m.origin.x(), 0.2, 1e-15);
  EXPECT_NEAR(m.origin.y(), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(m.yaw), M_PI, 1e-12);  // rad: across +-pi, not 0
  EXPECT_NEAR(GroundFrame::midway({{0, 0}, 0.2}, {{0, 0}, 0.6}).yaw, 0.4, 1e-12);
}

/// flat_10_steps closed loop (LOLA's sensors, the elastic robot), the true robot moved by `offset`
/// after it was placed on the plan's start: the controller, which believes it stands there, walks
/// the same walk `offset` away from the plan.
RunSummary walkDisplaced(const Eigen::Vector3d& offset) {
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  const planner::Scenario s = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot).plan;
  ClosedLoopOptions o;
  o.parameters = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
  o.sensors = config::loadSensorParameters(kRoot + "/models/lola/sensors.yaml");
  o.controllerModel = kRoot + "/models/lola/lola.xml";
  Simulation sim(kRoot + "/models/lola/lola_elastic.xml", World{s.terrain, {}}, {}, robotStart(s));
  ScenarioLoop run(s, robot, {}, sim, o, false);
  sim.translateRobot(offset);
  while (run.loop().tick()) {
  }
  return run.loop().summary();
}

// Moved by 40 mm, -25 mm, the robot walks the same steps: the world-frame ZMP tracking and landing
// error take up the offset's 47 mm, the drift-free ones stay within 0.5 mm of the undisplaced
// run's, and the drift grows by the offset while its rate per step stays within 0.1 mm. (The two
// runs differ in MuJoCo's floating point only: the tolerances are two orders above what that moves.)
TEST(DriftFreeMetrics, DoNotSeeARigidDisplacementOfTheWalk) {
  const RunSummary here = walkDisplaced(Eigen::Vector3d::Zero());
  const Eigen::Vector3d offset(0.040, -0.025, 0.0);  // m
  const RunSummary there = walkDisplaced(offset);
  ASSERT_FALSE(here.fall.fallen()) << here.fall.detail;
  ASSERT_FALSE(there.fall.fallen()) << there.fall.detail;
  ASSERT_EQ(there.landings.size(), here.landings.size());
  ASSERT_EQ(here.landings.size(), 10u);
  const double norm = offset.norm();
  EXPECT_GT(there.zmpTrackingRms, std::hypot(here.zmpTrackingRms, 0.8 * norm));  // RMS of the error plus the offset
  EXPECT_GT(there.maxLandingError, 0.8 * norm);
  EXPECT_NEAR(there.zmpTrackingRmsSupport, here.zmpTrackingRmsSupport, 0.5e-3);
  EXPECT_NEAR(there.maxStepError, here.maxStepError, 0.5e-3);
  for (std::size_t k = 0; k < here.landings.size(); ++k) {
    const Landing &a = here.landings[k], &b = there.landings[k];
    EXPECT_EQ(a.side, b.side);
    EXPECT_NEAR(b.stepError, a.stepError, 0.5e-3) << "landing " << k;
    EXPECT_NEAR((b.offset - a.offset - offset.head<2>()).norm(), 0.0, 0.5e-3) << "landing " << k;
  }
  EXPECT_NEAR(there.driftPerStep, here.driftPerStep, 0.1e-3);
}

}  // namespace
}  // namespace wpg::sim
