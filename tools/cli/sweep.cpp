// wpg sweep: many closed-loop runs of one scenario over axes of values (config/sweep.h), one
// `wpg sim` process per run, on all cores; resumable; results.csv and a survival summary.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "wpg/config/sweep.h"
#include "wpg/planner/methods.h"

namespace wpg::cli {
namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The options of `wpg sweep`.
struct SweepArguments {
  std::string sweep, out, collect;
  int jobs = 0;  // 0: all cores
  std::size_t shard = 0, shards = 1;
  bool slurm = false;
  std::size_t tasks = 0;  // --tasks K with --slurm (0: one per run)
};

/// "i/K" with 0 <= i < K: the shard's number and the number of shards.
std::pair<std::size_t, std::size_t> parseShard(const std::string& text) {
  unsigned long i = 0, k = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> k) || slash != '/' || k < 1 || i >= k || !in.eof()) {
    throw CLI::ValidationError("--shard", "expected i/K with 0 <= i < K, got '" + text + "'");
  }
  return {i, k};
}

std::string runDirectory(const std::string& out, std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "runs/%06zu", i);
  return (fs::path(out) / name).string();
}

/// The wpg sim options of a collocation or method axis's value (planner/methods.h).
std::vector<std::string> methodArguments(const config::SweepAxis& a, const std::string& value) {
  if (!a.method) return {"--collocation", value};
  const planner::Method& m = *planner::findMethod(value);  // checked when the sweep was loaded
  std::vector<std::string> args = {
      "--collocation", modeName(m.collocation),
      "--vertical",    m.vertical == planner::VerticalBounds::kLimits ? "limits" : "stretched",
      "--zmp-ends",    m.zmpAsPlanned ? "as-planned" : "corrected"};
  if (m.horizon > 0) args.insert(args.end(), {"--horizon", std::to_string(m.horizon)});
  return args;
}

/// `a` as one word of a POSIX shell: as it is if it holds only characters the shell takes literally.
std::string shellWord(const std::string& a) {
  const bool literal = !a.empty() && a.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=./:,@%") == std::string::npos;
  return literal ? a : sim::shellQuoted(a);
}

/// The files of run i (the axes' values set in copies of the sweep's files) and its wpg sim arguments,
/// also written to dir/command.txt as the command that repeats the run.
std::vector<std::string> prepareRun(const config::Sweep& s, std::size_t i, const std::string& dir) {
  fs::create_directories(dir);
  const std::vector<std::string> point = s.point(i);
  std::map<std::string, std::string> files = {{"scenario", s.scenario}};
  if (!s.controller.empty()) files["controller"] = s.controller;
  if (!s.modelError.empty()) files["model_error"] = s.modelError;
  if (!s.sensors.empty() && s.sensors != "lola" && s.sensors != "ideal") files["sensors"] = s.sensors;
  std::map<std::string, std::string> text;
  for (const config::SweepAxis& a : s.axes) {
    if (!a.file.empty() && !files.count(a.file)) {  // an axis on a default file: the project's own
      files[a.file] =
          dataPath(std::string("models/lola/") + (a.file == "controller" ? "controller.yaml" : "sensors.yaml"));
    }
  }
  for (const auto& [kind, path] : files) text[kind] = readText(path);
  std::vector<std::string> planner;  // the collocation, or a method's planner options
  for (std::size_t k = 0; k < s.axes.size(); ++k) {
    const config::SweepAxis& a = s.axes[k];
    if (a.file.empty()) {
      planner = methodArguments(a, point[k]);
    } else {
      for (std::size_t p = 0; p < a.paths.size(); ++p) {
        text[a.file] = config::withValue(text[a.file], a.paths[p], a.valueFor(p, point[k]), files[a.file]);
      }
    }
  }
  std::vector<std::string> args = {"sim"};
  for (const auto& [kind, body] : text) {
    const std::string path = (fs::path(dir) / (kind + ".yaml")).string();
    writeAtomically(path, [&](std::ostream& o) { o << body; });
    if (kind == "scenario") {
      args.insert(args.begin() + 1, path);
    } else {
      args.insert(args.end(), {kind == "model_error" ? "--model-error" : "--" + kind, path});
    }
  }
  if (s.sensors == "ideal" || s.sensors == "lola") args.insert(args.end(), {"--sensors", s.sensors});
  args.insert(args.end(), planner.begin(), planner.end());
  args.insert(args.end(), {"--joints", s.joints, "--summary", (fs::path(dir) / "summary.csv").string()});
  if (s.until >= 0.0) args.insert(args.end(), {"--until", std::to_string(s.until)});
  writeAtomically((fs::path(dir) / "command.txt").string(), [&](std::ostream& o) {
    o << "wpg";
    for (const std::string& a : args) o << ' ' << shellWord(a);
    o << '\n';
  });
  return args;
}

