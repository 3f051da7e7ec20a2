#pragma once
// State estimation from the sensor readings and the nominal model only.
//
//  - Base (pelvis) orientation: the IMU's attitude through the encoders of the joints between
//    pelvis and IMU, R_base = Rz(delta) R_imu R_bi^T (R_bi: the IMU in the base frame from the
//    nominal kinematics). The yaw offset delta is set at the start so that the feet's mean yaw is
//    the plan's, and then pulled (time constant yawTime) towards keeping the yaw each standing
//    foot had at its touchdown: the IMU's yaw drift does not accumulate. And in roll and pitch,
//    R_base = R_tilt Rz(delta) R_imu R_bi^T (the torso's likewise): R_tilt = Rx(a) Ry(b), roll and
//    pitch only, is pulled (time constant tiltTime) towards turning the sole of every foot flat on
//    the ground (its four contact switches closed, loaded above contactForce) level,
//    load-weighted (a small turn w of the world moves a sole's normal n by w x n, and
//    w = (n_y, -n_x, 0) makes it vertical): the ground under a flat foot is
//    level, as all of wpg's terrain is. The IMU's roll/pitch bias and its mounting misalignment
//    then do not tilt the estimated vertical, and the leg odometry does not climb by the step
//    length times that tilt at every step.
//  - Contact per foot: F/T normal force above contactForce, or above switchForce with a switch closed.
//  - Leg odometry: a foot in contact does not slip, and the point of its sole under its centre of
//    pressure c_f (from its F/T wrench, on the sole plane, clamped to the sole; on the toe segment
//    when ahead of the toe joint) is the one it turns about when it rolls (heel strike, toe-off, a
//    corner): that point is at rest. With p_f = c_f in the base frame and v_f its velocity there
//    from the encoder rates (base at rest), the base velocity is
//      v_base = -(R_base v_f + w_base x R_base p_f),
//    load-weighted over the feet in contact, w_base from the gyro minus the rates of the joints
//    between base and IMU. The base position is its time integral (trapezoidal): at each
//    touchdown the new foot simply joins the sum, which hands the odometry over.
//  - The IMU between and beyond contacts: the base velocity is predicted from the accelerometer,
//    for the IMU's own point, p_k = v_(k-1) + dt (R_imu f + g) (f the specific force), and pulled
//    towards the leg odometry's there with the time constant tau (velocityFusionTime):
//    v_k = p_k + (dt / tau) (v_odometry - p_k); tau = 0 takes the odometry's alone. The base's
//    is the IMU's minus (w_base x R_base p_imu + R_base v_imu,rel): the IMU's lever and the joints
//    between. A foot's odometry is wrong while it strikes or bounces (it is not at rest under its
//    centre of pressure), and tau smooths those ticks out. With no foot in contact, v_k = p_k: in
//    the air the base falls as the IMU says (a coast at the last velocity would fly up by g t^2 / 2;
//    docs/results.md, "The estimate through a late landing's bounces").
//  - CoM, foot poses, F/T frames and the feet's masses below the sensors: the nominal model at the
//    estimated configuration.
// Parameters: EstimatorParameters (parameters.h).

#include <Eigen/Geometry>
#include <array>

#include "wpg/controllers/estimated_state.h"
#include "wpg/controllers/parameters.h"
#include "wpg/controllers/robot_model.h"
#include "wpg/controllers/sensor_readings.h"

namespace wpg::controllers {

class StateEstimator {
 public:
  StateEstimator(const RobotModel& model, const EstimatorParameters& parameters);

  /// The first readings: defines the estimated world frame by the feet's mid-sole point
  /// `midSole` [m] and their mean yaw `yaw` [rad] (where the plan starts).
  const EstimatedState& initialise(const SensorReadings& readings, const Eigen::Vector3d& midSole, double yaw);
  /// Every later tick. wpg::InvalidArgumentError for readings of the wrong size or a time stamp
  /// that does not increase.
  const EstimatedState& update(const SensorReadings& readings);

  const EstimatedState& state() const { return state_; }
  /// The nominal model's qpos at the estimated state (floating base included).
  const Eigen::VectorXd& configuration() const { return configuration_; }

 private:
  struct FootIds {
    int body = -1, toe = -1, sole = -1, tip = -1, ft = -1;
    std::array<int, 4> switches{};
    Eigen::Vector3d toeOffset = Eigen::Vector3d::Zero();  // toe joint in the foot body frame [m]
    double soleHeight = 0.0;                              // sole plane in the F/T frame (z) [m]
    double heelEnd = 0.0, toeEnd = 0.0, halfWidth = 0.0;  // sole in the F/T frame (x, y) [m]
  };

  void relativeKinematics(const SensorReadings& r);
  void orient(const Eigen::Quaterniond& imu);
  void footWrenches(const SensorReadings& r);
  /// The rolling point of a foot (base frame) and its velocity with the base at rest.
  void rollingPoint(int f, const SensorReadings& r, Eigen::Vector3d& point, Eigen::Vector3d& velocity);
  double footYaw(int f) const;  // in the world [rad]
  double odometryWeight(int f) const;
  bool correctYaw(double dt, const Eigen::Quaterniond& imu);  // true: the orientation changed
  /// R_tilt turned by the share `gain` in [0, 1] of the flat feet's tilt; true: it changed.
  bool correctTilt(double gain, const Eigen::Quaterniond& imu);
  Eigen::Matrix3d correction() const;  // R_tilt Rz(delta)
  void legOdometry(const SensorReadings& r, double dt);
  Eigen::Vector3d imuFromBase() const;  // the IMU's velocity minus the base's, world [m/s]
  void fillState(const SensorReadings& r);

  Eigen::Vector3d sitePosition(int site) const;
  Eigen::Matrix3d siteFrame(int site) const;
  Eigen::Matrix3d bodyFrame(int body) const;

  const mjModel& m_;
  ModelData data_;
  EstimatorParameters p_;
  int root_, rootQ_, imu_, torso_;
  std::array<FootIds, 2> ids_;
  std::array<double, 2> touchdownYaw_ = {0.0, 0.0};  // each standing foot's yaw at its touchdown [rad]
  std::array<bool, 2> contact_ = {false, false};     // of the previous tick
  Eigen::VectorXi jointQ_, jointV_;                  // qpos / qvel address of each actuator's joint
  double yawOffset_ = 0.0;                           // delta [rad]
  Eigen::Vector2d tilt_ = Eigen::Vector2d::Zero();   // R_tilt = Rx(tilt_x) Ry(tilt_y) [rad]
  bool initialised_ = false;
  Eigen::Matrix3d base_ = Eigen::Matrix3d::Identity();                  // R_base
  Eigen::Vector3d baseRate_ = Eigen::Vector3d::Zero();                  // w_base, world [rad/s]
  Eigen::Vector3d imuVelocity_ = Eigen::Vector3d::Zero();               // the IMU's, world [m/s] (fused)
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacobian_;  // workspace of rollingPoint (mj_jac layout)
  EstimatedState state_;
  Eigen::VectorXd configuration_;
};

}  // namespace wpg::controllers
