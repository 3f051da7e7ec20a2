#include "wpg/planner/torso_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/scenario_fixtures.h"
#include "planner/spline_checks.h"
#include "wpg/error.h"

namespace wpg::planner {
namespace {

using testing::lolaParameters;
using testing::maxAtBreakpoints;
using testing::maxJump;

struct Plan {
  Scenario scenario;
  FootMotion feet;
  ZmpPlan zmp;
  PiecewisePolynomial z_t;
  HorizontalMotion horizontal;
};

Plan plan(unsigned seed, CollocationMode mode) {
  const RobotParameters robot = lolaParameters();
  Plan p;
  p.scenario = testing::randomScenario(seed, 12);
  p.feet = planFootMotion(p.scenario, robot);
  p.zmp = planZmp(p.scenario, p.feet, robot);
  p.z_t = planTorsoHeight(p.scenario, p.feet, robot);
  p.horizontal = collocateHorizontal(p.feet, p.zmp, p.z_t, robot, mode, 0.1);
  shiftZmpAtBoundaries(p.zmp, p.horizontal.zmpStartShift, p.horizontal.zmpEndShift);
  return p;
}

TEST(PlanTorsoHeight, KeepsTheComAboveTheStanceFootAtStepBoundaries) {
  const RobotParameters robot = lolaParameters();
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Plan p = plan(seed, CollocationMode::kQuintic);
    for (std::size_t i = 0; i < p.scenario.steps.size(); ++i) {
      const double t = p.feet.stepTimes[i];
      const Side stance = p.scenario.steps[i].side == Side::kLeft ? Side::kRight : Side::kLeft;
      const double zCom = (robot.torsoMass * p.z_t.evaluate(t) +
                           robot.footMass * (p.feet.left.z.evaluate(t) + p.feet.right.z.evaluate(t))) /
                          robot.totalMass();
      EXPECT_NEAR(zCom - p.feet.foot(stance).z.evaluate(t), robot.comHeight, 1e-12) << "seed " << seed;
      EXPECT_NEAR(p.z_t.evaluate(t, 1), 0.0, 1e-12) << "stationary control point";
    }
    for (int d = 0; d <= 2; ++d) EXPECT_LT(maxJump(p.z_t, d), 1e-9 * (1.0 + maxAtBreakpoints(p.z_t, d)));
  }
}

/// The ZMP of the three-mass model computed directly from its definition (zero horizontal
/// moment of the contact force about the ZMP at height z_ZMP):
///   F_ZMP = sum_i m_i [F_i (z''_i + g) - (z_i - z_ZMP) F''_i] / sum_i m_i (z''_i + g).
double modelZmp(const Plan& p, const RobotParameters& robot, double t, int axis) {
  const double g = robot.gravity, zZmp = p.zmp.z.evaluate(t);
  const PiecewisePolynomial& torso = axis == 0 ? p.horizontal.x_t : p.horizontal.y_t;
  double numerator = robot.torsoMass * (torso.evaluate(t) * (p.z_t.evaluate(t, 2) + g) -
                                        (p.z_t.evaluate(t) - zZmp) * torso.evaluate(t, 2));
  double denominator = robot.torsoMass * (p.z_t.evaluate(t, 2) + g);
  for (const FootTrajectory* f : {&p.feet.left, &p.feet.right}) {
    const PiecewisePolynomial& F = axis == 0 ? f->x : f->y;
    numerator +=
        robot.footMass * (F.evaluate(t) * (f->z.evaluate(t, 2) + g) - (f->z.evaluate(t) - zZmp) * F.evaluate(t, 2));
    denominator += robot.footMass * (f->z.evaluate(t, 2) + g);
  }
  return numerator / denominator;
}

TEST(CollocateHorizontal, TheModelZmpEqualsThePlannedZmpAtTheCollocationSites) {
  const RobotParameters robot = lolaParameters();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    for (unsigned seed = 1; seed <= 8; ++seed) {
      const Plan p = plan(seed, mode);
      const auto& knots = p.horizontal.knots;
      for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
        for (int axis = 0; axis < 2; ++axis) {
          const double planned = axis == 0 ? p.zmp.x.evaluate(knots[k]) : p.zmp.y.evaluate(knots[k]);
          ASSERT_NEAR(modelZmp(p, robot, knots[k], axis), planned, 1e-9)
              << "seed " << seed << " axis " << axis << " t " << knots[k];
        }
      }
      // Standing still at both ends, balanced over the ZMP.
      for (double t : {0.0, p.feet.endTime}) {
        for (int axis = 0; axis < 2; ++axis) {
          const PiecewisePolynomial& F = axis == 0 ? p.horizontal.x_t : p.horizontal.y_t;
          EXPECT_NEAR(F.evaluate(t, 1), 0.0, 1e-9);
          EXPECT_NEAR(F.evaluate(t, 2), 0.0, 1e-9);
          const double planned = axis == 0 ? p.zmp.x.evaluate(t) : p.zmp.y.evaluate(t);
          EXPECT_NEAR(modelZmp(p, robot, t, axis), planned, 1e-9);
        }
      }
      // Between the sites the model ZMP deviates, but stays near the plan (over-determined BVP).
      EXPECT_LT(p.horizontal.residualRmsX, 50.0) << "N m";
      EXPECT_LT(p.horizontal.residualRmsY, 50.0) << "N m";
    }
  }
}

