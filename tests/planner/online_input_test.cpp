#include "wpg/planner/online_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/scenario_fixtures.h"
#include "wpg/error.h"

namespace wpg::planner {
namespace {

using testing::lolaParameters;

Scenario withEvent(double time, std::size_t from, std::vector<Step> steps) {
  Scenario s = testing::randomScenario(3, 8);
  s.events.push_back({"e", time, from, std::move(steps)});
  return s;
}

// Events apply in time order from their time on; a step list beyond the walk is refused.
TEST(StepsKnownAt, AppliesTheEventsUpToTheTime) {
  const Step extra{Side::kLeft, {Eigen::Vector3d(9.0, 0.1, 0.0), 0.0}, 0.8};
  const Scenario s = withEvent(2.0, 5, {extra});
  EXPECT_EQ(stepsKnownAt(s, 1.999).size(), s.steps.size());
  const std::vector<Step> known = stepsKnownAt(s, 2.0);
  ASSERT_EQ(known.size(), 6u);
  EXPECT_EQ(known[5].target.position.x(), 9.0);
  EXPECT_EQ(known[4].target.position, s.steps[4].target.position);
  EXPECT_THROW(stepsKnownAt(withEvent(1.0, s.steps.size() + 1, {extra}), 1.0), InvalidArgumentError);
}

// The horizon keeps the steps from k to k + N; an event that changes a step before k is too late
// and named in the error.
TEST(PlanningInput, CutsToTheHorizonAndRefusesLateEvents) {
  const RobotParameters robot = lolaParameters();
  Scenario s = testing::randomScenario(3, 8);
  s.horizon = 2;
  const Scenario in = planningInput(s, s.steps, 3, 1.0, robot, s.startLeft, s.startRight, 3.0);
  ASSERT_EQ(in.steps.size(), 5u);
  EXPECT_EQ(in.steps[4].target.position, s.steps[4].target.position);
  EXPECT_EQ(initialInput(s, robot).steps.size(), 2u);

  Step changed = s.steps[2];
  changed.target.position.x() += 0.05;
  Scenario late = withEvent(1.5, 2, {changed});
  const std::vector<Step> walked = late.steps;
  try {
    planningInput(late, walked, 3, 1.6, robot, late.startLeft, late.startRight, 3.0);
    FAIL() << "no error";
  } catch (const InvalidArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("event 'e'"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(planningInput(late, walked, 2, 1.6, robot, late.startLeft, late.startRight, 2.0));
}

// The ramped velocity starts at rest, approaches each command at the acceleration limits, knows
// no command after tau, and reaches a held command exactly.
TEST(RampedVelocity, FollowsTheKnownCommandsAtTheAccelerationLimits) {
  CommandMode m;
  m.maxAcceleration = 0.1;
  m.maxAngularAcceleration = 0.2;
  m.commands = {{0.0, 0.3, 0.0, 0.1}, {2.0, -0.1, 0.05, 0.0}, {4.0, 0.0, 0.0, 0.0}};
  EXPECT_NEAR(rampedVelocity(m, 0.0, 1.0).vx, 0.1, 1e-12);
  EXPECT_NEAR(rampedVelocity(m, 0.0, 1.0).omega, 0.1, 1e-12);  // reached after 0.5 s
  EXPECT_NEAR(rampedVelocity(m, 0.0, 5.0).vx, 0.3, 1e-12);     // the later commands unknown at 0
  EXPECT_NEAR(rampedVelocity(m, 2.5, 2.5).vx, 0.2 - 0.05, 1e-12);
  EXPECT_NEAR(rampedVelocity(m, 2.5, 2.5).vy, 0.05, 1e-12);
  EXPECT_EQ(rampedVelocity(m, 4.0, 20.0).vx, 0.0);
}

// Seeded random commands and feet: every generated step stays within the robot's reach
// (travel <= step length, stance-frame width in [minWidth, maxWidth]) and turns by at most
// maxTurn; the stop closes the feet side by side, `width` apart, with one step.
TEST(StepsFromCommand, StayWithinTheReachAndStop) {
  const RobotParameters robot = lolaParameters();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> v(-0.6, 0.6), w(-1.0, 1.0);
  CommandMode m;
  m.maxAcceleration = 10.0;  // the command at once
  m.maxAngularAcceleration = 10.0;
  for (int draw = 0; draw < 200; ++draw) {
    m.commands = {{0.0, v(rng), v(rng), w(rng)}, {100.0, 0.0, 0.0, 0.0}};
    FootPose left{{0.0, 0.1, 0.0}, 0.0}, right{{0.0, -0.1, 0.0}, 0.0};
    const std::vector<Step> steps = stepsFromCommand(m, robot.reach, 0.0, 0.0, left, right, Side::kRight, 6);
    ASSERT_EQ(steps.size(), 6u);
    for (const Step& s : steps) {
      FootPose& swing = s.side == Side::kLeft ? left : right;
      const FootPose& stance = s.side == Side::kLeft ? right : left;
      const Eigen::Vector2d d = (s.target.position - stance.position).head<2>();
      const double lateral = -std::sin(stance.yaw) * d.x() + std::cos(stance.yaw) * d.y();
      EXPECT_LE((s.target.position - swing.position).head<2>().norm(), robot.reach.stepLength + 1e-12);
      EXPECT_GE(std::abs(lateral), robot.reach.minWidth - 1e-12);
      EXPECT_LE(std::abs(lateral), robot.reach.maxWidth + 1e-12);
      EXPECT_GT(s.side == Side::kLeft ? lateral : -lateral, 0.0) << "the feet do not cross";
      EXPECT_LE(std::abs(s.target.yaw - stance.yaw), m.maxTurn + 1e-12);
      swing = s.target;
    }
    const std::vector<Step> stop = stepsFromCommand(m, robot.reach, 100.0, 100.0, left, right, Side::kRight, 6);
    ASSERT_EQ(stop.size(), 1u);
    EXPECT_NEAR((stop[0].target.position - left.position).norm(), m.width, 1e-12);
    EXPECT_EQ(stop[0].target.yaw, left.yaw);
  }
}

// A box found higher than planned (issue 30): from its fromStep on the steps the plan placed on its
// top rise with it (exactly dz), earlier ones, steps beside it or off its top, and an event's
// steps before fromStep do not; boxUnder finds the highest box a foothold stands on (1 mm), the
// floor is -1; an unknown box is an error.
TEST(WithMovedBoxes, RaisesTheBoxAndTheLaterStepsOnItsTop) {
  Scenario s;
  s.terrain.push_back({"platform", Eigen::Vector3d(1.0, 0.0, 0.05), Eigen::Vector3d(1.0, 1.0, 0.1)});
  auto step = [](double x, double z) {
    Step st;
    st.target.position = Eigen::Vector3d(x, 0.1, z);
    st.duration = 0.8;
    return st;
  };
  s.steps = {step(0.8, 0.1), step(1.0, 0.1), step(1.2, 0.1), step(1.2, 0.0), step(2.0, 0.1)};
  s.events.push_back({"later", 1.0, 3, {step(1.1, 0.1), step(1.3, 0.1)}});
  EXPECT_EQ(boxUnder(s.terrain, Eigen::Vector3d(1.2, 0.1, 0.1005)), 0);
  EXPECT_EQ(boxUnder(s.terrain, Eigen::Vector3d(1.2, 0.1, 0.0)), -1);
  EXPECT_EQ(boxUnder(s.terrain, Eigen::Vector3d(2.0, 0.1, 0.1)), -1);
  const Scenario known = withMovedBoxes(s, {{0, 0.03, 1}});
  EXPECT_DOUBLE_EQ(known.terrain[0].top(), 0.13);
  const double expected[] = {0.1, 0.13, 0.13, 0.0, 0.1};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(known.steps[i].target.position.z(), expected[i]) << i;
  EXPECT_DOUBLE_EQ(known.events[0].steps[0].target.position.z(), 0.13);
  EXPECT_DOUBLE_EQ(withMovedBoxes(s, {{0, 0.03, 4}}).events[0].steps[0].target.position.z(), 0.1);
  EXPECT_DOUBLE_EQ(withMovedBoxes(s, {{0, 0.03, 4}}).events[0].steps[1].target.position.z(), 0.13);
  EXPECT_THROW(withMovedBoxes(s, {{1, 0.03, 0}}), InvalidArgumentError);
}

// The walk on after a stop in front of step k: the steps from k on, from standing where the feet
// are, the box under the stopped foot moved with the later steps on its top; refused for a walk
// whose steps are not fixed or when no step is left.
TEST(WalkOnInput, IsTheRestOfTheWalkFromTheFeetWithTheFoundBox) {
  Scenario s;
  s.terrain.push_back({"platform", Eigen::Vector3d(1.8, 0.0, -0.0625), Eigen::Vector3d(1.2, 1.2, 0.125)});
  auto step = [](Side side, double x) {
    Step st;
    st.side = side;
    st.target.position = Eigen::Vector3d(x, side == Side::kLeft ? 0.1 : -0.1, 0.0);
    st.duration = 0.8;
    return st;
  };
  s.steps = {step(Side::kRight, 0.75), step(Side::kLeft, 1.05), step(Side::kRight, 1.35), step(Side::kLeft, 1.65),
             step(Side::kRight, 2.55)};
  const FootPose left{Eigen::Vector3d(1.05, 0.1, 0.0), 0.01}, right{Eigen::Vector3d(1.35, -0.1, 0.127), -0.02};
  const Scenario rest = walkOnInput(s, 3, left, right, {{0, 0.127, 3}});
  ASSERT_EQ(rest.steps.size(), 2u);
  EXPECT_EQ(rest.steps[0].side, Side::kLeft);
  EXPECT_DOUBLE_EQ(rest.steps[0].target.position.z(), 0.127);  // on the top: raised with it
  EXPECT_DOUBLE_EQ(rest.steps[1].target.position.z(), 0.0);    // beyond its far edge: the floor
  EXPECT_DOUBLE_EQ(rest.terrain[0].top(), 0.127);
  EXPECT_EQ(rest.startLeft.position, left.position);
  EXPECT_EQ(rest.startRight.yaw, right.yaw);
  EXPECT_THROW(walkOnInput(s, 5, left, right, {}), InvalidArgumentError);
  Scenario commanded = s;
  commanded.horizon = 2;
  EXPECT_THROW(walkOnInput(commanded, 3, left, right, {}), InvalidArgumentError);
}

}  // namespace
}  // namespace wpg::planner
