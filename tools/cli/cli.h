#pragma once
// Shared by the commands of the wpg command line (tools/cli/, one file per command): the option
// groups (options.cpp), the inputs they name, and the outputs several commands write.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <map>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "csv_files.h"
#include "wpg/config/yaml_config.h"
#include "wpg/planner/online_input.h"
#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/closed_loop.h"
#include "wpg/sim/output_files.h"
#include "wpg/sim/renderer.h"
#include "wpg/sim/video.h"

namespace wpg::cli {

// Exit codes (docs/cli.md, `wpg --help`): 0 done, 1 the robot fell, then one per kind of error
// (wpg/error.h), 130 interrupted.
constexpr int kFell = 1;
constexpr int kViolated = 6;          ///< the robot walked with violations; `plan`: the plan breaks its limits
constexpr int kRunsFailed = 1;        ///< sweep: a run failed or is missing
constexpr int kBadInput = 2;          ///< wpg::InputError, UsageError, a command line CLI11 refuses
constexpr int kInternalError = 3;     ///< wpg::InternalError or any other std::exception
constexpr int kIoError = 4;           ///< wpg::IoError
constexpr int kSimulationFailed = 5;  ///< wpg::SimulationError
constexpr int kInterrupted = 130;
constexpr double kDegrees = 180.0 / M_PI;
/// The exit code of a run's verdict: 0 walked, kFell, kViolated.
inline int exitCode(sim::Verdict v) {
  return v == sim::Verdict::kFell ? kFell : v == sim::Verdict::kViolated ? kViolated : 0;
}
/// The exit code of several runs: kFell if any fell, else kViolated if any violated, else 0.
inline int worstExitCode(int a, int b) { return a == kFell || b == kFell ? kFell : std::max(a, b); }
/// The exit codes as `wpg --help` and every `wpg COMMAND --help` list them.
extern const char* const kExitCodes;

/// A command line that parses but asks for something impossible (a missing --out, a time after
/// the run's end): printed with a pointer to the command's help, exit code 2.
struct UsageError {
  std::string message;
};

/// SIGINT or SIGTERM arrived: thrown from the closed loop's step callbacks (stopIfInterrupted),
/// so that the outputs' destructors remove what is half written; exit code 130.
struct Interrupted {};
/// Catches SIGINT and SIGTERM (they only set a flag) and ignores SIGPIPE and SIGXFSZ (a dead
/// ffmpeg, or a file beyond the size limit, is then a write error with a message, not a silent
/// death).
void installStopHandlers();
/// Throws Interrupted once a stop was requested.
void stopIfInterrupted();
bool stopRequested();

/// The project's data: models/, scenarios/, sweeps/ and the scripts of the report and the sweep
/// (tools/report, tools/sweep). For the wpg in the build tree, the source tree; for any other copy
/// (installed by cmake --install), <prefix>/share/wpg next to its <prefix>/bin, found from the
/// executable's own path, so that an installed wpg runs without the sources.
std::string dataDirectory();
inline std::string dataPath(const std::string& relative) { return dataDirectory() + "/" + relative; }

// The options, each declared once (options.cpp) in the group of the commands that share it.

/// <scenario.yaml> and --robot: every command but sweep.
struct ScenarioArguments {
  std::string scenario;
  std::string robot = dataPath("models/lola/robot.yaml");
};
void addScenarioArguments(CLI::App& command, ScenarioArguments& a);
/// --robot alone (check, which takes several scenarios).
void addRobotFileOption(CLI::App& command, std::string& robot);

/// How the planner plans: --collocation, --zmp-ends, --vertical, --horizon (plan, sim, snapshot).
struct PlannerArguments {
  std::optional<planner::CollocationMode> collocation;  ///< none: the scenario's
  bool zmpEndsAsPlanned = false;                        ///< Stage 4 without the boundary corrections
  planner::VerticalBounds vertical = planner::VerticalBounds::kLimits;
  int horizon = 0;  ///< steps per plan (0: the scenario's)
};
void addPlannerArguments(CLI::App& command, PlannerArguments& a);

/// The closed loop's robot: --controller, --sensors, --model-error, --joints (sim, snapshot,
/// compare, report).
struct RobotArguments {
  std::string controller = dataPath("models/lola/controller.yaml");
  std::string sensors = "lola";       ///< ideal, lola (models/lola/sensors.yaml) or a wpg-sensors file
  std::string modelError;             ///< a wpg-model-error file (empty: the nominal robot)
  bool elasticJoints = true;          ///< --joints elastic (default) or rigid
  std::optional<std::uint64_t> seed;  ///< --seed: the sensor noise's (default: the sensors file's)
};
void addRobotArguments(CLI::App& command, RobotArguments& a);
/// --replan (sim, snapshot).
void addReplanArgument(CLI::App& command, bool& replan);
/// --jobs N: closed-loop runs at a time, each on its own thread (default: one per core).
void addJobsOption(CLI::App& command, int& jobs);
/// Calls run(i) for every i in [0, n) on `threads` threads, then done(i) under one lock (for
/// printing); after the first exception it starts no further run, and rethrows it.
void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& run,
                 const std::function<void(std::size_t)>& done);

