#include "wpg/sim/simulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "wpg/controllers/robot_model.h"

namespace wpg::sim {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the robot model");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Eigen::Matrix3d frame(const mjtNum* xmat) {
  Eigen::Matrix3d R;
  R << xmat[0], xmat[1], xmat[2], xmat[3], xmat[4], xmat[5], xmat[6], xmat[7], xmat[8];
  return R;
}

const char* sideName(planner::Side side) { return side == planner::Side::kLeft ? "left" : "right"; }

}  // namespace

std::string composeWorld(const std::string& robotXml, const World& world, const WorldPlacement& placement) {
  const std::string tag = "<worldbody>";
  const auto at = robotXml.find(tag);
  if (at == std::string::npos) throw InputError("composeWorld: the robot model has no <worldbody>");
  std::ostringstream xmlWorld;
  xmlWorld.precision(9);
  xmlWorld << "\n    <light name=\"sun\" pos=\"0 0 5\" dir=\"0 0 -1\" type=\"directional\"/>"
           << "\n    <geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" contype=\"0\" conaffinity=\"1\" condim=\"3\""
           << " friction=\"1 0.02 0.001\" material=\"wpg_floor\"/>";
  const Eigen::Rotation2Dd yaw(placement.yaw);
  for (const auto& box : world.terrain) {
    const Eigen::Vector2d c = yaw * box.center.head<2>() + placement.offset;
    xmlWorld << "\n    <body name=\"terrain_" << box.name << "\" pos=\"" << c.x() << " " << c.y() << " "
             << box.center.z() << "\" euler=\"0 0 " << placement.yaw << "\">"
             << "<geom name=\"terrain_" << box.name << "\" type=\"box\" size=\"" << 0.5 * box.size.x() << " "
             << 0.5 * box.size.y() << " " << 0.5 * box.size.z() << "\" contype=\"0\" conaffinity=\"1\" condim=\"3\""
             << " friction=\"1 0.02 0.001\" rgba=\"0.55 0.6 0.7 1\"/></body>";
  }
  for (const auto& patch : world.disturbances.patches) {
    const Eigen::Vector2d c = yaw * patch.center + placement.offset;
    const double h = 0.5 * FrictionPatch::kThickness;
    xmlWorld << "\n    <geom name=\"patch_" << patch.name << "\" type=\"box\" pos=\"" << c.x() << " " << c.y() << " "
             << h << "\" euler=\"0 0 " << placement.yaw << "\" size=\"" << 0.5 * patch.size.x() << " "
             << 0.5 * patch.size.y() << " " << h
             << "\" contype=\"0\" conaffinity=\"1\" condim=\"3\" priority=\"2\" friction=\"" << patch.friction
             << " 0.02 0.001\" rgba=\"0.6 0.8 0.95 1\"/>";
  }
  // Looks only (rendering): a sky and a floor with a 0.5 m checker, so that motion shows in videos.
  const std::string assets =
      "<asset>\n    <texture name=\"wpg_sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.85\""
      " rgb2=\"0.95 0.95 0.97\" width=\"256\" height=\"256\"/>\n    <texture name=\"wpg_checker\" type=\"2d\""
      " builtin=\"checker\" rgb1=\"0.82 0.82 0.8\" rgb2=\"0.7 0.7 0.68\" width=\"256\" height=\"256\"/>\n"
      "    <material name=\"wpg_floor\" texture=\"wpg_checker\" texrepeat=\"2 2\" texuniform=\"true\"/>\n  </asset>\n "
      " ";
  std::string xml = robotXml;
  xml.insert(at + tag.size(), xmlWorld.str());
  xml.insert(at, assets);
  return xml;
}

namespace {
constexpr double kStartClearance = 0.0005;  // [m]
}  // namespace

bool isPadPlate(const mjModel& m, int body) {
  return m.body_jntnum[body] == 1 && m.jnt_type[m.body_jntadr[body]] == mjJNT_SLIDE;
}

RobotStart robotStart(const planner::Scenario& scenario) {
  RobotStart start;
  start.midSole = 0.5 * (scenario.startLeft.position + scenario.startRight.position);
  start.yaw = std::atan2(std::sin(scenario.startLeft.yaw) + std::sin(scenario.startRight.yaw),
                         std::cos(scenario.startLeft.yaw) + std::cos(scenario.startRight.yaw));
  const Eigen::Vector3d across = scenario.startLeft.position - scenario.startRight.position;
  start.width = -std::sin(start.yaw) * across.x() + std::cos(start.yaw) * across.y();
  return start;
}

