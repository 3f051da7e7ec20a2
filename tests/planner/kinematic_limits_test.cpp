#include "wpg/planner/kinematic_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planner/scenario_fixtures.h"
#include "planner/spline_checks.h"
#include "wpg/error.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::planner {
namespace {

using testing::lolaParameters;

// l = [0.02, 0.08, 0.126, 0.08, 0.44, 0.44, 0.20] m; flat foot, upright torso.
TEST(LegPoseFromAnkle, MatchesHandComputedValues) {
  const LegModel model = lolaParameters().leg;
  SagittalLeg leg;
  leg.x_F = 0.3;
  leg.z_F = 0.1;
  // Ankle at x_F - l2 - l3 = 0.094. Torso straight above it: stretched leg, z_t = z_F + l1 + l4 + l5 + l6 + l7.
  leg.x_t = 0.3 - 0.08 - 0.126;
  LegPose p = legPoseFromAnkle(leg, model, 0.0);
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.phi_K, 0.0, 1e-15);
  EXPECT_NEAR(p.phi_H, 0.0, 1e-15);
  EXPECT_NEAR(p.z_t, 0.1 + 1.18, 1e-15);
  // Shank leaning forward by 0.2 rad (phi_A = -0.2), torso 0.1 m ahead of the ankle:
  // xi = -0.1 / 0.44 + sin(0.2), phi_K = 0.2 + asin(xi), z_t = z_F + 0.1 + 0.44 cos(0.2) + 0.44 cos(asin(xi)) + 0.2.
  leg.x_t += 0.1;
  p = legPoseFromAnkle(leg, model, -0.2);
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.phi_K, 0.1713927018, 1e-10);
  EXPECT_NEAR(p.phi_H, 0.0286072982, 1e-10);
  EXPECT_NEAR(p.z_t, 0.1 + 1.1710492635, 1e-10);
  // Out of reach: |xi| > 1.
  leg.x_t += 1.0;
  EXPECT_FALSE(legPoseFromAnkle(leg, model, 0.0).reachable);
}

TEST(LegPoseFromAnkle, SatisfiesEquationOne) {
  // x_t from eq. (1) with the computed angles must give back the x_t put in.
  const LegModel model = lolaParameters().leg;
  const auto& l = model.l;
  SagittalLeg leg{0.2, 0.05, -0.05, -0.2, 0.0, 0.15};
  for (double phi_A : {-0.5, -0.2, 0.0, 0.3}) {
    const LegPose p = legPoseFromAnkle(leg, model, phi_A);
    ASSERT_TRUE(p.reachable);
    const double alpha = leg.phi_F - leg.phi_T, beta = alpha - phi_A, gamma = p.phi_K - beta;
    const double x_t = leg.x_F + l[0] * std::sin(leg.phi_F) - l[1] * std::cos(leg.phi_F) - l[2] * std::cos(alpha) +
                       l[3] * std::sin(alpha) + l[4] * std::sin(beta) - l[5] * std::sin(gamma) +
                       l[6] * std::sin(leg.phi_t);
    EXPECT_NEAR(x_t, leg.x_t, 1e-14) << "phi_A " << phi_A;
  }
}

/// Limits by brute force: 20001 ankle angles through legPoseFromAnkle and the joint limits.
HeightLimits bruteForce(const SagittalLeg& leg, const LegModel& model) {
  HeightLimits limits{INFINITY, -INFINITY, false};
  for (int i = 0; i <= 20000; ++i) {
    const double phi_A = model.ankle.min + (model.ankle.max - model.ankle.min) * i / 20000.0;
    const LegPose p = legPoseFromAnkle(leg, model, phi_A);
    if (!p.reachable || p.phi_K < model.knee.min || p.phi_K > model.knee.max || p.phi_H < model.hip.min ||
        p.phi_H > model.hip.max) {
      continue;
    }
    limits.feasible = true;
    limits.zMin = std::min(limits.zMin, p.z_t);
    limits.zMax = std::max(limits.zMax, p.z_t);
  }
  return limits;
}

/// Seeded legs: the hip up to 0.45 m before or behind the toe tip, feet pitched and in toe-off,
/// every other draw with a leaning torso (phi_t).
struct RandomLegs {
  explicit RandomLegs(unsigned seed) : rng(seed) {}
  SagittalLeg next(int draw) {
    const double phi_F = phiF(rng), phi_T = phiT(rng), phi_t = draw % 2 ? lean(rng) : 0.0;
    return {0.0, 0.0, phi_F, phi_T, phi_t, dx(rng)};
  }
  std::mt19937 rng;
  std::uniform_real_distribution<double> dx{-0.45, 0.45}, phiF{-0.1, 0.1}, phiT{-0.4, 0.0}, lean{-0.3, 0.3};
};