/// The render options (sim, snapshot): --fps, --width, --height, --camera, --quality, --overlays,
/// --offscreen, --gl.
struct RenderArguments {
  sim::RenderSettings render;
  double fps = 30.0;
  CLI::Option_group* group = nullptr;  ///< its options, to tell whether any was given
  bool given() const { return group && group->count_all() > 0; }
};
void addRenderArguments(CLI::App& command, RenderArguments& a);

/// A check for a number option: finite, > 0 (low = kPositive) or >= 0 (low = 0), at most `high`;
/// the error names the unit, e.g. "--dt: expected a number > 0 [s], got 'soon'".
inline constexpr double kPositive = 1e-300;
CLI::Validator number(double low, double high, const std::string& unit);
inline CLI::Validator positive(const std::string& unit) { return number(kPositive, HUGE_VAL, unit); }
inline CLI::Validator nonNegative(const std::string& unit) { return number(0.0, HUGE_VAL, unit); }

/// A command: its CLI11 subcommand and what runs it once the command line is parsed.
struct Command {
  CLI::App* app;
  std::function<int()> run;
  const ScenarioArguments* scenario = nullptr;  ///< named in the planner's errors (main.cpp)
};
/// A subcommand of `wpg` with its one-line description and the exit codes in its help.
CLI::App* addCommand(CLI::App& wpg, const std::string& name, const std::string& description);

Command addPlanCommand(CLI::App& wpg);
Command addSimCommand(CLI::App& wpg);
Command addSnapshotCommand(CLI::App& wpg);
Command addCompareCommand(CLI::App& wpg);
Command addReportCommand(CLI::App& wpg);
Command addSweepCommand(CLI::App& wpg);
Command addCheckCommand(CLI::App& wpg);
Command addStudyCommand(CLI::App& wpg);

/// The robot, the scenario and the planner options a command works on.
struct Inputs {
  planner::RobotParameters robot;
  planner::Scenario scenario;  ///< the scenario file's plan part
  sim::World world;            ///< ... and its world: the terrain as it is, the disturbances
  planner::PlannerOptions options;
  sim::ClosedLoopOptions loop;  ///< from the controller and the sensor files; expect: the bounds of options' mode
  std::map<planner::CollocationMode, sim::Expectations> expect;  ///< the scenario's bounds per mode
  sim::ModelError modelError;                                    ///< from --model-error (no bodies: none)
  bool elasticJoints = true;                                     ///< from --joints
  bool replan = false;  ///< the WPG online (--replan, or the scenario needs it)
};

/// The simulated robot in the scenario's world, with the model error applied.
std::unique_ptr<sim::Simulation> simulationFor(const Inputs& in);

/// The robot and the scenario, with the planner's choices if given; the controller, sensor and
/// model-error files too when the command runs the closed loop (`robot` given).
Inputs loadInputs(const ScenarioArguments& s, const PlannerArguments* planner, const RobotArguments* robot,
                  bool replan = false);

/// LOLA's nominal MJCF model, rigid joints (models/lola/lola.xml): what the controller believes.
inline std::string nominalModelPath() { return dataPath("models/lola/lola.xml"); }
/// The robot that is simulated: the nominal one, or with series-elastic leg joints
/// (models/lola/lola_elastic.xml).
inline std::string simulatedModelPath(bool elasticJoints) {
  return elasticJoints ? dataPath("models/lola/lola_elastic.xml") : nominalModelPath();
}
/// "quintic" or "cubic".
inline const char* modeName(planner::CollocationMode mode) {
  return mode == planner::CollocationMode::kQuintic ? "quintic" : "cubic";
}

double median(std::vector<double> v);

/// Runtime per stage as the paper's Sec. V lists it: 1, 2, 3.1, 3.2, 4.1, 4.2, 5 and the total.
inline constexpr const char* kStageNames[8] = {"1", "2", "3.1", "3.2", "4.1", "4.2", "5", "total"};
/// The paper's measurements [ms]: LOLA's i7-4770S, platform scenario, 20 steps, 17.6 s.
inline constexpr double kPaperStageTimesMs[8] = {0.251, 0.203, 0.027, 1.309, 1.245, 5.221, 0.214, 8.470};
/// The median over `runs` of each stage's time, in that order [ms].
std::array<double, 8> medianStageTimesMs(const std::vector<planner::StageTimes>& runs);

using sim::fallText;

using sim::writeAtomically;

/// The CSV files (csv_files.h), one function each.
/// The Python interpreter with matplotlib: $WPG_PYTHON, else the project's .venv wpg was built with,
/// else python3 on PATH.
std::string pythonForPlots();
/// Runs a shell command in its own process group, returns its exit status and its combined
/// output. A stop (SIGINT, SIGTERM) ends the command and throws Interrupted; IoError when it
/// cannot be started.
int runCommand(const std::string& command, std::string& output);

/// The GL backend rendering, and why (the --gl option, WPG_GL, or the default).
void printGlChoice(const sim::GlChoice& choice);

}  // namespace wpg::cli
