// The compliant robot (models/lola/lola_elastic.xml): series-elastic leg joints, their sensors,
// their modes against the time step, and convergence when the time step is halved.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "wpg/sim/sensor_model.h"
#include "wpg/sim/simulation.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
const std::string kRigid = kRoot + "/models/lola/lola.xml";
const std::string kElastic = kRoot + "/models/lola/lola_elastic.xml";

std::vector<std::string> legJoints(bool elasticOnly) {
  std::vector<std::string> names;
  for (const char* side : {"left", "right"}) {
    for (const char* j : {"hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"}) {
      names.push_back(std::string(side) + "_" + j);
    }
    if (!elasticOnly) names.push_back(std::string(side) + "_toe");
  }
  return names;
}

TEST(ElasticJoints, HipsKneesAndAnklesAreSeriesElasticTheRestIsRigid) {
  Simulation rigid(kRigid, {}), elastic(kElastic, {});
  EXPECT_FALSE(rigid.elastic());
  EXPECT_TRUE(elastic.elastic());
  const mjModel& m = elastic.model();
  for (const std::string& name : legJoints(true)) {
    const int spring = elastic.springOf(elastic.joint(name));
    ASSERT_GE(spring, 0) << name;
    EXPECT_GE(m.jnt_stiffness[spring], 1e4) << name << " N m/rad";
    EXPECT_LE(m.jnt_stiffness[spring], 1e5) << name << " N m/rad";
    EXPECT_GT(m.dof_damping[m.jnt_dofadr[spring]], 0.0) << name;
    EXPECT_EQ(m.jnt_stiffness[elastic.joint(name)], 0.0) << name << ": the motor side carries no spring";
  }
  for (const char* name : {"left_toe", "right_toe", "pelvis_yaw", "left_elbow", "head_pitch"}) {
    EXPECT_LT(elastic.springOf(elastic.joint(name)), 0) << name;
  }
  // The same actuators, and at zero deflection the same kinematics as the nominal robot.
  ASSERT_EQ(m.nu, rigid.model().nu);
  for (int a = 0; a < m.nu; ++a) {
    EXPECT_STREQ(mj_id2name(&m, mjOBJ_ACTUATOR, a), mj_id2name(&rigid.model(), mjOBJ_ACTUATOR, a));
  }
  for (const char* site : {"left_sole_site", "right_toe_tip_site", "imu", "rmt"}) {
    EXPECT_LT((elastic.sitePosition(site) - rigid.sitePosition(site)).norm(), 1e-12) << site;
  }
}

TEST(ElasticJoints, TheEncodersReadTheLinkSide) {
  Simulation s(kElastic, {});
  const mjModel& m = s.model();
  mjData& d = const_cast<mjData&>(s.data());
  const int knee = s.joint("left_knee"), spring = s.springOf(knee);
  d.qpos[m.jnt_qposadr[knee]] += 0.01;
  d.qpos[m.jnt_qposadr[spring]] = 0.003;
  d.qvel[m.jnt_dofadr[knee]] = 0.2;
  d.qvel[m.jnt_dofadr[spring]] = -0.05;
  mj_forward(&m, &d);
  const double link = d.qpos[m.jnt_qposadr[knee]] + 0.003;
  EXPECT_NEAR(s.linkAngle(knee), link, 1e-15);
  const SensorModel sensors(s, SensorModelParameters::ideal());
  const controllers::SensorReadings r = sensors.ideal(s);
  const int a = s.actuator("left_knee");
  EXPECT_NEAR(r.q[a], link, 1e-12) << "rad";
  EXPECT_NEAR(r.qdot[a], 0.15, 1e-12) << "rad/s";
}

/// One joint's motor and spring hinges as a two-degree-of-freedom oscillator: the inertia felt
/// with the rest of the (floating) robot free, the servo's and the spring's stiffness and damping.
struct JointModes {
  std::string name;
  Eigen::Matrix2d inertia, stiffness, damping;
  /// Undamped mode frequencies [Hz].
  Eigen::Vector2d frequencies() const {
    Eigen::EigenSolver<Eigen::Matrix2d> e(inertia.inverse() * stiffness);
    Eigen::Vector2d f = e.eigenvalues().real().cwiseSqrt() / (2.0 * M_PI);
    if (f[0] > f[1]) std::swap(f[0], f[1]);
    return f;
  }
  /// Spectral radius of one step of MuJoCo's Euler integrator (damping implicit, stiffness
  /// explicit): v+ = v + h M'^-1 (-K q - D v), q+ = q + h v+, M' = M + h D.
  double stepRadius(double h) const {
    const Eigen::Matrix2d inv = (inertia + h * damping).inverse(), I = Eigen::Matrix2d::Identity();
    Eigen::Matrix4d A;
    A << I - h * h * inv * stiffness, h * (I - h * inv * damping), -h * inv * stiffness, I - h * inv * damping;
    return Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues().cwiseAbs().maxCoeff();
  }
};

