// wpg_plan_random_walks [N] [--keep DIR]: the planner's property on N seeded random walks over stepping
// stones (random_walks.h; default 2000), both collocation modes. Every walk the parser accepts must
// plan, its model ZMP within 25 mm of the planned ZMP every 1 ms and inside the support polygon,
// z_t within its limits at every control point, the soles never below the stones and at least 1 cm
// above every stone edge they pass, |z''_t| <= g / 2 (no ringing); every refusal must name the step
// and the limit the generator left on purpose, and at least 95 % of the walks must plan. Prints
// the counts by property, the worst case of each and the plan time per step; --keep writes every
// failing walk as a scenario file into DIR (move it to tests/property/fixed/ to keep it). Exit 1
// when a walk fails. Registered as property.random_walks_100 (every run) and
// property.random_walks_2000 (label property-full: tools/test, not the sanitizer run).

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <utility>

#include "property/random_walks.h"
#include "wpg/config/yaml_config.h"
#include "wpg/error.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::testing {
namespace {

constexpr double kClearance = 0.01;      // over a stone's edge [m]
constexpr double kPenetration = 0.0005;  // a sole point below the surface under it [m]
// |z''_t| <= g / 2: the model's vertical force m (z''_t + g) stays within half the weight of it, so
// that the ZMP (divided by it, eq. (4)) is at most twice as sensitive as standing [share of g].
constexpr double kMaxTorsoAcceleration = 0.5;

/// The surface height under (x, y): the highest stone there, else the ground (0) [m].
double surface(const std::vector<Stone>& stones, const Eigen::Vector2d& p) {
  double z = 0.0;
  for (const Stone& s : stones) {
    if (p.x() >= s.low.x() && p.x() <= s.high.x() && p.y() >= s.low.y() && p.y() <= s.high.y()) z = std::max(z, s.top);
  }
  return z;
}

/// Points on a foot's sole: a 5 x 3 grid on the heel segment and 2 x 3 on the toe segment [m].
std::vector<Eigen::Vector3d> solePoints(const planner::FootSample& f, const planner::FootGeometry& g) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Matrix3d heel = f.orientation.toRotationMatrix();
  const Eigen::Matrix3d toe = heel * Eigen::AngleAxisd(f.phi_T, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d joint = f.motion.position + heel * Eigen::Vector3d(g.heelLength - 0.5 * g.length, 0, 0);
  for (double v : {-0.5, 0.0, 0.5}) {
    for (double u : {0.0, 0.25, 0.5, 0.75, 1.0})
      points.push_back(f.motion.position + heel * Eigen::Vector3d(u * g.heelLength - 0.5 * g.length, v * g.width, 0));
    for (double u : {0.5, 1.0}) points.push_back(joint + toe * Eigen::Vector3d(u * g.toeLength(), v * g.width, 0));
  }
  return points;
}

/// The feet's clearance: the lowest sole point above the highest surface under a sole that spans
/// an edge (swing only), and the deepest sole point below the surface under it (always) [m].
struct FeetClearance {
  double clearance = 1e9, penetration = 0.0;
  double clearanceTime = 0.0;  ///< [s]
  std::string where;           ///< the step and the point of the sole
};
FeetClearance feetClearance(const planner::WalkingPattern& p, const planner::FootGeometry& g,
                            const std::vector<Stone>& stones) {
  FeetClearance c;
  for (double t = 0.0; t <= p.endTime(); t += 0.005) {
    const planner::PatternSample s = p.sample(t);
    for (const planner::FootSample* f : {&s.left, &s.right}) {
      double lowest = 1e9, highestSurface = -1e9, lowestSurface = 1e9;
      int lowestPoint = 0, k = 0;
      for (const Eigen::Vector3d& q : solePoints(*f, g)) {
        const double h = surface(stones, q.head<2>());
        c.penetration = std::max(c.penetration, h - q.z());
        if (q.z() < lowest) lowest = q.z(), lowestPoint = k;
        highestSurface = std::max(highestSurface, h), lowestSurface = std::min(lowestSurface, h), ++k;
      }
      if (!f->inContact && highestSurface > lowestSurface + 1e-9 && lowest - highestSurface < c.clearance) {
        c.clearance = lowest - highestSurface, c.clearanceTime = t;
        const auto& phases = p.feet().phases;
        const auto phase = *std::find_if(phases.begin(), phases.end(), [&](const auto& q) { return t < q.end; });
        c.where = "step " + std::to_string(p.stepAt(t)) + " at " +
                  std::to_string(static_cast<int>(100.0 * (t - phase.start) / (phase.end - phase.start))) +
                  " % of its swing, sole point " + std::to_string(lowestPoint);
      }
    }
  }
  return c;
}

/// The largest |z''_t| of a plan, every 1 ms [m/s^2].
double maxTorsoVerticalAcceleration(const planner::WalkingPattern& p) {
  double most = 0.0;
  for (double t = 0.0; t <= p.endTime(); t += 0.001) most = std::max(most, std::abs(p.sample(t).rmt.acceleration.z()));
  return most;
}

/// One property, its count of broken plans and its worst value over the walks.
struct Tally {
  Tally(std::string w, std::string u, bool low, double b)
      : what(std::move(w)), unit(std::move(u)), lowIsBad(low), bound(b) {}
  std::string what, unit;
  bool lowIsBad = false;  ///< the worst is the smallest value (clearances, distances)
  double bound = 0.0;     ///< the property holds while the value is within it
  int broken = 0;
  double worst = 0.0;
  std::string worstCase;
  bool add(double value, const std::string& label) {
    const bool ok = lowIsBad ? value >= bound : value <= bound;
    broken += !ok;
    if (worstCase.empty() || (lowIsBad ? value < worst : value > worst)) worst = value, worstCase = label;
    return ok;
  }
};

struct Run {
  Run(const planner::RobotParameters& r, std::string dir) : robot(r), keepDir(std::move(dir)) {}
  const planner::RobotParameters& robot;
  std::string keepDir;  ///< where failing walks are written as scenario files, or empty
  int planned = 0, refused = 0, failures = 0;
  std::vector<Tally> tallies{
      {"model ZMP from the planned ZMP", "mm", false, 1e3 * planner::kModelZmpTolerance},
      {"model ZMP outside the support (0/1)", "", false, 0.0},
      {"torso height to its limits", "mm", true, -1e-6},
      {"swing sole over an edge", "mm", true, 1e3 * kClearance},
      {"a sole below the surface", "mm", false, 1e3 * kPenetration},
      {"|z''_t|", "m/s2", false, kMaxTorsoAcceleration* robot.gravity},
  };
  std::vector<double> msPerStep;  ///< plan time per step [ms]

