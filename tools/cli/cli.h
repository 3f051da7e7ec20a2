#pragma once
// Shared by the commands of the wpg command line (tools/cli/): arguments, the inputs they name,
// and the outputs several commands write.

#include <array>
#include <cmath>
#include <fstream>
#include <memory>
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

// Exit codes (README, `wpg --help`): 0 done, 1 the robot fell, then one per kind of error
// (planner/error.h), 130 interrupted.
constexpr int kFell = 1;
constexpr int kRunsFailed = 1;        ///< sweep: a run failed or is missing
constexpr int kBadInput = 2;          ///< wpg::InputError, UsageError
constexpr int kInternalError = 3;     ///< wpg::InternalError or any other std::exception
constexpr int kIoError = 4;           ///< wpg::IoError
constexpr int kSimulationFailed = 5;  ///< wpg::SimulationError
constexpr int kInterrupted = 130;
constexpr double kDegrees = 180.0 / M_PI;

/// Bad command-line input: printed with the usage, exit code 2.
struct UsageError {
  std::string message;
};

extern const char* const kUsage;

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

/// Every option of every command, parsed once; each command accepts only its own (allowOnly).
struct CommandArguments {
  std::string scenario;
  std::string robot = dataPath("models/lola/robot.yaml");
  std::string controller = dataPath("models/lola/controller.yaml");
  std::string sensors = "lola";  ///< ideal, lola (models/lola/sensors.yaml) or a wpg-sensors file
  std::string modelError;        ///< a wpg-model-error file (empty: the simulated robot is the nominal one)
  bool elasticJoints = true;     ///< --joints elastic (default) or rigid: which robot is simulated
  std::string csv;
  bool collocationGiven = false;
  planner::CollocationMode collocation = planner::CollocationMode::kQuintic;
  bool zmpEndsAsPlanned = false;  ///< --zmp-ends as-planned: Stage 4 without the boundary corrections
  /// --vertical limits (default: the exact kinematic limits) or stretched (the previous method's bound)
  planner::VerticalBounds vertical = planner::VerticalBounds::kLimits;
  double dt = 0.01;
  int horizon = -1;       ///< --horizon N (>= 2; -1: the scenario's)
  bool replan = false;    ///< --replan: the WPG online even when the scenario does not need it
  bool ablation = false;  ///< compare --ablation: the 2 x 2 x 2 table of the previous method's pieces
  int repeat = 1;
  std::string log;
  std::string summary;  ///< sim --summary FILE: the run's metrics as a CSV header and row
  double until = -1.0;
  // Rendering (sim, snapshot).
  std::string video, frames, out;
  double fps = 30.0;
  double time = -1.0;  ///< snapshot time [s]
  sim::RenderSettings render;
  bool renderOptionGiven = false;
  std::set<std::string> given;  ///< the options on the command line

  /// UsageError unless every given option is one `command` takes.
  void allowOnly(const char* command, const std::set<std::string>& allowed) const {
    for (const std::string& option : given) {
      if (!allowed.count(option))
        throw UsageError{std::string(command) + ": option " + option + " does not apply here"};
    }
  }
};

/// The render options (--fps, --width, ...), and a union of option sets.
extern const std::set<std::string> kRenderOptions;
std::set<std::string> with(std::set<std::string> a, const std::set<std::string>& b);

/// The options and the scenario of any command; UsageError for a bad one.
CommandArguments parseCommandArguments(const std::vector<std::string>& args);

/// The robot, the scenario and the planner options a command works on.
struct Inputs {
  planner::RobotParameters robot;
  planner::Scenario scenario;
  planner::PlannerOptions options;
  sim::ClosedLoopOptions loop;  ///< from the controller and the sensor files
  sim::ModelError modelError;   ///< from --model-error (no bodies: none)
  bool elasticJoints = true;    ///< from --joints
  bool replan = false;          ///< the WPG online (--replan, or the scenario needs it)
};

/// The simulated robot in the scenario's world, with the model error applied.
std::unique_ptr<sim::Simulation> simulationFor(const Inputs& in);

/// The robot and the scenario; the controller file too when the command runs the closed loop.
Inputs loadInputs(const CommandArguments& a, bool closedLoop = true);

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
/// Torso roll and pitch [rad] from the IMU quaternion.
inline Eigen::Vector2d rollPitch(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0))};
}

using sim::writeAtomically;

/// SimLog and the CSV files, one function each.
/// The Python interpreter with matplotlib: $WPG_PYTHON, else the project's .venv wpg was built with,
/// else python3 on PATH.
std::string pythonForPlots();
/// Runs a shell command in its own process group, returns its exit status and its combined
/// output. A stop (SIGINT, SIGTERM) ends the command and throws Interrupted; IoError when it
/// cannot be started.
int runCommand(const std::string& command, std::string& output);

int plan(const std::vector<std::string>& args);
int simulate(const std::vector<std::string>& args);
int snapshot(const std::vector<std::string>& args);
int compare(const std::vector<std::string>& args);
int report(const std::vector<std::string>& args);
int sweep(const std::vector<std::string>& args);

}  // namespace wpg::cli
