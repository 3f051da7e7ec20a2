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

/// The walking velocity at plan time t as the planner sees it at tau: from rest at 0, it follows
/// the commands known at tau (those with time <= tau; the last of them held) with its rate of
/// change limited to maxAcceleration (vx, vy) and maxAngularAcceleration (omega).
VelocityCommand rampedVelocity(const CommandMode& mode, double tau, double t);

/// `count` steps from the feet at `left`, `right`, the first starting at t_first with `next`
/// stepping, alternating sides, each for the ramped velocity (rampedVelocity, seen at tau) at its
/// middle. The swing foot's yaw is the stance foot's + clamp(omega T_step, +-maxTurn); its target, in
/// the stance foot's frame, is vx T_step ahead and width (+ 2 vy T_step when stepping towards vy)
/// beside it, the lateral distance clamped to [reach.minWidth, reach.maxWidth] and the travel to
/// reach.stepLength (the step shortened); the height is the stance foot's (level ground). Once the
/// last command (zero) is in force and the ramped velocity has reached it, one step places the
/// swing foot `width` beside the stance foot with its yaw: the robot closes its feet and stops.
std::vector<Step> stepsFromCommand(const CommandMode& mode, const StepReach& reach, double tau, double t_first,
                                   FootPose left, FootPose right, Side next, std::size_t count);

/// What the planner is given at a trigger at plan time tau for a plan from step boundary k on:
/// `scenario` with the steps `walked[0..k)` (the plan in force's, which have begun) followed by
/// the steps known at tau from k on (events or command), at most `scenario.horizon` of them when
/// it is > 0. `left`, `right`: the feet's footholds at the boundary, t_k its time (for the command mode).
/// InvalidArgumentError when an event known at tau changes a step before k (too late to change).
Scenario planningInput(const Scenario& scenario, const std::vector<Step>& walked, std::size_t k, double tau,
                       const RobotParameters& robot, const FootPose& left, const FootPose& right, double t_k);

/// The planned terrain box whose top `foothold` stands on (within 1 mm in height, inside its
/// extent in x and y), or -1: the floor.
int boxUnder(const std::vector<TerrainBox>& terrain, const Eigen::Vector3d& foothold);

/// A planned terrain box found dz [m] higher than planned by a foot that stood on it (issue 30):
/// from step `fromStep` on, the plan has it there.
struct MovedBox {
  int box = -1;              ///< index into Scenario::terrain
  double dz = 0.0;           ///< [m]
  std::size_t fromStep = 0;  ///< the first step that knows it
};

/// `scenario` as the plan knows it after `moves`, in order: each box raised by its dz, and every
/// step from its fromStep on (the events' steps by the index they take) that the plan placed on
/// the box's top raised with it.
Scenario withMovedBoxes(const Scenario& scenario, const std::vector<MovedBox>& moves);

/// The rest of a walk of fixed steps after a stop in front of its step k (the walk on,
/// controllers/trip_stop.h): `scenario` as withMovedBoxes(scenario, moves) knows it, from standing at
/// `left`, `right`, with its steps k, k+1, ... InvalidArgumentError when the walk's steps are not
/// fixed (events, a command or a horizon: needsReplanning) or none is left from k on.
Scenario walkOnInput(const Scenario& scenario, std::size_t k, const FootPose& left, const FootPose& right,
                     const std::vector<MovedBox>& moves);

/// Whether the walk needs the WPG online: it has events, a command or a receding horizon.
bool needsReplanning(const Scenario& scenario);

/// The plan before the walk starts: planningInput at tau = 0, k = 0.
Scenario initialInput(const Scenario& scenario, const RobotParameters& robot);

}  // namespace wpg::planner
