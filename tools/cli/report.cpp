// wpg report: the plan and the closed-loop runs of both collocation modes on one scenario, the
// paper's figures and an HTML page.

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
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
  sim::RunLog log;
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
  run.log = sim::RunLog(simulation.model(), 10);  // every 10 ms
  sim::ClosedLoopOptions loop = in.loop;
  loop.expect = in.expect.at(run.mode);
  loop.onStep = [&](const sim::StepRecord& r) {
    stopIfInterrupted();
    run.log.record(r);
  };
  // As `wpg sim` runs it (its plan is *run.pattern): a stop at a blocked foot walks on from there.
  run.summary = sim::runScenario(in.scenario, in.robot, options, simulation, loop, false);
  std::printf("%-8s closed loop: %s\n", run.name, sim::verdictLine(run.summary).c_str());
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

/// A report of one scenario: the plan and the closed-loop runs of both collocation modes as CSV
/// (DIR/data), the paper's figures made from them by tools/report/make_report.py (matplotlib) and
/// DIR/index.html. Everything is made in DIR.partial and renamed to DIR at the end.
/// The options of `wpg report`.
struct ReportArguments {
  ScenarioArguments scenario;
  RobotArguments robot;
  std::string out;  ///< the report's directory
};

int report(const ReportArguments& a) {
  namespace fs = std::filesystem;
  const std::string temporary = sim::stagingDirectoryFor(a.out);
  const std::string python = pythonForPlots();
  const std::string script = dataPath("tools/report/make_report.py");
  std::string output;
  if (runCommand(sim::shellQuoted(python) + " -c 'import matplotlib'", output) != 0) {
    throw wpg::InputError(
        "report: " + python +
        " cannot import matplotlib; set WPG_PYTHON to a Python with matplotlib (tools/setup fills .venv with it)");
  }
  const Inputs in = loadInputs(a.scenario, nullptr, &a.robot);
  if (in.replan) {
    throw UsageError{"report: " + a.scenario.scenario +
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
  return runs[0].summary.fall.fallen() || runs[1].summary.fall.fallen() ? kFell : 0;  // the report shows the fall
}

}  // namespace

Command addReportCommand(CLI::App& wpg) {
  auto a = std::make_shared<ReportArguments>();
  CLI::App* app = addCommand(wpg, "report",
                             "An HTML report of a scenario with the paper's figures, both collocation modes "
                             "(needs matplotlib: .venv, or WPG_PYTHON)");
  addScenarioArguments(*app, a->scenario);
  app->add_option("--out", a->out, "the report's directory (DIR/index.html, DIR/*.png, DIR/data/*.csv)")
      ->type_name("DIR")
      ->required();
  addRobotArguments(*app, a->robot);
  return {app, [a] { return report(*a); }, &a->scenario};
}

}  // namespace wpg::cli
