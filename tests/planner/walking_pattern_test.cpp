#include "wpg/planner/walking_pattern.h"
#include "wpg/planner/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/scenario_fixtures.h"
#include "planner/spline_checks.h"

namespace wpg::planner {
namespace {

TEST(Polynomial, ShiftedAndCombinationAreExact) {
  const Polynomial p({0.3, -1.0, 2.0, 0.5, -0.7, 0.2}), q({1.0, 2.0, 0.0, -1.0, 0.0, 0.1});
  const Polynomial s = p.shifted(0.4);
  for (double tau : {-0.3, 0.0, 0.25, 1.0}) {
    for (int d = 0; d <= 5; ++d) EXPECT_NEAR(s.evaluate(tau, d), p.evaluate(tau + 0.4, d), 1e-12);
    EXPECT_NEAR(Polynomial::combination(2.0, p, -3.0, q).evaluate(tau), 2.0 * p.evaluate(tau) - 3.0 * q.evaluate(tau),
                1e-13);
  }
}

TEST(LinearCombination, EqualsTheWeightedSumOnTheMergedBreakpoints) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> c(-1.0, 1.0);
  auto randomSpline = [&](std::vector<double> breaks) {
    std::vector<Polynomial> segments;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      Polynomial::Coefficients k;
      for (double& v : k) v = c(rng);
      segments.emplace_back(k);
    }
    return PiecewisePolynomial(std::move(breaks), std::move(segments));
  };
  const PiecewisePolynomial a = randomSpline({0.0, 0.5, 1.3, 2.0}), b = randomSpline({0.0, 0.7, 2.0}),
                            e = randomSpline({0.0, 1.3, 2.0});
  const PiecewisePolynomial sum = linearCombination({0.9, 0.05, 0.05}, {&a, &b, &e});
  EXPECT_EQ(sum.segmentCount(), 4u);  // breakpoints 0, 0.5, 0.7, 1.3, 2
  for (double t : testing::grid(0.0, 2.0, 201)) {
    for (int d = 0; d <= 3; ++d) {
      EXPECT_NEAR(sum.evaluate(t, d), 0.9 * a.evaluate(t, d) + 0.05 * b.evaluate(t, d) + 0.05 * e.evaluate(t, d),
                  1e-12);
    }
  }
}

TEST(PlanWalkingPattern, SamplesAreConsistentWithTheStages) {
  const RobotParameters robot = testing::lolaParameters();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scenario s = testing::randomScenario(seed, 12);
    const WalkingPattern p = planWalkingPattern(s, robot, {});
    EXPECT_GT(p.stageTimes().total(), 0.0);
    for (double t = 0.0; t <= p.endTime(); t += 0.05) {
      const PatternSample x = p.sample(t);
      const Eigen::Vector3d com =
          (robot.torsoMass * x.rmt.position + robot.footMass * (x.left.motion.position + x.right.motion.position)) /
          robot.totalMass();
      ASSERT_TRUE(x.com.position.isApprox(com, 1e-12)) << "t " << t;
      const Eigen::Vector3d comAcceleration =
          (robot.torsoMass * x.rmt.acceleration +
           robot.footMass * (x.left.motion.acceleration + x.right.motion.acceleration)) /
          robot.totalMass();
      ASSERT_LT((x.com.acceleration - comAcceleration).norm(), 1e-9);
      ASSERT_TRUE(polygonContains(*x.supportPolygon, x.zmp.head<2>(), 1e-9));
      ASSERT_TRUE(x.left.inContact || x.right.inContact);
      ASSERT_EQ(x.doubleSupport, x.left.inContact && x.right.inContact);
    }
    EXPECT_THROW(p.sample(p.endTime() + 1.0), InvalidArgumentError);
  }
}

