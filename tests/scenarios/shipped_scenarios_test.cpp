// Every shipped scenario loads and plans in both collocation modes; the platform scenario
// reproduces the paper's observations.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planner/spline_checks.h"
#include "wpg/config/yaml_config.h"
#include "wpg/controllers/online_planner.h"
#include "wpg/planner/online_input.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg {
namespace {

using planner::CollocationMode;

const std::string kRoot = WPG_SOURCE_DIR;

planner::RobotParameters lola() { return config::loadRobotParameters(kRoot + "/models/lola/robot.yaml"); }

/// The walk as planned: once, or, for a scenario that needs replanning (events, a command, a
/// horizon), the plan finally in force after the online WPG ran through it tick by tick (1 kHz,
/// deterministic pick-up, no robot).
planner::WalkingPattern planScenario(const std::string& name, CollocationMode mode) {
  const auto robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot);
  const planner::Scenario& scenario = file.plan;
  planner::PlannerOptions options;
  options.collocation = mode;
  if (!planner::needsReplanning(scenario)) return planner::planWalkingPattern(scenario, robot, options);
  controllers::OnlinePlanner wpg(scenario, robot, options, {}, 0.001, true);  // the whole walk kept
  for (long k = 0; k * 0.001 <= wpg.pattern().endTime(); ++k) wpg.update(k * 0.001);
  EXPECT_GT(wpg.statistics().count, 0) << name;
  return wpg.pattern();
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, PlansInBothModesWithinTheSupportPolygons) {
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    const planner::WalkingPattern p = planScenario(GetParam(), mode);
    EXPECT_GT(p.endTime(), 5.0);
    for (double t = 0.0; t <= p.endTime(); t += 0.01) {
      const planner::PatternSample s = p.sample(t);
      ASSERT_TRUE(planner::polygonContains(*s.supportPolygon, s.zmp.head<2>(), 1e-9)) << GetParam() << " t " << t;
      ASSERT_TRUE(s.com.position.allFinite());
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (int d = 0; d <= 2; ++d) {
        EXPECT_LT(planner::testing::maxJump(p.com(axis), d),
                  1e-8 * (1.0 + planner::testing::maxAtBreakpoints(p.com(axis), d)))
            << GetParam() << " CoM axis " << axis << " derivative " << d;
      }
    }
    EXPECT_LT(p.horizontal().residualRmsX, 100.0) << GetParam() << " [N m]";
    EXPECT_LT(p.horizontal().residualRmsY, 100.0) << GetParam() << " [N m]";
  }
}

// Issue 13, item 2: the plan is consistent with its own model from the first to the last
// millisecond. Every 1 ms the three-mass model's ZMP from the planned motion (eq. 4) stays within
// 25 mm of the planned ZMP and inside the support polygon (the soles), in both modes.
TEST_P(ShippedScenario, TheModelZmpFollowsThePlannedZmpEveryMillisecond) {
  const auto robot = lola();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    const planner::WalkingPattern p = planScenario(GetParam(), mode);
    const planner::ModelZmpCheck c = planner::checkModelZmp(p, robot, 0.001);
    EXPECT_LE(c.maxDeviation, 0.025) << GetParam() << (mode == CollocationMode::kQuintic ? " quintic" : " cubic")
                                     << ": " << c.maxDeviation * 1e3 << " mm at " << c.timeOfMax << " s";
    EXPECT_FALSE(c.leavesSupport) << GetParam() << " first outside at " << c.firstOutside << " s";
  }
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScenario,
                         ::testing::Values("flat_10_steps", "platform_12_5cm", "long_steps", "lateral_steps",
                                           "turn_in_place", "stairs_up_down", "start_on_box", "curve_r1_2", "turn_180",
                                           "s_curve", "leaning_curve", "events_shorten_stop", "events_unannounced_box",
                                           "command_walk", "push_recovery", "unknown_box_under_foot", "missing_box",
                                           "unknown_step_up", "unknown_step_down", "unknown_platform"));

