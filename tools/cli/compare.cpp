// wpg compare: the collocation modes (Figs. 10 and 11) or the previous method's pieces one by one
// (--ablation) on one scenario, closed loop. Every run is a row (CompareRow); the printed table and
// --csv are both made from the rows.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"

namespace wpg::cli {
namespace {

/// The options of `wpg compare`.
struct CompareArguments {
  ScenarioArguments scenario;
  RobotArguments robot;
  bool ablation = false;
  std::string csv;
};

/// One closed-loop run of a method: what it was, and its metrics.
struct CompareRow {
  std::string method;  ///< "cubic", "quintic"; --ablation: "collocation/vertical/horizon"
  planner::PlannerOptions options;
  int horizon = 0;         ///< steps per plan (0: the whole walk)
  std::uint64_t seed = 0;  ///< the sensor noise's
  sim::RunSummary summary;
  double jerkJump = 0.0;  ///< largest jump of the lateral CoM jerk at a breakpoint [m/s^3]
};

const char* verticalName(planner::VerticalBounds v) {
  return v == planner::VerticalBounds::kLimits ? "limits" : "stretched";
}

/// Runs the row's method closed loop (online when it needs replanning) and fills in its metrics.
void run(CompareRow& row, const Inputs& in) {
  Inputs one = in;
  one.scenario.horizon = row.horizon;
  const std::unique_ptr<sim::Simulation> simulation = simulationFor(one);
  sim::ClosedLoopOptions loop = in.loop;
  loop.expect = in.expect.at(row.options.collocation);  // the row's mode's bounds
  loop.onStep = [&](const sim::StepRecord&) { stopIfInterrupted(); };
  std::optional<planner::WalkingPattern> walked;
  row.summary = sim::runScenario(one.scenario, in.robot, row.options, *simulation, loop, in.replan, &walked);
  row.jerkJump = planner::lateralJerkJump(*walked);
  row.seed = in.loop.sensors.seed;
}

/// The methods compared: both collocation modes, or the 2 x 2 x 2 ablation in the order the
/// table prints it.
std::vector<CompareRow> methods(const Inputs& in, bool ablation) {
  std::vector<CompareRow> rows;
  const planner::CollocationMode modes[2] = {planner::CollocationMode::kCubic, planner::CollocationMode::kQuintic};
  if (!ablation) {
    for (const auto mode : modes) {
      CompareRow row{modeName(mode), in.options, in.scenario.horizon, 0, {}, 0.0};
      row.options.collocation = mode;
      rows.push_back(row);
    }
    return rows;
  }
  for (const int horizon : {2, 0}) {
    for (const auto vertical : {planner::VerticalBounds::kStretched, planner::VerticalBounds::kLimits}) {
      for (const auto mode : modes) {
        CompareRow row{
            std::string(modeName(mode)) + "/" + verticalName(vertical) + "/" + (horizon > 0 ? "2-steps" : "whole-walk"),
            in.options,
            horizon,
            0,
            {},
            0.0};
        row.options.collocation = mode;
        row.options.vertical = vertical;
        rows.push_back(row);
      }
    }
  }
  return rows;
}

/// --csv FILE: a row per run, its method and every metric (summaryCsvHeader()'s columns).
void writeCompareCsv(const std::string& path, const std::vector<CompareRow>& rows) {
  writeAtomically(path, [&](std::ostream& out) {
    out << "method,collocation,vertical,horizon[steps],seed," << summaryCsvHeader() << ",lateral_jerk_jump[m/s3]\n";
    for (const CompareRow& r : rows) {
      out << r.method << "," << modeName(r.options.collocation) << "," << verticalName(r.options.vertical) << ","
          << r.horizon << "," << r.seed << "," << summaryCsvRow(r.summary) << "," << r.jerkJump << "\n";
    }
  });
}

/// The ablation's table: a line per combination.
void printAblation(const Inputs& in, const std::string& sensors, const std::vector<CompareRow>& rows) {
  std::printf("ablation %s (sensors %s): collocation x vertical bound x horizon, closed loop\n",
              in.scenario.name.c_str(), sensors.c_str());
  std::printf("  collocation  vertical   horizon     torso up   torso down   knee reserve  ankle reserve  result\n");
  for (const CompareRow& row : rows) {
    const sim::RunSummary& r = row.summary;
    char result[96];
    if (r.fall.fallen()) {
      std::snprintf(result, sizeof result, "FELL at %.2f s (%s)", r.fall.time, fallText(r.fall.reason));
    } else {
      std::snprintf(result, sizeof result, "no fall");
    }
    std::printf("  %-11s  %-9s  %-10s %6.2f deg   %6.2f deg   %8.3f rad   %8.3f rad    %s\n",
                modeName(row.options.collocation), verticalName(row.options.vertical),
                row.horizon > 0 ? "2 steps" : "whole walk", r.maxTorsoErrorUp * kDegrees,
                r.maxTorsoErrorDown * kDegrees, r.minKneeReserve, r.minAnkleReserve, result);
  }
  std::printf("  (the paper's previous method: cubic, stretched, 2 steps; its new one: quintic, limits, whole walk)\n");
}

/// Paper Figs. 10 and 11: cubic (old) against quintic (new), a line per metric.
void printModes(const Inputs& in, const std::string& sensors, const std::vector<CompareRow>& rows) {
  auto change = [](double previous, double proposed) {
    return previous > 0.0 ? 100.0 * (proposed - previous) / previous : 0.0;
  };
  const sim::RunSummary &c = rows[0].summary, &q = rows[1].summary;
  std::printf("scenario %s (sensors %s)            cubic (old)   quintic (new)   change\n", in.scenario.name.c_str(),
              sensors.c_str());
  for (const CompareRow& row : rows) {
    if (row.summary.fall.fallen()) {
      std::printf("  %s FELL at %.2f s (%s): the numbers below cover the run until then\n", row.method.c_str(),
                  row.summary.fall.time, fallText(row.summary.fall.reason));
    }
  }
  std::printf("  max |torso error| stepping up    %8.2f deg  %8.2f deg    %+6.0f %%  (paper: -44 %%)\n",
              c.maxTorsoErrorUp * kDegrees, q.maxTorsoErrorUp * kDegrees, change(c.maxTorsoErrorUp, q.maxTorsoErrorUp));
  std::printf("  max |torso error| stepping down  %8.2f deg  %8.2f deg    %+6.0f %%  (paper: -42 %%)\n",
              c.maxTorsoErrorDown * kDegrees, q.maxTorsoErrorDown * kDegrees,
              change(c.maxTorsoErrorDown, q.maxTorsoErrorDown));
  std::printf("  lateral CoM jerk, largest jump   %8.2f m/s3 %8.2f m/s3\n", rows[0].jerkJump, rows[1].jerkJump);
  std::printf("  knee reserve                     %8.3f rad  %8.3f rad    %+6.0f %%  (paper: +54 %%)\n",
              c.minKneeReserve, q.minKneeReserve, change(c.minKneeReserve, q.minKneeReserve));
  std::printf("  ankle reserve                    %8.3f rad  %8.3f rad    %+6.0f %%  (paper: +222 %%)\n",
              c.minAnkleReserve, q.minAnkleReserve, change(c.minAnkleReserve, q.minAnkleReserve));
  std::printf("  ZMP tracking RMS, support frame  %8.1f mm   %8.1f mm\n", c.zmpTrackingRmsSupport * 1e3,
              q.zmpTrackingRmsSupport * 1e3);
  std::printf("  ZMP tracking RMS, world frame    %8.1f mm   %8.1f mm\n", c.zmpTrackingRms * 1e3,
              q.zmpTrackingRms * 1e3);
  std::printf("  drift per step                   %8.2f mm   %8.2f mm\n", c.driftPerStep * 1e3, q.driftPerStep * 1e3);
  std::printf("  CoM estimation RMS               %8.1f mm   %8.1f mm\n", c.comEstimation.rms * 1e3,
              q.comEstimation.rms * 1e3);
}

int compare(const CompareArguments& a) {
  const Inputs in = loadInputs(a.scenario, nullptr, &a.robot);
  if (!a.csv.empty()) sim::checkWritable(a.csv);
  std::vector<CompareRow> rows = methods(in, a.ablation);
  for (CompareRow& row : rows) run(row, in);
  if (a.ablation) {
    printAblation(in, a.robot.sensors, rows);
  } else {
    printModes(in, a.robot.sensors, rows);
  }
  if (!a.csv.empty()) {
    writeCompareCsv(a.csv, rows);
    std::printf("csv               %s (%zu runs)\n", a.csv.c_str(), rows.size());
  }
  int code = 0;
  for (const CompareRow& row : rows) {
    std::printf("verdict           %s: %s\n", row.method.c_str(), sim::verdictLine(row.summary).c_str());
    code = worstExitCode(code, exitCode(row.summary.verdict()));
  }
  return code;
}

}  // namespace

Command addCompareCommand(CLI::App& wpg) {
  auto a = std::make_shared<CompareArguments>();
  CLI::App* app = addCommand(
      wpg, "compare", "Cubic against quintic collocation on one scenario, closed loop (the paper's Figs. 10, 11)");
  addScenarioArguments(*app, a->scenario);
  addRobotArguments(*app, a->robot);
  app->add_flag("--ablation", a->ablation,
                "the previous method's pieces one by one: collocation x vertical bound x horizon (2 steps or the "
                "whole walk), eight closed-loop runs");
  app->add_option("--csv", a->csv, "write a row per run: the method, the seed and every metric")->type_name("FILE");
  return {app, [a] { return compare(*a); }, &a->scenario};
}

}  // namespace wpg::cli
