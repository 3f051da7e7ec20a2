// wpg: the command line of the walking-pattern testbed.
//
//   wpg plan <scenario.yaml> [--collocation quintic|cubic] [--csv FILE] [--dt S] [--repeat N]
//            [--robot FILE]
//
// Exit codes: 0 success, 2 bad input (the message names file, line and field).

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/planner/walking_pattern.h"

namespace {

using namespace wpg;

constexpr int kBadInput = 2;

/// Bad command-line input: printed with the usage, exit code 2.
struct UsageError {
  std::string message;
};

const char* kUsage =
    "usage: wpg plan <scenario.yaml> [--collocation quintic|cubic] [--csv FILE] [--dt S] [--repeat N]\n"
    "                [--robot FILE]\n"
    "  --collocation  Stage 4 method (default: the scenario's, else quintic)\n"
    "  --csv FILE     write the trajectories sampled every --dt seconds (default 0.01 s)\n"
    "  --repeat N     plan N times, report the median time of each stage (default 1)\n"
    "  --robot FILE   robot parameters (default: models/lola/robot.yaml of this project)\n";

struct PlanArguments {
  std::string scenario;
  std::string robot = std::string(WPG_SOURCE_DIR) + "/models/lola/robot.yaml";
  std::string csv;
  bool collocationGiven = false;
  planner::CollocationMode collocation = planner::CollocationMode::kQuintic;
  double dt = 0.01;
  int repeat = 1;
};

double parseNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(value)) {
    throw UsageError{option + ": expected a number, got '" + text + "'"};
  }
  return value;
}

PlanArguments parsePlanArguments(const std::vector<std::string>& args) {
  PlanArguments a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{arg + ": missing value"};
      return args[++i];
    };
    if (arg == "--collocation") {
      const std::string mode = value();
      if (mode != "quintic" && mode != "cubic")
        throw UsageError{"--collocation: expected quintic or cubic, got '" + mode + "'"};
      a.collocation = mode == "quintic" ? planner::CollocationMode::kQuintic : planner::CollocationMode::kCubic;
      a.collocationGiven = true;
    } else if (arg == "--csv") {
      a.csv = value();
    } else if (arg == "--dt") {
      a.dt = parseNumber(arg, value());
      if (!(a.dt > 0.0)) throw UsageError{"--dt: expected a time step > 0 s"};
    } else if (arg == "--repeat") {
      const double n = parseNumber(arg, value());
      if (!(n >= 1 && n <= 100000 && n == std::floor(n))) throw UsageError{"--repeat: expected a whole number >= 1"};
      a.repeat = static_cast<int>(n);
    } else if (arg == "--robot") {
      a.robot = value();
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"unknown option '" + arg + "'"};
    } else if (a.scenario.empty()) {
      a.scenario = arg;
    } else {
      throw UsageError{"more than one scenario given ('" + a.scenario + "', '" + arg + "')"};
    }
  }
  if (a.scenario.empty()) throw UsageError{"no scenario given"};
  return a;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void printRuntimeTable(const std::vector<planner::StageTimes>& runs) {
  // Paper, Sec. V: i7-4770S, platform scenario, 20 steps, 17.6 s.
  const double paper[8] = {0.251, 0.203, 0.027, 1.309, 1.245, 5.221, 0.214, 8.470};
  auto stage = [&](auto member) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(member(r) * 1e3);
    return median(v);
  };
  const double ours[8] = {stage([](const auto& r) { return r.footMotion; }),
                          stage([](const auto& r) { return r.zmp; }),
                          stage([](const auto& r) { return r.torsoHeightDesired; }),
                          stage([](const auto& r) { return r.torsoHeightLimits; }),
                          stage([](const auto& r) { return r.provisionalCollocation; }),
                          stage([](const auto& r) { return r.collocation; }),
                          stage([](const auto& r) { return r.com; }),
                          stage([](const auto& r) { return r.total(); })};
  std::printf("runtime [ms], median of %zu  stage 1    2      3.1    3.2    4.1    4.2    5      total\n", runs.size());
  std::printf("  paper (i7-4770S, platform)    ");
  for (double v : paper) std::printf(" %6.3f", v);
  std::printf("\n  wpg                           ");
  for (double v : ours) std::printf(" %6.3f", v);
  std::printf("\n");
}

