// wpg report and wpg compare: both collocation modes on one scenario.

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
#include <optional>
#include <set>
#include <sstream>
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
  std::string log;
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
  SimLog log(simulation.model(), 10);  // every 10 ms
  sim::ClosedLoopOptions loop = in.loop;
  loop.onStep = [&](const sim::StepRecord& r) {
    stopIfInterrupted();
    log.record(r);
  };
  run.summary = sim::runClosedLoop(*run.pattern, in.robot, simulation, loop);
  run.log = log.text();
  std::printf(
      "%-8s closed loop: %s\n", run.name,
      run.summary.fall.fallen() ? ("FELL at " + std::to_string(run.summary.fall.time) + " s").c_str() : "no fall");
}

/// The metrics of both runs (metrics.h), the numbers the report's tables and Fig. 10 show.
void writeSummary(std::ostream& out, const ReportRun (&runs)[2]) {
  out << "mode," << kSummaryCsvHeader << "\n";
  for (const ReportRun& run : runs) out << run.name << "," << summaryCsvRow(run.summary) << "\n";
}

void writeSteps(std::ostream& out, const planner::Scenario& scenario, const planner::WalkingPattern& pattern) {
  out << std::setprecision(9)
      << "step,side,t_start[s],t_end[s],x[m],y[m],z[m],yaw[rad],rise[m],window_start[s],window_end[s]\n";
  const auto& times = pattern.feet().stepTimes;
  const std::vector<sim::SteppingWindow> windows = sim::steppingWindows(pattern);
  for (const auto& [side, start] : {std::pair{"left", &scenario.startLeft}, std::pair{"right", &scenario.startRight}}) {
    out << "-1," << side << ",0,0," << start->position.x() << "," << start->position.y() << "," << start->position.z()
        << "," << start->yaw << ",0,0,0\n";
  }
  for (std::size_t i = 0; i < scenario.steps.size(); ++i) {
    const planner::Step& step = scenario.steps[i];
    out << i << "," << (step.side == planner::Side::kLeft ? "left" : "right") << "," << times[i] << "," << times[i + 1]
        << "," << step.target.position.x() << "," << step.target.position.y() << "," << step.target.position.z() << ","
        << step.target.yaw << "," << windows[i].rise << "," << windows[i].start << "," << windows[i].end << "\n";
  }
}

void writeFootControlPoints(std::ostream& out, const planner::FootMotion& feet) {
  out << std::setprecision(9) << "foot,quantity,t[s],value\n";
  for (const auto& [name, foot] : {std::pair{"left", &feet.left}, std::pair{"right", &feet.right}}) {
    for (const auto& [quantity, spline] : {std::pair{"x", &foot->x}, std::pair{"y", &foot->y}, std::pair{"z", &foot->z},
                                           std::pair{"phi_F", &foot->phi_F}, std::pair{"phi_T", &foot->phi_T}}) {
      for (double t : spline->breakpoints())
        out << name << "," << quantity << "," << t << "," << spline->evaluate(t) << "\n";
    }
  }
}

void writeTorsoLimits(std::ostream& out, const planner::TorsoHeight& h) {
  out << std::setprecision(9) << "t[s],z_min[m],z_max[m],z_t[m],overlapping\n";
  for (std::size_t k = 0; k < h.controlTimes.size(); ++k) {
    out << h.controlTimes[k] << "," << h.zMin[k] << "," << h.zMax[k] << "," << h.controlValues[k] << ","
        << (h.overlapping[k] ? 1 : 0) << "\n";
  }
}

/// Every CSV file of DIR/data.
void writeReportData(const std::string& data, const Inputs& in, const ReportRun (&runs)[2]) {
  const planner::RobotParameters& robot = in.robot;
  for (const ReportRun& run : runs) {
    writeCsv(data + "plan_" + run.name + ".csv", *run.pattern, 0.01);
    writeAtomically(data + "sim_" + run.name + ".csv", [&](std::ostream& out) { out << run.log; });
    writeAtomically(data + "torso_limits_" + run.name + ".csv",
                    [&](std::ostream& out) { writeTorsoLimits(out, run.pattern->torsoHeight()); });
  }
  writeAtomically(data + "foot_control_points.csv",
                  [&](std::ostream& out) { writeFootControlPoints(out, runs[1].pattern->feet()); });
  writeAtomically(data + "steps.csv", [&](std::ostream& out) { writeSteps(out, in.scenario, *runs[1].pattern); });
  writeAtomically(data + "robot.csv", [&](std::ostream& out) {
    out << std::setprecision(9) << "quantity,value\n"
        << "foot_length[m]," << robot.foot.length << "\nfoot_width[m]," << robot.foot.width << "\nknee_min[rad],"
        << robot.leg.knee.min << "\nknee_max[rad]," << robot.leg.knee.max << "\nankle_min[rad]," << robot.leg.ankle.min
        << "\nankle_max[rad]," << robot.leg.ankle.max << "\n";
  });
  writeAtomically(data + "summary.csv", [&](std::ostream& out) { writeSummary(out, runs); });
  writeAtomically(data + "runtime.csv", [&](std::ostream& out) {
    // The paper's Sec. V next to ours: this machine, this scenario, median of 11 plans.
    out << std::setprecision(6) << "stage,paper[ms],cubic[ms],quintic[ms]\n";
    for (int k = 0; k < 8; ++k) {
      out << kStageNames[k] << "," << kPaperStageTimesMs[k];
      for (const ReportRun& run : runs) out << "," << run.stageMedians[k];
      out << "\n";
    }
  });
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
    throw wpg::InputError("report: " + python +
                          " cannot import matplotlib; install Debian's python3-matplotlib (tools/setup does)");
  }
  const Inputs in = loadInputs(a);
  if (in.replan) {
    throw UsageError{"report: " + a.scenario +
                     " replans while walking (events, a command or a horizon); the report covers walks planned once: "
                     "use wpg sim or wpg compare"};
  }
  // Plan and run both modes first: a scenario that fails to plan leaves nothing behind.
  ReportRun runs[2] = {{"cubic", planner::CollocationMode::kCubic, nullptr, "", {}, {}},
                       {"quintic", planner::CollocationMode::kQuintic, nullptr, "", {}, {}}};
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
