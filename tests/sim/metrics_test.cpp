// The run's metrics (issue 28): the drift-free ones see the walk, not where it is.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/error.h"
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

const std::string kElastic = kRoot + "/models/lola/lola_elastic.xml";

// A joint's link side (motor + spring) beyond its range by more than the margin is a violation,
// dated when it began, its size the largest breach; within the margin it is none.
TEST(LimitMonitor, FlagsALinkBeyondItsRangeWithItsTimeAndLargestSize) {
  Simulation s(kElastic, {});
  const mjModel& m = s.model();
  mjData& d = const_cast<mjData&>(s.data());  // the state set by hand (as elastic_joints_test does)
  const int knee = s.joint("left_knee"), spring = s.springOf(knee);
  ASSERT_GE(spring, 0);
  LimitMonitor monitor(s, {1e-3, 0.05});
  std::vector<Violation> v;
  const double high = m.jnt_range[2 * knee + 1];
  auto set = [&](double motor, double deflection) {  // the servo's target where the motor is: no torque limit
    d.qpos[m.jnt_qposadr[knee]] = motor, d.qpos[m.jnt_qposadr[spring]] = deflection;
    for (int a = 0; a < m.nu; ++a) d.ctrl[a] = d.qpos[m.jnt_qposadr[m.actuator_trnid[2 * a]]];
    mj_forward(&m, &d);
  };
  set(high - 0.01, 0.0105);  // 0.5 mrad beyond: within the margin
  monitor.record(1.0, s, v);
  EXPECT_TRUE(v.empty());
  set(high - 0.01, 0.03);  // the motor inside its range, the link 20 mrad beyond
  monitor.record(1.5, s, v);
  set(high, 0.05);
  monitor.record(1.6, s, v);
  set(high - 0.01, 0.02);
  monitor.record(1.7, s, v);
  ASSERT_EQ(v.size(), 1u) << describe(v.back());
  EXPECT_EQ(v[0].what, "left_knee beyond its range (link side)");
  EXPECT_EQ(v[0].time, 1.5);
  EXPECT_NEAR(v[0].size, 0.05, 1e-12) << "rad";
  EXPECT_EQ(v[0].unit, "rad");
  EXPECT_EQ(describe(v[0]), "left_knee beyond its range (link side) by 0.05 rad at 1.50 s");
}

// A drive held at its torque limit longer than torqueLimitTime without a break is a violation,
// dated when it reached the limit, its size how long it stayed; a shorter saturation is none.
TEST(LimitMonitor, FlagsADriveHeldAtItsTorqueLimitLongerThanAllowed) {
  Simulation s(kElastic, {});
  const mjModel& m = s.model();
  mjData& d = const_cast<mjData&>(s.data());
  const int a = s.actuator("right_knee");
  ASSERT_TRUE(m.actuator_forcelimited[a]);
  LimitMonitor monitor(s, {1e-3, 0.05});
  std::vector<Violation> v;
  const double rest = d.ctrl[a];
  auto tick = [&](double t, bool saturate) {
    d.ctrl[a] = saturate ? rest + 1.0 : rest;  // 1 rad of servo error: far beyond the force range
    mj_forward(&m, &d);
    monitor.record(t, s, v);
  };
  for (int k = 0; k <= 40; ++k) tick(0.001 * k, true);  // 40 ms at the limit
  tick(0.041, false);
  EXPECT_TRUE(v.empty()) << describe(v.front());
  for (int k = 0; k <= 80; ++k) tick(1.0 + 0.001 * k, true);  // 80 ms
  tick(1.081, false);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].what, "right_knee at its torque limit");
  EXPECT_NEAR(v[0].time, 1.0, 1e-12);
  EXPECT_NEAR(v[0].size, 0.080, 1e-9) << "s";
}

// The scenario's bounds: each one a run does not keep is a violation naming the bound, the value
// and the time of its extreme; the verdict line lists them; a fall is the verdict whatever else.
TEST(Verdict, NamesTheBoundsARunDoesNotKeep) {
  RunSummary r;
  r.maxTorsoRollError = 2.0 * M_PI / 180.0, r.maxTorsoPitchError = 3.5 * M_PI / 180.0, r.maxTorsoErrorTime = 4.25;
  r.maxStepError = 0.0081, r.maxStepErrorTime = 6.5;
  r.zmpTrackingRmsSupport = 0.020, r.simulatedTime = 11.0;
  r.minKneeReserve = 0.15, r.minKneeReserveTime = 2.0, r.minAnkleReserve = 0.3;
  const Expectations e = {{"max_torso_error_deg", 3.0},
                          {"max_landing_error_mm", 8.8},
                          {"max_zmp_tracking_rms_mm", 26.4},
                          {"min_knee_reserve_rad", 0.2},
                          {"min_ankle_reserve_rad", 0.15}};
  const std::vector<Violation> v = expectationViolations(r, e);
  ASSERT_EQ(v.size(), 2u);  // the torso error and the knee reserve, in the bounds' (alphabetical) order
  EXPECT_EQ(v[0].what, "max_torso_error_deg 3.5 > 3");
  EXPECT_EQ(v[0].time, 4.25);
  EXPECT_NEAR(v[0].size, 0.5, 1e-12) << "deg";
  EXPECT_EQ(v[1].what, "min_knee_reserve_rad 0.15 < 0.2");
  EXPECT_EQ(v[1].time, 2.0);
  EXPECT_EQ(verdictLine(r), "walked");
  EXPECT_EQ(r.verdict(), Verdict::kWalked);
  r.violations = v;
  EXPECT_EQ(r.verdict(), Verdict::kViolated);
  EXPECT_EQ(verdictLine(r),
            "walked with violations: max_torso_error_deg 3.5 > 3 by 0.5 deg at 4.25 s; min_knee_reserve_rad 0.15 < "
            "0.2 by 0.05 rad at 2.00 s");
  r.fall.reason = FallReason::kTorsoTilted, r.fall.time = 7.1234;
  EXPECT_EQ(r.verdict(), Verdict::kFell);
  EXPECT_EQ(verdictLine(r), "fell at 7.123 s (torso tilted)");
  EXPECT_THROW(expectedMetric(r, "max_anything"), InvalidArgumentError);
}

