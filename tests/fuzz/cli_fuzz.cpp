// Fuzzing `wpg` itself (issue 16): mutated input files (scenario, robot, controller, sensors,
// model error; mutator.h, fixed seeds) and random command lines, each run as its own `wpg`
// process with a time limit. Every run must end by exiting (no signal: no crash), within 60 s (no
// hang), with an exit code the command may give (plan: 0 or 2; sim: 0, 1 fell, 2, 5 when the
// physics of a valid but absurd robot fail, or 6 walked with violations, e.g. of a mutated
// expect: bound), a message that names the mutated file when it exits 2, and nothing left in the
// output directory (also its working directory) when it fails (a fall and violations are results,
// not failures: their outputs are written).
//
//   wpg_cli_fuzz WPG ROOT [RUNS_PER_FORMAT]

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "fuzz/mutator.h"

namespace fs = std::filesystem;

namespace {

using wpg::fuzz::readFile;

struct Outcome {
  bool exited = false;
  int code = -1;  ///< the exit code, or the signal
  bool timedOut = false;
  std::string output;
};

/// Runs `argv` in the directory `cwd` (relative outputs land there) with stdout and stderr into
/// `log`, killed after `limit`.
Outcome run(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log,
            std::chrono::seconds limit) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(125);
    std::FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (!out || ::dup2(STDOUT_FILENO, STDERR_FILENO) < 0) ::_exit(126);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  Outcome o;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      o.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  o.exited = WIFEXITED(status);
  o.code = o.exited ? WEXITSTATUS(status) : WTERMSIG(status);
  o.output = readFile(log);
  return o;
}

struct Fuzzer {
  std::string wpg, root, work;
  int failures = 0, runs = 0;
  std::vector<int> codes = std::vector<int>(256, 0);

  void fail(const std::string& what, const std::vector<std::string>& argv, const Outcome& o, const std::string& input) {
    if (++failures > 10) return;
    std::string line;
    for (const std::string& a : argv) line += a + " ";
    std::printf("FAIL %s\n  %s\n  output: %s\n  input:\n%s\n", what.c_str(), line.c_str(), o.output.c_str(),
                input.c_str());
  }

  /// One run: `argv` with `out` as its output directory (emptied first); `file` the mutated input.
  void check(const std::vector<std::string>& argv, const std::set<int>& allowed, const std::string& file,
             const std::string& input, const std::string& out) {
    fs::remove_all(out);
    fs::create_directories(out);
    const Outcome o = run(argv, out, work + "/log.txt", std::chrono::seconds(60));
    ++runs;
    if (o.timedOut) return fail("hang (killed after 60 s)", argv, o, input);
    if (!o.exited) return fail("killed by signal " + std::to_string(o.code), argv, o, input);
    ++codes[o.code];
    if (!allowed.count(o.code)) return fail("exit code " + std::to_string(o.code), argv, o, input);
    if (o.code == 2 && o.output.find("wpg: ") == std::string::npos)
      return fail("exit 2 without a message", argv, o, input);
    if (o.code == 2 && !file.empty() && o.output.find("wpg: " + file) == std::string::npos) {
      return fail("the message does not name the file first", argv, o, input);
    }
    const bool result = o.code == 0 || o.code == 1 || o.code == 6;  // walked, fell, walked with violations
    if (!result && !fs::is_empty(out)) return fail("output left after a failure", argv, o, input);
  }

  /// `runs` mutants of `original`, each written to a file and given to wpg as `argv` makes it.
  void mutants(const std::string& original, int count, std::uint32_t seed, const std::set<int>& allowed,
               const std::function<std::vector<std::string>(const std::string& file, const std::string& out)>& argv) {
    wpg::fuzz::YamlMutator mutator(seed);
    const std::string text = readFile(original);
    for (int i = 0; i < count; ++i) {
      const std::string input = mutator.mutate(text);
      const std::string file = work + "/fuzzed.yaml", out = work + "/out";
      std::ofstream(file) << input;
      check(argv(file, out), allowed, file, input, out);
    }
  }