Simulation::Simulation(const std::string& modelPath, const World& world, const WorldPlacement& placement,
                       const std::optional<RobotStart>& start)
    : modelPath_(modelPath),
      world_(world),
      placement_(placement),
      yaw_(Eigen::AngleAxisd(placement.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix()) {
  controllers::requireLoadedMujoco();
  loadWorld(composeWorld(readText(modelPath), world, placement));
  const int home = controllers::modelId(*model_, modelPath, mjOBJ_KEY, "home");
  mj_resetDataKeyframe(model_.get(), data_.get(), home);
  mj_forward(model_.get(), data_.get());
  placeWithWorld();
  findSprings();
  findServos();
  for (int s = 0; s < 2; ++s) {
    for (int segment = 0; segment < 2; ++segment) {
      const std::string geom = std::string(s == 0 ? "left" : "right") + (segment == 0 ? "_heel_geom" : "_toe_geom");
      footGeoms_[s][segment].push_back(controllers::modelId(*model_, modelPath, mjOBJ_GEOM, geom));
    }
  }
  findPads();
  regularisePlateContacts();
  findSensors();
  if (start) placeRobot(*start);  // on the sole sites found above
  requireFreeStart();
}

void Simulation::loadWorld(const std::string& xml) {
  // Load from memory through a virtual file system.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "wpg_world.xml";
  const bool staged = mj_addBufferVFS(&vfs, name, xml.data(), static_cast<int>(xml.size())) == 0;
  char error[1024] = "";
  if (staged) model_.reset(mj_loadXML(name, &vfs, error, sizeof(error)));
  mj_deleteVFS(&vfs);
  if (!staged) throw InternalError(modelPath_ + ": cannot stage the world model in memory");
  if (!model_) throw InputError(modelPath_ + ": " + error);
  data_.reset(mj_makeData(model_.get()));
}

void Simulation::placeWithWorld() {
  rootBody_ = controllers::modelId(*model_, modelPath_, mjOBJ_BODY, "pelvis");
  if (model_->body_jntadr[rootBody_] < 0 || model_->jnt_type[model_->body_jntadr[rootBody_]] != mjJNT_FREE) {
    throw InputError(modelPath_ + ": the model's body 'pelvis' has no free joint");
  }
  mjtNum* q = data_->qpos + model_->jnt_qposadr[model_->body_jntadr[rootBody_]];
  const Eigen::Vector3d p = yaw_ * Eigen::Vector3d(q[0], q[1], q[2]);
  const Eigen::Quaterniond r = Eigen::Quaterniond(yaw_) * Eigen::Quaterniond(q[3], q[4], q[5], q[6]);
  q[0] = p.x() + placement_.offset.x();
  q[1] = p.y() + placement_.offset.y();
  q[2] = p.z();
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  mj_forward(model_.get(), data_.get());
}

void Simulation::findSprings() {
  // A joint "X_spring" is the spring of joint X, which must exist.
  springs_.assign(model_->njnt, -1);
  const std::string suffix = "_spring";
  for (int j = 0; j < model_->njnt; ++j) {
    const char* jointName = mj_id2name(model_.get(), mjOBJ_JOINT, j);
    const std::string name = jointName ? jointName : "";
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      springs_[joint(name.substr(0, name.size() - suffix.size()))] = j;
  }
}

void Simulation::findServos() {
  // The servos: the keyframe's targets; velocity feedback where the actuator has it (kv: biasprm[2]).
  targets_ = Eigen::Map<const Eigen::VectorXd>(data_->ctrl, model_->nu);
  targetRate_ = Eigen::VectorXd::Zero(model_->nu);
  servoLead_ = Eigen::VectorXd::Zero(model_->nu);
  for (int a = 0; a < model_->nu; ++a) {
    const mjtNum kp = model_->actuator_gainprm[mjNGAIN * a], kv = -model_->actuator_biasprm[mjNBIAS * a + 2];
    const bool servo = model_->actuator_gaintype[a] == mjGAIN_FIXED && model_->actuator_biastype[a] == mjBIAS_AFFINE &&
                       kp > 0.0 && model_->actuator_biasprm[mjNBIAS * a + 1] == -kp;
    if (servo) servoLead_[a] = kv / kp;
  }
}

void Simulation::findSensors() {
  for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
    const std::string prefix = sideName(side);
    FootIds& f = feet_[side == planner::Side::kLeft ? 0 : 1];
    f.force = sensor(prefix + "_ankle_force");
    f.torque = sensor(prefix + "_ankle_torque");
    f.sensorSite = model_->sensor_objid[f.force];
    f.body = model_->site_bodyid[f.sensorSite];
    f.soleSite = site(prefix + "_sole_site");
  }
  imuOrientation_ = sensor("imu_orientation");
  imuGyro_ = sensor("imu_gyro");
  imuAccelerometer_ = sensor("imu_accelerometer");
}

