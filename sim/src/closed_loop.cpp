#include "wpg/sim/closed_loop.h"

#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "wpg/planner/online_input.h"

namespace wpg::sim {

void placeOnPlanStart(const planner::WalkingPattern& pattern, Simulation& simulation) {
  const planner::PatternSample first = pattern.sample(0.0);
  const Eigen::Vector3d robot =
      0.5 * (simulation.soleCenter(planner::Side::kLeft) + simulation.soleCenter(planner::Side::kRight));
  const Eigen::Vector3d plan = 0.5 * (first.left.motion.position + first.right.motion.position);
  simulation.translateRobot(Eigen::Vector3d(plan.x() - robot.x(), plan.y() - robot.y(), 0.0));
}

namespace {

std::string controllerModelPath(const ClosedLoopOptions& options, const Simulation& simulation) {
  return options.controllerModel.empty() ? simulation.modelPath() : options.controllerModel;
}

/// The run's statistics of the online WPG.
void addReplanning(const controllers::OnlinePlanner& wpg, RunSummary& summary) {
  const controllers::ReplanStatistics r = wpg.statistics();
  summary.replanning = true;
  summary.replans = r.count;
  summary.missedReplans = r.missed;
  summary.replanMedian = r.median;
  summary.replanMax = r.max;
}

/// The loop of runClosedLoop, with the plan fixed (wpg null) or replanned online.
RunSummary run(const planner::WalkingPattern& pattern, controllers::OnlinePlanner* wpg,
               const planner::RobotParameters& robot, Simulation& simulation, const ClosedLoopOptions& options) {
  placeOnPlanStart(pattern, simulation);
  const ClosedLoopParameters& p = options.parameters;
  controllers::WalkingController controller(controllerModelPath(options, simulation), pattern, robot, p.controller);
  if (wpg && std::abs(wpg->controlPeriod() - controller.period()) > 1e-12) {
    throw InvalidArgumentError("runClosedLoop: the online planner's control period " +
                               std::to_string(wpg->controlPeriod()) + " s is not the controller's " +
                               std::to_string(controller.period()) + " s");
  }
  const int substeps = static_cast<int>(std::lround(controller.period() / simulation.timestep()));
  if (substeps < 1 || std::abs(substeps * simulation.timestep() - controller.period()) > 1e-12) {
    throw InputError("runClosedLoop: the control period " + std::to_string(controller.period()) +
                     " s is not a multiple of the simulation's time step");
  }
  SensorModel sensors(simulation, options.sensors);
  ActuatorDelay actuators(options.sensors.actuatorDelay,
                          Eigen::Map<const Eigen::VectorXd>(simulation.data().ctrl, simulation.model().nu));
  RunMetrics metrics(simulation, pattern, p.controller.stabilizer.minLoad);
  DisturbanceSchedule disturbances(simulation.world().disturbances, simulation);
  bool started = false;  // the controller has ticked: its plan time is the last tick's
  double fallPlanTime = 0.0;

  const planner::WalkingPattern* plan = &pattern;
  auto stopTime = [&] { return options.until >= 0.0 ? options.until : plan->endTime() + p.holdTime; };
  const auto wallStart = std::chrono::steady_clock::now();
  const double simStart = simulation.time();
  FallStatus fall;
  // A tick: the physics steps (the servos hold the targets they have), the sensors are read
  // (MuJoCo evaluates them at the start of a step: they show the state one time step old, which
  // is the loop's one tick of I/O latency), the controller answers, the targets go out.
  while (true) {
    if (started) disturbances.apply(controller.planTime() + controller.period(), simulation, sensors);
    started = true;
    for (int k = 0; k < substeps; ++k) simulation.step();
    const controllers::SensorReadings& readings = sensors.read(simulation);
    const controllers::JointCommands& commands = controller.step(readings);
    if (options.onTick) options.onTick(readings, commands);
    simulation.setTargets(actuators.pass(commands.position));

    const double t = controller.planTime();
    if (t < -1e-9) continue;
    if (wpg && wpg->update(t)) {  // in force from the next tick
      plan = &wpg->pattern();
      controller.replacePattern(*plan);
      metrics.replanned(*plan);
    }
    metrics.record(t, controller.sample(), controller, simulation);
    disturbances.record(t, metrics.torsoError(), simulation);
    if (options.onStep) {
      options.onStep({t, &controller.sample(), &controller.targets(), &controller, &readings, &simulation, stopTime()});
    }
    fall = simulation.checkFall(p.fall);
    if (fall.fallen()) fallPlanTime = t;
    if (fall.fallen() || t >= stopTime() - 1e-9) break;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  RunSummary summary = metrics.summary();
  summary.fall = fall;
  const double settle = p.controller.settleTime;
  summary.simulatedTime = std::max(0.0, simulation.time() - simStart - settle);
  if (fall.fallen()) summary.fall.time = std::max(0.0, fall.time - simStart - settle);
  summary.realTimeFactor = (simulation.time() - simStart) / wall;
  summary.plannedTime = plan->endTime();
  summary.disturbances = disturbances.outcomes(fall, fallPlanTime);
  if (wpg) addReplanning(*wpg, summary);
  return summary;
}

}  // namespace

RunSummary runClosedLoop(const planner::WalkingPattern& pattern, const planner::RobotParameters& robot,
                         Simulation& simulation, const ClosedLoopOptions& options) {
  return run(pattern, nullptr, robot, simulation, options);
}

RunSummary runScenario(const planner::Scenario& scenario, const planner::RobotParameters& robot,
                       const planner::PlannerOptions& options, Simulation& simulation, const ClosedLoopOptions& loop,
                       bool replan, std::optional<planner::WalkingPattern>* walked) {
  if (!replan && !planner::needsReplanning(scenario)) {
    planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, options);
    const RunSummary r = runClosedLoop(pattern, robot, simulation, loop);
    if (walked) walked->emplace(std::move(pattern));
    return r;
  }
  controllers::OnlinePlanner wpg(scenario, robot, options, loop.parameters.controller.replanning,
                                 controllers::RobotModel(controllerModelPath(loop, simulation)).get().opt.timestep);
  const RunSummary r = runClosedLoop(wpg, robot, simulation, loop);
  if (walked) walked->emplace(wpg.pattern());
  return r;
}

RunSummary runClosedLoop(controllers::OnlinePlanner& wpg, const planner::RobotParameters& robot, Simulation& simulation,
                         const ClosedLoopOptions& options) {
  return run(wpg.pattern(), &wpg, robot, simulation, options);
}

}  // namespace wpg::sim
