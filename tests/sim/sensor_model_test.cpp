// The sensor model: ideal readings are the MJCF sensors, the noise is seeded and of the stated
// size, encoders are quantised, the F/T filter is first order with its cut-off, the delay is
// whole ticks, the switches tell which corners touch; each per-run error (encoder offsets, the
// IMU's roll/pitch bias, misalignment and accelerometer bias, the F/T zero offsets) and each
// random walk (roll/pitch bias, F/T zero) acts alone as specified.
#include "wpg/sim/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
const std::string kModel = kRoot + "/models/lola/lola.xml";

SensorModelParameters lolaSensors() { return config::loadSensorParameters(kRoot + "/models/lola/sensors.yaml"); }

TEST(GaussianNoise, IsSeededAndStandardNormal) {
  GaussianNoise a(5), b(5), c(6);
  double sum = 0.0, squares = 0.0;
  bool sameAsOtherSeed = true;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.next();
    EXPECT_EQ(x, b.next());
    sameAsOtherSeed = sameAsOtherSeed && x == c.next();
    sum += x;
    squares += x * x;
  }
  EXPECT_FALSE(sameAsOtherSeed);
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n)) << "mean, 5 sigma";
  EXPECT_NEAR(squares / n, 1.0, 0.02) << "variance";
}

TEST(SensorModel, IdealReadingsAreTheTrueStateAndTheSwitchesTellTheCorners) {
  Simulation s(kModel, {});
  for (int k = 0; k < 200; ++k) s.step();
  // MuJoCo evaluates the sensors at the start of a step: the readings show the state before it.
  const Eigen::VectorXd before = Eigen::Map<const Eigen::VectorXd>(s.data().qpos, s.model().nq);
  s.step();
  SensorModel sensors(s, SensorModelParameters::ideal());
  const controllers::SensorReadings r = *sensors.read(s);
  EXPECT_NEAR(r.t, s.time() - s.timestep(), 1e-12);
  const mjModel& m = s.model();
  for (int a = 0; a < m.nu; ++a) EXPECT_EQ(r.q[a], before[m.jnt_qposadr[m.actuator_trnid[2 * a]]]);
  EXPECT_LT(r.imu.orientation.angularDistance(s.imu().orientation), 1e-12);
  // The F/T reading in the sensor frame is the true wrench in the world turned into it.
  const Eigen::Matrix3d R =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.data().site_xmat + 9 * s.site("left_ft_site"));
  EXPECT_LT((R * r.feet[0].force - s.footWrench(planner::Side::kLeft).force).norm(), 1e-9);
  // Standing in the home pose the weight is on the heel segments (the ankles are above them) and
  // the toes' rear edges: the heel switches are closed. Lifting the robot opens every switch.
  for (int f = 0; f < 2; ++f) {
    EXPECT_TRUE(r.feet[f].switches[controllers::kHeelLeft] && r.feet[f].switches[controllers::kHeelRight]) << f;
  }
  Simulation lifted(kModel, {});
  lifted.translateRobot({0.0, 0.0, 0.05});
  SensorModel air(lifted, SensorModelParameters::ideal());
  for (bool closed : air.read(lifted)->feet[1].switches) EXPECT_FALSE(closed);
}