void Simulation::requireFreeStart() const {
  // Terrain must not intersect the robot in its start pose.
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.dist < -0.002) {
      const int worldGeom = model_->body_rootid[model_->geom_bodyid[c.geom[0]]] == rootBody_ ? c.geom[1] : c.geom[0];
      const char* geomName = mj_id2name(model_.get(), mjOBJ_GEOM, worldGeom);
      const std::string message = modelPath_ + ": '" + (geomName ? geomName : "?") +
                                  "' intersects the robot in its start pose by " + std::to_string(-c.dist) + " m";
      throw InputError(message);
    }
  }
}

Simulation::~Simulation() = default;

Eigen::Vector2d driveTorqueRange(double peakLow, double peakHigh, double speed, const DriveParameters& d) {
  if (!(d.noLoadSpeed > 0.0)) return {peakLow, peakHigh};
  // The motor's voltage line through (cornerSpeed, peak) and (noLoadSpeed, 0), for |speed|.
  const double fraction = std::clamp((d.noLoadSpeed - std::abs(speed)) / (d.noLoadSpeed - d.cornerSpeed), 0.0, 1.0);
  if (speed > 0.0) return {peakLow, fraction * peakHigh};
  if (speed < 0.0) return {fraction * peakLow, peakHigh};
  return {peakLow, peakHigh};
}

void Simulation::setDrives(const DriveParameters& drives) {
  for (const Drive& d : drives_) {  // back to the MJCF's
    model_->actuator_forcerange[2 * d.actuator] = d.peakLow;
    model_->actuator_forcerange[2 * d.actuator + 1] = d.peakHigh;
    model_->dof_frictionloss[d.motorDof] = d.friction;
    model_->dof_damping[d.motorDof] = d.damping;
    data_->qfrc_applied[d.springDof] = 0.0;
  }
  drives_.clear();
  driveParameters_ = drives;
  for (int a = 0; a < model_->nu; ++a) {
    const int joint = model_->actuator_trnid[2 * a];
    const int spring = model_->actuator_trntype[a] == mjTRN_JOINT ? springs_[joint] : -1;
    if (spring < 0) continue;
    Drive d;
    d.actuator = a;
    d.motorDof = model_->jnt_dofadr[joint];
    d.springDof = model_->jnt_dofadr[spring];
    d.springQpos = model_->jnt_qposadr[spring];
    d.stiffness = model_->jnt_stiffness[spring];
    d.peakLow = model_->actuator_forcerange[2 * a];
    d.peakHigh = model_->actuator_forcerange[2 * a + 1];
    if (!model_->actuator_forcelimited[a]) d.peakLow = -mjMAXVAL, d.peakHigh = mjMAXVAL;
    d.friction = model_->dof_frictionloss[d.motorDof];
    d.damping = model_->dof_damping[d.motorDof];
    drives_.push_back(d);
    model_->dof_frictionloss[d.motorDof] = d.friction + drives.coulombFriction;
    model_->dof_damping[d.motorDof] = d.damping + drives.viscousFriction;
  }
  perStep_ = !drives_.empty() && (drives.backlash > 0.0 || drives.noLoadSpeed > 0.0);
}

