#pragma once
// The stages of Fig. 3 as one pipeline, shared by planWalkingPattern (a walk from rest) and
// replanWalkingPattern (the remainder of a walk, from the state of the plan in force).

#include <Eigen/Core>

#include "wpg/planner/walking_pattern.h"

namespace wpg::planner::detail {

/// Where a remainder starts, at its own time 0: the ZMP and its velocity [m, m/s] (in motion),
/// z_t's and the RMT's (F, F', F'') [m, m/s, m/s^2].
struct PlanStart {
  ZmpStart zmp;
  BoundaryTriple z_t;
  HorizontalStart rmt;
};

/// Stages 1, 2, 3.1, 4.1, 3.2, 4.2, 5 on `scenario`, each timed; from rest, or from `start`.
WalkingPattern planStages(const Scenario& scenario, const RobotParameters& robot, const PlannerOptions& options,
                          const PlanStart* start);

}  // namespace wpg::planner::detail
