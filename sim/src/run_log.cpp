#include "wpg/sim/run_log.h"

#include <cmath>
#include <iomanip>

#include "wpg/error.h"

namespace wpg::sim {
namespace {

/// Torso roll and pitch [rad] from the IMU quaternion.
Eigen::Vector2d rollPitch(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0))};
}

}  // namespace

RunLog::RunLog(const mjModel& m, int every, std::ostream* sink) : sink_(sink), every_(every) {
  if (every < 1) throw InvalidArgumentError("RunLog: every " + std::to_string(every) + " < 1");
  columns_ = {"t[s]"};
  for (const char* v : {"com_plan", "com", "com_est", "base", "base_est"}) {
    for (const char* axis : {"_x[m]", "_y[m]", "_z[m]"}) columns_.push_back(std::string(v) + axis);
  }
  for (const char* v : {"zmp_plan", "zmp", "zmp_desired"}) {
    for (const char* axis : {"_x[m]", "_y[m]"}) columns_.push_back(std::string(v) + axis);
  }
  columns_.insert(columns_.end(), {"torso_roll[rad]", "torso_pitch[rad]"});
  for (int i = 0; i < m.nu; ++i) columns_.push_back(std::string(mj_id2name(&m, mjOBJ_ACTUATOR, i)) + "[rad]");
  for (int i = 0; i < m.nu; ++i) columns_.push_back(std::string(mj_id2name(&m, mjOBJ_ACTUATOR, i)) + "_target[rad]");
  for (const char* side : {"left", "right"}) {
    for (const char* q : {"fx[N]", "fy[N]", "fz[N]", "tx[Nm]", "ty[Nm]", "tz[Nm]", "heel_contact", "toe_contact",
                          "switches", "contact_est", "anchored_est"}) {
      columns_.push_back(std::string(side) + "_" + q);
    }
  }
  for (const char* side : {"left", "right"}) {
    for (const char* q : {"sole_plan_x[m]", "sole_plan_y[m]", "sole_plan_z[m]", "sole_x[m]", "sole_y[m]", "sole_z[m]",
                          "ground_believed[m]", "ground[m]"}) {
      columns_.push_back(std::string(side) + "_" + q);
    }
  }
  if (sink_) writeHeader(*sink_);
}

void RunLog::record(const StepRecord& r) {
  if (steps_++ % every_ != 0) return;
  const Simulation& s = *r.simulation;
  const mjModel& mm = s.model();
  const controllers::EstimatedState& x = r.controller->estimate();
  const auto zmp = s.measuredZmp(r.plan->zmp.z());
  const Eigen::Vector2d tilt = rollPitch(s.imu().orientation);
  const std::size_t start = values_.size();
  auto add = [this](double v) { values_.push_back(v); };
  add(r.t);
  for (const Eigen::Vector3d& v : {r.plan->com.position, s.centerOfMass(), x.com, s.basePosition(), x.basePosition}) {
    add(v.x()), add(v.y()), add(v.z());
  }
  const Eigen::Vector2d& desired = r.controller->stabilizer().desiredZmp();
  add(r.plan->zmp.x()), add(r.plan->zmp.y()), add(zmp ? zmp->x() : NAN), add(zmp ? zmp->y() : NAN);
  add(desired.x()), add(desired.y()), add(tilt.x()), add(tilt.y());
  for (int i = 0; i < mm.nu; ++i) add(s.linkAngle(mm.actuator_trnid[2 * i]));
  for (int i = 0; i < mm.nu; ++i) add(s.targets()[i]);
  for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
    const Wrench w = s.footWrench(side);
    const FootContact c = s.contact(side);
    for (int k = 0; k < 3; ++k) add(w.force[k]);
    for (int k = 0; k < 3; ++k) add(w.torque[k]);
    add(c.heel), add(c.toe);
    const controllers::FootState& e = x.feet[side == planner::Side::kLeft ? 0 : 1];
    int bits = 0;
    for (int k = 0; k < 4; ++k) bits |= e.switches[k] ? 1 << k : 0;
    add(bits), add(e.contact), add(e.anchored);
  }
  for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
    const Eigen::Vector3d& planned = (side == planner::Side::kLeft ? r.plan->left : r.plan->right).motion.position;
    const Eigen::Vector3d real = s.soleCenter(side);
    for (int k = 0; k < 3; ++k) add(planned[k]);
    for (int k = 0; k < 3; ++k) add(real[k]);
    // The ground the controller has the foot stand on, and the world's under the true sole.
    add(r.controller->believedGround()[side == planner::Side::kLeft ? 0 : 1]);
    add(groundHeight(s.world(), real.x(), real.y()));
  }
  if (values_.size() - start != columns_.size()) throw InternalError("RunLog: a row does not fit the columns");
  ++rows_;
  if (!sink_) return;
  writeRow(*sink_, values_.data() + start);
  values_.clear();
}

void RunLog::writeRow(std::ostream& out, const double* row) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << row[c];
  out << "\n";
}

void RunLog::writeHeader(std::ostream& out) const {
  out << std::setprecision(7);
  for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
  out << "\n";
}

void RunLog::writeCsv(std::ostream& out) const {
  writeHeader(out);
  for (std::size_t i = 0; i * columns_.size() < values_.size(); ++i)
    writeRow(out, values_.data() + i * columns_.size());
}

}  // namespace wpg::sim
