// wpg compare: methods by name (the paper's previous and new one, this project's, single switches)
// on one scenario, closed loop, over paired sensor-noise seeds (issue 31): the same seed's noise for
// every method, mean +- standard deviation per method and the paired difference with its 95 % t
// interval (sim/statistics.h). Every run is a row (CompareRow); the printed tables and --csv are
// both made from the rows.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "wpg/sim/statistics.h"

namespace wpg::cli {
namespace {

/// The options of `wpg compare`.
struct CompareArguments {
  ScenarioArguments scenario;
  RobotArguments robot;
  bool ablation = false;
  std::string methods = "paper-old,paper-new";
  int seeds = 8;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string csv;
};

/// A method the testbed can run: the planner's choices that tell the paper's methods apart.
struct Method {
  std::string name, what;
  planner::CollocationMode collocation = planner::CollocationMode::kQuintic;
  planner::VerticalBounds vertical = planner::VerticalBounds::kLimits;
  int horizon = 0;            ///< steps per plan (0: the whole walk)
  bool zmpAsPlanned = false;  ///< Stage 2's ZMP as it is (the paper), else corrected ends and refinement
};

/// One closed-loop run of a method with one seed: what it was, and its metrics.
struct CompareRow {
  Method method;
  std::uint64_t seed = 0;  ///< the sensor noise's
  sim::RunSummary summary;
  double jerkJump = 0.0;  ///< largest jump of the lateral CoM jerk at a breakpoint [m/s^3]
  double seconds = 0.0;   ///< the run's wall-clock time
};

const char* verticalName(planner::VerticalBounds v) {
  return v == planner::VerticalBounds::kLimits ? "limits" : "stretched";
}

/// The methods by name (docs/cli.md, "Methods"): the paper's previous and new method, this
/// project's, the single switches from the new one, and one collocation mode alone.
const std::vector<Method>& knownMethods() {
  using C = planner::CollocationMode;
  using V = planner::VerticalBounds;
  static const std::vector<Method> methods = {
      {"paper-old", "cubic, stretched-knee bound, 2-step horizon, Stage 2's ZMP as it is", C::kCubic, V::kStretched, 2,
       true},
      {"paper-new", "quintic, exact limits, the whole walk, Stage 2's ZMP as it is", C::kQuintic, V::kLimits, 0, true},
      {"wpg", "paper-new with consistent ZMP ends and knot refinement", C::kQuintic, V::kLimits, 0, false},
      {"paper-new+cubic", "paper-new with cubic collocation", C::kCubic, V::kLimits, 0, true},
      {"paper-new+stretched", "paper-new with the stretched-knee bound", C::kQuintic, V::kStretched, 0, true},
      {"paper-new+2-steps", "paper-new with a 2-step horizon", C::kQuintic, V::kLimits, 2, true},
      {"paper-new+corrected-ends", "paper-new with consistent ZMP ends and refinement", C::kQuintic, V::kLimits, 0,
       false},
      {"cubic", "cubic collocation, the rest as wpg", C::kCubic, V::kLimits, -1, false},
      {"quintic", "quintic collocation, the rest as wpg (= wpg)", C::kQuintic, V::kLimits, -1, false}};
  return methods;
}

/// --methods "a,b,...": the methods in that order; a usage error for an unknown or repeated name.
std::vector<Method> parseMethods(const std::string& list) {
  std::vector<Method> out;
  std::stringstream items(list);
  std::string names;
  for (const Method& m : knownMethods()) names += (names.empty() ? "" : ", ") + m.name;
  for (std::string item; std::getline(items, item, ',');) {
    const auto& known = knownMethods();
    const auto it = std::find_if(known.begin(), known.end(), [&](const Method& m) { return m.name == item; });
    if (it == known.end()) throw UsageError{"--methods: unknown method '" + item + "' (expected " + names + ")"};
    if (std::any_of(out.begin(), out.end(), [&](const Method& m) { return m.name == item; })) {
      throw UsageError{"--methods: '" + item + "' twice"};
    }
    out.push_back(*it);
  }
  if (out.empty()) throw UsageError{"--methods: expected at least one of " + names};
  return out;
}

/// --ablation: collocation x vertical bound x horizon, each with Stage 2's ZMP as it is (the
/// paper's), in the order the table prints them, and wpg (the ZMP ends corrected) beside them.
std::vector<Method> ablationMethods() {
  std::vector<Method> out;
  for (const int horizon : {2, 0}) {
    for (const auto vertical : {planner::VerticalBounds::kStretched, planner::VerticalBounds::kLimits}) {
      for (const auto mode : {planner::CollocationMode::kCubic, planner::CollocationMode::kQuintic}) {
        const std::string name =
            std::string(modeName(mode)) + "/" + verticalName(vertical) + "/" + (horizon > 0 ? "2-steps" : "whole-walk");
        out.push_back({name, name, mode, vertical, horizon, true});
      }
    }
  }
  out.push_back(knownMethods()[2]);
  return out;
}

/// Runs the row's method closed loop (online when it needs replanning) and fills in its metrics.
void run(CompareRow& row, const Inputs& in) {
  const auto start = std::chrono::steady_clock::now();
  Inputs one = in;
  if (row.method.horizon >= 0) one.scenario.horizon = row.method.horizon;
  one.options.collocation = row.method.collocation;
  one.options.vertical = row.method.vertical;
  if (row.method.zmpAsPlanned) one.options.useZmpAsPlanned();
  one.loop.sensors.seed = row.seed;
  const std::unique_ptr<sim::Simulation> simulation = simulationFor(one);
  sim::ClosedLoopOptions loop = one.loop;
  loop.expect = in.expect.at(row.method.collocation);  // the row's mode's bounds
  loop.onStep = [&](const sim::StepRecord&) { stopIfInterrupted(); };
  std::optional<planner::WalkingPattern> walked;
  row.summary = sim::runScenario(one.scenario, in.robot, one.options, *simulation, loop, in.replan, &walked);
  row.jerkJump = planner::lateralJerkJump(*walked);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// --csv FILE: a row per run, its method, the seed and every metric (summaryCsvHeader()'s columns).
void writeCompareCsv(const std::string& path, const std::vector<CompareRow>& rows) {
  writeAtomically(path, [&](std::ostream& out) {
    out << "method,collocation,vertical,horizon[steps],zmp_ends,seed," << summaryCsvHeader()
        << ",lateral_jerk_jump[m/s3]\n";
    for (const CompareRow& r : rows) {
      const Method& m = r.method;
      out << m.name << "," << modeName(m.collocation) << "," << verticalName(m.vertical) << "," << m.horizon << ","
          << (m.zmpAsPlanned ? "as-planned" : "corrected") << "," << r.seed << "," << summaryCsvRow(r.summary) << ","
          << r.jerkJump << "\n";
    }
  });
}

/// A metric the tables report: its name, unit, how to read it off a row, and the paper's claim.
struct Metric {
  const char* name;
  const char* unit;
  double scale;
  std::function<double(const CompareRow&)> value;
  const char* paper;  ///< the paper's change from its old to its new method, or ""
};

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> list = {
      {"max |torso error| stepping up", "deg", kDegrees, [](const CompareRow& r) { return r.summary.maxTorsoErrorUp; },
       "paper: -44 %"},
      {"max |torso error| stepping down", "deg", kDegrees,
       [](const CompareRow& r) { return r.summary.maxTorsoErrorDown; }, "paper: -42 %"},
      {"max |torso error| over the walk", "deg", kDegrees,
       [](const CompareRow& r) { return std::max(r.summary.maxTorsoRollError, r.summary.maxTorsoPitchError); }, ""},
      {"knee reserve", "rad", 1.0, [](const CompareRow& r) { return r.summary.minKneeReserve; }, "paper: +54 %"},
      {"ankle reserve", "rad", 1.0, [](const CompareRow& r) { return r.summary.minAnkleReserve; }, "paper: +222 %"},
      {"arms' max |L_z| commanded", "N m s", 1.0, [](const CompareRow& r) { return r.summary.maxVerticalMomentum; },
       "paper: reduced arm motion"},
      {"ZMP tracking RMS, support frame", "mm", 1e3,
       [](const CompareRow& r) { return r.summary.zmpTrackingRmsSupport; }, ""},
      {"landing error, drift-free", "mm", 1e3, [](const CompareRow& r) { return r.summary.maxStepError; }, ""},
      {"lateral CoM jerk, largest jump", "m/s3", 1.0, [](const CompareRow& r) { return r.jerkJump; }, ""}};
  return list;
}

/// The rows of method m (index into the methods), one per seed in seed order.
std::vector<const CompareRow*> rowsOf(const std::vector<CompareRow>& rows, std::size_t m, std::size_t methods) {
  std::vector<const CompareRow*> out;
  for (std::size_t i = m; i < rows.size(); i += methods) out.push_back(&rows[i]);
  return out;
}

/// Method m against the first over the seeds where both walked: the paired difference of `metric`.
sim::PairedDifference against(const std::vector<CompareRow>& rows, std::size_t m, std::size_t methods,
                              const Metric& metric) {
  std::vector<double> a, b;
  const auto base = rowsOf(rows, 0, methods), other = rowsOf(rows, m, methods);
  for (std::size_t k = 0; k < base.size(); ++k) {
    if (base[k]->summary.fall.fallen() || other[k]->summary.fall.fallen()) continue;
    a.push_back(metric.value(*base[k]) * metric.scale);
    b.push_back(metric.value(*other[k]) * metric.scale);
  }
  return sim::pairedDifference(a, b);
}

/// Mean +- sd of a method's metric over the seeds it walked.
sim::Spread spreadOf(const std::vector<CompareRow>& rows, std::size_t m, std::size_t methods, const Metric& metric) {
  std::vector<double> v;
  for (const CompareRow* r : rowsOf(rows, m, methods)) {
    if (!r->summary.fall.fallen()) v.push_back(metric.value(*r) * metric.scale);
  }
  return sim::spreadOf(v);
}

/// "+0.06 [+0.03, +0.09] (+4.7 %)" or "... : no significant difference".
std::string differenceText(const sim::PairedDifference& d, double baseMean) {
  char text[160];
  if (d.n < 2) {
    std::snprintf(text, sizeof text, "%+.3g (fewer than 2 pairs walked: no interval)", d.mean);
    return text;
  }
  const double percent = std::abs(baseMean) > 0.0 ? 100.0 * d.mean / std::abs(baseMean) : 0.0;
  std::snprintf(text, sizeof text, "%+.3g [%+.3g, %+.3g] (%+.0f %%)%s", d.mean, d.low, d.high, percent,
                d.significant() ? "" : ": no significant difference");
  return text;
}

/// Per metric: each method's mean +- sd, and its paired difference from the first method.
void printStatistics(const std::vector<Method>& methods, const std::vector<CompareRow>& rows) {
  const std::size_t n = methods.size();
  std::printf("  walked           ");
  for (std::size_t m = 0; m < n; ++m) {
    int walked = 0, all = 0;
    for (const CompareRow* r : rowsOf(rows, m, n)) walked += !r->summary.fall.fallen(), ++all;
    std::printf("  %s %d/%d", methods[m].name.c_str(), walked, all);
  }
  std::printf("\n");
  for (const Metric& metric : metrics()) {
    std::printf("  %s [%s]%s%s\n", metric.name, metric.unit, *metric.paper ? "  " : "", metric.paper);
    const sim::Spread base = spreadOf(rows, 0, n, metric);
    for (std::size_t m = 0; m < n; ++m) {
      const sim::Spread s = spreadOf(rows, m, n, metric);
      std::printf("    %-26s %9.3f +- %.3f", methods[m].name.c_str(), s.mean, s.sd);
      if (m > 0) {
        std::printf("   - %s: %s", methods[0].name.c_str(),
                    differenceText(against(rows, m, n, metric), base.mean).c_str());
      }
      std::printf("\n");
    }
  }
}

/// The runs' cost: the wall time of the comparison against the sum of its runs' own times.
void printCost(const std::vector<CompareRow>& rows, int threads, double wall) {
  double sum = 0.0;
  for (const CompareRow& r : rows) sum += r.seconds;
  std::printf(
      "runs              %zu closed-loop runs on %d threads: %.1f s wall, %.1f s summed over the runs (%.2fx "
      "their sum / threads)\n",
      rows.size(), threads, wall, sum, wall / (sum / threads));
}

int compare(const CompareArguments& a) {
  const std::vector<Method> methods = a.ablation ? ablationMethods() : parseMethods(a.methods);
  const Inputs in = loadInputs(a.scenario, nullptr, &a.robot);
  if (!a.csv.empty()) sim::checkWritable(a.csv);
  const std::uint64_t first = in.loop.sensors.seed;
  std::vector<CompareRow> rows;
  for (int k = 0; k < a.seeds; ++k) {
    for (const Method& m : methods) rows.push_back({m, first + static_cast<std::uint64_t>(k), {}, 0.0, 0.0});
  }
  const int threads = std::min<int>(a.jobs, static_cast<int>(rows.size()));
  const auto start = std::chrono::steady_clock::now();
  parallelFor(
      rows.size(), threads, [&](std::size_t i) { run(rows[i], in); }, [](std::size_t) {});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf(
      "compare %s (sensors %s): %zu methods x %d seeds (%llu-%llu, paired: every method with each seed's "
      "noise)\n",
      in.scenario.name.c_str(), a.robot.sensors.c_str(), methods.size(), a.seeds,
      static_cast<unsigned long long>(first), static_cast<unsigned long long>(first + a.seeds - 1));
  for (const Method& m : methods) std::printf("  %-26s %s\n", m.name.c_str(), m.what.c_str());
  std::printf(
      "mean +- standard deviation over the seeds that walked; the difference from %s paired by seed, its 95 %% "
      "t interval\n",
      methods[0].name.c_str());
  printStatistics(methods, rows);
  printCost(rows, threads, wall);
  if (!a.csv.empty()) {
    writeCompareCsv(a.csv, rows);
    std::printf("csv               %s (%zu runs)\n", a.csv.c_str(), rows.size());
  }
  int code = 0;
  for (const CompareRow& row : rows) {
    std::printf("verdict           %s, seed %llu: %s\n", row.method.name.c_str(),
                static_cast<unsigned long long>(row.seed), sim::verdictLine(row.summary).c_str());
    code = worstExitCode(code, exitCode(row.summary.verdict()));
  }
  return code;
}

}  // namespace

Command addCompareCommand(CLI::App& wpg) {
  auto a = std::make_shared<CompareArguments>();
  CLI::App* app = addCommand(wpg, "compare",
                             "Methods by name on one scenario, closed loop, over paired sensor-noise seeds: mean +- sd "
                             "and the paired difference with its 95 % interval (the paper's Figs. 10, 11)");
  addScenarioArguments(*app, a->scenario);
  addRobotArguments(*app, a->robot);
  app->add_option("--methods", a->methods,
                  "comma list, the first the baseline (default paper-old,paper-new): paper-old, paper-new, wpg, "
                  "paper-new+cubic, paper-new+stretched, paper-new+2-steps, paper-new+corrected-ends, cubic, quintic")
      ->type_name("LIST");
  app->add_option("--seeds", a->seeds, "sensor-noise seeds per method, from --seed on (default 8)")
      ->type_name("N")
      ->check(CLI::Range(1, 10000));
  addJobsOption(*app, a->jobs);
  app->add_flag("--ablation", a->ablation,
                "the previous method's pieces: collocation x vertical bound x horizon (2 steps or the whole walk), "
                "Stage 2's ZMP as it is, and wpg beside them; replaces --methods")
      ->excludes("--methods");
  app->add_option("--csv", a->csv, "write a row per run: the method, the seed and every metric")->type_name("FILE");
  return {app, [a] { return compare(*a); }, &a->scenario};
}

}  // namespace wpg::cli
