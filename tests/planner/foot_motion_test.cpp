#include "wpg/planner/foot_motion.h"

#include <gtest/gtest.h>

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

// The paper's heuristics against values worked out by hand (L_foot = 0.276 m).
TEST(FootHeuristics, MatchHandComputedValues) {
  EXPECT_NEAR(maxFootRotation(0.7), std::asin(0.07), 1e-15);
  EXPECT_NEAR(maxFootRotation(0.7), 0.0700573, 1e-7);
  EXPECT_EQ(maxFootRotation(0.0), 0.0);
  // pi/18 * (0.7 - 0.276) / (0.8 - 0.276) = 0.1745329 * 0.8091603 = 0.1412251
  EXPECT_NEAR(toeAngleForStepLength(0.7, 0.276), 0.1412251, 1e-7);
  EXPECT_EQ(toeAngleForStepLength(0.55, 0.276), 0.0) << "below 2 L_foot = 0.552 m";
  EXPECT_NEAR(toeAngleForStepLength(0.552, 0.276), M_PI / 18.0 * 0.276 / 0.524, 1e-15) << "at 2 L_foot";
  EXPECT_NEAR(toeAngleForStepUp(0.125), 0.375, 1e-15);
  EXPECT_EQ(toeAngleForStepUp(-0.125), 0.0);
  // Stepping up 0.125 m with 0.6 m: pi/18 * 0.324 / 0.524 + 0.375
  EXPECT_NEAR(maxToeAngle(0.6, 0.125, 0.276), 0.1079173 + 0.375, 1e-7);
  EXPECT_EQ(maxToeAngle(0.7, -0.125, 0.276), 0.0) << "no toe use for stepping down";
  EXPECT_NEAR(maxToeAngle(0.7, 0.0, 0.276), 0.1412251, 1e-7);
  EXPECT_NEAR(footRotationCompensation(std::asin(0.07), 0.276), 0.138 * 0.07, 1e-15);
  EXPECT_NEAR(maxFootHeight(0.0, 0.125, 0.03, 0.00966), 0.16466, 1e-15);
  EXPECT_THROW(maxFootRotation(11.0), InvalidArgumentError);
}

void expectC2(const PiecewisePolynomial& f, const char* what) {
  for (int d = 0; d <= 2; ++d) {
    EXPECT_LT(maxJump(f, d), 1e-9 * (1.0 + maxAtBreakpoints(f, d))) << what << ", derivative " << d;
  }
}

