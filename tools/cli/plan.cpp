// wpg plan: Stages 1-5 of the paper, the runtime table, a summary, the CSV.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"

namespace wpg::cli {
namespace {

void printRuntimeTable(const std::vector<planner::StageTimes>& runs) {
  const std::array<double, 8> ours = medianStageTimesMs(runs);
  std::printf("runtime [ms], median of %zu  stage 1    2      3.1    3.2    4.1    4.2    5      total\n", runs.size());
  std::printf("  paper (i7-4770S, platform)    ");
  for (double v : kPaperStageTimesMs) std::printf(" %6.3f", v);
  std::printf("\n  wpg                           ");
  for (double v : ours) std::printf(" %6.3f", v);
  std::printf("\n");
}

void printSummary(const planner::Scenario& s, const planner::WalkingPattern& p, const planner::ModelZmpCheck& z,
                  planner::CollocationMode mode) {
  int overlapping = 0;
  for (bool o : p.torsoHeight().overlapping) overlapping += o;
  std::printf("scenario          %s (%zu steps, %.2f s)\n", s.name.c_str(), s.steps.size(), p.endTime());
  std::printf("collocation       %s, %zu knots\n", modeName(mode), p.horizontal().knots.size());
  std::printf("residual RMS      x %.3f N m, y %.3f N m (eq. 5, between the knots)\n", p.horizontal().residualRmsX,
              p.horizontal().residualRmsY);
  std::printf("z_t limits        min distance %.4f m; limits overlap at %d of %zu control points\n",
              p.minimumLimitDistance(), overlapping, p.torsoHeight().controlTimes.size());
  const Eigen::Vector2d c0 = p.horizontal().zmpStartShift * 1e3, cn = p.horizontal().zmpEndShift * 1e3;
  std::printf("ZMP at the ends   moved by up to (%.1f, %.1f) mm at the start, (%.1f, %.1f) mm at the end (Stage 4)\n",
              c0.x(), c0.y(), cn.x(), cn.y());
  std::printf(
      "model ZMP         max %.1f mm from the planned ZMP at %.3f s, RMS %.1f mm; without the first and "
      "last 0.1 s max %.1f mm, RMS %.1f mm (eq. 4, three masses, every 1 ms)\n",
      z.maxDeviation * 1e3, z.timeOfMax, z.rms * 1e3, z.maxInside * 1e3, z.rmsInside * 1e3);
  if (z.leavesSupport) {
    std::printf("                  the model ZMP leaves the support polygon, first at %.3f s\n", z.firstOutside);
  } else {
    std::printf("                  the model ZMP stays inside the support polygon\n");
  }
}

/// The options of `wpg plan` beside the scenario's and the planner's.
struct PlanArguments {
  ScenarioArguments scenario;
  PlannerArguments planner;
  std::string csv, summary;
  double dt = 0.01;
  int repeat = 1;
};

/// Exit code 6 and a line per violation when the plan breaks its own limits or consistency.
int reportViolations(const std::string& source, const std::vector<planner::PlanViolation>& violations) {
  for (const planner::PlanViolation& v : violations) {
    std::fprintf(stderr, "wpg: %s: %s, t = %.3f s: %s\n", source.c_str(), planner::stepName(v.step).c_str(), v.time,
                 v.what.c_str());
  }
  if (!violations.empty())
    std::fprintf(stderr, "wpg: %s: the plan breaks its own limits or consistency (exit code 6)\n", source.c_str());
  return violations.empty() ? 0 : kViolated;
}

int plan(const PlanArguments& a) {
  const Inputs in = loadInputs(a.scenario, &a.planner, nullptr);
  if (!a.csv.empty()) sim::checkWritable(a.csv);  // before the work: a bad path is bad input
  if (!a.summary.empty()) sim::checkWritable(a.summary);
  const planner::RobotParameters& robot = in.robot;
  // The plan before the walk: with a horizon or a command, its first steps only (replans: wpg sim).
  const planner::Scenario scenario = planner::initialInput(in.scenario, robot);
  const planner::PlannerOptions& options = in.options;
  std::vector<planner::StageTimes> runs;
  planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, options);
  runs.push_back(pattern.stageTimes());
  for (int i = 1; i < a.repeat; ++i) runs.push_back(planner::planWalkingPattern(scenario, robot, options).stageTimes());
  printRuntimeTable(runs);
  const planner::ModelZmpCheck z = planner::checkModelZmp(pattern, robot, 0.001);
  printSummary(scenario, pattern, z, options.collocation);
  if (!a.summary.empty()) {
    writePlanSummaryCsv(a.summary, pattern, z, medianStageTimesMs(runs));
    std::printf("summary           %s\n", a.summary.c_str());
  }
  if (!a.csv.empty()) {
    writePlanCsv(a.csv, pattern, a.dt);
    std::printf("csv               %s (every %.3f s)\n", a.csv.c_str(), a.dt);
  }
  return reportViolations(a.scenario.scenario, planner::planViolations(pattern, z));
}

}  // namespace

Command addPlanCommand(CLI::App& wpg) {
  auto a = std::make_shared<PlanArguments>();
  CLI::App* app = addCommand(
      wpg, "plan", "Plan a scenario (the paper's Stages 1-5): the runtime per stage, the plan's consistency, its CSV");
  addScenarioArguments(*app, a->scenario);
  addPlannerArguments(*app, a->planner);
  app->add_option("--csv", a->csv, "write the trajectories sampled every --dt seconds")->type_name("FILE");
  app->add_option("--summary", a->summary, "write the plan's consistency and limits as CSV (a header and one row)")
      ->type_name("FILE");
  app->add_option("--dt", a->dt, "the CSV's time step [s]")->check(positive("s"))->capture_default_str();
  app->add_option("--repeat", a->repeat, "plan N times, report the median time of each stage")
      ->type_name("N")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  return {app, [a] { return plan(*a); }, &a->scenario};
}

}  // namespace wpg::cli
