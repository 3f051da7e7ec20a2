// The state estimator on synthetic readings made from the nominal model itself: at a known pose,
// along a smooth motion about a standing foot, and after a handover to the other foot, the
// estimated base, CoM and feet are the true ones; the IMU's yaw does not matter, and its drift
// can be taken out by the standing feet.
#include "wpg/controllers/state_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "wpg/error.h"

namespace wpg::controllers {
namespace {

const std::string kModel = std::string(WPG_SOURCE_DIR) + "/models/lola/lola.xml";

struct Pose {
  Eigen::VectorXd qpos;
};

/// The IMU's vertical alone, without the levelling on the flat feet (the default): the tests
/// below load feet whose soles they tilt, the switches closed whatever the tilt. And the leg
/// odometry's velocity alone while a foot carries it: their readings hold no accelerometer.
EstimatorParameters imuVertical() {
  EstimatorParameters p;
  p.tiltTime = 0.0;
  p.velocityFusionTime = 0.0;
  return p;
}

class Estimator : public ::testing::Test {
 protected:
  RobotModel model{kModel};
  ModelData data{model.get()};
  const mjModel& m = model.get();

  Eigen::Matrix3d frame(const mjtNum* x) { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(x); }
  void forward(const Eigen::VectorXd& q) {
    Eigen::Map<Eigen::VectorXd>(data.get().qpos, m.nq) = q;
    mj_kinematics(&m, &data.get());
    mj_comPos(&m, &data.get());
  }
  Eigen::VectorXd home() {
    mj_resetDataKeyframe(&m, &data.get(), model.id(mjOBJ_KEY, "home"));
    return Eigen::Map<const Eigen::VectorXd>(data.get().qpos, m.nq);
  }
  /// The readings of the sensors at q moving at qdot (joint rates, base excluded): feet loaded
  /// with `load` [N] each (switches closed if loaded).
  SensorReadings readings(const Eigen::VectorXd& q, double t, const std::array<double, 2>& load,
                          const Eigen::VectorXd& qdot = Eigen::VectorXd(),
                          const Eigen::Vector3d& gyro = Eigen::Vector3d::Zero()) {
    forward(q);
    SensorReadings r;
    r.t = t;
    r.q.resize(m.nu);
    r.qdot.setZero(m.nu);
    for (int a = 0; a < m.nu; ++a) r.q[a] = q[m.jnt_qposadr[m.actuator_trnid[2 * a]]];
    if (qdot.size() == m.nv) {
      for (int a = 0; a < m.nu; ++a) r.qdot[a] = qdot[m.jnt_dofadr[m.actuator_trnid[2 * a]]];
    }
    r.imu.orientation = Eigen::Quaterniond(frame(data.get().site_xmat + 9 * model.id(mjOBJ_SITE, "imu")));
    r.imu.gyro = gyro;
    for (int f = 0; f < 2; ++f) {
      const int ft = model.id(mjOBJ_SITE, std::string(f == 0 ? "left" : "right") + "_ft_site");
      r.feet[f].force = frame(data.get().site_xmat + 9 * ft).transpose() * Eigen::Vector3d(0.0, 0.0, load[f]);
      r.feet[f].switches.fill(load[f] > 0.0);
    }
    return r;
  }
  Eigen::Vector3d site(const std::string& name) {
    return Eigen::Map<const Eigen::Vector3d>(data.get().site_xpos + 3 * model.id(mjOBJ_SITE, name));
  }
  Eigen::Vector3d com() {
    return Eigen::Map<const Eigen::Vector3d>(data.get().subtree_com + 3 * model.id(mjOBJ_BODY, "pelvis"));
  }
  /// q with the base moved so that body `foot` keeps its world pose of `standing`.
  Eigen::VectorXd aboutFoot(Eigen::VectorXd q, const Eigen::VectorXd& standing, const std::string& foot) {
    const int body = model.id(mjOBJ_BODY, foot);
    forward(standing);
    const Eigen::Matrix3d Rw = frame(data.get().xmat + 9 * body);
    const Eigen::Vector3d pw = Eigen::Map<const Eigen::Vector3d>(data.get().xpos + 3 * body);
    q.head<3>().setZero();
    q.segment<4>(3) << 1.0, 0.0, 0.0, 0.0;
    forward(q);
    const Eigen::Matrix3d Rb = frame(data.get().xmat + 9 * body);
    const Eigen::Vector3d pb = Eigen::Map<const Eigen::Vector3d>(data.get().xpos + 3 * body);
    const Eigen::Matrix3d R = Rw * Rb.transpose();
    const Eigen::Quaterniond qr(R);
    q.head<3>() = pw - R * pb;
    q.segment<4>(3) << qr.w(), qr.x(), qr.y(), qr.z();
    return q;
  }
  void expectTruth(const EstimatedState& s, const Eigen::VectorXd& q, double tolerance) {
    forward(q);
    EXPECT_LT((s.basePosition - q.head<3>()).norm(), tolerance) << "base [m]";
    EXPECT_LT((s.com - com()).norm(), tolerance) << "CoM [m]";
    EXPECT_LT((s.feet[0].sole - site("left_sole_site")).norm(), tolerance) << "left sole [m]";
    EXPECT_LT((s.feet[1].sole - site("right_sole_site")).norm(), tolerance) << "right sole [m]";
    const Eigen::Quaterniond base(q[3], q[4], q[5], q[6]);
    EXPECT_LT(s.base.angularDistance(base), tolerance) << "base orientation [rad]";
  }

