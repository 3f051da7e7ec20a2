// wpg: the command line of the walking-pattern testbed: plan, sim, snapshot, compare, report.
// Each command is in its own file of tools/cli/; `wpg --help` prints the usage.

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

const char* const kUsage =
    "usage: wpg plan <scenario.yaml> [--collocation quintic|cubic] [--zmp-ends corrected|as-planned]\n"
    "                [--vertical limits|stretched] [--horizon N] [--csv FILE] [--dt S] [--repeat N]\n"
    "                [--robot FILE]\n"
    "       wpg sim <scenario.yaml> [--collocation quintic|cubic] [--zmp-ends ...] [--vertical ...]\n"
    "                [--replan] [--horizon N] [--log FILE] [--summary FILE] [--until S]\n"
    "                [--robot FILE]\n"
    "                [--controller FILE] [--sensors ideal|lola|FILE] [--model-error FILE]\n"
    "                [--joints elastic|rigid]\n"
    "                [--video FILE.mp4] [--frames DIR] [render options]\n"
    "       wpg snapshot <scenario.yaml> --time S --out FILE.png [--collocation ...] [render options]\n"
    "       wpg compare <scenario.yaml> [--ablation] [--robot FILE] [--controller FILE] [--sensors ...]\n"
    "       wpg report <scenario.yaml> --out DIR [--robot FILE] [--controller FILE] [--sensors ...]\n"
    "       wpg sweep <sweep.yaml> --out DIR [--jobs N] [--shard i/K | --slurm [--tasks K]]\n"
    "       wpg sweep --collect DIR\n"
    "  --collocation  Stage 4 method (default: the scenario's, else quintic)\n"
    "  --zmp-ends E   (plan, sim) corrected (default: Stage 4 moves the ZMP near the ends so that the\n"
    "                 plan is consistent with its model, and refines its knots) or as-planned (the\n"
    "                 paper: Stage 2's ZMP as it is)\n"
    "  --vertical V   (plan, sim) Stage 3.2's bounds: limits (default: the exact knee, ankle and hip\n"
    "                 limits) or stretched (the previous method: below the fully stretched knee only)\n"
    "  --replan       (sim, snapshot) the WPG online, replanning at every step's start and every\n"
    "                 0.6 s (controller.yaml: replanning), even when the scenario needs none; a\n"
    "                 scenario with events, a command or a horizon always replans\n"
    "  --horizon N    (plan, sim, snapshot) a receding horizon: every plan holds N >= 2 steps and\n"
    "                 ends standing (the previous method: 2); plan: the first of them\n"
    "  --ablation     (compare) the previous method's pieces one by one: collocation x vertical\n"
    "                 bound x horizon (2 steps or the whole walk), eight closed-loop runs\n"
    "  --csv FILE     write the trajectories sampled every --dt seconds (default 0.01 s)\n"
    "  --repeat N     plan N times, report the median time of each stage (default 1)\n"
    "  --robot FILE   robot parameters (default: models/lola/robot.yaml of this project)\n"
    "  --controller FILE  (sim, snapshot, compare, report) gains and limits of the SIK layer\n"
    "                 (default: models/lola/controller.yaml of this project)\n"
    "  --sensors S    (sim, snapshot, compare, report) what the controller reads: lola (default,\n"
    "                 models/lola/sensors.yaml: noise, bias, quantisation, filter, delay), ideal\n"
    "                 (none of them) or a wpg-sensors file\n"
    "  --model-error FILE  (sim, snapshot, compare, report) a wpg-model-error file: the simulated\n"
    "                 robot's bodies differ from the nominal model (mass scale, CoM offset); the\n"
    "                 planner and the controller keep the nominal one; joint_stiffness_scale\n"
    "                 scales the springs of the elastic joints\n"
    "  --joints J     (sim, snapshot, compare, report) elastic (default: series-elastic leg joints,\n"
    "                 models/lola/lola_elastic.xml) or rigid (models/lola/lola.xml); the\n"
    "                 controller's model is always the rigid, nominal one\n"
    "  --log FILE     (sim) write every control step as CSV\n"
    "  --summary FILE (sim) write the run's metrics as CSV (a header and one row)\n"
    "  --until S      (sim) stop at plan time S seconds\n"
    "  --video FILE   (sim) render the run headless (EGL or OSMesa) into an H.264 MP4 (needs ffmpeg)\n"
    "  --frames DIR   (sim) render the run into DIR/frame_000000.png, ... (DIR new or empty)\n"
    "  --time S, --out FILE.png  (snapshot) render the closed loop at plan time S into a PNG\n"
    "  --out DIR      (report) HTML report with the paper's figures (needs matplotlib: .venv, or WPG_PYTHON)\n"
    "  --jobs N       (sweep) runs at a time, one wpg sim process each (default: all cores)\n"
    "  --shard i/K    (sweep) only the runs i, i + K, ...; --collect DIR merges them into results.csv\n"
    "  --slurm        (sweep) submit as a Slurm job array (sbatch), task i running shard i/K; DIR\n"
    "                 on a shared file system; --tasks K (default: one task per run)\n"
    "render options:\n"
    "  --fps F        frames per second of --video / --frames (default 30)\n"
    "  --width W --height H  frame size in pixels (default 1280 x 720)\n"
    "  --camera C     track (follows the robot, default), side, front or iso\n"
    "  --quality Q    fast (no shadows, no multisampling; default) or good (shadows, 4x MSAA)\n"
    "  --overlays L   comma list of footholds,zmp_path,zmp,measured_zmp,com,support,text\n"
    "                 (default: all; none: no overlays)\n"
    "  --offscreen WxH  off-screen buffer size when the frame exceeds the model's\n"
    "  --gl B         headless GL backend: egl or osmesa (default: $WPG_GL, else EGL where it\n"
    "                 works, else OSMesa; the choice is printed)\n"
    "  --version      the version of wpg and of MuJoCo; wpg COMMAND --help: this text\n"
    "exit codes: 0 done; 1 the robot fell (sim, snapshot, compare) or runs failed (sweep);\n"
    "2 bad input (a message names the file, field and problem); 3 internal error (a bug);\n"
    "4 I/O failed (disk full, directory gone, ffmpeg or python died); 5 the simulation failed\n"
    "(MuJoCo met a bad number); 130 interrupted (SIGINT, SIGTERM). Nothing half-written is left.\n";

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