TEST(TorsoHeightLimits, TheClosedFormFindsTheBruteForceOptima) {
  const LegModel model = lolaParameters().leg;
  RandomLegs legs(4);
  int feasible = 0;
  for (int draw = 0; draw < 400; ++draw) {
    const SagittalLeg leg = legs.next(draw);
    const HeightLimits fast = torsoHeightLimits(leg, model), brute = bruteForce(leg, model);
    ASSERT_EQ(fast.feasible, brute.feasible) << "draw " << draw;
    if (!fast.feasible) continue;
    ++feasible;
    // At least as extreme as 20001 samples, and attained by a pose within every limit.
    EXPECT_GE(fast.zMax, brute.zMax - 1e-9) << "draw " << draw;
    EXPECT_LE(fast.zMin, brute.zMin + 1e-9) << "draw " << draw;
    EXPECT_LT(fast.zMax - brute.zMax, 2e-3) << "draw " << draw << ": 20001 samples miss at most 2 mm";
    EXPECT_LT(brute.zMin - fast.zMin, 2e-2) << "draw " << draw << " (steep at the reach limit)";
    for (const auto& [z, phi_A] : {std::pair{fast.zMax, fast.phi_AAtMax}, std::pair{fast.zMin, fast.phi_AAtMin}}) {
      const LegPose p = legPoseFromAnkle(leg, model, phi_A);
      ASSERT_TRUE(p.reachable);
      EXPECT_NEAR(p.z_t, z, 1e-12);
      EXPECT_GE(p.phi_K, model.knee.min - 1e-9);
      EXPECT_LE(p.phi_K, model.knee.max + 1e-9);
      EXPECT_GE(p.phi_H, model.hip.min - 1e-9);
      EXPECT_LE(p.phi_H, model.hip.max + 1e-9);
      EXPECT_GE(phi_A, model.ankle.min);
      EXPECT_LE(phi_A, model.ankle.max);
    }
  }
  EXPECT_GT(feasible, 300);
}

// The previous method's bound: the stretched leg's height is the largest z_t of eqs. (1)-(3) over
// every ankle angle, with no joint range (20001 samples of phi_A over a full turn come within
// 1 mm and never above), attained with the knee at phi_K = 0; it is above the exact limits'
// z_t,max (which keep the joints in range), and there is no lower bound.
TEST(StretchedKneeLimits, TheStretchedLegIsTheHighestPose) {
  const LegModel model = lolaParameters().leg;
  RandomLegs legs(9);
  int feasible = 0;
  for (int draw = 0; draw < 200; ++draw) {
    const SagittalLeg leg = legs.next(draw);
    const HeightLimits stretched = stretchedKneeLimits(leg, model);
    double best = -std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20000; ++k) {
      const LegPose p = legPoseFromAnkle(leg, model, -M_PI + 2.0 * M_PI * k / 20000.0);
      if (p.reachable) best = std::max(best, p.z_t);
    }
    ASSERT_EQ(stretched.feasible, std::isfinite(best)) << "draw " << draw;
    if (!stretched.feasible) continue;
    ++feasible;
    EXPECT_GE(stretched.zMax, best - 1e-12) << "draw " << draw;
    EXPECT_LT(stretched.zMax - best, 1e-3) << "draw " << draw;
    EXPECT_EQ(stretched.zMin, -std::numeric_limits<double>::infinity());
    const LegPose p = legPoseFromAnkle(leg, model, stretched.phi_AAtMax);
    ASSERT_TRUE(p.reachable);
    EXPECT_NEAR(p.phi_K, 0.0, 1e-6) << "draw " << draw;
    EXPECT_NEAR(p.z_t, stretched.zMax, 1e-9) << "draw " << draw;
    const HeightLimits exact = torsoHeightLimits(leg, model);
    if (exact.feasible) {
      EXPECT_GE(stretched.zMax, exact.zMax - 1e-12) << "draw " << draw;
    }
  }
  EXPECT_GT(feasible, 150);
}