// The events come into force: the walk ends where the last event's steps end (the shortened
// walk stops at 1.15 m, the box is climbed, crossed and left at 3.0 m), and the command walk
// turns as commanded (0.15 rad/s for 3.5 s, from 3.0 s; the first steps at the new yaw rate are
// planned at the trigger after 3.0 s) and stops with its feet side by side, 0.2 m apart.
TEST(ReplanningScenarios, EndWhereTheirEventsAndCommandsLead) {
  const planner::WalkingPattern stop = planScenario("events_shorten_stop", CollocationMode::kQuintic);
  EXPECT_NEAR(stop.feet().left.position(stop.endTime()).x(), 1.15, 1e-9);
  EXPECT_NEAR(stop.feet().right.position(stop.endTime()).x(), 1.15, 1e-9);
  EXPECT_EQ(stop.feet().stepTimes.size(), 7u);  // six steps
  const planner::WalkingPattern box = planScenario("events_unannounced_box", CollocationMode::kQuintic);
  EXPECT_NEAR(box.feet().left.position(box.endTime()).x(), 3.0, 1e-9);
  EXPECT_NEAR(box.feet().right.position(7.0).z(), 0.125, 1e-9);  // on the box
  const planner::WalkingPattern walk = planScenario("command_walk", CollocationMode::kQuintic);
  const double t = walk.endTime();
  const Eigen::Vector3d gap = walk.feet().left.position(t) - walk.feet().right.position(t);
  const double yaw = walk.feet().left.yaw.evaluate(t);
  EXPECT_NEAR(walk.feet().right.yaw.evaluate(t), yaw, 1e-12);
  EXPECT_NEAR(gap.norm(), 0.2, 1e-9);
  EXPECT_NEAR(gap.x() * std::cos(yaw) + gap.y() * std::sin(yaw), 0.0, 1e-9);  // side by side
  // 3.5 s at 0.15 rad/s: 0.525 rad, in whole steps of 0.12 rad; one step more or less.
  EXPECT_NEAR(yaw, 0.525, 0.12 + 1e-9);
}

// The paper's 17.6 s of walking after the initial weight shift.
TEST(PlatformScenario, TheZmpIsOnThePlatformAndTheTimingIsThePapers) {
  const planner::WalkingPattern p = planScenario("platform_12_5cm", CollocationMode::kQuintic);
  const double shift = planner::Scenario{}.initialDoubleSupport;
  EXPECT_NEAR(p.endTime(), 17.6 + shift, 1e-12);
  EXPECT_NEAR(p.feet().stepTimes[1], 0.8 + shift, 1e-12);
  EXPECT_EQ(p.feet().stepTimes.size(), 21u);
  // Mid-platform, single support on the right foot at x = 1.85 m, z = 0.125 m.
  EXPECT_NEAR(p.zmp().position(7.5 + shift).z(), 0.125, 1e-12);
  EXPECT_NEAR(p.zmp().position(0.0).z(), 0.0, 1e-12);
}

// Fig. 8 (right): quintic collocation gives a lateral CoM acceleration with a continuous
// derivative; cubic collocation does not. On straight walking the feet do not move sideways,
// so the lateral CoM jerk is (m_t / m) y_t''' at every breakpoint.
TEST(PlatformScenario, QuinticLateralComJerkIsContinuousWhereCubicIsNot) {
  const planner::WalkingPattern quintic = planScenario("platform_12_5cm", CollocationMode::kQuintic);
  const planner::WalkingPattern cubic = planScenario("platform_12_5cm", CollocationMode::kCubic);
  const double jerkScale = planner::testing::maxAtBreakpoints(quintic.com(1), 3);
  const double quinticJump = planner::testing::maxJump(quintic.com(1), 3);
  const double cubicJump = planner::testing::maxJump(cubic.com(1), 3);
  RecordProperty("lateral_com_jerk_scale_m_per_s3", std::to_string(jerkScale));
  RecordProperty("quintic_max_jerk_jump_m_per_s3", std::to_string(quinticJump));
  RecordProperty("cubic_max_jerk_jump_m_per_s3", std::to_string(cubicJump));
  EXPECT_LT(quinticJump, 1e-8 * jerkScale) << "quintic jerk jump " << quinticJump << " m/s^3";
  EXPECT_GT(cubicJump, 0.05 * jerkScale) << "cubic jerk jump " << cubicJump << " m/s^3 of " << jerkScale;
}

}  // namespace
}  // namespace wpg