/// Starts `wpg` with `args`, its output to dir/log.txt. Returns the child's pid.
pid_t launch(const std::vector<std::string>& args, const std::string& dir) {
  const std::string log = (fs::path(dir) / "log.txt").string();
  const pid_t pid = ::fork();
  if (pid < 0) throw wpg::IoError("sweep: fork failed");
  if (pid == 0) {
    std::FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (!out || ::dup2(::fileno(stdout), 2) < 0) ::_exit(127);
    std::vector<char*> argv;
    std::string self = "/proc/self/exe";
    argv.push_back(self.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv("/proc/self/exe", argv.data());
    ::_exit(127);
  }
  return pid;
}

/// The value in column `name` of a summary.csv (a header and one row; no commas in values).
std::string summaryValue(const std::string& summary, const std::string& name) {
  std::istringstream in(summary);
  std::string header, row, cell;
  std::getline(in, header), std::getline(in, row);
  std::istringstream names(header), values(row);
  while (std::getline(names, cell, ',')) {
    std::string value;
    std::getline(values, value, ',');
    if (cell == name) return value;
  }
  return "";
}

/// A run's status from its directory: done (summary.csv; "ok", "violated" (walked with
/// violations) or "fell"), "failed ..." (status file), or "" (not run).
std::string statusOf(const std::string& dir) {
  const std::string summary = readText((fs::path(dir) / "summary.csv").string());
  if (!summary.empty()) {
    const std::string verdict = summaryValue(summary, "verdict");
    return verdict == "fell" ? "fell" : verdict == "violated" ? "violated" : "ok";
  }
  const std::string status = readText((fs::path(dir) / "status").string());
  return status;
}

std::string clock(double seconds) {
  char text[32];
  const long s = static_cast<long>(seconds + 0.5);
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

/// A finished run's verdict from its exit status and its directory: "" (stopped, to be redone),
/// "failed" (written to dir/status), "fell", "violated" or "ok".
std::string verdict(int status, const std::string& dir) {
  const bool normal = WIFEXITED(status) &&
                      (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == kFell || WEXITSTATUS(status) == kViolated);
  if (normal && !statusOf(dir).empty()) return statusOf(dir);
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)) return "";  // stopped
  if (WIFEXITED(status) && WEXITSTATUS(status) == 130) return "";                                     // interrupted
  std::ostringstream why;
  why << "failed ("
      << (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                            : "signal " + std::to_string(WTERMSIG(status)))
      << ", see log.txt)";
  writeAtomically((fs::path(dir) / "status").string(), [&](std::ostream& o) { o << why.str(); });
  return "failed";
}

/// The sweep's own cost: the time its jobs' slots were not running a run, per run.
void printOverhead(std::size_t ran, int jobs, double elapsed, double inRuns) {
  if (ran == 0) return;
  const double slots = static_cast<double>(std::min<std::size_t>(static_cast<std::size_t>(jobs), ran)) * elapsed;
  const double perRun = std::max(0.0, slots - inRuns) / static_cast<double>(ran);
  std::printf("sweep             %zu runs of %.2f s each (mean), %.1f ms per run outside them: %.1f %%\n", ran,
              inRuns / static_cast<double>(ran), perRun * 1e3, 100.0 * perRun * static_cast<double>(ran) / inRuns);
}

