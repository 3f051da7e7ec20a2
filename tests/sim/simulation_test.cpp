#include "wpg/sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <string>

#include "wpg/config/yaml_config.h"
#include "wpg/planner/kinematic_limits.h"
#include "wpg/planner/zmp.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
const std::string kModel = kRoot + "/models/lola/lola.xml";

planner::RobotParameters lola() { return config::loadRobotParameters(kRoot + "/models/lola/robot.yaml"); }

TEST(LolaModel, JointsMassHeightAndFeet) {
  Simulation s(kModel, {});
  const mjModel& m = s.model();
  const std::vector<std::string> expected = {
      "left_hip_yaw",        "left_hip_roll",      "left_hip_pitch", "left_knee",
      "left_ankle_pitch",    "left_ankle_roll",    "left_toe",       "right_hip_yaw",
      "right_hip_roll",      "right_hip_pitch",    "right_knee",     "right_ankle_pitch",
      "right_ankle_roll",    "right_toe",          "pelvis_yaw",     "pelvis_roll",
      "left_shoulder_pitch", "left_shoulder_roll", "left_elbow",     "right_shoulder_pitch",
      "right_shoulder_roll", "right_elbow",        "head_yaw",       "head_pitch"};
  ASSERT_EQ(m.nu, 24);
  for (const auto& name : expected) EXPECT_NO_THROW(s.actuator(name)) << name;
  double mass = 0.0;
  for (int b = 0; b < m.nbody; ++b) mass += m.body_mass[b];
  EXPECT_NEAR(mass, 60.0, 1.0);
  // Height in the home pose (knees bent by 0.5 rad) plus what the bend costs: straight legs are
  // 2 l (1 - cos 0.25) higher.
  double top = -INFINITY, bottom = INFINITY;
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_type[g] == mjGEOM_PLANE) continue;
    const double z = s.data().geom_xpos[3 * g + 2];
    const double half = m.geom_type[g] == mjGEOM_BOX ? m.geom_size[3 * g + 2] : m.geom_rbound[g];
    top = std::max(top, z + half);
    bottom = std::min(bottom, z - half);
  }
  const planner::RobotParameters robot = lola();
  const double straight = (robot.leg.l[4] + robot.leg.l[5]) * (1.0 - std::cos(0.25));
  EXPECT_NEAR(top - bottom + straight, 1.80, 0.02);
  // Soles: the heel box from the heel end to 1 cm before the toe joint (the joint's clearance:
  // the box's front edge lies l1 below the joint's axis and would drag along the ground in toe-off),
  // the toe box from the joint to the tip: L_foot in all, width as in robot.yaml; feet 3 kg each (m_F).
  for (const char* side : {"left", "right"}) {
    const int heel = mj_name2id(&m, mjOBJ_GEOM, (std::string(side) + "_heel_geom").c_str());
    const int toe = mj_name2id(&m, mjOBJ_GEOM, (std::string(side) + "_toe_geom").c_str());
    constexpr double kJointClearance = 0.01;  // m
    EXPECT_NEAR(2.0 * (m.geom_size[3 * heel] + m.geom_size[3 * toe]) + kJointClearance, robot.foot.length, 1e-9);
    EXPECT_NEAR(2.0 * m.geom_size[3 * heel] + kJointClearance, robot.foot.heelLength, 1e-9);
    const int toeBody = mj_name2id(&m, mjOBJ_BODY, (std::string(side) + "_toe").c_str());
    EXPECT_NEAR(m.body_pos[3 * toeBody] - (m.geom_pos[3 * heel] + m.geom_size[3 * heel]), kJointClearance, 1e-9);
    EXPECT_NEAR(2.0 * m.geom_size[3 * heel + 1], robot.foot.width, 1e-9);
    const int ankle = mj_name2id(&m, mjOBJ_BODY, (std::string(side) + "_ankle_link").c_str());
    EXPECT_NEAR(m.body_subtreemass[ankle], robot.footMass, 1e-9) << "m_F";
  }
  // Joint limits of the sagittal leg model.
  for (const char* side : {"left", "right"}) {
    const auto range = [&](const char* joint) {
      const int j = s.joint(std::string(side) + "_" + joint);
      return std::pair{m.jnt_range[2 * j], m.jnt_range[2 * j + 1]};
    };
    EXPECT_EQ(range("ankle_pitch"), std::pair(robot.leg.ankle.min, robot.leg.ankle.max));
    EXPECT_EQ(range("knee"), std::pair(robot.leg.knee.min, robot.leg.knee.max));
    EXPECT_EQ(range("hip_pitch"), std::pair(robot.leg.hip.min, robot.leg.hip.max));
  }
}

