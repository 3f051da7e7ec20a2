#pragma once
// Seeded random walks over stepping stones, as scenario files (wpg-scenario 1), for the planner's
// property test. The generator knows nothing of the planner but the file format, the robot's
// reach numbers and one function of the planner's public API, the joint limits' torso heights of
// one leg (planner::torsoHeightLimits, eqs. (1)-(3)); it draws inside its own reach (below),
// checks that reach itself, and in a few walks deliberately leaves it by one step, which the
// parser must refuse.
//
// | drawn                         | range                                   | unit |
// |-------------------------------|-----------------------------------------|------|
// | steps                         | 1 .. 30                                 | -    |
// | start: feet apart sideways    | 0.18 .. 0.30                            | m    |
// | start height                  | 0 (half the walks) or 0.02 .. 0.15      | m    |
// | foothold in the stance frame  | x -0.30 .. 0.45, y 0.17 + 0.3 |dyaw| .. 0.40 | m |
// | yaw change to the stance foot | -0.30 .. 0.30                           | rad  |
// | height change to the stance   | 0 (40 %) or -0.15 .. 0.15               | m    |
// | swing foot's travel           | <= 0.70 (the robot's reach: 0.80)       | m    |
// | height change of a foot       | <= 0.22 (the robot's reach: 0.25)       | m    |
// | the legs (two poses per step) | overlap of both legs' torso heights >= 2 z_t,safety + 0.01 (stepOverlap) | m |
// | step duration                 | 0.6 .. 1.2                              | s    |
// | step height (Delta z_step)    | 0.03 .. 0.08                            | m    |
// | lean (30 % of the walks)      | pitch -0.3 .. 0.3, roll -0.2 .. 0.2     | rad  |
// | out of reach (3 % of walks)   | one step beyond the robot's reach: travel > 0.80 or rise > 0.25 | m |
//
// The legs' reach (stepOverlap): the torso heights that each leg's knee, ankle and hip limits
// allow (torsoHeightLimits in the leg's sagittal plane, both soles flat, the torso leaning as the
// walk does) overlap by the planner's safety margins and 1 cm more, in two poses of every step:
// the double support after it (the torso 25 %, 50 % or 75 % of the way from the stance foot to the
// new foothold), and the swing foot at its highest (Stage 1's z_F,max anywhere along its travel, the
// torso within 0.1 m of the stance foot). A real robot cannot stand or swing where they do not.
//
// The lateral bound keeps the soles apart whatever the yaw change (|dyaw| <= 0.3 turns a sole's
// corner sideways by at most 0.14 m * sin 0.3 < 0.3 |dyaw|). Every foothold stands on a stone: an
// axis-aligned box from the ground (z = 0) to the foothold's height, 3 cm wider than the turned
// sole on every side. Stones that overlap have one height (a foothold on an existing stone takes
// its height); a step whose stone would overlap stones of other heights is drawn again.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "wpg/planner/kinematic_limits.h"
#include "wpg/planner/robot_parameters.h"