// A walk stopped at a blocked foot (controllers/trip_stop.h) is a violation unless the scenario's
// max_stops allows it (the one bound with a default, 0); an allowed stop is in the verdict line.
TEST(Verdict, AStopIsAViolationUnlessTheScenarioExpectsIt) {
  RunSummary r;
  EXPECT_TRUE(expectationViolations(r, {}).empty());
  r.stops = 1, r.stoppedAt = 3.9412, r.stoppedFoot = planner::Side::kRight, r.stopForce = 317.4;
  const std::vector<Violation> v = expectationViolations(r, {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].what, "walk stopped: the right foot blocked mid-step, horizontal force 317 N");
  EXPECT_EQ(v[0].time, 3.9412);
  EXPECT_EQ(expectationViolations(r, {{"max_stops", 0.0}}).size(), 1u);
  EXPECT_TRUE(expectationViolations(r, {{"max_stops", 1.0}}).empty());
  EXPECT_EQ(expectedMetric(r, "max_stops"), 1.0);
  EXPECT_EQ(stopCause(r), "the right foot blocked mid-step, horizontal force 317 N");
  EXPECT_EQ(verdictLine(r),
            "walked, stopped at 3.941 s: the right foot blocked mid-step, horizontal force 317 N, standing");
}

/// flat_10_steps closed loop (LOLA's sensors, the elastic robot), the true robot moved by `offset`
/// after it was placed on the plan's start: the controller, which believes it stands there, walks
/// the same walk `offset` away from the plan.
/// `finalStand` [s], when given, replaces the scenario's standing after the last step.
RunSummary walkDisplaced(const Eigen::Vector3d& offset, std::optional<double> finalStand = std::nullopt) {
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  planner::Scenario s = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot).plan;
  if (finalStand) s.finalDoubleSupport = *finalStand;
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
  EXPECT_NEAR(there.zmpTrackingRmsWalking, here.zmpTrackingRmsWalking, 0.5e-3);
  EXPECT_NEAR(there.maxStepError, here.maxStepError, 0.5e-3);
  for (std::size_t k = 0; k < here.landings.size(); ++k) {
    const Landing &a = here.landings[k], &b = there.landings[k];
    EXPECT_EQ(a.side, b.side);
    EXPECT_NEAR(b.stepError, a.stepError, 0.5e-3) << "landing " << k;
    EXPECT_NEAR((b.offset - a.offset - offset.head<2>()).norm(), 0.0, 0.5e-3) << "landing " << k;
  }
  EXPECT_NEAR(there.driftPerStep, here.driftPerStep, 0.1e-3);
}

// Standing 4 s instead of 1 s after the same ten steps: the whole run's drift-free RMS falls (by
// 2.0 mm when written), as standing tracks better than walking, while the walk's RMS, from the
// first lift-off to the last touchdown, stays within 0.5 mm (two standard deviations of its
// spread over sensor-noise seeds): what a longer stand or a longer walk must not move.
TEST(DriftFreeMetrics, TheWalksZmpTrackingDoesNotSeeTheStandingAroundIt) {
  const RunSummary brief = walkDisplaced(Eigen::Vector3d::Zero(), 1.0);
  const RunSummary longer = walkDisplaced(Eigen::Vector3d::Zero(), 4.0);
  ASSERT_FALSE(brief.fall.fallen()) << brief.fall.detail;
  ASSERT_FALSE(longer.fall.fallen()) << longer.fall.detail;
  EXPECT_GT(brief.zmpTrackingRmsWalking, brief.zmpTrackingRmsSupport);
  EXPECT_LT(longer.zmpTrackingRmsSupport, brief.zmpTrackingRmsSupport - 1.0e-3);
  EXPECT_NEAR(longer.zmpTrackingRmsWalking, brief.zmpTrackingRmsWalking, 0.5e-3);
}

}  // namespace
}  // namespace wpg::sim
