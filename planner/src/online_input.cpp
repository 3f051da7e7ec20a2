#include "wpg/planner/online_input.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wpg/error.h"

namespace wpg::planner {
namespace {

bool sameStep(const Step& a, const Step& b) {
  return a.side == b.side && a.target.position == b.target.position && a.target.yaw == b.target.yaw &&
         a.duration == b.duration;
}

Side other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }

/// The swing foot's target for a walking command, in the stance foot's frame (see stepsFromCommand).
FootPose commandedTarget(const VelocityCommand& c, const CommandMode& mode, const StepReach& reach,
                         const FootPose& stance, const FootPose& swing, double sigma) {
  const double T = mode.stepDuration;
  const double turn = std::clamp(c.omega * T, -mode.maxTurn, mode.maxTurn);
  double lateral = mode.width + (sigma * c.vy > 0.0 ? 2.0 * std::abs(c.vy) * T : 0.0);
  lateral = std::clamp(lateral, reach.minWidth, reach.maxWidth);
  const double cs = std::cos(stance.yaw), sn = std::sin(stance.yaw);
  FootPose target;
  target.yaw = stance.yaw + turn;
  double forward = c.vx * T;
  for (int i = 0; i < 60; ++i, forward *= 0.9) {  // shorten the step until the foot reaches
    target.position = stance.position +
                      Eigen::Vector3d(cs * forward - sn * sigma * lateral, sn * forward + cs * sigma * lateral, 0.0);
    if ((target.position - swing.position).head<2>().norm() <= reach.stepLength) break;
  }
  return target;
}

}  // namespace

std::vector<Step> stepsKnownAt(const Scenario& scenario, double tau) {
  std::vector<Step> steps = scenario.steps;
  for (const StepEvent& e : scenario.events) {
    if (e.time > tau) break;
    if (e.fromStep > steps.size()) {
      throw InvalidArgumentError("event '" + e.name + "': replaces steps from " + std::to_string(e.fromStep) +
                                 " on, but the walk has " + std::to_string(steps.size()) + " steps then");
    }
    steps.resize(e.fromStep);
    steps.insert(steps.end(), e.steps.begin(), e.steps.end());
  }
  return steps;
}

const VelocityCommand& commandAt(const CommandMode& mode, double tau) {
  if (mode.commands.empty()) throw InvalidArgumentError("commandAt: no velocity command");
  std::size_t i = 0;
  while (i + 1 < mode.commands.size() && mode.commands[i + 1].time <= tau) ++i;
  return mode.commands[i];
}

VelocityCommand rampedVelocity(const CommandMode& mode, double tau, double t) {
  if (mode.commands.empty()) throw InvalidArgumentError("rampedVelocity: no velocity command");
  VelocityCommand v;  // from rest
  double now = 0.0;
  auto follow = [&](const VelocityCommand& target, double until) {  // rate-limited over [now, until]
    const double dt = std::max(0.0, until - now);
    const double a = mode.maxAcceleration * dt, alpha = mode.maxAngularAcceleration * dt;
    v.vx += std::clamp(target.vx - v.vx, -a, a);
    v.vy += std::clamp(target.vy - v.vy, -a, a);
    v.omega += std::clamp(target.omega - v.omega, -alpha, alpha);
    now = std::max(now, until);
  };
  for (std::size_t i = 0; i < mode.commands.size() && mode.commands[i].time <= tau; ++i) {
    const bool known = i + 1 < mode.commands.size() && mode.commands[i + 1].time <= tau;
    const double until = known ? std::min(mode.commands[i + 1].time, t) : t;
    follow(mode.commands[i], until);
    if (until >= t) break;
  }
  v.time = t;
  return v;
}

std::vector<Step> stepsFromCommand(const CommandMode& mode, const StepReach& reach, double tau, double t_first,
                                   FootPose left, FootPose right, Side next, std::size_t count) {
  const bool stopping = &commandAt(mode, tau) == &mode.commands.back();
  std::vector<Step> steps;
  Side side = next;
  for (std::size_t i = 0; i < count; ++i, side = other(side)) {
    FootPose& swing = side == Side::kLeft ? left : right;
    const FootPose& stance = side == Side::kLeft ? right : left;
    const double sigma = side == Side::kLeft ? 1.0 : -1.0;
    const VelocityCommand v = rampedVelocity(mode, tau, t_first + (static_cast<double>(i) + 0.5) * mode.stepDuration);
    Step step;
    step.side = side;
    step.duration = mode.stepDuration;
    if (stopping && v.vx == 0.0 && v.vy == 0.0 && v.omega == 0.0) {
      step.target = commandedTarget(VelocityCommand{}, mode, reach, stance, swing, sigma);
      steps.push_back(step);
      break;
    }
    step.target = commandedTarget(v, mode, reach, stance, swing, sigma);
    swing = step.target;
    steps.push_back(step);
  }
  return steps;
}

