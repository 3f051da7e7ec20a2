// The online WPG's handling of footholds found off the plan (issue 30), without a simulation: the
// SIK's reports are fed to OnlinePlanner by hand, tick by tick (1 ms, deterministic pick-up).
#include "wpg/controllers/online_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "wpg/config/yaml_config.h"
#include "wpg/error.h"

namespace wpg::controllers {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
constexpr double kDt = 0.001;  // [s]

struct Walk {
  planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  planner::Scenario scenario = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot).plan;
  ReplanningParameters parameters;
  Walk() { parameters.fromLandedFootholds = true; }
};

/// flat_10_steps with the left foot reported dz [m] off its plan 0.1 s after it landed on its
/// second foothold (step 4, at 1.05 m), ticking to the walk's end. Returns the planner.
std::unique_ptr<OnlinePlanner> walkWithReport(const Walk& w, double dz) {
  auto wpg =
      std::make_unique<OnlinePlanner>(w.scenario, w.robot, planner::PlannerOptions{}, w.parameters, kDt, true, true);
  const double landed = wpg->pattern().feet().stepTime(4);  // step 3 (left, to 1.05 m) has ended
  bool reported = false;
  for (long k = 0; k * kDt <= wpg->pattern().endTime(); ++k) {
    const double t = k * kDt;
    if (!reported && t >= landed + 0.1) {
      wpg->reportFoothold(planner::Side::kLeft, dz, t);
      reported = true;
    }
    wpg->update(t);
  }
  return wpg;
}

// A foothold within reach (2 cm higher, or the paper's 12.5 cm platform) is replanned from: the
// walk keeps its ten steps, the left foot's later footholds unchanged (it stood on the floor, no
// planned box moves).
TEST(OnlinePlanner, AFootholdWithinReachIsReplannedFrom) {
  const Walk w;
  for (const double dz : {0.02, 0.125}) {
    const auto wpg = walkWithReport(w, dz);
    EXPECT_EQ(wpg->statistics().count, 1) << dz;
    EXPECT_EQ(wpg->statistics().refused, 0) << dz;
    const planner::FootMotion& feet = wpg->pattern().feet();
    EXPECT_EQ(feet.stepCount(), w.scenario.steps.size()) << dz;
    ASSERT_EQ(feet.corrections.size(), 1u) << dz;
    EXPECT_NEAR(feet.corrections[0].dz, dz, 1e-12);
  }
}

// A foothold out of the legs' reach (the left foot 0.4 m up, the right on the floor: the replan
// throws UnreachableError, Stage 3.2's z_t,min above its z_t,max) is refused: the plan in force is kept for the step
// under way (step 4, the right foot to 1.35 m), then the left foot closes beside the right one, 0.2 m apart (the
// start's width) with its yaw and height, and the robot stands. The refusal is counted with its time and size.
TEST(OnlinePlanner, AFootholdOutOfReachStopsTheWalkAfterTheStep) {
  const Walk w;
  const auto wpg = walkWithReport(w, 0.4);
  const ReplanStatistics s = wpg->statistics();
  EXPECT_EQ(s.refused, 1);
  EXPECT_EQ(s.count, 1) << "the stopping plan, and nothing after it";
  EXPECT_NEAR(s.refusedDz, 0.4, 1e-12);
  const planner::FootMotion& feet = wpg->pattern().feet();
  EXPECT_TRUE(feet.corrections.empty()) << "the refused correction is not in the plan";
  ASSERT_EQ(feet.stepCount(), 6u) << "steps 0-4 as planned, then the closing step";
  const double end = wpg->pattern().endTime();
  const Eigen::Vector3d left = feet.left.position(end), right = feet.right.position(end);
  EXPECT_NEAR(right.x(), w.scenario.steps[4].target.position.x(), 1e-9) << "m: step 4 as planned";
  EXPECT_NEAR(left.x(), right.x(), 1e-9) << "m: the left foot beside the right";
  EXPECT_NEAR(left.y() - right.y(), 0.2, 1e-9) << "m";
  EXPECT_NEAR(left.z(), right.z(), 1e-12) << "m";
  EXPECT_GE(s.refusedAt, feet.stepTime(4)) << "s: found while step 4 was under way";
  EXPECT_LT(s.refusedAt, feet.stepTime(5)) << "s";
  EXPECT_LT(end, w.scenario.steps.size() * 0.8) << "s: the walk ends earlier than planned";
}

TEST(OnlinePlanner, StoppingStepsCloseTheFeetBesideTheStanceFoot) {
  std::vector<planner::Step> in(3);
  in[2].side = planner::Side::kRight;
  in[2].duration = 0.7;
  const planner::FootPose stance{Eigen::Vector3d(1.0, 2.0, 0.1), M_PI / 2};  // facing +y
  const std::vector<planner::Step> out = stoppingSteps(in, 2, stance, 0.2);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].side, planner::Side::kRight);
  EXPECT_DOUBLE_EQ(out[2].duration, 0.7);
  EXPECT_NEAR((out[2].target.position - Eigen::Vector3d(1.2, 2.0, 0.1)).norm(), 0.0, 1e-12)
      << "m: the right of a foot facing +y is +x";
  EXPECT_DOUBLE_EQ(out[2].target.yaw, M_PI / 2);
  EXPECT_THROW(stoppingSteps(in, 3, stance, 0.2), InvalidArgumentError);
}

}  // namespace
}  // namespace wpg::controllers
