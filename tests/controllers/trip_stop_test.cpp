// The stop at a blocked swing foot (controllers/trip_stop.h) on synthetic samples and readings:
// its detection, and its reference checked against its defining equations (the LIPM's capture
// point, the foot's legs, continuity), by finite differences.
#include "wpg/controllers/trip_stop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wpg/error.h"

namespace wpg::controllers {
namespace {

constexpr double kG = 9.81, kDt = 0.001;

/// Single support on the left foot, the right one mid-swing at 2 m/s, pitched and turned by 0.1 rad.
planner::PatternSample walking() {
  planner::PatternSample s;
  s.t = 2.0;
  s.left.motion = {Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  s.left.inContact = true;
  s.right.motion = {Eigen::Vector3d(0.3, -0.1, 0.04), Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d::Zero()};
  s.right.orientation =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY());
  s.right.phi_T = 0.1;
  s.com.position = {0.05, 0.04, 0.9};
  s.com.velocity = {0.4, -0.1, 0.0};
  s.rmt = s.com;
  s.zmp = {0.02, 0.08, 0.0};
  s.doubleSupport = false;
  s.stance = planner::Side::kLeft;
  return s;
}

planner::FootSample foothold() {
  planner::FootSample f;
  f.motion.position = {0.6, -0.1, 0.0};
  f.orientation = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ());
  f.inContact = true;
  return f;
}

EstimatedState pushed(const Eigen::Vector3d& force) {
  EstimatedState state;
  state.feet[1].wrench.force = force;
  return state;
}

TripParameters parameters() {
  TripParameters p;  // the defaults, spelled out: the test's numbers depend on them
  p.minSpeed = 1.0, p.force = 200.0, p.time = 0.003, p.retreat = 0.03, p.lift = 0.16;
  p.liftTime = 0.15, p.overTime = 0.25, p.lowerSpeed = 0.25, p.shiftTime = 2.0;
  return p;
}

/// Tripped at t = 2.0 s by (-300, 0, 20) N, the right foot's planned position then (0.3, -0.1, 0.04).
TripStop tripped() {
  TripStop stop(parameters(), kG);
  for (int k = 0; k < 3; ++k) stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt);
  stop.begin(walking(), foothold());
  return stop;
}

TEST(TripStop, DetectsAFootRunIntoAnObstacleAfterItsTime) {
  TripStop stop(parameters(), kG);
  EXPECT_FALSE(stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt));
  EXPECT_FALSE(stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt));
  EXPECT_TRUE(stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt)) << "after 3 ms";
  EXPECT_EQ(stop.blockedFoot(), 1);
  EXPECT_FALSE(stop.stopped()) << "until begin()";
  EXPECT_THROW(TripStop(parameters(), kG).begin(walking(), foothold()), InvalidArgumentError) << "nothing blocked";
}

TEST(TripStop, IgnoresALandingAForceAlongTheMotionAndASlowFoot) {
  TripStop stop(parameters(), kG);
  planner::PatternSample slow = walking(), standing = walking();
  slow.right.motion.velocity.x() = 0.9;  // below minSpeed: landing
  standing.right.inContact = true;       // both feet on the ground
  for (int k = 0; k < 10; ++k) {
    EXPECT_FALSE(stop.detect(walking(), pushed({-300.0, 0.0, 400.0}), kDt)) << "loaded more than pushed back";
    EXPECT_FALSE(stop.detect(walking(), pushed({300.0, 0.0, 20.0}), kDt)) << "pushed along its motion";
    EXPECT_FALSE(stop.detect(walking(), pushed({-190.0, 0.0, 20.0}), kDt)) << "below force";
    EXPECT_FALSE(stop.detect(slow, pushed({-300.0, 0.0, 20.0}), kDt)) << "slow";
    EXPECT_FALSE(stop.detect(standing, pushed({-300.0, 0.0, 20.0}), kDt)) << "no swing foot";
  }
  // Two blocked ticks, one free: the count starts again.
  stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt);
  stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt);
  EXPECT_FALSE(stop.detect(walking(), pushed({0.0, 0.0, 20.0}), kDt));
  EXPECT_FALSE(stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt));
  EXPECT_FALSE(stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt));
  EXPECT_TRUE(stop.detect(walking(), pushed({-300.0, 0.0, 20.0}), kDt));
}

// c(tau) = c_s + v_s / w (1 - e^{-w tau}) with w = sqrt(g / 0.9 m): continuous at the trip, its
// ZMP p = c - c''/w^2 on the capture point xi = c_s + v_s / w while the foot is in the air.
TEST(TripStop, TheCoMStopsOnItsCapturePoint) {
  const TripStop stop = tripped();
  ASSERT_TRUE(stop.trip().has_value());
  EXPECT_EQ(stop.trip()->t, 2.0);
  const double w = std::sqrt(kG / 0.9);
  const Eigen::Vector2d c0(0.05, 0.04), v0(0.4, -0.1), xi = c0 + v0 / w;
  const planner::PatternSample at = stop.sample(2.0);
  EXPECT_LT((at.com.position.head<2>() - c0).norm(), 1e-12) << "m";
  EXPECT_LT((at.com.velocity.head<2>() - v0).norm(), 1e-12) << "m/s";
  for (double tau = 0.0; tau < 0.4; tau += 0.05) {
    const planner::PatternSample s = stop.sample(2.0 + tau);
    const Eigen::Vector2d c = s.com.position.head<2>(), a = s.com.acceleration.head<2>();
    EXPECT_LT((c - (c0 + v0 / w * (1.0 - std::exp(-w * tau)))).norm(), 1e-12) << "m at " << tau;
    EXPECT_LT((s.zmp.head<2>() - xi).norm(), 1e-12) << "m: the ZMP on the capture point at " << tau;
    EXPECT_LT((s.zmp.head<2>() - (c - a / (w * w))).norm(), 1e-9) << "m: the LIPM's ZMP at " << tau;
    const double h = 1e-6;  // central differences: the velocity stated is the position's derivative
    const Eigen::Vector2d d =
        (stop.sample(2.1 + tau + h).com.position.head<2>() - stop.sample(2.1 + tau - h).com.position.head<2>()) /
        (2 * h);
    EXPECT_LT((d - stop.sample(2.1 + tau).com.velocity.head<2>()).norm(), 1e-6) << "m/s at " << 0.1 + tau;
    EXPECT_EQ(s.com.position.z(), 0.9) << "the height held";
    EXPECT_FALSE(s.doubleSupport);
    EXPECT_EQ(leftLoadShare(s), 1.0) << "on the stance foot";
  }
}