// The planned torso is upright and turned by the mean of both feet's yaw; that yaw is C2 in time
// (no jump of value, rate or acceleration, checked on a 1 ms grid against central differences)
// and its rate is the derivative of its value (1e-6 rad/s). Seeded random foothold sequences with
// turns, a 180 degree turn whose feet pass yaw pi (the wrap must not show), and a start whose
// feet's yaws are written on both sides of pi.
TEST(TorsoYaw, IsTheFeetsMeanYawAndC2) {
  const RobotParameters robot = testing::lolaParameters();
  auto yawOf = [](const Eigen::Quaterniond& q) {
    const Eigen::Matrix3d R = q.toRotationMatrix();
    return std::atan2(R(1, 0), R(0, 0));
  };
  auto wrap = [](double a) { return std::remainder(a, 2.0 * M_PI); };
  std::vector<Scenario> scenarios;
  for (unsigned seed = 1; seed <= 4; ++seed) scenarios.push_back(testing::randomScenario(seed, 10));
  Scenario turn;
  turn.stepHeight = 0.03;
  turn.finalDoubleSupport = 1.0;
  turn.startLeft.position = {0.0, 0.1, 0.0};
  turn.startRight.position = {0.0, -0.1, 0.0};
  for (int k = 1; k <= 12; ++k) {
    const double yaw = std::remainder(k * M_PI / 12.0 + 0.0, 2.0 * M_PI);
    for (const Side side : {Side::kLeft, Side::kRight}) {
      Step step;
      step.side = side;
      const double s = side == Side::kLeft ? 1.0 : -1.0;
      step.target.position = {-s * 0.1 * std::sin(yaw), s * 0.1 * std::cos(yaw), 0.0};
      step.target.yaw = yaw;
      step.duration = 0.9;
      turn.steps.push_back(step);
    }
  }
  scenarios.push_back(turn);
  // Facing -x, the start yaws written on both sides of pi (3.1 and -3.1): the torso faces -x too.
  Scenario back;
  back.stepHeight = 0.03;
  back.finalDoubleSupport = 1.0;
  back.startLeft = {{0.0, -0.1, 0.0}, 3.1};
  back.startRight = {{0.0, 0.1, 0.0}, -3.1};
  Step again;
  again.side = Side::kRight;
  again.target = {{-0.1, 0.1, 0.0}, -3.1};
  again.duration = 0.9;
  back.steps.push_back(again);
  scenarios.push_back(back);
  for (const Scenario& s : scenarios) {
    const WalkingPattern p = planWalkingPattern(s, robot, {});
    constexpr double h = 1e-3;
    double previousRate = 0.0;
    for (double t = h; t <= p.endTime() - h; t += h) {
      const PatternSample x = p.sample(t);
      const double mean =
          yawOf(x.right.orientation) + 0.5 * wrap(yawOf(x.left.orientation) - yawOf(x.right.orientation));
      ASSERT_NEAR(wrap(yawOf(x.torsoOrientation) - mean), 0.0, 1e-9) << "t " << t;
      const Eigen::Vector3d up = x.torsoOrientation * Eigen::Vector3d::UnitZ();
      ASSERT_NEAR(up.z(), 1.0, 1e-12) << "upright";
      const auto before = torsoYaw(p.feet(), t - h), now = torsoYaw(p.feet(), t), after = torsoYaw(p.feet(), t + h);
      ASSERT_NEAR(now[1], (after[0] - before[0]) / (2.0 * h), 1e-3) << "rate, t " << t;
      ASSERT_NEAR(now[2], (after[1] - before[1]) / (2.0 * h), 2e-2) << "acceleration, t " << t;
      ASSERT_NEAR(x.torsoYawRate, now[1], 1e-15);
      ASSERT_LT(std::abs(now[1] - previousRate), 0.01) << "rad/s in 1 ms: no jump of the rate, t " << t;
      previousRate = now[1];
    }
  }
}

