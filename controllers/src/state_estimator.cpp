#include "wpg/controllers/state_estimator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wpg/controllers/leaky_integrator.h"
#include "wpg/error.h"

namespace wpg::controllers {
namespace {

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }
Eigen::Matrix3d yawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// The base's angular velocity in the world: the gyro's minus that of the joints between the
// base and the IMU (the torso body's velocity with the base at rest).
Eigen::Vector3d baseRateOf(const mjModel& m, const mjData& d, int torso, const Eigen::Matrix3d& base,
                           const Eigen::Vector3d& torsoRateWorld) {
  mjtNum v[6];
  mj_objectVelocity(&m, &d, mjOBJ_BODY, torso, v, 0);
  return torsoRateWorld - base * Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

StateEstimator::StateEstimator(const RobotModel& model, const EstimatorParameters& parameters)
    : m_(model.get()), data_(model.get()), p_(parameters) {
  root_ = model.id(mjOBJ_BODY, "pelvis");
  const int free = m_.body_jntadr[root_];
  if (free < 0 || m_.jnt_type[free] != mjJNT_FREE) {
    throw wpg::InvalidArgumentError(model.path() + ": the body 'pelvis' has no free joint");
  }
  rootQ_ = m_.jnt_qposadr[free];
  imu_ = model.id(mjOBJ_SITE, "imu");
  torso_ = m_.site_bodyid[imu_];
  for (int f = 0; f < 2; ++f) {
    const std::string side = f == 0 ? "left" : "right";
    FootIds& i = ids_[f];
    i.body = model.id(mjOBJ_BODY, side + "_foot");
    i.toe = model.id(mjOBJ_BODY, side + "_toe");
    i.sole = model.id(mjOBJ_SITE, side + "_sole_site");
    i.tip = model.id(mjOBJ_SITE, side + "_toe_tip_site");
    i.ft = model.id(mjOBJ_SITE, side + "_ft_site");
    for (int c = 0; c < 4; ++c) i.switches[c] = model.id(mjOBJ_SITE, side + "_switch_" + kSoleCornerNames[c]);
    const mjtNum* q = m_.site_quat + 4 * i.ft;
    if (m_.site_bodyid[i.ft] != i.body || m_.body_parentid[i.toe] != i.body || q[0] != 1.0 || q[1] != 0.0 ||
        q[2] != 0.0 || q[3] != 0.0) {
      throw wpg::InvalidArgumentError(model.path() + ": the " + side +
                                      " F/T site must be on the foot body, aligned with it, and the toe its child");
    }
    // The sole in the F/T frame, from the switch corners (the site frame is the body frame here).
    const Eigen::Vector3d heel = Eigen::Map<const Eigen::Vector3d>(m_.site_pos + 3 * i.switches[kHeelLeft]);
    const Eigen::Vector3d ft = Eigen::Map<const Eigen::Vector3d>(m_.site_pos + 3 * i.ft);
    i.toeOffset = Eigen::Map<const Eigen::Vector3d>(m_.body_pos + 3 * i.toe) - ft;
    const Eigen::Vector3d toe = i.toeOffset + Eigen::Map<const Eigen::Vector3d>(m_.site_pos + 3 * i.switches[kToeLeft]);
    i.soleHeight = heel.z() - ft.z();
    i.heelEnd = heel.x() - ft.x();
    i.toeEnd = toe.x();
    i.halfWidth = std::abs(heel.y() - ft.y());
  }
  jacobian_.resize(3, m_.nv);
  jointQ_.resize(m_.nu);
  jointV_.resize(m_.nu);
  for (int a = 0; a < m_.nu; ++a) {
    if (m_.actuator_trntype[a] != mjTRN_JOINT) {
      throw wpg::InvalidArgumentError(model.path() + ": actuator " + std::to_string(a) + " does not drive a joint");
    }
    jointQ_[a] = m_.jnt_qposadr[m_.actuator_trnid[2 * a]];
    jointV_[a] = m_.jnt_dofadr[m_.actuator_trnid[2 * a]];
  }
  configuration_.resize(m_.nq);
}

Eigen::Vector3d StateEstimator::sitePosition(int site) const {
  return Eigen::Map<const Eigen::Vector3d>(data_.get().site_xpos + 3 * site);
}
Eigen::Matrix3d StateEstimator::siteFrame(int site) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_.get().site_xmat + 9 * site);
}
Eigen::Matrix3d StateEstimator::bodyFrame(int body) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_.get().xmat + 9 * body);
}