TEST(SensorModel, NoiseQuantisationAndSeed) {
  SensorModelParameters p = lolaSensors();
  p.encoderOffset = p.misalignment = 0.0;  // the white noise alone (the offsets: tests below)
  Simulation s(kModel, {});
  SensorModel a(s, p), b(s, p);
  SensorModelParameters other = p;
  other.seed = p.seed + 1;
  SensorModel c(s, other);
  const SensorModel truth(s, SensorModelParameters::ideal());
  const controllers::SensorReadings ideal = truth.ideal(s);
  double gyroSquares = 0.0;
  const int n = 2000;
  bool differs = false;
  for (int k = 0; k < n; ++k) {
    const controllers::SensorReadings ra = *a.read(s), rb = *b.read(s), rc = *c.read(s);
    EXPECT_TRUE((ra.q.array() == rb.q.array()).all() && ra.imu.gyro == rb.imu.gyro) << "same seed, same readings";
    differs = differs || ra.imu.gyro != rc.imu.gyro;
    for (int j = 0; j < ra.q.size(); ++j) {
      const double counts = ra.q[j] / p.encoderResolution;
      EXPECT_NEAR(counts, std::round(counts), 1e-6) << "whole counts";
      EXPECT_LE(std::abs(ra.q[j] - ideal.q[j]), 0.5 * p.encoderResolution + 5.0 * p.encoderNoise);
    }
    gyroSquares += (ra.imu.gyro - ideal.imu.gyro).squaredNorm() / 3.0;
  }
  EXPECT_TRUE(differs) << "another seed, other readings";
  // The gyro's noise (the bias walk adds 3e-6 rad/s/sqrt(s) over 2 s: negligible).
  EXPECT_NEAR(std::sqrt(gyroSquares / n), p.gyroNoise, 0.1 * p.gyroNoise);
}

TEST(SensorModel, TheForceTorqueFilterIsFirstOrderWithItsCutOff) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.ftCutoff = 50.0;  // Hz: time constant 3.18 ms
  Simulation s(kModel, {});
  for (int k = 0; k < 500; ++k) s.step();  // settled on the floor
  SensorModel sensors(s, p);
  const Eigen::Vector3d before = sensors.read(s)->feet[0].force;
  s.setExternalForce("pelvis", {0.0, 0.0, -300.0});  // a load step, felt by the feet at once
  s.step();
  const Eigen::Vector3d after = SensorModel(s, SensorModelParameters::ideal()).ideal(s).feet[0].force;
  const Eigen::Vector3d filtered = sensors.read(s)->feet[0].force;
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * p.ftCutoff * s.timestep());
  EXPECT_LT((filtered - (before + alpha * (after - before))).norm(), 1e-9) << "one step of the first-order filter";
  EXPECT_GT((after - before).norm(), 30.0) << "N: the step is there";
}

TEST(SensorModel, DelaysReadingsAndCommandsByWholeTicks) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.sensorDelay = 3;
  Simulation s(kModel, {});
  SensorModel sensors(s, p);
  std::vector<double> stamps;
  for (int k = 0; k < 10; ++k) {
    const controllers::SensorReadings* r = sensors.read(s);
    EXPECT_EQ(r == nullptr, k < 3) << "read " << k << ": nothing has arrived before read 3";
    stamps.push_back(r ? r->t : -1.0);
    s.step();
  }
  // Read k happens after k steps and shows the state at (k - 1) dt; three ticks late: (k - 4) dt,
  // the first reading (stamped 0, at read 3) and every one after it once, in order.
  for (int k = 4; k < 10; ++k) EXPECT_NEAR(stamps[k], (k - 4) * s.timestep(), 1e-12) << k;
  EXPECT_EQ(stamps[3], 0.0) << "the first reading, three ticks late";
  ActuatorDelay line(2, Eigen::VectorXd::Constant(1, -1.0));
  EXPECT_EQ(line.pass(Eigen::VectorXd::Constant(1, 0.0))[0], -1.0);
  EXPECT_EQ(line.pass(Eigen::VectorXd::Constant(1, 1.0))[0], -1.0);
  EXPECT_EQ(line.pass(Eigen::VectorXd::Constant(1, 2.0))[0], 0.0);
  EXPECT_EQ(line.pass(Eigen::VectorXd::Constant(1, 3.0))[0], 1.0);
}

TEST(SensorModel, TheGyroBiasWalkDriftsTheYawOnly) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.gyroBiasWalk = 1e-3;  // large, to see it
  Simulation s(kModel, {});
  SensorModel sensors(s, p);
  controllers::SensorReadings r;
  for (int k = 0; k < 3000; ++k) r = *sensors.read(s);
  const Eigen::Quaterniond e = s.imu().orientation.conjugate() * r.imu.orientation;
  const Eigen::Vector3d v = Eigen::AngleAxisd(e).angle() * Eigen::AngleAxisd(e).axis();
  EXPECT_GT(std::abs(v.z()), 1e-5) << "rad: yaw drifted";
  EXPECT_LT(std::hypot(v.x(), v.y()), 1e-3 * std::abs(v.z()) + 1e-12) << "roll and pitch did not";
}

