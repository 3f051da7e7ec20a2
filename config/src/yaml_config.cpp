#include "wpg/config/yaml_config.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "yaml_reader.h"

namespace wpg::config {
namespace detail {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": error while reading the file");
  return s.str();
}

}  // namespace detail

namespace {

using detail::Field;
using planner::FootPose;
using planner::Range;
using planner::Side;

/// [dx, dy, dz] with each within +-0.5 m (a model or terrain error, not a place).
Eigen::Vector3d smallOffset(const Field& f) {
  const auto o = f.numbers(3, "m");
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(o[i]) <= 0.5)) f.fail("expected three offsets within +-0.5 m");
  }
  return {o[0], o[1], o[2]};
}

Range range(const Field& f, const std::string& unit) {
  const auto v = f.numbers(2, unit);
  if (!(v[0] < v[1])) f.fail("expected [min, max] with min < max");
  return {v[0], v[1]};
}

FootPose footPose(const Field& f) {
  f.onlyKeys({"x", "y", "z", "yaw", "side", "duration"});
  FootPose pose;
  pose.position = {f["x"].number("m"), f["y"].number("m"), f.has("z") ? f["z"].number("m") : 0.0};
  pose.yaw = f.has("yaw") ? f["yaw"].number("rad", -M_PI, M_PI) : 0.0;
  return pose;
}

// ------------------------------------------------------------------------------------------
// Geometric checks of a foothold sequence

/// The four corners of a foot's sole rectangle on the ground (x, y).
std::array<Eigen::Vector2d, 4> soleCorners(const FootPose& pose, const planner::FootGeometry& foot) {
  const Eigen::Rotation2Dd R(pose.yaw);
  const Eigen::Vector2d c = pose.position.head<2>();
  const double a = 0.5 * foot.length, b = 0.5 * foot.width;
  return {c + R * Eigen::Vector2d(a, b), c + R * Eigen::Vector2d(-a, b), c + R * Eigen::Vector2d(-a, -b),
          c + R * Eigen::Vector2d(a, -b)};
}

/// Whether two convex quadrilaterals overlap (separating axis test on their edge normals).
bool overlap(const std::array<Eigen::Vector2d, 4>& p, const std::array<Eigen::Vector2d, 4>& q) {
  for (const auto* shape : {&p, &q}) {
    for (int e = 0; e < 4; ++e) {
      const Eigen::Vector2d edge = (*shape)[(e + 1) % 4] - (*shape)[e];
      const Eigen::Vector2d normal(-edge.y(), edge.x());
      double pMin = INFINITY, pMax = -INFINITY, qMin = INFINITY, qMax = -INFINITY;
      for (const auto& v : p) pMin = std::min(pMin, normal.dot(v)), pMax = std::max(pMax, normal.dot(v));
      for (const auto& v : q) qMin = std::min(qMin, normal.dot(v)), qMax = std::max(qMax, normal.dot(v));
      if (pMax <= qMin || qMax <= pMin) return false;
    }
  }
  return true;
}

/// Checks one stance: `moved` just landed (or starts), `stance` is the other foot.
void checkStance(const Field& where, Side movedSide, const FootPose& moved, const FootPose& stance,
                 const planner::RobotParameters& robot) {
  if (overlap(soleCorners(moved, robot.foot), soleCorners(stance, robot.foot))) {
    where.fail("the feet overlap (soles of " + std::to_string(robot.foot.length) + " m x " +
               std::to_string(robot.foot.width) + " m)");
  }
  // Lateral position of the moved foot in the stance foot's frame: left feet on the left.
  const Eigen::Vector2d d = moved.position.head<2>() - stance.position.head<2>();
  const double lateral = -std::sin(stance.yaw) * d.x() + std::cos(stance.yaw) * d.y();
  const double outward = movedSide == Side::kLeft ? lateral : -lateral;
  if (outward < robot.reach.minWidth) {
    std::ostringstream s;
    s << "the " << (movedSide == Side::kLeft ? "left" : "right") << " foot would cross the stance foot or come too "
      << "close to it: " << outward << " m beside it, at least " << robot.reach.minWidth << " m needed";
    where.fail(s.str());
  }
  if (outward > robot.reach.maxWidth) {
    std::ostringstream s;
    s << "the feet are " << outward << " m apart sideways, beyond the reach of " << robot.reach.maxWidth << " m";
    where.fail(s.str());
  }
}

}  // namespace

