#pragma once
// Resolved-rate inverse kinematics of the SIK layer: task velocities plus feedback on the task
// errors, by damped least squares on MuJoCo's Jacobians, with a posture gradient in the null
// space, integrated to joint position targets.
//
// Tasks (18): both feet 6D (reference point = sole centre site, orientation of the heel body),
// full-body CoM 3D, torso orientation 3D. The toe joints follow the planned toe angle directly.
// Unknowns: the floating base (6) and the other 22 joints.
//
//   dq_0 = J^T (J J^T + lambda^2 I)^-1 (xdot_d + K e) + N (-k_posture (q - q_home) + g_limits)
//   dq   = dq_0 + N d_arms,   N = I - J^T (J J^T + lambda^2 I)^-1 J,
//
// g_limits pushes a joint closer than limitMargin to a limit away from it (rate up to limitGain
// at the limit). d_arms moves the arm joints (shoulders, elbows) against the vertical angular
// momentum L_z of dq_0 about the CoM (the paper's arms are not in the task space):
//   d_arms = -k_arms a L_z / (a^T a + mu),   a_j = dL_z / d qdot_j (arm joints only),
// with mu = armRegularisation; both terms act in the tasks' null space.
//
// Gains: IkParameters (parameters.h).

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "wpg/controllers/parameters.h"
#include "wpg/controllers/robot_model.h"

namespace wpg::controllers {

/// A pose and its velocity in the world frame.
struct PoseTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         ///< [m/s]
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();  ///< [rad/s]
};

struct IkTargets {
  PoseTarget leftFoot, rightFoot;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d comVelocity = Eigen::Vector3d::Zero();
  Eigen::Quaterniond torso = Eigen::Quaterniond::Identity();
  Eigen::Vector3d torsoRate = Eigen::Vector3d::Zero();  ///< its angular velocity (feed-forward) [rad/s]
  double leftToe = 0.0, rightToe = 0.0;                 ///< toe-joint angles [rad]
};

/// The IK on its own copy of the model state (the commanded configuration, not the measured one).
class ResolvedRateIk {
 public:
  /// Starts from the configuration qpos (model.nq values, e.g. the estimated state); the
  /// posture task pulls towards it.
  ResolvedRateIk(const RobotModel& robot, const Eigen::VectorXd& qpos, const IkParameters& parameters);
  ~ResolvedRateIk();
  ResolvedRateIk(const ResolvedRateIk&) = delete;
  ResolvedRateIk& operator=(const ResolvedRateIk&) = delete;

  /// One step of length dt [s]: moves the commanded configuration towards the targets.
  void step(const IkTargets& targets, double dt);

  /// Joint position targets in the model's actuator order [rad], of the last step.
  const Eigen::VectorXd& actuatorTargets() const { return targets_; }

  /// Current task errors of the commanded configuration: largest foot position error [m], CoM
  /// error [m], largest orientation error [rad].
  struct Errors {
    double foot = 0.0, com = 0.0, orientation = 0.0;
  };
  Errors errors(const IkTargets& targets) const;

  /// Vertical angular momentum about the CoM of the last step's commanded motion, with and
  /// without the arms' null-space motion [N m s].
  struct Momentum {
    double withArms = 0.0, withoutArms = 0.0;
  };
  const Momentum& verticalMomentum() const { return momentum_; }

 private:
  const mjModel& model_;
  ModelData data_;
  IkParameters parameters_;
  int leftSole_, rightSole_, leftFoot_, rightFoot_, torso_, root_;
  int leftToeQ_, rightToeQ_, leftToeV_, rightToeV_;
  Eigen::VectorXd home_;  // qpos of the start

  // Workspace of step(), sized once, so the control loop does not allocate.
  // Task rows fixed at compile time, so that J J^T and its factor are small fixed-size products.
  static constexpr int kTasks = 18;
  template <int Rows>
  using RowMatrix = Eigen::Matrix<double, Rows, Eigen::Dynamic, Eigen::RowMajor>;
  RowMatrix<kTasks> J_;
  RowMatrix<3> jp_, jr_;
  Eigen::Matrix<double, kTasks, 1> xdot_, projected_;
  Eigen::Matrix<double, kTasks, kTasks> JJt_;
  Eigen::LDLT<Eigen::Matrix<double, kTasks, kTasks>> solver_;
  Eigen::VectorXd dq_, posture_, targets_;
  std::vector<int> armDofs_;
  Eigen::VectorXd armGradient_;
  static constexpr int kArmGradientSteps = 10;  // the arms' a is recomputed every 10 steps
  int stepsSinceArmGradient_ = 0;
  Momentum momentum_;

  /// L_z about the CoM of the commanded configuration moving at qdot [N m s].
  double verticalMomentumOf(const Eigen::VectorXd& qdot);

  void updateActuatorTargets();
};

}  // namespace wpg::controllers