  /// Random command lines for plan and sim: options, each with a value that fits or not.
  void commandLines(int count, std::uint32_t seed) {
    std::mt19937 random(seed);
    const auto pick = [&](const std::vector<std::string>& v) {
      return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(random)];
    };
    const std::vector<std::string> options = {"--collocation",
                                              "--zmp-ends",
                                              "--vertical",
                                              "--horizon",
                                              "--csv",
                                              "--dt",
                                              "--repeat",
                                              "--robot",
                                              "--controller",
                                              "--sensors",
                                              "--joints",
                                              "--replan",
                                              "--log",
                                              "--summary",
                                              "--until",
                                              "--model-error",
                                              "--video",
                                              "--fps",
                                              "--width",
                                              "--camera",
                                              "--overlays",
                                              "--quality",
                                              "--ablation",
                                              "--help",
                                              "--time",
                                              "--out",
                                              "--shard",
                                              "-x",
                                              "",
                                              "--"};
    const std::vector<std::string> values = {"quintic",
                                             "cubic",
                                             "corrected",
                                             "as-planned",
                                             "limits",
                                             "stretched",
                                             "3",
                                             "0",
                                             "-1",
                                             "1e9",
                                             "nan",
                                             "0.05",
                                             "ideal",
                                             "lola",
                                             "elastic",
                                             "rigid",
                                             "x",
                                             "",
                                             "1/2",
                                             "side",
                                             "none",
                                             "good",
                                             work + "/out/a.csv",
                                             work + "/out",
                                             "/nonexistent/x.csv"};
    const std::string flat = root + "/scenarios/flat_10_steps.yaml";
    for (int i = 0; i < count; ++i) {
      const bool plan = random() % 2 == 0;
      std::vector<std::string> argv = {wpg, plan ? "plan" : "sim", flat};
      if (!plan) argv.insert(argv.end(), {"--until", "0.05"});
      const int n = 1 + static_cast<int>(random() % 4);
      for (int k = 0; k < n; ++k) {
        argv.push_back(pick(options));
        if (random() % 4 != 0) argv.push_back(pick(values));
      }
      if (argv.back() == "--until") argv.push_back("0.05");
      // A valid sim command line that renders could run long; --video and --until stay short.
      check(argv, {0, 1, 2, 6}, "", "", work + "/out");
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: wpg_cli_fuzz WPG ROOT [RUNS_PER_FORMAT]\n");
    return 2;
  }
  Fuzzer f;
  f.wpg = argv[1];
  f.root = argv[2];
  const int n = argc > 3 ? std::atoi(argv[3]) : 60;
  f.work = fs::temp_directory_path() / ("wpg_cli_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(f.work);
  const std::string flat = f.root + "/scenarios/flat_10_steps.yaml";
  const std::string models = f.root + "/models/lola/";
  const std::vector<std::string> sim = {"sim", flat, "--until", "0.05"};
  f.mutants(flat, 2 * n, 1, {0, 2}, [&](const std::string& file, const std::string& out) {
    return std::vector<std::string>{f.wpg, "plan", file, "--csv", out + "/plan.csv"};
  });
  f.mutants(f.root + "/scenarios/push_recovery.yaml", n, 2, {0, 1, 2, 5, 6},
            [&](const std::string& file, const std::string& out) {
              return std::vector<std::string>{f.wpg, "sim", file, "--until", "0.05", "--summary", out + "/s.csv"};
            });
  f.mutants(models + "robot.yaml", n, 3, {0, 2}, [&](const std::string& file, const std::string& out) {
    return std::vector<std::string>{f.wpg, "plan", flat, "--robot", file, "--csv", out + "/plan.csv"};
  });
  for (const auto& [option, file, seed] :
       std::vector<std::tuple<std::string, std::string, int>>{{"--controller", "controller.yaml", 4},
                                                              {"--sensors", "sensors.yaml", 5},
                                                              {"--model-error", "model_errors/heavy_torso.yaml", 6}}) {
    f.mutants(models + file, n, seed, {0, 1, 2, 5, 6},
              [&, option = option](const std::string& path, const std::string& out) {
                return std::vector<std::string>{f.wpg,  "sim", flat,        "--until",     "0.05",
                                                option, path,  "--summary", out + "/s.csv"};
              });
  }
  f.commandLines(3 * n, 7);
  fs::remove_all(f.work);
  std::printf("%d runs of wpg, %d failure(s); exit codes:", f.runs, f.failures);
  for (int c = 0; c < 256; ++c) {
    if (f.codes[c]) std::printf(" %d x%d", c, f.codes[c]);
  }
  std::printf("\n");
  return f.failures == 0 ? 0 : 1;
}