/// Runs a command on a scenario. The planner checks its own preconditions and does not know the
/// files its input came from: its errors (InvalidArgumentError, SingularSystemError) get the
/// scenario's and the robot's file in front.
int onScenario(int (*command)(const std::vector<std::string>&), const std::vector<std::string>& args) {
  const auto inputs = [&args] {
    const wpg::cli::CommandArguments a = wpg::cli::parseCommandArguments(args);
    return a.scenario + " (robot " + a.robot + ")";
  };
  try {
    return command(args);
  } catch (const wpg::InvalidArgumentError& e) {
    throw wpg::InputError(inputs() + ": " + e.what());
  } catch (const wpg::SingularSystemError& e) {
    throw wpg::InputError(inputs() + ": " + e.what());
  }
}

/// MuJoCo's warnings go to standard error, not to stdout and a MUJOCO_LOG.TXT in the working
/// directory; the ones that end a run come back as a SimulationError.
extern "C" void mujocoWarning(const char* text) { std::fprintf(stderr, "wpg: MuJoCo: %s\n", text); }

}  // namespace

int main(int argc, char** argv) {
  using namespace wpg::cli;
  const std::vector<std::string> args(argv + 1, argv + argc);
  installStopHandlers();
  keepFreedMemory();
  mju_user_warning = mujocoWarning;
  try {
    wpg::controllers::requireLoadedMujoco();
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::fputs(kUsage, args.empty() ? stderr : stdout);
      return args.empty() ? kBadInput : 0;
    }
    if (args[0] == "--version") {
      std::printf("wpg %s (MuJoCo %s, built on %s), data in %s\n", WPG_VERSION, mj_versionString(),
                  wpg::controllers::mujocoVersionName(wpg::controllers::builtMujocoVersion()).c_str(),
                  dataDirectory().c_str());
      return 0;
    }
    const std::set<std::string> commands = {"plan", "sim", "compare", "snapshot", "report", "sweep"};
    if (commands.count(args[0]) &&
        std::any_of(args.begin() + 1, args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; })) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "plan") return onScenario(plan, rest);
    if (args[0] == "sim") return onScenario(simulate, rest);
    if (args[0] == "compare") return onScenario(compare, rest);
    if (args[0] == "snapshot") return onScenario(snapshot, rest);
    if (args[0] == "report") return onScenario(report, rest);
    if (args[0] == "sweep") return sweep(rest);
    throw UsageError{"unknown command '" + args[0] + "'"};
  } catch (const Interrupted&) {
    std::fprintf(stderr, "wpg: interrupted; nothing half-written is left behind\n");
    return kInterrupted;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "wpg: %s\n%s", e.message.c_str(), kUsage);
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