TEST(PlanFootMotion, SeededRandomSequencesAreC2AndMeetTheFootholds) {
  const RobotParameters robot = lolaParameters();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Scenario s = testing::randomScenario(seed, 12);
    const FootMotion m = planFootMotion(s, robot);
    for (const FootTrajectory* f : {&m.left, &m.right}) {
      expectC2(f->x, "x");
      expectC2(f->y, "y");
      expectC2(f->z, "z");
      expectC2(f->yaw, "yaw");
      expectC2(f->phi_F, "phi_F");
      expectC2(f->phi_T, "phi_T");
      EXPECT_EQ(f->x.startTime(), 0.0);
      EXPECT_NEAR(f->x.endTime(), m.endTime, 1e-12);
    }
    ASSERT_EQ(m.stepTimes.size(), s.steps.size() + 1);
    // Height of each step's swing foot before the step.
    std::vector<double> swingStart;
    double footZ[2] = {s.startLeft.position.z(), s.startRight.position.z()};
    for (const Step& step : s.steps) {
      double& z = footZ[step.side == Side::kLeft ? 0 : 1];
      swingStart.push_back(z);
      z = step.target.position.z();
    }
    for (std::size_t i = 0; i < s.steps.size(); ++i) {
      const Step& step = s.steps[i];
      const FootTrajectory& swing = m.foot(step.side);
      const FootTrajectory& stance = m.foot(step.side == Side::kLeft ? Side::kRight : Side::kLeft);
      // The first step begins after the initial weight shift (both feet down).
      const double shift = i == 0 ? s.initialDoubleSupport : 0.0;
      const double t0 = m.stepTimes[i] + shift, t1 = m.stepTimes[i + 1];
      EXPECT_NEAR(t1 - t0, step.duration, 1e-12);
      EXPECT_NEAR(m.phases[2 * i].end - m.phases[2 * i].start, shift + 0.2 * step.duration, 1e-12);
      // Touchdown on the foothold, at rest, flat.
      EXPECT_NEAR((swing.position(t1) - step.target.position).norm(), 0.0, 1e-12) << "seed " << seed;
      EXPECT_NEAR(swing.position(t1, 1).norm(), 0.0, 1e-12);
      EXPECT_NEAR(swing.position(t1, 2).norm(), 0.0, 1e-12);
      EXPECT_NEAR(std::remainder(swing.yaw.evaluate(t1) - step.target.yaw, 2 * M_PI), 0.0, 1e-12);
      EXPECT_NEAR(swing.phi_F.evaluate(t1), 0.0, 1e-15);
      EXPECT_NEAR(swing.phi_T.evaluate(t1), 0.0, 1e-15);
      // The stance foot does not move while the other foot swings.
      const Eigen::Vector3d p0 = stance.position(t0);
      for (double u : {0.1, 0.4, 0.7, 0.95}) {
        EXPECT_EQ(stance.position(t0 + u * (t1 - t0)), p0);
        EXPECT_EQ(stance.phi_T.evaluate(t0 + u * (t1 - t0)), 0.0);
      }
      // The swing foot reaches z_F,max at mid single support, the toe angle -phi_T,max at lift-off.
      const StepHeuristics& h = m.heuristics[i];
      // Peak at mid-SS on flat ground, at 40 % of SS onto a higher foothold, 60 % onto a lower one.
      const double tLiftOff = t0 + 0.2 * step.duration, ss = 0.8 * step.duration;
      const double rise = step.target.position.z() - swingStart[i];
      const double peakShare = rise > 0.01 ? 0.4 : rise < -0.01 ? 0.6 : 0.5;
      const double tMid = tLiftOff + peakShare * ss;
      EXPECT_NEAR(swing.z.evaluate(tMid), h.maxFootHeight, 1e-12);
      EXPECT_NEAR(swing.z.evaluate(tMid, 1), 0.0, 1e-12);
      EXPECT_NEAR(swing.phi_T.evaluate(tLiftOff), -h.maxToeAngle, 1e-12);
      EXPECT_NEAR(swing.phi_F.evaluate(tLiftOff + 0.6 * step.duration), -h.maxFootRotation, 1e-12);
      EXPECT_GT(swing.z.evaluate(tMid), std::max(step.target.position.z(), p0.z()) + s.stepHeight - 1e-12);
      // The heel-strike rotation does not put the sole into the ground: over the second half of
      // SS (toe joint straight) no corner of the sole is below the foothold before touchdown.
      const double a = 0.5 * robot.foot.length, b = 0.5 * robot.foot.width;
      double lowest = INFINITY;
      for (double u = 0.5; u <= 1.0; u += 0.005) {
        const double tk = tLiftOff + u * ss;
        for (double cx : {-a, a}) {
          for (double cy : {-b, b}) {
            lowest = std::min(lowest, (swing.position(tk) + swing.orientation(tk) * Eigen::Vector3d(cx, cy, 0.0)).z());
          }
        }
      }
      EXPECT_GE(lowest, step.target.position.z() - 1e-9) << "seed " << seed << ", step " << i << " [m]";
    }
    // Phases tile [0, end] without gaps.
    ASSERT_FALSE(m.phases.empty());
    EXPECT_EQ(m.phases.front().start, 0.0);
    for (std::size_t k = 1; k < m.phases.size(); ++k) EXPECT_EQ(m.phases[k].start, m.phases[k - 1].end);
    EXPECT_EQ(m.phases.back().end, m.endTime);
  }
}

// A 10 cm box between two footholds on the floor (the right foot steps over it): the swing foot's
// peak is the box's top + Delta z_step + the heel compensation, and while the sole is over the box
// its lowest corner stays above the box by at least Delta z_step / 2 (the quintic's rise by the
// time the travel reaches the box). Boxes beside the path are ignored. Before, the swing height
// was the footholds' alone and the sole went through such boxes (issue 27's random walks).
TEST(PlanFootMotion, TheSwingFootClearsABoxBetweenTheFootholds) {
  const RobotParameters robot = lolaParameters();
  Scenario s = testing::straightWalk({{Side::kRight, {0.6, -0.1, 0.0}}, {Side::kLeft, {0.6, 0.1, 0.0}}});
  TerrainBox box;
  box.center = {0.3, -0.1, 0.05}, box.size = {0.1, 0.3, 0.1};
  TerrainBox beside;
  beside.center = {0.3, -1.0, 0.2}, beside.size = {0.1, 0.3, 0.4};
  s.terrain = {box, beside};
  EXPECT_DOUBLE_EQ(terrainAlongSwing(s.startRight, s.steps[0].target, s.terrain, robot.foot).highest, 0.1);
  EXPECT_EQ(terrainAlongSwing(s.startRight, s.steps[0].target, {beside}, robot.foot).highest,
            -std::numeric_limits<double>::infinity());
  const FootMotion m = planFootMotion(s, robot);
  const StepHeuristics& h = m.heuristics[0];
  EXPECT_NEAR(h.maxFootHeight, 0.1 + s.stepHeight + footRotationCompensation(h.maxFootRotation, robot.foot.length),
              1e-12);
  double lowestAbove = 1e9;
  for (double t = m.phases[1].start; t < m.phases[1].end; t += 0.001) {
    const Eigen::Vector3d p = m.right.position(t);
    const Eigen::Matrix3d R = m.right.orientation(t).toRotationMatrix();
    for (double u : {-0.5, 0.5}) {
      for (double v : {-0.5, 0.5}) {
        const Eigen::Vector3d corner = p + R * Eigen::Vector3d(u * robot.foot.length, v * robot.foot.width, 0.0);
        if (std::abs(corner.x() - 0.3) < 0.05) lowestAbove = std::min(lowestAbove, corner.z() - 0.1);
      }
    }
  }
  EXPECT_GT(lowestAbove, 0.5 * s.stepHeight) << "m above the box";
  EXPECT_LT(lowestAbove, 1.0) << "the sole passes over the box";
}