planner::RobotParameters parseRobotParameters(const std::string& text, const std::string& source) {
  const Field top = detail::parseDocument(text, source, "wpg-robot 1");
  top.onlyKeys(
      {"format", "name", "m_t", "m_F", "g", "Theta_t", "foot", "leg", "reach", "z_CoM", "z_t_safety", "zmp_safety"});
  planner::RobotParameters r;
  r.torsoMass = top["m_t"].positive("kg");
  r.footMass = top["m_F"].positive("kg");
  r.gravity = top["g"].positive("m/s^2");
  const auto inertia = top["Theta_t"].numbers(3, "kg m^2");
  for (int i = 0; i < 3; ++i) {
    if (!(inertia[i] > 0.0)) top["Theta_t"].fail("expected three positive principal moments [kg m^2]");
  }
  r.torsoInertia = Eigen::Vector3d(inertia[0], inertia[1], inertia[2]).asDiagonal();

  const Field foot = top["foot"];
  foot.onlyKeys({"L_foot", "width", "heel_length", "ankle_forward"});
  r.foot.length = foot["L_foot"].positive("m");
  r.foot.width = foot["width"].positive("m");
  r.foot.heelLength = foot["heel_length"].number("m", 0.0, r.foot.length);
  r.foot.ankleForward = foot["ankle_forward"].number("m", 0.0, r.foot.length);

  const Field leg = top["leg"];
  leg.onlyKeys({"l", "ankle", "knee", "hip"});
  const auto l = leg["l"].numbers(7, "m");
  for (int i = 0; i < 7; ++i) {
    if (l[i] < 0.0) leg["l"].fail("l" + std::to_string(i + 1) + " must not be negative");
    r.leg.l[i] = l[i];
  }
  r.leg.ankle = range(leg["ankle"], "rad");
  r.leg.knee = range(leg["knee"], "rad");
  r.leg.hip = range(leg["hip"], "rad");

  const Field reach = top["reach"];
  reach.onlyKeys({"step_length", "step_height", "min_width", "max_width"});
  r.reach.stepLength = reach["step_length"].positive("m");
  r.reach.stepHeight = reach["step_height"].positive("m");
  r.reach.minWidth = reach["min_width"].number("m", 0.0);
  r.reach.maxWidth = reach["max_width"].positive("m");
  if (!(r.reach.maxWidth > r.reach.minWidth)) reach["max_width"].fail("must exceed min_width");

  r.comHeight = top["z_CoM"].positive("m");
  r.torsoHeightSafety = top["z_t_safety"].number("m", 0.0, 0.2);
  r.zmpSafety = top["zmp_safety"].number("m", 0.0, 0.5 * r.foot.width);
  return r;
}

planner::RobotParameters loadRobotParameters(const std::string& path) {
  return parseRobotParameters(detail::readFile(path), path);
}

namespace {

controllers::TripParameters parseTrip(const Field& f) {
  f.onlyKeys({"enabled", "min_speed", "force", "time", "retreat", "lift", "lift_time", "over_time", "lower_speed",
              "shift_time", "walk_on", "walk_on_delay", "walk_on_blend"});
  controllers::TripParameters p;
  p.enabled = f["enabled"].choice({"true", "false"}) == "true";
  p.minSpeed = f["min_speed"].number("m/s", 0.01, 10.0);
  p.force = f["force"].number("N", 1.0, 10000.0);
  p.time = f["time"].number("s", 0.0, 1.0);
  p.retreat = f["retreat"].number("m", 0.0, 0.3);
  p.lift = f["lift"].number("m", 0.0, 0.5);
  p.liftTime = f["lift_time"].number("s", 0.01, 10.0);
  p.overTime = f["over_time"].number("s", 0.01, 10.0);
  p.lowerSpeed = f["lower_speed"].number("m/s", 0.01, 10.0);
  p.shiftTime = f["shift_time"].number("s", 0.1, 10.0);
  p.walkOn = f["walk_on"].choice({"true", "false"}) == "true";
  p.walkOnDelay = f["walk_on_delay"].number("s", 0.0, 10.0);
  p.walkOnBlend = f["walk_on_blend"].number("s", 0.01, 10.0);
  return p;
}

}  // namespace

