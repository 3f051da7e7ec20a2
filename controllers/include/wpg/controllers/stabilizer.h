#pragma once
// ZMP force feedback of the SIK layer (hybrid position/force control, simplified): from the
// foot force/torque sensors and the planned ZMP it modifies the IK targets.
//
//  - Desired contact: the planned ZMP; in double support each foot's desired centre of pressure
//    is the point of its sole closest to the planned ZMP, the normal force split by where the
//    planned ZMP lies between the feet. References are taken relative to the feet where they
//    really are (a foot that landed 2 cm short moves its desired centre of pressure with it).
//  - Torso-inclination feedback: the desired ZMP moves by K_phi e + K_omega w (tilt error and
//    torso angular velocity from the IMU), towards where the torso leans.
//  - Foot admittance: each loaded foot turns about its roll and pitch axes at
//    K_a (tau_measured - tau_desired), the rotation leaking back to the plan with T_a.
//  - Force distribution (double support): the feet move apart vertically at
//    K_f (df_measured - df_desired), leaking with T_f.
//  - CoM-ZMP feedback (Kajita et al. 2010): the CoM target moves at
//    K_zmp (p_measured - p_planned) + K_com (c_planned - c_measured), leaking with T_c.
//  - Re-anchoring: all targets move with the offset of the real loaded feet from the planned ones
//    (weighted by the planned load share, filtered with anchorTime).
//
// | field            | unit        | meaning                                         |
// |------------------|-------------|-------------------------------------------------|
// | torsoTiltGain    | m/rad       | K_phi, desired ZMP shift per torso tilt error    |
// | torsoRateGain    | m s/rad     | K_omega, desired ZMP shift per torso tilt rate   |
// | maxZmpShift      | m           | bound of the torso feedback's ZMP shift          |
// | admittance       | rad/(N m s) | K_a, foot rotation rate per torque error         |
// | admittanceLeak   | s           | T_a                                              |
// | forceGain        | m/(N s)     | K_f, foot height rate per normal-force error     |
// | forceLeak        | s           | T_f                                              |
// | landingGain      | m/(N s)     | K_land, rise rate of a swing foot loaded early   |
// | zmpGain          | 1/s         | K_zmp, CoM target rate per ZMP error             |
// | comGain          | 1/s         | K_com, CoM target rate per CoM error (> K_zmp)   |
// | zmpLeak          | s           | T_c                                              |
// | maxRotation      | rad         | bound of the foot rotation modification          |
// | maxComShift      | m           | bound of the CoM modification                    |
// | maxHeightShift   | m           | bound of the feet's height difference (DS)       |
// | minLoad          | N           | a foot with less normal force is not controlled |
// | anchorTime       | s           | filter of the re-anchoring to the real feet (0: off) |
// | swingAnchorTime  | s           | a swing foot's anchor decays with it (0: keeps it)   |

#include <Eigen/Geometry>

#include "wpg/controllers/inverse_kinematics.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/simulation.h"

namespace wpg::controllers {

struct StabilizerParameters {
  double torsoTiltGain = 0.1;
  double torsoRateGain = 0.01;
  double maxZmpShift = 0.05;
  double admittance = 0.001;
  double admittanceLeak = 0.5;
  double forceGain = 2e-5;
  double forceLeak = 0.5;
  double landingGain = 1e-3;
  double zmpGain = 1.0;
  double comGain = 4.0;
  double zmpLeak = 1.0;
  double maxRotation = 0.15;
  double maxComShift = 0.05;
  double maxHeightShift = 0.02;
  double minLoad = 50.0;
  double anchorTime = 0.3;
  double swingAnchorTime = 0.2;
};

class Stabilizer {
 public:
  Stabilizer(const planner::RobotParameters& robot, const StabilizerParameters& parameters)
      : robot_(robot), parameters_(parameters) {}

  /// Modifies `targets` (planned for `sample`) from the sensors of `simulation`; call once per
  /// control step of length dt [s].
  void update(const planner::PatternSample& sample, const sim::Simulation& simulation, double dt, IkTargets& targets);

  /// The desired ZMP of the last update (x, y) [m]: the planned ZMP moved with the real loaded
  /// feet and by the torso-inclination feedback — what the force feedback makes the ZMP follow.
  const Eigen::Vector2d& desiredZmp() const { return desiredZmp_; }

 private:
  const planner::RobotParameters& robot_;
  StabilizerParameters parameters_;
  Eigen::Vector2d footRotation_[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // roll, pitch
  double footHeight_ = 0.0;             // left minus right, split half each
  double landingLift_[2] = {0.0, 0.0};  // early-landing give of each foot [m]
  Eigen::Vector2d comShift_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d desiredZmp_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d footAnchor_[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

}  // namespace wpg::controllers