void Simulation::findPads() {
  for (const auto& segments : footGeoms_) {
    for (const auto& geoms : segments) {
      const int geom = geoms.front(), body = model_->geom_bodyid[geom];
      if (!isPadPlate(*model_, body)) continue;
      const int joint = model_->body_jntadr[body];
      Pad pad;
      pad.geom = geom;
      for (int e = 0; e < model_->neq; ++e) {
        if (model_->eq_type[e] == mjEQ_JOINT && model_->eq_obj1id[e] == joint && model_->eq_obj2id[e] < 0)
          pad.equality = e;
      }
      const char* name = mj_id2name(model_.get(), mjOBJ_JOINT, joint);
      pad.name = name ? name : "joint " + std::to_string(joint);
      if (pad.equality < 0)
        throw InputError(modelPath_ + ": the pad joint '" + pad.name + "' has no joint equality to hold it");
      std::copy_n(model_->eq_solref + mjNREF * pad.equality, mjNREF, pad.solref);
      std::copy_n(model_->eq_solimp + mjNIMP * pad.equality, mjNIMP, pad.solimp);
      pads_.push_back(pad);
    }
  }
  if (!pads_.empty() && pads_.size() != 4) {
    throw InputError(modelPath_ + ": " + std::to_string(pads_.size()) +
                     " of the 4 sole segments sit on pad plates (all or none)");
  }
}

void Simulation::regularisePlateContacts() {
  // MuJoCo scales a contact's softness by its bodies' inverse mass (body_invweight0): a sole on a
  // 0.2 kg plate would meet the floor 25 times softer [N/m] than on its foot. The plates' contacts
  // are regularised as their segments'.
  for (const Pad& pad : pads_) {
    const int plate = model_->geom_bodyid[pad.geom], segment = model_->body_parentid[plate];
    for (int i = 0; i < 2; ++i) model_->body_invweight0[2 * plate + i] = model_->body_invweight0[2 * segment + i];
  }
}

void Simulation::setSolePads(const SolePads& pads) {
  if (!(pads.modulus >= 0.0) || !std::isfinite(pads.modulus) || !(pads.thickness > 0.0) || !(pads.lossFactor >= 0.0)) {
    throw InvalidArgumentError("setSolePads: modulus " + std::to_string(pads.modulus) + " Pa (>= 0), thickness " +
                               std::to_string(pads.thickness) + " m (> 0), loss factor " +
                               std::to_string(pads.lossFactor) + " (>= 0)");
  }
  // Each plate is held by a joint equality of constant impedance d and solref (-S, -C): statically a
  // spring S / ((1 - d) A) [N/m] and a damper C / ((1 - d) A) [N s/m], A the row's approximate
  // inverse mass (dof_invweight0, about 1 / plate); the row gains the mass d / ((1 - d) A), 9 plates
  // at d = 0.9. Free, the plate follows MuJoCo's explicit reference, x'' = -b x' - w^2 x with
  // w^2 = k (1 - d) A and b = c (1 - d) A, stable for (w dt)^2 + 2 b dt < 4; kept below 3.
  constexpr double kImpedance = 0.9;
  const auto area = [&](int geom) { return 4.0 * model_->geom_size[3 * geom] * model_->geom_size[3 * geom + 1]; };
  const double footArea = area(footGeoms_[0][0].front()) + area(footGeoms_[0][1].front());  // both feet alike [m^2]
  const double robotMass = model_->body_subtreemass[rootBody_];  // not the terrain's bodies [kg]
  const double omega = std::sqrt(pads.modulus * footArea / pads.thickness / (0.5 * robotMass));  // [rad/s]
  std::vector<std::array<mjtNum, 2>> solref;
  for (const Pad& pad : pads_) {
    const double k = pads.modulus * area(pad.geom) / pads.thickness;   // [N/m]
    const double c = omega > 0.0 ? pads.lossFactor * k / omega : 0.0;  // [N s/m]
    const int dof = model_->jnt_dofadr[model_->eq_obj1id[pad.equality]];
    const double scale = (1.0 - kImpedance) * model_->dof_invweight0[dof];  // (1 - d) A [1/kg]
    const double dt = model_->opt.timestep, stability = k * scale * dt * dt + 2.0 * c * scale * dt;
    if (stability > 3.0) {
      throw InputError(modelPath_ + ": sole pads of modulus " + std::to_string(pads.modulus) + " Pa, thickness " +
                       std::to_string(pads.thickness) + " m and loss factor " + std::to_string(pads.lossFactor) +
                       " are too stiff or too damped for the time step at '" + pad.name +
                       "' (the plate's (w dt)^2 + 2 b dt = " + std::to_string(stability) + " > 3)");
    }
    solref.push_back({-k * scale, -c * scale});
  }
  for (std::size_t i = 0; i < pads_.size(); ++i) {  // all checked: set them
    const Pad& pad = pads_[i];
    const mjtNum impedance[mjNIMP] = {kImpedance, kImpedance, 0.001, 0.5, 2.0};
    for (int r = 0; r < mjNREF; ++r)
      model_->eq_solref[mjNREF * pad.equality + r] = pads.modulus > 0.0 ? solref[i][r] : pad.solref[r];
    for (int r = 0; r < mjNIMP; ++r)
      model_->eq_solimp[mjNIMP * pad.equality + r] = pads.modulus > 0.0 ? impedance[r] : pad.solimp[r];
  }
}