sim::ClosedLoopParameters parseControllerParameters(const std::string& text, const std::string& source) {
  const Field top = detail::parseDocument(text, source, "wpg-controller 1");
  top.onlyKeys({"format", "ik", "stabilizer", "estimator", "closed_loop", "replanning", "trip", "fall", "violations"});
  sim::ClosedLoopParameters parameters;
  controllers::ControllerParameters& o = parameters.controller;

  const Field ik = top["ik"];
  ik.onlyKeys({"foot_gain", "com_gain", "torso_gain", "damping", "posture_gain", "limit_gain", "limit_margin",
               "arm_momentum_gain", "arm_regularisation"});
  o.ik.footGain = ik["foot_gain"].positive("1/s");
  o.ik.comGain = ik["com_gain"].positive("1/s");
  o.ik.torsoGain = ik["torso_gain"].positive("1/s");
  o.ik.damping = ik["damping"].number("1", 0.0, 1.0);
  o.ik.postureGain = ik["posture_gain"].number("1/s", 0.0, 100.0);
  o.ik.limitGain = ik["limit_gain"].number("rad/s", 0.0, 100.0);
  o.ik.limitMargin = ik["limit_margin"].number("rad", 0.0, 1.0);
  o.ik.armMomentumGain = ik["arm_momentum_gain"].number("1", 0.0, 1.0);
  o.ik.armRegularisation = ik["arm_regularisation"].positive("(N m s)^2");

  const Field st = top["stabilizer"];
  st.onlyKeys({"enabled",           "torso_tilt_gain",    "torso_rate_gain",  "max_zmp_shift",   "admittance",
               "admittance_leak",   "force_gain",         "force_leak",       "landing_gain",    "late_contact_depth",
               "touchdown_release", "edge_contact_speed", "zmp_gain",         "com_gain",        "zmp_leak",
               "max_rotation",      "max_com_shift",      "max_height_shift", "min_load",        "anchor_time",
               "swing_anchor_time", "anchor_yaw",         "swing_aim",        "ground_deadband", "ground_settle_time"});
  controllers::StabilizerParameters& k = o.stabilizer;
  o.stabilize = st["enabled"].choice({"true", "false"}) == "true";
  k.torsoTiltGain = st["torso_tilt_gain"].number("m/rad", 0.0, 10.0);
  k.torsoRateGain = st["torso_rate_gain"].number("m s/rad", 0.0, 10.0);
  k.maxZmpShift = st["max_zmp_shift"].number("m", 0.0, 0.2);
  k.admittance = st["admittance"].number("rad/(N m s)", 0.0, 1.0);
  k.admittanceLeak = st["admittance_leak"].positive("s");
  k.forceGain = st["force_gain"].number("m/(N s)", 0.0, 1.0);
  k.forceLeak = st["force_leak"].positive("s");
  k.landingGain = st["landing_gain"].number("m/(N s)", 0.0, 1.0);
  k.lateContactDepth = st["late_contact_depth"].number("m", 0.0, 0.2);
  k.touchdownRelease = st["touchdown_release"].number("s", 0.0, 10.0);
  k.edgeContactSpeed = st["edge_contact_speed"].number("m/s", 0.0, 10.0);
  k.zmpGain = st["zmp_gain"].number("1/s", 0.0, 100.0);
  k.comGain = st["com_gain"].number("1/s", 0.0, 100.0);
  if (!(k.comGain > k.zmpGain))
    st["com_gain"].fail("must exceed zmp_gain (the CoM-ZMP feedback is unstable otherwise)");
  k.zmpLeak = st["zmp_leak"].positive("s");
  k.maxRotation = st["max_rotation"].number("rad", 0.0, 0.5);
  k.maxComShift = st["max_com_shift"].number("m", 0.0, 0.2);
  k.maxHeightShift = st["max_height_shift"].number("m", 0.0, 0.1);
  k.minLoad = st["min_load"].number("N", 0.0, 1000.0);
  k.anchorTime = st["anchor_time"].number("s", 0.0, 10.0);
  k.swingAnchorTime = st["swing_anchor_time"].number("s", 0.0, 10.0);
  k.anchorOwnYaw = st["anchor_yaw"].choice({"load_weighted", "own"}) == "own";
  k.swingAimStanceYaw = st["swing_aim"].choice({"world", "stance_yaw"}) == "stance_yaw";
  k.groundDeadband = st["ground_deadband"].number("m", 0.0, 0.1);
  k.groundSettleTime = st["ground_settle_time"].number("s", 0.0, 1.0);

  const Field es = top["estimator"];
  es.onlyKeys({"contact_force", "switch_force", "handover_band", "yaw_time", "tilt_time", "velocity_fusion_time"});
  o.estimator.contactForce = es["contact_force"].number("N", 0.0, 2000.0);
  o.estimator.switchForce = es["switch_force"].number("N", 0.0, 2000.0);
  if (!(o.estimator.switchForce <= o.estimator.contactForce))
    es["switch_force"].fail("must not exceed contact_force (a closed switch lowers the threshold)");
  o.estimator.handoverBand = es["handover_band"].number("1", 0.01, 1.0);
  o.estimator.yawTime = es["yaw_time"].number("s", 0.0, 100.0);
  o.estimator.tiltTime = es["tilt_time"].number("s", 0.0, 100.0);
  o.estimator.velocityFusionTime = es["velocity_fusion_time"].number("s", 0.0, 10.0);

  const Field loop = top["closed_loop"];
  loop.onlyKeys({"settle_time", "hold_time"});
  o.settleTime = loop["settle_time"].number("s", 0.01, 60.0);
  parameters.holdTime = loop["hold_time"].number("s", 0.0, 60.0);

  const Field replan = top["replanning"];
  replan.onlyKeys({"period", "latency", "mode", "from_landed_footholds", "min_foothold_correction"});
  o.replanning.period = replan["period"].number("s", 0.01, 10.0);
  o.replanning.latency = replan["latency"].number("s", 0.0, 1.0);
  o.replanning.asynchronous = replan["mode"].choice({"deterministic", "asynchronous"}) == "asynchronous";
  o.replanning.fromLandedFootholds = replan["from_landed_footholds"].choice({"true", "false"}) == "true";
  o.replanning.minFootholdCorrection = replan["min_foothold_correction"].number("m", 0.0, 0.1);
  o.trip = parseTrip(top["trip"]);

  const Field fall = top["fall"];
  fall.onlyKeys({"min_pelvis_height", "max_tilt"});
  parameters.fall.minPelvisHeight = fall["min_pelvis_height"].number("m", 0.0, 2.0);
  parameters.fall.maxTilt = fall["max_tilt"].number("rad", 0.0, M_PI);

  const Field violations = top["violations"];
  violations.onlyKeys({"range_margin", "torque_limit_time"});
  parameters.violations.rangeMargin = violations["range_margin"].number("rad", 0.0, 1.0);
  parameters.violations.torqueLimitTime = violations["torque_limit_time"].number("s", 0.0, 60.0);
  return parameters;
}