// The planner's leg model (eqs. 1-2) against MuJoCo forward kinematics, over the joint ranges.
// With the torso upright the joint angles are the paper's: hip_pitch = phi_H, knee = phi_K,
// ankle_pitch = phi_A, toe = phi_T, and phi_F = phi_H + phi_K + phi_A + phi_T.
TEST(LolaModel, LegKinematicsEqualsEquationsOneAndTwo) {
  Simulation s(kModel, {});
  const planner::RobotParameters robot = lola();
  mjData* d = mj_makeData(&s.model());
  const mjModel& m = s.model();
  std::mt19937 rng(8);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  double worst = 0.0;
  for (int draw = 0; draw < 200; ++draw) {
    mj_resetData(&m, d);
    const double phi_H = uniform(robot.leg.hip.min, robot.leg.hip.max);
    const double phi_K = uniform(robot.leg.knee.min, robot.leg.knee.max);
    const double phi_A = uniform(robot.leg.ankle.min, robot.leg.ankle.max);
    const double phi_T = uniform(-0.6, 0.0);
    for (const auto& [joint, value] : {std::pair{"left_hip_pitch", phi_H}, std::pair{"left_knee", phi_K},
                                       std::pair{"left_ankle_pitch", phi_A}, std::pair{"left_toe", phi_T}}) {
      d->qpos[m.jnt_qposadr[s.joint(joint)]] = value;
    }
    mj_kinematics(&m, d);
    const int tip = mj_name2id(&m, mjOBJ_SITE, "left_toe_tip_site"), rmt = mj_name2id(&m, mjOBJ_SITE, "rmt");
    const Eigen::Vector3d pTip(d->site_xpos[3 * tip], d->site_xpos[3 * tip + 1], d->site_xpos[3 * tip + 2]);
    const Eigen::Vector3d pRmt(d->site_xpos[3 * rmt], d->site_xpos[3 * rmt + 1], d->site_xpos[3 * rmt + 2]);
    planner::SagittalLeg leg;
    leg.x_F = pTip.x();
    leg.z_F = pTip.z();
    leg.phi_F = phi_H + phi_K + phi_A + phi_T;
    leg.phi_T = phi_T;
    leg.x_t = pRmt.x();
    const planner::LegPose pose = planner::legPoseFromAnkle(leg, robot.leg, phi_A);
    ASSERT_TRUE(pose.reachable);
    EXPECT_NEAR(pose.phi_K, phi_K, 1e-6) << "eq. (3) recovers the knee";
    worst = std::max(worst, std::abs(pose.z_t - pRmt.z()));
  }
  mj_deleteData(d);
  EXPECT_LT(worst, 1e-3) << "m";
  RecordProperty("worst_height_error_m", std::to_string(worst));
}

// The three-mass reduction is fair: in the home pose the 54 kg that are not feet have their
// centre of mass where the planner puts m_t, l7 above the hips.
TEST(LolaModel, TheTorsoMassSitsAtTheReducedModelTorso) {
  Simulation s(kModel, {});
  const mjModel& m = s.model();
  const mjData& d = s.data();
  const int root = mj_name2id(&m, mjOBJ_BODY, "pelvis");
  double mass = m.body_subtreemass[root];
  Eigen::Vector3d moment = mass * Eigen::Map<const Eigen::Vector3d>(d.subtree_com + 3 * root);
  for (const char* foot : {"left_ankle_link", "right_ankle_link"}) {
    const int b = mj_name2id(&m, mjOBJ_BODY, foot);
    mass -= m.body_subtreemass[b];
    moment -= m.body_subtreemass[b] * Eigen::Map<const Eigen::Vector3d>(d.subtree_com + 3 * b);
  }
  const planner::RobotParameters robot = lola();
  EXPECT_NEAR(mass, robot.torsoMass, 1e-9);
  const double aboveHips = moment.z() / mass - d.xpos[3 * root + 2];
  EXPECT_NEAR(aboveHips, robot.leg.l[6], 0.005) << "m";
}