void Simulation::applyDrives() {
  const double half = 0.5 * driveParameters_.backlash;
  for (const Drive& d : drives_) {
    // The play: -K dz(delta) = -K delta + K clamp(delta, -b/2, b/2); MuJoCo applies the first.
    data_->qfrc_applied[d.springDof] = d.stiffness * std::clamp(data_->qpos[d.springQpos], -half, half);
    const Eigen::Vector2d range = driveTorqueRange(d.peakLow, d.peakHigh, data_->qvel[d.motorDof], driveParameters_);
    model_->actuator_forcerange[2 * d.actuator] = range[0];
    model_->actuator_forcerange[2 * d.actuator + 1] = range[1];
  }
}

void Simulation::step() {
  sensorTime_ = data_->time;
  if (perStep_) applyDrives();
  mj_step(model_.get(), data_.get());
  checkPhysics();
}

void Simulation::checkPhysics() const {
  // MuJoCo resets the state when it meets a bad number and drops contacts or constraints that do
  // not fit its buffers; either makes the rest of the run meaningless.
  struct Failure {
    mjtWarning warning;
    const char* what;
  };
  static constexpr Failure kFailures[] = {{mjWARN_BADQPOS, "a bad number in the positions"},
                                          {mjWARN_BADQVEL, "a bad number in the velocities"},
                                          {mjWARN_BADQACC, "a bad number in the accelerations"},
                                          {mjWARN_BADCTRL, "a bad number in the controls"},
                                          {mjWARN_CONTACTFULL, "too many contacts"},
                                          {mjWARN_CNSTRFULL, "too many constraints"}};
  for (const Failure& f : kFailures) {
    if (data_->warning[f.warning].number > 0) {
      throw SimulationError(modelPath_ + ": the physics failed in the step from t = " + std::to_string(sensorTime_) +
                            " s (" + f.what + "; MuJoCo reset the state)");
    }
  }
}

void Simulation::setTargets(const Eigen::VectorXd& targets) {
  if (targets.size() != model_->nu) {
    throw InvalidArgumentError("setTargets: " + std::to_string(targets.size()) + " targets for " +
                               std::to_string(model_->nu) + " actuators");
  }
  const double dt = data_->time - targetTime_;
  if (targetTime_ >= 0.0 && dt > 0.0) targetRate_ = (targets - targets_) / dt;
  if (targetTime_ < 0.0) targetRate_.setZero();
  targets_ = targets;
  targetTime_ = data_->time;
  const double share = driveParameters_.velocityFeedforward;
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = targets_[i] + share * servoLead_[i] * targetRate_[i];
}

int Simulation::actuator(const std::string& name) const {
  return controllers::modelId(*model_, modelPath_, mjOBJ_ACTUATOR, name);
}

int Simulation::joint(const std::string& name) const {
  return controllers::modelId(*model_, modelPath_, mjOBJ_JOINT, name);
}

int Simulation::sensor(const std::string& name) const {
  return controllers::modelId(*model_, modelPath_, mjOBJ_SENSOR, name);
}

int Simulation::site(const std::string& name) const {
  return controllers::modelId(*model_, modelPath_, mjOBJ_SITE, name);
}

Eigen::Vector3d Simulation::toScenario(const mjtNum* world) const {
  return yaw_.transpose() *
         Eigen::Vector3d(world[0] - placement_.offset.x(), world[1] - placement_.offset.y(), world[2]);
}
Eigen::Vector3d Simulation::rotateToScenario(const Eigen::Vector3d& v) const { return yaw_.transpose() * v; }
Eigen::Vector3d Simulation::rotateToWorld(const Eigen::Vector3d& v) const { return yaw_ * v; }

Eigen::Vector3d Simulation::sitePosition(const std::string& name) const {
  return toScenario(data_->site_xpos + 3 * site(name));
}

Eigen::Vector3d Simulation::soleCenter(planner::Side side) const {
  return toScenario(data_->site_xpos + 3 * foot(side).soleSite);
}

double Simulation::soleYaw(planner::Side side) const {
  const Eigen::Vector3d toes = rotateToScenario(frame(data_->site_xmat + 9 * foot(side).soleSite).col(0));
  return std::atan2(toes.y(), toes.x());
}

