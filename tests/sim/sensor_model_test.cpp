// The sensor model: ideal readings are the MJCF sensors, the noise is seeded and of the stated
// size, encoders are quantised, the F/T filter is first order with its cut-off, the delay is
// whole ticks, the switches tell which corners touch.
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
  const SensorModelParameters p = lolaSensors();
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

}  // namespace
}  // namespace wpg::sim