TEST(LolaModel, TheViewerSceneLoads) {
  char error[1000] = "";
  mjModel* m = mj_loadXML((kRoot + "/models/lola/scene.xml").c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nu, 24);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "floor"), 0);
  mj_deleteModel(m);
}

TEST(World, PlatformScenarioContainsThePlatform) {
  const auto robot = lola();
  const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/platform_12_5cm.yaml", robot);
  Simulation s(kModel, file.world);
  const int box = mj_name2id(&s.model(), mjOBJ_GEOM, "terrain_platform");
  ASSERT_GE(box, 0);
  EXPECT_NEAR(s.data().geom_xpos[3 * box], 1.8, 1e-12);
  EXPECT_NEAR(s.data().geom_xpos[3 * box + 2] + s.model().geom_size[3 * box + 2], 0.125, 1e-12) << "top";
}

// A terrain box of the world is where the world says (config::ScenarioFile applies a box's
// `error:` there, not in the plan).
TEST(World, ATerrainErrorMovesTheBox) {
  const auto robot = lola();
  config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/platform_12_5cm.yaml", robot);
  file.world.terrain[0].center += Eigen::Vector3d(0.03, -0.01, 0.02);
  Simulation s(kModel, file.world);
  const int box = mj_name2id(&s.model(), mjOBJ_GEOM, "terrain_platform");
  EXPECT_NEAR(s.data().geom_xpos[3 * box], 1.83, 1e-12);
  EXPECT_NEAR(s.data().geom_xpos[3 * box + 1], -0.01, 1e-12);
  EXPECT_NEAR(s.data().geom_xpos[3 * box + 2] + s.model().geom_size[3 * box + 2], 0.145, 1e-12) << "top, 2 cm higher";
}

// A model error changes the simulated robot: 5 % more torso mass and its CoM 2 cm forward give
// the full-body CoM the shift the masses say, and the derived constants follow.
TEST(World, AModelErrorChangesTheSimulatedRobot) {
  Simulation nominal(kModel, {}), changed(kModel, {});
  ModelError error;
  error.source = "test.yaml";
  error.bodies.push_back({"torso", 1.05, Eigen::Vector3d(0.02, 0.0, 0.0)});
  changed.applyModelError(error);
  const mjModel &m = nominal.model(), &c = changed.model();
  const int torso = mj_name2id(&m, mjOBJ_BODY, "torso");
  EXPECT_NEAR(c.body_subtreemass[0] - m.body_subtreemass[0], 0.05 * m.body_mass[torso], 1e-12) << "kg";
  // The CoM moves by the torso's change of first moment over the new total mass.
  const double M = c.body_subtreemass[0];
  const Eigen::Vector3d torsoCom(nominal.data().xipos + 3 * torso);
  const Eigen::Vector3d expected =
      (m.body_subtreemass[0] * nominal.centerOfMass() + 0.05 * m.body_mass[torso] * torsoCom +
       1.05 * m.body_mass[torso] *
           Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(nominal.data().ximat + 9 * torso) *
           Eigen::Vector3d(0.02, 0.0, 0.0)) /
      M;
  EXPECT_LT((changed.centerOfMass() - expected).norm(), 1e-9) << "m";
  error.bodies.push_back({"no_such_body", 1.0, Eigen::Vector3d::Zero()});
  try {
    changed.applyModelError(error);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no body 'no_such_body'"), std::string::npos) << e.what();
  }
}

