#include "wpg/planner/methods.h"

#include <algorithm>

namespace wpg::planner {

void Method::applyTo(PlannerOptions& options, Scenario& scenario) const {
  options.collocation = collocation;
  options.vertical = vertical;
  if (zmpAsPlanned) options.useZmpAsPlanned();
  if (horizon >= 0) scenario.horizon = horizon;
}

const std::vector<Method>& namedMethods() {
  using C = CollocationMode;
  using V = VerticalBounds;
  static const std::vector<Method> methods = {
      {"paper-old", "cubic, stretched-knee bound, 2-step horizon, Stage 2's ZMP as it is", C::kCubic, V::kStretched, 2,
       true},
      {"paper-new", "quintic, exact limits, the whole walk, Stage 2's ZMP as it is", C::kQuintic, V::kLimits, 0, true},
      {"wpg", "paper-new with consistent ZMP ends and knot refinement", C::kQuintic, V::kLimits, 0, false},
      {"paper-new+cubic", "paper-new with cubic collocation", C::kCubic, V::kLimits, 0, true},
      {"paper-new+stretched", "paper-new with the stretched-knee bound", C::kQuintic, V::kStretched, 0, true},
      {"paper-new+2-steps", "paper-new with a 2-step horizon", C::kQuintic, V::kLimits, 2, true},
      {"paper-new+corrected-ends", "paper-new with consistent ZMP ends and refinement", C::kQuintic, V::kLimits, 0,
       false},
      {"cubic", "cubic collocation, the rest as wpg", C::kCubic, V::kLimits, -1, false},
      {"quintic", "quintic collocation, the rest as wpg (= wpg)", C::kQuintic, V::kLimits, -1, false}};
  return methods;
}

const Method* findMethod(const std::string& name) {
  const std::vector<Method>& all = namedMethods();
  const auto it = std::find_if(all.begin(), all.end(), [&](const Method& m) { return m.name == name; });
  return it == all.end() ? nullptr : &*it;
}

std::string methodNames() {
  std::string names;
  for (const Method& m : namedMethods()) names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

}  // namespace wpg::planner
