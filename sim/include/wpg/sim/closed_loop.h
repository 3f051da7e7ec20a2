#pragma once
// The closed loop of Fig. 2 on the simulated robot, as LOLA's computer hosts its controller:
// every control tick the physics steps, the sensor model reads the MJCF sensors, the controller
// (controllers/, which never sees the simulation) turns the readings into joint position
// targets, and they reach the servos through the actuator delay. MuJoCo evaluates sensors at the
// start of a step, so a reading shows the state one tick before the targets it leads to act: one
// tick (1 ms) of I/O latency, the sensor model's delays come on top. Ground truth feeds the
// metrics (metrics.h) and the callbacks only; its positions (MuJoCo's xpos, site_xpos,
// subtree_com) describe the same instant as the readings.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "wpg/controllers/online_planner.h"
#include "wpg/controllers/walking_controller.h"
#include "wpg/sim/metrics.h"
#include "wpg/sim/parameters.h"
#include "wpg/sim/sensor_model.h"
#include "wpg/sim/simulation.h"

namespace wpg::sim {

/// What one control step saw and did, for logs and renderings.
struct StepRecord {
  double t = 0.0;                                              ///< plan time [s]
  const planner::PatternSample* plan = nullptr;                ///< the planned sample
  const controllers::IkTargets* targets = nullptr;             ///< after the stabiliser
  const controllers::WalkingController* controller = nullptr;  ///< its estimate, desired ZMP, ...
  const controllers::SensorReadings* readings = nullptr;       ///< what the controller read
  const Simulation* simulation = nullptr;                      ///< the true state after the step
  double end = 0.0;  ///< the run's end as planned now [s], plan time (replans move it)
};

struct ClosedLoopOptions {
  ClosedLoopParameters parameters;  ///< controller, hold time, fall criteria
  SensorModelParameters sensors;    ///< default: ideal
  /// The controller's nominal model (MJCF); empty: the file the simulation was loaded from.
  std::string controllerModel;
  double until = -1.0;  ///< stop at this plan time [s] (negative: the plan's end + holdTime)
  /// The scenario's expect: bounds: the summary's violations include those it does not keep.
  Expectations expect;
  std::function<void(const StepRecord&)> onStep;  ///< after every step with plan time >= 0, if set
  /// Every control tick, settling included: the readings the controller got and what it commanded.
  std::function<void(const controllers::SensorReadings&, const controllers::JointCommands&)> onTick;
};

/// Moves the robot horizontally so that the midpoint of its soles is over the midpoint of the
/// plan's first footholds (what runClosedLoop does first).
void placeOnPlanStart(const planner::WalkingPattern& pattern, Simulation& simulation);

/// The closed loop one control tick at a time (runClosedLoop runs one to its end). A tick: the
/// disturbances in force, the physics sub-steps (the servos hold the targets they have), the
/// sensors (MuJoCo evaluates them at the start of a step: they show the state one time step old,
/// the loop's one tick of I/O latency), the controller's answer, the targets out; from plan time 0
/// on also the replanning, the metrics and the fall check.
class ClosedLoop {
 public:
  /// Places the robot on the plan's start (placeOnPlanStart) and makes the controller. `wpg`, if
  /// not null, replans online (`pattern` is then wpg->pattern()); it, `simulation` and `options`
  /// must outlive the loop. InputError when the control period is no multiple of the time step.
  ClosedLoop(const planner::WalkingPattern& pattern, controllers::OnlinePlanner* wpg,
             const planner::RobotParameters& robot, Simulation& simulation, const ClosedLoopOptions& options);
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// One control tick (settling included, before plan time 0). False once the run has ended: the
  /// robot fell, or the plan time reached the stop time (ClosedLoopOptions::until, else the end of
  /// the plan in force + holdTime); then a tick does nothing.
  bool tick();
  bool ended() const;
  /// The controller's plan time [s] (negative while it settles).
  double planTime() const;
  const controllers::SensorReadings& readings() const;  ///< of the last tick
  const controllers::JointCommands& commands() const;   ///< of the last tick
  const planner::WalkingPattern& pattern() const;       ///< in force
  /// The controller: its estimate, the stabiliser's measured and desired ZMP, the planned sample.
  const controllers::WalkingController& controller() const;
  /// A push on `body` of `force` [N] in the scenario's frame, at its CoM, for `duration` [s] from
  /// the next tick on; reported with the scenario's disturbances. InputError for an unknown body.
  void push(const std::string& body, const Eigen::Vector3d& force, double duration);
  /// After a stop at a blocked foot the walk goes on, planned from standing (its steps, terrain and
  /// stepping from `scenario`, the walk the plan was made from; WalkingController::allowWalkOn). Its
  /// terrain also tells GroundFrame which planned box a foothold is on.
  void allowWalkOn(const planner::Scenario& scenario, const planner::PlannerOptions& options);
  /// The run's metrics so far (all of them once it has ended).
  RunSummary summary() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// `scenario`'s closed loop, tick by tick: planned once before the walk, or with the WPG online
/// when `replan` or the scenario needs it (planner::needsReplanning). Owns the plan or the online
/// planner; `simulation` and `options` must outlive it. runScenario runs one to its end.
class ScenarioLoop {
 public:
  /// `keepThePast`: the online WPG's plan in force keeps the whole walk (OnlinePlanner).
  ScenarioLoop(const planner::Scenario& scenario, const planner::RobotParameters& robot,
               const planner::PlannerOptions& planning, Simulation& simulation, const ClosedLoopOptions& options,
               bool replan, bool keepThePast = false);
  ClosedLoop& loop() { return *loop_; }
  const ClosedLoop& loop() const { return *loop_; }
  /// The plan in force (the last replan's when it replans).
  const planner::WalkingPattern& pattern() const { return loop_->pattern(); }

 private:
  std::unique_ptr<planner::WalkingPattern> pattern_;
  std::unique_ptr<controllers::OnlinePlanner> wpg_;
  std::unique_ptr<ClosedLoop> loop_;
};

/// Runs `pattern` on `simulation`: the robot is first moved (horizontally) so that its feet stand
/// where the plan starts (placeOnPlanStart). Returns the run's metrics.
RunSummary runClosedLoop(const planner::WalkingPattern& pattern, const planner::RobotParameters& robot,
                         Simulation& simulation, const ClosedLoopOptions& options);

/// `scenario` closed loop: with the WPG online when `replan` or the scenario needs it
/// (planner::needsReplanning), else planned once before the walk. `walked`, if given, receives
/// the plan finally in force, the whole walk (the online WPG then keeps its past).
RunSummary runScenario(const planner::Scenario& scenario, const planner::RobotParameters& robot,
                       const planner::PlannerOptions& options, Simulation& simulation, const ClosedLoopOptions& loop,
                       bool replan, std::optional<planner::WalkingPattern>* walked = nullptr);

/// The same with the WPG online (online_planner.h): it starts from wpg.pattern() and replans while
/// the robot walks; the run lasts until the end of the plan finally in force + holdTime. The
/// summary holds the replans' count and wall-clock times.
RunSummary runClosedLoop(controllers::OnlinePlanner& wpg, const planner::RobotParameters& robot, Simulation& simulation,
                         const ClosedLoopOptions& options);

}  // namespace wpg::sim
