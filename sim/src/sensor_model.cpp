#include "wpg/sim/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace wpg::sim {
namespace {

/// exp of a rotation vector.
Eigen::Quaterniond rotation(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace

double GaussianNoise::next() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  double u1;
  do {
    u1 = static_cast<double>(engine_() >> 11) * kScale;
  } while (u1 <= 0.0);
  const double u2 = static_cast<double>(engine_() >> 11) * kScale;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  hasSpare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

// The per-run generator's seed: another stream than the white noise's for the same seed.
constexpr std::uint64_t kCalibrationStream = 0x9e3779b97f4a7c15ULL;

SensorModel::SensorModel(const Simulation& s, const SensorModelParameters& parameters)
    : p_(parameters), noise_(parameters.seed), calibration_(parameters.seed ^ kCalibrationStream) {
  if (p_.sensorDelay < 0 || p_.actuatorDelay < 0) throw InvalidArgumentError("SensorModel: negative delay");
  const mjModel& m = s.model();
  for (int a = 0; a < m.nu; ++a) {
    const char* name = mj_id2name(&m, mjOBJ_ACTUATOR, a);
    if (!name) throw InputError(s.modelPath() + ": actuator " + std::to_string(a) + " has no name");
    jointPos_.push_back(s.sensor(std::string(name) + "_pos"));
    jointVel_.push_back(s.sensor(std::string(name) + "_vel"));
    // A series-elastic joint: the encoder is on the link side, past the spring.
    const bool elastic = s.springOf(m.actuator_trnid[2 * a]) >= 0;
    springPos_.push_back(elastic ? s.sensor(std::string(name) + "_spring_pos") : -1);
    springVel_.push_back(elastic ? s.sensor(std::string(name) + "_spring_vel") : -1);
  }
  imuOrientation_ = s.sensor("imu_orientation");
  imuGyro_ = s.sensor("imu_gyro");
  imuAccelerometer_ = s.sensor("imu_accelerometer");
  for (int f = 0; f < 2; ++f) {
    const std::string side = f == 0 ? "left" : "right";
    force_[f] = s.sensor(side + "_ankle_force");
    torque_[f] = s.sensor(side + "_ankle_torque");
    for (int c = 0; c < 4; ++c) switches_[f][c] = s.sensor(side + "_switch_" + controllers::kSoleCornerNames[c]);
  }
  drawCalibration();
  controllers::SensorReadings empty;
  empty.q.resize(m.nu);
  empty.qdot.resize(m.nu);
  delayLine_.assign(static_cast<std::size_t>(p_.sensorDelay) + 1, empty);
}

// Every per-run error, always drawn in this order (a zero std gives a zero error).
void SensorModel::drawCalibration() {
  auto draw = [&](double std) { return std * calibration_.next(); };
  auto draw3 = [&](double std) { return Eigen::Vector3d(draw(std), draw(std), draw(std)); };
  encoderOffset_.resize(static_cast<Eigen::Index>(jointPos_.size()));
  for (Eigen::Index a = 0; a < encoderOffset_.size(); ++a) encoderOffset_[a] = draw(p_.encoderOffset);
  attitudeBias_.x() = draw(p_.attitudeBias);
  attitudeBias_.y() = draw(p_.attitudeBias);
  misalignment_ = rotation(draw3(p_.misalignment));
  accelerometerBias_ = draw3(p_.accelerometerBias);
  for (int f = 0; f < 2; ++f) {
    forceZero_[f] = draw3(p_.forceOffset);
    torqueZero_[f] = draw3(p_.torqueOffset);
  }
}

void SensorModel::readIdeal(const Simulation& s, controllers::SensorReadings& r) const {
  const mjModel& m = s.model();
  const mjData& d = s.data();
  auto value = [&](int sensor) { return d.sensordata + m.sensor_adr[sensor]; };
  r.t = s.sensorTime();
  for (int a = 0; a < m.nu; ++a) {
    r.q[a] = *value(jointPos_[a]) + (springPos_[a] < 0 ? 0.0 : *value(springPos_[a]));
    r.qdot[a] = *value(jointVel_[a]) + (springVel_[a] < 0 ? 0.0 : *value(springVel_[a]));
  }
  const mjtNum* q = value(imuOrientation_);
  r.imu.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  r.imu.gyro = Eigen::Map<const Eigen::Vector3d>(value(imuGyro_));
  r.imu.accelerometer = Eigen::Map<const Eigen::Vector3d>(value(imuAccelerometer_));
  for (int f = 0; f < 2; ++f) {
    // MuJoCo reports what the child (the foot) exerts on its parent, in the site frame; the
    // sensor gives the wrench the foot receives from below: the negative.
    r.feet[f].force = -Eigen::Map<const Eigen::Vector3d>(value(force_[f]));
    r.feet[f].torque = -Eigen::Map<const Eigen::Vector3d>(value(torque_[f]));
    for (int c = 0; c < 4; ++c) r.feet[f].switches[c] = *value(switches_[f][c]) > p_.switchForce;
  }
}

controllers::SensorReadings SensorModel::ideal(const Simulation& s) const {
  controllers::SensorReadings r;
  r.q.resize(s.model().nu);
  r.qdot.resize(s.model().nu);
  readIdeal(s, r);
  return r;
}

double SensorModel::noisy(double std) { return std > 0.0 ? std * noise_.next() : 0.0; }

Eigen::Vector3d SensorModel::noisy3(double std) {
  const double x = noisy(std), y = noisy(std);
  return {x, y, noisy(std)};
}

// The ideal readings, then what the sensors add to them.
void SensorModel::measure(const Simulation& s, controllers::SensorReadings& r) {
  readIdeal(s, r);
  // The time since the last reading: one control period, which may span several physics steps
  // (a whole number of them, so that one step per reading gives exactly the time step).
  const long steps = reads_ > 0 ? std::max(1L, std::lround((r.t - lastTime_) / s.timestep())) : 1L;
  const double dt = static_cast<double>(steps) * s.timestep();
  lastTime_ = r.t;
  for (int a = 0; a < r.q.size(); ++a) {
    double q = r.q[a] + encoderOffset_[a] + noisy(p_.encoderNoise);
    if (p_.encoderResolution > 0.0) q = p_.encoderResolution * std::round(q / p_.encoderResolution);
    r.q[a] = q;
    r.qdot[a] += noisy(p_.encoderRateNoise);
  }
  measureImu(dt, r);
  // F/T: noise, then the sensor's first-order low-pass (cut-off ftCutoff).
  const double alpha = p_.ftCutoff > 0.0 ? 1.0 - std::exp(-2.0 * M_PI * p_.ftCutoff * dt) : 1.0;
  for (int f = 0; f < 2; ++f) {
    forceZero_[f] += std::sqrt(dt) * noisy3(p_.forceDrift);
    torqueZero_[f] += std::sqrt(dt) * noisy3(p_.torqueDrift);
    const Eigen::Vector3d force = r.feet[f].force + forceZero_[f] + noisy3(p_.forceNoise);
    const Eigen::Vector3d torque = r.feet[f].torque + torqueZero_[f] + noisy3(p_.torqueNoise);
    if (!filtered_) forceFilter_[f] = force, torqueFilter_[f] = torque;
    forceFilter_[f] += alpha * (force - forceFilter_[f]);
    torqueFilter_[f] += alpha * (torque - torqueFilter_[f]);
    r.feet[f].force = faults_.ftDropout[f] ? Eigen::Vector3d::Zero() : forceFilter_[f];
    r.feet[f].torque = faults_.ftDropout[f] ? Eigen::Vector3d::Zero() : torqueFilter_[f];
  }
  filtered_ = true;
}

// The IMU: the sensor frame is the site's turned by the misalignment. The gyro's bias walks and
// the attitude output drifts in yaw by its vertical part; roll and pitch, gravity-aided, carry
// their bias (a tilt of the sensed vertical about the sensor's x and y axes, as an accelerometer
// bias tilts it; walking too), which turns with the robot, not with the world.
void SensorModel::measureImu(double dt, controllers::SensorReadings& r) {
  const Eigen::Quaterniond truth = r.imu.orientation * misalignment_;
  gyroBias_ += std::sqrt(dt) * noisy3(p_.gyroBiasWalk);
  yawDrift_ += dt * (truth * gyroBias_).z();
  if (p_.attitudeBiasWalk > 0.0) {
    attitudeBias_.x() += std::sqrt(dt) * noisy(p_.attitudeBiasWalk);
    attitudeBias_.y() += std::sqrt(dt) * noisy(p_.attitudeBiasWalk);
  }
  const Eigen::Quaterniond tilt = rotation(Eigen::Vector3d(attitudeBias_.x(), attitudeBias_.y(), 0.0));
  r.imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yawDrift_, Eigen::Vector3d::UnitZ())) * truth * tilt *
                      rotation(noisy3(p_.attitudeNoise)) * rotation(faults_.attitudeBias);
  r.imu.orientation.normalize();
  const Eigen::Matrix3d toSensor = misalignment_.conjugate().toRotationMatrix();
  r.imu.gyro = toSensor * r.imu.gyro + gyroBias_ + faults_.gyroBias + noisy3(p_.gyroNoise);
  r.imu.accelerometer = toSensor * r.imu.accelerometer + accelerometerBias_ + noisy3(p_.accelerometerNoise);
}

const controllers::SensorReadings* SensorModel::read(const Simulation& s) {
  const std::size_t n = delayLine_.size();
  measure(s, delayLine_[static_cast<std::size_t>(reads_) % n]);
  ++reads_;
  if (reads_ < static_cast<long>(n)) return nullptr;  // the first reading is still on its way
  // The oldest entry of the ring: written sensorDelay reads ago.
  return &delayLine_[static_cast<std::size_t>(reads_) % n];
}

const Eigen::VectorXd& ActuatorDelay::pass(const Eigen::VectorXd& command) {
  const std::size_t n = line_.size();
  line_[static_cast<std::size_t>(ticks_) % n] = command;
  ++ticks_;
  return line_[static_cast<std::size_t>(ticks_) % n];
}

}  // namespace wpg::sim
