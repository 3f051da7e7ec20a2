// wpg: the command line of the walking-pattern testbed: plan, sim, snapshot, compare, report,
// sweep, each in its own file of tools/cli/ (plan.cpp, sim.cpp, ...) with its options declared
// there or in options.cpp (CLI11); `wpg --help` and `wpg COMMAND --help` are made from them.

#include <malloc.h>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "cli.h"
#include "wpg/controllers/robot_model.h"

namespace wpg::cli {

namespace {
volatile std::sig_atomic_t stopFlag = 0;
extern "C" void requestStop(int) { stopFlag = 1; }
}  // namespace

void installStopHandlers() {
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
}

bool stopRequested() { return stopFlag != 0; }

void stopIfInterrupted() {
  if (stopRequested()) throw Interrupted{};
}

}  // namespace wpg::cli

namespace {

/// Freed memory stays in the process (glibc: no trimming of the heap top).
void keepFreedMemory() {
  // A real-time process keeps its heap: what one plan frees, the next one reuses. With glibc's
  // default (trim the heap top above 128 KB), every plan gave its memory back to the kernel and
  // faulted it in again, which cost Stage 4.2 about 90 us (wpg plan --repeat showed 0.19 ms
  // against the benchmark's 0.10 ms).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

/// Runs a parsed command. The planner checks its own preconditions and does not know the files
/// its input came from: its errors (InvalidArgumentError, SingularSystemError) get the scenario's
/// and the robot's file in front.
int run(const wpg::cli::Command& command) {
  const auto inputs = [&command] { return command.scenario->scenario + " (robot " + command.scenario->robot + ")"; };
  try {
    return command.run();
  } catch (const wpg::InvalidArgumentError& e) {
    if (!command.scenario) throw;
    throw wpg::InputError(inputs() + ": " + e.what());
  } catch (const wpg::SingularSystemError& e) {
    if (!command.scenario) throw;
    throw wpg::InputError(inputs() + ": " + e.what());
  }
}

/// The command line: `wpg COMMAND ...`, one subcommand per command; exit codes in every help.
struct CommandLine {
  CLI::App wpg{
      "wpg: walking-pattern generation by quintic spline collocation (Tonneau et al.'s method on LOLA), "
      "closed-loop in MuJoCo",
      "wpg"};
  std::vector<wpg::cli::Command> commands;

  CommandLine() {
    using namespace wpg::cli;
    wpg.footer(kExitCodes);
    wpg.get_formatter()->label("Usage", "usage");
    wpg.require_subcommand(1);
    wpg.set_version_flag("--version", [] {
      return std::string("wpg ") + WPG_VERSION + " (MuJoCo " + mj_versionString() + ", built on " +
             wpg::controllers::mujocoVersionName(wpg::controllers::builtMujocoVersion()) + "), data in " +
             dataDirectory();
    });
    commands = {addPlanCommand(wpg),   addSimCommand(wpg),   addSnapshotCommand(wpg), addCompareCommand(wpg),
                addReportCommand(wpg), addSweepCommand(wpg), addCheckCommand(wpg),    addStudyCommand(wpg)};
  }
  const wpg::cli::Command& parsed() const {
    for (const wpg::cli::Command& c : commands) {
      if (c.app->parsed()) return c;
    }
    throw wpg::InternalError("no command parsed");
  }
};

/// MuJoCo's warnings go to standard error, not to stdout and a MUJOCO_LOG.TXT in the working
/// directory; the ones that end a run come back as a SimulationError.
extern "C" void mujocoWarning(const char* text) { std::fprintf(stderr, "wpg: MuJoCo: %s\n", text); }

}  // namespace

int main(int argc, char** argv) {
  using namespace wpg::cli;
  keepFreedMemory();
  mju_user_warning = mujocoWarning;
  CommandLine line;
  try {
    wpg::controllers::requireLoadedMujoco();
    // No option takes an empty value, and CLI11 2.1.2 can loop forever on one (e.g. `wpg sim
    // SCENARIO --time x --time "" --summary y`): refused before it parses.
    for (int i = 1; i < argc; ++i) {
      if (argv[i][0] == '\0') {
        std::fprintf(stderr, "wpg: argument %d is empty (\"\"): no option of wpg takes an empty value\n", i);
        return kBadInput;
      }
    }
    try {
      line.wpg.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version
      return line.wpg.exit(e);
    } catch (const CLI::ParseError& e) {
      std::fprintf(stderr, "wpg: %s\n(wpg --help, wpg COMMAND --help: the commands and their options)\n", e.what());
      return kBadInput;
    }
    installStopHandlers();  // from here on a stop removes what is half written (parsing stops as usual)
    return run(line.parsed());
  } catch (const Interrupted&) {
    std::fprintf(stderr, "wpg: interrupted; nothing half-written is left behind\n");
    return kInterrupted;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "wpg: %s\n(wpg COMMAND --help: its options)\n", e.message.c_str());
    return kBadInput;
  } catch (const wpg::InputError& e) {
    std::fprintf(stderr, "wpg: %s\n", e.what());
    return kBadInput;
  } catch (const wpg::IoError& e) {
    std::fprintf(stderr, "wpg: %s\n", e.what());
    return kIoError;
  } catch (const wpg::SimulationError& e) {
    std::fprintf(stderr, "wpg: simulation failed: %s\n", e.what());
    return kSimulationFailed;
  } catch (const std::exception& e) {  // a bug (InternalError, ...), or the system (out of memory)
    std::fprintf(stderr, "wpg: internal error: %s\n", e.what());
    return kInternalError;
  }
}
