#pragma once
// The numbers a closed-loop run is judged by, computed once here from the ground truth and used
// alike by `wpg sim`, `wpg compare` and `wpg report` (which writes them to summary.csv for its
// figures). Every quantity is in SI units; the printed ones in deg and mm are converted there.
//
//  - torso error: roll and pitch of planned^-1 * true torso orientation (IMU body) [rad];
//  - ZMP tracking: RMS of |true ZMP - planned ZMP| (noise-free F/T at the true feet, with the
//    feet's weight compensated; world frame) and of |true ZMP - the stabiliser's desired ZMP| [m];
//    and drift-free, in the frame of the support: the true ZMP in the frame of the true soles
//    against the planned ZMP in the frame of the planned soles, of the feet the plan has on the
//    ground (single support: the stance sole's frame; double support: the frame midway between
//    the soles, mean position and mean yaw) [m]; the drift-free RMS over the whole run and over
//    the walk, from the first planned lift-off to the last planned touchdown (the whole run when
//    no foot lands), which the `expect:` bound uses: standing before and after a walk tracks
//    better, so a whole-run RMS falls with the share of standing, not with better balance;
//  - reserves: least distance of a knee and an ankle pitch to its limits (Fig. 11) [rad];
//  - landing error: horizontal distance of a foot from its foothold when it is planned down
//    (world frame) [m]; and drift-free, the step as made against the step as planned: the landed
//    sole in the frame of the foot it stepped from (the other sole, true and planned) [m];
//  - drift: d_k = true - planned position of the k-th landed foot (world, horizontal); the total
//    |d_n| and the rate per step |b| of the least-squares line d_k = a + b k (NaN, "-", before
//    the second landing) [m];
//  - estimation error: |estimated - true| of the CoM and of the base position, RMS and max [m];
//  - stepping up / down: the largest torso error in the windows of the steps that rise or fall
//    by more than 1 cm; a window runs from the step's lift-off to the next step's lift-off (or
//    the end of the plan), so it holds the touchdown, its transient and the double support after it.

#include <optional>
#include <string>
#include <vector>

#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/disturbances.h"
#include "wpg/sim/simulation.h"

namespace wpg::controllers {
class WalkingController;
}