TEST(World, ClearErrors) {
  EXPECT_THROW(Simulation(kRoot + "/models/lola/missing.xml", {}), InputError);
  const std::string broken = ::testing::TempDir() + "/broken.xml";
  std::ofstream(broken) << "<mujoco><worldbody><body></worldbody></mujoco>";
  try {
    Simulation s(broken, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.xml"), std::string::npos) << e.what();
  }
  planner::TerrainBox inTheWay{"block", Eigen::Vector3d(0.0, 0.1, 0.05), Eigen::Vector3d(0.5, 0.3, 0.1)};
  try {
    Simulation s(kModel, World{{inTheWay}, {}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("terrain_block' intersects the robot"), std::string::npos) << e.what();
  }
  Simulation s(kModel, {});
  // The one lookup of names (controllers::modelId): the model's file and the name, whoever asks.
  for (const auto& lookup : std::vector<std::function<void()>>{
           [&] { s.joint("left_wrist"); }, [&] { s.sensor("left_knee_torque"); }, [&] { s.site("nose"); },
           [&] { s.setExternalForce("tail", Eigen::Vector3d::Zero()); }}) {
    try {
      lookup();
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(kModel + ": the model has no ", 0), 0u) << what;
      EXPECT_TRUE(what.find("'left_wrist'") != std::string::npos ||
                  what.find("'left_knee_torque'") != std::string::npos || what.find("'nose'") != std::string::npos ||
                  what.find("'tail'") != std::string::npos)
          << what;
    }
  }
  EXPECT_THROW(s.setTargets(Eigen::VectorXd::Zero(3)), InvalidArgumentError);
}

TEST(World, PhysicsThatFailsIsASimulationError) {
  // A push beyond any physics (1e30 N): MuJoCo finds a huge acceleration and resets the state;
  // the step says so instead of going on from the reset.
  Simulation s(kModel, {});
  for (int k = 0; k < 5; ++k) s.step();
  s.setExternalForce("torso", {1e30, 0.0, 0.0});
  try {
    s.step();
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("the physics failed in the step from t = 0.005"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("accelerations"), std::string::npos) << e.what();
  }
}

TEST(Standing, HoldsTheHomePoseForFiveSeconds) {
  const planner::RobotParameters robot = lola();
  Simulation s(kModel, {});
  const planner::Polygon support = planner::grahamScan([&] {
    std::vector<Eigen::Vector2d> corners;
    for (const auto& side : {planner::Side::kLeft, planner::Side::kRight}) {
      const Eigen::Vector3d sole = s.sitePosition(side == planner::Side::kLeft ? "left_sole_site" : "right_sole_site");
      for (const auto& c : planner::solePolygon({sole, 0.0}, robot.foot)) corners.push_back(c);
    }
    return corners;
  }());
  const Eigen::Vector3d start = s.sitePosition("rmt");
  double worstZmpDifference = 0.0, worstDrift = 0.0;
  const int steps = static_cast<int>(std::round(5.0 / s.timestep()));
  for (int k = 1; k <= steps; ++k) {
    s.step();
    ASSERT_FALSE(s.checkFall({}).fallen()) << s.checkFall({}).detail << " at " << s.time() << " s";
    worstDrift = std::max(worstDrift, (s.sitePosition("rmt") - start).norm());
    if (k % 100 != 0) continue;
    const auto measured = s.measuredZmp(0.0), fromContacts = s.contactZmp(0.0);
    ASSERT_TRUE(measured && fromContacts);
    EXPECT_TRUE(planner::polygonContains(support, *measured)) << "t " << s.time();
    worstZmpDifference = std::max(worstZmpDifference, (*measured - *fromContacts).norm());
  }
  EXPECT_LT(worstDrift, 0.005) << "torso drift [m]";
  EXPECT_LT(worstZmpDifference, 0.005) << "F/T ZMP vs contact ZMP [m]";
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(s.data().warning[w].number, 0) << "MuJoCo warning " << w;
  for (int i = 0; i < s.data().ncon; ++i) EXPECT_GT(s.data().contact[i].dist, -0.001) << "penetration [m]";
  RecordProperty("torso_drift_m", std::to_string(worstDrift));
  RecordProperty("zmp_difference_m", std::to_string(worstZmpDifference));
}

// The soles' contact is the pads' own (the sole geoms' priority 1 over the floor's and the terrain's 0): time
// constant and damping ratio of the sole geoms, torsional friction (condim 4) in elliptic cones, and
// standing, the robot sinks into its pads by less than 1 mm.
TEST(Standing, TheSolePadsSetTheContact) {
  planner::TerrainBox box;
  box.name = "block";
  box.center = {1.0, 0.0, 0.05};
  box.size = {0.2, 0.2, 0.1};
  Simulation s(kModel, World{{box}, {}});
  for (int k = 0; k < 500; ++k) s.step();
  const mjModel& m = s.model();
  const int sole = mj_name2id(&m, mjOBJ_GEOM, "left_heel_geom");
  ASSERT_GE(sole, 0);
  EXPECT_EQ(m.geom_condim[sole], 4);
  EXPECT_EQ(m.opt.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(m.geom_priority[sole], 1);
  EXPECT_EQ(m.geom_priority[mj_name2id(&m, mjOBJ_GEOM, "floor")], 0);
  EXPECT_EQ(m.geom_priority[mj_name2id(&m, mjOBJ_GEOM, "terrain_block")], 0);
  ASSERT_GT(s.data().ncon, 0);
  double deepest = 0.0;
  for (int i = 0; i < s.data().ncon; ++i) {
    const mjContact& c = s.data().contact[i];
    EXPECT_EQ(c.dim, 4);
    EXPECT_DOUBLE_EQ(c.solref[0], m.geom_solref[mjNREF * sole]) << "s";
    EXPECT_DOUBLE_EQ(c.solref[1], m.geom_solref[mjNREF * sole + 1]);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(c.solimp[k], m.geom_solimp[mjNIMP * sole + k]);
    deepest = std::max(deepest, -c.dist);
  }
  EXPECT_GT(deepest, 0.0) << "m";
  EXPECT_LT(deepest, 0.001) << "m";
  RecordProperty("sole_penetration_mm", std::to_string(deepest * 1e3));
}

// A loaded sole holds below its friction limit: standing, pushed sideways at the pelvis by 50 N
// (each foot's tangential force about a tenth of its normal force, friction 1), for 2 s after the
// push has settled, the soles move by less than 0.1 mm. With MuJoCo's default impratio of 1 the soft
// friction lets them creep (issue 28: the straight walk's drift).
TEST(Standing, ASoleBelowItsFrictionLimitDoesNotCreep) {
  Simulation s(kModel, {});
  for (int k = 0; k < 500; ++k) s.step();
  s.setExternalForce("pelvis", {0.0, 50.0, 0.0});
  for (int k = 0; k < 500; ++k) s.step();
  const Eigen::Vector3d left = s.soleCenter(planner::Side::kLeft), right = s.soleCenter(planner::Side::kRight);
  for (int k = 0; k < 2000; ++k) s.step();
  ASSERT_FALSE(s.checkFall({}).fallen());
  const double moved = std::max((s.soleCenter(planner::Side::kLeft) - left).head<2>().norm(),
                                (s.soleCenter(planner::Side::kRight) - right).head<2>().norm());
  EXPECT_LT(moved, 1e-4) << "m";
  RecordProperty("sole_creep_mm", std::to_string(moved * 1e3));
}

// The robot stands where the scenario starts: on a box, turned, in a world that is itself moved
// and turned. Its sole centres land on the start footholds (within 1 mm: the home pose's feet
// are 0.2 m apart, as the footholds here, and the robot is put 0.5 mm above them), its heading is
// the start's, nothing intersects (also on a box just larger than the feet, where soles exactly
// on the face made MuJoCo's box-box test report a 0.72 m intersection).
TEST(World, TheRobotStartsOnTerrainWithAnyYaw) {
  planner::Scenario scenario;
  scenario.startLeft.position = {1.0 - 0.1 * std::sin(0.7), 2.0 + 0.1 * std::cos(0.7), 0.125};
  scenario.startRight.position = {1.0 + 0.1 * std::sin(0.7), 2.0 - 0.1 * std::cos(0.7), 0.125};
  scenario.startLeft.yaw = scenario.startRight.yaw = 0.7;
  planner::TerrainBox box;
  box.name = "box";
  box.center = {0.5, 1.0, 0.0625};  // under the start and under the home pose's place
  box.size = {3.0, 3.0, 0.125};
  WorldPlacement placement;
  placement.offset = {-3.0, 1.0};
  placement.yaw = 0.4;
  EXPECT_THROW(Simulation(kModel, World{{box}, {}}, placement), InputError) << "the home pose is inside the box";
  std::unique_ptr<Simulation> placed;
  try {
    placed = std::make_unique<Simulation>(kModel, World{{box}, {}}, placement, robotStart(scenario));
  } catch (const SimulationError& e) {
    FAIL() << e.what();
  }
  const Simulation& s = *placed;
  EXPECT_LT((s.soleCenter(planner::Side::kLeft) - scenario.startLeft.position).norm(), 0.001) << "m";
  EXPECT_LT((s.soleCenter(planner::Side::kRight) - scenario.startRight.position).norm(), 0.001) << "m";
  const Eigen::Vector3d forward = s.imu().orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), 0.7, 1e-6) << "rad, in the scenario's frame";
  planner::TerrainBox small = box;
  small.center = {1.0, 2.0, 0.0625};
  small.size = {1.0, 1.0, 0.125};
  EXPECT_NO_THROW(Simulation(kModel, World{{small}, {}}, placement, robotStart(scenario)));
}