// The nominal model at the encoder readings with the base at the origin, unrotated: every
// position and frame of data_ is then in the base frame.
void StateEstimator::relativeKinematics(const SensorReadings& r) {
  if (r.q.size() != m_.nu || r.qdot.size() != m_.nu) {
    throw wpg::InvalidArgumentError("StateEstimator: readings of " + std::to_string(r.q.size()) + " encoders for " +
                                    std::to_string(m_.nu) + " actuated joints");
  }
  mjData& d = data_.get();
  for (int i = 0; i < 3; ++i) d.qpos[rootQ_ + i] = 0.0;
  d.qpos[rootQ_ + 3] = 1.0;
  for (int i = 4; i < 7; ++i) d.qpos[rootQ_ + i] = 0.0;
  for (int v = 0; v < m_.nv; ++v) d.qvel[v] = 0.0;
  for (int a = 0; a < m_.nu; ++a) {
    d.qpos[jointQ_[a]] = r.q[a];
    d.qvel[jointV_[a]] = r.qdot[a];
  }
  mj_kinematics(&m_, &d);
  mj_comPos(&m_, &d);
  mj_comVel(&m_, &d);
}

Eigen::Matrix3d StateEstimator::correction() const {
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(tilt_.x(), Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(tilt_.y(), Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  return tilt * yawRotation(yawOffset_);
}

void StateEstimator::orient(const Eigen::Quaterniond& imu) {
  base_ = correction() * imu.toRotationMatrix() * siteFrame(imu_).transpose();
}

void StateEstimator::footWrenches(const SensorReadings& r) {
  for (int f = 0; f < 2; ++f) {
    FootState& s = state_.feet[f];
    const Eigen::Matrix3d R = base_ * siteFrame(ids_[f].ft);
    s.wrench.force = R * r.feet[f].force;
    s.wrench.torque = R * r.feet[f].torque;
    s.switches = r.feet[f].switches;
    const double fz = s.wrench.force.z();
    s.contact = fz > p_.contactForce || (anySwitchClosed(s) && fz > p_.switchForce);
  }
}

// The centre of pressure on the sole plane in the F/T frame, from the reading plus the weight of
// the foot below the sensor (at its nominal CoM): tau = c x f for c = (x, y, h).
void StateEstimator::rollingPoint(int f, const SensorReadings& r, Eigen::Vector3d& point, Eigen::Vector3d& velocity) {
  const FootIds& i = ids_[f];
  const Eigen::Matrix3d R = siteFrame(i.ft);  // F/T frame in the base frame
  const Eigen::Vector3d origin = sitePosition(i.ft);
  const mjData& d = data_.get();
  const Eigen::Vector3d gravity = R.transpose() * base_.transpose() * Eigen::Vector3d(0.0, 0.0, m_.opt.gravity[2]);
  const Eigen::Vector3d weight = -m_.body_subtreemass[i.body] * gravity;  // what the ground carries of the foot
  const Eigen::Vector3d com = R.transpose() * (Eigen::Map<const Eigen::Vector3d>(d.subtree_com + 3 * i.body) - origin);
  const Eigen::Vector3d force = r.feet[f].force + weight, torque = r.feet[f].torque + com.cross(weight);
  Eigen::Vector3d c(0.0, 0.0, i.soleHeight);
  if (const auto cop = zmpOnPlane(force, torque, i.soleHeight)) {
    c.x() = std::clamp(cop->x(), i.heelEnd, i.toeEnd);
    c.y() = std::clamp(cop->y(), -i.halfWidth, i.halfWidth);
  }
  // Ahead of the toe joint the point belongs to the toe segment (which stays flat in toe-off).
  int body = i.body;
  Eigen::Vector3d p = origin + R * c;
  if (c.x() > i.toeOffset.x()) {
    body = i.toe;
    const Eigen::Matrix3d Rt = bodyFrame(i.toe);
    const Eigen::Vector3d toe = Eigen::Map<const Eigen::Vector3d>(d.xpos + 3 * i.toe);
    p = toe + Rt * (c - i.toeOffset);
  }
  point = p;
  mj_jac(&m_, &d, jacobian_.data(), nullptr, p.data(), body);
  velocity.noalias() = jacobian_ * Eigen::Map<const Eigen::VectorXd>(d.qvel, m_.nv);
}

// v_imu - v_base = w_base x R_base p_imu + R_base v_imu,rel (p, v_rel: the IMU site with the base at rest).
Eigen::Vector3d StateEstimator::imuFromBase() const {
  mjtNum v[6];
  mj_objectVelocity(&m_, &data_.get(), mjOBJ_SITE, imu_, v, 0);
  return baseRate_.cross(base_ * sitePosition(imu_)) + base_ * Eigen::Vector3d(v[3], v[4], v[5]);
}

double StateEstimator::footYaw(int f) const { return yawOf(base_ * bodyFrame(ids_[f].body)); }

bool StateEstimator::correctYaw(double dt, const Eigen::Quaterniond& imu) {
  if (!(p_.yawTime > 0.0)) return false;
  double error = 0.0, weight = 0.0;
  for (int f = 0; f < 2; ++f) {
    if (!state_.feet[f].contact || !contact_[f]) continue;
    const double w = std::max(0.0, state_.feet[f].wrench.force.z());
    error += w * wrap(touchdownYaw_[f] - footYaw(f));
    weight += w;
  }
  if (!(weight > 0.0)) return false;
  yawOffset_ = wrap(yawOffset_ + std::min(1.0, dt / p_.yawTime) * error / weight);
  orient(imu);
  return true;
}

bool StateEstimator::correctTilt(double gain, const Eigen::Quaterniond& imu) {
  // A small turn w of the world estimate moves a sole's normal n by w x n; w = (n_y, -n_x, 0)
  // makes it vertical.
  Eigen::Vector2d error = Eigen::Vector2d::Zero();
  double weight = 0.0;
  for (int f = 0; f < 2; ++f) {
    const FootState& s = state_.feet[f];
    const bool flat = std::all_of(s.switches.begin(), s.switches.end(), [](bool b) { return b; });
    if (!flat || !(s.wrench.force.z() > p_.contactForce)) continue;
    const Eigen::Vector3d n = base_ * bodyFrame(ids_[f].body).col(2);
    error += s.wrench.force.z() * Eigen::Vector2d(n.y(), -n.x());
    weight += s.wrench.force.z();
  }
  if (!(weight > 0.0) || !(gain > 0.0)) return false;
  tilt_ += gain * error / weight;  // roll and pitch only: no yaw creeps in
  orient(imu);
  return true;
}

double StateEstimator::odometryWeight(int f) const {
  // The more loaded foot carries the odometry; within the band of load shares around 1/2 both do,
  // blended by a smoothstep.
  if (!state_.feet[f].contact) return 0.0;
  const FootState& other = state_.feet[1 - f];
  const double load = std::max(0.0, state_.feet[f].wrench.force.z());
  if (!other.contact) return 1.0;
  const double total = load + std::max(0.0, other.wrench.force.z());
  if (!(total > 0.0)) return 0.5;
  const double x = std::clamp((load / total - 0.5) / p_.handoverBand + 0.5, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

void StateEstimator::legOdometry(const SensorReadings& r, double dt) {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double weight = 0.0;
  for (int f = 0; f < 2; ++f) {
    FootState& foot = state_.feet[f];
    const double w = odometryWeight(f);
    foot.anchored = w > 0.0;
    if (!foot.anchored) continue;
    Eigen::Vector3d p, v;
    rollingPoint(f, r, p, v);
    velocity -= w * (base_ * v + baseRate_.cross(base_ * p));
    weight += w;
  }
  const Eigen::Vector3d previous = state_.baseVelocity;
  // The IMU's prediction: its specific force plus gravity (in the air the only one; a coast at the
  // last velocity would fly up by g t^2 / 2), for the IMU's own point, which is where it measures.
  const Eigen::Vector3d g(m_.opt.gravity[0], m_.opt.gravity[1], m_.opt.gravity[2]);
  const Eigen::Vector3d lever = imuFromBase();
  const Eigen::Vector3d predicted = imuVelocity_ + dt * (correction() * (r.imu.orientation * r.imu.accelerometer) + g);
  imuVelocity_ = predicted;
  if (weight > 0.0) {  // pulled towards the odometry's (tau = 0: taken)
    imuVelocity_ += filterGain(dt, p_.velocityFusionTime) * (velocity / weight + lever - predicted);
  }
  state_.baseVelocity = imuVelocity_ - lever;
  state_.basePosition += 0.5 * dt * (previous + state_.baseVelocity);
  for (int f = 0; f < 2; ++f) {
    if (state_.feet[f].contact && !contact_[f]) touchdownYaw_[f] = footYaw(f);
    contact_[f] = state_.feet[f].contact;
  }
}

void StateEstimator::fillState(const SensorReadings& r) {
  const mjData& d = data_.get();
  const Eigen::Vector3d& p = state_.basePosition;
  state_.t = r.t;
  state_.base = Eigen::Quaterniond(base_);
  state_.torso = Eigen::Quaterniond(correction() * r.imu.orientation.toRotationMatrix());
  state_.torsoRate = state_.torso * r.imu.gyro;
  state_.com = p + base_ * Eigen::Map<const Eigen::Vector3d>(d.subtree_com + 3 * root_);
  for (int f = 0; f < 2; ++f) {
    FootState& s = state_.feet[f];
    s.sole = p + base_ * sitePosition(ids_[f].sole);
    s.toeTip = p + base_ * sitePosition(ids_[f].tip);
    s.orientation = Eigen::Quaterniond(base_ * bodyFrame(ids_[f].body));
    s.wrench.point = p + base_ * sitePosition(ids_[f].ft);
    s.com = p + base_ * Eigen::Map<const Eigen::Vector3d>(d.subtree_com + 3 * ids_[f].body);
    s.mass = m_.body_subtreemass[ids_[f].body];
  }
  configuration_ = Eigen::Map<const Eigen::VectorXd>(d.qpos, m_.nq);
  configuration_.segment<3>(rootQ_) = p;
  const Eigen::Quaterniond q = state_.base;
  configuration_.segment<4>(rootQ_ + 3) << q.w(), q.x(), q.y(), q.z();
}

const EstimatedState& StateEstimator::initialise(const SensorReadings& r, const Eigen::Vector3d& midSole, double yaw) {
  relativeKinematics(r);
  yawOffset_ = 0.0;
  tilt_.setZero();
  orient(r.imu.orientation);
  yawOffset_ = wrap(yaw - 0.5 * (footYaw(0) + footYaw(1)));
  orient(r.imu.orientation);
  footWrenches(r);
  if (p_.tiltTime > 0.0 && correctTilt(1.0, r.imu.orientation)) footWrenches(r);  // standing: level at once
  const Eigen::Vector3d mid = 0.5 * (sitePosition(ids_[0].sole) + sitePosition(ids_[1].sole));
  state_.basePosition = midSole - base_ * mid;
  state_.baseVelocity.setZero();
  baseRate_.setZero();
  imuVelocity_ = imuFromBase();
  for (int f = 0; f < 2; ++f) {
    contact_[f] = state_.feet[f].contact;
    touchdownYaw_[f] = footYaw(f);
    state_.feet[f].anchored = contact_[f];
  }
  fillState(r);
  initialised_ = true;
  return state_;
}

const EstimatedState& StateEstimator::update(const SensorReadings& r) {
  if (!initialised_) throw wpg::InvalidArgumentError("StateEstimator: update before initialise");
  const double dt = r.t - state_.t;
  if (!(dt > 0.0)) {
    throw wpg::InvalidArgumentError("StateEstimator: the time stamp " + std::to_string(r.t) +
                                    " s does not follow the previous one, " + std::to_string(state_.t) + " s");
  }
  relativeKinematics(r);
  orient(r.imu.orientation);
  footWrenches(r);
  if (correctYaw(dt, r.imu.orientation)) footWrenches(r);  // in the corrected frame
  if (p_.tiltTime > 0.0 && correctTilt(std::min(1.0, dt / p_.tiltTime), r.imu.orientation)) footWrenches(r);
  baseRate_ = baseRateOf(m_, data_.get(), torso_, base_, correction() * (r.imu.orientation * r.imu.gyro));
  legOdometry(r, dt);
  fillState(r);
  return state_;
}

}  // namespace wpg::controllers