// (The CoM as the mass-weighted mean is checked in walking_pattern_test.cpp.)
TEST(CollocateHorizontal, QuinticTorsoMotionIsC4) {
  const Plan p = plan(3, CollocationMode::kQuintic);
  for (int d = 0; d <= 4; ++d) {
    EXPECT_LT(maxJump(p.horizontal.x_t, d), 1e-8 * (1.0 + maxAtBreakpoints(p.horizontal.x_t, d))) << d;
  }
}

// Superposition is exact: the motion Stage 4 returns for the corrected ZMP is the collocation of
// that ZMP itself, without corrections (1e-9 m, 1e-9 m/s^2).
TEST(CollocateHorizontal, TheCorrectedMotionIsTheCollocationOfTheCorrectedZmp) {
  const RobotParameters robot = lolaParameters();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    const Plan p = plan(5, mode);  // p.zmp is corrected
    EXPECT_GT(p.horizontal.zmpStartShift.norm(), 0.005) << "m: a correction to check";
    const HorizontalMotion direct = collocateHorizontal(p.feet, p.zmp, p.z_t, robot, mode, 0.1, 8, ZmpEnds::kAsPlanned);
    for (double t = 0.0; t <= p.feet.endTime; t += 0.005) {
      for (int d = 0; d <= 2; ++d) {
        ASSERT_NEAR(direct.x_t.evaluate(t, d), p.horizontal.x_t.evaluate(t, d), 1e-9) << "t " << t << " d " << d;
        ASSERT_NEAR(direct.y_t.evaluate(t, d), p.horizontal.y_t.evaluate(t, d), 1e-9) << "t " << t << " d " << d;
      }
    }
  }
}

// Without the corrections the standing boundary conditions (6) contradict eq. (5) near the ends
// (the model ZMP runs away from the plan there); with them, the model ZMP stays within the
// 25 mm of issue 13 over the first and last second, every 1 ms, on seeded random walks.
TEST(CollocateHorizontal, BoundaryCorrectionsMakeTheEndsConsistent) {
  const RobotParameters robot = lolaParameters();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      Plan p = plan(seed, mode);
      const Plan corrected = p;
      p.zmp = planZmp(p.scenario, p.feet, robot);
      p.horizontal = collocateHorizontal(p.feet, p.zmp, p.z_t, robot, mode, 0.1, 8, ZmpEnds::kAsPlanned);
      double worst[2] = {0.0, 0.0};  // as planned, corrected
      for (double t = 0.0; t <= p.feet.endTime; t += 0.001) {
        if (t > 1.0 && t < p.feet.endTime - 1.0) continue;
        int k = 0;
        for (const Plan* q : {static_cast<const Plan*>(&p), &corrected}) {
          const Eigen::Vector2d model(modelZmp(*q, robot, t, 0), modelZmp(*q, robot, t, 1));
          worst[k] = std::max(worst[k], (model - Eigen::Vector2d(q->zmp.x.evaluate(t), q->zmp.y.evaluate(t))).norm());
          ++k;
        }
      }
      EXPECT_LE(worst[1], 0.025) << "m, seed " << seed;
      EXPECT_GT(worst[0], 2.0 * worst[1]) << "m, seed " << seed << ": the corrections do something";
    }
  }
}