std::vector<JointModes> jointModes(const Simulation& s) {
  const mjModel& m = s.model();
  std::vector<mjtNum> dense(static_cast<std::size_t>(m.nv * m.nv));
  mj_fullM(&m, &s.data(), dense.data());
  const Eigen::MatrixXd M = Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(dense.data(), m.nv, m.nv);
  const Eigen::MatrixXd Minv = M.inverse();
  std::vector<JointModes> modes;
  for (const std::string& name : legJoints(true)) {
    const int motor = s.joint(name), spring = s.springOf(motor);
    const int i = m.jnt_dofadr[motor], j = m.jnt_dofadr[spring];
    JointModes jm;
    jm.name = name;
    Eigen::Matrix2d block;
    block << Minv(i, i), Minv(i, j), Minv(j, i), Minv(j, j);
    jm.inertia = block.inverse();
    const double kp = m.actuator_gainprm[mjNGAIN * s.actuator(name)];
    jm.stiffness << kp, 0.0, 0.0, m.jnt_stiffness[spring];
    jm.damping << m.dof_damping[i], 0.0, 0.0, m.dof_damping[j];
    modes.push_back(jm);
  }
  return modes;
}

// The time step resolves or damps every joint mode: one Euler step shrinks every mode of every
// elastic joint (spectral radius < 1, with the foot in the air, where the link inertia is least).
// The same analysis finds an unstable mode at 4 ms: it can fail.
TEST(ElasticJoints, EveryJointModeIsStableAtTheModelsTimeStep) {
  Simulation s(kElastic, {});
  const double h = s.timestep();
  ASSERT_DOUBLE_EQ(h, 0.001);
  double worst = 0.0, coarse = 0.0, fastest = 0.0;
  for (const JointModes& jm : jointModes(s)) {
    const double radius = jm.stepRadius(h);
    EXPECT_LT(radius, 1.0) << jm.name;
    worst = std::max(worst, radius);
    coarse = std::max(coarse, jm.stepRadius(4.0 * h));
    fastest = std::max(fastest, jm.frequencies()[1]);
    RecordProperty(jm.name + "_modes_hz",
                   std::to_string(jm.frequencies()[0]) + " " + std::to_string(jm.frequencies()[1]));
  }
  EXPECT_GT(coarse, 1.0) << "at 4 ms some mode grows";
  RecordProperty("worst_step_radius", std::to_string(worst));
  RecordProperty("fastest_mode_hz", std::to_string(fastest));
}

// The analysis predicts MuJoCo: with ten times the stiffness it finds a growing mode at 1 ms. The
// robot in the air (1 m up, falling freely for 0.2 s: the free-floating modes the analysis looks
// at), each spring deflected by 1e-4 rad: with the shipped stiffness the deflections die out
// (below 1e-4 rad), with ten times they grow past 0.01 rad or MuJoCo gives up (a warning).
TEST(ElasticJoints, TheModeAnalysisPredictsTheSimulation) {
  for (const double scale : {1.0, 10.0}) {
    Simulation s(kElastic, {});
    ModelError stiffer;
    stiffer.source = "test";
    stiffer.jointStiffnessScale = scale;
    if (scale != 1.0) s.applyModelError(stiffer);
    double radius = 0.0;
    for (const JointModes& jm : jointModes(s)) radius = std::max(radius, jm.stepRadius(s.timestep()));
    s.translateRobot({0.0, 0.0, 1.0});
    const mjModel& m = s.model();
    mjData& d = const_cast<mjData&>(s.data());
    std::vector<int> springs;
    for (const std::string& name : legJoints(true)) springs.push_back(m.jnt_qposadr[s.springOf(s.joint(name))]);
    for (int q : springs) d.qpos[q] += 1e-4;
    bool diverged = false;  // MuJoCo met a bad number: step() throws
    try {
      for (int k = 0; k < 200; ++k) s.step();
    } catch (const SimulationError&) {
      diverged = true;
    }
    double largest = 0.0;
    for (int q : springs) largest = std::max(largest, std::isfinite(d.qpos[q]) ? std::abs(d.qpos[q]) : 1e9);
    const bool grew = diverged || largest > 0.01;
    EXPECT_EQ(radius > 1.0, grew) << "stiffness x" << scale << ": step radius " << radius << ", deflection " << largest;
    if (radius <= 1.0) {
      EXPECT_LT(largest, 1e-4) << "rad";
    }
  }
}

}  // namespace
}  // namespace wpg::sim