namespace wpg::sim {

/// A step's rise and the window its torso error counts in (see above).
struct SteppingWindow {
  double start = 0.0, end = 0.0;  ///< [s], plan time
  double rise = 0.0;              ///< swing foot's height change [m], > 0 up
};
/// One window per step the pattern holds, from FootMotion::firstStep on (rise 0 for a step
/// under way where a trimmed pattern starts).
std::vector<SteppingWindow> steppingWindows(const planner::WalkingPattern& pattern);

struct ErrorStatistics {
  double rms = 0.0, max = 0.0;  ///< [m]
};

/// One foot planned down: when, which, and how it landed (see above).
struct Landing {
  double time = 0.0;  ///< [s], plan time
  planner::Side side = planner::Side::kLeft;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< true - planned sole centre, world frame [m]
  double yawOffset = 0.0;                            ///< true - planned sole yaw, in (-pi, pi] [rad]
  double stepError = 0.0;                            ///< |step as made - step as planned| [m]
  /// RMS of the drift-free ZMP tracking since the previous landing (0 without samples) [m].
  double zmpTrackingRmsSupport = 0.0;
};

/// One limit a run broke: what, when it began, and by how much at most. A bound on the whole
/// run (an `expect:` bound) is dated at its extreme (the largest torso error, the worst landing;
/// an RMS at the run's end).
struct Violation {
  std::string what;   ///< e.g. "left_knee beyond its range (link side)"
  double time = 0.0;  ///< [s], plan time
  double size = 0.0;  ///< the largest breach, in `unit`
  std::string unit;   ///< rad, s, deg, mm
};
/// "left_knee beyond its range (link side) by 0.022 rad at 3.41 s"
std::string describe(const Violation& v);

/// A run's outcome: it walked (no fall, no violation), walked with violations, or fell.
enum class Verdict { kWalked, kViolated, kFell };

/// A frame on the ground: origin and yaw about z.
struct GroundFrame {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< [m]
  double yaw = 0.0;                                  ///< [rad]
  /// p in this frame [m].
  Eigen::Vector2d local(const Eigen::Vector2d& p) const;
  /// The frame midway between a and b: mean origin, mean yaw (the shorter way).
  static GroundFrame midway(const GroundFrame& a, const GroundFrame& b);
};

struct RunSummary {
  FallStatus fall;                     ///< reason kNone: completed
  double simulatedTime = 0.0;          ///< [s], from the start of the plan
  double realTimeFactor = 0.0;         ///< simulated / wall-clock time
  double maxTorsoRollError = 0.0;      ///< [rad]
  double maxTorsoPitchError = 0.0;     ///< [rad]
  double maxTorsoErrorUp = 0.0;        ///< max(|roll|, |pitch|) while stepping up [rad]
  double maxTorsoErrorDown = 0.0;      ///< ... stepping down [rad]
  double zmpTrackingRms = 0.0;         ///< true vs planned ZMP [m]
  double zmpTrackingRmsDesired = 0.0;  ///< true vs the stabiliser's desired ZMP [m]
  double zmpTrackingRmsSupport = 0.0;  ///< drift-free: in the frame of the support [m]
  double zmpTrackingRmsWalking = 0.0;  ///< drift-free, from the first lift-off to the last touchdown [m]
  double maxIkFootError = 0.0;         ///< [m]
  double maxIkComError = 0.0;          ///< [m]
  double minKneeReserve = 0.0;         ///< [rad]
  double minAnkleReserve = 0.0;        ///< [rad]
  double maxLandingError = 0.0;        ///< world frame [m]
  double maxStepError = 0.0;           ///< drift-free: relative to the foot stepped from [m]
  double drift = 0.0;                  ///< |d_n|, the last landing's [m]
  double driftPerStep = 0.0;           ///< |b| of d_k = a + b k [m]; NaN before the second landing
  std::vector<Landing> landings;       ///< in their order
  /// Largest vertical angular momentum about the CoM of the commanded motion, with the arms'
  /// null-space motion and as it would be without [N m s].
  double maxVerticalMomentum = 0.0, maxVerticalMomentumWithoutArms = 0.0;
  double maxFootYawTorque = 0.0;  ///< largest |yaw torque| at a loaded foot [N m]
  ErrorStatistics comEstimation, baseEstimation;
  bool replanning = false;  ///< the WPG replanned online; then:
  int replans = 0;          ///< plans that came into force
  int missedReplans = 0;    ///< asynchronous plans dropped because their splice had passed
  int refusedReplans = 0;   ///< foothold corrections out of reach (the walk stopped after the step under way)
  double refusedAt = 0.0, refusedDz = 0.0;     ///< the first one's trigger time [s], the foot off the plan [m]
  double replanMedian = 0.0, replanMax = 0.0;  ///< the WPG's wall-clock time per replan [s]
  /// A swing foot blocked mid-step stopped the walk (controllers/trip_stop.h): 0 or 1; when, which
  /// foot, its horizontal F/T force then.
  int stops = 0;
  double stoppedAt = 0.0, stopForce = 0.0;  ///< [s], [N]
  planner::Side stoppedFoot = planner::Side::kLeft;
  /// After the stop: the walk went on from standing at this plan time [s] (WalkingController::walkOn),
  /// or the planner refused it (its reason; the robot stood), or neither (walk on off).
  std::optional<double> walkedOnAt;
  std::string walkOnRefusal;
  double plannedTime = 0.0;                      ///< the end of the plan finally in force [s]
  std::vector<DisturbanceOutcome> disturbances;  ///< the scenario's, in their order (disturbances.h)
  /// When the extremes happened [s], plan time: the largest torso error (roll or pitch), the
  /// largest step error, the least knee and ankle reserve.
  double maxTorsoErrorTime = 0.0, maxStepErrorTime = 0.0, minKneeReserveTime = 0.0, minAnkleReserveTime = 0.0;
  /// The limits the run broke (ViolationCriteria, then the scenario's expect: bounds), in the
  /// order they first broke.
  std::vector<Violation> violations;