void Simulation::applyModelError(const ModelError& error) {
  for (const BodyError& e : error.bodies) {
    const int b = controllers::modelId(*model_, error.source + ": " + modelPath_, mjOBJ_BODY, e.body);
    model_->body_mass[b] *= e.massScale;
    for (int i = 0; i < 3; ++i) {
      model_->body_inertia[3 * b + i] *= e.massScale;
      model_->body_ipos[3 * b + i] += e.comOffset[i];
    }
  }
  if (error.jointStiffnessScale != 1.0) {
    if (!elastic()) {
      throw InputError(error.source + ": joint_stiffness_scale: the model " + modelPath_ +
                       " has no series-elastic joints (rigid joints simulated)");
    }
    for (int j = 0; j < model_->njnt; ++j) model_->jnt_stiffness[j] *= error.jointStiffnessScale;
  }
  // Subtree masses, dof_M0, ... follow the new masses; the state stays where it is.
  std::vector<mjtNum> qpos(data_->qpos, data_->qpos + model_->nq);
  mj_setConst(model_.get(), data_.get());
  regularisePlateContacts();  // mj_setConst recomputed body_invweight0
  std::copy(qpos.begin(), qpos.end(), data_->qpos);
  mj_forward(model_.get(), data_.get());
  sensorTime_ = data_->time;
}

void Simulation::setTimestep(double dt) {
  if (!(dt > 0.0)) throw InvalidArgumentError(modelPath_ + ": time step " + std::to_string(dt) + " s, expected > 0");
  model_->opt.timestep = dt;
}

void Simulation::setIntegrator(int integrator) {
  if (integrator != mjINT_EULER && integrator != mjINT_RK4 && integrator != mjINT_IMPLICIT &&
      integrator != mjINT_IMPLICITFAST) {
    throw InvalidArgumentError(modelPath_ + ": integrator " + std::to_string(integrator) +
                               ", expected Euler, RK4, implicit or implicitfast");
  }
  model_->opt.integrator = integrator;
}

double Simulation::linkAngle(int joint) const {
  const double motor = data_->qpos[model_->jnt_qposadr[joint]];
  const int spring = springs_[joint];
  return spring < 0 ? motor : motor + data_->qpos[model_->jnt_qposadr[spring]];
}

Eigen::Vector3d Simulation::basePosition() const { return toScenario(data_->xpos + 3 * rootBody_); }

Wrench Simulation::footWrench(planner::Side side) const {
  const int force = foot(side).force, torque = foot(side).torque, site = foot(side).sensorSite;
  const Eigen::Matrix3d R = frame(data_->site_xmat + 9 * site);
  // MuJoCo reports the interaction of the site's body with its parent in the site frame; the
  // wrench from below (the ground side) is its negative.
  Wrench w;
  w.force = -rotateToScenario(R * Eigen::Map<const Eigen::Vector3d>(data_->sensordata + model_->sensor_adr[force]));
  w.torque = -rotateToScenario(R * Eigen::Map<const Eigen::Vector3d>(data_->sensordata + model_->sensor_adr[torque]));
  w.point = toScenario(data_->site_xpos + 3 * site);
  return w;
}

ImuReading Simulation::imu() const {
  ImuReading r;
  const mjtNum* q = data_->sensordata + model_->sensor_adr[imuOrientation_];
  r.orientation = Eigen::Quaterniond(yaw_.transpose()) * Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  r.gyro = Eigen::Map<const Eigen::Vector3d>(data_->sensordata + model_->sensor_adr[imuGyro_]);
  r.accelerometer = Eigen::Map<const Eigen::Vector3d>(data_->sensordata + model_->sensor_adr[imuAccelerometer_]);
  return r;
}

bool Simulation::isSelfContact(const mjContact& contact) const {
  return model_->body_rootid[model_->geom_bodyid[contact.geom[0]]] == rootBody_ &&
         model_->body_rootid[model_->geom_bodyid[contact.geom[1]]] == rootBody_;
}

bool Simulation::isFootGeom(int geom) const {
  for (const auto& segments : footGeoms_) {
    for (const auto& segment : segments) {
      for (int id : segment) {
        if (id == geom) return true;
      }
    }
  }
  return false;
}

