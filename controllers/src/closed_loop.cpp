#include "wpg/controllers/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace wpg::controllers {
namespace {

PoseTarget footTarget(const planner::FootSample& f, bool moving) {
  PoseTarget p;
  p.position = f.motion.position;
  p.orientation = f.orientation;
  if (moving) p.velocity = f.motion.velocity;
  return p;
}

IkTargets targetsAt(const planner::PatternSample& s, bool moving) {
  IkTargets t;
  t.leftFoot = footTarget(s.left, moving);
  t.rightFoot = footTarget(s.right, moving);
  t.com = s.com.position;
  if (moving) t.comVelocity = s.com.velocity;
  t.torso = s.torsoOrientation;
  t.leftToe = s.left.phi_T;
  t.rightToe = s.right.phi_T;
  return t;
}

/// a + w (b - a) for positions, SLERP for orientations.
IkTargets blend(const IkTargets& a, const IkTargets& b, double w) {
  IkTargets t = b;
  t.leftFoot.position = a.leftFoot.position + w * (b.leftFoot.position - a.leftFoot.position);
  t.rightFoot.position = a.rightFoot.position + w * (b.rightFoot.position - a.rightFoot.position);
  t.leftFoot.orientation = a.leftFoot.orientation.slerp(w, b.leftFoot.orientation);
  t.rightFoot.orientation = a.rightFoot.orientation.slerp(w, b.rightFoot.orientation);
  t.com = a.com + w * (b.com - a.com);
  t.torso = a.torso.slerp(w, b.torso);
  return t;
}

Eigen::Quaterniond bodyQuaternion(const mjData& d, int body) {
  return Eigen::Quaterniond(d.xquat[4 * body], d.xquat[4 * body + 1], d.xquat[4 * body + 2], d.xquat[4 * body + 3]);
}

}  // namespace

