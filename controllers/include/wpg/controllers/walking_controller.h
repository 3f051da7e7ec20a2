#pragma once
// The SIK as it runs on the robot's computer (Fig. 2): once per control tick, sensor readings in,
// joint position targets out. In between: state estimation (state_estimator.h), the planned
// sample, the stabiliser (stabilizer.h) and the resolved-rate IK (inverse_kinematics.h), all on
// the controller's own nominal model. Deterministic: the same readings give the same commands.
//
// Time line: the controller's clock counts its ticks (period: the nominal model's time step).
// For settleTime it blends from the pose it finds itself in to the plan's first pose (quintic,
// stationary ends); plan time 0 is then. After the plan's end it holds the last sample. A swing
// foot blocked mid-step ends the plan's part: the robot stops and stands (trip_stop.h), then walks
// on with the rest of the walk planned from standing (allowWalkOn, walkOn).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wpg/controllers/estimated_state.h"
#include "wpg/controllers/inverse_kinematics.h"
#include "wpg/controllers/parameters.h"
#include "wpg/controllers/robot_model.h"
#include "wpg/controllers/sensor_readings.h"
#include "wpg/controllers/stabilizer.h"
#include "wpg/controllers/state_estimator.h"
#include "wpg/controllers/trip_stop.h"
#include "wpg/planner/scenario.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::controllers {

class WalkingController {
 public:
  /// `modelPath`: the nominal MJCF of the robot; `pattern` and `robot` must outlive the controller.
  WalkingController(const std::string& modelPath, const planner::WalkingPattern& pattern,
                    const planner::RobotParameters& robot, const ControllerParameters& parameters);

  /// One control tick.
  const JointCommands& step(const SensorReadings& readings);
  /// From the next tick on, `next` is the plan (a replan: equal to the one in force up to its
  /// splice, which lies ahead; online_planner.h). It must outlive the controller or the next call.
  /// Ignored once the walk went on after a stop: its own plan is in force then.
  void replacePattern(const planner::WalkingPattern& next) {
    if (!walkedOn_) pattern_ = &next;
  }
  /// Lets the robot walk on after a stop (TripParameters::walkOn): `scenario` (copied) is the walk of
  /// fixed steps the plan in force was made from, its rest planned again with `options` (walkOn).
  /// Its terrain also tells GroundFrame which planned box a foothold is on; without it (runClosedLoop)
  /// every foothold is on the floor's, and a foot goes to other ground by its planned height alone.
  void allowWalkOn(const planner::Scenario& scenario, const planner::PlannerOptions& options) {
    walkOnScenario_ = scenario, walkOnOptions_ = options, plannedTerrain_ = scenario.terrain;
  }
  /// The plan in force: the one given, a replan, or the walk on's after a stop.
  const planner::WalkingPattern& pattern() const { return *pattern_; }
  /// Plan time [s] at which the walk went on after a stop (its blend began); empty if it did not.
  const std::optional<double>& walkedOnAt() const { return walkedOnAt_; }
  /// Why the walk did not go on after a stop (the planner's refusal), empty otherwise.
  const std::string& walkOnRefusal() const { return walkOnRefusal_; }

  double period() const { return dt_; }  ///< control period [s]
  /// Plan time of the last tick [s] (negative while settling).
  double planTime() const { return planTime_; }
  const planner::PatternSample& sample() const { return sample_; }  ///< planned, of the last tick
  const IkTargets& targets() const { return targets_; }             ///< after the stabiliser
  const EstimatedState& estimate() const { return estimator_.state(); }
  const Stabilizer& stabilizer() const { return stabilizer_; }
  const ResolvedRateIk& ik() const { return *ik_; }
  const JointCommands& commands() const { return commands_; }
  /// Where the SIK finds foot f (0 left, 1 right) standing, from its own sensors (issue 30): in a
  /// double support that has f as the foot that landed, both feet in contact for 50 ms, the other
  /// foot's planned height plus the estimated height of f's sole above the other's (leg kinematics:
  /// free of the odometry's drift; a trailing foot's toe-off lifts its sole in the plan and in the
  /// estimate alike) [m]. Empty otherwise.
  const std::array<std::optional<double>, 2>& landedFoothold() const { return landed_; }
  /// The ground height [m] the SIK has each foot (0 left, 1 right) stand on: while the plan has it
  /// flat on the ground, the planned height plus the stabiliser's early/late-contact offset; held
  /// through its toe-off and swing. The plan's start heights before the first tick.
  const std::array<double, 2>& believedGround() const { return believed_; }
  const RobotModel& model() const { return model_; }
  /// The swing foot that was blocked and stopped the walk (trip_stop.h); empty while it goes on.
  /// From then on sample() is the stop's reference, not the plan's.
  const std::optional<Trip>& trip() const { return trip_.trip(); }

 private:
  void start(const SensorReadings& readings);
  planner::PatternSample reference();
  void walkOn(const planner::PatternSample& stop);
  void updateLandedFootholds();
  void takeOverCorrections(double from, double to);
  planner::FootSample plannedFoothold(int f) const;
  int plannedBox(const Eigen::Vector3d& foothold) const;

  RobotModel model_;
  const planner::WalkingPattern* pattern_;
  const planner::RobotParameters& robot_;
  ControllerParameters parameters_;
  double dt_;
  StateEstimator estimator_;
  Stabilizer stabilizer_;
  TripStop trip_;
  std::unique_ptr<ResolvedRateIk> ik_;
  long ticks_ = 0, settleTicks_ = 0;
  double planTime_ = 0.0;
  planner::PatternSample first_, sample_;
  IkTargets start_, initial_, targets_;
  JointCommands commands_;
  std::array<bool, 2> swung_ = {false, false};  // the foot has been in the air since the start
  std::array<bool, 2> inAir_ = {false, false};  // the plan had it in the air last tick
  std::array<long, 2> settled_ = {0, 0};        // ticks both feet in contact, this one landed
  std::array<std::optional<double>, 2> landed_;
  std::array<double, 2> believed_ = {0.0, 0.0};
  // The walk on after a stop: the walk it continues, the blocked foot's planned foothold and the
  // step it was blocked in, the plan from standing, when it went on or why not.
  std::optional<planner::Scenario> walkOnScenario_;
  planner::PlannerOptions walkOnOptions_;
  planner::FootSample tripFoothold_;
  int tripStep_ = -1;
  std::unique_ptr<planner::WalkingPattern> walkedOn_;
  std::optional<double> walkedOnAt_;
  std::string walkOnRefusal_;
  // walkOn ran: once per run (after a walk on no trip is detected; refused, the robot stands).
  bool walkOnTried_ = false;
  std::vector<planner::TerrainBox> plannedTerrain_;  // the plan's, for plannedBox
  std::array<std::optional<int>, 2> standingBox_;    // plannedBox of a foot standing flat, this stance
};

/// The IK targets of a planned sample; `moving` false: zero velocities (standing).
IkTargets plannedTargets(const planner::PatternSample& sample, bool moving);

}  // namespace wpg::controllers
