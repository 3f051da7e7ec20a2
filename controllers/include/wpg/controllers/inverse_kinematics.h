#pragma once
// Resolved-rate inverse kinematics of the SIK layer: task velocities plus feedback on the task
// errors, by damped least squares on MuJoCo's Jacobians, with a posture gradient in the null
// space, integrated to joint position targets.
//
// Tasks (18): both feet 6D (reference point = sole centre site, orientation of the heel body),
// full-body CoM 3D, torso orientation 3D. The toe joints follow the planned toe angle directly.
// Unknowns: the floating base (6) and the other 22 joints.
//
//   dq = J^T (J J^T + lambda^2 I)^-1 (xdot_d + K e) + (I - J^+ J) (-k_posture (q - q_home))
//
// | field          | unit  | meaning                                              |
// |----------------|-------|------------------------------------------------------|
// | footGain       | 1/s   | feedback gain on the foot position/orientation error  |
// | comGain        | 1/s   | feedback gain on the CoM error                        |
// | torsoGain      | 1/s   | feedback gain on the torso orientation error          |
// | damping        | 1     | lambda of the damped least squares                    |
// | postureGain    | 1/s   | null-space pull towards the home posture              |

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <string>

namespace wpg::controllers {

struct IkParameters {
  double footGain = 50.0;
  double comGain = 30.0;
  double torsoGain = 30.0;
  double damping = 0.02;
  double postureGain = 2.0;
};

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
  double leftToe = 0.0, rightToe = 0.0;  ///< toe-joint angles [rad]
};

/// The IK on its own copy of the model state (the commanded configuration, not the measured one).
class ResolvedRateIk {
 public:
  /// Starts from the configuration in `start` (e.g. the simulation's initial state).
  ResolvedRateIk(const mjModel& model, const mjData& start, const IkParameters& parameters);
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

 private:
  const mjModel& model_;
  mjData* data_;
  IkParameters parameters_;
  int leftSole_, rightSole_, leftFoot_, rightFoot_, torso_, root_;
  int leftToeQ_, rightToeQ_, leftToeV_, rightToeV_;
  Eigen::VectorXd home_;  // qpos of the start

  // Workspace of step(), sized once, so the control loop does not allocate.
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  static constexpr int kTasks = 18;
  RowMatrix J_, jp_, jr_;
  Eigen::Matrix<double, kTasks, 1> xdot_, projected_;
  Eigen::Matrix<double, kTasks, kTasks> JJt_;
  Eigen::LDLT<Eigen::Matrix<double, kTasks, kTasks>> solver_;
  Eigen::VectorXd dq_, posture_, targets_;

  void updateActuatorTargets();
};

}  // namespace wpg::controllers