  Verdict verdict() const {
    return fall.fallen() ? Verdict::kFell : violations.empty() ? Verdict::kWalked : Verdict::kViolated;
  }
};

/// The value of the metric `key` bounds, in the bound's unit: max(|roll|, |pitch|) [deg], the
/// drift-free step error [mm] and ZMP tracking RMS over the walk [mm], the least knee and ankle reserve [rad].
double expectedMetric(const RunSummary& r, const std::string& key);
/// The bounds of `expect` the run does not keep, each named with its bound, dated at its extreme.
std::vector<Violation> expectationViolations(const RunSummary& r, const Expectations& expect);
/// "walked", "walked with violations: A; B", "fell at 3.412 s (torso tilted)"; a stop the scenario
/// allows: "walked, stopped at 3.939 s: <stopCause>, <afterStop>".
std::string verdictLine(const RunSummary& r);
/// What stopped a run's walk (r.stops > 0): "the right foot blocked mid-step, horizontal force 317 N".
std::string stopCause(const RunSummary& r);
/// What the robot did after the stop: "walked on from 7.458 s", "standing (walk on refused: ...)" or
/// "standing".
std::string afterStop(const RunSummary& r);

/// The limits a run must keep besides its scenario's bounds (ViolationCriteria), watched a tick at
/// a time: every limited hinge's link side (motor + spring deflection) against its range, every
/// force-limited actuator against its forcerange, and any contact between two of the robot's
/// geoms (a self-collision: its size the deepest penetration [mm]).
class LimitMonitor {
 public:
  LimitMonitor(const Simulation& simulation, const ViolationCriteria& criteria);
  /// Adds to `violations` a breach that began at plan time t, or enlarges the one recorded.
  void record(double t, const Simulation& simulation, std::vector<Violation>& violations);

 private:
  ViolationCriteria criteria_;
  std::vector<int> limited_, rangeViolation_;  // the limited joints (motor side ids), their violation or -1
  std::vector<double> saturatedSince_;         // per actuator: plan time its torque limit was reached, or NaN
  std::vector<int> torqueViolation_;           // per actuator: its violation or -1
  std::vector<std::pair<std::pair<int, int>, int>> collisions_;  // (geom pair, its violation)
};

/// Accumulates the metrics of one run, a control tick at a time (plan time >= 0).
class RunMetrics {
 public:
  /// minLoad [N]: a foot counts as loaded above it (yaw torque); the ZMP is tracked while both
  /// feet together carry more.
  RunMetrics(const Simulation& simulation, const planner::WalkingPattern& pattern, double minLoad,
             const ViolationCriteria& criteria = {});
  void record(double t, const planner::PatternSample& plan, const controllers::WalkingController& controller,
              const Simulation& simulation);
  /// A replan came into force: the stepping windows are those of `pattern` (the same before its splice).
  void replanned(const planner::WalkingPattern& pattern) { windows_ = steppingWindows(pattern); }
  /// max(|roll|, |pitch|) of the torso error at the last record [rad].
  double torsoError() const { return torsoError_; }
  /// The summary so far; `fall`, the times and the real-time factor are the caller's.
  RunSummary summary() const;

 private:
  void recordLanding(double t, int f, const planner::PatternSample& plan, const Simulation& simulation);
  void recordZmp(const planner::PatternSample& plan, const controllers::WalkingController& controller,
                 const Simulation& simulation);

  std::vector<SteppingWindow> windows_;
  double minLoad_;
  std::vector<int> knees_, ankles_;  // joint ids
  LimitMonitor limits_;
  RunSummary s_;
  double zmpSquares_ = 0.0, desiredSquares_ = 0.0, supportSquares_ = 0.0, comSquares_ = 0.0, baseSquares_ = 0.0;
  long zmpSamples_ = 0, samples_ = 0;
  double stepSupportSquares_ = 0.0;  // since the last landing
  long stepZmpSamples_ = 0;
  bool walking_ = false;                                 // a foot has lifted off
  double walkSquares_ = 0.0, pendingWalkSquares_ = 0.0;  // up to the last landing; since it
  long walkSamples_ = 0, pendingWalkSamples_ = 0;
  struct {
    double k = 0.0, kk = 0.0;                                                   // sum k, sum k^2
    Eigen::Vector2d d = Eigen::Vector2d::Zero(), kd = Eigen::Vector2d::Zero();  // sum d_k, sum k d_k [m]
  } drift_;
  bool plannedContact_[2] = {true, true};
  double torsoError_ = 0.0;
};

/// "torso too low", ...
const char* fallText(FallReason reason);

/// One metric of a run as every output names it: `wpg sim --summary`, the sweeps' results.csv,
/// the report's summary.csv, `wpg compare --csv` and Python's Run.summary.
struct SummaryField {
  std::string name;   ///< with its unit, e.g. "max_roll[deg]"
  std::string value;  ///< as written: a number (6 significant digits), yes/no, a fall reason, "-"
};
/// The run's metrics in their order: fell, fall_time[s], fall_reason, max_roll[deg], ...,
/// real_time_factor, replans.
std::vector<SummaryField> summaryFields(const RunSummary& r);

}  // namespace wpg::sim