sim::ClosedLoopParameters loadControllerParameters(const std::string& path) {
  return parseControllerParameters(detail::readFile(path), path);
}

namespace {

int ticks(const Field& f) {
  const double v = f.number("ticks", 0.0, 1000.0);
  if (v != std::floor(v)) f.fail("expected a whole number of ticks, got " + f.node().Scalar());
  return static_cast<int>(v);
}

sim::DriveParameters parseDrives(const Field& f) {
  f.onlyKeys(
      {"coulomb_friction", "viscous_friction", "backlash", "no_load_speed", "corner_speed", "velocity_feedforward"});
  sim::DriveParameters d;
  d.coulombFriction = f["coulomb_friction"].number("N m", 0.0, 1000.0);
  d.viscousFriction = f["viscous_friction"].number("N m s/rad", 0.0, 1000.0);
  d.backlash = f["backlash"].number("rad", 0.0, 0.1);
  d.noLoadSpeed = f["no_load_speed"].number("rad/s", 0.0, 1000.0);
  d.cornerSpeed = f["corner_speed"].number("rad/s", 0.0, 1000.0);
  d.velocityFeedforward = f["velocity_feedforward"].number("1", 0.0, 1.0);
  if (d.noLoadSpeed > 0.0 && !(d.cornerSpeed < d.noLoadSpeed)) {
    f["corner_speed"].fail("expected less than no_load_speed (" + f["no_load_speed"].node().Scalar() + ")");
  }
  return d;
}

}  // namespace

