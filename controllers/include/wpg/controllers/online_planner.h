#pragma once
// The walking-pattern generator as it runs on LOLA's computer beside the SIK (issue 14): on its own
// thread, triggered at every step's start and at least every `period`, it plans the walk from the
// next step boundary it can still reach (replanning.h) with what it knows at the trigger (events,
// the velocity command, the receding horizon: online_input.h), and the SIK picks the plan up when
// it is ready. The splice lies ahead of the pick-up, so the plan in force never changes under the
// robot's feet: before the splice the new plan is the old one.
//
// Pick-up: deterministic (the plan comes into force `latency` after its trigger, the SIK waits for
// it if it is late: tests and CI), or asynchronous (when it is ready, by the wall clock; a plan
// whose splice has passed is dropped and counted as missed).
//
// update() runs on the SIK's thread every tick and allocates nothing: the requests are plain data,
// the plans are built, and the replaced plans freed, on the WPG's thread.

#include <array>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "wpg/controllers/parameters.h"
#include "wpg/planner/online_input.h"
#include "wpg/planner/replanning.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::controllers {

/// The replans of a run: how many came into force, how many were dropped (asynchronous, late),
/// and the WPG's wall-clock time per replan [s].
struct ReplanStatistics {
  int count = 0;
  int missed = 0;
  double median = 0.0, max = 0.0;  ///< [s]
  /// Foothold corrections refused as out of reach (reportFoothold): the walk then stops after the
  /// step under way. The first refusal's trigger time [s] and the foot's height off the plan [m].
  int refused = 0;
  double refusedAt = 0.0, refusedDz = 0.0;
};

/// The steps of `in` up to step k (exclusive), then one that closes the feet: step k's swing foot
/// put `width` [m] beside `stance` (the other foot at the boundary), with its yaw and height, in
/// step k's duration. The walk stops and stands after the step under way at the boundary.
std::vector<planner::Step> stoppingSteps(const std::vector<planner::Step>& in, std::size_t k,
                                         const planner::FootPose& stance, double width);

class OnlinePlanner {
 public:
  /// Plans the walk's start (planner::initialInput) on the calling thread and starts the WPG's.
  /// `controlPeriod`: the SIK's tick [s]. Each replan keeps the plan from the start of the step
  /// before the one under way (planner::trimmedBefore): memory and replanning time independent of
  /// the walk's length; `keepThePast`: the whole walk instead (for a caller that reads the plan
  /// finally in force as the walk's, e.g. its jerk). `onlyCorrections`: it replans only when a foot
  /// stands off the plan (reportFoothold), not at every step's start (a walk that needs no WPG online).
  OnlinePlanner(planner::Scenario scenario, planner::RobotParameters robot, planner::PlannerOptions options,
                ReplanningParameters parameters, double controlPeriod, bool keepThePast = false,
                bool onlyCorrections = false);
  ~OnlinePlanner();
  OnlinePlanner(const OnlinePlanner&) = delete;
  OnlinePlanner& operator=(const OnlinePlanner&) = delete;

  /// The plan in force; valid until the next update() that returns true.
  const planner::WalkingPattern& pattern() const { return *inForce_; }
  /// Once per tick at plan time t >= 0, on the SIK's thread: picks up a ready plan, triggers the
  /// WPG when it is due. True when a new plan came into force (for the next tick). Rethrows the
  /// WPG's error (e.g. an event that comes too late).
  bool update(double t);
  /// The height z [m] at which the SIK, from its own sensors, finds foot `side` standing at plan
  /// time t (issue 30; WalkingController::landedFoothold). When it differs from the plan in force by
  /// more than minFootholdCorrection, the WPG replans from the next step boundary with that foot
  /// there (planner::replanWalkingPattern's correction) and the planned box it stood on, with the
  /// later footholds on it, moved by the difference. Only if fromLandedFootholds. A correction out
  /// of reach (the replan throws UnreachableError) is refused: the plan in force is kept for the
  /// step under way, then the robot closes its feet and stands (stoppingSteps), and statistics()
  /// counts it.
  void reportFoothold(planner::Side side, double z, double t);
  /// After the run.
  ReplanStatistics statistics() const;
  double controlPeriod() const { return dt_; }  ///< [s]

 private:
  enum class State { kIdle, kQueued, kRunning, kDone };
  struct Request {
    double tau = 0.0;     ///< trigger time [s]
    std::size_t k = 0;    ///< the step boundary the replan starts at
    double pickUp = 0.0;  ///< deterministic: when it comes into force [s]
    std::optional<planner::FootholdCorrection> correction;
  };
  struct Report {
    bool valid = false;
    double z = 0.0, t = 0.0;  ///< [m], [s]
  };

  void work();
  std::shared_ptr<const planner::WalkingPattern> plan(const Request& r, const planner::WalkingPattern& base,
                                                      std::vector<planner::MovedBox>& moved,
                                                      std::vector<planner::Step>& steps, bool& refused) const;
  bool pickUp(double t);
  void trigger(double t);
  std::optional<planner::FootholdCorrection> dueCorrection(std::size_t k) const;

  const planner::Scenario scenario_;
  const planner::RobotParameters robot_;
  const planner::PlannerOptions options_;
  const ReplanningParameters parameters_;
  const double dt_;
  const bool periodic_;  // at every step's start and every period; else only for corrections

  // Shared with the WPG's thread, under mutex_.
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  State state_ = State::kIdle;
  bool quit_ = false;
  Request request_;
  bool keepThePast_ = false;
  std::shared_ptr<const planner::WalkingPattern> inForce_, result_;  // in force, the next
  // The plan replaced at the last pick-up (the SIK may still read its samples in that tick), and
  // the one before, handed to the WPG's thread to free.
  std::shared_ptr<const planner::WalkingPattern> retired_, disposal_;
  std::vector<planner::Step> steps_, resultSteps_;      // of inForce_, of result_
  std::vector<planner::MovedBox> moved_, resultMoved_;  // of inForce_, of result_
  bool resultStops_ = false;                            // result_ stops the walk (a refusal)
  std::vector<double> wallTimes_;
  std::exception_ptr error_;

  // The SIK's side.
  double lastTrigger_ = -1e300;
  std::size_t nextStart_ = 0;  // the next step start that triggers
  bool pending_ = false;
  std::array<Report, 2> reports_;  // left, right
  int count_ = 0, missed_ = 0;
  int refused_ = 0;  // under mutex_
  double refusedAt_ = 0.0, refusedDz_ = 0.0;
  bool stopped_ = false;  // a refusal stopped the walk: no more replans

  std::thread worker_;  // last: started when the rest exists
};

}  // namespace wpg::controllers