FootContact Simulation::contact(planner::Side side) const {
  const int s = side == planner::Side::kLeft ? 0 : 1;
  FootContact c;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& k = data_->contact[i];
    if (k.dist > 0.0) continue;  // within the margin, not touching
    for (int segment = 0; segment < 2; ++segment) {
      for (int id : footGeoms_[s][segment]) {
        if (k.geom[0] == id || k.geom[1] == id) (segment == 0 ? c.heel : c.toe) = true;
      }
    }
  }
  return c;
}

Eigen::Vector3d Simulation::centerOfMass() const { return toScenario(data_->subtree_com + 3 * rootBody_); }

std::optional<Eigen::Vector2d> Simulation::measuredZmp(double groundHeight, double minLoad) const {
  // Static compensation of the foot below the sensor (as on the real robot): the ground also
  // carries its weight, at its centre of mass.
  std::array<Wrench, 2> wrenches;
  std::array<Eigen::Vector3d, 2> com;
  std::array<double, 2> mass;
  for (int f = 0; f < 2; ++f) {
    wrenches[f] = footWrench(f == 0 ? planner::Side::kLeft : planner::Side::kRight);
    com[f] = toScenario(data_->subtree_com + 3 * feet_[f].body);
    mass[f] = model_->body_subtreemass[feet_[f].body];
  }
  if (minLoad > 0.0 && !(wrenches[0].force.z() + wrenches[1].force.z() > minLoad)) return std::nullopt;
  return controllers::zmpFromFootWrenches(wrenches, com, mass, -model_->opt.gravity[2], groundHeight);
}

std::optional<Eigen::Vector2d> Simulation::contactZmp(double groundHeight) const {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& k = data_->contact[i];
    if ((!isFootGeom(k.geom[0]) && !isFootGeom(k.geom[1])) || isSelfContact(k)) continue;  // the ground's only
    mjtNum local[6];
    mj_contactForce(model_.get(), data_.get(), i, local);
    // The contact frame's rows are its axes (normal first); the force acts on geom2 along +normal.
    const Eigen::Matrix3d axes = frame(k.frame);
    Eigen::Vector3d f = rotateToScenario(axes.transpose() * Eigen::Vector3d(local[0], local[1], local[2]));
    if (isFootGeom(k.geom[0])) f = -f;  // the force on the foot
    const Eigen::Vector3d p = toScenario(k.pos);
    force += f;
    moment += p.cross(f);
  }
  return controllers::zmpOnPlane(force, moment, groundHeight);
}

void Simulation::spreadLegs(double width) {
  // Each leg turns about its hip-roll axis by theta = asin(delta / h), h the axis' height above the
  // ankle-roll axis, and the ankle roll turns the foot back flat (the pitch joints between them sum
  // to 0 in the home pose): the sole moves delta sideways and rises by h (1 - cos theta), 0.06 mm for 1 cm.
  const auto sole = [&](int f) { return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * feet_[f].soleSite); };
  const Eigen::Matrix3d pelvis =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * rootBody_);
  const double delta = 0.5 * (width - (pelvis.transpose() * (sole(0) - sole(1))).y());
  if (std::abs(delta) < 1e-6) return;
  for (int f = 0; f < 2; ++f) {
    const std::string hipRoll = std::string(f == 0 ? "left" : "right") + "_hip_roll";
    const std::string ankleRoll = std::string(f == 0 ? "left" : "right") + "_ankle_roll";
    const int hip = joint(hipRoll), ankle = joint(ankleRoll);
    const double h = data_->xanchor[3 * hip + 2] - data_->xanchor[3 * ankle + 2];
    const double theta = (f == 0 ? 1.0 : -1.0) * std::asin(std::clamp(delta / h, -1.0, 1.0));
    const std::pair<std::string, double> turns[] = {{hipRoll, theta}, {ankleRoll, -theta}};
    for (const auto& [name, angle] : turns) {  // all checked before any moves
      const int j = joint(name);
      const double q = data_->qpos[model_->jnt_qposadr[j]] + angle;
      if (model_->jnt_limited[j] && (q < model_->jnt_range[2 * j] || q > model_->jnt_range[2 * j + 1])) {
        throw InputError(modelPath_ + ": a start " + std::to_string(width) + " m wide needs '" + name + "' at " +
                         std::to_string(q) + " rad, beyond its range");
      }
    }
    for (const auto& [name, angle] : turns) {  // the joint and its servo's target
      data_->qpos[model_->jnt_qposadr[joint(name)]] += angle;
      const int a = actuator(name);
      data_->ctrl[a] += angle;
      targets_[a] = data_->ctrl[a];
    }
  }
  mj_forward(model_.get(), data_.get());
}

