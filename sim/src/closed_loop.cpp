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
  summary.refusedReplans = r.refused;
  summary.refusedAt = r.refusedAt;
  summary.refusedDz = r.refusedDz;
  summary.replanMedian = r.median;
  summary.replanMax = r.max;
}

/// The loop's period in physics steps; InputError unless the control period is a multiple of the time step.
int substepsOf(double period, const Simulation& simulation) {
  const int substeps = static_cast<int>(std::lround(period / simulation.timestep()));
  if (substeps < 1 || std::abs(substeps * simulation.timestep() - period) > 1e-12) {
    throw InputError("runClosedLoop: the control period " + std::to_string(period) +
                     " s is not a multiple of the simulation's time step");
  }
  return substeps;
}

}  // namespace

struct ClosedLoop::State {
  State(const planner::WalkingPattern& pattern, controllers::OnlinePlanner* wpg, const planner::RobotParameters& robot,
        Simulation& simulation, const ClosedLoopOptions& options)
      : options(options),
        simulation((placeOnPlanStart(pattern, simulation), simulation)),
        wpg(wpg),
        controller(controllerModelPath(options, simulation), pattern, robot, options.parameters.controller),
        substeps(substepsOf(controller.period(), simulation)),
        sensors(simulation, options.sensors),
        initialTargets(simulation.targets()),
        actuators(options.sensors.actuatorDelay, initialTargets),
        metrics(simulation, pattern, options.parameters.controller.stabilizer.minLoad, options.parameters.violations),
        disturbances(simulation.world().disturbances, simulation),
        plan(&pattern),
        simStart(simulation.time()) {
    simulation.setDrives(options.sensors.drives);
    simulation.setSolePads(options.sensors.solePads);
    if (wpg && std::abs(wpg->controlPeriod() - controller.period()) > 1e-12) {
      throw InvalidArgumentError("runClosedLoop: the online planner's control period " +
                                 std::to_string(wpg->controlPeriod()) + " s is not the controller's " +
                                 std::to_string(controller.period()) + " s");
    }
  }
  double stopTime() const {
    return options.until >= 0.0 ? options.until : plan->endTime() + options.parameters.holdTime;
  }

  const ClosedLoopOptions& options;
  Simulation& simulation;
  controllers::OnlinePlanner* wpg;
  controllers::WalkingController controller;
  int substeps;
  SensorModel sensors;
  Eigen::VectorXd initialTargets;  // what the servos hold until the controller's first command
  ActuatorDelay actuators;
  RunMetrics metrics;
  DisturbanceSchedule disturbances;
  const planner::WalkingPattern* plan;
  const controllers::SensorReadings* readings = nullptr;
  const controllers::JointCommands* commands = nullptr;
  bool ticked = false;   // the loop has ticked
  bool started = false;  // the controller has ticked (it had its first reading): its plan time is the last tick's
  bool ended = false;
  double fallPlanTime = 0.0;
  FallStatus fall;
  double simStart;
  // The run's wall-clock span, from its first tick to its end (or now): two clock reads a run,
  // none per tick.
  std::chrono::steady_clock::time_point wallStart, wallEnd;
};

ClosedLoop::ClosedLoop(const planner::WalkingPattern& pattern, controllers::OnlinePlanner* wpg,
                       const planner::RobotParameters& robot, Simulation& simulation, const ClosedLoopOptions& options)
    : s_(std::make_unique<State>(pattern, wpg, robot, simulation, options)) {}

ClosedLoop::~ClosedLoop() = default;

bool ClosedLoop::tick() {
  State& s = *s_;
  if (s.ended) return false;
  if (!s.ticked) s.wallStart = std::chrono::steady_clock::now();
  s.ticked = true;
  if (s.started) s.disturbances.apply(s.controller.planTime() + s.controller.period(), s.simulation, s.sensors);
  for (int k = 0; k < s.substeps; ++k) s.simulation.step();
  const controllers::SensorReadings* readings = s.sensors.read(s.simulation);
  if (!readings) {  // sensor delay: the first reading has not arrived, the controller waits for it
    s.simulation.setTargets(s.actuators.pass(s.initialTargets));
    return true;
  }
  s.started = true;
  s.readings = readings;
  s.commands = &s.controller.step(*s.readings);
  if (s.options.onTick) s.options.onTick(*s.readings, *s.commands);
  s.simulation.setTargets(s.actuators.pass(s.commands->position));
  const double t = s.controller.planTime();
  if (t >= -1e-9) {
    if (s.wpg) {  // where the SIK finds its feet standing (from its own sensors)
      for (int f = 0; f < 2; ++f) {
        if (const std::optional<double>& z = s.controller.landedFoothold()[f]) {
          s.wpg->reportFoothold(f == 0 ? planner::Side::kLeft : planner::Side::kRight, *z, t);
        }
      }
    }
    if (s.wpg && s.wpg->update(t)) s.controller.replacePattern(s.wpg->pattern());  // from the next tick
    // The plan in force is the controller's: a replan's, or its own after a walk on (which ignores replans).
    if (&s.controller.pattern() != s.plan) {
      s.plan = &s.controller.pattern();
      s.metrics.replanned(*s.plan);
    }
    s.metrics.record(t, s.controller.sample(), s.controller, s.simulation);
    s.disturbances.record(t, s.metrics.torsoError(), s.simulation);
    if (s.options.onStep) {
      s.options.onStep(
          {t, &s.controller.sample(), &s.controller.targets(), &s.controller, s.readings, &s.simulation, s.stopTime()});
    }
    s.fall = s.simulation.checkFall(s.options.parameters.fall);
    if (s.fall.fallen()) s.fallPlanTime = t;
    s.ended = s.fall.fallen() || t >= s.stopTime() - 1e-9;
    if (s.ended) s.wallEnd = std::chrono::steady_clock::now();
  }
  return !s.ended;
}

