// The drive model of the series-elastic joints (Simulation::setDrives, parameters.h): each part
// alone acts as specified. Coulomb friction is MuJoCo's frictionloss on the motor hinge (the
// constraint's force reaches it while the motor moves), viscous friction its damping, the play a
// dead zone of the spring (the spring's and the correction's torques sum to -K dz(delta)), the
// torque-speed limit the actuator's force range of each step; the rigid joints keep theirs.
#include <gtest/gtest.h>

#include <algorithm>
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

// The pads' joint equalities and their forces [N] on the plates' slide joints.
struct PadRow {
  int dof = -1;
  double force = 0.0;
};
std::vector<PadRow> padRows(const Simulation& s) {
  const mjModel& m = s.model();
  const mjData& d = s.data();
  std::vector<PadRow> rows;
  for (int e = 0; e < m.neq; ++e) {
    if (m.eq_type[e] != mjEQ_JOINT) continue;
    PadRow row;
    row.dof = m.jnt_dofadr[m.eq_obj1id[e]];
    for (int i = 0; i < d.nefc; ++i) {
      if (d.efc_type[i] == mjCNSTR_EQUALITY && d.efc_id[i] == e) row.force = d.efc_force[i];
    }
    rows.push_back(row);
  }
  return rows;
}

double padStiffness(const Simulation& s, int dof, const SolePads& pads) {
  const int geom = s.model().body_geomadr[s.model().dof_bodyid[dof]];
  return pads.modulus * 4.0 * s.model().geom_size[3 * geom] * s.model().geom_size[3 * geom + 1] / pads.thickness;
}

SolePads sponge() {
  SolePads pads;
  pads.modulus = 4e5;  // [Pa]
  pads.thickness = 0.01;
  pads.lossFactor = 0.2;
  return pads;
}

// Standing on LOLA's sponge pads: each pad's force over its compression is E A / h within 1 %,
// the four pads carry the robot but their plates, and a sole sinks by what such a pad sinks.
TEST(SolePads, EachPadIsItsSpringAndTheRobotSinksByWhatThePadSinks) {
  const SolePads pads = sponge();
  Simulation s(kElastic, {});
  s.setSolePads(pads);
  for (int k = 0; k < 4000; ++k) s.step();
  const mjModel& m = s.model();
  const std::vector<PadRow> rows = padRows(s);
  ASSERT_EQ(rows.size(), 4u) << "a pad under each heel and toe";
  double total = 0.0, plates = 0.0;
  int loaded = 0;
  for (const PadRow& row : rows) {
    total -= row.force;
    plates += m.body_mass[m.dof_bodyid[row.dof]];
    const double q = s.data().qpos[m.jnt_qposadr[m.dof_jntid[row.dof]]];  // compression [m]
    if (q < 1e-6) continue;  // a pad carrying next to nothing: its ratio is noise
    const double k = padStiffness(s, row.dof, pads);
    EXPECT_NEAR(-row.force / q, k, 0.01 * k) << "N/m, pad dof " << row.dof;
    ++loaded;
  }
  EXPECT_GE(loaded, 2) << "both heels";
  EXPECT_NEAR(total, (mj_getTotalmass(&m) - plates) * 9.81, 2.0) << "N: at rest";
  Simulation lumped(kElastic, {});
  for (int k = 0; k < 4000; ++k) lumped.step();
  const double sink = lumped.soleCenter(planner::Side::kLeft).z() - s.soleCenter(planner::Side::kLeft).z();
  EXPECT_GT(sink, 0.1e-3) << "m: a 10 mm sponge pad under about 290 N per foot sinks 0.17 mm";
  EXPECT_LT(sink, 0.25e-3) << "m";
}

