// The drive model of the series-elastic joints (Simulation::setDrives, parameters.h): each part
// alone acts as specified. Coulomb friction is MuJoCo's frictionloss on the motor hinge (the
// constraint's force reaches it while the motor moves), viscous friction its damping, the play a
// dead zone of the spring (the spring's and the correction's torques sum to -K dz(delta)), the
// torque-speed limit the actuator's force range of each step; the rigid joints keep theirs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "wpg/sim/simulation.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
const std::string kElastic = kRoot + "/models/lola/lola_elastic.xml";

TEST(DriveTorqueRange, PeakUpToTheCornerThenTheVoltageLineBrakingAtThePeak) {
  DriveParameters d;
  d.noLoadSpeed = 9.0;
  d.cornerSpeed = 5.0;
  auto range = [&](double speed) { return driveTorqueRange(-400.0, 400.0, speed, d); };
  EXPECT_EQ(range(0.0), Eigen::Vector2d(-400.0, 400.0));
  EXPECT_EQ(range(4.9), Eigen::Vector2d(-400.0, 400.0)) << "below the corner: the peak both ways";
  EXPECT_NEAR(range(7.0)[1], 200.0, 1e-9) << "N m: driving, halfway down the line";
  EXPECT_EQ(range(7.0)[0], -400.0) << "braking: the peak";
  EXPECT_NEAR(range(-7.0)[0], -200.0, 1e-9) << "the other way round";
  EXPECT_EQ(range(-7.0)[1], 400.0);
  EXPECT_EQ(range(9.5)[1], 0.0) << "beyond the no-load speed it cannot drive";
  EXPECT_EQ(driveTorqueRange(-400.0, 400.0, 20.0, DriveParameters{}), Eigen::Vector2d(-400.0, 400.0)) << "no limit";
}

// The servo's control: q_d + share (kv / kp) qdot_d, qdot_d the targets' change over the time
// between two calls; a servo without velocity feedback (kv 0) gets the target itself.
TEST(DriveModel, TheServosVelocityLoopFollowsTheTargetsRate) {
  for (const double share : {1.0, 0.5, 0.0}) {
    Simulation s(kElastic, {});
    DriveParameters d;
    d.velocityFeedforward = share;
    s.setDrives(d);
    const mjModel& m = s.model();
    const int knee = s.actuator("left_knee");
    const double lead = -m.actuator_biasprm[mjNBIAS * knee + 2] / m.actuator_gainprm[mjNGAIN * knee];
    EXPECT_NEAR(lead, 100.0 / 3e4, 1e-12) << "s: kv / kp of the MJCF";
    Eigen::VectorXd targets = s.targets();
    s.setTargets(targets);
    for (int k = 0; k < 3; ++k) s.step();
    targets[knee] += 0.003;  // 1 rad/s over the three steps
    s.setTargets(targets);
    EXPECT_NEAR(s.data().ctrl[knee], targets[knee] + share * lead * 0.003 / (3 * s.timestep()), 1e-12);
    EXPECT_EQ(s.targets()[knee], targets[knee]) << "the position target itself";
  }
}

// The elastic robot standing, its left knee target moving at 1 rad/s (a swing-like motion of the
// motor side), with one part of the drive model on.
struct MovingKnee {
  explicit MovingKnee(const DriveParameters& drives) : s(kElastic, {}) {
    s.setDrives(drives);
    knee = s.actuator("left_knee");
    motor = s.model().jnt_dofadr[s.model().actuator_trnid[2 * knee]];
    spring = s.model().jnt_dofadr[s.springOf(s.model().actuator_trnid[2 * knee])];
  }
  void step() {
    Eigen::VectorXd targets = s.targets();
    targets[knee] += 1.0 * s.timestep();
    s.setTargets(targets);
    s.step();
  }
  Simulation s;
  int knee = -1, motor = -1, spring = -1;
};

TEST(DriveModel, CoulombFrictionOpposesTheMotorsMotionWithItsValue) {
  DriveParameters d;
  d.coulombFriction = 4.0;  // [N m]
  MovingKnee k(d);
  const mjModel& m = k.s.model();
  EXPECT_EQ(m.dof_frictionloss[k.motor], 4.0);
  EXPECT_EQ(m.dof_frictionloss[k.spring], 0.0) << "the spring has none";
  for (int i = 0; i < 200; ++i) k.step();
  // The friction row of the motor hinge: its force opposes the motion, at the friction's value.
  const mjData& data = k.s.data();
  double friction = NAN;
  for (int r = 0; r < data.nefc; ++r) {
    if (data.efc_type[r] == mjCNSTR_FRICTION_DOF && data.efc_id[r] == k.motor) friction = data.efc_force[r];
  }
  ASSERT_GT(data.qvel[k.motor], 0.5) << "rad/s: the motor moves";
  EXPECT_LT(friction, -0.9 * 4.0) << "N m (MuJoCo's friction is soft: within 10 %)";
  EXPECT_GE(friction, -4.0 - 1e-9);
}

