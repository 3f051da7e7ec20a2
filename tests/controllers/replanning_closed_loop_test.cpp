// Replanning in the closed loop (issue 14): the WPG online beside the SIK, on the compliant robot
// with LOLA's sensors.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "wpg/config/yaml_config.h"
#include "wpg/sim/closed_loop.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
constexpr double kDegrees = 180.0 / M_PI;

struct Fixture {
  planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  ClosedLoopOptions options;
  Fixture() {
    options.parameters = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
    options.sensors = config::loadSensorParameters(kRoot + "/models/lola/sensors.yaml");
    options.controllerModel = kRoot + "/models/lola/lola.xml";
  }
  planner::Scenario scenario(const std::string& name) const {
    return config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", robot).plan;
  }
  /// (The replanning scenarios have no terrain errors and no disturbances: the planned terrain is the world's.)
  RunSummary run(const planner::Scenario& s, bool replan, const ClosedLoopOptions& o) const {
    Simulation sim(kRoot + "/models/lola/lola_elastic.xml", World{s.terrain, {}}, {}, robotStart(s));
    return runScenario(s, robot, {}, sim, o, replan);
  }
};

double torsoError(const RunSummary& r) { return std::max(r.maxTorsoRollError, r.maxTorsoPitchError); }

// The WPG replanning at every step's start and every 0.6 s with the scenario unchanged gives the
// walk it gives planned once: each replan moves the plan by less than 0.04 mm (planner test), and
// the run's torso error and ZMP tracking keep within 0.05 deg and 1 mm of it (the README's tables
// resolve 0.01 deg and 0.1 mm; the closed loop magnifies small plan changes, see README).
TEST(ReplanningClosedLoop, UnchangedInputWalksAsPlannedOnce) {
  const Fixture f;
  const planner::Scenario s = f.scenario("flat_10_steps");
  const RunSummary once = f.run(s, false, f.options);
  const RunSummary online = f.run(s, true, f.options);
  ASSERT_FALSE(online.fall.fallen()) << online.fall.detail;
  EXPECT_FALSE(once.replanning);
  EXPECT_TRUE(online.replanning);
  EXPECT_GE(online.replans, 10);  // at least one per step
  EXPECT_EQ(online.missedReplans, 0);
  EXPECT_NEAR(online.plannedTime, once.plannedTime, 1e-9);
  EXPECT_NEAR(torsoError(online) * kDegrees, torsoError(once) * kDegrees, 0.05);
  EXPECT_NEAR(online.zmpTrackingRms, once.zmpTrackingRms, 1e-3);
  EXPECT_NEAR(online.maxLandingError, once.maxLandingError, 1e-3);
  EXPECT_GT(online.replanMax, 0.0);
  EXPECT_LE(online.replanMedian, online.replanMax);
}

// The online WPG keeps only the recent past of its plan in force: at the end of command_walk the
// plan in force starts after the walk's middle, and a run that keeps the whole walk instead (as
// `wpg compare` asks for) is the same run bit for bit: nothing the loop reads is lost.
TEST(ReplanningClosedLoop, ThePlanInForceForgetsThePastWithoutChangingTheRun) {
  const Fixture f;
  const planner::Scenario s = f.scenario("command_walk");
  RunSummary r[2];
  double start[2] = {0.0, 0.0}, end = 0.0;
  for (int keep = 0; keep < 2; ++keep) {
    Simulation sim(kRoot + "/models/lola/lola_elastic.xml", World{s.terrain, {}}, {}, robotStart(s));
    ScenarioLoop run(s, f.robot, {}, sim, f.options, false, keep == 1);
    while (run.loop().tick()) {
    }
    r[keep] = run.loop().summary();
    start[keep] = run.pattern().startTime(), end = run.pattern().endTime();
  }
  ASSERT_FALSE(r[0].fall.fallen()) << r[0].fall.detail;
  EXPECT_GT(start[0], 0.5 * end) << "s";
  EXPECT_EQ(start[1], 0.0);
  EXPECT_EQ(r[0].zmpTrackingRmsSupport, r[1].zmpTrackingRmsSupport);
  EXPECT_EQ(r[0].maxTorsoRollError, r[1].maxTorsoRollError);
  EXPECT_EQ(r[0].maxTorsoErrorUp, r[1].maxTorsoErrorUp);
  EXPECT_EQ(r[0].replans, r[1].replans);
}