bool ClosedLoop::ended() const { return s_->ended; }
double ClosedLoop::planTime() const { return s_->controller.planTime(); }
const planner::WalkingPattern& ClosedLoop::pattern() const { return *s_->plan; }

const controllers::WalkingController& ClosedLoop::controller() const { return s_->controller; }

void ClosedLoop::allowWalkOn(const planner::Scenario& scenario, const planner::PlannerOptions& options) {
  s_->controller.allowWalkOn(scenario, options);
}

const controllers::SensorReadings& ClosedLoop::readings() const {
  if (!s_->readings) throw InvalidArgumentError("ClosedLoop::readings: no tick yet");
  return *s_->readings;
}

const controllers::JointCommands& ClosedLoop::commands() const {
  if (!s_->commands) throw InvalidArgumentError("ClosedLoop::commands: no tick yet");
  return *s_->commands;
}

void ClosedLoop::push(const std::string& body, const Eigen::Vector3d& force, double duration) {
  const double next = s_->controller.planTime() + s_->controller.period();
  s_->disturbances.addPush({next, duration, body, force}, s_->simulation);
}

RunSummary ClosedLoop::summary() const {
  const State& s = *s_;
  RunSummary summary = s.metrics.summary();
  summary.fall = s.fall;
  const double settle = s.options.parameters.controller.settleTime;
  summary.simulatedTime = std::max(0.0, s.simulation.time() - s.simStart - settle);
  if (s.fall.fallen()) summary.fall.time = std::max(0.0, s.fall.time - s.simStart - settle);
  const double wall =
      std::chrono::duration<double>((s.ended ? s.wallEnd : std::chrono::steady_clock::now()) - s.wallStart).count();
  summary.realTimeFactor = s.ticked && wall > 0.0 ? (s.simulation.time() - s.simStart) / wall : 0.0;
  summary.plannedTime = s.plan->endTime();
  summary.disturbances = s.disturbances.outcomes(s.fall, s.fallPlanTime);
  if (s.wpg) addReplanning(*s.wpg, summary);
  if (const std::optional<controllers::Trip>& trip = s.controller.trip()) {
    summary.stops = 1;
    summary.stoppedAt = trip->t;
    summary.stoppedFoot = trip->foot == 0 ? planner::Side::kLeft : planner::Side::kRight;
    summary.stopForce = trip->force.norm();
    summary.walkedOnAt = s.controller.walkedOnAt();
    summary.walkOnRefusal = s.controller.walkOnRefusal();
  }
  if (!s.fall.fallen()) {
    for (Violation& v : expectationViolations(summary, s.options.expect)) summary.violations.push_back(std::move(v));
  }
  return summary;
}

RunSummary runClosedLoop(const planner::WalkingPattern& pattern, const planner::RobotParameters& robot,
                         Simulation& simulation, const ClosedLoopOptions& options) {
  ClosedLoop loop(pattern, nullptr, robot, simulation, options);
  while (loop.tick()) {
  }
  return loop.summary();
}

ScenarioLoop::ScenarioLoop(const planner::Scenario& scenario, const planner::RobotParameters& robot,
                           const planner::PlannerOptions& planning, Simulation& simulation,
                           const ClosedLoopOptions& options, bool replan, bool keepThePast) {
  if (!replan && !planner::needsReplanning(scenario) && !options.parameters.controller.replanning.fromLandedFootholds) {
    pattern_ = std::make_unique<planner::WalkingPattern>(planner::planWalkingPattern(scenario, robot, planning));
    loop_ = std::make_unique<ClosedLoop>(*pattern_, nullptr, robot, simulation, options);
    loop_->allowWalkOn(scenario, planning);
    return;
  }
  wpg_ = std::make_unique<controllers::OnlinePlanner>(
      scenario, robot, planning, options.parameters.controller.replanning,
      controllers::RobotModel(controllerModelPath(options, simulation)).get().opt.timestep, keepThePast,
      !replan && !planner::needsReplanning(scenario));
  loop_ = std::make_unique<ClosedLoop>(wpg_->pattern(), wpg_.get(), robot, simulation, options);
  loop_->allowWalkOn(scenario, planning);
}

RunSummary runScenario(const planner::Scenario& scenario, const planner::RobotParameters& robot,
                       const planner::PlannerOptions& options, Simulation& simulation, const ClosedLoopOptions& loop,
                       bool replan, std::optional<planner::WalkingPattern>* walked) {
  ScenarioLoop run(scenario, robot, options, simulation, loop, replan, walked != nullptr);
  while (run.loop().tick()) {
  }
  if (walked) walked->emplace(run.pattern());
  return run.loop().summary();
}

RunSummary runClosedLoop(controllers::OnlinePlanner& wpg, const planner::RobotParameters& robot, Simulation& simulation,
                         const ClosedLoopOptions& options) {
  ClosedLoop loop(wpg.pattern(), &wpg, robot, simulation, options);
  while (loop.tick()) {
  }
  return loop.summary();
}

}  // namespace wpg::sim
