// The random-walk generator (random_walks.h) keeps to the reach it documents (travel, rise and the
// legs' overlap in two poses of every step, recomputed here from the walk), and the scenario
// parser agrees with it: every walk inside the reach is accepted, every walk the generator took
// beyond the robot's reach on purpose is refused with the step and the limit named. Its stones
// carry their footholds and never overlap at different heights. Seeded; checked from the walks'
// files and numbers, not from the generator's code.

#include "property/random_walks.h"

#include <gtest/gtest.h>

#include "wpg/config/yaml_config.h"
#include "wpg/error.h"

namespace wpg::testing {
namespace {

const Foothold& previous(const RandomWalk& w, std::size_t i, bool left) {
  const Foothold* own = &(left ? w.startLeft : w.startRight);
  for (std::size_t k = 0; k < i; ++k) own = w.steps[k].left == left ? &w.steps[k] : own;
  return *own;
}

bool carries(const Stone& s, const Foothold& f) {
  return f.x > s.low.x() && f.x < s.high.x() && f.y > s.low.y() && f.y < s.high.y() && s.top == f.z;
}

void checkWalk(const RandomWalk& w, const planner::RobotParameters& robot) {
  const WalkReach reach;
  ASSERT_GE(w.steps.size(), 1u);
  ASSERT_LE(w.steps.size(), 30u);
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const Foothold& f = w.steps[i];
    const Foothold& own = previous(w, i, f.left);
    const double travel = std::hypot(f.x - own.x, f.y - own.y), rise = std::abs(f.z - own.z);
    if (static_cast<int>(i) == w.outOfReachStep) {
      EXPECT_TRUE(travel > reach.robotTravel || rise > reach.robotRise) << w.seed << " step " << i;
      continue;
    }
    EXPECT_LE(travel, reach.travel + 1e-12) << w.seed << " step " << i;
    EXPECT_LE(rise, reach.rise + 1e-12) << w.seed << " step " << i;
    const Foothold& stance = i == 0 ? (f.left ? w.startRight : w.startLeft) : w.steps[i - 1];
    EXPECT_GE(stepOverlap(stance, own, f, w.stepHeight, w.pitch, w.roll, robot),
              2.0 * robot.torsoHeightSafety + reach.overlapBeyondSafety)
        << w.seed << " step " << i << ": the legs do not reach";
    EXPECT_GE(f.duration, 0.6);
    EXPECT_LE(f.duration, 1.2);
    EXPECT_GE(f.z, 0.0);
    const bool onStone = std::any_of(w.stones.begin(), w.stones.end(), [&](const Stone& s) { return carries(s, f); });
    EXPECT_TRUE(onStone) << w.seed << " step " << i << " stands on no stone of its height";
  }
  for (std::size_t a = 0; a < w.stones.size(); ++a) {
    for (std::size_t b = a + 1; b < w.stones.size(); ++b) {
      if (w.stones[a].overlaps(w.stones[b])) {
        EXPECT_EQ(w.stones[a].top, w.stones[b].top) << w.seed << ": stones " << a << " and " << b;
      }
    }
  }
}

TEST(WalkGenerator, KeepsToItsReachAndTheParserAgrees) {
  const planner::RobotParameters robot = config::loadRobotParameters(WPG_SOURCE_DIR "/models/lola/robot.yaml");
  int beyond = 0, raisedStarts = 0, leaning = 0;
  for (unsigned seed = 1; seed <= 400; ++seed) {
    const RandomWalk w = WalkGenerator(seed, robot).draw();
    checkWalk(w, robot);
    raisedStarts += w.startLeft.z > 0.0, leaning += w.pitch != 0.0;
    try {
      const config::ScenarioFile file = config::parseScenario(w.yaml(), "walk", robot);
      EXPECT_EQ(w.outOfReachStep, -1) << seed << ": accepted beyond the reach";
      EXPECT_EQ(file.plan.steps.size(), w.steps.size());
    } catch (const InputError& e) {
      ++beyond;
      ASSERT_GE(w.outOfReachStep, 0) << seed << " refused inside the reach: " << e.what();
      EXPECT_NE(std::string(e.what()).find("steps[" + std::to_string(w.outOfReachStep) + "]"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("out of leg reach"), std::string::npos) << e.what();
    }
  }
  // The mix the generator documents: about 3 % beyond the reach, half the starts raised, 30 % leaning.
  EXPECT_GE(beyond, 4);
  EXPECT_LE(beyond, 25);
  EXPECT_NEAR(raisedStarts / 400.0, 0.5, 0.1);
  EXPECT_NEAR(leaning / 400.0, 0.3, 0.1);
}

TEST(WalkGenerator, IsDeterministicPerSeed) {
  const planner::RobotParameters robot = config::loadRobotParameters(WPG_SOURCE_DIR "/models/lola/robot.yaml");
  EXPECT_EQ(WalkGenerator(7, robot).draw().yaml(), WalkGenerator(7, robot).draw().yaml());
  EXPECT_NE(WalkGenerator(7, robot).draw().yaml(), WalkGenerator(8, robot).draw().yaml());
}

}  // namespace
}  // namespace wpg::testing
