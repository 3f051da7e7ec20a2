#pragma once
// What the walking-pattern generator plans from while the robot walks (issue 14): the footholds it
// knows at a trigger time (the scenario's events up to then, or steps generated from the velocity
// command in force), cut to the receding horizon. Pure functions; the online planner
// (controllers/online_planner.h) calls them on its own thread.

#include <cstddef>
#include <vector>

#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"

namespace wpg::planner {

/// The steps of `scenario` with every event of time <= tau applied, in order: event e replaces
/// the steps from e.fromStep on by e.steps. InvalidArgumentError when an event starts beyond the
/// steps it would follow.
std::vector<Step> stepsKnownAt(const Scenario& scenario, double tau);

/// The velocity command in force at plan time tau (the last one with time <= tau).
const VelocityCommand& commandAt(const CommandMode& mode, double tau);

/// `count` steps from the feet at `left`, `right` with `next` stepping first, for the command in
/// force at tau, alternating sides. The swing foot's yaw is the stance foot's + clamp(omega T_step,
/// +-maxTurn); its target, in the frame of the mean of the two yaws, is vx T_step ahead of the
/// stance foot and width (+ 2 vy T_step when stepping towards vy) beside it, the lateral distance
/// clamped to [reach.minWidth, reach.maxWidth] and the travel to reach.stepLength; the height is the
/// stance foot's (level ground). The last command (zero) gives one step, `width` beside the stance
/// foot with its yaw: the robot closes its feet and stops (at most once: after it the walk ends).
std::vector<Step> stepsFromCommand(const CommandMode& mode, const StepReach& reach, double tau, FootPose left,
                                   FootPose right, Side next, std::size_t count);

/// What the planner is given at a trigger at plan time tau for a plan from step boundary k on:
/// `scenario` with the steps `walked[0..k)` (the plan in force's, which have begun) followed by
/// the steps known at tau from k on (events or command), at most `scenario.horizon` of them when
/// it is > 0. `left`, `right`: the feet's footholds at the boundary (for the command mode).
/// InvalidArgumentError when an event known at tau changes a step before k (too late to change).
Scenario planningInput(const Scenario& scenario, const std::vector<Step>& walked, std::size_t k, double tau,
                       const RobotParameters& robot, const FootPose& left, const FootPose& right);

/// Whether the walk needs the WPG online: it has events, a command or a receding horizon.
bool needsReplanning(const Scenario& scenario);

/// The plan before the walk starts: planningInput at tau = 0, k = 0.
Scenario initialInput(const Scenario& scenario, const RobotParameters& robot);

}  // namespace wpg::planner
