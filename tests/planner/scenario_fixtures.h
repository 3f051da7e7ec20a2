#pragma once
// Robot parameters and foothold sequences for the planner tests.

#include <cmath>
#include <random>

#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"

namespace wpg::planner::testing {

/// LOLA's values from models/lola/robot.yaml (kept here so planner tests need no YAML).
inline RobotParameters lolaParameters() {
  RobotParameters r;
  r.torsoMass = 54.0;
  r.footMass = 3.0;
  r.gravity = 9.81;
  r.torsoInertia = Eigen::Vector3d(4.0, 3.6, 1.6).asDiagonal();
  r.foot = {0.276, 0.16, 0.196, 0.07};
  r.leg.l = {0.02, 0.08, 0.126, 0.08, 0.44, 0.44, 0.20};
  r.leg.ankle = {-0.90, 0.60};
  r.leg.knee = {0.0, 2.20};
  r.leg.hip = {-1.50, 0.50};
  r.reach = {0.80, 0.25, 0.16, 0.45};
  r.comHeight = 0.95;
  r.torsoHeightSafety = 0.01;
  r.zmpSafety = 0.01;
  return r;
}

/// Standing with the feet 0.2 m apart at x = 0, step height 0.03 m, 1 s of final double
/// support, and the given steps (all 1 s long, flat, straight ahead).
inline Scenario straightWalk(const std::vector<std::pair<Side, Eigen::Vector3d>>& footholds) {
  Scenario s;
  s.stepHeight = 0.03;
  s.finalDoubleSupport = 1.0;
  s.startLeft.position = {0.0, 0.1, 0.0};
  s.startRight.position = {0.0, -0.1, 0.0};
  for (const auto& [side, position] : footholds) s.steps.push_back({side, {position, 0.0}, 1.0});
  return s;
}

/// A seeded random walk: alternating steps of 0..0.6 m forward, some sideways and turning,
/// height changes of up to 0.1 m, durations 0.8..1 s. The feet stay 0.2 m apart sideways.
inline Scenario randomScenario(unsigned seed, int steps) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> forward(0.0, 0.6), turn(-0.2, 0.2), rise(-0.1, 0.1), duration(0.8, 1.0);
  Scenario s;
  s.name = "random_" + std::to_string(seed);
  s.stepHeight = 0.03;
  s.finalDoubleSupport = 1.0;
  // Walk along a path (x, y, heading); each foot lands 0.1 m to its side of the path.
  double px = 0.0, py = 0.0, heading = 0.0, z = 0.0;
  auto footAt = [&](Side side) {
    FootPose pose;
    const double offset = side == Side::kLeft ? 0.1 : -0.1;
    pose.position = {px - std::sin(heading) * offset, py + std::cos(heading) * offset, z};
    pose.yaw = heading;
    return pose;
  };
  s.startLeft = footAt(Side::kLeft);
  s.startRight = footAt(Side::kRight);
  Side side = Side::kRight;
  for (int i = 0; i < steps; ++i) {
    const double d = 0.5 * forward(rng);  // the path advances half a step length per step
    heading += turn(rng) * 0.5;
    px += std::cos(heading) * d;
    py += std::sin(heading) * d;
    z += (i % 3 == 2) ? rise(rng) : 0.0;
    Step step;
    step.side = side;
    step.target = footAt(side);
    step.duration = duration(rng);
    s.steps.push_back(step);
    side = side == Side::kLeft ? Side::kRight : Side::kLeft;
  }
  // Close with the other foot beside the last one.
  Step last;
  last.side = side;
  last.target = footAt(side);
  last.duration = duration(rng);
  s.steps.push_back(last);
  return s;
}

}  // namespace wpg::planner::testing