// A start wider or narrower than the home pose's 0.2 m: the legs spread by hip and ankle roll, so
// the soles stand on the start footholds (within 1 mm) with the feet flat (1e-9 rad), turned or not.
TEST(World, TheLegsSpreadToTheStartsWidth) {
  for (const double half : {0.13, 0.09}) {
    planner::Scenario scenario;
    scenario.startLeft.position = {0.3 - half * std::sin(0.7), 0.2 + half * std::cos(0.7), 0.0};
    scenario.startRight.position = {0.3 + half * std::sin(0.7), 0.2 - half * std::cos(0.7), 0.0};
    scenario.startLeft.yaw = scenario.startRight.yaw = 0.7;
    EXPECT_NEAR(robotStart(scenario).width, 2.0 * half, 1e-12) << "m";
    for (const std::string& model : {kModel, kRoot + "/models/lola/lola_elastic.xml"}) {
      const Simulation s(model, World{}, {}, robotStart(scenario));
      EXPECT_LT((s.soleCenter(planner::Side::kLeft) - scenario.startLeft.position).norm(), 0.001) << "m, " << half;
      EXPECT_LT((s.soleCenter(planner::Side::kRight) - scenario.startRight.position).norm(), 0.001) << "m, " << half;
      for (const char* foot : {"left_foot", "right_foot"}) {
        const int body = mj_name2id(&s.model(), mjOBJ_BODY, foot);
        EXPECT_NEAR(s.data().xmat[9 * body + 8], 1.0, 1e-9) << foot << " flat";
      }
      const int hip = s.joint("left_hip_roll");
      EXPECT_NE(s.data().qpos[s.model().jnt_qposadr[hip]], 0.0) << "the legs spread";
      EXPECT_EQ(s.targets()[s.actuator("left_hip_roll")], s.data().qpos[s.model().jnt_qposadr[hip]])
          << "the servo holds the spread";
    }
  }
}