// Replanning Stage 4 from the plan's own state at a step boundary t_r, with the plan's inputs and
// its knots from t_r on, both modes: the splice meets F, F', F'' of the old plan at t_r exactly
// (1e-12 m, m/s, m/s^2), and the remainder is the old solution itself (1e-9 m, m/s, m/s^2), which
// satisfies every equation of the shorter problem (for cubic collocation, whose F'(t_r) needs a
// virtual knot in the first interval, the old spline is the case without a break there).
TEST(CollocateHorizontalFrom, ReplanningWithUnchangedInputReproducesTheRemainder) {
  const RobotParameters robot = lolaParameters();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    const Plan p = plan(4, mode);               // p.zmp carries the plan's boundary corrections
    const double t_r = p.feet.phases[7].start;  // a step boundary, a knot
    const auto& knots = p.horizontal.knots;
    const auto first = std::lower_bound(knots.begin(), knots.end(), t_r - 1e-12);
    ASSERT_NEAR(*first, t_r, 1e-12);
    HorizontalStart start;
    start.t = *first;
    const PiecewisePolynomial* old[2] = {&p.horizontal.x_t, &p.horizontal.y_t};
    start.x = {old[0]->evaluate(start.t), old[0]->evaluate(start.t, 1), old[0]->evaluate(start.t, 2)};
    start.y = {old[1]->evaluate(start.t), old[1]->evaluate(start.t, 1), old[1]->evaluate(start.t, 2)};
    const HorizontalMotion again =
        collocateHorizontalFrom(start, std::vector<double>(first, knots.end()), p.feet, p.zmp, p.z_t, robot, mode, 4);
    const PiecewisePolynomial* now[2] = {&again.x_t, &again.y_t};
    double largest = 0.0;
    for (int axis = 0; axis < 2; ++axis) {
      for (int d = 0; d <= 2; ++d) {
        EXPECT_NEAR(now[axis]->evaluate(start.t, d), old[axis]->evaluate(start.t, d), 1e-12) << "axis " << axis;
        for (double t = start.t; t <= p.feet.endTime; t += 0.005) {
          largest = std::max(largest, std::abs(now[axis]->evaluate(t, d) - old[axis]->evaluate(t, d)));
        }
      }
    }
    EXPECT_LT(largest, 1e-9) << "the remainder is the old plan's";
    EXPECT_TRUE(std::isfinite(again.residualRmsX));
  }
  // The start must be the first knot, and finite.
  const Plan p = plan(4, CollocationMode::kQuintic);
  HorizontalStart start;
  start.t = 1.0;
  EXPECT_THROW(collocateHorizontalFrom(start, p.horizontal.knots, p.feet, p.zmp, p.z_t, lolaParameters(),
                                       CollocationMode::kQuintic),
               InvalidArgumentError);
  start.t = 0.0;
  start.x.value = std::nan("");
  EXPECT_THROW(collocateHorizontalFrom(start, p.horizontal.knots, p.feet, p.zmp, p.z_t, lolaParameters(),
                                       CollocationMode::kQuintic),
               InvalidArgumentError);
}

// Replanning changed steps: the remainder from step 4 with its last two footholds 4 cm further
// on, its ZMP fresh from Stage 2 (in motion at the splice), started from the old plan's state.
// Standing at the new end contradicts eq. (5) as at the end of any plan; with the end's
// correction alone fitted (ZmpEnds::kCorrected) the model ZMP stays within 25 mm of the planned
// one over the last second, at least twice closer than without; the splice holds (1e-12).
TEST(CollocateHorizontalFrom, AReplanOfChangedStepsCorrectsItsEnd) {
  const RobotParameters robot = lolaParameters();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    const Plan p = plan(4, mode);
    const std::size_t k = 4;
    Plan rest;
    rest.scenario = p.scenario;
    rest.scenario.steps.assign(p.scenario.steps.begin() + static_cast<long>(k), p.scenario.steps.end());
    rest.scenario.initialDoubleSupport = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      (p.scenario.steps[i].side == Side::kLeft ? rest.scenario.startLeft : rest.scenario.startRight) =
          p.scenario.steps[i].target;
    }
    for (std::size_t i = rest.scenario.steps.size() - 2; i < rest.scenario.steps.size(); ++i) {
      rest.scenario.steps[i].target.position.x() += 0.04;
    }
    const double t_r = p.feet.stepTimes[k];
    rest.feet = planFootMotion(rest.scenario, robot);
    rest.zmp = planZmp(rest.scenario, rest.feet, robot, ZmpStart{p.zmp.position(t_r), p.zmp.velocity(t_r + 1e-9)});
    rest.z_t = planTorsoHeight(rest.scenario, rest.feet, robot);
    HorizontalStart start;
    const PiecewisePolynomial* old[2] = {&p.horizontal.x_t, &p.horizontal.y_t};
    start.x = {old[0]->evaluate(t_r), old[0]->evaluate(t_r, 1), old[0]->evaluate(t_r, 2)};
    start.y = {old[1]->evaluate(t_r), old[1]->evaluate(t_r, 1), old[1]->evaluate(t_r, 2)};
    double worst[2] = {0.0, 0.0};  // as planned, corrected
    for (int corrected = 0; corrected < 2; ++corrected) {
      Plan q = rest;
      q.horizontal = collocateHorizontalFrom(start, collocationKnots(q.feet, 0.1), q.feet, q.zmp, q.z_t, robot, mode, 4,
                                             std::numeric_limits<double>::infinity(), {},
                                             corrected ? ZmpEnds::kCorrected : ZmpEnds::kAsPlanned);
      shiftZmpAtBoundaries(q.zmp, Eigen::Vector2d::Zero(), q.horizontal.zmpEndShift);
      EXPECT_NEAR(q.horizontal.x_t.evaluate(0.0, 1), start.x.derivative, 1e-12);
      EXPECT_NEAR(q.horizontal.y_t.evaluate(0.0, 2), start.y.second, 1e-12);
      for (double t = q.feet.endTime - 1.0; t <= q.feet.endTime; t += 0.001) {
        const Eigen::Vector2d model(modelZmp(q, robot, t, 0), modelZmp(q, robot, t, 1));
        worst[corrected] =
            std::max(worst[corrected], (model - Eigen::Vector2d(q.zmp.x.evaluate(t), q.zmp.y.evaluate(t))).norm());
      }
    }
    RecordProperty(mode == CollocationMode::kQuintic ? "quintic_end_deviation_m" : "cubic_end_deviation_m",
                   std::to_string(worst[0]) + " " + std::to_string(worst[1]));
    EXPECT_LE(worst[1], 0.025) << "m";
    EXPECT_GT(worst[0], 2.0 * worst[1]) << "m: the correction does something";
  }
}

