#pragma once
// The robot's sensors between the simulation and the controller: the MJCF sensors (encoders,
// IMU, ankle F/T, contact switches) read every tick and made into what LOLA's would deliver:
// white noise per channel, the gyro's bias random walk (its vertical part drifts the IMU's yaw),
// a roll/pitch bias (constant per run plus a random walk) of the IMU's gravity-aided attitude, its
// mounting misalignment (attitude, rates and accelerations are those of the turned frame), an
// accelerometer bias, encoder calibration offsets and quantisation, F/T zero offsets and their
// drift (a random walk), the F/T's first-order low-pass, switches closing above a force, and a
// transport delay in ticks. The encoders read the
// link side: on a series-elastic joint, the motor angle plus the spring's deflection (LOLA's
// joints carry absolute angle sensors at the output besides the motor encoders). Seeded: the same
// seed gives the same readings. Parameters: SensorModelParameters (parameters.h).

#include <array>
#include <random>
#include <vector>

#include "wpg/controllers/sensor_readings.h"
#include "wpg/sim/parameters.h"
#include "wpg/sim/simulation.h"

namespace wpg::sim {

/// N(0, 1) samples from a 64-bit Mersenne twister by the Box-Muller transform (the same numbers
/// on every standard library).
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

class SensorModel {
 public:
  /// Looks up the sensors of `simulation`'s model (InputError naming the model and a missing one).
  SensorModel(const Simulation& simulation, const SensorModelParameters& parameters);

  /// Reads the sensors now (time stamp: the time their values describe, Simulation::sensorTime)
  /// and returns what reaches the controller this tick: the readings of sensorDelay ticks ago,
  /// nullptr for the first sensorDelay ticks (the line starts empty: nothing has arrived yet).
  const controllers::SensorReadings* read(const Simulation& simulation);

  /// Faults from now on (disturbances.h): a foot's F/T reads zero; the IMU reads biased.
  struct Faults {
    std::array<bool, 2> ftDropout = {false, false};          ///< left, right
    Eigen::Vector3d gyroBias = Eigen::Vector3d::Zero();      ///< [rad/s]
    Eigen::Vector3d attitudeBias = Eigen::Vector3d::Zero();  ///< [rad], rotation vector, IMU frame
  };
  void setFaults(const Faults& faults) { faults_ = faults; }

  /// Noise-free readings of the sensors now, for tests.
  controllers::SensorReadings ideal(const Simulation& simulation) const;

 private:
  void readIdeal(const Simulation& simulation, controllers::SensorReadings& out) const;
  void measure(const Simulation& simulation, controllers::SensorReadings& out);

  void drawCalibration();
  double noisy(double std);            // N(0, std), no draw for std 0 (the stream stays as it was)
  Eigen::Vector3d noisy3(double std);  // three, x first
  void measureImu(double dt, controllers::SensorReadings& out);

  SensorModelParameters p_;
  Faults faults_;
  GaussianNoise noise_;
  // The per-run errors, drawn once from their own generator (calibration_).
  GaussianNoise calibration_;
  Eigen::VectorXd encoderOffset_;                                     // [rad] per actuator
  Eigen::Vector2d attitudeBias_ = Eigen::Vector2d::Zero();            // [rad] roll, pitch; walks
  Eigen::Quaterniond misalignment_ = Eigen::Quaterniond::Identity();  // IMU frame in the site's
  Eigen::Vector3d accelerometerBias_ = Eigen::Vector3d::Zero();       // [m/s^2]
  std::array<Eigen::Vector3d, 2> forceZero_, torqueZero_;             // [N], [N m] per foot; drift
  std::vector<int> jointPos_, jointVel_;                              // per actuator: its joint's encoder
  std::vector<int> springPos_, springVel_;                            // and its spring's deflection (-1: rigid joint)
  int imuOrientation_, imuGyro_, imuAccelerometer_;
  int force_[2], torque_[2];
  int switches_[2][4];
  Eigen::Vector3d gyroBias_ = Eigen::Vector3d::Zero();
  double yawDrift_ = 0.0;
  bool filtered_ = false;  // the F/T filter holds a value
  std::array<Eigen::Vector3d, 2> forceFilter_, torqueFilter_;
  std::vector<controllers::SensorReadings> delayLine_;  // ring of sensorDelay + 1
  long reads_ = 0;
  double lastTime_ = 0.0;  // time stamp of the last reading [s]
};

/// Commands reach the servos actuatorDelay ticks late (the position targets the servos hold
/// until the first one arrives: `initial`).
class ActuatorDelay {
 public:
  ActuatorDelay(int ticks, const Eigen::VectorXd& initial) : line_(ticks + 1, initial) {}
  /// Puts this tick's command in, returns the one that reaches the servos now.
  const Eigen::VectorXd& pass(const Eigen::VectorXd& command);

 private:
  std::vector<Eigen::VectorXd> line_;
  long ticks_ = 0;
};

}  // namespace wpg::sim
