#include "wpg/controllers/inverse_kinematics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "wpg/error.h"

namespace wpg::controllers {
namespace {

Eigen::Quaterniond quaternion(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

/// The rotation vector of desired * current^-1 (world frame) [rad].
Eigen::Vector3d orientationError(const Eigen::Quaterniond& desired, const Eigen::Quaterniond& current) {
  Eigen::Quaterniond e = desired * current.conjugate();
  if (e.w() < 0.0) e.coeffs() = -e.coeffs();
  const Eigen::AngleAxisd aa(e);
  return aa.angle() * aa.axis();
}

}  // namespace

ResolvedRateIk::ResolvedRateIk(const RobotModel& robot, const Eigen::VectorXd& qpos, const IkParameters& parameters)
    : model_(robot.get()), data_(model_), parameters_(parameters) {
  const mjModel& model = model_;
  const auto id = [&robot](mjtObj type, const std::string& name) { return robot.id(type, name); };
  if (qpos.size() != model.nq) {
    throw wpg::InvalidArgumentError("ResolvedRateIk: " + std::to_string(qpos.size()) + " start coordinates for " +
                                    std::to_string(model.nq));
  }
  Eigen::Map<Eigen::VectorXd>(data_.get().qpos, model.nq) = qpos;
  leftSole_ = id(mjOBJ_SITE, "left_sole_site");
  rightSole_ = id(mjOBJ_SITE, "right_sole_site");
  leftFoot_ = id(mjOBJ_BODY, "left_foot");
  rightFoot_ = id(mjOBJ_BODY, "right_foot");
  torso_ = id(mjOBJ_BODY, "torso");
  root_ = id(mjOBJ_BODY, "pelvis");
  const int leftToe = id(mjOBJ_JOINT, "left_toe"), rightToe = id(mjOBJ_JOINT, "right_toe");
  leftToeQ_ = model.jnt_qposadr[leftToe];
  rightToeQ_ = model.jnt_qposadr[rightToe];
  leftToeV_ = model.jnt_dofadr[leftToe];
  rightToeV_ = model.jnt_dofadr[rightToe];
  for (const char* side : {"left", "right"}) {
    for (const char* joint : {"_shoulder_pitch", "_shoulder_roll", "_elbow"}) {
      armDofs_.push_back(model.jnt_dofadr[id(mjOBJ_JOINT, std::string(side) + joint)]);
    }
  }
  armGradient_.resize(static_cast<Eigen::Index>(armDofs_.size()));
  home_ = qpos;
  J_.resize(kTasks, model.nv);
  jp_.resize(3, model.nv);
  jr_.resize(3, model.nv);
  dq_.resize(model.nv);
  posture_.resize(model.nv);
  targets_.resize(model.nu);
  mj_kinematics(&model_, &data_.get());
  mj_comPos(&model_, &data_.get());
  updateActuatorTargets();
}

ResolvedRateIk::~ResolvedRateIk() = default;

void ResolvedRateIk::step(const IkTargets& t, double dt) {
  RowMatrix<kTasks>& J = J_;
  RowMatrix<3>&jp = jp_, &jr = jr_;
  auto& xdot = xdot_;

  // Feet: position of the sole centre and orientation of the heel body.
  int row = 0;
  for (const auto& [site, body, target] :
       {std::tuple{leftSole_, leftFoot_, &t.leftFoot}, std::tuple{rightSole_, rightFoot_, &t.rightFoot}}) {
    mj_jacSite(&model_, &data_.get(), jp.data(), jr.data(), site);
    J.middleRows(row, 3) = jp;
    J.middleRows(row + 3, 3) = jr;
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(data_.get().site_xpos + 3 * site);
    xdot.segment<3>(row) = target->velocity + parameters_.footGain * (target->position - p);
    xdot.segment<3>(row + 3) =
        target->angularVelocity +
        parameters_.footGain * orientationError(target->orientation, quaternion(data_.get().xquat + 4 * body));
    row += 6;
  }
  // Full-body CoM.
  mj_jacSubtreeCom(&model_, &data_.get(), jp.data(), root_);
  J.middleRows(row, 3) = jp;
  const Eigen::Vector3d com = Eigen::Map<const Eigen::Vector3d>(data_.get().subtree_com + 3 * root_);
  xdot.segment<3>(row) = t.comVelocity + parameters_.comGain * (t.com - com);
  row += 3;
  // Torso orientation.
  mj_jacBody(&model_, &data_.get(), nullptr, jr.data(), torso_);
  J.middleRows(row, 3) = jr;
  xdot.segment<3>(row) =
      t.torsoRate + parameters_.torsoGain * orientationError(t.torso, quaternion(data_.get().xquat + 4 * torso_));

  // The toe joints are set directly, not solved for.
  J.col(leftToeV_).setZero();
  J.col(rightToeV_).setZero();

  // Damped least squares and the posture gradient in the null space.
  // (noalias products write straight into the workspace: no temporaries on the heap.)
  const double lambda2 = parameters_.damping * parameters_.damping;
  JJt_.noalias() = J.lazyProduct(J.transpose());  // coefficient-wise: 18 x 18 dots of nv
  JJt_.diagonal().array() += lambda2;
  solver_.compute(JJt_);
  projected_ = solver_.solve(xdot);
  dq_.noalias() = J.transpose() * projected_;
  posture_.setZero();
  const double margin = parameters_.limitMargin;
  for (int j = 0; j < model_.njnt; ++j) {
    if (model_.jnt_type[j] != mjJNT_HINGE) continue;
    const int v = model_.jnt_dofadr[j], q = model_.jnt_qposadr[j];
    if (v == leftToeV_ || v == rightToeV_) continue;
    posture_[v] = -parameters_.postureGain * (data_.get().qpos[q] - home_[q]);
    if (model_.jnt_limited[j] && margin > 0.0) {
      const double toLower = data_.get().qpos[q] - model_.jnt_range[2 * j];
      const double toUpper = model_.jnt_range[2 * j + 1] - data_.get().qpos[q];
      if (toLower < margin) posture_[v] += parameters_.limitGain * (margin - toLower) / margin;
      if (toUpper < margin) posture_[v] -= parameters_.limitGain * (margin - toUpper) / margin;
    }
  }
  dq_ += posture_;
  xdot.noalias() = J * posture_;
  projected_ = solver_.solve(xdot);
  dq_.noalias() -= J.transpose() * projected_;

  // Arms against the vertical angular momentum of the motion so far, in the null space.
  momentum_.withoutArms = momentum_.withArms = verticalMomentumOf(dq_);
  if (parameters_.armMomentumGain > 0.0) {
    posture_.setZero();
    // a depends on the configuration only, which changes little in kArmGradientSteps steps.
    if (stepsSinceArmGradient_++ % kArmGradientSteps == 0) {
      for (std::size_t k = 0; k < armDofs_.size(); ++k) {
        posture_[armDofs_[k]] = 1.0;
        armGradient_[static_cast<Eigen::Index>(k)] = verticalMomentumOf(posture_);
        posture_[armDofs_[k]] = 0.0;
      }
    }
    const double scale = -parameters_.armMomentumGain * momentum_.withoutArms /
                         (armGradient_.squaredNorm() + parameters_.armRegularisation);
    for (std::size_t k = 0; k < armDofs_.size(); ++k) {
      posture_[armDofs_[k]] = scale * armGradient_[static_cast<Eigen::Index>(k)];
    }
    xdot.noalias() = J * posture_;
    projected_ = solver_.solve(xdot);
    posture_.noalias() -= J.transpose() * projected_;
    dq_ += posture_;
    momentum_.withArms = verticalMomentumOf(dq_);
  }

  mj_integratePos(&model_, data_.get().qpos, dq_.data(), dt);
  data_.get().qpos[leftToeQ_] = t.leftToe;
  data_.get().qpos[rightToeQ_] = t.rightToe;
  // Keep the commanded joints inside their ranges.
  for (int j = 0; j < model_.njnt; ++j) {
    if (model_.jnt_type[j] != mjJNT_HINGE || !model_.jnt_limited[j]) continue;
    mjtNum& q = data_.get().qpos[model_.jnt_qposadr[j]];
    q = std::clamp(q, model_.jnt_range[2 * j], model_.jnt_range[2 * j + 1]);
  }
  mj_kinematics(&model_, &data_.get());
  mj_comPos(&model_, &data_.get());
  updateActuatorTargets();
}

double ResolvedRateIk::verticalMomentumOf(const Eigen::VectorXd& qdot) {
  // MuJoCo's subtree momenta of the commanded configuration (positions as of the last
  // mj_kinematics/mj_comPos) at velocity qdot; the root's subtree is the whole robot.
  Eigen::Map<Eigen::VectorXd>(data_.get().qvel, model_.nv) = qdot;
  mj_comVel(&model_, &data_.get());
  mj_subtreeVel(&model_, &data_.get());
  return data_.get().subtree_angmom[3 * root_ + 2];
}

void ResolvedRateIk::updateActuatorTargets() {
  for (int i = 0; i < model_.nu; ++i) targets_[i] = data_.get().qpos[model_.jnt_qposadr[model_.actuator_trnid[2 * i]]];
}

ResolvedRateIk::Errors ResolvedRateIk::errors(const IkTargets& t) const {
  Errors e;
  const Eigen::Vector3d pl = Eigen::Map<const Eigen::Vector3d>(data_.get().site_xpos + 3 * leftSole_);
  const Eigen::Vector3d pr = Eigen::Map<const Eigen::Vector3d>(data_.get().site_xpos + 3 * rightSole_);
  e.foot = std::max((t.leftFoot.position - pl).norm(), (t.rightFoot.position - pr).norm());
  e.com = (t.com - Eigen::Map<const Eigen::Vector3d>(data_.get().subtree_com + 3 * root_)).norm();
  e.orientation =
      std::max({orientationError(t.leftFoot.orientation, quaternion(data_.get().xquat + 4 * leftFoot_)).norm(),
                orientationError(t.rightFoot.orientation, quaternion(data_.get().xquat + 4 * rightFoot_)).norm(),
                orientationError(t.torso, quaternion(data_.get().xquat + 4 * torso_)).norm()});
  return e;
}

}  // namespace wpg::controllers
