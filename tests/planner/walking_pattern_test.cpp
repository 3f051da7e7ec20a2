#include "wpg/planner/walking_pattern.h"
#include "wpg/error.h"

#include <gtest/gtest.h>

#include <array>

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

TEST(LinearCombination, OnSharedBreakpointsKeepsThemAndSumsSegmentBySegment) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> c(-1.0, 1.0);
  const std::vector<double> breaks{0.0, 0.3, 0.35, 1.1, 2.0};
  std::array<PiecewisePolynomial, 3> f;
  for (auto& spline : f) {
    std::vector<Polynomial> segments;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      Polynomial::Coefficients k;
      for (double& v : k) v = c(rng);
      segments.emplace_back(k);
    }
    spline = PiecewisePolynomial(breaks, std::move(segments));
  }
  const PiecewisePolynomial sum = linearCombination({1.0, -0.4, 2.5}, {&f[0], &f[1], &f[2]});
  EXPECT_EQ(sum.breakpoints(), breaks);
  for (double t : testing::grid(0.0, 2.0, 201)) {
    for (int d = 0; d <= 3; ++d) {
      EXPECT_NEAR(sum.evaluate(t, d), f[0].evaluate(t, d) - 0.4 * f[1].evaluate(t, d) + 2.5 * f[2].evaluate(t, d),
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
      ASSERT_NEAR(x.torsoAngularVelocity.z(), now[1], 1e-12);
      ASSERT_EQ(x.torsoAngularVelocity.head<2>().norm(), 0.0);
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

// The jerk jump is the difference of the one-sided third derivatives at each breakpoint, here from
// finite differences of the sampled CoM acceleration (h = 1 us: truncation h * snap < 1e-3 m/s^3);
// cubic collocation's jerk jumps, quintic's less (Fig. 8, right).
TEST(LateralJerkJump, IsTheLargestJerkDiscontinuityAndQuinticsIsSmaller) {
  const RobotParameters robot = testing::lolaParameters();
  const Scenario scenario = testing::randomScenario(4, 6);
  double jumps[2] = {0.0, 0.0};
  for (CollocationMode mode : {CollocationMode::kCubic, CollocationMode::kQuintic}) {
    PlannerOptions o;
    o.collocation = mode;
    const WalkingPattern p = planWalkingPattern(scenario, robot, o);
    const double h = 1e-6;
    double largest = 0.0;
    const std::vector<double>& t = p.com(1).breakpoints();
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
      const double a = p.sample(t[k]).com.acceleration.y();
      const double left = (a - p.sample(t[k] - h).com.acceleration.y()) / h;
      const double right = (p.sample(t[k] + h).com.acceleration.y() - a) / h;
      largest = std::max(largest, std::abs(right - left));
    }
    EXPECT_NEAR(lateralJerkJump(p), largest, 1e-3) << "m/s^3";
    jumps[mode == CollocationMode::kQuintic] = lateralJerkJump(p);
  }
  EXPECT_GT(jumps[0], 0.1) << "m/s^3: cubic's jerk jumps";
  EXPECT_LT(jumps[1], 0.5 * jumps[0]) << "quintic's at least halves it";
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

// The lean: upright at t = 0, the scenario's pitch and roll after the first double support (in the
// torso's yawed frame), and omega, omega' the derivatives of R (central differences of R over
// 1 ms, every 10 ms of a seeded random turning walk; tolerances 1e-5 rad/s and 1e-3 rad/s^2,
// the differences' truncation error).
TEST(TorsoRotation, RampsToTheLeanAndItsRatesAreTheDerivativesOfR) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Scenario s = testing::randomScenario(seed, 8);
    const FootMotion feet = planFootMotion(s, testing::lolaParameters());
    const TorsoLean lean{0.12 * seed - 0.2, 0.05 * seed - 0.1};
    const TorsoRotation start = torsoRotation(feet, lean, 0.0);
    EXPECT_NEAR((start.R - Eigen::Matrix3d(Eigen::AngleAxisd(torsoYaw(feet, 0.0)[0], Eigen::Vector3d::UnitZ()))).norm(),
                0.0, 1e-12);
    const double held = feet.phases.front().end + 0.01;
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(torsoYaw(feet, held)[0], Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(lean.pitch, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(lean.roll, Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    EXPECT_NEAR((torsoRotation(feet, lean, held).R - expected).norm(), 0.0, 1e-12);
    constexpr double h = 5e-4;
    for (double t = h; t < feet.endTime - h; t += 0.01) {
      const TorsoRotation a = torsoRotation(feet, lean, t - h), b = torsoRotation(feet, lean, t),
                          c = torsoRotation(feet, lean, t + h);
      const Eigen::Matrix3d W = (c.R - a.R) / (2.0 * h) * b.R.transpose();  // skew(omega)
      const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
      ASSERT_NEAR((omega - b.omega).norm(), 0.0, 1e-5) << "seed " << seed << " t " << t;
      ASSERT_NEAR(((c.omega - a.omega) / (2.0 * h) - b.omegaDot).norm(), 0.0, 1e-3) << "seed " << seed << " t " << t;
    }
  }
}

// L' = Theta_w omega' + omega x Theta_w omega: zero horizontal part for an upright torso turning
// about z; for a torso pitched by 0.3 rad spinning at 1 rad/s about z, the gyroscopic
// omega x Theta_w omega by hand.
TEST(TorsoRotation, TheMomentRateIsEulersEquation) {
  const Eigen::Matrix3d Theta = Eigen::Vector3d(4.0, 3.6, 1.6).asDiagonal();
  TorsoRotation upright;
  upright.R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  upright.omega = {0.0, 0.0, 0.8};
  upright.omegaDot = {0.0, 0.0, -2.0};
  EXPECT_NEAR(torsoMomentRate(upright, Theta).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(torsoMomentRate(upright, Theta).z(), -2.0 * 1.6, 1e-12);
  TorsoRotation pitched;
  const double th = 0.3;
  pitched.R = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pitched.omega = {0.0, 0.0, 1.0};
  // Theta_w z = R Theta R^T z with R^T z = (-sin th, 0, cos th).
  const Eigen::Vector3d body(-std::sin(th) * 4.0, 0.0, std::cos(th) * 1.6);
  const Eigen::Vector3d Lw = pitched.R * body;
  EXPECT_NEAR((torsoMomentRate(pitched, Theta) - Eigen::Vector3d::UnitZ().cross(Lw)).norm(), 0.0, 1e-12);
  EXPECT_GT(std::abs(torsoMomentRate(pitched, Theta).y()), 0.5) << "N m: a horizontal moment";
}

// With a lean the model ZMP includes the torso's rotation: a torso at rest but for an angular
// acceleration omega'_y moves the ZMP by -Theta_yy omega'_y / (m g) in x; and a leaning plan (the
// shipped leaning_curve's lean on a seeded walk) meets eq. (4) with the rotation exactly at its
// collocation sites (1e-9 m).
TEST(ModelZmp, IncludesTheTorsosRotation) {
  const RobotParameters robot = testing::lolaParameters();
  PatternSample s;
  s.zmp = {0.0, 0.0, 0.0};
  for (PointMotion* b : {&s.rmt, &s.left.motion, &s.right.motion}) {
    b->position = b->velocity = b->acceleration = Eigen::Vector3d::Zero();
  }
  s.rmt.position.z() = 1.0;
  s.torsoAngularAcceleration = {0.0, 2.0, 0.0};
  const double F = robot.totalMass() * robot.gravity;
  EXPECT_NEAR(modelZmp(s, robot).x(), -robot.torsoInertia(1, 1) * 2.0 / F, 1e-12);
  EXPECT_NEAR(modelZmp(s, robot).y(), 0.0, 1e-12);

  Scenario leaning = testing::randomScenario(6, 8);
  leaning.torsoLean = {0.1, 0.05};
  const WalkingPattern p = planWalkingPattern(leaning, robot, {});
  double largestRate = 0.0;
  for (std::size_t k = 1; k + 1 < p.horizontal().knots.size(); ++k) {
    const PatternSample x = p.sample(p.horizontal().knots[k]);
    largestRate = std::max(largestRate, x.torsoAngularAcceleration.head<2>().norm());
    ASSERT_NEAR((modelZmp(x, robot) - x.zmp.head<2>()).norm(), 0.0, 1e-9) << "t " << x.t;
  }
  EXPECT_GT(largestRate, 1.0) << "rad/s^2: the ramp turns the torso";
}

}  // namespace
}  // namespace wpg::planner