TEST(DriveModel, ViscousFrictionIsTheMotorHingesDamping) {
  DriveParameters d;
  d.viscousFriction = 2.0;  // [N m s/rad]
  MovingKnee k(d);
  for (int i = 0; i < 200; ++i) k.step();
  const mjData& data = k.s.data();
  EXPECT_GT(data.qvel[k.motor], 0.5);
  // MuJoCo's damper force of the last step: -b qdot at the step's start; qvel is after it.
  EXPECT_NEAR(data.qfrc_damper[k.motor], -2.0 * data.qvel[k.motor], 0.05 * 2.0 * data.qvel[k.motor]);
  EXPECT_EQ(k.s.model().dof_damping[k.spring], 40.0) << "N m s/rad: the spring keeps its damping";
}

TEST(DriveModel, BacklashIsADeadZoneOfTheSpring) {
  DriveParameters d;
  d.backlash = 4e-3;  // [rad], large, so that some springs sit inside the play and some outside
  Simulation s(kElastic, {});
  s.setDrives(d);
  const mjModel& m = s.model();
  int inside = 0, outside = 0;
  for (int k = 0; k < 300; ++k) {
    std::vector<double> before(m.nq);
    for (int i = 0; i < m.nq; ++i) before[i] = s.data().qpos[i];
    s.step();
    for (int a = 0; a < m.nu; ++a) {
      const int spring = s.springOf(m.actuator_trnid[2 * a]);
      if (spring < 0) continue;
      const double delta = before[m.jnt_qposadr[spring]], half = 0.5 * d.backlash;
      const double deadZone = delta > half ? delta - half : delta < -half ? delta + half : 0.0;
      const int dof = m.jnt_dofadr[spring];
      const double torque = s.data().qfrc_spring[dof] + s.data().qfrc_applied[dof];
      EXPECT_NEAR(torque, -m.jnt_stiffness[spring] * deadZone, 1e-9 * m.jnt_stiffness[spring]) << a << " at " << k;
      (std::abs(delta) < half ? inside : outside) += 1;
    }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
}

TEST(DriveModel, TheTorqueSpeedLimitSetsEachStepsForceRangeAndTheRigidJointsKeepTheirs) {
  DriveParameters d;
  d.noLoadSpeed = 1.2;  // [rad/s], low, so that the moving knee meets it
  d.cornerSpeed = 0.5;
  MovingKnee k(d);
  const mjModel& m = k.s.model();
  const int toe = k.s.actuator("left_toe");
  const double toeHigh = m.actuator_forcerange[2 * toe + 1];
  for (int i = 0; i < 300; ++i) {
    const double speed = k.s.data().qvel[k.motor];
    k.step();
    const Eigen::Vector2d expected = driveTorqueRange(-400.0, 400.0, speed, d);
    EXPECT_EQ(m.actuator_forcerange[2 * k.knee], expected[0]);
    EXPECT_EQ(m.actuator_forcerange[2 * k.knee + 1], expected[1]);
    EXPECT_LE(k.s.data().actuator_force[k.knee], expected[1] + 1e-9);
  }
  EXPECT_LT(m.actuator_forcerange[2 * k.knee + 1], 400.0) << "the knee moved beyond the corner speed";
  EXPECT_EQ(m.actuator_forcerange[2 * toe + 1], toeHigh) << "the toe is rigid: no drive model";
  k.s.setDrives({});
  EXPECT_EQ(m.actuator_forcerange[2 * k.knee + 1], 400.0) << "back to the MJCF's";
}

// The pads: standing, every sole contact point carries force / penetration = the pad's k / 4
// (E A / h shared by a segment's four corners), and the robot sinks by what such a pad sinks.
TEST(SolePads, EachContactIsThePadsSpringAndTheRobotSinksByWhatThePadSinks) {
  SolePads pads;
  pads.modulus = 4e5;  // [Pa]
  pads.thickness = 0.01;
  pads.lossFactor = 2.0;  // well damped, so that it settles
  Simulation s(kElastic, {});
  s.setSolePads(pads);
  for (int k = 0; k < 8000; ++k) s.step();
  const mjModel& m = s.model();
  const mjData& d = s.data();
  double total = 0.0;
  int heel = 0;
  for (int i = 0; i < d.ncon; ++i) {
    const mjContact& c = d.contact[i];
    const int geom = std::max(c.geom[0], c.geom[1]);  // the floor is geom 0
    mjtNum force[6];
    mj_contactForce(&m, &d, i, force);
    total += force[0];
    const double area = 4.0 * m.geom_size[3 * geom] * m.geom_size[3 * geom + 1];
    const double k = pads.modulus * area / pads.thickness / 4.0;
    EXPECT_NEAR(force[0] / -c.dist, k, 0.01 * k) << "N/m, contact " << i;
    heel += std::string(mj_id2name(&m, mjOBJ_GEOM, geom)).find("heel") != std::string::npos;
  }
  EXPECT_EQ(heel, 8) << "on the softer pads all four heel corners of each foot carry";
  EXPECT_NEAR(total, mj_getTotalmass(&m) * 9.81, 1.0) << "N: at rest";
  // The ankle's height: the sole's site sinks by the pad's compression under its share of the load.
  Simulation hard(kElastic, {});
  for (int k = 0; k < 3000; ++k) hard.step();
  const double sink = hard.soleCenter(planner::Side::kLeft).z() - s.soleCenter(planner::Side::kLeft).z();
  EXPECT_GT(sink, 0.05e-3) << "m: softer than the MJCF's contact";
  EXPECT_LT(sink, 0.5e-3) << "m: tenths of a millimetre, as a 10 mm sponge pad under 294 N";
}

}  // namespace
}  // namespace wpg::sim