TEST(CollocationKnots, ThePhaseBoundariesAreKnotsAtMostDtApart) {
  const Plan p = plan(2, CollocationMode::kQuintic);
  const std::vector<double> knots = collocationKnots(p.feet, 0.1);
  for (const SupportPhase& phase : p.feet.phases) {
    EXPECT_TRUE(std::binary_search(knots.begin(), knots.end(), phase.end)) << phase.end;
  }
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    EXPECT_GT(knots[i + 1] - knots[i], 0.0);
    EXPECT_LE(knots[i + 1] - knots[i], 0.1 + 1e-12);
  }
  EXPECT_EQ(knots.front(), 0.0);
  EXPECT_EQ(knots.back(), p.feet.endTime);
  EXPECT_THROW(collocationKnots(p.feet, 0.0), InvalidArgumentError);
}

// Refinement halves the knot intervals whose model-ZMP deviation exceeds the bound: the first
// knots stay, intervals are added, and the largest deviation (1 ms) goes down.
TEST(CollocateHorizontal, RefinementHalvesTheIntervalsAboveTheBound) {
  const RobotParameters robot = lolaParameters();
  Plan coarse = plan(7, CollocationMode::kQuintic);
  Plan fine = coarse;
  fine.zmp = planZmp(fine.scenario, fine.feet, robot);
  fine.horizontal = collocateHorizontal(fine.feet, fine.zmp, fine.z_t, robot, CollocationMode::kQuintic, 0.1, 8,
                                        ZmpEnds::kCorrected, 0.003);
  shiftZmpAtBoundaries(fine.zmp, fine.horizontal.zmpStartShift, fine.horizontal.zmpEndShift);
  EXPECT_GT(fine.horizontal.knots.size(), coarse.horizontal.knots.size());
  for (double k : coarse.horizontal.knots) {
    EXPECT_TRUE(std::binary_search(fine.horizontal.knots.begin(), fine.horizontal.knots.end(), k)) << k;
  }
  double worst[2] = {0.0, 0.0};
  for (double t = 0.0; t <= coarse.feet.endTime; t += 0.001) {
    int k = 0;
    for (const Plan* q : {&coarse, &fine}) {
      const Eigen::Vector2d model(modelZmp(*q, robot, t, 0), modelZmp(*q, robot, t, 1));
      worst[k] = std::max(worst[k], (model - Eigen::Vector2d(q->zmp.x.evaluate(t), q->zmp.y.evaluate(t))).norm());
      ++k;
    }
  }
  EXPECT_LT(worst[1], worst[0]) << "m";
  EXPECT_THROW(collocateHorizontal(coarse.feet, coarse.zmp, coarse.z_t, robot, CollocationMode::kQuintic, 0.1, 8,
                                   ZmpEnds::kCorrected, 0.0),
               InvalidArgumentError);
}

}  // namespace
}  // namespace wpg::planner