// Stage 3.2 with the stretched-knee bound: no lower limit, every control point below z_t,max
// minus the safety margin, and the plan's z_t at least as high as with the exact limits
// somewhere (the bound is looser).
TEST(PlanTorsoHeightWithinLimits, TheStretchedBoundHasNoLowerLimit) {
  const RobotParameters robot = lolaParameters();
  const Scenario s = testing::randomScenario(3, 12);
  const FootMotion feet = planFootMotion(s, robot);
  const ZmpPlan zmp = planZmp(s, feet, robot);
  const PiecewisePolynomial z_des = planTorsoHeight(s, feet, robot);
  const HorizontalMotion provisional = collocateHorizontal(feet, zmp, z_des, robot, CollocationMode::kQuintic, 0.2);
  const TorsoHeight exact = planTorsoHeightWithinLimits(feet, provisional, z_des, robot, 0.1);
  const TorsoHeight stretched =
      planTorsoHeightWithinLimits(feet, provisional, z_des, robot, 0.1, {}, VerticalBounds::kStretched);
  ASSERT_EQ(stretched.controlTimes.size(), exact.controlTimes.size());
  for (std::size_t k = 0; k < stretched.controlTimes.size(); ++k) {
    EXPECT_EQ(stretched.zMin[k], -std::numeric_limits<double>::infinity());
    EXPECT_GE(stretched.zMax[k], exact.zMax[k] - 1e-12) << k;
    if (k > 0 && k + 1 < stretched.controlTimes.size()) {
      EXPECT_LE(stretched.controlValues[k], stretched.zMax[k] - robot.torsoHeightSafety + 1e-12) << k;
    }
  }
}

// A replan's splice: given z_t, z_t', z_t'' at the first control point, the spline starts with
// exactly that state (1e-12 m, m/s, m/s^2) and the other control points keep the limits and the
// gradient limit as without it; a start that is not finite is refused.
TEST(PlanTorsoHeightWithinLimits, AGivenStartStateIsMetExactly) {
  const RobotParameters robot = lolaParameters();
  const Scenario s = testing::randomScenario(2, 12);
  const FootMotion feet = planFootMotion(s, robot);
  const ZmpPlan zmp = planZmp(s, feet, robot);
  const PiecewisePolynomial z_des = planTorsoHeight(s, feet, robot);
  const HorizontalMotion provisional = collocateHorizontal(feet, zmp, z_des, robot, CollocationMode::kQuintic, 0.2);
  const BoundaryTriple start{z_des.evaluate(0.0) - 0.01, 0.04, -0.3};
  const TorsoHeight h =
      planTorsoHeightWithinLimits(feet, provisional, z_des, robot, 0.1, {}, VerticalBounds::kLimits, start);
  EXPECT_NEAR(h.z_t.evaluate(0.0), start.value, 1e-12);
  EXPECT_NEAR(h.z_t.evaluate(0.0, 1), start.derivative, 1e-12);
  EXPECT_NEAR(h.z_t.evaluate(0.0, 2), start.second, 1e-12);
  const double maxChange = 0.5 * robot.gravity * 0.01;
  for (std::size_t k = 1; k + 1 < h.controlTimes.size(); ++k) {
    EXPECT_LE(std::abs(h.controlValues[k] - h.controlValues[k - 1]), maxChange + 1e-15);
    if (!h.overlapping[k] && std::abs(h.controlValues[k] - h.controlValues[k - 1]) < maxChange) {
      EXPECT_GE(h.controlValues[k], h.zMin[k] + robot.torsoHeightSafety - 1e-12) << k;
      EXPECT_LE(h.controlValues[k], h.zMax[k] - robot.torsoHeightSafety + 1e-12) << k;
    }
  }
  const BoundaryTriple bad{std::nan(""), 0.0, 0.0};
  EXPECT_THROW(planTorsoHeightWithinLimits(feet, provisional, z_des, robot, 0.1, {}, VerticalBounds::kLimits, bad),
               InvalidArgumentError);
}

TEST(PlanTorsoHeightWithinLimits, ControlPointsRespectTheLimitsAndTheSplineIsC4) {
  const RobotParameters robot = lolaParameters();
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Scenario s = testing::randomScenario(seed, 12);
    const FootMotion feet = planFootMotion(s, robot);
    const ZmpPlan zmp = planZmp(s, feet, robot);
    const PiecewisePolynomial z_des = planTorsoHeight(s, feet, robot);
    const HorizontalMotion provisional = collocateHorizontal(feet, zmp, z_des, robot, CollocationMode::kQuintic, 0.2);
    const TorsoHeight h = planTorsoHeightWithinLimits(feet, provisional, z_des, robot, 0.1);
    const double maxChange = 0.5 * robot.gravity * 0.01;
    int inside = 0;
    for (std::size_t k = 1; k + 1 < h.controlTimes.size(); ++k) {
      EXPECT_NEAR(h.z_t.evaluate(h.controlTimes[k]), h.controlValues[k], 1e-12);
      EXPECT_LE(std::abs(h.controlValues[k] - h.controlValues[k - 1]), maxChange + 1e-15);
      const bool gradientLimited = std::abs(std::abs(h.controlValues[k] - h.controlValues[k - 1]) - maxChange) < 1e-12;
      if (h.overlapping[k] || gradientLimited) continue;
      ++inside;
      EXPECT_GE(h.controlValues[k], h.zMin[k] + robot.torsoHeightSafety - 1e-12) << "seed " << seed << " k " << k;
      EXPECT_LE(h.controlValues[k], h.zMax[k] - robot.torsoHeightSafety + 1e-12) << "seed " << seed << " k " << k;
    }
    EXPECT_GT(inside, static_cast<int>(h.controlTimes.size()) / 2);
    for (int d = 0; d <= 4; ++d) {
      EXPECT_LT(testing::maxJump(h.z_t, d), 1e-8 * (1.0 + testing::maxAtBreakpoints(h.z_t, d))) << "C" << d;
    }
  }
}

