// wpg report and wpg compare: both collocation modes on one scenario.

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"

namespace wpg::cli {
namespace {

/// One collocation mode's plan (11 times, for the runtimes) and closed-loop run.
struct ReportRun {
  const char* name;
  planner::CollocationMode mode;
  std::unique_ptr<planner::WalkingPattern> pattern;
  SimLog log;
  sim::RunSummary summary;
  std::array<double, 8> stageMedians{};  ///< [ms], stages 1 ... 5 and the total, of 11 plans
};

void planAndRun(ReportRun& run, const Inputs& in) {
  planner::PlannerOptions options;
  options.collocation = run.mode;
  std::vector<planner::StageTimes> times;
  for (int k = 0; k < 11; ++k) {
    run.pattern =
        std::make_unique<planner::WalkingPattern>(planner::planWalkingPattern(in.scenario, in.robot, options));
    times.push_back(run.pattern->stageTimes());
  }
  run.stageMedians = medianStageTimesMs(times);
  const std::unique_ptr<sim::Simulation> owned = simulationFor(in);
  sim::Simulation& simulation = *owned;
  run.log = SimLog(simulation.model(), 10);  // every 10 ms
  sim::ClosedLoopOptions loop = in.loop;
  loop.onStep = [&](const sim::StepRecord& r) {
    stopIfInterrupted();
    run.log.record(r);
  };
  run.summary = sim::runClosedLoop(*run.pattern, in.robot, simulation, loop);
  std::printf(
      "%-8s closed loop: %s\n", run.name,
      run.summary.fall.fallen() ? ("FELL at " + std::to_string(run.summary.fall.time) + " s").c_str() : "no fall");
}

/// Every CSV file of DIR/data (csv_files.h), and the scenario's name and description.
void writeReportData(const std::string& data, const Inputs& in, const ReportRun (&runs)[2]) {
  std::vector<ModeRun> modes;
  for (const ReportRun& run : runs) {
    writePlanCsv(data + "plan_" + run.name + ".csv", *run.pattern, 0.01);
    writeSimLogCsv(data + "sim_" + run.name + ".csv", run.log);
    writeTorsoLimitsCsv(data + "torso_limits_" + run.name + ".csv", run.pattern->torsoHeight());
    modes.push_back({run.name, &run.summary, run.stageMedians});
  }
  writeFootControlPointsCsv(data + "foot_control_points.csv", runs[1].pattern->feet());
  writeStepsCsv(data + "steps.csv", in.scenario, *runs[1].pattern);
  writeRobotCsv(data + "robot.csv", in.robot);
  writeModeSummariesCsv(data + "summary.csv", modes);
  writeRuntimeCsv(data + "runtime.csv", modes);
  writeAtomically(data + "scenario.txt", [&](std::ostream& out) {
    out << in.scenario.name << "\n" << in.scenario.description << "\n";
  });
}

}  // namespace

/// A report of one scenario: the plan and the closed-loop runs of both collocation modes as CSV
/// (DIR/data), the paper's figures made from them by tools/report/make_report.py (matplotlib) and
/// DIR/index.html. Everything is made in DIR.partial and renamed to DIR at the end.
int report(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const CommandArguments a = parseCommandArguments(args);
  a.allowOnly("report", {"--out", "--robot", "--controller", "--sensors", "--model-error", "--joints"});
  if (a.out.empty()) throw UsageError{"report: --out DIR is required"};
  const std::string temporary = sim::stagingDirectoryFor(a.out);
  const std::string python = pythonForPlots();
  const std::string script = dataPath("tools/report/make_report.py");
  std::string output;
  if (runCommand(sim::shellQuoted(python) + " -c 'import matplotlib'", output) != 0) {
    throw wpg::InputError(
        "report: " + python +
        " cannot import matplotlib; set WPG_PYTHON to a Python with matplotlib (tools/setup fills .venv with it)");
  }
  const Inputs in = loadInputs(a);
  if (in.replan) {
    throw UsageError{"report: " + a.scenario +
                     " replans while walking (events, a command or a horizon); the report covers walks planned once: "
                     "use wpg sim or wpg compare"};
  }
  // Plan and run both modes first: a scenario that fails to plan leaves nothing behind.
  ReportRun runs[2] = {{"cubic", planner::CollocationMode::kCubic, nullptr, {}, {}, {}},
                       {"quintic", planner::CollocationMode::kQuintic, nullptr, {}, {}, {}}};
  for (ReportRun& run : runs) planAndRun(run, in);

  sim::createStagingDirectory(temporary);
  std::error_code error;
  try {
    sim::createStagingDirectory(temporary + "/data");
    writeReportData(temporary + "/data/", in, runs);
    output.clear();
    if (runCommand(sim::shellQuoted(python) + " " + sim::shellQuoted(script) + " " + sim::shellQuoted(temporary),
                   output) != 0) {
      throw wpg::IoError("report: making the figures failed:\n" + output);
    }
    stopIfInterrupted();  // a stop before the rename leaves no report
    sim::commitStagingDirectory(temporary, a.out);
  } catch (...) {
    fs::remove_all(temporary, error);
    throw;
  }
  std::printf("report            %s/index.html (figures: %s/*.png, data: %s/data/*.csv)\n", a.out.c_str(),
              a.out.c_str(), a.out.c_str());
  return 0;
}

namespace {

/// Largest jump of the lateral CoM jerk at a breakpoint [m/s^3] (Fig. 8's quintic property).
double lateralJerkJump(const planner::WalkingPattern& pattern) {
  const planner::PiecewisePolynomial& y = pattern.com(1);
  double jump = 0.0;
  for (std::size_t k = 1; k < y.segmentCount(); ++k) {
    const double h = y.breakpoints()[k] - y.breakpoints()[k - 1];
    jump = std::max(jump, std::abs(y.segment(k - 1).evaluate(h, 3) - y.segment(k).evaluate(0.0, 3)));
  }
  return jump;
}

/// One closed-loop run of `scenario` with these planner options (online when it needs replanning).
sim::RunSummary runOnce(const Inputs& in, const planner::Scenario& scenario, const planner::PlannerOptions& options,
                        std::optional<planner::WalkingPattern>* walked = nullptr) {
  Inputs run = in;
  run.scenario = scenario;
  const std::unique_ptr<sim::Simulation> owned = simulationFor(run);
  sim::ClosedLoopOptions loop = in.loop;
  loop.onStep = [&](const sim::StepRecord&) { stopIfInterrupted(); };
  return sim::runScenario(scenario, in.robot, options, *owned, loop, in.replan, walked);
}

/// The previous method's three pieces switched one by one (issue 14): collocation x vertical
/// bound x horizon, closed loop, one line per combination.
int ablation(const Inputs& in, const std::string& sensors) {
  std::printf("ablation %s (sensors %s): collocation x vertical bound x horizon, closed loop\n",
              in.scenario.name.c_str(), sensors.c_str());
  std::printf("  collocation  vertical   horizon     torso up   torso down   knee reserve  ankle reserve  result\n");
  bool anyFell = false;
  for (const int horizon : {2, 0}) {
    for (const auto vertical : {planner::VerticalBounds::kStretched, planner::VerticalBounds::kLimits}) {
      for (const auto mode : {planner::CollocationMode::kCubic, planner::CollocationMode::kQuintic}) {
        planner::PlannerOptions options = in.options;
        options.collocation = mode;
        options.vertical = vertical;
        planner::Scenario scenario = in.scenario;
        scenario.horizon = horizon;
        const sim::RunSummary r = runOnce(in, scenario, options);
        anyFell = anyFell || r.fall.fallen();
        char result[96];
        if (r.fall.fallen()) {
          std::snprintf(result, sizeof result, "FELL at %.2f s (%s)", r.fall.time, fallText(r.fall.reason));
        } else {
          std::snprintf(result, sizeof result, "no fall");
        }
        std::printf("  %-11s  %-9s  %-10s %6.2f deg   %6.2f deg   %8.3f rad   %8.3f rad    %s\n", modeName(mode),
                    vertical == planner::VerticalBounds::kLimits ? "limits" : "stretched",
                    horizon > 0 ? "2 steps" : "whole walk", r.maxTorsoErrorUp * kDegrees,
                    r.maxTorsoErrorDown * kDegrees, r.minKneeReserve, r.minAnkleReserve, result);
      }
    }
  }
  std::printf("  (the paper's previous method: cubic, stretched, 2 steps; its new one: quintic, limits, whole walk)\n");
  return anyFell ? kFell : 0;
}

}  // namespace

/// Paper Figs. 10 and 11: both collocation modes on one scenario, from the runs' metrics; with
/// --ablation the 2 x 2 x 2 table of the previous method's pieces.
int compare(const std::vector<std::string>& args) {
  const CommandArguments a = parseCommandArguments(args);
  a.allowOnly("compare", {"--robot", "--controller", "--sensors", "--model-error", "--joints", "--ablation"});
  const Inputs in = loadInputs(a);
  if (a.ablation) return ablation(in, a.sensors);
  struct Row {
    sim::RunSummary summary;
    double jerkJump = 0.0;
  } rows[2];
  const planner::CollocationMode modes[2] = {planner::CollocationMode::kCubic, planner::CollocationMode::kQuintic};
  for (int i = 0; i < 2; ++i) {
    planner::PlannerOptions options = in.options;
    options.collocation = modes[i];
    std::optional<planner::WalkingPattern> walked;
    rows[i].summary = runOnce(in, in.scenario, options, &walked);
    rows[i].jerkJump = lateralJerkJump(*walked);
  }
  auto reduction = [](double previous, double proposed) {
    return previous > 0.0 ? 100.0 * (proposed - previous) / previous : 0.0;
  };
  const sim::RunSummary &c = rows[0].summary, &q = rows[1].summary;
  std::printf("scenario %s (sensors %s)            cubic (old)   quintic (new)   change\n", in.scenario.name.c_str(),
              a.sensors.c_str());
  for (int i = 0; i < 2; ++i) {
    if (rows[i].summary.fall.fallen()) {
      std::printf("  %s FELL at %.2f s (%s): the numbers below cover the run until then\n",
                  i == 0 ? "cubic" : "quintic", rows[i].summary.fall.time, fallText(rows[i].summary.fall.reason));
    }
  }
  std::printf("  max |torso error| stepping up    %8.2f deg  %8.2f deg    %+6.0f %%  (paper: -44 %%)\n",
              c.maxTorsoErrorUp * kDegrees, q.maxTorsoErrorUp * kDegrees,
              reduction(c.maxTorsoErrorUp, q.maxTorsoErrorUp));
  std::printf("  max |torso error| stepping down  %8.2f deg  %8.2f deg    %+6.0f %%  (paper: -42 %%)\n",
              c.maxTorsoErrorDown * kDegrees, q.maxTorsoErrorDown * kDegrees,
              reduction(c.maxTorsoErrorDown, q.maxTorsoErrorDown));
  std::printf("  lateral CoM jerk, largest jump   %8.2f m/s3 %8.2f m/s3\n", rows[0].jerkJump, rows[1].jerkJump);
  std::printf("  knee reserve                     %8.3f rad  %8.3f rad    %+6.0f %%  (paper: +54 %%)\n",
              c.minKneeReserve, q.minKneeReserve, reduction(c.minKneeReserve, q.minKneeReserve));
  std::printf("  ankle reserve                    %8.3f rad  %8.3f rad    %+6.0f %%  (paper: +222 %%)\n",
              c.minAnkleReserve, q.minAnkleReserve, reduction(c.minAnkleReserve, q.minAnkleReserve));
  std::printf("  ZMP tracking RMS                 %8.1f mm   %8.1f mm\n", c.zmpTrackingRms * 1e3,
              q.zmpTrackingRms * 1e3);
  std::printf("  CoM estimation RMS               %8.1f mm   %8.1f mm\n", c.comEstimation.rms * 1e3,
              q.comEstimation.rms * 1e3);
  return rows[0].summary.fall.fallen() || rows[1].summary.fall.fallen() ? kFell : 0;
}

}  // namespace wpg::cli