sim::SensorModelParameters parseSensorParameters(const std::string& text, const std::string& source) {
  const Field top = detail::parseDocument(text, source, "wpg-sensors 1");
  top.onlyKeys(
      {"format", "seed", "encoders", "imu", "force_torque", "contact_switches", "delay", "drives", "sole_pads"});
  sim::SensorModelParameters p;
  const double seed = top["seed"].number("1", 0.0, 9007199254740992.0);
  if (seed != std::floor(seed)) top["seed"].fail("expected a whole number");
  p.seed = static_cast<std::uint64_t>(seed);
  const Field enc = top["encoders"];
  enc.onlyKeys({"resolution", "noise", "rate_noise", "offset"});
  p.encoderResolution = enc["resolution"].number("rad", 0.0, 0.1);
  p.encoderNoise = enc["noise"].number("rad", 0.0, 0.1);
  p.encoderRateNoise = enc["rate_noise"].number("rad/s", 0.0, 10.0);
  p.encoderOffset = enc["offset"].number("rad", 0.0, 0.1);
  const Field imu = top["imu"];
  imu.onlyKeys({"attitude_noise", "attitude_bias", "attitude_bias_walk", "misalignment", "gyro_noise", "gyro_bias_walk",
                "accelerometer_noise", "accelerometer_bias"});
  p.attitudeNoise = imu["attitude_noise"].number("rad", 0.0, 0.5);
  p.attitudeBias = imu["attitude_bias"].number("rad", 0.0, 0.5);
  p.attitudeBiasWalk = imu["attitude_bias_walk"].number("rad/sqrt(s)", 0.0, 0.1);
  p.misalignment = imu["misalignment"].number("rad", 0.0, 0.5);
  p.gyroNoise = imu["gyro_noise"].number("rad/s", 0.0, 10.0);
  p.gyroBiasWalk = imu["gyro_bias_walk"].number("rad/s/sqrt(s)", 0.0, 1.0);
  p.accelerometerNoise = imu["accelerometer_noise"].number("m/s^2", 0.0, 100.0);
  p.accelerometerBias = imu["accelerometer_bias"].number("m/s^2", 0.0, 10.0);
  const Field ft = top["force_torque"];
  ft.onlyKeys(
      {"force_noise", "torque_noise", "force_offset", "torque_offset", "force_drift", "torque_drift", "cutoff"});
  p.forceNoise = ft["force_noise"].number("N", 0.0, 1000.0);
  p.torqueNoise = ft["torque_noise"].number("N m", 0.0, 100.0);
  p.forceOffset = ft["force_offset"].number("N", 0.0, 1000.0);
  p.torqueOffset = ft["torque_offset"].number("N m", 0.0, 100.0);
  p.forceDrift = ft["force_drift"].number("N/sqrt(s)", 0.0, 100.0);
  p.torqueDrift = ft["torque_drift"].number("N m/sqrt(s)", 0.0, 10.0);
  p.ftCutoff = ft["cutoff"].number("Hz", 0.0, 1e6);
  const Field sw = top["contact_switches"];
  sw.onlyKeys({"force"});
  p.switchForce = sw["force"].number("N", 0.0, 2000.0);
  const Field delay = top["delay"];
  delay.onlyKeys({"sensor_ticks", "actuator_ticks"});
  p.sensorDelay = ticks(delay["sensor_ticks"]);
  p.actuatorDelay = ticks(delay["actuator_ticks"]);
  p.drives = parseDrives(top["drives"]);
  const Field pads = top["sole_pads"];
  pads.onlyKeys({"modulus", "thickness", "loss_factor"});
  p.solePads.modulus = pads["modulus"].number("Pa", 0.0, 1e10);
  p.solePads.thickness = pads["thickness"].number("m", 0.0, 0.1);
  if (!(p.solePads.thickness > 0.0)) pads["thickness"].fail("expected a thickness > 0");
  p.solePads.lossFactor = pads["loss_factor"].number("1", 0.0, 10.0);
  return p;
}

sim::ModelError parseModelError(const std::string& text, const std::string& source) {
  const Field top = detail::parseDocument(text, source, "wpg-model-error 1");
  top.onlyKeys({"format", "bodies", "joint_stiffness_scale"});
  sim::ModelError error;
  error.source = source;
  if (top.has("joint_stiffness_scale")) {
    error.jointStiffnessScale = top["joint_stiffness_scale"].number("1", 0.0, 100.0);
    if (!(error.jointStiffnessScale > 0.0)) top["joint_stiffness_scale"].fail("expected a scale > 0");
    if (!top.has("bodies")) return error;
  }
  const Field bodies = top["bodies"];
  if (!bodies.node().IsMap()) bodies.fail("expected the bodies by name, e.g. torso: {mass_scale: 1.05}");
  for (const auto& entry : bodies.node()) {
    const std::string name = entry.first.as<std::string>();
    const Field f = bodies[name];
    f.onlyKeys({"mass_scale", "com_offset"});
    sim::BodyError e;
    e.body = name;
    if (f.has("mass_scale")) {
      e.massScale = f["mass_scale"].number("1", 0.0, 10.0);
      if (!(e.massScale > 0.0)) f["mass_scale"].fail("expected a scale > 0");
    }
    if (f.has("com_offset")) {
      e.comOffset = smallOffset(f["com_offset"]);
    }
    error.bodies.push_back(e);
  }
  if (error.bodies.empty()) bodies.fail("expected at least one body");
  return error;
}

sim::ModelError loadModelError(const std::string& path) { return parseModelError(detail::readFile(path), path); }

sim::SensorModelParameters loadSensorParameters(const std::string& path) {
  return parseSensorParameters(detail::readFile(path), path);
}