/// Runs `todo` with `jobs` processes at a time; progress after every run. Interrupted: the
/// children are stopped, their runs left undone (a later sweep redoes them).
void runAll(const config::Sweep& s, const std::string& out, const std::vector<std::size_t>& todo, int jobs,
            std::size_t total, std::size_t already) {
  using Clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;  // run, started
  double inRuns = 0.0;                                                 // the runs' own wall-clock time, summed [s]
  std::size_t next = 0, done = already, fell = 0, violated = 0, failed = 0;
  const auto start = Clock::now();
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  try {
    while (next < todo.size() || !running.empty()) {
      stopIfInterrupted();
      while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
        const std::size_t i = todo[next++];
        const Clock::time_point t0 = Clock::now();  // the run's own time includes writing its files
        running[launch(prepareRun(s, i, runDirectory(out, i)), runDirectory(out, i))] = {i, t0};
      }
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid <= 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const auto [i, t0] = running.at(pid);
      running.erase(pid);
      inRuns += seconds(Clock::now() - t0);
      const std::string result = verdict(status, runDirectory(out, i));
      if (result.empty()) continue;
      failed += result == "failed";
      fell += result == "fell";
      violated += result == "violated";
      ++done;
      const double elapsed = seconds(Clock::now() - start);
      const std::size_t ran = done - already;
      const double eta = ran > 0 ? elapsed / static_cast<double>(ran) * static_cast<double>(total - done) : 0.0;
      std::printf(
          "sweep             %zu/%zu runs done (%zu fell, %zu walked with violations, %zu failed), %s elapsed, ETA "
          "%s\n",
          done, total, fell, violated, failed, clock(elapsed).c_str(), clock(eta).c_str());
      std::fflush(stdout);
    }
  } catch (...) {
    for (const auto& [pid, run] : running) ::kill(pid, SIGTERM);
    for (const auto& [pid, run] : running) ::waitpid(pid, nullptr, 0);
    throw;
  }
  printOverhead(done - already, jobs, seconds(Clock::now() - start), inRuns);
}

/// DIR/survival.png and DIR/fall_map.png from results.csv (tools/sweep/plots.py, matplotlib).
void plot(const config::Sweep& s, const std::string& out, std::size_t modeAxis) {
  if (s.axes.size() - (modeAxis < s.axes.size()) == 0) {
    std::printf("plots             none (no axis but the collocation to plot over)\n");
    return;
  }
  std::string command = sim::shellQuoted(pythonForPlots()) + " " + sim::shellQuoted(dataPath("tools/sweep/plots.py")) +
                        " " + sim::shellQuoted(out) + " " +
                        (modeAxis < s.axes.size() ? sim::shellQuoted(s.axes[modeAxis].name) : "-");
  for (std::size_t k = 0; k < s.axes.size(); ++k) {
    if (k != modeAxis) command += " " + sim::shellQuoted(s.axes[k].name);
  }
  std::string output;
  if (runCommand(command, output) != 0) throw wpg::IoError("sweep: making the plots failed:\n" + output);
  std::printf("plots             %s/survival.png%s\n", out.c_str(),
              s.axes.size() - (modeAxis < s.axes.size()) >= 2 ? (", " + out + "/fall_map.png").c_str() : "");
}

/// A numeric axis's margin for one mode: from the value nearest zero outwards on each side, the
/// last value up to which every run survived ("largest survived push forward and backward").
void printMargin(const config::SweepAxis& a, const std::string& mode,
                 const std::map<std::string, std::pair<int, int>>& cells) {
  std::vector<std::pair<double, bool>> points;  // value, all its runs survived
  for (const auto& [text, count] : cells) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') return;  // not numeric
    points.emplace_back(v, count.first == count.second);
  }
  std::sort(points.begin(), points.end());
  std::size_t origin = 0;  // the value nearest zero
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (std::abs(points[k].first) < std::abs(points[origin].first)) origin = k;
  }
  if (!points[origin].second) {
    std::printf("margin            %s, %s: a fall already at %g\n", a.name.c_str(), mode.c_str(), points[origin].first);
    return;
  }
  std::size_t lo = origin, hi = origin;
  while (lo > 0 && points[lo - 1].second) --lo;
  while (hi + 1 < points.size() && points[hi + 1].second) ++hi;
  auto side = [&](std::size_t last, bool up) {
    const bool edge = up ? last + 1 == points.size() : last == 0;
    char text[96];
    if (edge) {
      std::snprintf(text, sizeof text, "%s %g (the sweep's end)", up ? ">=" : "<=", points[last].first);
    } else {
      std::snprintf(text, sizeof text, "%g (a fall at %g)", points[last].first, points[up ? last + 1 : last - 1].first);
    }
    return std::string(text);
  };
  std::printf("margin            %s, %s: survived from %s to %s\n", a.name.c_str(), mode.c_str(),
              side(lo, false).c_str(), side(hi, true).c_str());
}