  /// Moves from q0 by `delta` (joint angles, in qpos order, base entries 0) over `ticks` ms
  /// along a quintic with stationary ends, the body `foot` standing still and the feet loaded
  /// with `load`; returns the last configuration.
  Eigen::VectorXd move(StateEstimator& estimator, const Eigen::VectorXd& q0, const Eigen::VectorXd& delta,
                       const std::string& foot, const std::array<double, 2>& load, double& t, int ticks) {
    const double T = 0.001 * ticks;
    auto at = [&](double u) { return aboutFoot(q0 + u * u * u * (10.0 + u * (-15.0 + 6.0 * u)) * delta, q0, foot); };
    // The IMU's rate in its own frame, by central differences of its orientation (1e-6 s).
    auto imuFrame = [&](const Eigen::VectorXd& q) {
      forward(q);
      return frame(data.get().site_xmat + 9 * model.id(mjOBJ_SITE, "imu"));
    };
    Eigen::VectorXd q = q0;
    for (int k = 1; k <= ticks; ++k) {
      const double u = static_cast<double>(k) / ticks, h = 1e-6 / T;
      const double sdot = 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
      const Eigen::AngleAxisd turn(imuFrame(at(u - h)).transpose() * imuFrame(at(u + h)));
      const Eigen::Vector3d gyro = turn.angle() * turn.axis() / 2e-6;
      q = at(u);
      Eigen::VectorXd qdot = Eigen::VectorXd::Zero(m.nv);
      for (int j = 1; j < m.njnt; ++j) qdot[m.jnt_dofadr[j]] = sdot * delta[m.jnt_qposadr[j]];
      t += 0.001;
      estimator.update(readings(q, t, load, qdot, gyro));
    }
    return q;
  }
};

TEST_F(Estimator, StartsAtThePoseItIsToldAndOdometryFollowsTheStandingFoot) {
  // A start pose away from the origin, turned by 0.4 rad.
  Eigen::VectorXd a = home();
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  a.head<3>() = yaw * a.head<3>() + Eigen::Vector3d(0.3, -0.2, 0.0);
  a.segment<4>(3) << yaw.w(), yaw.x(), yaw.y(), yaw.z();
  forward(a);
  const Eigen::Vector3d mid = 0.5 * (site("left_sole_site") + site("right_sole_site"));
  StateEstimator estimator(model, imuVertical());
  expectTruth(estimator.initialise(readings(a, 0.0, {300.0, 300.0}), mid, 0.4), a, 1e-9);

  // Bend the legs in 0.3 s with the left foot standing still, the right one in the air: the
  // odometry integrates the encoder rates (trapezoidal, 1 ms): within 10 micrometres.
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(m.nq);
  for (const char* joint : {"left_knee", "right_knee", "right_hip_roll", "pelvis_yaw", "left_ankle_pitch"}) {
    delta[m.jnt_qposadr[model.id(mjOBJ_JOINT, joint)]] = 0.1;
  }
  double t = 0.0;
  const Eigen::VectorXd b = move(estimator, a, delta, "left_foot", {600.0, 0.0}, t, 300);
  expectTruth(estimator.state(), b, 1e-5);
  EXPECT_TRUE(estimator.state().feet[0].contact);
  EXPECT_FALSE(estimator.state().feet[1].contact);

  // The right foot lands (handover), the left one lifts; then a motion about the right foot.
  Eigen::VectorXd back = Eigen::VectorXd::Zero(m.nq);
  for (const char* joint : {"left_hip_pitch", "right_knee", "right_ankle_pitch"}) {
    back[m.jnt_qposadr[model.id(mjOBJ_JOINT, joint)]] = -0.08;
  }
  const Eigen::VectorXd c = move(estimator, b, back, "right_foot", {0.0, 600.0}, t, 300);
  expectTruth(estimator.state(), c, 2e-5);
}

// A drifting IMU yaw (0.01 rad/s) while the robot stands: with the yaw taken from the standing
// feet (yawTime 0.05 s), the base yaw stays within 1 mrad; with the IMU's alone it drifts along.
TEST_F(Estimator, TheStandingFeetTakeOutTheImusYawDrift) {
  const Eigen::VectorXd a = home();
  forward(a);
  const Eigen::Vector3d mid = 0.5 * (site("left_sole_site") + site("right_sole_site"));
  EstimatorParameters withFeet = imuVertical();
  withFeet.yawTime = 0.05;
  StateEstimator corrected(model, withFeet), imuOnly(model, imuVertical());
  const Eigen::Quaterniond truth(a[3], a[4], a[5], a[6]);
  for (int k = 0; k <= 1000; ++k) {
    SensorReadings r = readings(a, 0.001 * k, {300.0, 300.0});
    r.imu.orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * 0.001 * k, Eigen::Vector3d::UnitZ())) * r.imu.orientation;
    if (k == 0) {
      corrected.initialise(r, mid, 0.0);
      imuOnly.initialise(r, mid, 0.0);
    } else {
      corrected.update(r);
      imuOnly.update(r);
    }
  }
  EXPECT_LT(corrected.state().base.angularDistance(truth), 1e-3) << "rad";
  EXPECT_NEAR(imuOnly.state().base.angularDistance(truth), 0.01, 1e-3) << "rad: drifted by 0.01 rad in 1 s";
}

