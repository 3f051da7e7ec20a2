#include "wpg/planner/replanning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/scenario_fixtures.h"
#include "wpg/error.h"

namespace wpg::planner {
namespace {

using testing::lolaParameters;

/// The largest jump at t of f and its first `derivatives` derivatives (left segment's end against
/// the right segment's start).
double jumpAt(const PiecewisePolynomial& f, double t, int derivatives) {
  const std::size_t i = f.segmentIndex(t);
  if (i == 0) return 0.0;
  const double h = f.breakpoints()[i] - f.breakpoints()[i - 1];
  double worst = 0.0;
  for (int d = 0; d <= derivatives; ++d) {
    worst =
        std::max(worst, std::abs(f.segment(i).evaluate(t - f.breakpoints()[i], d) - f.segment(i - 1).evaluate(h, d)));
  }
  return worst;
}

// Replanning at a step boundary with the same steps, both modes: the splice is C2 in the feet,
// z_t, x_t, y_t and the CoM and C0 in the ZMP (1e-9 in m, m/s, m/s^2), the feet are the old ones
// (1e-9 m), and the torso, the CoM and the ZMP keep within 1 mm of the old plan, below what the
// robot's landing and sensing resolve (measured: 0.034 mm, 0.030 mm, 2e-10 m; what differs is
// Stage 3.2's control points, which fall at other times, and Stage 4.1's start, taken from the
// final x_t); the plan stays consistent with its model (within 25 mm every 1 ms).
TEST(ReplanWalkingPattern, TheSameStepsGiveTheSamePlanAndAC2Splice) {
  const RobotParameters robot = lolaParameters();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    Scenario s = testing::randomScenario(6, 10);
    PlannerOptions options;
    options.collocation = mode;
    const WalkingPattern current = planWalkingPattern(s, robot, options);
    const std::size_t k = 4;
    const WalkingPattern again = replanWalkingPattern(current, s, k, robot, options);
    const double t_r = current.feet().stepTimes[k];
    ASSERT_NEAR(again.endTime(), current.endTime(), 1e-9);
    for (const PiecewisePolynomial* f :
         {&again.horizontal().x_t, &again.horizontal().y_t, &again.torsoHeight().z_t, &again.com(0), &again.com(1),
          &again.com(2), &again.feet().left.x, &again.feet().left.z, &again.feet().right.x, &again.feet().right.z}) {
      EXPECT_LT(jumpAt(*f, t_r, 2), 1e-9);
    }
    EXPECT_LT(jumpAt(again.zmp().x, t_r, 0), 1e-9);
    EXPECT_LT(jumpAt(again.zmp().y, t_r, 0), 1e-9);
    double torso = 0.0, com = 0.0, zmp = 0.0, feet = 0.0;
    for (double t = 0.0; t <= current.endTime(); t += 0.005) {
      const PatternSample a = again.sample(t), b = current.sample(t);
      torso = std::max(torso, (a.rmt.position - b.rmt.position).norm());
      com = std::max(com, (a.com.position - b.com.position).norm());
      zmp = std::max(zmp, (a.zmp - b.zmp).norm());
      feet = std::max({feet, (a.left.motion.position - b.left.motion.position).norm(),
                       (a.right.motion.position - b.right.motion.position).norm()});
    }
    EXPECT_LT(feet, 1e-9);
    EXPECT_LT(torso, 1e-3);
    EXPECT_LT(com, 1e-3);
    EXPECT_LT(zmp, 1e-3);
    const ModelZmpCheck check = checkModelZmp(again, robot, 0.001);
    EXPECT_LE(check.maxDeviation, 0.025);
    EXPECT_FALSE(check.leavesSupport);
  }
}

// A pattern trimmed before t (what the online WPG keeps of its plan in force): the same samples as
// the whole one from t on (bit for bit: the same segments), a start at or before t and after the
// previous step, fewer segments; sampling before its start, and trimming outside the pattern, are
// errors; the per-step records (step times, heuristics, phases, support polygons, ZMP control
// points) start at the step and phase under way at t and keep the walk's step indices; a replan of
// the trimmed pattern is the replan of the whole one from t on (1e-12 m), one before it an error.
TEST(ShiftedInTime, IsThePatternDtLaterInEveryTrajectoryAndRecord) {
  const RobotParameters robot = lolaParameters();
  const WalkingPattern whole = planWalkingPattern(testing::randomScenario(3, 6), robot, {});
  const double dt = 5.4321;  // [s]
  const WalkingPattern later = shiftedInTime(whole, dt);
  EXPECT_DOUBLE_EQ(later.startTime(), whole.startTime() + dt);
  EXPECT_DOUBLE_EQ(later.endTime(), whole.endTime() + dt);
  for (double u = 0.0; u <= whole.endTime(); u += 0.0137) {
    const PatternSample a = later.sample(u + dt), b = whole.sample(u);
    // The same polynomials at the same local times: equal up to the rounding of u + dt - t_i.
    EXPECT_LT((a.com.position - b.com.position).norm(), 1e-9) << u;
    EXPECT_LT((a.com.velocity - b.com.velocity).norm(), 1e-8) << u;
    EXPECT_LT((a.zmp - b.zmp).norm(), 1e-9) << u;
    EXPECT_LT((a.left.motion.position - b.left.motion.position).norm(), 1e-9) << u;
    EXPECT_LT((a.right.motion.position - b.right.motion.position).norm(), 1e-9) << u;
    EXPECT_LT(a.torsoOrientation.angularDistance(b.torsoOrientation), 1e-9) << u;
    EXPECT_EQ(a.left.inContact, b.left.inContact) << u;
    EXPECT_EQ(a.stance, b.stance) << u;
  }
  const FootMotion &f = later.feet(), &g = whole.feet();
  ASSERT_EQ(f.stepTimes.size(), g.stepTimes.size());
  for (std::size_t k = 0; k < g.stepTimes.size(); ++k) EXPECT_DOUBLE_EQ(f.stepTimes[k], g.stepTimes[k] + dt);
  ASSERT_EQ(f.phases.size(), g.phases.size());
  EXPECT_DOUBLE_EQ(f.phases.back().start, g.phases.back().start + dt);
  EXPECT_DOUBLE_EQ(later.zmp().controlTimes.back(), whole.zmp().controlTimes.back() + dt);
  EXPECT_DOUBLE_EQ(later.torsoHeight().controlTimes.front(), whole.torsoHeight().controlTimes.front() + dt);
  EXPECT_DOUBLE_EQ(later.horizontal().knots.back(), whole.horizontal().knots.back() + dt);
  EXPECT_THROW(later.sample(dt - 0.01), InvalidArgumentError);
  EXPECT_THROW(shiftedInTime(whole, std::nan("")), InvalidArgumentError);
}

TEST(TrimmedBefore, KeepsThePatternFromTOnAndForgetsThePast) {
  const RobotParameters robot = lolaParameters();
  const Scenario s = testing::randomScenario(7, 12);
  const WalkingPattern whole = planWalkingPattern(s, robot, {});
  const double t = whole.feet().stepTimes[5] + 0.013;
  const WalkingPattern part = trimmedBefore(whole, t);
  EXPECT_LE(part.startTime(), t);
  EXPECT_GT(part.startTime(), whole.feet().stepTimes[4]);
  EXPECT_EQ(part.endTime(), whole.endTime());
  EXPECT_LT(part.com(1).segmentCount(), whole.com(1).segmentCount());
  EXPECT_LT(part.torsoHeight().controlTimes.size(), whole.torsoHeight().controlTimes.size());
  for (double u = t; u <= whole.endTime(); u += 0.007) {
    const PatternSample a = part.sample(u), b = whole.sample(u);
    EXPECT_EQ(a.com.position, b.com.position) << u;
    EXPECT_EQ(a.zmp, b.zmp) << u;
    EXPECT_EQ(a.left.motion.position, b.left.motion.position) << u;
    EXPECT_EQ(a.rmt.position, b.rmt.position) << u;
    EXPECT_EQ(a.stance, b.stance) << u;
  }
  // The per-step records from the step under way at t (step 5) on, indexed as the walk's.
  const FootMotion &feet = part.feet(), &all = whole.feet();
  EXPECT_EQ(feet.firstStep, 5u);
  EXPECT_EQ(feet.stepCount(), all.stepCount());
  for (std::size_t k = 5; k <= all.stepCount(); ++k) EXPECT_EQ(feet.stepTime(k), all.stepTimes[k]) << k;
  EXPECT_THROW(feet.stepTime(4), InvalidArgumentError);
  EXPECT_THROW(feet.stepTime(all.stepCount() + 1), InvalidArgumentError);
  ASSERT_EQ(feet.heuristics.size(), all.heuristics.size() - 5);
  EXPECT_EQ(feet.heuristics[0].stepLength, all.heuristics[5].stepLength);
  ASSERT_FALSE(feet.phases.empty());
  EXPECT_LE(feet.phases.front().start, t);
  EXPECT_GT(feet.phases.front().end, t);
  EXPECT_EQ(feet.phases.back().end, all.phases.back().end);
  ASSERT_EQ(part.zmp().supportPolygons.size(), feet.phases.size());
  const std::size_t dropped = all.phases.size() - feet.phases.size();
  EXPECT_EQ(part.zmp().supportPolygons[0], whole.zmp().supportPolygons[dropped]);
  EXPECT_LE(part.zmp().controlTimes.front(), t);
  EXPECT_LT(part.zmp().controlTimes.size(), whole.zmp().controlTimes.size());
  EXPECT_EQ(part.zmp().controlPoints.size(), part.zmp().controlTimes.size());
  EXPECT_THROW(part.sample(part.startTime() - 0.01), InvalidArgumentError);
  EXPECT_THROW(trimmedBefore(part, part.startTime() - 0.01), InvalidArgumentError);
  EXPECT_THROW(trimmedBefore(whole, whole.endTime()), InvalidArgumentError);
  const std::size_t k = 8;
  const WalkingPattern a = replanWalkingPattern(part, s, k, robot, {}),
                       b = replanWalkingPattern(whole, s, k, robot, {});
  for (double u = t; u <= a.endTime(); u += 0.011)
    EXPECT_NEAR((a.sample(u).com.position - b.sample(u).com.position).norm(), 0.0, 1e-12) << u;
  EXPECT_EQ(a.feet().firstStep, 5u);
  for (std::size_t i = 5; i <= b.feet().stepCount(); ++i) EXPECT_EQ(a.feet().stepTime(i), b.feet().stepTimes[i]);
  EXPECT_THROW(replanWalkingPattern(part, s, 4, robot, {}), InvalidArgumentError);  // before the plan's past
}

// Changed steps: the last two footholds 4 cm further on. The replan reaches them, its splice is
// C2, and it is consistent with its model (within 25 mm every 1 ms, inside the support polygon;
// measured 4.5 mm). A step that is no boundary inside the walk is refused.
TEST(ReplanWalkingPattern, ChangedStepsAreReachedConsistently) {
  const RobotParameters robot = lolaParameters();
  Scenario s = testing::randomScenario(6, 10);
  const WalkingPattern current = planWalkingPattern(s, robot, {});
  for (std::size_t i = s.steps.size() - 2; i < s.steps.size(); ++i) s.steps[i].target.position.x() += 0.04;
  const std::size_t k = 4;
  const WalkingPattern again = replanWalkingPattern(current, s, k, robot, {});
  const double t_r = current.feet().stepTimes[k];
  EXPECT_LT(jumpAt(again.horizontal().x_t, t_r, 2), 1e-9);
  EXPECT_LT(jumpAt(again.com(0), t_r, 2), 1e-9);
  const Step& last = s.steps.back();
  const FootTrajectory& foot = last.side == Side::kLeft ? again.feet().left : again.feet().right;
  EXPECT_LT((foot.position(again.endTime()) - last.target.position).norm(), 1e-9);
  const ModelZmpCheck check = checkModelZmp(again, robot, 0.001);
  EXPECT_LE(check.maxDeviation, 0.025);
  EXPECT_FALSE(check.leavesSupport);
  EXPECT_THROW(replanWalkingPattern(current, s, 0, robot, {}), InvalidArgumentError);
  EXPECT_THROW(replanWalkingPattern(current, s, s.steps.size(), robot, {}), InvalidArgumentError);
}

// A replan from where a foot was found standing (issue 30): the corrected foot's z steps by dz at
// t_r and keeps dz higher while it stands (1e-9 m), z_t steps by s dz with s in [0, 1] (the foot's
// share of the weight) and the CoM's z with it (0.1 mm: the foot's own mass moves by dz), everything else is C2 there
// (1e-9), the other foot is unchanged before its next swing, and the pattern lists the correction at t_r; a trimmed
// pattern keeps it, one trimmed after it does not.
TEST(ReplanWalkingPattern, AFootholdCorrectionMovesTheStandingFootAndLiftsTheTorsoByItsShare) {
  const RobotParameters robot = lolaParameters();
  for (CollocationMode mode : {CollocationMode::kQuintic, CollocationMode::kCubic}) {
    const Scenario s = testing::randomScenario(6, 11);
    PlannerOptions options;
    options.collocation = mode;
    const WalkingPattern current = planWalkingPattern(s, robot, options);
    const std::size_t k = 4;
    const double t_r = current.feet().stepTimes[k], dz = 0.02;
    const Side stance = s.steps[k].side == Side::kLeft ? Side::kRight : Side::kLeft;  // k's swing is the other
    const WalkingPattern moved = replanWalkingPattern(current, s, k, robot, options, FootholdCorrection{stance, dz, 0});
    const FootTrajectory& foot = moved.feet().foot(stance);
    const FootTrajectory& other = moved.feet().foot(stance == Side::kLeft ? Side::kRight : Side::kLeft);
    EXPECT_NEAR(foot.z.evaluate(t_r + 1e-6) - current.feet().foot(stance).z.evaluate(t_r - 1e-6), dz, 1e-6);
    EXPECT_NEAR(foot.z.evaluate(t_r + 0.05), current.feet().foot(stance).z.evaluate(t_r) + dz, 1e-9);
    const double lift = moved.torsoHeight().z_t.evaluate(t_r + 1e-9) - current.torsoHeight().z_t.evaluate(t_r);
    EXPECT_GE(lift, -1e-9);
    EXPECT_LE(lift, dz + 1e-9);
    // The three-mass CoM steps by the torso's lift and the foot's mass share of dz (0.05 mm).
    EXPECT_NEAR(moved.com(2).evaluate(t_r + 1e-9) - current.com(2).evaluate(t_r), lift, 1e-4);
    for (const PiecewisePolynomial* f : {&moved.horizontal().x_t, &moved.horizontal().y_t, &moved.com(0), &moved.com(1),
                                         &foot.x, &foot.y, &other.x, &other.z}) {
      EXPECT_LT(jumpAt(*f, t_r, 2), 1e-9);
    }
    ASSERT_EQ(moved.feet().corrections.size(), 1u);
    EXPECT_EQ(moved.feet().corrections[0].side, stance);
    EXPECT_DOUBLE_EQ(moved.feet().corrections[0].dz, dz);
    EXPECT_DOUBLE_EQ(moved.feet().corrections[0].t, t_r);
    EXPECT_EQ(trimmedBefore(moved, current.feet().stepTimes[k - 1]).feet().corrections.size(), 1u);
    EXPECT_TRUE(trimmedBefore(moved, current.feet().stepTimes[k + 1]).feet().corrections.empty());
  }
}

}  // namespace
}  // namespace wpg::planner