/// DIR/results.csv from every run's directory, and the survival per axis value (per collocation mode).
int collect(const config::Sweep& s, const std::string& out) {
  std::vector<SweepResultRow> rows;
  std::size_t missing = 0, failed = 0;
  // survival[axis][mode][value] = (survived, runs)
  std::map<std::string, std::map<std::string, std::map<std::string, std::pair<int, int>>>> survival;
  std::size_t modeAxis = s.axes.size();
  for (std::size_t k = 0; k < s.axes.size(); ++k) {
    if (s.axes[k].file.empty()) modeAxis = k;
  }
  for (std::size_t i = 0; i < s.runs(); ++i) {
    const std::string dir = runDirectory(out, i);
    const std::vector<std::string> point = s.point(i);
    const std::string status = statusOf(dir);
    if (status == "ok" || status == "violated" || status == "fell") {
      const std::string summary = readText((fs::path(dir) / "summary.csv").string());
      std::string row = summary.substr(summary.find('\n') + 1);
      while (!row.empty() && row.back() == '\n') row.pop_back();
      rows.push_back({i, point, status, row});
      const std::string mode = modeAxis < point.size() ? point[modeAxis] : "all";
      for (std::size_t k = 0; k < s.axes.size(); ++k) {
        if (k == modeAxis) continue;
        auto& cell = survival[s.axes[k].name][mode][point[k]];
        cell.first += status != "fell";  // survived: no fall
        cell.second += 1;
      }
    } else {
      rows.push_back({i, point, status.empty() ? "missing" : "failed", ""});
      ++(status.empty() ? missing : failed);
    }
  }
  std::vector<std::string> axes;
  for (const config::SweepAxis& a : s.axes) axes.push_back(a.name);
  writeSweepResultsCsv((fs::path(out) / "results.csv").string(), axes, rows);
  std::printf("results           %s/results.csv (%zu runs, %zu failed, %zu not run)\n", out.c_str(), s.runs(), failed,
              missing);
  plot(s, out, modeAxis);
  for (const config::SweepAxis& a : s.axes) {
    if (!survival.count(a.name)) continue;
    for (const auto& [mode, cells] : survival[a.name]) {
      std::printf("survived          %s, %s:", a.name.c_str(), mode.c_str());
      for (const std::string& v : a.values) {
        const auto it = cells.find(v);
        if (it != cells.end()) std::printf("  %s %d/%d", v.c_str(), it->second.first, it->second.second);
      }
      std::printf("\n");
      printMargin(a, mode, cells);
    }
  }
  return missing > 0 || failed > 0 ? kRunsFailed : 0;
}

/// DIR holds this sweep: a new DIR gets DIR/sweep.yaml, the sweep with its files' paths made
/// absolute (what --collect and the Slurm tasks load); an existing DIR must hold the same.
void claimDirectory(const config::Sweep& s, const std::string& sweepPath, const std::string& out) {
  std::string absolute = config::withValue(readText(sweepPath), "scenario", s.scenario, sweepPath);
  if (!s.controller.empty()) absolute = config::withValue(absolute, "controller", s.controller, sweepPath);
  if (!s.modelError.empty()) absolute = config::withValue(absolute, "model_error", s.modelError, sweepPath);
  if (!s.sensors.empty()) absolute = config::withValue(absolute, "sensors", s.sensors, sweepPath);
  fs::create_directories(out);
  const std::string copy = (fs::path(out) / "sweep.yaml").string();
  if (fs::exists(copy)) {
    if (readText(copy) != absolute) {
      throw UsageError{"sweep: " + out + " holds another sweep (its sweep.yaml differs); choose another --out"};
    }
    return;
  }
  writeAtomically(copy, [&](std::ostream& o) { o << absolute; });
}