// Sample standard deviation.
double spread(const std::vector<double>& x) {
  double mean = 0.0, squares = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  for (double v : x) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(x.size() - 1));
}

// The attitude error of a reading in the sensor's frame, as a rotation vector [rad].
Eigen::Vector3d attitudeError(const Simulation& s, const controllers::SensorReadings& r) {
  const Eigen::AngleAxisd e(s.imu().orientation.conjugate() * r.imu.orientation);
  return e.angle() * e.axis();
}

TEST(SensorModel, EncoderOffsetsAreConstantPerJointAndDrawnPerRunFromTheSeed) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.encoderOffset = 1e-3;  // [rad]
  Simulation s(kModel, {});
  SensorModel a(s, p), b(s, p);
  p.seed = 2;
  SensorModel c(s, p);
  const controllers::SensorReadings ideal = a.ideal(s);
  const Eigen::VectorXd first = a.read(s)->q - ideal.q;
  for (int k = 0; k < 10; ++k) EXPECT_EQ(a.read(s)->q - ideal.q, first) << "constant over the run";
  EXPECT_EQ(b.read(s)->q - ideal.q, first) << "the same seed, the same offsets";
  EXPECT_GT((c.read(s)->q - ideal.q - first).norm(), 1e-4) << "another seed, other offsets";
  const std::vector<double> offsets(first.data(), first.data() + first.size());
  EXPECT_GT(spread(offsets), 0.5e-3) << "24 joints: their spread is of the std's order";
  EXPECT_LT(spread(offsets), 1.6e-3);
}

TEST(SensorModel, RollPitchBiasTiltsTheAttitudeOnlyAndWalks) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.attitudeBias = 1e-2;  // [rad], large, to see it
  Simulation s(kModel, {});
  SensorModel constant(s, p);
  const Eigen::Vector3d bias = attitudeError(s, *constant.read(s));
  EXPECT_GT(bias.head<2>().norm(), 1e-4) << "roll/pitch biased";
  EXPECT_LT(std::abs(bias.z()), 1e-12) << "about the sensor's x and y, not its z";
  for (int k = 0; k < 100; ++k) EXPECT_LT((attitudeError(s, *constant.read(s)) - bias).norm(), 1e-12);
  const controllers::SensorReadings ideal = constant.ideal(s), biased = *constant.read(s);
  EXPECT_EQ(biased.imu.gyro, ideal.imu.gyro) << "the rates are the gyro's, not the attitude filter's";

  // The walk: per reading the tilt moves by N(0, walk^2 dt) about x and y, nothing about z.
  p = SensorModelParameters::ideal();
  p.attitudeBiasWalk = 1e-2;  // [rad/sqrt(s)]
  SensorModel walking(s, p);
  std::vector<double> steps;
  Eigen::Vector3d last = attitudeError(s, *walking.read(s));
  for (int k = 0; k < 4000; ++k) {
    const Eigen::Vector3d e = attitudeError(s, *walking.read(s));
    steps.push_back((e - last).x()), steps.push_back((e - last).y());
    EXPECT_LT(std::abs(e.z()), 1e-9);
    last = e;
  }
  EXPECT_NEAR(spread(steps), p.attitudeBiasWalk * std::sqrt(s.timestep()),
              0.05 * p.attitudeBiasWalk * std::sqrt(s.timestep()))
      << "rad per reading (one time step: the simulation did not step, the readings come one dt apart)";
}

