// The stabiliser's control laws one by one, on synthetic readings: each does what its equation
// in control_laws.h says (gains from StabilizerParameters' defaults unless set here).
#include "wpg/controllers/control_laws.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wpg/controllers/leaky_integrator.h"
#include "wpg/controllers/stabilizer.h"
#include "wpg/controllers/walking_controller.h"

namespace wpg::controllers {
namespace {

constexpr double kG = 9.81;

// The first-order filter's gain: n steps of x += a (u - x) from 0 reach u (1 - (1 - a)^n), which
// for a = dt / T tends to u (1 - e^{-t/T}) (within 1 % of u at t = T, 1 ms steps); a step longer
// than T, or T = 0, takes u at once.
TEST(FilterGain, IsTheFirstOrderFiltersStepAndNoFilterAtZero) {
  const double dt = 0.001, T = 0.02;
  double x = 0.0;
  for (int k = 0; k < 20; ++k) x += filterGain(dt, T) * (1.0 - x);
  EXPECT_NEAR(x, 1.0 - std::exp(-1.0), 0.01);
  EXPECT_EQ(filterGain(0.05, T), 1.0);
  EXPECT_EQ(filterGain(dt, 0.0), 1.0);
}

TEST(LeakyIntegrator, DecaysWithItsTimeConstantAndStaysBounded) {
  LeakyIntegrator<double> x(0.5, 1.0, 0.0);
  x.set(0.8);
  const double dt = 1e-4;
  for (int k = 0; k < 5000; ++k) x.add(0.0, dt);  // 0.5 s = one time constant
  EXPECT_NEAR(x.value(), 0.8 * std::exp(-1.0), 1e-4) << "explicit Euler at dt = T / 5000";
  for (int k = 0; k < 100000; ++k) x.add(10.0, dt);  // steady state u T = 5, bounded by 1
  EXPECT_DOUBLE_EQ(x.value(), 1.0);
  LeakyIntegrator<Eigen::Vector2d> v(1.0, 0.1, Eigen::Vector2d::Zero());
  v.add(Eigen::Vector2d(30.0, 40.0), 1.0);
  EXPECT_NEAR(v.value().norm(), 0.1, 1e-15) << "vector bound on the norm";
  EXPECT_NEAR(v.value().x() / v.value().y(), 0.75, 1e-12) << "direction kept";
}

TEST(TorsoInclination, AKnownTiltGivesTheDocumentedZmpShift) {
  StabilizerParameters k;
  k.torsoTiltGain = 0.1;
  k.torsoRateGain = 0.01;
  const Eigen::Quaterniond upright = Eigen::Quaterniond::Identity();
  // 0.05 rad forward (about +y): the ZMP moves 5 mm forward.
  const Eigen::Quaterniond forward(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  Eigen::Vector2d dp = torsoInclinationZmpShift(forward, upright, Eigen::Vector3d::Zero(), k);
  EXPECT_NEAR(dp.x(), 0.1 * 0.05, 1e-12);
  EXPECT_NEAR(dp.y(), 0.0, 1e-12);
  // 0.02 rad about +x leans to -y: the ZMP moves 2 mm to -y; a roll rate of 0.5 rad/s 5 mm more.
  const Eigen::Quaterniond left(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()));
  dp = torsoInclinationZmpShift(left, upright, Eigen::Vector3d(0.5, 0.0, 0.0), k);
  EXPECT_NEAR(dp.y(), -(0.1 * 0.02 + 0.01 * 0.5), 1e-12);
  // Measured against the planned orientation, not against upright.
  EXPECT_NEAR(torsoInclinationZmpShift(forward, forward, Eigen::Vector3d::Zero(), k).norm(), 0.0, 1e-12);
  // Bounded.
  const Eigen::Quaterniond far(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(torsoInclinationZmpShift(far, upright, Eigen::Vector3d::Zero(), k).norm(), k.maxZmpShift, 1e-12);
}

planner::PatternSample doubleSupport(const Eigen::Vector2d& zmp) {
  planner::PatternSample s;
  s.doubleSupport = true;
  s.left.motion.position = {0.0, 0.1, 0.0};
  s.right.motion.position = {0.0, -0.1, 0.0};
  s.zmp = {zmp.x(), zmp.y(), 0.0};
  return s;
}

TEST(ZmpDistribution, SplitsByThePlannedZmpAndClampsToTheSoles) {
  planner::FootGeometry foot;
  foot.length = 0.276;
  foot.width = 0.16;
  const std::array<Eigen::Vector2d, 2> none = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  ZmpDistribution d = distributeZmp(doubleSupport({0.02, 0.0}), none, Eigen::Vector2d::Zero(), foot);
  EXPECT_NEAR(d.leftShare, 0.5, 1e-12);
  // Each foot's CoP: the point of its sole closest to the ZMP (inner edges at y = +-0.02).
  EXPECT_NEAR((d.cop[0] - Eigen::Vector2d(0.02, 0.02)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.cop[1] - Eigen::Vector2d(0.02, -0.02)).norm(), 0.0, 1e-12);
  d = distributeZmp(doubleSupport({0.0, 0.05}), none, Eigen::Vector2d::Zero(), foot);
  EXPECT_NEAR(d.leftShare, 0.75, 1e-12);
  // A foot 2 cm short moves its CoP, and the desired ZMP by its share.
  const std::array<Eigen::Vector2d, 2> shortLeft = {Eigen::Vector2d(-0.02, 0.0), Eigen::Vector2d::Zero()};
  d = distributeZmp(doubleSupport({0.0, 0.05}), shortLeft, Eigen::Vector2d(0.003, 0.0), foot);
  EXPECT_NEAR(d.zmp.x(), 0.003 - 0.75 * 0.02, 1e-12);
  EXPECT_NEAR(d.cop[0].x(), 0.003 - 0.02, 1e-12);
  // Single support on the right: all on the right.
  planner::PatternSample ss = doubleSupport({0.0, -0.1});
  ss.doubleSupport = false;
  ss.stance = planner::Side::kRight;
  EXPECT_EQ(distributeZmp(ss, none, Eigen::Vector2d::Zero(), foot).leftShare, 0.0);
}

TEST(FootAdmittance, TurnsTheFootByTheTorqueErrorAndLeaksBack) {
  StabilizerParameters k;
  FootAdmittance a(k);
  Wrench w;
  w.point = {0.0, 0.0, 0.1};
  w.force = {0.0, 0.0, 500.0};
  // The force acting at the desired CoP: no torque error, no rotation.
  const Eigen::Vector2d cop(0.01, -0.02);
  w.torque = Eigen::Vector3d(cop.x(), cop.y(), -0.1).cross(w.force);
  EXPECT_NEAR(a.update(w, cop, 0.0, true, 0.001).norm(), 0.0, 1e-15);
  // 10 N m too much about y for 1 ms: the foot pitches by K_a * 10 * 1 ms.
  w.torque.y() += 10.0;
  const double pitch = a.update(w, cop, 0.0, true, 0.001).y();
  EXPECT_NEAR(pitch, k.admittance * 10.0 * 0.001, 1e-12);
  // Unloaded: it only leaks back, with T_a.
  for (int i = 0; i < 500; ++i) a.update(w, cop, 0.0, false, 0.001);
  EXPECT_NEAR(a.update(w, cop, 0.0, false, 0.0).y(), pitch * std::exp(-0.5 / k.admittanceLeak), 1e-3 * pitch);
}

TEST(ForceDifference, RaisesTheOverloadedFoot) {
  StabilizerParameters k;
  ForceDifferenceControl c(k);
  EXPECT_NEAR(c.update(300.0, 300.0, 0.5, true, 0.001), 0.0, 1e-15) << "as distributed";
  // Left carries 100 N more than its half: dz = K_f * 100 N * dt > 0 (left up).
  EXPECT_NEAR(c.update(350.0, 250.0, 0.5, true, 0.001), k.forceGain * 100.0 * 0.001, 1e-15);
  // Steady state K_f T_f (f_l - f_r): half the bound for that force difference ...
  const double half = 0.5 * k.maxHeightShift / (k.forceGain * k.forceLeak);
  for (int i = 0; i < 10000; ++i) c.update(half, 0.0, 0.5, true, 0.001);
  EXPECT_NEAR(c.update(half, 0.0, 0.5, true, 0.0), 0.5 * k.maxHeightShift, 1e-6);
  // ... and the bound for four times that.
  for (int i = 0; i < 10000; ++i) c.update(4.0 * half, 0.0, 0.5, true, 0.001);
  EXPECT_NEAR(c.update(4.0 * half, 0.0, 0.5, true, 0.0), k.maxHeightShift, 1e-15) << "bounded";
}

TEST(ComZmpFeedback, MovesTheCoMTargetAheadOfALaggingCoMAndAZmpAhead) {
  StabilizerParameters k;
  ComZmpFeedback c(k);
  // CoM 1 cm behind its target: the target moves forward at K_com * 1 cm.
  Eigen::Vector2d s = c.update({0.01, 0.0}, {0.0, 0.0}, std::nullopt, {0.0, 0.0}, 0.001);
  EXPECT_NEAR(s.x(), k.comGain * 0.01 * 0.001, 1e-15);
  ComZmpFeedback z(k);
  // Measured ZMP 2 cm ahead of the desired one: forward at K_zmp * 2 cm.
  s = z.update({0.0, 0.0}, {0.0, 0.0}, Eigen::Vector2d(0.02, 0.0), {0.0, 0.0}, 0.001);
  EXPECT_NEAR(s.x(), k.zmpGain * 0.02 * 0.001, 1e-15);
  EXPECT_GT(k.comGain, k.zmpGain) << "stable only for K_com > K_zmp";
}

TEST(Landing, AnEarlyLoadedSwingFootGivesWayUpwards) {
  StabilizerParameters k;
  LandingControl l(k);
  EXPECT_EQ(l.update(20.0, false, 0.001), 0.0) << "below minLoad";
  EXPECT_NEAR(l.update(200.0, false, 0.001), k.landingGain * 200.0 * 0.001, 1e-15);
  const double lifted = l.update(200.0, false, 0.001);
  EXPECT_LT(l.update(200.0, true, 0.001), lifted) << "planned down: it leaks back";
  for (int i = 0; i < 10000; ++i) l.update(0.0, true, 0.001);
  EXPECT_GE(l.update(0.0, true, 0.001), 0.0) << "never below the plan";
}

// A planned swing: lift-off at t = 0, apex 5 cm at 0.4 s, touchdown at 0.8 s (z = 0), the height a
// smooth bump z = 0.05 sin^2(pi t / 0.8); then stance. Returns z and its rate at t.
std::pair<double, double> plannedSwing(double t) {
  if (t <= 0.0 || t >= 0.8) return {0.0, 0.0};
  const double s = std::sin(M_PI * t / 0.8);
  return {0.05 * s * s, 0.05 * 2.0 * s * std::cos(M_PI * t / 0.8) * M_PI / 0.8};
}

// Runs TouchdownControl along the planned swing from t0 to t1 [s] with the contact given by
// `contact(t, targetZ)`; returns the foot's target height z_plan + dz at t1.
template <class Contact>
double runTouchdown(TouchdownControl& c, double t0, double t1, Contact contact) {
  constexpr double dt = 0.001;
  double target = 0.0;
  for (double t = t0; t < t1 - 1e-12; t += dt) {
    const auto [z, zdot] = plannedSwing(t);
    const bool planned = t <= 0.0 || t >= 0.8;
    const bool touching = contact(t, target);
    target = z + c.update(t, z, zdot, planned, touching, touching, target, dt);  // the foot at its target
  }
  return target;
}

TEST(TouchdownControl, AnEarlyFootStopsWhereItTouchesAndTakesTheLoadThere) {
  StabilizerParameters k;
  TouchdownControl c(k);
  // The ground is 2 cm higher than planned: the foot touches when its target reaches 2 cm.
  auto ground = [](double t, double target) { return t > 0.05 && target <= 0.02 + 1e-12; };
  const double atTouch = runTouchdown(c, -0.1, 0.8, ground);
  EXPECT_NEAR(atTouch, 0.02, 2e-4) << "m: stopped at the ground (one tick of descent)";
  EXPECT_NEAR(c.offset(), 0.02, 2e-4) << "m: dz at the planned touchdown";
  const double stance = runTouchdown(c, 0.8, 1.5, ground);
  EXPECT_NEAR(stance, 0.02, 2e-4) << "m: the stance keeps the ground's height";
}

// A foot that trails its target (a first-order lag of 50 ms: in the swing's descent it is several
// mm above it) touches ground 2 cm higher than planned: the target moves up to the foot at once and
// stays there (within 0.2 mm, one tick of descent), where the stop alone left it below the ground.
TEST(TouchdownControl, AnEarlyFootThatLagsItsTargetIsHeldWhereItIsNotWhereItsTargetWas) {
  StabilizerParameters k;
  TouchdownControl c(k);
  constexpr double dt = 0.001, lag = 0.05, ground = 0.02;
  double target = 0.0, foot = 0.0, belowAtTouch = 0.0;
  bool touched = false;
  for (double t = -0.1; t < 1.2; t += dt) {
    const auto [z, zdot] = plannedSwing(t);
    const bool touching = t > 0.05 && foot <= ground + 1e-4;  // a switch's 0.1 mm of travel
    if (touching && !touched) belowAtTouch = foot - target;
    touched = touched || touching;
    target = z + c.update(t, z, zdot, t <= 0.0 || t >= 0.8, touching, touching, foot, dt);
    foot = std::max(ground, foot + dt / lag * (target - foot));
  }
  EXPECT_GT(belowAtTouch, 0.002) << "m: the target was below the foot when it touched";
  EXPECT_NEAR(target, ground, 2e-4) << "m: the target where the foot stands";
}

/// The stabiliser after one tick of 1 ms in which the left swing foot, planned 10 mm above the
/// floor and descending at 0.2 m/s, touches 25 mm up (a box), the right foot standing on the
/// floor as planned; the whole estimate `shift` [m] higher than the truth (the leg odometry's
/// height drifts on a long walk). Returns the left foot's touchdown offset [m].
double earlyTouchOffset(double shift) {
  planner::RobotParameters robot;
  robot.foot.length = 0.22, robot.foot.width = 0.1;
  Stabilizer stabilizer(robot, StabilizerParameters{}, kG);
  planner::PatternSample p;
  p.t = 1.0, p.doubleSupport = false, p.stance = planner::Side::kRight;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  p.left.motion = {Eigen::Vector3d(0.3, 0.1, 0.010), Eigen::Vector3d(0.0, 0.0, -0.2), zero};
  p.right.motion = {Eigen::Vector3d(0.0, -0.1, 0.0), zero, zero};
  p.right.inContact = true;
  p.com = {Eigen::Vector3d(0.05, -0.08, 1.0), zero, zero};
  p.rmt = p.com;
  p.zmp = Eigen::Vector3d(0.0, -0.1, 0.0);
  EstimatedState x;
  const Eigen::Vector3d up(0.0, 0.0, shift);
  x.com = p.com.position + up;
  x.basePosition = Eigen::Vector3d(0.05, -0.08, 0.9) + up;
  FootState& left = x.feet[0];
  left.sole = Eigen::Vector3d(0.3, 0.1, 0.025) + up;
  left.switches[0] = true, left.contact = true;
  left.wrench.force.z() = 100.0, left.wrench.point = left.sole;
  FootState& right = x.feet[1];
  right.sole = p.right.motion.position + up;
  right.switches = {true, true, true, true}, right.contact = true;
  right.wrench.force.z() = 800.0, right.wrench.point = right.sole;
  IkTargets targets;
  targets.leftFoot.position = p.left.motion.position, targets.rightFoot.position = p.right.motion.position;
  targets.com = p.com.position;
  stabilizer.update(p, x, 1e-3, targets);
  return stabilizer.touchdownOffset(0);
}

// An early touch lifts the swing foot's target to where the foot is, measured from the standing
// foot: 25 - 10 mm, plus the 0.2 mm the descent would have gone on in the tick; the same when the
// estimate's height is 50 mm off (measured from the estimate's own height, as before, the 200-step
// walk's odometry sank 115 mm and the walk fell at 132 s).
TEST(Stabilizer, AnEarlyTouchIsMeasuredFromTheStandingFootNotFromTheEstimatesHeight) {
  const double here = earlyTouchOffset(0.0);
  EXPECT_NEAR(here, 0.015 + 0.2e-3, 1e-9);
  EXPECT_NEAR(earlyTouchOffset(0.05), here, 1e-12);
  EXPECT_NEAR(earlyTouchOffset(-0.05), here, 1e-12);
}

/// The stabiliser's targets after 0.1 s of double support (ticks of 1 ms) on two feet pushed
/// backwards and sideways (fx -40 N, fy 15 N of 400 N each, F/T sensors 50 mm above the soles),
/// the CoM estimate 10 mm behind the plan; the whole estimate `shift` [m] higher than the truth.
IkTargets standingTargets(double shift) {
  planner::RobotParameters robot;
  robot.foot.length = 0.22, robot.foot.width = 0.1;
  Stabilizer stabilizer(robot, StabilizerParameters{}, kG);
  planner::PatternSample p;
  p.t = 1.0, p.doubleSupport = true, p.stance = planner::Side::kRight;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  p.left.motion = {Eigen::Vector3d(0.0, 0.1, 0.0), zero, zero};
  p.right.motion = {Eigen::Vector3d(0.0, -0.1, 0.0), zero, zero};
  p.left.inContact = p.right.inContact = true;
  p.com = {Eigen::Vector3d(0.0, 0.0, 1.0), zero, zero};
  p.rmt = p.com;
  p.zmp = zero;
  EstimatedState x;
  const Eigen::Vector3d up(0.0, 0.0, shift);
  x.com = Eigen::Vector3d(-0.01, 0.0, 1.0) + up;
  x.basePosition = Eigen::Vector3d(-0.01, 0.0, 0.9) + up;
  for (int f = 0; f < 2; ++f) {
    FootState& foot = x.feet[f];
    foot.sole = (f == 0 ? p.left : p.right).motion.position + up;
    foot.switches = {true, true, true, true}, foot.contact = true;
    foot.wrench.force = Eigen::Vector3d(-40.0, 15.0, 400.0);
    foot.wrench.point = foot.sole + Eigen::Vector3d(0.0, 0.0, 0.05);
    foot.wrench.torque = Eigen::Vector3d(3.0, -5.0, 0.0);
  }
  IkTargets targets;
  for (int k = 0; k < 100; ++k) {
    targets = plannedTargets(p, false);
    stabilizer.update(p, x, 1e-3, targets);
  }
  return targets;
}

// Every law that needs a height takes it from the estimated soles, in the estimate's own frame:
// the targets do not move when the whole estimate is 50 mm off (the leg odometry's height drifts
// by tens of centimetres on a long walk with a tilted IMU). Before, the feet's admittance took its
// lever arm, and the ZMP its plane, from the plan's heights.
TEST(Stabilizer, ItsTargetsDoNotSeeTheEstimatesHeight) {
  const IkTargets here = standingTargets(0.0);
  ASSERT_GT(here.leftFoot.orientation.angularDistance(Eigen::Quaterniond::Identity()), 1e-4)
      << "rad: the admittance acts";
  for (const double shift : {0.05, -0.05}) {
    const IkTargets off = standingTargets(shift);
    EXPECT_LT((off.com - here.com).norm(), 1e-12) << "m, shift " << shift;
    EXPECT_LT(off.leftFoot.orientation.angularDistance(here.leftFoot.orientation), 1e-12) << "rad, shift " << shift;
    EXPECT_LT(off.rightFoot.orientation.angularDistance(here.rightFoot.orientation), 1e-12) << "rad, shift " << shift;
    EXPECT_LT((off.leftFoot.position - here.leftFoot.position).norm(), 1e-12) << "m, shift " << shift;
    EXPECT_LT((off.rightFoot.position - here.rightFoot.position).norm(), 1e-12) << "m, shift " << shift;
  }
}

// Early contact's touching: a switch and the F/T; while the plan moves the foot faster than
// edgeContactSpeed horizontally, the F/T alone; never without load.
TEST(TouchingEarly, ASwitchAndTheLoadOrWhileFastTheLoadAlone) {
  StabilizerParameters k;
  k.minLoad = 50.0;
  k.edgeContactSpeed = 0.5;
  FootState loaded;
  loaded.wrench.force.z() = 80.0;
  FootState switched = loaded;
  switched.switches[2] = true;
  FootState light = switched;
  light.wrench.force.z() = 40.0;
  EXPECT_TRUE(touchingEarly(switched, 0.0, k)) << "a switch and the load";
  EXPECT_FALSE(touchingEarly(loaded, 0.4, k)) << "slow: no switch, not touching";
  EXPECT_TRUE(touchingEarly(loaded, 0.6, k)) << "fast: the load alone";
  EXPECT_FALSE(touchingEarly(light, 0.6, k)) << "below minLoad";
  k.edgeContactSpeed = 0.0;
  EXPECT_FALSE(touchingEarly(loaded, 5.0, k)) << "0: a switch always";
  EXPECT_TRUE(touchingEarly(switched, 5.0, k));
}

TEST(TouchdownControl, ALateFootGoesOnDownAtThePlannedSpeedToItsBound) {
  StabilizerParameters k;
  TouchdownControl c(k);
  auto none = [](double, double) { return false; };
  runTouchdown(c, -0.1, 0.8, [](double t, double) { return t <= 0.0; });  // leaves the ground, lands late
  EXPECT_NEAR(c.offset(), 0.0, 1e-12) << "m: nothing while the plan is in the air";
  const double v = 0.05 / 0.4;  // apex 5 cm at 0.4 s, touchdown 0.8 s: mean descent 0.125 m/s
  runTouchdown(c, 0.8, 0.9, none);
  EXPECT_NEAR(c.offset(), -v * 0.1, 2e-4) << "m after 0.1 s late";
  runTouchdown(c, 0.9, 2.0, none);
  EXPECT_NEAR(c.offset(), -k.lateContactDepth, 1e-12) << "m: the bound";

  TouchdownControl d(k);
  runTouchdown(d, -0.1, 0.8, [](double t, double) { return t <= 0.0; });
  // The ground 1 cm lower than planned: found on the way down, and kept.
  runTouchdown(d, 0.8, 1.5, [](double, double target) { return target <= -0.01; });
  EXPECT_NEAR(d.offset(), -0.01, v * 0.001 + 1e-9) << "m";
}

TEST(TouchdownControl, TheOffsetReturnsToThePlanInTheNextSwingsDescentOrStays) {
  StabilizerParameters k;
  k.touchdownRelease = 0.1;
  TouchdownControl c(k);
  runTouchdown(c, -0.1, 1.0, [](double t, double target) { return t > 0.05 && target <= 0.02 + 1e-12; });
  ASSERT_NEAR(c.offset(), 0.02, 2e-4);
  // The next swing, lift-off at t = 1.0 (the same shape shifted by 1 s), no ground in the way.
  constexpr double dt = 0.001;
  double atApex = 0.0;
  for (double t = 1.0 + dt; t < 1.8; t += dt) {
    const auto [z, zdot] = plannedSwing(t - 1.0);
    c.update(t, z, zdot, false, false, false, z, dt);
    if (std::abs(t - 1.4) < 0.5 * dt) atApex = c.offset();
  }
  EXPECT_NEAR(atApex, 0.02, 2e-4) << "m: kept while the foot rises";
  EXPECT_LT(std::abs(c.offset()), 0.02 * std::exp(-0.3 / k.touchdownRelease)) << "m: released on the way down";

  k.touchdownRelease = 0.0;  // 0: kept until the next contact
  TouchdownControl kept(k);
  runTouchdown(kept, -0.1, 1.0, [](double t, double target) { return t > 0.05 && target <= 0.02 + 1e-12; });
  for (double t = 1.0 + dt; t < 1.8; t += dt) {
    const auto [z, zdot] = plannedSwing(t - 1.0);
    kept.update(t, z, zdot, false, false, false, z, dt);
  }
  EXPECT_NEAR(kept.offset(), 0.02, 2e-4) << "m";
}

// The anchor is the first-order filter of the load-weighted offsets, position and yaw: after 10
// time constants within 1e-4 of its input (e^-10 = 4.5e-5); a swing foot lets go of both. (The
// load-weighted yaw for the feet; each foot's own: the next test.)
TEST(PlanAnchor, FollowsTheLoadedFeetAndASwingFootLetsGo) {
  StabilizerParameters k;
  k.anchorOwnYaw = false;
  k.swingAimStanceYaw = false;  // at its foothold in the world
  PlanAnchor a(k);
  const std::array<Eigen::Vector2d, 2> planned = {Eigen::Vector2d(0.3, 0.1), Eigen::Vector2d(0.0, -0.1)};
  const std::array<Eigen::Vector2d, 2> offset = {Eigen::Vector2d(0.02, 0.0), Eigen::Vector2d(0.02, 0.0)};
  const std::array<double, 2> yaw = {0.01, 0.03};  // rad: the right foot has twisted more
  for (int i = 0; i < 3000; ++i) a.update(offset, yaw, 0.5, true, {true, true}, planned, 0.001);  // 10 T
  EXPECT_NEAR(a.offset().x(), 0.02, 1e-6);
  EXPECT_NEAR(a.yaw(), 0.02, 1e-4 * 0.02) << "rad: the mean of the two, equally loaded";
  const double before = a.yaw();
  for (int i = 0; i < 2000; ++i) a.update(offset, yaw, 1.0, true, {true, false}, planned, 0.001);
  EXPECT_NEAR(a.foot(0).x(), 0.02, 1e-6) << "stance foot keeps the anchor";
  EXPECT_NEAR(a.foot(1).x(), 0.0, 1e-6) << "swing foot let go";
  // rad: towards the left foot's alone (it carries all), the filter's discrete decay over 2 s.
  EXPECT_NEAR(a.yaw(), 0.01 + (before - 0.01) * std::pow(1.0 - 0.001 / k.anchorTime, 2000), 1e-9);
  EXPECT_NEAR(a.footYaw(0), a.yaw(), 1e-12);
  EXPECT_NEAR(a.footYaw(1), 0.0, 1e-6) << "swing foot let go of the yaw";
  PlanAnchor unloaded(k);
  for (int i = 0; i < 100; ++i) unloaded.update(offset, yaw, 0.5, false, {true, true}, planned, 0.001);
  EXPECT_EQ(unloaded.yaw(), 0.0) << "nothing to anchor to without load";
}

// A foot that lands at its planned yaw beside a stance foot twisted by 10 deg: the load-weighted yaw
// turns it by the stance foot's twist as soon as the plan has it in contact (what made the missing
// 4 cm box's quintic seed 8 hit the other toe with its heel); with anchorOwnYaw (LOLA's) it keeps its own yaw
// through the double support, and the twisted foot keeps its.
TEST(PlanAnchor, WithItsOwnYawALandedFootIsNotTurnedByATwistedOne) {
  const std::array<Eigen::Vector2d, 2> offset = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const double twist = 10.0 * M_PI / 180.0;  // rad, the right (stance) foot
  const std::array<double, 2> yaw = {0.0, twist};
  const std::array<Eigen::Vector2d, 2> planned = {Eigen::Vector2d(0.3, 0.1), Eigen::Vector2d(0.0, -0.1)};
  for (const bool own : {false, true}) {
    StabilizerParameters k;
    k.anchorOwnYaw = own;
    PlanAnchor a(k);
    for (int i = 0; i < 3000; ++i)
      a.update(offset, yaw, 0.0, true, {false, true}, planned, 0.001);  // 10 T, left swings
    EXPECT_NEAR(a.footYaw(1), twist, 1e-4 * twist) << "rad: the stance foot at the yaw it has";
    EXPECT_NEAR(a.footYaw(0), 0.0, 1e-4 * twist) << "rad: the swing foot let go";
    double largest = 0.0;
    for (int i = 0; i < 300; ++i) {  // double support, the load passing to the left foot
      a.update(offset, yaw, i / 300.0, true, {true, true}, planned, 0.001);
      largest = std::max(largest, std::abs(a.footYaw(0)));
    }
    if (own) {
      EXPECT_LT(largest, 1e-4 * twist) << "rad: the landed foot keeps its own yaw";
      EXPECT_NEAR(a.footYaw(1), twist, 1e-4 * twist) << "rad";
    } else {
      EXPECT_NEAR(largest, twist, 1e-4 * twist) << "rad: turned at once by the other's twist";
    }
  }
}

// With swingAimStanceYaw a swing foot aims at the planned step turned by the yaw the stance foot has
// on the ground: seen from the stance foot's target turned by that yaw, the step it makes is the
// planned one (within 1e-6 m after 15 swing time constants), and its own yaw goes to the planned one
// in the world. Without, it aims at its foothold in the world (the step seen turned by psi_o).
TEST(PlanAnchor, ASwingFootAimsAtThePlannedStepTurnedByTheStanceFootsYaw) {
  const std::array<Eigen::Vector2d, 2> offset = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const double psi = 2.0 * M_PI / 180.0;          // rad, the right (stance) foot has turned on the ground
  const std::array<double, 2> yaw = {0.01, psi};  // rad, the left foot's before it lifts off
  const std::array<Eigen::Vector2d, 2> planned = {Eigen::Vector2d(0.3, 0.1), Eigen::Vector2d(0.0, -0.1)};
  const Eigen::Vector2d step = planned[0] - planned[1];  // m, 0.36 m long
  for (const bool stanceYaw : {true, false}) {
    StabilizerParameters k;
    k.swingAimStanceYaw = stanceYaw;
    PlanAnchor a(k);
    for (int i = 0; i < 3000; ++i) a.update(offset, yaw, 0.5, true, {true, true}, planned, 0.001);  // 10 T
    ASSERT_NEAR(a.footYaw(0), 0.01, 1e-6) << "rad";
    for (int i = 0; i < 3000; ++i) a.update(offset, yaw, 0.0, true, {false, true}, planned, 0.001);  // left swings
    ASSERT_NEAR(a.footYaw(1), psi, 1e-4 * psi) << "rad: the stance foot at the yaw it has";
    const Eigen::Vector2d made =
        Eigen::Rotation2Dd(-a.footYaw(1)) * ((planned[0] + a.foot(0)) - (planned[1] + a.foot(1)));
    EXPECT_NEAR(a.footYaw(0), 0.0, 1e-8) << "rad: the swing foot at its planned yaw in the world";
    if (stanceYaw) {
      EXPECT_NEAR((made - step).norm(), 0.0, 1e-6) << "m: the planned step, in the stance foot's frame";
    } else {
      EXPECT_NEAR(a.foot(0).norm(), 0.0, 1e-9) << "m: at its foothold in the world";
      EXPECT_NEAR((made - step).norm(), step.norm() * 2.0 * std::sin(psi / 2.0), 1e-6)
          << "m: the step turned by -psi_o";
    }
  }
}

// GroundFrame's scene: the left foot stands on the floor (plan 0), the right one lands late on a
// platform the plan has at 12.5 cm and the world at 10.5 cm. Its search stopped with the target
// 14 mm above the foot (plan + offset = 11.9 cm), so it stands 14 mm below the ground it believes.
GroundFrame::Foot groundFoot(double planned, double offset, double lowest, bool plannedContact, bool contact,
                             double foothold = 0.0, int box = -1) {
  GroundFrame::Foot x;
  x.planned = planned, x.offset = offset, x.lowest = lowest, x.foothold = foothold, x.box = box;
  x.plannedContact = plannedContact, x.flat = true, x.contact = contact;
  return x;
}

// Belief: the landed foot is measured from the other once both have been in contact for the settle
// time; an error beyond the deadband becomes delta, one within it does not, and delta goes when the
// foot lifts off. Off (deadband 0), nothing moves.
TEST(GroundFrame, ALandedFootIsMeasuredFromTheOtherBeyondTheDeadband) {
  StabilizerParameters k;
  k.groundDeadband = 0.005;
  const double dt = 0.001;
  for (const double below : {0.014, 0.003}) {  // m under the ground the right foot believes
    GroundFrame g(k);
    const auto left = groundFoot(0.0, 0.0, 0.0, true, true);
    g.update({left, groundFoot(0.125, 0.0, 0.2, false, false)}, 0.0, dt);  // the right foot swings
    for (int i = 0; i < 40; ++i) g.update({left, groundFoot(0.125, -0.006, 0.119 - below, true, true)}, 0.5, dt);
    EXPECT_EQ(g.error(1), 0.0) << "not before the settle time (40 ms < 50 ms)";
    for (int i = 0; i < 20; ++i) g.update({left, groundFoot(0.125, -0.006, 0.119 - below, true, true)}, 0.5, dt);
    EXPECT_NEAR(g.error(1), below > k.groundDeadband ? -below : 0.0, 1e-12) << "m";
    g.update({left, groundFoot(0.125, -0.006, 0.2, false, false)}, 1.0, dt);
    EXPECT_EQ(g.error(1), 0.0) << "lifted off";
  }
  k.groundDeadband = 0.0;
  GroundFrame off(k);
  const auto left = groundFoot(0.0, 0.0, 0.0, true, true);
  off.update({left, groundFoot(0.125, 0.0, 0.2, false, false)}, 0.0, dt);
  for (int i = 0; i < 100; ++i) off.update({left, groundFoot(0.125, -0.006, 0.105, true, true)}, 0.5, dt);
  EXPECT_EQ(off.error(1), 0.0);
  EXPECT_EQ(off.foot(0), 0.0);
}

// The missing 4 cm box: the right foot's search stops 17 mm down (the foot ran ahead of its
// target) and it finds the floor only after the left foot has lifted off. It is measured from where
// the left foot last stood (its believed ground 0 and lowest point 0.4 mm): it stands
// 0 + (0 - 0.0004) - (0.04 - 0.017) = -23.4 mm from its belief, and the left foot swinging to the
// floor (other ground than the box's) is raised by that, to land at its planned height in the world.
TEST(GroundFrame, ALateFootThatFindsTheGroundAfterTheOtherLiftedOffIsMeasuredFromWhereItStood) {
  StabilizerParameters k;
  k.groundDeadband = 0.005;
  const double dt = 0.001;
  GroundFrame g(k);
  const auto stood = groundFoot(0.0, 0.0, 0.0004, true, true);
  g.update({stood, groundFoot(0.04, 0.0, 0.2, false, false)}, 0.0, dt);  // the right foot swings
  for (int i = 0; i < 100; ++i) g.update({stood, groundFoot(0.04, -0.017, 0.03, true, false)}, 0.5, dt);
  const auto swinging = groundFoot(0.05, 0.0, 0.05, false, false, 0.0);  // to the floor
  const auto found = groundFoot(0.04, -0.017, 0.0, true, true);
  for (int i = 0; i < 40; ++i) g.update({swinging, found}, 0.0, dt);
  EXPECT_EQ(g.error(1), 0.0) << "not before the settle time (40 ms < 50 ms)";
  for (int i = 0; i < 20; ++i) g.update({swinging, found}, 0.0, dt);
  EXPECT_NEAR(g.error(1), -0.0234, 1e-12) << "m";
  for (int i = 0; i < 2000; ++i) g.update({swinging, found}, 0.0, dt);  // 10 swing time constants
  EXPECT_NEAR(g.foot(0), 0.0234, 1e-4 * 0.0234) << "m: the swing foot raised to the floor in the world";
}

// Frame: with the right foot standing 14 mm below its belief, a left foot swinging to other ground
// (the floor, 12.5 cm below the stance foot's planned ground) is raised by those 14 mm, so it lands
// at its planned height in the world, with the swing's time constant; one swinging to the stance
// foot's level lands as that foot stands (no shift). The CoM's shift follows the feet's, by the
// plan's shares, filtered. The body does not go up with the raised swing foot: that would stretch
// the stance leg, which stands 14 mm lower than believed.
TEST(GroundFrame, ASwingFootToOtherGroundAimsAtItsPlannedHeightInTheWorld) {
  StabilizerParameters k;
  k.groundDeadband = 0.005;
  const double dt = 0.001, below = 0.014;
  for (const double foothold : {0.0, 0.125}) {
    GroundFrame g(k);
    const auto left = groundFoot(0.0, 0.0, 0.0, true, true);
    g.update({left, groundFoot(0.125, 0.0, 0.2, false, false)}, 0.0, dt);
    for (int i = 0; i < 100; ++i) g.update({left, groundFoot(0.125, -0.006, 0.119 - below, true, true)}, 0.5, dt);
    ASSERT_NEAR(g.error(1), -below, 1e-12);
    const auto right = groundFoot(0.125, -0.006, 0.119 - below, true, true);
    const int n = 1000;  // 1 s = 5 swing time constants, the left foot in the air
    for (int i = 0; i < n; ++i) g.update({groundFoot(0.05, 0.0, 0.05, false, false, foothold), right}, 0.0, dt);
    const double decay = std::pow(1.0 - dt / k.swingAnchorTime, n);
    EXPECT_NEAR(g.foot(0), foothold == 0.0 ? below * (1.0 - decay) : 0.0, 1e-12) << "m";
    EXPECT_EQ(g.foot(1), 0.0) << "the stance foot keeps its shift";
    EXPECT_NEAR(g.com(), 0.0, 1e-12) << "the CoM with the stance foot";
    const double shifted = g.foot(0);
    for (int i = 0; i < 3000; ++i)
      g.update({groundFoot(0.0, 0.0, 0.0, true, true), right}, 1.0, dt);  // all on the left
    EXPECT_NEAR(g.com(), shifted, 1e-4 * below + 1e-15) << "m: the CoM moved with the foot that carries it";
    EXPECT_EQ(g.foot(0), shifted) << "a foot on the ground keeps its shift";
  }
}

// A 4 cm box under the left foot that the plan has flush with the floor (planned box 0): the left
// foot stopped at its early contact with offset 19 mm and is measured from the right foot on the
// floor 0 + (0.040 - 0) - (0 + 0.019) = 21 mm above its belief. The right foot swinging to the floor
// beside the box (no planned box, the same planned height) is lowered by those 21 mm, to land at
// its planned height in the world; one swinging to another foothold on the box lands as the left
// foot stands (no shift). The CoM target goes down with the foot that aims at the floor, filtered
// with the anchor's time: otherwise the body stands 21 mm higher above the floor than planned, and
// the swing leg reaches those 21 mm further (its knee nearer the stretched limit).
TEST(GroundFrame, ASwingFootOffThePlannedBoxTheStanceFootFoundHigherAimsAtItsPlannedHeightInTheWorld) {
  StabilizerParameters k;
  k.groundDeadband = 0.005;
  const double dt = 0.001, above = 0.021;
  for (const int box : {-1, 0}) {
    GroundFrame g(k);
    const auto floor = groundFoot(0.0, 0.0, 0.0, true, true);
    g.update({groundFoot(0.0, 0.0, 0.05, false, false, 0.0, 0), floor}, 0.0, dt);  // the left foot swings
    const auto onBox = groundFoot(0.0, 0.019, 0.040, true, true, 0.0, 0);
    for (int i = 0; i < 100; ++i) g.update({onBox, floor}, 0.5, dt);
    ASSERT_NEAR(g.error(0), above, 1e-12) << "m";
    const int n = 1000;  // 1 s = 5 swing time constants, the right foot in the air
    for (int i = 0; i < n; ++i) g.update({onBox, groundFoot(0.05, 0.0, 0.05, false, false, 0.0, box)}, 1.0, dt);
    const double decay = std::pow(1.0 - dt / k.swingAnchorTime, n);
    EXPECT_NEAR(g.foot(1), box < 0 ? -above * (1.0 - decay) : 0.0, 1e-12) << "m";
    EXPECT_EQ(g.foot(0), 0.0) << "the stance foot keeps its shift";
    const double comDecay = std::pow(1.0 - dt / k.anchorTime, n);
    EXPECT_NEAR(g.com(), box < 0 ? -above * (1.0 - comDecay) : 0.0, 1e-12) << "m: the body down with the swing foot";
  }
}

// A replan from where the left foot landed on the 4 cm box (from_landed_footholds) moves its planned
// ground by d = 40 mm, its touchdown offset 19 mm plus GroundFrame's delta 21 mm. The delta goes into
// the plan with it: delta 0, and c_l and the CoM's shift give it back, so the foot's target (plan +
// offset + c) and the frame e stay where they were; the offset gives back the other 19 mm
// (Stabilizer::footholdMoved). Left in delta, the same ground was counted twice: in the plan and
// in the frame (the unannounced 2 cm step up's torso error, with the replans on: 1.60 deg, 0.99
// with this; 0.74 with them off). A smaller correction takes only its own size out of delta; one
// against delta's sign leaves it alone.
TEST(GroundFrame, AReplanFromTheLandedFootholdTakesItsGroundErrorIntoThePlan) {
  StabilizerParameters k;
  k.groundDeadband = 0.005;
  const double dt = 0.001, above = 0.021, offset = 0.019;
  const auto measured = [&] {  // the left foot on the box, delta_l = 21 mm
    GroundFrame g(k);
    const auto floor = groundFoot(0.0, 0.0, 0.0, true, true);
    g.update({groundFoot(0.0, 0.0, 0.05, false, false, 0.0, 0), floor}, 0.0, dt);
    for (int i = 0; i < 100; ++i) g.update({groundFoot(0.0, offset, 0.040, true, true, 0.0, 0), floor}, 0.6, dt);
    return g;
  };
  for (const double d : {0.040, 0.010, -0.010}) {
    GroundFrame g = measured();
    ASSERT_NEAR(g.error(0), above, 1e-12);
    const double target = 0.0 + offset + g.foot(0), frame = g.foot(0) - g.error(0), com = g.com();
    const double x = d > 0.0 ? std::min(d, above) : 0.0;  // the part of d that delta held
    EXPECT_NEAR(g.giveToPlan(0, d), x, 1e-15) << "m";
    EXPECT_NEAR(g.error(0), above - x, 1e-15) << "m";
    EXPECT_NEAR(d + (offset - (d - x)) + g.foot(0), target, 1e-15) << "m: the left foot's target where it was";
    EXPECT_NEAR(g.foot(0) - g.error(0), frame, 1e-15) << "m: the frame e";
    EXPECT_NEAR(g.com(), com - 0.6 * x, 1e-15) << "m: the CoM's shift by the left foot's share";
  }
}

// The ZMP from two wrenches is where the total contact wrench has no horizontal moment: point
// forces at known points give their force-weighted mean, on any plane height.
TEST(ZmpFromFootWrenches, IsTheCentreOfTwoPointForces) {
  std::array<Wrench, 2> w;
  const Eigen::Vector3d p[2] = {{0.1, 0.12, 0.0}, {-0.05, -0.1, 0.0}};
  const double fz[2] = {400.0, 200.0};
  std::array<Eigen::Vector3d, 2> com;
  for (int f = 0; f < 2; ++f) {
    com[f] = p[f] + Eigen::Vector3d(0.0, 0.0, 0.05);
    w[f].point = p[f] + Eigen::Vector3d(0.02, 0.0, 0.1);
    // The sensor sees the ground force minus the foot's weight (3 kg at com).
    const Eigen::Vector3d ground(0.0, 0.0, fz[f]), weight(0.0, 0.0, -3.0 * kG);
    w[f].force = ground + weight;
    w[f].torque = (p[f] - w[f].point).cross(ground) + (com[f] - w[f].point).cross(weight);
  }
  const auto z = zmpFromFootWrenches(w, com, {3.0, 3.0}, kG, 0.0);
  ASSERT_TRUE(z);
  const Eigen::Vector2d expected = (fz[0] * p[0].head<2>() + fz[1] * p[1].head<2>()) / (fz[0] + fz[1]);
  EXPECT_NEAR((*z - expected).norm(), 0.0, 1e-12);
  EXPECT_FALSE(zmpFromFootWrenches({}, {}, {0.0, 0.0}, kG, 0.0)) << "no load";
}

}  // namespace
}  // namespace wpg::controllers