/// Stage 3.2's torso height for `s` with its provisional horizontal motion (quintic).
TorsoHeight torsoHeightOf(const Scenario& s, const RobotParameters& robot) {
  const FootMotion feet = planFootMotion(s, robot);
  const ZmpPlan zmp = planZmp(s, feet, robot);
  const PiecewisePolynomial z_des = planTorsoHeight(s, feet, robot);
  const HorizontalMotion provisional = collocateHorizontal(feet, zmp, z_des, robot, CollocationMode::kQuintic, 0.2);
  return planTorsoHeightWithinLimits(feet, provisional, z_des, robot, 0.1);
}

// Walks that end with the feet at different heights, and walks down steps whose upper limit drops
// faster than gravity lets z_t fall between control points: every control point (the end's too)
// within [z_t,min + safety, z_t,max - safety], the change between neighbours within g dt^2 / 2.
// Before the look-ahead (the bands' backward pass) and the end's projection, z_t ended up to 39 mm
// above z_t,max on such walks (issue 27's random walks).
TEST(PlanTorsoHeightWithinLimits, UnevenEndsAndDropsStayWithinTheLimits) {
  const RobotParameters robot = lolaParameters();
  const double maxChange = 0.5 * robot.gravity * 0.01;
  const std::vector<std::vector<std::pair<Side, Eigen::Vector3d>>> walks = {
      // the last step 15 cm down beside the other foot: the end stands on uneven footholds
      {{Side::kRight, {0.3, -0.1, 0.0}}, {Side::kLeft, {0.6, 0.1, 0.0}}, {Side::kRight, {0.6, -0.1, -0.15}}},
      // 10 cm up with the last step, the other foot staying low
      {{Side::kRight, {0.3, -0.1, 0.0}}, {Side::kLeft, {0.6, 0.1, 0.10}}},
      // down two 15 cm steps in a row
      {{Side::kRight, {0.3, -0.1, -0.15}},
       {Side::kLeft, {0.6, 0.1, -0.15}},
       {Side::kRight, {0.9, -0.1, -0.3}},
       {Side::kLeft, {1.2, 0.1, -0.3}}}};
  for (std::size_t w = 0; w < walks.size(); ++w) {
    const TorsoHeight h = torsoHeightOf(testing::straightWalk(walks[w]), robot);
    for (std::size_t k = 1; k < h.controlTimes.size(); ++k) {
      ASSERT_FALSE(h.overlapping[k]) << "walk " << w << " k " << k;
      EXPECT_LE(std::abs(h.controlValues[k] - h.controlValues[k - 1]), maxChange + 1e-15) << "walk " << w;
      EXPECT_GE(h.controlValues[k], h.zMin[k] + robot.torsoHeightSafety - 1e-12) << "walk " << w << " k " << k;
      EXPECT_LE(h.controlValues[k], h.zMax[k] - robot.torsoHeightSafety + 1e-12) << "walk " << w << " k " << k;
    }
  }
}