void printSummary(const planner::Scenario& s, const planner::WalkingPattern& p, planner::CollocationMode mode) {
  int overlapping = 0;
  for (bool o : p.torsoHeight().overlapping) overlapping += o;
  std::printf("scenario          %s (%zu steps, %.2f s)\n", s.name.c_str(), s.steps.size(), p.endTime());
  std::printf("collocation       %s, %zu knots\n", mode == planner::CollocationMode::kQuintic ? "quintic" : "cubic",
              p.horizontal().knots.size());
  std::printf("residual RMS      x %.3f N m, y %.3f N m (eq. 5, between the knots)\n", p.horizontal().residualRmsX,
              p.horizontal().residualRmsY);
  std::printf("z_t limits        min distance %.4f m; limits overlap at %d of %zu control points\n",
              p.minimumLimitDistance(), overlapping, p.torsoHeight().controlTimes.size());
}

/// Writes the sampled trajectories to `path` through a temporary file renamed at the end, so a
/// failure leaves no half-written file.
void writeCsv(const std::string& path, const planner::WalkingPattern& p, double dt) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw config::ConfigError(path + ": cannot open for writing");
    out << std::setprecision(9);
    out << "t[s],phase,stance";
    for (const char* name : {"left", "right"}) {
      for (const char* q : {"x[m]", "y[m]", "z[m]", "vx[m/s]", "vy[m/s]", "vz[m/s]", "ax[m/s2]", "ay[m/s2]", "az[m/s2]",
                            "qw", "qx", "qy", "qz", "phi_F[rad]", "phi_T[rad]", "contact"}) {
        out << "," << name << "_" << q;
      }
    }
    for (const char* name : {"rmt", "com"}) {
      for (const char* q :
           {"x[m]", "y[m]", "z[m]", "vx[m/s]", "vy[m/s]", "vz[m/s]", "ax[m/s2]", "ay[m/s2]", "az[m/s2]"}) {
        out << "," << name << "_" << q;
      }
    }
    out << ",zmp_x[m],zmp_y[m],zmp_z[m]\n";
    const auto steps = static_cast<long>(std::floor(p.endTime() / dt + 1e-9));
    for (long k = 0; k <= steps; ++k) {
      const planner::PatternSample s = p.sample(std::min(p.endTime(), k * dt));
      out << s.t << "," << (s.doubleSupport ? "DS" : "SS") << ","
          << (s.stance == planner::Side::kLeft ? "left" : "right");
      for (const planner::FootSample* f : {&s.left, &s.right}) {
        for (const Eigen::Vector3d* v : {&f->motion.position, &f->motion.velocity, &f->motion.acceleration}) {
          out << "," << v->x() << "," << v->y() << "," << v->z();
        }
        out << "," << f->orientation.w() << "," << f->orientation.x() << "," << f->orientation.y() << ","
            << f->orientation.z() << "," << f->phi_F << "," << f->phi_T << "," << f->inContact;
      }
      for (const planner::PointMotion* m : {&s.rmt, &s.com}) {
        for (const Eigen::Vector3d* v : {&m->position, &m->velocity, &m->acceleration}) {
          out << "," << v->x() << "," << v->y() << "," << v->z();
        }
      }
      out << "," << s.zmp.x() << "," << s.zmp.y() << "," << s.zmp.z() << "\n";
    }
    if (!out) {
      std::remove(temporary.c_str());
      throw config::ConfigError(path + ": error while writing");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw config::ConfigError(path + ": cannot write (" + std::strerror(errno) + ")");
  }
}

int plan(const std::vector<std::string>& args) {
  const PlanArguments a = parsePlanArguments(args);
  const planner::RobotParameters robot = config::loadRobotParameters(a.robot);
  const planner::Scenario scenario = config::loadScenario(a.scenario, robot);
  planner::PlannerOptions options;
  options.collocation = a.collocationGiven ? a.collocation : scenario.collocation;
  std::vector<planner::StageTimes> runs;
  planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, options);
  runs.push_back(pattern.stageTimes());
  for (int i = 1; i < a.repeat; ++i) runs.push_back(planner::planWalkingPattern(scenario, robot, options).stageTimes());
  printRuntimeTable(runs);
  printSummary(scenario, pattern, options.collocation);
  if (!a.csv.empty()) {
    writeCsv(a.csv, pattern, a.dt);
    std::printf("csv               %s (every %.3f s)\n", a.csv.c_str(), a.dt);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::fputs(kUsage, args.empty() ? stderr : stdout);
      return args.empty() ? kBadInput : 0;
    }
    if (args[0] == "plan") return plan({args.begin() + 1, args.end()});
    throw UsageError{"unknown command '" + args[0] + "'"};
  } catch (const UsageError& e) {
    std::fprintf(stderr, "wpg: %s\n%s", e.message.c_str(), kUsage);
    return kBadInput;
  } catch (const wpg::Error& e) {
    std::fprintf(stderr, "wpg: %s\n", e.what());
    return kBadInput;
  }
}