// The deterministic mode (tests, CI): the same run twice is the same, bit for bit, whatever the
// WPG's thread took; the asynchronous mode (plans in force when ready) walks the same events to the
// same end without a fall.
TEST(ReplanningClosedLoop, DeterministicRunsRepeatAndAsynchronousOnesWalk) {
  const Fixture f;
  const planner::Scenario s = f.scenario("events_shorten_stop");
  const RunSummary a = f.run(s, false, f.options), b = f.run(s, false, f.options);
  ASSERT_FALSE(a.fall.fallen()) << a.fall.detail;
  EXPECT_EQ(a.replans, b.replans);
  EXPECT_EQ(torsoError(a), torsoError(b));
  EXPECT_EQ(a.zmpTrackingRms, b.zmpTrackingRms);
  EXPECT_EQ(a.minAnkleReserve, b.minAnkleReserve);
  EXPECT_NEAR(a.plannedTime, 6.1, 1e-9);  // 0.3 s weight shift, six steps of 0.8 s, 1 s standing

  ClosedLoopOptions async = f.options;
  async.parameters.controller.replanning.asynchronous = true;
  const RunSummary c = f.run(s, false, async);
  EXPECT_FALSE(c.fall.fallen()) << c.fall.detail;
  EXPECT_GE(c.replans, 5);
  EXPECT_NEAR(c.plannedTime, 6.1, 1e-9);
}

// An event that comes too late (it changes a step that has begun) stops the run with an error
// naming the event's time and the step.
TEST(ReplanningClosedLoop, AnEventTooLateIsAnError) {
  const Fixture f;
  planner::Scenario s = f.scenario("events_shorten_stop");
  s.events.resize(1);
  s.events[0].time = 3.0;  // step 3 began at 2.7 s
  EXPECT_THROW(f.run(s, false, f.options), InvalidArgumentError);
}

// Issue 30: with from_landed_footholds on, a 2 cm box under the 4th step (left) that the plan does
// not know is found from the SIK's own sensors and the walk replanned once with the left foot
// there (within 3 mm: the nominal leg kinematics against the elastic robot), the robot walks;
// on flat ground nothing is corrected (no replan: the estimate keeps within the 5 mm threshold).
TEST(ReplanningClosedLoop, AFootholdFoundHigherThanPlannedIsReplannedFrom) {
  const Fixture f;
  ClosedLoopOptions o = f.options;
  o.parameters.controller.replanning.fromLandedFootholds = true;
  planner::Scenario s = f.scenario("flat_10_steps");
  const planner::TerrainBox real{"surprise", Eigen::Vector3d(1.05, 0.12, 0.01), Eigen::Vector3d(0.4, 0.24, 0.02)};
  {
    Simulation sim(kRoot + "/models/lola/lola_elastic.xml", World{{real}, {}}, {}, robotStart(s));
    std::optional<planner::WalkingPattern> walked;
    const RunSummary r = runScenario(s, f.robot, {}, sim, o, false, &walked);
    ASSERT_FALSE(r.fall.fallen()) << r.fall.detail;
    EXPECT_EQ(r.replans, 1);
    ASSERT_TRUE(walked);
    ASSERT_EQ(walked->feet().corrections.size(), 1u);
    EXPECT_EQ(walked->feet().corrections[0].side, planner::Side::kLeft);
    EXPECT_NEAR(walked->feet().corrections[0].dz, 0.02, 0.003);
  }
  const RunSummary flat = f.run(s, false, o);
  ASSERT_FALSE(flat.fall.fallen()) << flat.fall.detail;
  EXPECT_EQ(flat.replans, 0);
}

// Issue 30, item 3: the ground the controller believes under each foot (WalkingController::
// believedGround, logged and drawn) beside the world's (groundHeight). On flat ground it stays
// within 3 mm of the floor for the whole walk (the early touches of a few mm, not the toe-off's
// rising sole centre); on the unknown 2 cm box the world's ground under the standing left foot is
// the box's top (1 mm).
TEST(ReplanningClosedLoop, TheBelievedGroundBesideTheWorlds) {
  const Fixture f;
  for (const char* name : {"flat_10_steps", "unknown_box_under_foot"}) {
    const planner::Scenario s = f.scenario(name);
    const config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/" + name + ".yaml", f.robot);
    Simulation sim(kRoot + "/models/lola/lola_elastic.xml", file.world, {}, robotStart(s));
    ClosedLoopOptions o = f.options;
    double flatWorst = 0.0, boxTrue = -1.0;
    o.onStep = [&](const StepRecord& r) {
      const Eigen::Vector3d left = r.simulation->soleCenter(planner::Side::kLeft);
      const double world = groundHeight(r.simulation->world(), left.x(), left.y());
      if (std::string(name) == "flat_10_steps") {
        for (double g : r.controller->believedGround()) flatWorst = std::max(flatWorst, std::abs(g));
        EXPECT_EQ(world, 0.0);
      } else if (r.plan->left.inContact && std::abs(left.x() - 1.05) < 0.01) {
        boxTrue = world;
      }
    };
    const RunSummary r = runScenario(s, f.robot, {}, sim, o, false);
    ASSERT_FALSE(r.fall.fallen()) << name;
    if (std::string(name) == "flat_10_steps") {
      EXPECT_LT(flatWorst, 0.003) << "m";
    } else {
      EXPECT_NEAR(boxTrue, 0.02, 1e-3) << "m";
    }
  }
}