  void keep(const RandomWalk& walk, const std::string& name) {
    if (keepDir.empty()) return;
    const std::string path = keepDir + "/" + name + ".yaml";
    std::ofstream(path) << walk.yaml();
    std::cout << "  kept as " << path << "\n";
  }
  void checkPlan(const RandomWalk& walk, const config::ScenarioFile& file, planner::CollocationMode mode);
  void checkWalk(const RandomWalk& walk);
};

void Run::checkPlan(const RandomWalk& walk, const config::ScenarioFile& file, planner::CollocationMode mode) {
  planner::PlannerOptions options;
  options.collocation = mode;
  const std::string name = "random_walk_" + std::to_string(walk.seed);
  const std::string label = name + (mode == planner::CollocationMode::kQuintic ? " quintic" : " cubic");
  try {
    const auto start = std::chrono::steady_clock::now();
    const planner::WalkingPattern p = planner::planWalkingPattern(file.plan, robot, options);
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
    msPerStep.push_back(took.count() / static_cast<double>(file.plan.steps.size()));
    const planner::ModelZmpCheck z = planner::checkModelZmp(p, robot, 0.001);
    const FeetClearance feet = feetClearance(p, robot.foot, walk.stones);
    const double values[] = {1e3 * z.maxDeviation, z.leavesSupport ? 1.0 : 0.0, 1e3 * p.minimumLimitDistance(),
                             1e3 * feet.clearance, 1e3 * feet.penetration,      maxTorsoVerticalAcceleration(p)};
    bool ok = true;
    for (std::size_t i = 0; i < tallies.size(); ++i) ok = tallies[i].add(values[i], label) && ok;
    planned += mode == planner::CollocationMode::kQuintic;
    if (ok) return;
    ++failures;
    std::cout << label << ": model ZMP " << values[0] << " mm at " << z.timeOfMax << " s"
              << (z.leavesSupport ? " (leaves the support polygon)" : "") << ", torso height to its limits "
              << values[2] << " mm, edge clearance " << values[3] << " mm (" << feet.clearanceTime << " s, "
              << feet.where << "), penetration " << values[4] << " mm, |z''_t| " << values[5] << " m/s2\n";
  } catch (const std::exception& e) {
    ++failures;
    std::cout << label << " refused by the planner within the reach: " << e.what() << "\n";
  }
  keep(walk, name);
}

void Run::checkWalk(const RandomWalk& walk) {
  const std::string name = "random_walk_" + std::to_string(walk.seed);
  std::optional<config::ScenarioFile> file;
  try {
    file = config::parseScenario(walk.yaml(), name, robot);
  } catch (const InputError& e) {
    ++refused;
    const std::string step = "steps[" + std::to_string(walk.outOfReachStep) + "]", what = e.what();
    const bool named = walk.outOfReachStep >= 0 && what.find(step) != std::string::npos &&
                       what.find("out of leg reach") != std::string::npos;
    if (named) return;
    ++failures;
    std::cout << name << " refused within the reach: " << what << "\n";
    keep(walk, name);
    return;
  }
  if (walk.outOfReachStep >= 0) {
    ++failures;
    std::cout << name << ": steps[" << walk.outOfReachStep << "] beyond the reach (" << walk.outOfReachLimit
              << ") was accepted\n";
    keep(walk, name);
  }
  for (planner::CollocationMode mode : {planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic})
    checkPlan(walk, *file, mode);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

/// Runs the property on walks 1..n; the number of failures.
int runProperty(int n, const std::string& keepDir) {
  const planner::RobotParameters robot = config::loadRobotParameters(WPG_SOURCE_DIR "/models/lola/robot.yaml");
  Run run(robot, keepDir);
  for (int k = 0; k < n; ++k) run.checkWalk(WalkGenerator(static_cast<unsigned>(k + 1), robot).draw());
  std::cout << n << " walks, both collocation modes: " << run.planned << " planned (" << 100.0 * run.planned / n
            << " %), " << run.refused << " refused by the parser (" << 100.0 * run.refused / n << " %), "
            << run.failures << " failures\n";
  for (const Tally& t : run.tallies) {
    std::cout << "  " << t.what << ": " << t.broken << " plans beyond " << t.bound << " " << t.unit << "; worst "
              << t.worst << " " << t.unit << " (" << t.worstCase << ")\n";
  }
  std::cout << "  plan time per step: median " << percentile(run.msPerStep, 0.5) << " ms, 99th percentile "
            << percentile(run.msPerStep, 0.99) << " ms (this machine, now; not a benchmark)\n";
  const bool enough = run.planned >= 0.95 * n;
  if (!enough) std::cout << "fewer than 95 % of the walks planned\n";
  return run.failures + !enough;
}

}  // namespace
}  // namespace wpg::testing

int main(int argc, char** argv) {
  int n = 2000;
  std::string keepDir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--keep" && i + 1 < argc) {
      keepDir = argv[++i];
    } else if (a.find_first_not_of("0123456789") == std::string::npos && !a.empty()) {
      n = std::stoi(a);
    } else {
      std::cerr << "usage: wpg_plan_random_walks [N] [--keep DIR]\n";
      return 2;
    }
  }
  return wpg::testing::runProperty(n, keepDir) == 0 ? 0 : 1;
}
