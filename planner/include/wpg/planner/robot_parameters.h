#pragma once
// Parameters of the robot that the planner uses (SI units throughout), loaded from
// models/<robot>/robot.yaml by wpg::config.
//
// | symbol        | field                        | unit   | meaning                                              |
// |---------------|------------------------------|--------|------------------------------------------------------|
// | m_t           | torsoMass                    | kg     | point mass of the reduced model torso (RMT)          |
// | m_F           | footMass                     | kg     | point mass of each foot (incl. toe)                  |
// | g             | gravity                      | m/s^2  | magnitude of gravity, acting along -z                |
// | Theta_t       | torsoInertia                 | kg m^2 | torso inertia about the RMT (torso frame)            |
// | L_foot        | foot.length                  | m      | length of the flat foot, heel to toe tip             |
// |               | foot.width                   | m      | width of the sole                                    |
// |               | foot.heelLength              | m      | heel segment length (toe segment: L_foot - this)     |
// |               | foot.ankleForward            | m      | ankle axis ahead of the heel end of the sole         |
// | l1..l7        | leg.l[0..6]                  | m      | simplified sagittal leg model, eqs. (1)-(3)          |
// | phi_A limits  | leg.ankle                    | rad    | ankle flexion range                                  |
// | phi_K limits  | leg.knee                     | rad    | knee flexion range                                   |
// | phi_H limits  | leg.hip                      | rad    | hip flexion range                                    |
// |               | reach.stepLength             | m      | longest horizontal travel of a swing foot per step   |
// |               | reach.stepHeight             | m      | largest |dz| between consecutive footholds            |
// |               | reach.minWidth               | m      | least lateral distance of the feet (stance frame)    |
// |               | reach.maxWidth               | m      | largest lateral distance of the feet (stance frame)  |
// |               | comHeight                    | m      | CoM height above the stance sole for z_t,des (3.1)   |
// | z_t,safety    | torsoHeightSafety            | m      | margin kept to z_t,min and z_t,max (Stage 3.2)       |
// |               | zmpSafety                    | m      | support polygon shrunk by this margin (Stage 2)      |

#include <Eigen/Core>
#include <array>

namespace wpg::planner {

/// A closed interval [min, max].
struct Range {
  double min = 0.0;
  double max = 0.0;
};

struct FootGeometry {
  double length = 0.0;        ///< L_foot [m]
  double width = 0.0;         ///< [m]
  double heelLength = 0.0;    ///< [m]; the toe segment is length - heelLength
  double ankleForward = 0.0;  ///< ankle axis ahead of the heel end [m]

  double toeLength() const { return length - heelLength; }
};

/// The simplified sagittal leg model of Fig. 6 (left) and its joint limits.
struct LegModel {
  std::array<double, 7> l{};  ///< l1..l7 [m]
  Range ankle;                ///< phi_A [rad]
  Range knee;                 ///< phi_K [rad]
  Range hip;                  ///< phi_H [rad]
};

/// Limits of the foothold sequences the robot accepts (checked when a scenario is loaded).
struct StepReach {
  double stepLength = 0.0;  ///< [m]
  double stepHeight = 0.0;  ///< [m]
  double minWidth = 0.0;    ///< [m]
  double maxWidth = 0.0;    ///< [m]
};

struct RobotParameters {
  double torsoMass = 0.0;                                  ///< m_t [kg]
  double footMass = 0.0;                                   ///< m_F [kg]
  double gravity = 0.0;                                    ///< g [m/s^2]
  Eigen::Matrix3d torsoInertia = Eigen::Matrix3d::Zero();  ///< Theta_t [kg m^2]
  FootGeometry foot;
  LegModel leg;
  StepReach reach;
  double comHeight = 0.0;          ///< [m]
  double torsoHeightSafety = 0.0;  ///< z_t,safety [m]
  double zmpSafety = 0.0;          ///< [m]

  /// m = m_t + 2 m_F [kg].
  double totalMass() const { return torsoMass + 2.0 * footMass; }
};

}  // namespace wpg::planner