void Simulation::placeRobot(const RobotStart& start) {
  if (start.width > 0.0) spreadLegs(start.width);
  // Turn the free joint about the vertical through the mid-sole point, then move that point onto
  // the start (world frame: the placement's yaw and offset applied to the scenario's start).
  mjtNum* q = data_->qpos + model_->jnt_qposadr[model_->body_jntadr[rootBody_]];
  const Eigen::Vector3d mid = 0.5 * (Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * feet_[0].soleSite) +
                                     Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * feet_[1].soleSite));
  // 0.5 mm above the start: soles exactly on a box's face can make MuJoCo's box-box test report a
  // deep false intersection (0.72 m for touching faces, MuJoCo 2.2.2); the robot settles onto it.
  const Eigen::Vector3d target =
      yaw_ * start.midSole + Eigen::Vector3d(placement_.offset.x(), placement_.offset.y(), kStartClearance);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p = target + R * (Eigen::Vector3d(q[0], q[1], q[2]) - mid);
  const Eigen::Quaterniond r = Eigen::Quaterniond(R) * Eigen::Quaterniond(q[3], q[4], q[5], q[6]);
  q[0] = p.x(), q[1] = p.y(), q[2] = p.z();
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  mj_forward(model_.get(), data_.get());
}

void Simulation::translateRobot(const Eigen::Vector3d& offset) {
  const int root = model_->body_jntadr[rootBody_];
  if (root < 0 || model_->jnt_type[root] != mjJNT_FREE)
    throw InternalError("translateRobot: the root has no free joint");
  const Eigen::Vector3d world = rotateToWorld(offset);
  for (int i = 0; i < 3; ++i) data_->qpos[model_->jnt_qposadr[root] + i] += world[i];
  mj_forward(model_.get(), data_.get());
  sensorTime_ = data_->time;
}

void Simulation::setExternalForce(const std::string& body, const Eigen::Vector3d& force) {
  setExternalForce(controllers::modelId(*model_, modelPath_, mjOBJ_BODY, body), force);
}

void Simulation::setExternalForce(int id, const Eigen::Vector3d& force) {
  if (id < 0 || id >= model_->nbody) {
    throw InvalidArgumentError("setExternalForce: body " + std::to_string(id) + " of " + std::to_string(model_->nbody));
  }
  const Eigen::Vector3d world = rotateToWorld(force);
  for (int i = 0; i < 3; ++i) {
    data_->xfrc_applied[6 * id + i] = world[i];
    data_->xfrc_applied[6 * id + 3 + i] = 0.0;
  }
}

FallStatus Simulation::checkFall(const FallCriteria& criteria) const {
  FallStatus status;
  status.time = data_->time;
  const double pelvisHeight = data_->xpos[3 * rootBody_ + 2];
  if (pelvisHeight < criteria.minPelvisHeight) {
    status.reason = FallReason::kTorsoTooLow;
    status.detail = "pelvis at " + std::to_string(pelvisHeight) + " m";
    return status;
  }
  const Eigen::Vector3d up = imu().orientation * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
  if (tilt > criteria.maxTilt) {
    status.reason = FallReason::kTorsoTilted;
    status.detail = "torso tilted by " + std::to_string(tilt) + " rad";
    return status;
  }
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& k = data_->contact[i];
    if (k.dist > 0.0 || isSelfContact(k)) continue;  // legs touching each other: a violation, no fall
    for (int geom : {k.geom[0], k.geom[1]}) {
      const bool robot = model_->body_rootid[model_->geom_bodyid[geom]] == rootBody_;
      if (robot && !isFootGeom(geom)) {
        const char* body = mj_id2name(model_.get(), mjOBJ_BODY, model_->geom_bodyid[geom]);
        status.reason = FallReason::kBodyContact;
        status.detail = std::string(body ? body : "?") + " touches the ground";
        return status;
      }
    }
  }
  return status;
}

double groundHeight(const World& world, double x, double y) {
  double top = 0.0;
  for (const planner::TerrainBox& b : world.terrain) {
    if (std::abs(x - b.center.x()) <= 0.5 * b.size.x() && std::abs(y - b.center.y()) <= 0.5 * b.size.y()) {
      top = std::max(top, b.top());
    }
  }
  return top;
}

}  // namespace wpg::sim