// While the robot settles onto its pads, each pad's force is the spring, the damper and the row's
// added mass of MuJoCo's soft constraint: f = -(k q + c q' + m_a q''), m_a = d / ((1 - d) A), with
// q and q' those the step starts from and q'' its acceleration.
TEST(SolePads, ThePadForceIsItsSpringAndDamper) {
  const SolePads pads = sponge();
  Simulation s(kElastic, {});
  s.setSolePads(pads);
  const mjModel& m = s.model();
  const double footArea = 0.186 * 0.16 + 0.08 * 0.16;  // [m^2], lola_elastic.xml
  const double omega = std::sqrt(pads.modulus * footArea / pads.thickness / (0.5 * mj_getTotalmass(&m)));
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < 300; ++k) {
    std::vector<double> q, v;  // the state the step starts from, which its forces are made of
    for (const PadRow& row : padRows(s)) {
      q.push_back(s.data().qpos[m.jnt_qposadr[m.dof_jntid[row.dof]]]);
      v.push_back(s.data().qvel[row.dof]);
    }
    s.step();
    const std::vector<PadRow> rows = padRows(s);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const PadRow& row = rows[i];
      const double a = s.data().qacc[row.dof];
      const double stiffness = padStiffness(s, row.dof, pads);
      const double addedMass = 0.9 / (0.1 * m.dof_invweight0[row.dof]);
      const double model = -(stiffness * q[i] + pads.lossFactor * stiffness / omega * v[i] + addedMass * a);
      worst = std::max(worst, std::abs(row.force - model));
      largest = std::max(largest, std::abs(row.force));
    }
  }
  EXPECT_GT(largest, 100.0) << "N: the pads take the load";
  EXPECT_LT(worst, 1e-6 * largest) << "N";
}

std::vector<mjtNum> equalities(const Simulation& s) {
  const mjModel& m = s.model();
  std::vector<mjtNum> v(m.eq_solref, m.eq_solref + mjNREF * m.neq);
  v.insert(v.end(), m.eq_solimp, m.eq_solimp + mjNIMP * m.neq);
  return v;
}

// Too stiff or too damped a pad for the 1 ms step is refused by name and changes nothing; modulus 0
// locks the plates again as the MJCF does; the rigid model has no pads to set.
TEST(SolePads, WhatTheStepCannotHoldIsRefusedAndModulusZeroLocks) {
  SolePads rubber = sponge(), damped = sponge();
  rubber.modulus = 4e6;     // [Pa] solid rubber
  damped.lossFactor = 1.0;  // a damping compound
  Simulation s(kElastic, {});
  const std::vector<mjtNum> mjcf = equalities(s);
  for (const SolePads& pads : {rubber, damped}) {
    try {
      s.setSolePads(pads);
      ADD_FAILURE() << "no error for E " << pads.modulus << " Pa, eta " << pads.lossFactor;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("too stiff or too damped"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("_pad'"), std::string::npos) << e.what() << ": names the pad";
    }
    EXPECT_EQ(equalities(s), mjcf) << "a refused call changes nothing";
  }
  s.setSolePads(sponge());
  EXPECT_NE(equalities(s), mjcf);
  SolePads off = sponge();
  off.modulus = 0.0;
  s.setSolePads(off);
  EXPECT_EQ(equalities(s), mjcf) << "modulus 0: the MJCF's lock";
  off.modulus = -1.0;
  EXPECT_THROW(s.setSolePads(off), InvalidArgumentError);
  Simulation rigid(kRoot + "/models/lola/lola.xml", {});
  const std::vector<mjtNum> before(rigid.model().geom_solref, rigid.model().geom_solref + mjNREF * rigid.model().ngeom);
  rigid.setSolePads(sponge());
  EXPECT_EQ(padRows(rigid).size(), 0u);
  for (int i = 0; i < mjNREF * rigid.model().ngeom; ++i) EXPECT_EQ(rigid.model().geom_solref[i], before[i]);
}

// A model error's mj_setConst recomputes body_invweight0; the plates' contacts stay regularised as
// their segments' (a 0.2 kg plate's own value would make the floor's contact 25 times softer).
TEST(SolePads, ThePlatesContactsStayTheSegmentsAfterAModelError) {
  Simulation s(kElastic, {});
  ModelError error;
  error.bodies = {BodyError{"left_foot", 1.1, Eigen::Vector3d::Zero()}};
  s.applyModelError(error);
  const mjModel& m = s.model();
  for (const char* name : {"left_heel_pad", "left_toe_pad", "right_heel_pad", "right_toe_pad"}) {
    const int plate = mj_name2id(&m, mjOBJ_BODY, name);
    ASSERT_GE(plate, 0) << name;
    EXPECT_EQ(m.body_invweight0[2 * plate], m.body_invweight0[2 * m.body_parentid[plate]]) << name;
  }
}

}  // namespace
}  // namespace wpg::sim
