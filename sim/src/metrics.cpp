#include "wpg/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "wpg/controllers/walking_controller.h"
#include "wpg/error.h"

namespace wpg::sim {

std::vector<SteppingWindow> steppingWindows(const planner::WalkingPattern& pattern) {
  const planner::FootMotion& feet = pattern.feet();
  const std::size_t steps = feet.stepTimes.size() - 1, j = feet.firstStep;  // the held steps j .. n-1
  const double start = pattern.startTime();
  std::vector<double> liftOff(feet.stepTimes.begin(), feet.stepTimes.end() - 1);  // if its phase is trimmed
  for (const planner::SupportPhase& phase : feet.phases) {
    const auto i = static_cast<std::size_t>(phase.step);
    if (!phase.doubleSupport && phase.step >= 0 && i >= j && i - j < steps) liftOff[i - j] = phase.start;
  }
  std::vector<SteppingWindow> windows;
  for (std::size_t i = 0; i < steps; ++i) {
    SteppingWindow w;
    w.start = liftOff[i];
    w.end = i + 1 < steps ? liftOff[i + 1] : pattern.endTime();
    if (feet.stepTimes[i] < start) {  // a step under way where the plan in force starts: its rise unknown
      windows.push_back(w);
      continue;
    }
    // The swing foot: the one not standing in the step's single support.
    const planner::PatternSample during = pattern.sample(w.start + 1e-6);
    const planner::Side swing = during.stance == planner::Side::kLeft ? planner::Side::kRight : planner::Side::kLeft;
    auto z = [&](double t) {
      const planner::PatternSample s = pattern.sample(t);
      return (swing == planner::Side::kLeft ? s.left : s.right).motion.position.z();
    };
    w.rise = z(feet.stepTimes[i + 1]) - z(feet.stepTimes[i]);
    windows.push_back(w);
  }
  return windows;
}

Eigen::Vector2d GroundFrame::local(const Eigen::Vector2d& p) const { return Eigen::Rotation2Dd(-yaw) * (p - origin); }

GroundFrame GroundFrame::midway(const GroundFrame& a, const GroundFrame& b) {
  return {0.5 * (a.origin + b.origin),
          std::atan2(std::sin(a.yaw) + std::sin(b.yaw), std::cos(a.yaw) + std::cos(b.yaw))};
}

namespace {

/// A planned sole's frame: its centre and the heading of its heel segment's x axis.
GroundFrame plannedSole(const planner::FootSample& foot) {
  const Eigen::Vector3d toes = foot.orientation * Eigen::Vector3d::UnitX();
  return {foot.motion.position.head<2>(), std::atan2(toes.y(), toes.x())};
}

GroundFrame trueSole(const Simulation& simulation, planner::Side side) {
  return {simulation.soleCenter(side).head<2>(), simulation.soleYaw(side)};
}

/// The support's frames, planned and true, of the feet the plan has on the ground; none in flight.
std::optional<std::pair<GroundFrame, GroundFrame>> supportFrames(const planner::PatternSample& plan,
                                                                 const Simulation& simulation) {
  const bool left = plan.left.inContact, right = plan.right.inContact;
  if (left && right) {
    return std::pair{
        GroundFrame::midway(plannedSole(plan.left), plannedSole(plan.right)),
        GroundFrame::midway(trueSole(simulation, planner::Side::kLeft), trueSole(simulation, planner::Side::kRight))};
  }
  if (!left && !right) return std::nullopt;
  const planner::Side side = left ? planner::Side::kLeft : planner::Side::kRight;
  return std::pair{plannedSole(left ? plan.left : plan.right), trueSole(simulation, side)};
}

}  // namespace

LimitMonitor::LimitMonitor(const Simulation& simulation, const ViolationCriteria& criteria) : criteria_(criteria) {
  const mjModel& m = simulation.model();
  std::vector<bool> spring(static_cast<std::size_t>(m.njnt), false);
  for (int j = 0; j < m.njnt; ++j) {
    if (simulation.springOf(j) >= 0) spring[static_cast<std::size_t>(simulation.springOf(j))] = true;
  }
  for (int j = 0; j < m.njnt; ++j) {
    if (m.jnt_type[j] == mjJNT_HINGE && m.jnt_limited[j] && !spring[static_cast<std::size_t>(j)]) limited_.push_back(j);
  }
  rangeViolation_.assign(limited_.size(), -1);
  saturatedSince_.assign(static_cast<std::size_t>(m.nu), std::numeric_limits<double>::quiet_NaN());
  torqueViolation_.assign(static_cast<std::size_t>(m.nu), -1);
}

namespace {

/// A breach of `size`: a new violation (what = name + kind) or a larger one.
void note(std::vector<Violation>& violations, int& index, const char* name, const char* kind, double t, double size,
          const char* unit) {
  if (index < 0) {
    index = static_cast<int>(violations.size());
    violations.push_back({std::string(name) + " " + kind, t, size, unit});
  } else {
    double& largest = violations[static_cast<std::size_t>(index)].size;
    largest = std::max(largest, size);
  }
}

}  // namespace

void LimitMonitor::record(double t, const Simulation& simulation, std::vector<Violation>& violations) {
  const mjModel& m = simulation.model();
  const mjData& d = simulation.data();
  for (std::size_t i = 0; i < limited_.size(); ++i) {
    const int j = limited_[i];
    const double q = simulation.linkAngle(j);
    const double beyond = std::max(m.jnt_range[2 * j] - q, q - m.jnt_range[2 * j + 1]);
    if (beyond > criteria_.rangeMargin) {
      note(violations, rangeViolation_[i], mj_id2name(&m, mjOBJ_JOINT, j), "beyond its range (link side)", t, beyond,
           "rad");
    }
  }
  for (int i = 0; i < d.ncon; ++i) {
    const mjContact& c = d.contact[i];
    if (c.dist > 0.0 || !simulation.isSelfContact(c)) continue;
    const std::pair<int, int> pair = std::minmax(c.geom[0], c.geom[1]);
    auto it = std::find_if(collisions_.begin(), collisions_.end(), [&](const auto& e) { return e.first == pair; });
    if (it == collisions_.end()) it = collisions_.insert(collisions_.end(), {pair, -1});
    const std::string what = std::string("self-collision: ") + mj_id2name(&m, mjOBJ_GEOM, pair.first) + " with";
    note(violations, it->second, what.c_str(), mj_id2name(&m, mjOBJ_GEOM, pair.second), t, -c.dist * 1e3, "mm");
  }
  for (int a = 0; a < m.nu; ++a) {
    const auto k = static_cast<std::size_t>(a);
    const double f = d.actuator_force[a], low = m.actuator_forcerange[2 * a], high = m.actuator_forcerange[2 * a + 1];
    const bool atLimit = m.actuator_forcelimited[a] && (f <= low * (1.0 - 1e-9) || f >= high * (1.0 - 1e-9));
    if (!atLimit) {
      saturatedSince_[k] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (std::isnan(saturatedSince_[k])) saturatedSince_[k] = t;
    const double held = t - saturatedSince_[k];
    if (held > criteria_.torqueLimitTime) {
      note(violations, torqueViolation_[k], mj_id2name(&m, mjOBJ_ACTUATOR, a), "at its torque limit",
           saturatedSince_[k], held, "s");
    }
  }
}

RunMetrics::RunMetrics(const Simulation& simulation, const planner::WalkingPattern& pattern, double minLoad,
                       const ViolationCriteria& criteria)
    : windows_(steppingWindows(pattern)), minLoad_(minLoad), limits_(simulation, criteria) {
  for (const char* side : {"left", "right"}) {
    knees_.push_back(simulation.joint(std::string(side) + "_knee"));
    ankles_.push_back(simulation.joint(std::string(side) + "_ankle_pitch"));
  }
  s_.minKneeReserve = s_.minAnkleReserve = std::numeric_limits<double>::infinity();
}

void RunMetrics::record(double t, const planner::PatternSample& plan, const controllers::WalkingController& controller,
                        const Simulation& simulation) {
  const mjModel& m = simulation.model();
  for (int kind = 0; kind < 2; ++kind) {
    for (int j : kind == 0 ? knees_ : ankles_) {
      const double q = simulation.linkAngle(j);
      const double reserve = std::min(q - m.jnt_range[2 * j], m.jnt_range[2 * j + 1] - q);
      double& least = kind == 0 ? s_.minKneeReserve : s_.minAnkleReserve;
      if (reserve < least) least = reserve, (kind == 0 ? s_.minKneeReserveTime : s_.minAnkleReserveTime) = t;
    }
  }
  limits_.record(t, simulation, s_.violations);
  for (int f = 0; f < 2; ++f) {
    const planner::Side side = f == 0 ? planner::Side::kLeft : planner::Side::kRight;
    const planner::FootSample& planned = f == 0 ? plan.left : plan.right;
    if (planned.inContact && !plannedContact_[f]) recordLanding(t, f, plan, simulation);
    plannedContact_[f] = planned.inContact;
    walking_ = walking_ || !planned.inContact;
    const Wrench w = simulation.footWrench(side);
    if (w.force.z() > minLoad_) s_.maxFootYawTorque = std::max(s_.maxFootYawTorque, std::abs(w.torque.z()));
  }
  const controllers::ResolvedRateIk& ik = controller.ik();
  s_.maxVerticalMomentum = std::max(s_.maxVerticalMomentum, std::abs(ik.verticalMomentum().withArms));
  s_.maxVerticalMomentumWithoutArms =
      std::max(s_.maxVerticalMomentumWithoutArms, std::abs(ik.verticalMomentum().withoutArms));
  const controllers::ResolvedRateIk::Errors e = ik.errors(controller.targets());
  s_.maxIkFootError = std::max(s_.maxIkFootError, e.foot);
  s_.maxIkComError = std::max(s_.maxIkComError, e.com);

  // Torso error against the plan's orientation.
  const Eigen::Matrix3d R = (plan.torsoOrientation.conjugate() * simulation.imu().orientation).toRotationMatrix();
  const double roll = std::abs(std::atan2(R(2, 1), R(2, 2))),
               pitch = std::abs(std::asin(std::clamp(-R(2, 0), -1.0, 1.0)));
  torsoError_ = std::max(roll, pitch);
  if (torsoError_ > std::max(s_.maxTorsoRollError, s_.maxTorsoPitchError)) s_.maxTorsoErrorTime = t;
  s_.maxTorsoRollError = std::max(s_.maxTorsoRollError, roll);
  s_.maxTorsoPitchError = std::max(s_.maxTorsoPitchError, pitch);
  for (const SteppingWindow& w : windows_) {
    if (t < w.start || t >= w.end) continue;
    if (w.rise > 0.01) s_.maxTorsoErrorUp = std::max(s_.maxTorsoErrorUp, std::max(roll, pitch));
    if (w.rise < -0.01) s_.maxTorsoErrorDown = std::max(s_.maxTorsoErrorDown, std::max(roll, pitch));
  }

  recordZmp(plan, controller, simulation);
  const controllers::EstimatedState& x = controller.estimate();
  const double com = (x.com - simulation.centerOfMass()).norm(),
               base = (x.basePosition - simulation.basePosition()).norm();
  comSquares_ += com * com;
  baseSquares_ += base * base;
  s_.comEstimation.max = std::max(s_.comEstimation.max, com);
  s_.baseEstimation.max = std::max(s_.baseEstimation.max, base);
  ++samples_;
}

void RunMetrics::recordLanding(double t, int f, const planner::PatternSample& plan, const Simulation& simulation) {
  const planner::Side side = f == 0 ? planner::Side::kLeft : planner::Side::kRight,
                      other = f == 0 ? planner::Side::kRight : planner::Side::kLeft;
  const planner::FootSample &planned = f == 0 ? plan.left : plan.right, &from = f == 0 ? plan.right : plan.left;
  Landing l;
  l.time = t;
  l.side = side;
  l.offset = simulation.soleCenter(side).head<2>() - planned.motion.position.head<2>();
  const double yaw = trueSole(simulation, side).yaw - plannedSole(planned).yaw;
  l.yawOffset = std::atan2(std::sin(yaw), std::cos(yaw));
  // The step as made and as planned: the landed sole in the frame of the sole it stepped from.
  const Eigen::Vector2d made = trueSole(simulation, other).local(simulation.soleCenter(side).head<2>());
  const Eigen::Vector2d asPlanned = plannedSole(from).local(planned.motion.position.head<2>());
  l.stepError = (made - asPlanned).norm();
  l.zmpTrackingRmsSupport =
      stepZmpSamples_ > 0 ? std::sqrt(stepSupportSquares_ / static_cast<double>(stepZmpSamples_)) : 0.0;
  stepSupportSquares_ = 0.0;
  stepZmpSamples_ = 0;
  walkSquares_ += pendingWalkSquares_, walkSamples_ += pendingWalkSamples_;
  pendingWalkSquares_ = 0.0, pendingWalkSamples_ = 0;
  s_.landings.push_back(l);
  s_.maxLandingError = std::max(s_.maxLandingError, l.offset.norm());
  if (l.stepError > s_.maxStepError) s_.maxStepError = l.stepError, s_.maxStepErrorTime = t;
  // The drift's rate: the least-squares line d_k = a + b k through the landings so far.
  const auto k = static_cast<double>(s_.landings.size());
  drift_.k += k, drift_.kk += k * k, drift_.d += l.offset, drift_.kd += k * l.offset;
  const double spread = k * drift_.kk - drift_.k * drift_.k;
  s_.drift = l.offset.norm();
  s_.driftPerStep =
      spread > 0.0 ? ((k * drift_.kd - drift_.k * drift_.d) / spread).norm() : std::numeric_limits<double>::quiet_NaN();
}

void RunMetrics::recordZmp(const planner::PatternSample& plan, const controllers::WalkingController& controller,
                           const Simulation& simulation) {
  // Tracked while the ground carries the robot (the ZMP of a bounce's few newtons is anywhere).
  const auto measured = simulation.measuredZmp(plan.zmp.z(), minLoad_);
  if (!measured) return;
  zmpSquares_ += (*measured - plan.zmp.head<2>()).squaredNorm();
  desiredSquares_ += (*measured - controller.stabilizer().desiredZmp()).squaredNorm();
  ++zmpSamples_;
  if (const auto frames = supportFrames(plan, simulation)) {
    const auto& [planned, truth] = *frames;
    const double e = (truth.local(*measured) - planned.local(plan.zmp.head<2>())).squaredNorm();
    supportSquares_ += e;
    stepSupportSquares_ += e;
    ++stepZmpSamples_;
    if (walking_) pendingWalkSquares_ += e, ++pendingWalkSamples_;
  }
}

RunSummary RunMetrics::summary() const {
  RunSummary s = s_;
  auto rms = [](double squares, long n) { return n > 0 ? std::sqrt(squares / static_cast<double>(n)) : 0.0; };
  s.zmpTrackingRms = rms(zmpSquares_, zmpSamples_);
  s.zmpTrackingRmsDesired = rms(desiredSquares_, zmpSamples_);
  s.zmpTrackingRmsSupport = rms(supportSquares_, zmpSamples_);
  s.zmpTrackingRmsWalking = walkSamples_ > 0 ? rms(walkSquares_, walkSamples_) : s.zmpTrackingRmsSupport;
  s.comEstimation.rms = rms(comSquares_, samples_);
  s.baseEstimation.rms = rms(baseSquares_, samples_);
  return s;
}

std::vector<SummaryField> summaryFields(const RunSummary& r) {
  constexpr double kDegrees = 180.0 / M_PI;
  const bool fell = r.fall.fallen();
  auto number = [](double v) {
    std::ostringstream out;
    out << std::setprecision(6) << v;
    return out.str();
  };
  return {{"fell", fell ? "yes" : "no"},
          {"fall_time[s]", fell ? std::to_string(r.fall.time) : "-"},
          {"fall_reason", fallText(r.fall.reason)},
          {"max_roll[deg]", number(r.maxTorsoRollError * kDegrees)},
          {"max_pitch[deg]", number(r.maxTorsoPitchError * kDegrees)},
          {"max_up[deg]", number(r.maxTorsoErrorUp * kDegrees)},
          {"max_down[deg]", number(r.maxTorsoErrorDown * kDegrees)},
          {"max_torso[deg]", number(std::max(r.maxTorsoRollError, r.maxTorsoPitchError) * kDegrees)},
          {"arm_momentum[Nms]", number(r.maxVerticalMomentum)},
          {"zmp_rms[mm]", number(r.zmpTrackingRms * 1e3)},
          {"zmp_rms_desired[mm]", number(r.zmpTrackingRmsDesired * 1e3)},
          {"zmp_rms_support[mm]", number(r.zmpTrackingRmsSupport * 1e3)},
          {"zmp_rms_walking[mm]", number(r.zmpTrackingRmsWalking * 1e3)},
          {"knee_reserve[rad]", number(r.minKneeReserve)},
          {"ankle_reserve[rad]", number(r.minAnkleReserve)},
          {"landing[mm]", number(r.maxLandingError * 1e3)},
          {"landing_step[mm]", number(r.maxStepError * 1e3)},
          {"drift[mm]", number(r.drift * 1e3)},
          {"drift_per_step[mm]", std::isnan(r.driftPerStep) ? "-" : number(r.driftPerStep * 1e3)},
          {"com_estimation_rms[mm]", number(r.comEstimation.rms * 1e3)},
          {"com_estimation_max[mm]", number(r.comEstimation.max * 1e3)},
          {"base_estimation_rms[mm]", number(r.baseEstimation.rms * 1e3)},
          {"base_estimation_max[mm]", number(r.baseEstimation.max * 1e3)},
          {"real_time_factor", number(r.realTimeFactor)},
          {"replans", std::to_string(r.replans)},
          {"stopped_at[s]", r.stops > 0 ? number(r.stoppedAt) : "-"},
          {"verdict", r.verdict() == Verdict::kFell       ? "fell"
                      : r.verdict() == Verdict::kViolated ? "violated"
                                                          : "walked"},
          {"violations", std::to_string(r.violations.size())}};
}

std::string describe(const Violation& v) {
  std::ostringstream out;
  out << v.what << " by " << std::setprecision(3) << v.size << " " << v.unit << " at " << std::fixed
      << std::setprecision(2) << v.time << " s";
  return out.str();
}

double expectedMetric(const RunSummary& r, const std::string& key) {
  constexpr double kDegrees = 180.0 / M_PI;
  if (key == "max_torso_error_deg") return std::max(r.maxTorsoRollError, r.maxTorsoPitchError) * kDegrees;
  if (key == "max_landing_error_mm") return r.maxStepError * 1e3;
  if (key == "max_zmp_tracking_rms_mm") return r.zmpTrackingRmsWalking * 1e3;
  if (key == "min_knee_reserve_rad") return r.minKneeReserve;
  if (key == "min_ankle_reserve_rad") return r.minAnkleReserve;
  if (key == "max_stops") return r.stops;
  throw InvalidArgumentError("expectedMetric: no expectation '" + key + "'");
}

std::vector<Violation> expectationViolations(const RunSummary& r, const Expectations& expect) {
  const std::map<std::string, double> when = {{"max_torso_error_deg", r.maxTorsoErrorTime},
                                              {"max_landing_error_mm", r.maxStepErrorTime},
                                              {"max_zmp_tracking_rms_mm", r.simulatedTime},
                                              {"min_knee_reserve_rad", r.minKneeReserveTime},
                                              {"min_ankle_reserve_rad", r.minAnkleReserveTime}};
  std::vector<Violation> out;
  const auto stops = expect.find("max_stops");
  if (r.stops > (stops == expect.end() ? 0.0 : stops->second)) {
    out.push_back({"walk stopped: " + stopCause(r), r.stoppedAt, static_cast<double>(r.stops), "stops"});
  }
  for (const auto& [key, bound] : expect) {
    if (key == "max_stops") continue;
    const double value = expectedMetric(r, key);
    const bool upper = key.rfind("max_", 0) == 0;
    if (upper ? value <= bound : value >= bound) continue;
    std::ostringstream what;
    what << key << " " << std::setprecision(4) << value << (upper ? " > " : " < ") << bound;
    out.push_back({what.str(), when.at(key), std::abs(value - bound), kExpectationUnits.at(key)});
  }
  return out;
}

std::string stopCause(const RunSummary& r) {
  std::ostringstream out;
  out << "the " << (r.stoppedFoot == planner::Side::kLeft ? "left" : "right")
      << " foot blocked mid-step, horizontal force " << std::fixed << std::setprecision(0) << r.stopForce << " N";
  return out.str();
}

std::string afterStop(const RunSummary& r) {
  std::ostringstream out;
  if (r.walkedOnAt) {
    out << "walked on from " << std::fixed << std::setprecision(3) << *r.walkedOnAt << " s";
  } else if (!r.walkOnRefusal.empty()) {
    out << "standing (walk on refused: " << r.walkOnRefusal << ")";
  } else {
    out << "standing";
  }
  return out.str();
}

std::string verdictLine(const RunSummary& r) {
  std::ostringstream out;
  switch (r.verdict()) {
    case Verdict::kFell:
      out << "fell at " << std::fixed << std::setprecision(3) << r.fall.time << " s (" << fallText(r.fall.reason)
          << ")";
      break;
    case Verdict::kViolated:
      out << "walked with violations: ";
      for (std::size_t i = 0; i < r.violations.size(); ++i) out << (i ? "; " : "") << describe(r.violations[i]);
      break;
    case Verdict::kWalked:
      out << "walked";
      if (r.stops > 0) {
        out << ", stopped at " << std::fixed << std::setprecision(3) << r.stoppedAt << " s: " << stopCause(r) << ", "
            << afterStop(r);
      }
      break;
  }
  return out.str();
}

const char* fallText(FallReason reason) {
  switch (reason) {
    case FallReason::kTorsoTooLow:
      return "torso too low";
    case FallReason::kTorsoTilted:
      return "torso tilted";
    case FallReason::kBodyContact:
      return "body contact";
    case FallReason::kNone:
      break;
  }
  return "none";
}

}  // namespace wpg::sim