// Issue 30, item 2 (GroundFrame): the paper's platform 2 cm lower than planned (cubic and quintic,
// the shipped controller). A late search ends with the foot's target above it, and without the
// measurement from the other foot the robot believed the top at the plan's 12.5 cm (20 mm off) all
// the way along it. Now every standing foot's belief is within 3 mm of the world's ground under it
// (the nominal leg kinematics against the elastic robot, chained over the platform's footholds)
// from the first measurement on, on the platform and on the floor after it; and the two feet step
// down no harder than flat_10_steps' feet land (its largest F/T normal force; without the frame
// the first step down's was 1.1 times it, with the own yaw anchor 3.3 times).
TEST(ReplanningClosedLoop, OnAPlatformLowerThanPlannedTheBeliefFollowsTheWorld) {
  const Fixture f;
  auto largestForce = [](double from, double to, double& largest) {
    return [from, to, &largest](const StepRecord& r) {
      if (r.plan->t < from || r.plan->t > to) return;
      for (const controllers::FootReading& foot : r.readings->feet) largest = std::max(largest, foot.force.z());
    };
  };
  double flat = 0.0;
  ClosedLoopOptions o = f.options;
  o.onStep = largestForce(0.0, 1e9, flat);
  ASSERT_FALSE(f.run(f.scenario("flat_10_steps"), false, o).fall.fallen());
  for (const planner::CollocationMode mode : {planner::CollocationMode::kCubic, planner::CollocationMode::kQuintic}) {
    config::ScenarioFile file = config::loadScenario(kRoot + "/scenarios/platform_12_5cm.yaml", f.robot);
    file.world.terrain[0].center.z() -= 0.02;
    planner::PlannerOptions p;
    p.collocation = mode;
    const planner::WalkingPattern pattern = planner::planWalkingPattern(file.plan, f.robot, p);
    Simulation sim(kRoot + "/models/lola/lola_elastic.xml", file.world, {}, robotStart(file.plan));
    double worst = 0.0, worstTime = 0.0, stepDown = 0.0;
    int onPlatform = 0;
    const auto force = largestForce(8.8, 10.4, stepDown);  // the plan's two steps down: 8.4-9.1 s, 9.4-10.1 s
    o.onStep = [&](const StepRecord& r) {
      force(r);
      if (r.plan->doubleSupport || r.plan->t < 4.8) return;  // single support, after the first landing on top
      for (int side = 0; side < 2; ++side) {
        const bool left = side == 0;
        if (!(left ? r.plan->left : r.plan->right).inContact) continue;
        const Eigen::Vector3d sole = r.simulation->soleCenter(left ? planner::Side::kLeft : planner::Side::kRight);
        const double world = groundHeight(r.simulation->world(), sole.x(), sole.y());
        const double e = std::abs(r.controller->believedGround()[side] - world);
        if (e > worst) worst = e, worstTime = r.plan->t;
        onPlatform += world > 0.1;
      }
    };
    const RunSummary r = runClosedLoop(pattern, f.robot, sim, o);
    ASSERT_FALSE(r.fall.fallen()) << r.fall.detail;
    EXPECT_GT(onPlatform, 2000) << "ticks standing on the platform";
    EXPECT_LT(worst, 0.003) << "m, at " << worstTime << " s";
    EXPECT_LT(stepDown, flat) << "N";
    RecordProperty(std::string(mode == planner::CollocationMode::kCubic ? "cubic" : "quintic") + "_step_down_N",
                   std::to_string(stepDown));
  }
  RecordProperty("flat_landing_N", std::to_string(flat));
}

}  // namespace
}  // namespace wpg::sim
