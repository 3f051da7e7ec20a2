// The controller's tick (estimation + stabiliser + IK) and the online planner's side of it do not
// allocate memory: malloc is counted on the calling thread while they run (this program replaces
// glibc's malloc with a counting wrapper; the WPG's own thread allocates freely).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "wpg/config/yaml_config.h"
#include "wpg/controllers/online_planner.h"
#include "wpg/controllers/walking_controller.h"
#include "wpg/sim/sensor_model.h"

extern "C" void* __libc_malloc(std::size_t);
namespace {
thread_local long allocations = 0;
thread_local bool counting = false;
}  // namespace
extern "C" void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}

namespace wpg::controllers {
namespace {

TEST(ControllerTick, DoesNotAllocate) {
  const std::string root = WPG_SOURCE_DIR;
  const planner::RobotParameters robot = config::loadRobotParameters(root + "/models/lola/robot.yaml");
  const config::ScenarioFile file = config::loadScenario(root + "/scenarios/flat_10_steps.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  sim::Simulation sim(root + "/models/lola/lola.xml", {});
  sim::SensorModel sensors(sim, config::loadSensorParameters(root + "/models/lola/sensors.yaml"));
  ControllerParameters parameters;
  parameters.settleTime = 0.01;  // walking after 10 ticks
  WalkingController controller(root + "/models/lola/lola.xml", pattern, robot, parameters);
  auto tick = [&] {  // as the closed loop does (sim/closed_loop.cpp)
    sim.step();
    if (const controllers::SensorReadings* r = sensors.read(sim)) sim.setTargets(controller.step(*r).position);
  };
  for (int k = 0; k < 20; ++k) tick();  // start, settle, first plan samples
  allocations = 0;
  counting = true;
  for (int k = 0; k < 50; ++k) tick();
  counting = false;
  EXPECT_EQ(allocations, 0) << "heap allocations in 50 control ticks (sensor model, estimator, stabiliser, IK)";
}

// Replanning while walking: every tick of a walk with two events (10 replans come into force,
// each picked up after 10 ms; the SIK's thread waits for none of them longer than the WPG needs),
// the online planner's update() allocates nothing on the SIK's thread.
TEST(OnlinePlannerUpdate, DoesNotAllocateOnTheSiksThread) {
  const std::string root = WPG_SOURCE_DIR;
  const planner::RobotParameters robot = config::loadRobotParameters(root + "/models/lola/robot.yaml");
  const config::ScenarioFile file = config::loadScenario(root + "/scenarios/events_shorten_stop.yaml", robot);
  const planner::Scenario& scenario = file.plan;
  OnlinePlanner wpg(scenario, robot, {}, {}, 0.001);
  long ticks = 0, changes = 0;
  allocations = 0;
  for (long k = 0; k * 0.001 <= wpg.pattern().endTime(); ++k, ++ticks) {
    counting = true;
    changes += wpg.update(k * 0.001);
    counting = false;
  }
  EXPECT_EQ(allocations, 0) << "heap allocations in " << ticks << " ticks with " << changes << " replans";
  EXPECT_GE(changes, 5);
  EXPECT_EQ(wpg.statistics().count, changes);
}

}  // namespace
}  // namespace wpg::controllers