// An IMU whose attitude is off by 3 mrad in roll and -2 mrad in pitch (a bias, or its mounting)
// while the robot stands flat on level ground: with the tilt taken from the flat feet (tiltTime
// 0.05 s) the base and the torso are within 0.05 mrad of the truth from the first reading on (the
// turn's linearisation leaves the square of the tilt) and after 1 s; with the IMU's alone, or with
// only the heels' switches closed (a foot rolling, not flat), they keep the IMU's 3.6 mrad.
TEST_F(Estimator, TheFeetFlatOnTheGroundTakeOutTheImusTilt) {
  const Eigen::VectorXd a = home();
  forward(a);
  const Eigen::Vector3d mid = 0.5 * (site("left_sole_site") + site("right_sole_site"));
  EstimatorParameters withFeet = imuVertical();
  withFeet.tiltTime = 0.05;
  StateEstimator corrected(model, withFeet), imuOnly(model, imuVertical()), heelsOnly(model, withFeet);
  const Eigen::Quaterniond truth(a[3], a[4], a[5], a[6]);
  const Eigen::Quaterniond bias(Eigen::AngleAxisd(0.003, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(-0.002, Eigen::Vector3d::UnitY()));
  const double tilt = bias.angularDistance(Eigen::Quaterniond::Identity());
  for (int k = 0; k <= 1000; ++k) {
    SensorReadings r = readings(a, 0.001 * k, {300.0, 300.0});
    const Eigen::Quaterniond torso = r.imu.orientation;
    r.imu.orientation = r.imu.orientation * bias;
    SensorReadings heels = r;
    for (auto& foot : heels.feet) foot.switches = {true, true, false, false};
    if (k == 0) {
      corrected.initialise(r, mid, 0.0);
      imuOnly.initialise(r, mid, 0.0);
      heelsOnly.initialise(heels, mid, 0.0);
      EXPECT_LT(corrected.state().base.angularDistance(truth), 5e-5) << "rad, at the first reading";
    } else {
      corrected.update(r);
      imuOnly.update(r);
      heelsOnly.update(heels);
    }
    if (k == 1000) {
      EXPECT_LT(corrected.state().base.angularDistance(truth), 5e-5) << "rad";
      EXPECT_LT(corrected.state().torso.angularDistance(torso), 5e-5) << "rad";
      EXPECT_NEAR(imuOnly.state().base.angularDistance(truth), tilt, 1e-5) << "rad";
      EXPECT_NEAR(imuOnly.state().torso.angularDistance(torso), tilt, 1e-5) << "rad";
      EXPECT_NEAR(heelsOnly.state().base.angularDistance(truth), tilt, 1e-5) << "rad";
    }
  }
}

TEST_F(Estimator, TheImusYawDoesNotMatter) {
  const Eigen::VectorXd a = home();
  forward(a);
  const Eigen::Vector3d mid = 0.5 * (site("left_sole_site") + site("right_sole_site"));
  Eigen::VectorXd b = a;
  b[m.jnt_qposadr[model.id(mjOBJ_JOINT, "left_knee")]] += 0.001;
  b = aboutFoot(b, a, "right_foot");
  StateEstimator plain(model, imuVertical()), turned(model, imuVertical());
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(-1.3, Eigen::Vector3d::UnitZ()));
  for (int k = 0; k < 2; ++k) {
    SensorReadings r = readings(k == 0 ? a : b, 0.001 * k, {300.0, 300.0});
    const EstimatedState& p = k == 0 ? plain.initialise(r, mid, 0.0) : plain.update(r);
    r.imu.orientation = yaw * r.imu.orientation;
    const EstimatedState& q = k == 0 ? turned.initialise(r, mid, 0.0) : turned.update(r);
    EXPECT_LT((p.com - q.com).norm(), 1e-12);
    EXPECT_LT((p.basePosition - q.basePosition).norm(), 1e-12);
    EXPECT_LT(p.torso.angularDistance(q.torso), 1e-12);
  }
}

