#pragma once
// Replanning during the walk (issue 14): the walk from a step boundary on, planned from the state
// of the plan in force there and spliced into it.

#include <cstddef>
#include <optional>

#include "wpg/planner/walking_pattern.h"

namespace wpg::planner {

/// The walking pattern that follows `current` up to t_r = current.feet().stepTimes[k] (the start
/// of step k, 1 <= k < number of steps, both feet standing on their footholds) and from there the
/// plan of `scenario`'s steps k, k+1, ... (which may differ from the ones `current` was planned
/// with), spliced in at t_r:
///   Stage 1 from the feet's footholds at t_r (no weight shift: the robot is walking),
///   Stage 2 from current's ZMP at t_r, in motion,
///   Stages 3.1-4.2 with current's torso height and RMT (F, F', F'') at t_r as their start (quintic
///   collocation takes them as its first knot's triple), the end's ZMP correction fitted alone,
///   Stage 5.
/// The splice is C2 in the feet, the ZMP's position, z_t, x_t, y_t and the CoM. The stage times
/// are the replan's. An upright torso only (InvalidArgumentError for a lean, whose ramp belongs to
/// the walk's start); options as planWalkingPattern.
///
/// `correction` (issue 30): the foot correction->side stands dz higher than `current` has it at
/// t_r (where the controller found the ground): the remainder starts from that foothold, so Stage 1
/// moves the foot from it and Stages 3-4 bound the torso height by it. The splice is then C2 except
/// in that foot's z, which steps by dz at t_r, and in z_t and the CoM's z, which step by s dz (s:
/// the foot's share of the weight by the planned ZMP between the feet, as the stabiliser splits
/// it and lifts the CoM by its offsets); the pattern lists the correction
/// (FootMotion::corrections) for the controller, which holds the foot there by its own offset
/// until t_r. Its time is set to t_r.
WalkingPattern replanWalkingPattern(const WalkingPattern& current, const Scenario& scenario, std::size_t k,
                                    const RobotParameters& robot, const PlannerOptions& options,
                                    const std::optional<FootholdCorrection>& correction = std::nullopt);

}  // namespace wpg::planner
