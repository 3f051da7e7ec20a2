// The SIK step (stabiliser + inverse kinematics + sending the targets) does not allocate memory: malloc is counted
// while steps run (this program replaces glibc's malloc with a counting wrapper).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "wpg/config/yaml_config.h"
#include "wpg/controllers/stabilizer.h"

extern "C" void* __libc_malloc(std::size_t);
namespace {
long allocations = 0;
bool counting = false;
}  // namespace
extern "C" void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}

namespace wpg::controllers {
namespace {

TEST(SikStep, DoesNotAllocate) {
  const std::string root = WPG_SOURCE_DIR;
  const planner::RobotParameters robot = config::loadRobotParameters(root + "/models/lola/robot.yaml");
  const planner::Scenario scenario = config::loadScenario(root + "/scenarios/flat_10_steps.yaml", robot);
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, {});
  sim::Simulation sim(root + "/models/lola/lola.xml", {});
  ResolvedRateIk ik(sim.model(), sim.data(), {});
  Stabilizer stabilizer(robot, {});
  const planner::PatternSample sample = pattern.sample(2.0);  // single support
  IkTargets targets;
  auto sikStep = [&] {
    targets.leftFoot.position = sample.left.motion.position;
    targets.rightFoot.position = sample.right.motion.position;
    targets.com = sample.com.position;
    stabilizer.update(sample, sim, 0.001, targets);
    ik.step(targets, 0.001);
    sim.setTargets(ik.actuatorTargets());
  };
  sikStep();  // warm-up
  allocations = 0;
  counting = true;
  for (int k = 0; k < 50; ++k) sikStep();
  counting = false;
  EXPECT_EQ(allocations, 0) << "heap allocations in 50 stabiliser + IK steps";
}

}  // namespace
}  // namespace wpg::controllers