// A walk that starts standing on uneven footholds (the walk on after a stop with one foot on an
// unannounced 12.7 cm platform, controllers/trip_stop.h): the start's control point too lies within
// [z_t,min + safety, z_t,max - safety], and the plan stays consistent with its model (eq. 4 within
// kModelZmpTolerance every 1 ms). Before the start's projection z_t began at z_t,des: on this walk
// 47 mm above z_t,max - safety, the model ZMP 8.4 m off the plan's and outside the support polygon
// (the walk on of scenarios/unknown_platform.yaml began 126 mm above z_t,max).
TEST(PlanTorsoHeightWithinLimits, AStartOnUnevenFootholdsStaysWithinTheLimits) {
  const RobotParameters robot = lolaParameters();
  Scenario s = testing::straightWalk(
      {{Side::kLeft, {0.6, 0.1, 0.127}}, {Side::kRight, {0.9, -0.1, 0.127}}, {Side::kLeft, {1.2, 0.1, 0.127}}});
  s.startRight.position = {0.3, -0.1, 0.127};
  const TorsoHeight h = torsoHeightOf(s, robot);
  ASSERT_FALSE(h.overlapping[0]);
  EXPECT_GE(h.controlValues[0], h.zMin[0] + robot.torsoHeightSafety - 1e-12);
  EXPECT_LE(h.controlValues[0], h.zMax[0] - robot.torsoHeightSafety + 1e-12);
  const ModelZmpCheck check = checkModelZmp(planWalkingPattern(s, robot, {}), robot, 0.001);
  EXPECT_LT(check.maxDeviation, kModelZmpTolerance) << "m at " << check.timeOfMax << " s";
  EXPECT_FALSE(check.leavesSupport);
}

// Stage 3.2 does not ring stepping down: on walks down one step of 5, 10 and 15 cm and down two
// 12.5 cm steps, the control points' bends (second differences) and their changes stay within
// 0.3 g dt^2 (1 mm for the projections' tolerance) and |z''_t| within g / 2 every 1 ms, so that the
// model's vertical force m (z''_t + g) stays within half the weight of it. Before the bend limit
// the platform's z''_t swung to 7.2 m/s^2 and a random walk's to -13 m/s^2 (beyond -g: the model
// ZMP 13 m off).
TEST(PlanTorsoHeightWithinLimits, StepsDownDoNotRing) {
  const RobotParameters robot = lolaParameters();
  const double maxBend = 0.3 * robot.gravity * 0.01 + 1e-3;
  std::vector<std::vector<std::pair<Side, Eigen::Vector3d>>> walks;
  for (double drop : {0.05, 0.10, 0.15}) {
    walks.push_back({{Side::kRight, {0.3, -0.1, 0.0}},
                     {Side::kLeft, {0.6, 0.1, -drop}},
                     {Side::kRight, {0.9, -0.1, -drop}},
                     {Side::kLeft, {1.2, 0.1, -drop}}});
  }
  walks.push_back({{Side::kRight, {0.3, -0.1, -0.125}},
                   {Side::kLeft, {0.6, 0.1, -0.125}},
                   {Side::kRight, {0.9, -0.1, -0.25}},
                   {Side::kLeft, {1.2, 0.1, -0.25}}});
  for (std::size_t w = 0; w < walks.size(); ++w) {
    const TorsoHeight h = torsoHeightOf(testing::straightWalk(walks[w]), robot);
    const std::vector<double>& v = h.controlValues;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      EXPECT_LE(std::abs(v[k - 1] - 2.0 * v[k] + v[k + 1]), maxBend) << "walk " << w << " k " << k;
      if (k + 2 < v.size()) {
        EXPECT_LE(std::abs(-v[k - 1] + 3.0 * v[k] - 3.0 * v[k + 1] + v[k + 2]), maxBend) << "walk " << w << " k " << k;
      }
    }
    double most = 0.0;
    for (double t = 0.0; t <= h.controlTimes.back(); t += 0.001) most = std::max(most, std::abs(h.z_t.evaluate(t, 2)));
    EXPECT_LE(most, 0.5 * robot.gravity) << "walk " << w << " [m/s^2]";
  }
}

// The torso's inclination in a leg's plane: its pitch for a foot facing the torso's way, its roll
// (with the sign of a pitch about the foot's y axis) for a foot turned by 90 degrees.
TEST(SagittalLeg, TheTorsoInclinationIsTheTorsoAxisInTheLegsPlane) {
  const RobotParameters robot = lolaParameters();
  const Scenario s = testing::straightWalk({{Side::kRight, Eigen::Vector3d(0.3, -0.1, 0.0)}});
  FootMotion m = planFootMotion(s, robot);
  const Eigen::Vector3d axis = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(sagittalLeg(m.left, 0.0, 0.0, 0.1, robot, axis).phi_t, 0.1, 1e-12);
  EXPECT_EQ(sagittalLeg(m.left, 0.0, 0.0, 0.1, robot).phi_t, 0.0) << "upright by default";
  const Eigen::Vector3d rolled = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  m.left.yaw = PiecewisePolynomial({0.0, m.endTime}, {Polynomial(Polynomial::Coefficients{-M_PI_2, 0, 0, 0, 0, 0})});
  EXPECT_NEAR(sagittalLeg(m.left, 0.0, 0.0, 0.1, robot, rolled).phi_t, 0.05, 1e-12);
}

}  // namespace
}  // namespace wpg::planner