// The base's world acceleration a [m/s^2] as the IMU's accelerometer reads it in r: the specific
// force R_imu^T (a - g).
void readAcceleration(SensorReadings& r, const Eigen::Vector3d& a, const mjModel& m) {
  const Eigen::Vector3d g(m.opt.gravity[0], m.opt.gravity[1], m.opt.gravity[2]);
  r.imu.accelerometer = r.imu.orientation.inverse() * (a - g);
}

// With neither foot loaded the robot is in the air: the base moves as the IMU's specific force plus
// gravity say. Falling freely (the accelerometer reads 0) for 0.2 s it drops by g t^2 / 2 = 0.196 m
// (the trapezoidal position of a constant acceleration is exact: within 1e-9 m), and an
// accelerometer that reads the support's 1 g keeps it where it is.
TEST_F(Estimator, InTheAirTheBaseMovesAsTheImuSays) {
  const Eigen::VectorXd a = home();
  forward(a);
  const Eigen::Vector3d mid = 0.5 * (site("left_sole_site") + site("right_sole_site"));
  for (const bool falling : {true, false}) {
    StateEstimator estimator(model, imuVertical());
    estimator.initialise(readings(a, 0.0, {300.0, 300.0}), mid, 0.0);
    const Eigen::Vector3d start = estimator.state().basePosition;
    for (int k = 1; k <= 200; ++k) {
      SensorReadings r = readings(a, 0.001 * k, {0.0, 0.0});
      readAcceleration(r, falling ? Eigen::Vector3d(0.0, 0.0, m.opt.gravity[2]) : Eigen::Vector3d::Zero(), m);
      estimator.update(r);
    }
    ASSERT_FALSE(estimator.state().feet[0].anchored || estimator.state().feet[1].anchored);
    const Eigen::Vector3d drop(0.0, 0.0, falling ? 0.5 * m.opt.gravity[2] * 0.2 * 0.2 : 0.0);
    EXPECT_LT((estimator.state().basePosition - start - drop).norm(), 1e-9) << "m, falling " << falling;
  }
}

