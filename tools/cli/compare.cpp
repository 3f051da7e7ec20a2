// wpg compare: methods by name (the paper's previous and new one, this project's, single switches)
// on one scenario, closed loop, over paired sensor-noise seeds (issue 31): the same seed's noise for
// every method, mean +- standard deviation per method and the paired difference with its 95 % t
// interval (sim/statistics.h). Every run is a row (CompareRow); the printed tables and --csv are
// both made from the rows.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "wpg/planner/methods.h"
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

/// The options of `wpg study`.
struct StudyArguments {
  std::string sweep;  ///< a finished sweep's directory
  std::string csv;
};

using planner::Method;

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

/// --methods "a,b,...": the methods in that order; a usage error for an unknown or repeated name.
std::vector<Method> parseMethods(const std::string& list) {
  std::vector<Method> out;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    const Method* m = planner::findMethod(item);
    if (!m) throw UsageError{"--methods: unknown method '" + item + "' (expected " + planner::methodNames() + ")"};
    if (std::any_of(out.begin(), out.end(), [&](const Method& o) { return o.name == item; })) {
      throw UsageError{"--methods: '" + item + "' twice"};
    }
    out.push_back(*m);
  }
  if (out.empty()) throw UsageError{"--methods: expected at least one of " + planner::methodNames()};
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
  out.push_back(*planner::findMethod("wpg"));
  return out;
}

/// Runs the row's method closed loop (online when it needs replanning) and fills in its metrics.
void run(CompareRow& row, const Inputs& in) {
  const auto start = std::chrono::steady_clock::now();
  Inputs one = in;
  row.method.applyTo(one.options, one.scenario);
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

/// A metric the tables report: its name, its column in the run's summary (sim::summaryFields; the
/// same in a sweep's results.csv), and the paper's claim.
struct Metric {
  const char* name;
  const char* column;
  const char* paper;  ///< the paper's change from its old to its new method, or ""
  bool lowerIsBetter;
};

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> list = {
      {"max |torso error| stepping up", "max_up[deg]", "paper: -44 %", true},
      {"max |torso error| stepping down", "max_down[deg]", "paper: -42 %", true},
      {"max |torso error| over the walk", "max_torso[deg]", "", true},
      {"knee reserve", "knee_reserve[rad]", "paper: +54 %", false},
      {"ankle reserve", "ankle_reserve[rad]", "paper: +222 %", false},
      {"arms' max |L_z| commanded", "arm_momentum[Nms]", "paper: reduced arm motion", true},
      {"ZMP tracking RMS, support frame, walking", "zmp_rms_walking[mm]", "", true},
      {"landing error, drift-free", "landing_step[mm]", "", true},
      {"lateral CoM jerk, largest jump", "lateral_jerk_jump[m/s3]", "", true}};
  return list;
}

/// One run as the statistics see it: its method, seed, whether it fell, and its metrics by column.
struct Sample {
  std::string method;
  std::uint64_t seed = 0;
  bool fell = false;  ///< or failed: no metrics
  std::map<std::string, double> values;
  bool failed = false;  ///< a sweep's run that did not start or end (e.g. a plan its limits refuse)
};

Sample sampleOf(const CompareRow& r) {
  Sample s{r.method.name, r.seed, r.summary.fall.fallen(), {}};
  for (const sim::SummaryField& f : sim::summaryFields(r.summary)) {
    char* end = nullptr;
    const double v = std::strtod(f.value.c_str(), &end);
    if (end && *end == '\0' && end != f.value.c_str()) s.values[f.name] = v;
  }
  s.values["lateral_jerk_jump[m/s3]"] = r.jerkJump;
  return s;
}

double valueOf(const Sample& s, const std::string& column) {
  const auto it = s.values.find(column);
  return it == s.values.end() ? NAN : it->second;
}

/// Method `method` against `base` over the seeds where both walked: the paired difference.
sim::PairedDifference against(const std::vector<Sample>& samples, const std::string& base, const std::string& method,
                              const Metric& metric) {
  std::map<std::uint64_t, const Sample*> baseRuns;
  for (const Sample& s : samples) {
    if (s.method == base) baseRuns[s.seed] = &s;
  }
  std::vector<double> a, b;
  for (const Sample& s : samples) {
    const auto it = baseRuns.find(s.seed);
    if (s.method != method || it == baseRuns.end() || s.fell || it->second->fell) continue;
    const double x = valueOf(*it->second, metric.column), y = valueOf(s, metric.column);
    if (std::isnan(x) || std::isnan(y)) continue;
    a.push_back(x), b.push_back(y);
  }
  return sim::pairedDifference(a, b);
}