namespace {

/// A vector of three finite numbers, each within +-limit [unit].
Eigen::Vector3d boundedVector(const Field& f, const std::string& unit, double limit) {
  const auto v = f.numbers(3, unit);
  for (double x : v) {
    if (std::abs(x) > limit) f.fail("expected three numbers within +-" + std::to_string(limit) + " [" + unit + "]");
  }
  return {v[0], v[1], v[2]};
}

/// disturbances: {pushes, ft_dropouts, imu_bias_steps, friction_patches}, each a list (all optional).
sim::Disturbances parseDisturbanceSection(const Field& f) {
  f.onlyKeys({"pushes", "ft_dropouts", "imu_bias_steps", "friction_patches"});
  sim::Disturbances d;
  if (f.has("pushes")) {
    for (const Field& p : f["pushes"].items()) {
      p.onlyKeys({"t", "duration", "body", "force"});
      sim::Push push;
      push.time = p["t"].number("s", 0.0, 1e4);
      push.duration = p["duration"].number("s", 0.001, 10.0);
      push.body = p["body"].text();
      push.force = boundedVector(p["force"], "N", 5000.0);
      d.pushes.push_back(push);
    }
  }
  if (f.has("ft_dropouts")) {
    for (const Field& p : f["ft_dropouts"].items()) {
      p.onlyKeys({"t", "duration", "foot"});
      sim::FtDropout drop;
      drop.time = p["t"].number("s", 0.0, 1e4);
      drop.duration = p["duration"].number("s", 0.001, 100.0);
      drop.foot = p["foot"].choice({"left", "right"}) == "left" ? 0 : 1;
      d.dropouts.push_back(drop);
    }
  }
  if (f.has("imu_bias_steps")) {
    for (const Field& p : f["imu_bias_steps"].items()) {
      p.onlyKeys({"t", "gyro", "attitude"});
      sim::ImuBiasStep bias;
      bias.time = p["t"].number("s", 0.0, 1e4);
      if (p.has("gyro")) bias.gyro = boundedVector(p["gyro"], "rad/s", 1.0);
      if (p.has("attitude")) bias.attitude = boundedVector(p["attitude"], "rad", 0.5);
      if (!p.has("gyro") && !p.has("attitude")) p.fail("expected gyro [rad/s] or attitude [rad] (or both)");
      d.biases.push_back(bias);
    }
  }
  if (f.has("friction_patches")) {
    std::set<std::string> names;
    for (const Field& p : f["friction_patches"].items()) {
      p.onlyKeys({"name", "center", "size", "friction"});
      sim::FrictionPatch patch;
      patch.name = p["name"].text();
      if (!names.insert(patch.name).second) p["name"].fail("a second patch named '" + patch.name + "'");
      const auto c = p["center"].numbers(2, "m");
      const auto z = p["size"].numbers(2, "m");
      if (!(z[0] > 0.0 && z[1] > 0.0)) p["size"].fail("expected two positive extents [m]");
      patch.center = {c[0], c[1]};
      patch.size = {z[0], z[1]};
      patch.friction = p["friction"].number("1", 0.01, 2.0);
      d.patches.push_back(patch);
    }
  }
  return d;
}

/// One step of a foothold sequence, checked against the robot's reach from the feet at `left`,
/// `right` (updated to after the step).
planner::Step parseStep(const Field& f, FootPose& left, FootPose& right, const planner::RobotParameters& robot) {
  planner::Step step;
  step.side = f["side"].choice({"left", "right"}) == "left" ? Side::kLeft : Side::kRight;
  step.target = footPose(f);
  step.duration = f["duration"].number("s", 0.3, 10.0);
  FootPose& moving = step.side == Side::kLeft ? left : right;
  const FootPose& stance = step.side == Side::kLeft ? right : left;
  const double length = (step.target.position.head<2>() - moving.position.head<2>()).norm();
  if (length > robot.reach.stepLength) {
    f.fail("the foothold is out of leg reach: the foot would travel " + std::to_string(length) + " m, at most " +
           std::to_string(robot.reach.stepLength) + " m");
  }
  const double rise = std::abs(step.target.position.z() - moving.position.z());
  if (rise > robot.reach.stepHeight) {
    f.fail("the foothold is out of leg reach: a height change of " + std::to_string(rise) + " m, at most " +
           std::to_string(robot.reach.stepHeight) + " m");
  }
  checkStance(f, step.side, step.target, stance, robot);
  moving = step.target;
  return step;
}

/// events: [{name, t, from_step, steps: [...]}], by time; each event's steps are checked against the
/// reach from the feet after the steps before from_step (as known at its time).
std::vector<planner::StepEvent> stepEvents(const Field& list, const planner::Scenario& s,
                                           const planner::RobotParameters& robot) {
  std::vector<planner::StepEvent> events;
  std::vector<planner::Step> known = s.steps;
  for (const Field& f : list.items()) {
    f.onlyKeys({"name", "t", "from_step", "steps"});
    planner::StepEvent e;
    e.name = f["name"].text();
    e.time = f["t"].number("s", 0.0, 1e4);
    if (!events.empty() && e.time < events.back().time) f["t"].fail("events must be in time order");
    const double from = f["from_step"].number("1", 1.0, 1e4);
    if (from != std::floor(from)) f["from_step"].fail("expected a whole step index >= 1");
    e.fromStep = static_cast<std::size_t>(from);
    if (e.fromStep > known.size()) {
      f["from_step"].fail("the walk has " + std::to_string(known.size()) + " steps then (indices from 0)");
    }
    FootPose left = s.startLeft, right = s.startRight;
    for (std::size_t i = 0; i < e.fromStep; ++i) (known[i].side == Side::kLeft ? left : right) = known[i].target;
    const auto steps = f["steps"].items();
    if (steps.empty()) f["steps"].fail("expected at least one step (to stop, close the feet)");
    for (const Field& step : steps) e.steps.push_back(parseStep(step, left, right, robot));
    known.resize(e.fromStep);
    known.insert(known.end(), e.steps.begin(), e.steps.end());
    events.push_back(std::move(e));
  }
  if (events.empty()) list.fail("expected at least one event");
  return events;
}

/// command: {step_duration, width, max_turn, velocities: [{t, vx, vy, omega}, ...]}: by time, the
/// first at 0, the last zero (the robot stops).
planner::CommandMode commandMode(const Field& f, const planner::RobotParameters& robot) {
  f.onlyKeys({"step_duration", "width", "max_turn", "max_acceleration", "max_angular_acceleration", "velocities"});
  planner::CommandMode c;
  c.stepDuration = f["step_duration"].number("s", 0.3, 10.0);
  c.width = f["width"].number("m", robot.reach.minWidth, robot.reach.maxWidth);
  c.maxTurn = f["max_turn"].number("rad", 0.0, 0.8);
  c.maxAcceleration = f["max_acceleration"].positive("m/s^2");
  c.maxAngularAcceleration = f["max_angular_acceleration"].positive("rad/s^2");
  for (const Field& v : f["velocities"].items()) {
    v.onlyKeys({"t", "vx", "vy", "omega"});
    planner::VelocityCommand command;
    command.time = v["t"].number("s", 0.0, 1e4);
    command.vx = v["vx"].number("m/s", -1.0, 1.0);
    command.vy = v["vy"].number("m/s", -1.0, 1.0);
    command.omega = v["omega"].number("rad/s", -2.0, 2.0);
    if (c.commands.empty() && command.time != 0.0) v["t"].fail("the first command must start at 0 s");
    if (!c.commands.empty() && !(command.time > c.commands.back().time)) v["t"].fail("commands must be in time order");
    c.commands.push_back(command);
  }
  if (c.commands.size() < 2) f["velocities"].fail("expected at least two commands, the last zero (stop)");
  const planner::VelocityCommand& last = c.commands.back();
  if (last.vx != 0.0 || last.vy != 0.0 || last.omega != 0.0) {
    f["velocities"].fail("the last command must be zero: the robot stops");
  }
  return c;
}

}  // namespace