TEST(SensorModel, MisalignmentTurnsAttitudeRatesAndAccelerationsAlike) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.misalignment = 1e-2;  // [rad]
  Simulation s(kModel, {});
  for (int k = 0; k < 50; ++k) s.step();
  s.setExternalForce("torso", {30.0, -20.0, 0.0});  // a motion, so that the rates are not zero
  for (int k = 0; k < 20; ++k) s.step();
  SensorModel sensors(s, p);
  const controllers::SensorReadings r = *sensors.read(s), ideal = sensors.ideal(s);
  // The sensor's frame in the site's: M = R_site^T R_reading.
  const Eigen::Quaterniond m = ideal.imu.orientation.conjugate() * r.imu.orientation;
  EXPECT_GT(Eigen::AngleAxisd(m).angle(), 1e-3) << "turned";
  EXPECT_GT(ideal.imu.gyro.norm(), 1e-3) << "rad/s: the torso moves";
  const Eigen::Matrix3d toSensor = m.conjugate().toRotationMatrix();
  EXPECT_LT((r.imu.gyro - toSensor * ideal.imu.gyro).norm(), 1e-12) << "rates in the turned frame";
  EXPECT_LT((r.imu.accelerometer - toSensor * ideal.imu.accelerometer).norm(), 1e-12) << "accelerations too";
}

TEST(SensorModel, AccelerometerBiasAndForceTorqueOffsetsAreConstant) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.accelerometerBias = 0.05;  // [m/s^2]
  p.forceOffset = 3.0;         // [N]
  p.torqueOffset = 0.2;        // [N m]
  Simulation s(kModel, {});
  for (int k = 0; k < 200; ++k) s.step();
  SensorModel sensors(s, p);
  const controllers::SensorReadings ideal = sensors.ideal(s);
  const controllers::SensorReadings first = *sensors.read(s);
  const Eigen::Vector3d accelerometer = first.imu.accelerometer - ideal.imu.accelerometer;
  const Eigen::Vector3d force = first.feet[1].force - ideal.feet[1].force;
  const Eigen::Vector3d torque = first.feet[1].torque - ideal.feet[1].torque;
  EXPECT_GT(accelerometer.norm(), 1e-3);
  EXPECT_GT(force.norm(), 0.1);
  EXPECT_GT(torque.norm(), 1e-3);
  EXPECT_GT((first.feet[0].force - ideal.feet[0].force - force).norm(), 0.1) << "each sensor its own offset";
  for (int k = 0; k < 50; ++k) {
    const controllers::SensorReadings r = *sensors.read(s);
    EXPECT_LT((r.imu.accelerometer - ideal.imu.accelerometer - accelerometer).norm(), 1e-12);
    EXPECT_LT((r.feet[1].force - ideal.feet[1].force - force).norm(), 1e-9);
    EXPECT_LT((r.feet[1].torque - ideal.feet[1].torque - torque).norm(), 1e-9);
  }
}

TEST(SensorModel, ForceTorqueZeroDriftIsARandomWalk) {
  SensorModelParameters p = SensorModelParameters::ideal();
  p.forceDrift = 2.0;   // [N/sqrt(s)]
  p.torqueDrift = 0.1;  // [N m/sqrt(s)]
  Simulation s(kModel, {});
  SensorModel sensors(s, p);
  const controllers::SensorReadings ideal = sensors.ideal(s);
  std::vector<double> forceSteps, torqueSteps;
  controllers::SensorReadings last = *sensors.read(s);
  for (int k = 0; k < 4000; ++k) {
    const controllers::SensorReadings r = *sensors.read(s);
    for (int i = 0; i < 3; ++i) {
      forceSteps.push_back(r.feet[0].force[i] - last.feet[0].force[i]);
      torqueSteps.push_back(r.feet[0].torque[i] - last.feet[0].torque[i]);
    }
    last = r;
  }
  const double root = std::sqrt(s.timestep());
  EXPECT_NEAR(spread(forceSteps), p.forceDrift * root, 0.05 * p.forceDrift * root) << "N per reading";
  EXPECT_NEAR(spread(torqueSteps), p.torqueDrift * root, 0.05 * p.torqueDrift * root) << "N m per reading";
  EXPECT_GT((last.feet[0].force - ideal.feet[0].force).norm(), 0.1) << "N: the zero wandered off";
}

}  // namespace
}  // namespace wpg::sim