namespace wpg::testing {

struct Stone {
  Eigen::Vector2d low, high;  ///< xy extents [m]
  double top = 0.0;           ///< [m]
  bool overlaps(const Stone& o) const {
    return low.x() < o.high.x() && o.low.x() < high.x() && low.y() < o.high.y() && o.low.y() < high.y();
  }
};

struct Foothold {
  bool left = true;
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0, duration = 0.0;
};

/// A generated walk and what the generator knows about it.
struct RandomWalk {
  unsigned seed = 0;
  Foothold startLeft, startRight;
  std::vector<Foothold> steps;
  std::vector<Stone> stones;
  double stepHeight = 0.0, finalDoubleSupport = 0.0, pitch = 0.0, roll = 0.0;
  int outOfReachStep = -1;  ///< the step drawn beyond the reach on purpose, or -1
  std::string outOfReachLimit;
  std::string yaml() const;
};

/// The generator's reach, checked on every step it draws (inside the robot's), and the robot's
/// (models/lola/robot.yaml: reach), which its out-of-reach steps exceed [m].
struct WalkReach {
  double travel = 0.70, rise = 0.22;
  double robotTravel = 0.80, robotRise = 0.25;
  double overlapBeyondSafety = 0.01;  ///< of the legs' torso heights, beyond 2 z_t,safety [m]
};

/// The overlap of the torso heights that the legs on the flat soles a and b allow (their knee,
/// ankle and hip limits, planner::torsoHeightLimits in each leg's sagittal plane), the torso above
/// `torso`, turned to psi and leaning by pitch and roll [m]; -1 where a leg does not reach.
inline double legsOverlapAt(const Foothold& a, const Foothold& b, const Eigen::Vector2d& torso, double psi,
                            double pitch, double roll, const planner::RobotParameters& robot) {
  const Eigen::Vector3d lean(std::sin(pitch) * std::cos(roll), -std::sin(roll), std::cos(pitch) * std::cos(roll));
  const Eigen::Vector3d axis(std::cos(psi) * lean.x() - std::sin(psi) * lean.y(),
                             std::sin(psi) * lean.x() + std::cos(psi) * lean.y(), lean.z());
  double zMin = -1e9, zMax = 1e9;
  for (const Foothold* f : {&a, &b}) {
    const Eigen::Vector2d u(std::cos(f->yaw), std::sin(f->yaw));
    planner::SagittalLeg leg;  // the sole flat: the toe tip half a foot ahead of the sole's centre
    leg.x_F = u.dot(Eigen::Vector2d(f->x, f->y)) + 0.5 * robot.foot.length, leg.z_F = f->z;
    leg.phi_t = std::atan2(axis.x() * u.x() + axis.y() * u.y(), axis.z());
    leg.x_t = u.dot(torso);
    const planner::HeightLimits h = planner::torsoHeightLimits(leg, robot.leg);
    if (!h.feasible) return -1.0;
    zMin = std::max(zMin, h.zMin), zMax = std::min(zMax, h.zMax);
  }
  return zMax - zMin;
}

/// The least overlap (legsOverlapAt) over the two poses of a step from `own` to `f` beside
/// `stance` [m]: the double support after it, the torso 25 %, 50 % or 75 % of the way from the
/// stance foot to f; and the swing foot at its highest, anywhere along its travel (0, 25, 50, 75,
/// 100 %), at the higher foothold + Delta z_step + (L_foot / 2) 0.1 L_step (Stage 1's z_F,max, the
/// paper's rule), the torso within 0.1 m of the stance foot along its yaw.
inline double stepOverlap(const Foothold& stance, const Foothold& own, const Foothold& f, double stepHeight,
                          double pitch, double roll, const planner::RobotParameters& robot) {
  double least = 1e9;
  const Eigen::Vector2d s(stance.x, stance.y), target(f.x, f.y), from(own.x, own.y);
  for (double share : {0.25, 0.5, 0.75}) {
    const Eigen::Vector2d torso = (1.0 - share) * s + share * target;
    least = std::min(least, legsOverlapAt(stance, f, torso, 0.5 * (stance.yaw + f.yaw), pitch, roll, robot));
  }
  Foothold peak = f;
  const double travel = (target - from).norm();
  peak.z = std::max(own.z, f.z) + stepHeight + 0.5 * robot.foot.length * 0.1 * travel;
  const Eigen::Vector2d along(std::cos(stance.yaw), std::sin(stance.yaw));
  for (double share : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    peak.x = own.x + share * (f.x - own.x), peak.y = own.y + share * (f.y - own.y);
    peak.yaw = own.yaw + share * (f.yaw - own.yaw);
    for (double offset : {-0.1, 0.0, 0.1}) {
      const Eigen::Vector2d torso = s + offset * along;
      least = std::min(least, legsOverlapAt(stance, peak, torso, 0.5 * (stance.yaw + peak.yaw), pitch, roll, robot));
    }
  }
  return least;
}

class WalkGenerator {
 public:
  WalkGenerator(unsigned seed, const planner::RobotParameters& robot) : rng_(seed), seed_(seed), robot_(robot) {}
  RandomWalk draw();

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  Stone stoneUnder(const Foothold& f) const;
  std::optional<Foothold> nextFoothold(const RandomWalk& w, bool left, bool outOfReach);
  bool legsReach(const RandomWalk& w, const Foothold& stance, const Foothold& own, const Foothold& f) const {
    const double needed = 2.0 * robot_.torsoHeightSafety + reach_.overlapBeyondSafety;
    return stepOverlap(stance, own, f, w.stepHeight, w.pitch, w.roll, robot_) >= needed;
  }
  std::mt19937_64 rng_;
  unsigned seed_;
  const planner::RobotParameters& robot_;
  WalkReach reach_;
};

inline Stone WalkGenerator::stoneUnder(const Foothold& f) const {
  const double halfLength = 0.138, halfWidth = 0.08, margin = 0.03;  // LOLA's sole (robot.yaml)
  const double c = std::abs(std::cos(f.yaw)), s = std::abs(std::sin(f.yaw));
  const Eigen::Vector2d half(c * halfLength + s * halfWidth + margin, s * halfLength + c * halfWidth + margin);
  return {Eigen::Vector2d(f.x, f.y) - half, Eigen::Vector2d(f.x, f.y) + half, f.z};
}

/// The next foothold of the `left` (or right) foot, placed in the other (stance) foot's frame; empty
/// when 20 draws found none that fits the stones and the reach.
inline std::optional<Foothold> WalkGenerator::nextFoothold(const RandomWalk& w, bool left, bool outOfReach) {
  const Foothold& stance = w.steps.empty() ? (left ? w.startRight : w.startLeft) : w.steps.back();
  const Foothold* own = &(left ? w.startLeft : w.startRight);
  for (const Foothold& f : w.steps) own = f.left == left ? &f : own;
  for (int attempt = 0; attempt < 20; ++attempt) {
    Foothold f;
    f.left = left, f.duration = uniform(0.6, 1.2);
    const double dyaw = uniform(-0.3, 0.3);
    const double ahead = outOfReach ? uniform(0.9, 1.1) : uniform(-0.30, 0.45);
    const double side = (left ? 1.0 : -1.0) * uniform(0.17 + 0.3 * std::abs(dyaw), 0.40);
    f.yaw = stance.yaw + dyaw;
    f.x = stance.x + std::cos(stance.yaw) * ahead - std::sin(stance.yaw) * side;
    f.y = stance.y + std::sin(stance.yaw) * ahead + std::cos(stance.yaw) * side;
    f.z = stance.z + (chance(0.4) ? 0.0 : uniform(-0.15, 0.15));
    if (outOfReach && chance(0.5)) f.x = own->x, f.y = own->y, f.z = own->z + uniform(0.28, 0.35);
    Stone stone = stoneUnder(f);
    std::vector<double> tops;
    for (const Stone& s : w.stones)
      if (s.overlaps(stone)) tops.push_back(s.top);
    if (!tops.empty() && std::any_of(tops.begin(), tops.end(), [&](double t) { return t != tops[0]; })) continue;
    if (!tops.empty() && !outOfReach) f.z = tops[0];
    const double travel = std::hypot(f.x - own->x, f.y - own->y), rise = std::abs(f.z - own->z);
    const bool within = travel <= reach_.travel && rise <= reach_.rise && legsReach(w, stance, *own, f);
    const bool beyond = travel > reach_.robotTravel || rise > reach_.robotRise;
    if (f.z < 0.0 || (!outOfReach && !within) || (outOfReach && (!beyond || !tops.empty()))) continue;
    return f;
  }
  return std::nullopt;
}

inline RandomWalk WalkGenerator::draw() {
  RandomWalk w;
  w.seed = seed_;
  const double apart = uniform(0.18, 0.30), z0 = chance(0.5) ? 0.0 : uniform(0.02, 0.15);
  w.startLeft = {true, 0.0, 0.5 * apart, z0, 0.0, 0.0};
  w.startRight = {false, 0.0, -0.5 * apart, z0, 0.0, 0.0};
  w.stones = {stoneUnder(w.startLeft), stoneUnder(w.startRight)};
  if (z0 > 0.0) w.stones = {{w.stones[1].low, w.stones[0].high, z0}};
  w.stepHeight = uniform(0.03, 0.08), w.finalDoubleSupport = uniform(0.5, 1.5);
  if (chance(0.3)) w.pitch = uniform(-0.3, 0.3), w.roll = uniform(-0.2, 0.2);
  const int n = std::uniform_int_distribution<int>(1, 30)(rng_);
  const int beyond = chance(0.03) ? std::uniform_int_distribution<int>(0, n - 1)(rng_) : -1;
  bool left = chance(0.5);
  for (int i = 0; i < n; ++i, left = !left) {
    std::optional<Foothold> f = nextFoothold(w, left, i == beyond);
    if (!f) break;  // boxed in by the stones: the walk ends here
    if (i == beyond) {
      w.outOfReachStep = i;
      const Foothold* own = &(left ? w.startLeft : w.startRight);
      for (const Foothold& g : w.steps) own = g.left == left ? &g : own;
      w.outOfReachLimit = std::abs(f->z - own->z) > reach_.robotRise ? "height change" : "travel";
    }
    w.steps.push_back(*f);
    w.stones.push_back(stoneUnder(*f));
    if (i == beyond) break;  // the walk is refused at this step; nothing after it matters
  }
  return w;
}

inline std::string RandomWalk::yaml() const {
  std::ostringstream o;
  o.precision(10);
  auto pose = [&o](const Foothold& f) { o << "x: " << f.x << ", y: " << f.y << ", z: " << f.z << ", yaw: " << f.yaw; };
  o << "format: wpg-scenario 1\nname: random_walk_" << seed << "\nstep_height: " << stepHeight
    << "\nfinal_double_support: " << finalDoubleSupport << "\ntorso: {pitch: " << pitch << ", roll: " << roll
    << "}\nstart:\n  left: ";
  o << "{", pose(startLeft), o << "}\n  right: {", pose(startRight), o << "}\nsteps:\n";
  for (const Foothold& f : steps) {
    o << "  - {side: " << (f.left ? "left" : "right") << ", ";
    pose(f), o << ", duration: " << f.duration << "}\n";
  }
  const bool raised = std::any_of(stones.begin(), stones.end(), [](const Stone& s) { return s.top > 0.0; });
  if (raised) o << "terrain:\n";
  for (std::size_t i = 0; i < stones.size(); ++i) {
    if (stones[i].top <= 0.0) continue;
    const Eigen::Vector2d c = 0.5 * (stones[i].low + stones[i].high), size = stones[i].high - stones[i].low;
    o << "  - {name: stone_" << i << ", center: [" << c.x() << ", " << c.y() << ", " << 0.5 * stones[i].top
      << "], size: [" << size.x() << ", " << size.y() << ", " << stones[i].top << "]}\n";
  }
  return o.str();
}

}  // namespace wpg::testing