TEST(Falls, APushIsDetectedWithItsReasonAndTime) {
  Simulation s(kModel, {});
  s.setExternalForce("torso", Eigen::Vector3d(400.0, 0.0, 0.0));
  FallStatus fall;
  while (s.time() < 3.0 && !(fall = s.checkFall({})).fallen()) s.step();
  ASSERT_TRUE(fall.fallen()) << "a 400 N push must topple the robot";
  EXPECT_NE(fall.reason, FallReason::kNone);
  EXPECT_GT(fall.time, 0.0);
  EXPECT_LT(fall.time, 3.0);
  EXPECT_FALSE(fall.detail.empty());
  EXPECT_THROW(s.setExternalForce("tail", Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(s.setExternalForce(-1, Eigen::Vector3d::Zero()), InvalidArgumentError);
  EXPECT_THROW(s.setExternalForce(s.model().nbody, Eigen::Vector3d::Zero()), InvalidArgumentError);
}

TEST(Standing, IsDeterministic) {
  Simulation a(kModel, {}), b(kModel, {});
  for (int k = 0; k < 500; ++k) {
    a.step();
    b.step();
  }
  for (int i = 0; i < a.model().nq; ++i) ASSERT_EQ(a.data().qpos[i], b.data().qpos[i]);
}

}  // namespace
}  // namespace wpg::sim