namespace {

/// The terrain boxes as the planner believes them (`center`), and each box's `error` (where it
/// really is: center + error).
std::vector<std::pair<planner::TerrainBox, Eigen::Vector3d>> terrainBoxes(const Field& top) {
  std::vector<std::pair<planner::TerrainBox, Eigen::Vector3d>> terrain;
  if (!top.has("terrain")) return terrain;
  for (const Field& f : top["terrain"].items()) {
    f.onlyKeys({"name", "center", "size", "error"});
    planner::TerrainBox box;
    box.name = f["name"].text();
    const auto c = f["center"].numbers(3, "m");
    const auto z = f["size"].numbers(3, "m");
    for (int i = 0; i < 3; ++i) {
      if (!(z[i] > 0.0)) f["size"].fail("expected three positive extents [m]");
    }
    box.center = {c[0], c[1], c[2]};
    box.size = {z[0], z[1], z[2]};
    terrain.emplace_back(box, f.has("error") ? smallOffset(f["error"]) : Eigen::Vector3d::Zero());
  }
  return terrain;
}

/// The planner's part of a scenario file but its terrain: footholds, timing, lean, events,
/// command, horizon.
planner::Scenario planPart(const Field& top, const planner::RobotParameters& robot) {
  planner::Scenario s;
  s.name = top["name"].text();
  s.description = top.has("description") ? top["description"].text() : "";
  s.collocation = !top.has("collocation") || top["collocation"].choice({"quintic", "cubic"}) == "quintic"
                      ? planner::CollocationMode::kQuintic
                      : planner::CollocationMode::kCubic;
  s.stepHeight = top["step_height"].number("m", 0.0, 0.5);
  s.finalDoubleSupport = top["final_double_support"].number("s", 0.1, 60.0);  // standing after the last step
  if (top.has("initial_double_support")) s.initialDoubleSupport = top["initial_double_support"].number("s", 0.0, 10.0);
  if (top.has("torso")) {
    const Field torso = top["torso"];
    torso.onlyKeys({"pitch", "roll"});
    if (torso.has("pitch")) s.torsoLean.pitch = torso["pitch"].number("rad", -0.3, 0.3);
    if (torso.has("roll")) s.torsoLean.roll = torso["roll"].number("rad", -0.2, 0.2);
  }

  const Field start = top["start"];
  start.onlyKeys({"left", "right"});
  s.startLeft = footPose(start["left"]);
  s.startRight = footPose(start["right"]);
  checkStance(start, Side::kLeft, s.startLeft, s.startRight, robot);

  if (top.has("command")) {
    if (top.has("steps")) top["steps"].fail("a scenario has steps or a command, not both");
    if (top.has("events")) top["events"].fail("events replace steps; a command scenario has none");
    s.command = commandMode(top["command"], robot);
    if (!top.has("horizon")) top.fail("missing field 'horizon' (a command scenario plans this many steps ahead)");
  } else {
    FootPose left = s.startLeft, right = s.startRight;
    const auto steps = top["steps"].items();
    if (steps.empty()) top["steps"].fail("expected at least one step");
    for (const Field& f : steps) s.steps.push_back(parseStep(f, left, right, robot));
  }
  if (top.has("horizon")) {
    const double h = top["horizon"].number("steps", 2.0, 1000.0);
    if (h != std::floor(h)) top["horizon"].fail("expected a whole number of steps >= 2");
    s.horizon = static_cast<int>(h);
  }
  if (top.has("events")) s.events = stepEvents(top["events"], s, robot);
  return s;
}

/// One block of bounds: any of kExpectationUnits' keys, each a number >= 0 in its unit.
Expectations expectationBlock(const Field& block) {
  Expectations bounds;
  std::set<std::string> known;
  for (const auto& [key, unit] : kExpectationUnits) known.insert(key);
  block.onlyKeys(known);
  for (const auto& [key, unit] : kExpectationUnits) {
    if (block.has(key)) bounds[key] = block[key].number(unit, 0.0);
  }
  return bounds;
}

/// The `expect:` section: bounds on a closed-loop run, one block for both collocation modes or a
/// `quintic:` and a `cubic:` block with the same keys.
std::map<planner::CollocationMode, Expectations> expectations(const Field& top) {
  using planner::CollocationMode;
  std::map<CollocationMode, Expectations> out = {{CollocationMode::kQuintic, {}}, {CollocationMode::kCubic, {}}};
  if (!top.has("expect")) return out;
  const Field expect = top["expect"];
  if (!expect.has("quintic") && !expect.has("cubic")) {
    out[CollocationMode::kQuintic] = out[CollocationMode::kCubic] = expectationBlock(expect);
    return out;
  }
  expect.onlyKeys({"quintic", "cubic"});  // blocks per mode: no bound beside them
  if (!expect.has("quintic") || !expect.has("cubic")) {
    expect.fail("expected a block per mode, quintic: and cubic:, or one block for both");
  }
  out[CollocationMode::kQuintic] = expectationBlock(expect["quintic"]);
  out[CollocationMode::kCubic] = expectationBlock(expect["cubic"]);
  std::set<std::string> q, c;
  for (const auto& [key, v] : out[CollocationMode::kQuintic]) q.insert(key);
  for (const auto& [key, v] : out[CollocationMode::kCubic]) c.insert(key);
  if (q != c) expect.fail("the quintic: and cubic: blocks must bound the same metrics");
  return out;
}

}  // namespace

ScenarioFile parseScenario(const std::string& text, const std::string& source, const planner::RobotParameters& robot) {
  const Field top = detail::parseDocument(text, source, "wpg-scenario 1");
  top.onlyKeys({"format", "name", "description", "collocation", "step_height", "initial_double_support",
                "final_double_support", "torso", "start", "steps", "terrain", "expect", "events", "command", "horizon",
                "disturbances"});
  ScenarioFile file;
  file.plan = planPart(top, robot);
  for (auto [box, error] : terrainBoxes(top)) {
    file.plan.terrain.push_back(box);
    box.center += error;
    file.world.terrain.push_back(box);
  }
  if (top.has("disturbances")) file.world.disturbances = parseDisturbanceSection(top["disturbances"]);
  file.expect = expectations(top);
  return file;
}

const Expectations& ScenarioFile::expectFor(planner::CollocationMode mode) const {
  static const Expectations kNone;
  const auto it = expect.find(mode);
  return it == expect.end() ? kNone : it->second;
}

ScenarioFile loadScenario(const std::string& path, const planner::RobotParameters& robot) {
  return parseScenario(detail::readFile(path), path, robot);
}

}  // namespace wpg::config