Scenario planningInput(const Scenario& scenario, const std::vector<Step>& walked, std::size_t k, double tau,
                       const RobotParameters& robot, const FootPose& left, const FootPose& right, double t_k) {
  if (k > walked.size()) {
    throw InvalidArgumentError("planningInput: boundary " + std::to_string(k) + " after the " +
                               std::to_string(walked.size()) + " steps of the plan in force");
  }
  Scenario in = scenario;
  in.steps.assign(walked.begin(), walked.begin() + static_cast<long>(k));
  if (scenario.command.active()) {
    if (scenario.horizon < 1) throw InvalidArgumentError("planningInput: the command mode needs a horizon >= 1");
    const VelocityCommand& c = commandAt(scenario.command, tau);
    const Side next = k > 0 ? other(walked[k - 1].side) : (c.vy > 0.0 || c.omega > 0.0 ? Side::kLeft : Side::kRight);
    const std::vector<Step> future = stepsFromCommand(scenario.command, robot.reach, tau, t_k, left, right, next,
                                                      static_cast<std::size_t>(scenario.horizon));
    in.steps.insert(in.steps.end(), future.begin(), future.end());
    return in;
  }
  const std::vector<Step> known = stepsKnownAt(scenario, tau);
  for (std::size_t i = 0; i < k; ++i) {
    if (i >= known.size() || !sameStep(known[i], walked[i])) {
      std::string event = "an event";
      for (const StepEvent& e : scenario.events) {
        if (e.time <= tau && e.fromStep <= i) event = "event '" + e.name + "' at " + std::to_string(e.time) + " s";
      }
      throw InvalidArgumentError(event + " changes step " + std::to_string(i) +
                                 ", which has begun when the planner learns it (at " + std::to_string(tau) +
                                 " s; its replan starts at step " + std::to_string(k) + ")");
    }
  }
  std::size_t end = known.size();
  if (scenario.horizon > 0) end = std::min(end, k + static_cast<std::size_t>(scenario.horizon));
  in.steps.insert(in.steps.end(), known.begin() + static_cast<long>(k), known.begin() + static_cast<long>(end));
  return in;
}

namespace {

constexpr double kOnTop = 1e-3;  // [m]: a foothold this close to a box's top stands on it

bool onTop(const TerrainBox& b, const Eigen::Vector3d& p) {
  return std::abs(p.z() - b.top()) <= kOnTop && std::abs(p.x() - b.center.x()) <= 0.5 * b.size.x() &&
         std::abs(p.y() - b.center.y()) <= 0.5 * b.size.y();
}

}  // namespace

int boxUnder(const std::vector<TerrainBox>& terrain, const Eigen::Vector3d& foothold) {
  int best = -1;  // the highest box whose top it is on (boxes may overlap)
  for (std::size_t i = 0; i < terrain.size(); ++i) {
    if (onTop(terrain[i], foothold) && (best < 0 || terrain[i].top() > terrain[best].top())) best = static_cast<int>(i);
  }
  return best;
}

Scenario withMovedBoxes(const Scenario& scenario, const std::vector<MovedBox>& moves) {
  Scenario known = scenario;
  for (const MovedBox& m : moves) {
    if (m.box < 0 || m.box >= static_cast<int>(known.terrain.size())) {
      throw InvalidArgumentError("withMovedBoxes: box " + std::to_string(m.box) + " is not in the terrain");
    }
    const TerrainBox before = known.terrain[m.box];
    auto raise = [&](Step& step, std::size_t index) {
      if (index >= m.fromStep && onTop(before, step.target.position)) step.target.position.z() += m.dz;
    };
    for (std::size_t i = 0; i < known.steps.size(); ++i) raise(known.steps[i], i);
    for (StepEvent& e : known.events) {
      for (std::size_t i = 0; i < e.steps.size(); ++i) raise(e.steps[i], e.fromStep + i);
    }
    known.terrain[m.box].center.z() += m.dz;
  }
  return known;
}

Scenario walkOnInput(const Scenario& scenario, std::size_t k, const FootPose& left, const FootPose& right,
                     const std::vector<MovedBox>& moves) {
  if (needsReplanning(scenario)) {
    throw InvalidArgumentError("walkOnInput: the walk's steps are not fixed (events, a command or a horizon)");
  }
  if (k >= scenario.steps.size()) {
    throw InvalidArgumentError("walkOnInput: no step left from step " + std::to_string(k) + " of " +
                               std::to_string(scenario.steps.size()));
  }
  Scenario rest = withMovedBoxes(scenario, moves);
  rest.steps.erase(rest.steps.begin(), rest.steps.begin() + static_cast<std::ptrdiff_t>(k));
  rest.startLeft = left;
  rest.startRight = right;
  return rest;
}

bool needsReplanning(const Scenario& scenario) {
  return !scenario.events.empty() || scenario.command.active() || scenario.horizon > 0;
}

Scenario initialInput(const Scenario& scenario, const RobotParameters& robot) {
  return planningInput(scenario, {}, 0, 0.0, robot, scenario.startLeft, scenario.startRight,
                       scenario.initialDoubleSupport);
}

}  // namespace wpg::planner