/// Submits the sweep to Slurm as a job array of `tasks` tasks (default: one per run, at most
/// 1000), task i running `wpg sweep DIR/sweep.yaml --out DIR --shard i/tasks --jobs 1`; DIR must be
/// on a file system the nodes share.
int submit(const config::Sweep& s, const std::string& out, std::size_t tasks) {
  const std::string sbatch = sim::findOnPath("sbatch");
  if (sbatch.empty()) throw wpg::InputError("sweep --slurm: no sbatch on PATH (tools/setup --cluster installs Slurm)");
  const std::size_t k = tasks > 0 ? tasks : std::min<std::size_t>(s.runs(), 1000);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string dir = fs::absolute(out).string();
  fs::create_directories(fs::path(dir) / "slurm");
  const std::string task = sim::shellQuoted(self) + " sweep " + sim::shellQuoted(dir + "/sweep.yaml") + " --out " +
                           sim::shellQuoted(dir) + " --shard \"$SLURM_ARRAY_TASK_ID/" + std::to_string(k) +
                           "\" --jobs 1";
  const std::string command = sim::shellQuoted(sbatch) + " --parsable --job-name " + sim::shellQuoted("wpg-" + s.name) +
                              " --array=0-" + std::to_string(k - 1) + " --cpus-per-task=1 -o " +
                              sim::shellQuoted(dir + "/slurm/task_%a.txt") + " --wrap " + sim::shellQuoted(task);
  std::string output;
  if (runCommand(command, output) != 0) throw wpg::IoError("sweep --slurm: sbatch failed:\n" + output);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  std::printf(
      "sweep             %s: %zu runs in %zu Slurm tasks, job %s; when it is done:\n"
      "                  wpg sweep --collect %s\n",
      s.name.c_str(), s.runs(), k, output.c_str(), dir.c_str());
  return 0;
}

}  // namespace

int sweep(const SweepArguments& a) {
  if (a.collect.empty() == a.sweep.empty()) throw UsageError{"sweep: expected SWEEP.yaml --out DIR, or --collect DIR"};
  if (!a.sweep.empty() && a.out.empty()) throw UsageError{"sweep: --out DIR is required"};
  const std::string out = a.collect.empty() ? a.out : a.collect;
  if (!a.collect.empty()) {
    const std::string copy = (fs::path(out) / "sweep.yaml").string();
    if (!fs::exists(copy)) throw UsageError{"sweep --collect: " + out + " holds no sweep (no sweep.yaml)"};
    return collect(config::loadSweep(copy), out);
  }
  const config::Sweep s = config::loadSweep(a.sweep);
  claimDirectory(s, a.sweep, out);
  if (a.slurm) return submit(s, out, a.tasks);
  std::vector<std::size_t> todo;
  std::size_t mine = 0;
  for (std::size_t i = a.shard; i < s.runs(); i += a.shards) {
    ++mine;
    if (statusOf(runDirectory(out, i)).empty()) todo.push_back(i);
  }
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("sweep             %s: %zu runs%s, %zu to do, %d at a time\n", s.name.c_str(), mine,
              a.shards > 1 ? (" (shard " + std::to_string(a.shard) + "/" + std::to_string(a.shards) + ")").c_str() : "",
              todo.size(), jobs);
  std::fflush(stdout);
  runAll(s, out, todo, jobs, mine, mine - todo.size());
  if (a.shards > 1) return 0;  // the shards are merged by --collect
  return collect(s, out);
}

Command addSweepCommand(CLI::App& wpg) {
  auto a = std::make_shared<SweepArguments>();
  CLI::App* app = addCommand(wpg, "sweep",
                             "Many closed-loop runs of one scenario over axes of values (docs/sweeps.md), on all "
                             "cores or as a Slurm job array; resumable");
  CLI::Option* file = app->add_option("sweep", a->sweep, "the sweep file, format wpg-sweep 1")->type_name("SWEEP.yaml");
  CLI::Option* out =
      app->add_option("--out", a->out, "the sweep's directory (runs/, results.csv, plots)")->type_name("DIR");
  app->add_option("--collect", a->collect, "merge the runs of DIR (shards, Slurm tasks) into DIR/results.csv")
      ->type_name("DIR")
      ->excludes(file)
      ->excludes(out);
  app->add_option("--jobs", a->jobs, "runs at a time, one wpg sim process each (default: all cores)")
      ->type_name("N")
      ->check(CLI::Range(1, 1024));
  CLI::Option* shard = app->add_option_function<std::string>(
                              "--shard", [a](const std::string& t) { std::tie(a->shard, a->shards) = parseShard(t); },
                              "only the runs i, i + K, ...; --collect DIR merges the shards")
                           ->type_name("i/K");
  CLI::Option* slurm = app->add_flag("--slurm", a->slurm,
                                     "submit as a Slurm job array (sbatch), task i running shard i/K; DIR on a file "
                                     "system the nodes share")
                           ->excludes(shard);
  app->add_option("--tasks", a->tasks, "the Slurm tasks (default: one per run, at most 1000)")
      ->type_name("K")
      ->check(CLI::Range(1, 100000))
      ->needs(slurm);
  return {app, [a] { return sweep(*a); }, nullptr};
}

}  // namespace wpg::cli