// The model ZMP is eq. (4)'s: at rest, the mass-weighted mean of the three masses' positions; a
// torso accelerating at constant height over resting feet gives the cart-table ZMP
// x_t - (z_t - z_ZMP) x''_t m_t / m (the feet carry no horizontal acceleration).
TEST(ModelZmp, IsTheThreeMassModelsZmp) {
  const RobotParameters robot = testing::lolaParameters();
  PatternSample s;
  s.zmp = {0.0, 0.0, 0.02};
  s.rmt.position = {0.1, -0.03, 1.0};
  s.left.motion.position = {0.2, 0.1, 0.02};
  s.right.motion.position = {-0.1, -0.1, 0.02};
  for (PointMotion* b : {&s.rmt, &s.left.motion, &s.right.motion})
    b->velocity = b->acceleration = Eigen::Vector3d::Zero();
  const double m = robot.totalMass();
  const Eigen::Vector2d atRest = (robot.torsoMass * s.rmt.position.head<2>() +
                                  robot.footMass * (s.left.motion.position + s.right.motion.position).head<2>()) /
                                 m;
  EXPECT_LT((modelZmp(s, robot) - atRest).norm(), 1e-12);
  s.rmt.acceleration = {0.8, -0.3, 0.0};
  const Eigen::Vector2d cartTable =
      atRest - robot.torsoMass / m * (s.rmt.position.z() - s.zmp.z()) / robot.gravity * s.rmt.acceleration.head<2>();
  EXPECT_LT((modelZmp(s, robot) - cartTable).norm(), 1e-12);
}

// checkModelZmp: its numbers are consistent (RMS <= max, the max without the ends <= the max), and
// at the plan's last instant, everything at rest, the model ZMP is the planned one (1 mm). Bad dt
// is refused. (Every shipped scenario is checked against 25 mm in shipped_scenarios_test.cpp.)
TEST(ModelZmp, TheCheckOfAPlan) {
  const RobotParameters robot = testing::lolaParameters();
  const WalkingPattern p = planWalkingPattern(testing::randomScenario(3, 8), robot, {});
  const ModelZmpCheck c = checkModelZmp(p, robot, 0.001);
  EXPECT_LE(c.rms, c.maxDeviation);
  EXPECT_LE(c.rmsInside, c.maxInside);
  EXPECT_LE(c.maxInside, c.maxDeviation);
  EXPECT_GE(c.timeOfMax, 0.0);
  EXPECT_LE(c.timeOfMax, p.endTime());
  const PatternSample end = p.sample(p.endTime());
  EXPECT_LT((modelZmp(end, robot) - end.zmp.head<2>()).norm(), 0.001) << "m";
  EXPECT_THROW(checkModelZmp(p, robot, 0.0), InvalidArgumentError);
}

// Why the weight shift: with the paper's timing (the first step's 0.2 T_step of double support
// right after standing) a consistent start of flat_10_steps' walk (0.3 m steps of 0.8 s) needs a
// ZMP excursion beyond the soles, which the check reports; with the default weight shift it stays
// inside and within 25 mm.
TEST(ModelZmp, AStartWithoutWeightShiftLeavesTheSupportPolygon) {
  const RobotParameters robot = testing::lolaParameters();
  std::vector<std::pair<Side, Eigen::Vector3d>> footholds;
  for (int i = 1; i <= 6; ++i) {
    footholds.push_back({i % 2 ? Side::kRight : Side::kLeft, Eigen::Vector3d(0.3 * i, i % 2 ? -0.1 : 0.1, 0.0)});
  }
  Scenario s = testing::straightWalk(footholds);
  for (Step& step : s.steps) step.duration = 0.8;
  s.initialDoubleSupport = 0.0;
  EXPECT_TRUE(checkModelZmp(planWalkingPattern(s, robot, {}), robot, 0.001).leavesSupport);
  s.initialDoubleSupport = Scenario{}.initialDoubleSupport;
  const ModelZmpCheck c = checkModelZmp(planWalkingPattern(s, robot, {}), robot, 0.001);
  EXPECT_FALSE(c.leavesSupport) << "at " << c.firstOutside << " s";
  EXPECT_LE(c.maxDeviation, 0.025) << "m";
}

}  // namespace
}  // namespace wpg::planner