// In the air the IMU's point moves as its specific force says, and the base about it: the robot
// spins in roll at 1 rad/s with its joints still while the IMU falls freely (it reads 0 and the
// gyro the spin), the navigation frame of its attitude turned by 1.3 rad in yaw. The base, 0.2 s
// later, is where the spin about the falling IMU puts it: within 0.5 mm (the first tick's
// trapezoid, which starts from the base at rest, is 0.5 ms times the base's 0.2-0.3 m/s). Taking
// the IMU's point for the base's, or the lever's sign the other way, misses by centimetres.
TEST_F(Estimator, InTheAirTheBaseTurnsAboutTheFallingImu) {
  const Eigen::VectorXd a = home();
  forward(a);
  const Eigen::Vector3d mid = 0.5 * (site("left_sole_site") + site("right_sole_site"));
  const Eigen::Vector3d imu0 = site("imu");
  const Eigen::Quaterniond base0(a[3], a[4], a[5], a[6]);
  const Eigen::Vector3d lever = base0.inverse() * (imu0 - a.head<3>());  // the IMU in the base frame
  const double spin = 1.0;                                               // [rad/s] about x
  const Eigen::Quaterniond navigation(Eigen::AngleAxisd(-1.3, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d g(m.opt.gravity[0], m.opt.gravity[1], m.opt.gravity[2]);
  auto at = [&](double t) {
    Eigen::VectorXd q = a;
    const Eigen::Quaterniond base = Eigen::Quaterniond(Eigen::AngleAxisd(spin * t, Eigen::Vector3d::UnitX())) * base0;
    q.head<3>() = imu0 + 0.5 * g * t * t - base * lever;
    q.segment<4>(3) << base.w(), base.x(), base.y(), base.z();
    return q;
  };
  StateEstimator estimator(model, imuVertical());
  SensorReadings r = readings(a, 0.0, {300.0, 300.0});
  r.imu.orientation = navigation * r.imu.orientation;
  estimator.initialise(r, mid, 0.0);
  Eigen::VectorXd q = a;
  for (int k = 1; k <= 200; ++k) {
    q = at(0.001 * k);
    r = readings(q, 0.001 * k, {0.0, 0.0});
    r.imu.gyro = r.imu.orientation.inverse() * Eigen::Vector3d(spin, 0.0, 0.0);
    r.imu.accelerometer.setZero();  // falling freely
    r.imu.orientation = navigation * r.imu.orientation;
    estimator.update(r);
  }
  EXPECT_LT((estimator.state().basePosition - q.head<3>()).norm(), 5e-4) << "m";
  EXPECT_LT(estimator.state().base.angularDistance(Eigen::Quaterniond(q[3], q[4], q[5], q[6])), 1e-9) << "rad";
}

// With a foot carrying the odometry, the base velocity is the IMU's prediction pulled towards the
// leg odometry's with the time constant tau: v_k = p_k + (dt / tau) (v_odometry - p_k), p_k = v_(k-1)
// + dt a_imu. Standing still (odometry 0) with the accelerometer reading 1 m/s^2 forward more than
// the truth, v settles at (1 - dt / tau) tau a = 0.019 m/s for tau = 0.02 s (within 1e-9 m/s after
// 1 s, 50 time constants); tau = 0 is the odometry alone, 0.
TEST_F(Estimator, TheImuPredictionIsPulledTowardsTheLegOdometry) {
  const Eigen::VectorXd a = home();
  forward(a);
  const Eigen::Vector3d mid = 0.5 * (site("left_sole_site") + site("right_sole_site"));
  for (const double tau : {0.02, 0.0}) {
    EstimatorParameters p = imuVertical();
    p.velocityFusionTime = tau;
    StateEstimator estimator(model, p);
    estimator.initialise(readings(a, 0.0, {300.0, 300.0}), mid, 0.0);
    for (int k = 1; k <= 1000; ++k) {
      SensorReadings r = readings(a, 0.001 * k, {300.0, 300.0});
      readAcceleration(r, Eigen::Vector3d(1.0, 0.0, 0.0), m);
      estimator.update(r);
    }
    const Eigen::Vector3d expected(tau > 0.0 ? (1.0 - 0.001 / tau) * tau * 1.0 : 0.0, 0.0, 0.0);
    EXPECT_LT((estimator.state().baseVelocity - expected).norm(), 1e-9) << "m/s, tau " << tau << " s";
  }
}

TEST_F(Estimator, RejectsBadReadings) {
  const Eigen::VectorXd a = home();
  StateEstimator estimator(model, imuVertical());
  SensorReadings r = readings(a, 0.0, {300.0, 300.0});
  EXPECT_THROW(estimator.update(r), wpg::InvalidArgumentError) << "before initialise";
  estimator.initialise(r, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_THROW(estimator.update(r), wpg::InvalidArgumentError) << "the same time stamp again";
  r.t = 0.001;
  r.q.resize(3);
  EXPECT_THROW(estimator.update(r), wpg::InvalidArgumentError) << "3 encoders";
}

}  // namespace
}  // namespace wpg::controllers