// Stepping off a 10 cm stone and onto one (the stones 3 cm wider than the sole, footholds on
// their middles, step heights 3 and 6 cm): while any corner of the sole (heel end, toe tip) is
// beyond the stone's edge and another over it, the lowest corner is at least 1 cm above the
// stone's top. Before (the paper's timing) the sole passed the edges 2-7 mm above them, the
// travel starting as the foot lifted off (issue 27's random walks).
TEST(PlanFootMotion, TheSwingSolePassesStoneEdgesOneCentimetreAbove) {
  const RobotParameters robot = lolaParameters();
  const double top = 0.10, halfX = 0.5 * robot.foot.length + 0.03;
  for (double stepHeight : {0.03, 0.06}) {
    for (bool down : {true, false}) {
      // The stone under the start (down) or under the right foot's target at x = 0.5 (up).
      const double stoneX = down ? 0.0 : 0.5;
      Scenario s = testing::straightWalk({{Side::kRight, {0.5, -0.1, down ? 0.0 : top}}});
      s.stepHeight = stepHeight;
      if (down) s.startLeft.position.z() = s.startRight.position.z() = top;
      TerrainBox stone;
      stone.center = {stoneX, down ? 0.0 : -0.1, 0.5 * top}, stone.size = {2.0 * halfX, down ? 0.5 : 0.22, top};
      s.terrain = {stone};
      const FootMotion m = planFootMotion(s, robot);
      double lowest = 1e9;
      for (double t = m.phases[1].start; t < m.phases[1].end; t += 0.001) {
        double low = 1e9;
        int over = 0;
        for (double u : {-0.5, 0.5}) {
          for (double v : {-0.5, 0.5}) {
            const Eigen::Vector3d corner =
                m.right.position(t) +
                m.right.orientation(t) * Eigen::Vector3d(u * robot.foot.length, v * robot.foot.width, 0.0);
            over += std::abs(corner.x() - stoneX) <= halfX;
            low = std::min(low, corner.z());
          }
        }
        if (over > 0 && over < 4) lowest = std::min(lowest, low - top);
      }
      EXPECT_GE(lowest, 0.01) << (down ? "down" : "up") << ", step height " << stepHeight << " [m above the top]";
      EXPECT_LT(lowest, 1.0) << "the sole passes the edge";
    }
  }
}

TEST(PlanFootMotion, ToeOffTurnsTheHeelAboutTheToeJoint) {
  // One 0.7 m step: phi_T,max = 0.141 rad; at lift-off the toe joint must be where it started.
  const RobotParameters robot = lolaParameters();
  const Scenario s = testing::straightWalk({{Side::kRight, Eigen::Vector3d(0.7, -0.1, 0.0)}});
  const FootMotion m = planFootMotion(s, robot);
  const double tLiftOff = 0.2 + Scenario{}.initialDoubleSupport,
               pitch = m.right.phi_F.evaluate(tLiftOff) - m.right.phi_T.evaluate(tLiftOff);
  EXPECT_NEAR(pitch, toeAngleForStepLength(0.7, robot.foot.length), 1e-12);
  // Toe joint in the foot frame: 0.058 m ahead of the reference point, 0.02 m above the sole.
  const Eigen::Vector3d jointOffset(robot.foot.heelLength - 0.5 * robot.foot.length, 0.0, robot.leg.l[0]);
  const Eigen::Vector3d joint = m.right.position(tLiftOff) + m.right.orientation(tLiftOff) * jointOffset;
  EXPECT_NEAR((joint - (s.startRight.position + jointOffset)).norm(), 0.0, 1e-12);
  EXPECT_GT(m.right.z.evaluate(tLiftOff), 0.005) << "the heel is up";
}

}  // namespace
}  // namespace wpg::planner
