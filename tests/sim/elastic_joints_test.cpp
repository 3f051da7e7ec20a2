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
  mj_fullM(&m, dense.data(), s.data().qM);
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

// Halving the time step: the robot standing on its elastic legs squats by 0.1 rad at the knees
// over 0.3 s and holds; knee link angle and spring deflection, pelvis height at 1 ms, 0.5 ms and
// the reference 0.25 ms. The 1 ms run is within 1 mrad and 1 mm of the reference (the torso
// errors compared are tenths of a degree, 1.7 mrad), and the 0.5 ms run is closer still.
TEST(ElasticJoints, HalvingTheTimeStepConverges) {
  struct Trace {
    std::vector<double> knee, deflection, pelvis;
  };
  auto run = [](double dt) {
    Simulation s(kElastic, {});
    s.setTimestep(dt);
    const mjModel& m = s.model();
    Eigen::VectorXd home = Eigen::Map<const Eigen::VectorXd>(s.data().ctrl, m.nu);
    const int knee = s.joint("left_knee"), spring = s.springOf(knee);
    Trace trace;
    const int perMs = static_cast<int>(std::lround(0.001 / dt));
    for (int k = 0; k < 800 * perMs; ++k) {
      const double t = s.time(), ramp = std::clamp((t - 0.1) / 0.3, 0.0, 1.0);
      Eigen::VectorXd target = home;
      for (const char* side : {"left", "right"}) {
        target[s.actuator(std::string(side) + "_knee")] += 0.1 * ramp;
        target[s.actuator(std::string(side) + "_hip_pitch")] -= 0.05 * ramp;
        target[s.actuator(std::string(side) + "_ankle_pitch")] -= 0.05 * ramp;
      }
      s.setTargets(target);
      s.step();
      if ((k + 1) % perMs == 0) {
        trace.knee.push_back(s.linkAngle(knee));
        trace.deflection.push_back(s.data().qpos[m.jnt_qposadr[spring]]);
        trace.pelvis.push_back(s.basePosition().z());
      }
    }
    return trace;
  };
  const Trace coarse = run(0.001), half = run(0.0005), reference = run(0.00025);
  auto maxDifference = [](const std::vector<double>& a, const std::vector<double>& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
  };
  const double knee1 = maxDifference(coarse.knee, reference.knee), knee2 = maxDifference(half.knee, reference.knee);
  const double spring1 = maxDifference(coarse.deflection, reference.deflection),
               spring2 = maxDifference(half.deflection, reference.deflection);
  const double pelvis1 = maxDifference(coarse.pelvis, reference.pelvis),
               pelvis2 = maxDifference(half.pelvis, reference.pelvis);
  EXPECT_LT(knee1, 1e-3) << "rad";
  EXPECT_LT(spring1, 1e-3) << "rad";
  EXPECT_LT(pelvis1, 1e-3) << "m";
  EXPECT_LT(knee2, knee1);
  EXPECT_LT(spring2, spring1);
  EXPECT_LT(pelvis2, pelvis1);
  RecordProperty("knee_error_1ms_rad", std::to_string(knee1));
  RecordProperty("knee_error_05ms_rad", std::to_string(knee2));
  RecordProperty("deflection_error_1ms_rad", std::to_string(spring1));
  RecordProperty("pelvis_error_1ms_m", std::to_string(pelvis1));
}

}  // namespace
}  // namespace wpg::sim
