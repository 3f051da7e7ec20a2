// wpg_plan_random_walks [N] [--keep]: the planner's property on N seeded random walks over stepping
// stones (random_walks.h; default 2000), both collocation modes. Every walk the parser accepts must
// plan, its model ZMP within 25 mm of the planned ZMP every 1 ms and inside the support polygon,
// z_t within its limits at every control point, the soles never below the stones and at least 1 cm
// above every stone edge they pass; every refusal must name the step and the limit the generator
// left on purpose. Prints the counts by property and the worst cases; --keep writes every failing
// walk as a scenario file into the working directory. Exit 1 when a walk fails.
//
// Not a registered test yet: the planner fails it (issue 27; docs/results.md has the counts).

#include <Eigen/Geometry>
#include <fstream>
#include <iostream>
#include <map>

#include "property/random_walks.h"
#include "wpg/config/yaml_config.h"
#include "wpg/error.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::testing {
namespace {

constexpr double kZmpTolerance = 0.025;  // model ZMP against planned [m] (issue 27)
constexpr double kClearance = 0.01;      // over a stone's edge [m]
constexpr double kPenetration = 0.0005;  // a sole point below the surface under it [m]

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

struct Worst {
  double zmp = 0.0, limit = 1e9, clearance = 1e9, penetration = 0.0;
  std::string zmpCase, limitCase, clearanceCase, penetrationCase;
};

/// The feet's clearance: the lowest sole point above the highest surface under a sole that spans
/// an edge (swing only), and the deepest sole point below the surface under it (always) [m].
std::pair<double, double> feetClearance(const planner::WalkingPattern& p, const planner::FootGeometry& g,
                                        const std::vector<Stone>& stones) {
  double clearance = 1e9, penetration = 0.0;
  for (double t = 0.0; t <= p.endTime(); t += 0.005) {
    const planner::PatternSample s = p.sample(t);
    for (const planner::FootSample* f : {&s.left, &s.right}) {
      double lowest = 1e9, highestSurface = -1e9, lowestSurface = 1e9;
      for (const Eigen::Vector3d& q : solePoints(*f, g)) {
        const double h = surface(stones, q.head<2>());
        penetration = std::max(penetration, h - q.z());
        lowest = std::min(lowest, q.z()), highestSurface = std::max(highestSurface, h);
        lowestSurface = std::min(lowestSurface, h);
      }
      if (!f->inContact && highestSurface > lowestSurface + 1e-9)
        clearance = std::min(clearance, lowest - highestSurface);
    }
  }
  return {clearance, penetration};
}

/// Runs the property on walks 1..n; the number of failures.
int runProperty(int n, bool keep) {
  const planner::RobotParameters robot = config::loadRobotParameters(WPG_SOURCE_DIR "/models/lola/robot.yaml");
  int planned = 0, refused = 0, failures = 0;
  std::map<std::string, int> broken;  // plans by the property they break
  Worst worst;
  for (int k = 0; k < n; ++k) {
    const RandomWalk walk = WalkGenerator(static_cast<unsigned>(k + 1)).draw();
    const std::string name = "random_walk_" + std::to_string(walk.seed);
    std::optional<config::ScenarioFile> file;
    try {
      file = config::parseScenario(walk.yaml(), name, robot);
    } catch (const InputError& e) {
      ++refused;
      const std::string step = "steps[" + std::to_string(walk.outOfReachStep) + "]";
      const std::string what = e.what();
      const bool named = walk.outOfReachStep >= 0 && what.find(step) != std::string::npos &&
                         what.find("out of leg reach") != std::string::npos;
      if (!named) std::cout << name << " refused within the reach: " << what << "\n";
      failures += !named;
      continue;
    }
    if (walk.outOfReachStep >= 0) {
      ++failures;
      std::cout << name << ": steps[" << walk.outOfReachStep << "] beyond the reach (" << walk.outOfReachLimit
                << ") was accepted\n";
    }
    for (planner::CollocationMode mode : {planner::CollocationMode::kQuintic, planner::CollocationMode::kCubic}) {
      planner::PlannerOptions options;
      options.collocation = mode;
      const std::string label = name + (mode == planner::CollocationMode::kQuintic ? " quintic" : " cubic");
      try {
        const planner::WalkingPattern p = planner::planWalkingPattern(file->plan, robot, options);
        const planner::ModelZmpCheck z = planner::checkModelZmp(p, robot, 0.001);
        const auto [clearance, penetration] = feetClearance(p, robot.foot, walk.stones);
        const bool ok = z.maxDeviation <= kZmpTolerance && !z.leavesSupport && p.minimumLimitDistance() >= -1e-9 &&
                        clearance >= kClearance && penetration <= kPenetration;
        if (z.maxDeviation > worst.zmp) worst.zmp = z.maxDeviation, worst.zmpCase = label;
        if (p.minimumLimitDistance() < worst.limit) worst.limit = p.minimumLimitDistance(), worst.limitCase = label;
        if (clearance < worst.clearance) worst.clearance = clearance, worst.clearanceCase = label;
        if (penetration > worst.penetration) worst.penetration = penetration, worst.penetrationCase = label;
        broken["model ZMP > 25 mm"] += z.maxDeviation > kZmpTolerance;
        broken["model ZMP outside the support"] += z.leavesSupport;
        broken["torso height beyond a limit"] += p.minimumLimitDistance() < -1e-9;
        broken["edge clearance < 1 cm"] += clearance < kClearance;
        broken["a sole below the surface"] += penetration > kPenetration;
        if (!ok) {
          ++failures;
          std::cout << label << ": model ZMP " << 1e3 * z.maxDeviation << " mm at " << z.timeOfMax << " s"
                    << (z.leavesSupport ? " (leaves the support polygon)" : "") << ", torso-height limit distance "
                    << p.minimumLimitDistance() << " m, clearance " << clearance << " m, penetration " << penetration
                    << " m\n";
          if (keep) std::ofstream(name + ".yaml") << walk.yaml();
        }
        planned += mode == planner::CollocationMode::kQuintic;
      } catch (const std::exception& e) {
        ++failures;
        std::cout << label << " refused by the planner within the reach: " << e.what() << "\n";
        if (keep) std::ofstream(name + ".yaml") << walk.yaml();
      }
    }
  }
  std::cout << n << " walks: " << planned << " planned, " << refused << " refused (" << 100.0 * refused / n
            << " %); worst model ZMP " << 1e3 * worst.zmp << " mm (" << worst.zmpCase << "), torso-height limit "
            << "distance " << worst.limit << " m (" << worst.limitCase << "), edge clearance " << worst.clearance
            << " m (" << worst.clearanceCase << "), penetration " << worst.penetration << " m ("
            << worst.penetrationCase << "); " << failures << " failures\n";
  for (const auto& [what, count] : broken) std::cout << "  " << what << ": " << count << " plans\n";
  if (planned < 0.95 * n) std::cout << "fewer than 95 % of the walks planned\n";
  return failures + (planned < 0.95 * n);
}

}  // namespace
}  // namespace wpg::testing

int main(int argc, char** argv) {
  int n = 2000;
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--keep") {
      keep = true;
    } else if (a.find_first_not_of("0123456789") == std::string::npos && !a.empty()) {
      n = std::stoi(a);
    } else {
      std::cerr << "usage: wpg_plan_random_walks [N] [--keep]\n";
      return 2;
    }
  }
  return wpg::testing::runProperty(n, keep) == 0 ? 0 : 1;
}