// Back along the force by `retreat` and up to `lift` in liftTime, flat at the foothold's yaw; over
// the foothold in overTime; down at lowerSpeed; in contact once on the foothold's height.
TEST(TripStop, TheFootBacksOffRisesAndComesDownOntoItsFoothold) {
  const TripStop stop = tripped();
  const TripParameters p = parameters();
  auto foot = [&](double tau) { return stop.sample(2.0 + tau).right; };
  EXPECT_LT((foot(0.0).motion.position - Eigen::Vector3d(0.3, -0.1, 0.04)).norm(), 1e-12) << "m: where it touched";
  EXPECT_LT((foot(p.liftTime).motion.position - Eigen::Vector3d(0.27, -0.1, 0.16)).norm(), 1e-12) << "m";
  EXPECT_LT(foot(p.liftTime).orientation.angularDistance(foothold().orientation), 1e-9) << "rad: flat at its yaw";
  EXPECT_EQ(foot(p.liftTime).phi_T, 0.0);
  const double over = p.liftTime + p.overTime;
  EXPECT_LT((foot(over).motion.position - Eigen::Vector3d(0.6, -0.1, 0.16)).norm(), 1e-12) << "m: over its foothold";
  // Down at 0.25 m/s after the 50 ms ramp: on the floor 0.64 + 0.025 s later.
  const double down = over + 0.025 + 0.16 / p.lowerSpeed;
  EXPECT_NEAR((foot(over + 0.3).motion.position.z() - foot(over + 0.2).motion.position.z()) / 0.1, -p.lowerSpeed,
              1e-12);
  EXPECT_FALSE(foot(down - 0.002).inContact);
  EXPECT_TRUE(foot(down + 0.002).inContact);
  EXPECT_NEAR(foot(down + 0.5).motion.position.z(), 0.0, 1e-12) << "m";
  for (double tau = 0.0; tau < down + 0.5; tau += 0.01) {  // velocity: the position's derivative (1e-4 m/s)
    const double h = 1e-6;
    const Eigen::Vector3d d = (foot(tau + h).motion.position - foot(tau - h).motion.position) / (2.0 * h);
    if (std::abs(tau - down) > 0.005) {
      EXPECT_LT((d - foot(tau).motion.velocity).norm(), 1e-4) << "m/s at " << tau;
    }
  }
}

// A top higher than planned: the foot in contact on its way down stays at its estimated sole
// height; the CoM and ZMP then move to the middle of the feet, the load share from the stance
// foot's 1 to 1/2, the ZMP still the LIPM's.
TEST(TripStop, AFootThatFindsATopStaysThereAndTheRobotStandsBetweenTheFeet) {
  TripStop stop = tripped();
  const TripParameters p = parameters();
  EstimatedState found;
  found.feet[0].sole = {0.0, 0.1, 0.0};
  found.feet[1].sole = {0.6, -0.1, 0.125};
  const double t = 2.0 + p.liftTime + p.overTime + 0.2;
  stop.update(t - kDt, EstimatedState(), 0.0);  // not in contact yet
  EXPECT_FALSE(stop.sample(t - kDt).right.inContact);
  found.feet[1].contact = true;
  stop.update(t, found, 0.0);
  const planner::PatternSample s = stop.sample(t);
  EXPECT_TRUE(s.right.inContact && s.doubleSupport);
  EXPECT_NEAR(stop.sample(t + 1.0).right.motion.position.z(), 0.125, 1e-12) << "m: stays on the top";
  EXPECT_NEAR(leftLoadShare(s), 1.0, 1e-12) << "continuous";
  const planner::PatternSample end = stop.sample(t + p.shiftTime + 0.01);
  EXPECT_NEAR(leftLoadShare(end), 0.5, 1e-12);
  EXPECT_LT((end.com.position.head<2>() - Eigen::Vector2d(0.3, 0.0)).norm(), 0.002) << "m: the middle of the feet";
  EXPECT_LT(stop.sample(t + 10.0).com.velocity.norm(), 1e-6) << "m/s: at rest";
  const double w = std::sqrt(kG / 0.9);
  for (double tau = 0.0; tau < p.shiftTime; tau += 0.1) {
    const planner::PatternSample x = stop.sample(t + tau);
    EXPECT_LT((x.zmp.head<2>() - (x.com.position.head<2>() - x.com.acceleration.head<2>() / (w * w))).norm(), 1e-9)
        << "m at " << tau;
  }
}

TEST(TripStop, RejectsParametersOutOfRange) {
  TripParameters p = parameters();
  p.lowerSpeed = 0.0;
  EXPECT_THROW(TripStop(p, kG), InvalidArgumentError);
  EXPECT_THROW(TripStop(parameters(), 0.0), InvalidArgumentError);
  EXPECT_THROW(TripStop(parameters(), kG).sample(0.0), InvalidArgumentError) << "not stopped";
}

}  // namespace
}  // namespace wpg::controllers