/// Mean +- sd of a method's metric over the seeds it walked.
sim::Spread spreadOf(const std::vector<Sample>& samples, const std::string& method, const Metric& metric) {
  std::vector<double> v;
  for (const Sample& s : samples) {
    if (s.method == method && !s.fell && !std::isnan(valueOf(s, metric.column))) v.push_back(valueOf(s, metric.column));
  }
  return sim::spreadOf(v);
}

/// "+0.06 [+0.03, +0.09] (+4.7 %)" or "... : no significant difference".
std::string differenceText(const sim::PairedDifference& d, double baseMean) {
  char text[160];
  if (d.n == 0) return "no pair walked";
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
void printStatistics(const std::vector<std::string>& methods, const std::vector<Sample>& samples) {
  std::printf("  walked           ");
  for (const std::string& m : methods) {
    int walked = 0, all = 0;
    for (const Sample& s : samples) {
      if (s.method == m) walked += !s.fell, ++all;
    }
    std::printf("  %s %d/%d", m.c_str(), walked, all);
  }
  std::printf("\n");
  for (const Metric& metric : metrics()) {
    std::printf("  %s %s%s%s\n", metric.name, std::strchr(metric.column, '['), *metric.paper ? "  " : "", metric.paper);
    const sim::Spread base = spreadOf(samples, methods[0], metric);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const sim::Spread s = spreadOf(samples, methods[m], metric);
      std::printf("    %-26s %9.3f +- %.3f", methods[m].c_str(), s.mean, s.sd);
      if (m > 0) {
        std::printf("   - %s: %s", methods[0].c_str(),
                    differenceText(against(samples, methods[0], methods[m], metric), base.mean).c_str());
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

/// A finished sweep's results.csv as samples grouped by cell (the values of the axes other than
/// `method` and `seed`), in the file's order. InputError when it lacks those axes.
struct SweepSamples {
  std::vector<std::string> methods, cells;
  std::map<std::string, std::vector<Sample>> byCell;
};

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

SweepSamples readSweep(const std::string& dir) {
  const std::string path = dir + "/results.csv";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read (run wpg sweep ... --out " + dir + " first)");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = splitCsvLine(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int method = column("method"), seed = column("seed"), status = column("status");
  if (method < 0 || seed < 0 || status < 0) {
    throw InputError(path + ": expected a sweep with axes named method (method: [...]) and seed (sensors: seed)");
  }
  SweepSamples out;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    const std::vector<std::string> f = splitCsvLine(line);
    if (f.size() < static_cast<std::size_t>(status + 1))
      throw InputError(path + ":" + std::to_string(line_no) + ": a short row");
    const std::string st = f[status];
    if (st != "ok" && st != "violated" && st != "fell" && st != "failed") continue;  // not run: no sample
    std::string cell;
    for (int k = 1; k < status; ++k) {
      if (k != method && k != seed) cell += (cell.empty() ? "" : ", ") + header[k] + "=" + f[k];
    }
    if (cell.empty()) cell = "all";
    Sample sample{f[method], std::stoull(f[seed]), st == "fell" || st == "failed", {}, st == "failed"};
    for (std::size_t k = status + 1; k < f.size() && k < header.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(f[k].c_str(), &end);
      if (end && *end == '\0' && end != f[k].c_str()) sample.values[header[k]] = v;
    }
    if (std::find(out.methods.begin(), out.methods.end(), sample.method) == out.methods.end()) {
      out.methods.push_back(sample.method);
    }
    if (!out.byCell.count(cell)) out.cells.push_back(cell);
    out.byCell[cell].push_back(std::move(sample));
  }
  if (out.methods.size() < 2) throw InputError(path + ": fewer than two methods ran");
  return out;
}

/// --sweep DIR: per cell, each method's paired difference from the first, its 95 % t interval, the
/// interval at the level that agrees with Holm's test (sim::holmLevels) and its p-value,
/// Holm-adjusted over the cells (one family per metric and method); a cell "helps" or
/// "hurts" (by the metric's better direction) where the adjusted p < 0.05, else the methods "cannot
/// be told apart" there. Per cell and method: the runs that walked, and those of them with
/// violations. --csv: a row per cell, metric and method.
int summariseSweep(const StudyArguments& a) {
  const SweepSamples sw = readSweep(a.sweep);
  if (!a.csv.empty()) sim::checkWritable(a.csv);
  const std::string& base = sw.methods[0];
  std::printf("sweep %s: %zu cells, methods %s", a.sweep.c_str(), sw.cells.size(), base.c_str());
  for (std::size_t m = 1; m < sw.methods.size(); ++m) std::printf(", %s", sw.methods[m].c_str());
  std::printf(
      " (the first the baseline); paired by seed, 95 %% t intervals, and at the level that agrees with Holm's test "
      "over the cells\n");
  std::ostringstream csv;
  csv << "cell,metric,method,baseline,pairs,baseline_mean,baseline_sd,mean,sd,difference,low,high,low_holm,high_holm,p,"
         "p_holm,verdict\n";
  for (const std::string& cell : sw.cells) {  // survival per cell
    std::printf("  %-30s walked:", cell.c_str());
    for (const std::string& method : sw.methods) {
      int walked = 0, all = 0, failed = 0, violated = 0;
      for (const Sample& x : sw.byCell.at(cell)) {
        if (x.method != method) continue;
        walked += !x.fell, failed += x.failed, ++all;
        const auto v = x.values.find("violations");
        violated += !x.fell && v != x.values.end() && v->second > 0.0;
      }
      std::printf("  %s %d/%d", method.c_str(), walked, all);
      if (violated > 0) std::printf(" (%d with violations)", violated);
      if (failed > 0) std::printf(" (%d failed: see the runs' log.txt)", failed);
      for (const auto& [what, count] : {std::pair<const char*, int>{"walked", walked}, {"with_violations", violated}}) {
        csv << '"' << cell << "\"," << what << "," << method << "," << base << "," << all << ",,,,,,,,,,,," << count
            << "/" << all << "\n";
      }
    }
    std::printf("\n");
  }
  for (const Metric& metric : metrics()) {
    const bool any = std::any_of(sw.byCell.begin(), sw.byCell.end(), [&](const auto& c) {
      return std::any_of(c.second.begin(), c.second.end(),
                         [&](const Sample& x) { return !std::isnan(valueOf(x, metric.column)); });
    });
    if (!any) continue;  // not in a sweep's summary (the lateral jerk: wpg compare only)
    for (std::size_t m = 1; m < sw.methods.size(); ++m) {
      std::vector<sim::PairedDifference> d;
      std::vector<double> p;
      for (const std::string& cell : sw.cells) {
        d.push_back(against(sw.byCell.at(cell), base, sw.methods[m], metric));
        p.push_back(sim::pValue(d.back()));
      }
      const std::vector<double> holm = sim::holmAdjusted(p), level = sim::holmLevels(p, 0.05);
      std::printf("  %s %s, %s - %s:\n", metric.name, std::strchr(metric.column, '['), sw.methods[m].c_str(),
                  base.c_str());
      for (std::size_t c = 0; c < sw.cells.size(); ++c) {
        const bool better = metric.lowerIsBetter ? d[c].mean < 0.0 : d[c].mean > 0.0;
        const char* verdict = d[c].n < 2 || holm[c] >= 0.05 ? "cannot be told apart" : better ? "helps" : "hurts";
        const sim::Spread sb = spreadOf(sw.byCell.at(sw.cells[c]), base, metric);
        const sim::Spread sm = spreadOf(sw.byCell.at(sw.cells[c]), sw.methods[m], metric);
        const sim::PairedDifference adjusted = sim::withLevel(d[c], level[c]);
        std::printf("    %-30s %s, at Holm's level [%+.3g, %+.3g], p %.3g, Holm %.3g: %s\n", sw.cells[c].c_str(),
                    differenceText(d[c], sb.mean).c_str(), adjusted.low, adjusted.high, p[c], holm[c], verdict);
        csv << '"' << sw.cells[c] << "\"," << metric.column << "," << sw.methods[m] << "," << base << "," << d[c].n
            << "," << sb.mean << "," << sb.sd << "," << sm.mean << "," << sm.sd << "," << d[c].mean << "," << d[c].low
            << "," << d[c].high << "," << adjusted.low << "," << adjusted.high << "," << p[c] << "," << holm[c] << ","
            << verdict << "\n";
      }
    }
  }
  if (!a.csv.empty()) {
    writeAtomically(a.csv, [&](std::ostream& out) { out << csv.str(); });
    std::printf("csv               %s\n", a.csv.c_str());
  }
  return 0;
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
  std::vector<std::string> names;
  for (const Method& m : methods) names.push_back(m.name);
  std::vector<Sample> samples;
  for (const CompareRow& r : rows) samples.push_back(sampleOf(r));
  printStatistics(names, samples);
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

Command addStudyCommand(CLI::App& wpg) {
  auto a = std::make_shared<StudyArguments>();
  CLI::App* app = addCommand(wpg, "study",
                             "The methods of a finished sweep compared per cell: paired by seed, 95 % intervals, "
                             "Holm-adjusted over the cells (wpg compare's statistics)");
  app->add_option("sweep", a->sweep, "the directory of a finished wpg sweep whose axes include method and seed")
      ->required()
      ->type_name("DIR");
  app->add_option("--csv", a->csv, "write a row per cell, metric and method")->type_name("FILE");
  return {app, [a] { return summariseSweep(*a); }, nullptr};
}

}  // namespace wpg::cli
