#pragma once
// The walking-pattern methods the testbed compares by name (issue 31): the paper's previous and new
// method as this testbed models them, this project's, and the single switches from the new one.
// What each piece rests on, sentence by sentence: docs/cli.md, "Comparing methods".

#include <string>
#include <vector>

#include "wpg/planner/scenario.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::planner {

/// The planner's choices that tell the methods apart.
struct Method {
  std::string name, what;
  CollocationMode collocation = CollocationMode::kQuintic;
  VerticalBounds vertical = VerticalBounds::kLimits;
  int horizon = 0;            ///< steps per plan (0: the whole walk; -1: the scenario's own)
  bool zmpAsPlanned = false;  ///< Stage 2's ZMP as it is (the paper), else corrected ends and refinement

  /// `options` and `scenario` set to the method's choices.
  void applyTo(PlannerOptions& options, Scenario& scenario) const;
};

/// Every named method, in the order the docs list them: paper-old, paper-new, wpg,
/// paper-new+cubic, paper-new+stretched, paper-new+2-steps, paper-new+corrected-ends, cubic, quintic.
const std::vector<Method>& namedMethods();

/// The method of that name, or nullptr.
const Method* findMethod(const std::string& name);

/// "paper-old, paper-new, ..." for messages.
std::string methodNames();

}  // namespace wpg::planner
