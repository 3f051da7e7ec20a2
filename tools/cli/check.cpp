// wpg check: a user's regression suite. Each scenario in each mode walks closed-loop against its
// expect: bounds (the verdict of `wpg sim`); one line per run, a summary, JUnit XML for CI.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"

namespace wpg::cli {
namespace {

struct CheckArguments {
  std::vector<std::string> scenarios;
  std::string robot = dataPath("models/lola/robot.yaml");
  RobotArguments loop;
  std::vector<planner::CollocationMode> modes = {planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic};
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string junit;
};

/// One scenario in one mode: its inputs (loaded before any run), then its outcome.
struct CheckRun {
  std::string file;
  Inputs in;
  sim::RunSummary summary;
  std::string error;  ///< the run could not finish (a simulation or I/O error): what
  int errorCode = 0;
  double seconds = 0.0;  ///< wall clock
  std::string name() const { return in.scenario.name + " " + modeName(in.options.collocation); }
};

/// The metrics the expect: bounds name, with the bounds' names and units.
std::string metricsText(const sim::RunSummary& r) {
  std::ostringstream out;
  const char* separator = "";
  for (const auto& [key, unit] : sim::kExpectationUnits) {
    out << separator << key << " " << sim::expectedMetric(r, key);
    separator = ", ";
  }
  return out.str();
}

std::string verdictText(const CheckRun& r) {
  return r.error.empty() ? sim::verdictLine(r.summary) : "failed: " + r.error;
}

/// --modes quintic,cubic: the collocation modes each scenario walks in.
void addModesOption(CLI::App& app, std::vector<planner::CollocationMode>& modes) {
  app.add_option_function<std::string>(
         "--modes",
         [&modes](const std::string& text) {
           modes.clear();
           std::istringstream in(text);
           for (std::string m; std::getline(in, m, ',');) {
             if (m != "quintic" && m != "cubic") {
               throw CLI::ValidationError("--modes",
                                          "expected quintic, cubic or both, comma-separated, got '" + text + "'");
             }
             modes.push_back(m == "quintic" ? planner::CollocationMode::kQuintic : planner::CollocationMode::kCubic);
           }
           if (modes.empty()) throw CLI::ValidationError("--modes", "expected at least one mode");
         },
         "the collocation modes each scenario walks in (default: quintic,cubic)")
      ->type_name("MODE,...");
}

void runOne(CheckRun& r) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const std::unique_ptr<sim::Simulation> simulation = simulationFor(r.in);
    sim::ClosedLoopOptions loop = r.in.loop;
    loop.onStep = [](const sim::StepRecord&) { stopIfInterrupted(); };
    r.summary = sim::runScenario(r.in.scenario, r.in.robot, r.in.options, *simulation, loop, r.in.replan);
  } catch (const SimulationError& e) {
    r.error = e.what(), r.errorCode = kSimulationFailed;
  } catch (const IoError& e) {
    r.error = e.what(), r.errorCode = kIoError;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Runs `runs` on `jobs` threads, printing a line as each ends; rethrows the first error that is
/// not a run's own (an interrupt, a bug).
void runAll(std::vector<CheckRun>& runs, int jobs) {
  std::size_t done = 0;
  parallelFor(
      runs.size(), jobs, [&](std::size_t i) { runOne(runs[i]); },
      [&](std::size_t i) {
        std::printf("check             %zu/%zu %s: %s (%.1f s)\n", ++done, runs.size(), runs[i].name().c_str(),
                    verdictText(runs[i]).c_str(), runs[i].seconds);
        std::fflush(stdout);
      });
}

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// JUnit XML as CI systems read it: a test case per scenario and mode (class: the scenario, name:
/// the mode); a fall or violations are a failure, a run that could not finish an error, each
/// with the verdict and the metrics in its message.
void writeJunit(const std::string& path, const std::vector<CheckRun>& runs, double seconds) {
  std::size_t failures = 0, errors = 0;
  for (const CheckRun& r : runs) {
    errors += !r.error.empty();
    failures += r.error.empty() && r.summary.verdict() != sim::Verdict::kWalked;
  }
  sim::writeAtomically(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    const std::string counts = "tests=\"" + std::to_string(runs.size()) + "\" failures=\"" + std::to_string(failures) +
                               "\" errors=\"" + std::to_string(errors) + "\" time=\"" + std::to_string(seconds) + "\"";
    o << "<testsuites name=\"wpg check\" " << counts << ">\n  <testsuite name=\"wpg check\" " << counts << ">\n";
    for (const CheckRun& r : runs) {
      o << "    <testcase classname=\"" << xmlEscaped(r.in.scenario.name) << "\" name=\""
        << modeName(r.in.options.collocation) << "\" file=\"" << xmlEscaped(r.file) << "\" time=\"" << r.seconds
        << "\">\n";
      const std::string metrics = r.error.empty() ? metricsText(r.summary) : "";
      const std::string message = xmlEscaped(verdictText(r) + (metrics.empty() ? "" : "; " + metrics));
      if (!r.error.empty()) {
        o << "      <error type=\"failed\" message=\"" << message << "\"/>\n";
      } else if (r.summary.verdict() != sim::Verdict::kWalked) {
        o << "      <failure type=\"" << (r.summary.verdict() == sim::Verdict::kFell ? "fell" : "violated")
          << "\" message=\"" << message << "\"/>\n";
      } else {
        o << "      <system-out>" << message << "</system-out>\n";
      }
      o << "    </testcase>\n";
    }
    o << "  </testsuite>\n</testsuites>\n";
  });
}

/// 1 when a run fell; else the error code of a run that could not finish; else 6 when one
/// walked with violations; else 0.
int suiteExitCode(const std::vector<CheckRun>& runs) {
  int code = 0, error = 0;
  for (const CheckRun& r : runs) {
    if (!r.error.empty()) error = r.errorCode;
    if (r.error.empty()) code = worstExitCode(code, exitCode(r.summary.verdict()));
  }
  return code == kFell ? kFell : error ? error : code;
}

int check(const CheckArguments& a) {
  if (!a.junit.empty()) sim::checkWritable(a.junit);
  std::vector<CheckRun> runs;  // every input loaded and checked before the first run
  for (const std::string& file : a.scenarios) {
    for (const planner::CollocationMode mode : a.modes) {
      PlannerArguments planner;
      planner.collocation = mode;
      runs.push_back({file, loadInputs({file, a.robot}, &planner, &a.loop), {}, {}, 0, 0.0});
    }
  }
  const auto start = std::chrono::steady_clock::now();
  runAll(runs, a.jobs);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t walked = 0, violated = 0, fell = 0, failed = 0;
  for (const CheckRun& r : runs) {
    if (!r.error.empty()) {
      ++failed;
    } else {
      const sim::Verdict v = r.summary.verdict();
      walked += v == sim::Verdict::kWalked, violated += v == sim::Verdict::kViolated, fell += v == sim::Verdict::kFell;
    }
  }
  std::printf("summary           %zu runs: %zu walked, %zu walked with violations, %zu fell, %zu failed (%.0f s)\n",
              runs.size(), walked, violated, fell, failed, seconds);
  if (!a.junit.empty()) {
    writeJunit(a.junit, runs, seconds);
    std::printf("junit             %s\n", a.junit.c_str());
  }
  return suiteExitCode(runs);
}

}  // namespace

Command addCheckCommand(CLI::App& wpg) {
  auto a = std::make_shared<CheckArguments>();
  CLI::App* app = addCommand(wpg, "check",
                             "Walk scenarios in each mode against their expect: bounds: a line per run, a summary, "
                             "JUnit XML (a regression suite for CI)");
  app->add_option("scenarios", a->scenarios, "scenario files (docs/scenarios.md), each with its expect: bounds")
      ->required()
      ->type_name("SCENARIO.yaml...");
  addRobotFileOption(*app, a->robot);
  addRobotArguments(*app, a->loop);
  addModesOption(*app, a->modes);
  addJobsOption(*app, a->jobs);
  app->add_option("--junit", a->junit, "write the runs as JUnit XML (a test case per scenario and mode)")
      ->type_name("FILE.xml");
  return {app, [a] { return check(*a); }, nullptr};
}

}  // namespace wpg::cli