ClosedLoopSummary runClosedLoop(const planner::WalkingPattern& pattern, const planner::RobotParameters& robot,
                                sim::Simulation& simulation, const ClosedLoopOptions& options) {
  const mjModel& m = simulation.model();
  // Stand where the plan starts: mid-sole of the robot onto the plan's mid-foot.
  const planner::PatternSample first = pattern.sample(0.0);
  const Eigen::Vector3d robotMid =
      0.5 * (simulation.soleCenter(planner::Side::kLeft) + simulation.soleCenter(planner::Side::kRight));
  const Eigen::Vector3d planMid = 0.5 * (first.left.motion.position + first.right.motion.position);
  simulation.translateRobot(Eigen::Vector3d(planMid.x() - robotMid.x(), planMid.y() - robotMid.y(), 0.0));

  ResolvedRateIk ik(m, simulation.data(), options.ik);
  const int leftFoot = mj_name2id(&m, mjOBJ_BODY, "left_foot"), rightFoot = mj_name2id(&m, mjOBJ_BODY, "right_foot");
  const int torso = mj_name2id(&m, mjOBJ_BODY, "torso"), root = mj_name2id(&m, mjOBJ_BODY, "pelvis");
  IkTargets start;
  start.leftFoot.position = simulation.soleCenter(planner::Side::kLeft);
  start.rightFoot.position = simulation.soleCenter(planner::Side::kRight);
  start.leftFoot.orientation = bodyQuaternion(simulation.data(), leftFoot);
  start.rightFoot.orientation = bodyQuaternion(simulation.data(), rightFoot);
  start.com = Eigen::Map<const Eigen::Vector3d>(simulation.data().subtree_com + 3 * root);
  start.torso = bodyQuaternion(simulation.data(), torso);

  Stabilizer stabilizer(robot, options.stabilizer);
  ClosedLoopSummary summary;
  const double dt = simulation.timestep();
  const auto wallStart = std::chrono::steady_clock::now();
  const IkTargets initial = targetsAt(first, false);
  const int settleSteps = static_cast<int>(std::round(options.settleTime / dt));
  const double stopTime = options.until >= 0.0 ? options.until : pattern.endTime() + options.holdTime;
  const int planSteps = static_cast<int>(std::round(stopTime / dt));
  // Knee and ankle pitch joints for the kinematic reserves (Fig. 11).
  std::vector<int> reserveJoints[2];
  for (const char* side : {"left", "right"}) {
    reserveJoints[0].push_back(simulation.joint(std::string(side) + "_knee"));
    reserveJoints[1].push_back(simulation.joint(std::string(side) + "_ankle_pitch"));
  }
  summary.minKneeReserve = summary.minAnkleReserve = std::numeric_limits<double>::infinity();
  double zmpSquares = 0.0, desiredSquares = 0.0;
  int zmpSamples = 0;
  bool plannedContact[2] = {true, true};
  for (int k = -settleSteps; k <= planSteps; ++k) {
    IkTargets targets;
    double t = k * dt;
    planner::PatternSample sample = first;
    if (k < 0) {
      const double u = 1.0 + static_cast<double>(k) / settleSteps;  // 0 -> 1
      const double w = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));  // quintic, stationary ends
      targets = blend(start, initial, w);
    } else {
      const bool moving = t < pattern.endTime();
      sample = pattern.sample(std::min(t, pattern.endTime()));
      targets = targetsAt(sample, moving);
      if (options.stabilize) stabilizer.update(sample, simulation, dt, targets);
    }
    ik.step(targets, dt);
    simulation.setTargets(ik.actuatorTargets());
    simulation.step();

    if (k < 0) continue;
    if (options.onStep) options.onStep({t, &sample, &targets, &simulation});
    for (int kind = 0; kind < 2; ++kind) {
      for (int j : reserveJoints[kind]) {
        const double q = simulation.data().qpos[m.jnt_qposadr[j]];
        const double reserve = std::min(q - m.jnt_range[2 * j], m.jnt_range[2 * j + 1] - q);
        double& least = kind == 0 ? summary.minKneeReserve : summary.minAnkleReserve;
        least = std::min(least, reserve);
      }
    }
    // Landing: the first step a foot is planned in contact again.
    for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
      const int f = side == planner::Side::kLeft ? 0 : 1;
      const planner::FootSample& planned = f == 0 ? sample.left : sample.right;
      if (planned.inContact && !plannedContact[f]) {
        const double error = (simulation.soleCenter(side) - planned.motion.position).head<2>().norm();
        summary.maxLandingError = std::max(summary.maxLandingError, error);
      }
      plannedContact[f] = planned.inContact;
      const sim::Wrench w = simulation.footWrench(side);
      if (w.force.z() > options.stabilizer.minLoad) {
        summary.maxFootYawTorque = std::max(summary.maxFootYawTorque, std::abs(w.torque.z()));
      }
    }
    summary.maxVerticalMomentum = std::max(summary.maxVerticalMomentum, std::abs(ik.verticalMomentum().withArms));
    summary.maxVerticalMomentumWithoutArms =
        std::max(summary.maxVerticalMomentumWithoutArms, std::abs(ik.verticalMomentum().withoutArms));
    const ResolvedRateIk::Errors e = ik.errors(targets);
    summary.maxIkFootError = std::max(summary.maxIkFootError, e.foot);
    summary.maxIkComError = std::max(summary.maxIkComError, e.com);
    const Eigen::Matrix3d R = simulation.imu().orientation.toRotationMatrix();
    summary.maxTorsoRollError = std::max(summary.maxTorsoRollError, std::abs(std::atan2(R(2, 1), R(2, 2))));
    summary.maxTorsoPitchError =
        std::max(summary.maxTorsoPitchError, std::abs(std::asin(std::clamp(-R(2, 0), -1.0, 1.0))));
    if (const auto measured = simulation.measuredZmp(sample.zmp.z())) {
      zmpSquares += (*measured - sample.zmp.head<2>()).squaredNorm();
      if (options.stabilize) desiredSquares += (*measured - stabilizer.desiredZmp()).squaredNorm();
      ++zmpSamples;
    }
    summary.simulatedTime = simulation.time();
    summary.fall = simulation.checkFall(options.fall);
    if (summary.fall.fallen()) break;
  }
  summary.simulatedTime = std::max(0.0, simulation.time() - options.settleTime);
  summary.fall.time = std::max(0.0, summary.fall.time - options.settleTime);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  summary.realTimeFactor = simulation.time() / wall;
  summary.zmpTrackingRms = zmpSamples > 0 ? std::sqrt(zmpSquares / zmpSamples) : 0.0;
  summary.zmpTrackingRmsDesired = zmpSamples > 0 ? std::sqrt(desiredSquares / zmpSamples) : 0.0;
  return summary;
}

}  // namespace wpg::controllers
