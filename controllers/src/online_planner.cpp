#include "wpg/controllers/online_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "wpg/error.h"
#include "wpg/planner/online_input.h"
#include "wpg/planner/replanning.h"

namespace wpg::controllers {
namespace {

constexpr double kTimeTolerance = 1e-9;  // [s]

planner::FootPose footholdAt(const planner::FootTrajectory& foot, double t) {
  return {foot.position(t), foot.yaw.evaluate(t)};
}

}  // namespace

std::vector<planner::Step> stoppingSteps(const std::vector<planner::Step>& in, std::size_t k,
                                         const planner::FootPose& stance, double width) {
  if (k >= in.size()) throw InvalidArgumentError("stoppingSteps: step " + std::to_string(k) + " is not in the walk");
  std::vector<planner::Step> steps(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(k));
  planner::Step close = in[k];
  const double side = close.side == planner::Side::kLeft ? 1.0 : -1.0;
  close.target.yaw = stance.yaw;
  close.target.position =
      stance.position + Eigen::Vector3d(-std::sin(stance.yaw), std::cos(stance.yaw), 0.0) * (side * width);
  steps.push_back(close);
  return steps;
}

OnlinePlanner::OnlinePlanner(planner::Scenario scenario, planner::RobotParameters robot,
                             planner::PlannerOptions options, ReplanningParameters parameters, double controlPeriod,
                             bool keepThePast, bool onlyCorrections)
    : scenario_(std::move(scenario)),
      robot_(std::move(robot)),
      options_(options),
      parameters_(parameters),
      dt_(controlPeriod),
      periodic_(!onlyCorrections),
      keepThePast_(keepThePast) {
  if (!(parameters_.period > 0.0) || !(parameters_.latency >= 0.0) || !(dt_ > 0.0)) {
    throw InvalidArgumentError("OnlinePlanner: period and control period must be > 0 s, latency >= 0 s");
  }
  const planner::Scenario first = planner::initialInput(scenario_, robot_);
  steps_ = first.steps;
  inForce_ = std::make_shared<const planner::WalkingPattern>(planner::planWalkingPattern(first, robot_, options_));
  wallTimes_.reserve(1024);
  worker_ = std::thread([this] { work(); });
}

OnlinePlanner::~OnlinePlanner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

// The WPG's thread: one request at a time, from the plan in force (which the SIK does not replace
// while a request is open).
void OnlinePlanner::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return quit_ || state_ == State::kQueued; });
    if (quit_) return;
    state_ = State::kRunning;
    const Request r = request_;
    const std::shared_ptr<const planner::WalkingPattern> base = inForce_;
    std::vector<planner::MovedBox> moved = moved_;
    std::shared_ptr<const planner::WalkingPattern> drop = std::move(disposal_);  // freed here
    lock.unlock();
    drop.reset();
    std::shared_ptr<const planner::WalkingPattern> next;
    std::vector<planner::Step> steps;
    std::exception_ptr error;
    const auto start = std::chrono::steady_clock::now();
    bool refused = false;
    try {
      next = plan(r, *base, moved, steps, refused);
    } catch (...) {
      error = std::current_exception();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    lock.lock();
    result_ = std::move(next);
    resultSteps_ = std::move(steps);
    resultMoved_ = std::move(moved);
    error_ = error;
    resultStops_ = refused;
    if (refused && refused_++ == 0) refusedAt_ = r.tau, refusedDz_ = r.correction->dz;
    if (result_) wallTimes_.push_back(wall);
    state_ = State::kDone;
    wake_.notify_all();
  }
}

// The plan for request r from `base`: with r's correction, and the planned box the foot stands on
// moved with it (into `moved`), unless that is out of reach: then without it, stopping after the
// step under way (`refused`). Empty when no step is left to replan from that boundary.
std::shared_ptr<const planner::WalkingPattern> OnlinePlanner::plan(const Request& r,
                                                                   const planner::WalkingPattern& base,
                                                                   std::vector<planner::MovedBox>& moved,
                                                                   std::vector<planner::Step>& steps,
                                                                   bool& refused) const {
  const planner::FootMotion& feet = base.feet();
  const double t_k = feet.stepTime(r.k);
  const std::vector<planner::MovedBox> before = moved;
  if (r.correction) {  // the planned box the foot stands on, if any, moves with it
    const Eigen::Vector3d p = feet.foot(r.correction->side).position(t_k);
    const int box = planner::boxUnder(planner::withMovedBoxes(scenario_, moved).terrain, p);
    if (box >= 0) moved.push_back({box, r.correction->dz, r.k});
  }
  auto input = [&](const std::vector<planner::MovedBox>& m) {
    return planner::planningInput(planner::withMovedBoxes(scenario_, m), steps_, r.k, r.tau, robot_,
                                  footholdAt(feet.left, t_k), footholdAt(feet.right, t_k), t_k);
  };
  planner::Scenario in = input(moved);
  if (in.steps.size() <= r.k) return nullptr;
  std::optional<planner::WalkingPattern> replanned;
  try {
    replanned = planner::replanWalkingPattern(base, in, r.k, robot_, options_, r.correction);
  } catch (const UnreachableError&) {
    if (!r.correction) throw;
    planner::Scenario plain = input(before);  // the plan in force for the step, then stop
    const planner::Side other =
        plain.steps[r.k].side == planner::Side::kLeft ? planner::Side::kRight : planner::Side::kLeft;
    const double width = (scenario_.startLeft.position - scenario_.startRight.position).head<2>().norm();
    plain.steps = stoppingSteps(plain.steps, r.k, footholdAt(feet.foot(other), t_k), width);
    replanned = planner::replanWalkingPattern(base, plain, r.k, robot_, options_);
    in = std::move(plain);
    moved = before;
    refused = true;
  }
  // From the start of the step before the one under way at the trigger (t_k is the next boundary).
  const double keep = r.k >= feet.firstStep + 2 ? feet.stepTime(r.k - 2) : replanned->startTime();
  steps = in.steps;
  return std::make_shared<const planner::WalkingPattern>(keepThePast_ ? std::move(*replanned)
                                                                      : planner::trimmedBefore(*replanned, keep));
}

// A finished request comes into force (deterministic: at its pick-up time, waiting for it;
// asynchronous: if its splice is still ahead).
bool OnlinePlanner::pickUp(double t) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (state_ == State::kIdle) return false;
  if (!parameters_.asynchronous) {
    if (t + kTimeTolerance < request_.pickUp) return false;
    wake_.wait(lock, [this] { return state_ == State::kDone; });
  } else if (state_ != State::kDone) {
    return false;
  }
  state_ = State::kIdle;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  if (!result_) return false;                                        // nothing to replan from that boundary
  if (result_->feet().stepTime(request_.k) <= t + kTimeTolerance) {  // too late: the splice has passed
    ++missed_;
    return false;
  }
  std::swap(inForce_, result_);
  disposal_ = std::move(retired_);
  retired_ = std::move(result_);
  steps_.swap(resultSteps_);
  moved_.swap(resultMoved_);
  stopped_ = stopped_ || resultStops_;
  ++count_;
  const planner::FootMotion& feet = inForce_->feet();  // boundaries j .. n
  nextStart_ = std::max(nextStart_, feet.firstStep);
  while (nextStart_ > feet.firstStep && feet.stepTime(nextStart_ - 1) > t + kTimeTolerance) --nextStart_;
  while (nextStart_ <= feet.stepCount() && feet.stepTime(nextStart_) <= t + kTimeTolerance) ++nextStart_;
  return true;
}

// Due at every step's start and `period` after the last trigger (a walk that needs replanning),
// and when a foot stands where the plan does not have it; the replan starts at the first step
// boundary (1 <= k < n) at least latency + 2 ticks ahead.
void OnlinePlanner::trigger(double t) {
  if (stopped_) return;                                // a refused correction stopped the walk: it ends with this plan
  const planner::FootMotion& feet = inForce_->feet();  // boundaries j .. n
  const std::size_t n = feet.stepCount();
  nextStart_ = std::max(nextStart_, feet.firstStep);
  while (nextStart_ < n && feet.stepTime(nextStart_) <= t + kTimeTolerance) {
    ++nextStart_;
    pending_ = pending_ || periodic_;
  }
  if (periodic_ && t >= lastTrigger_ + parameters_.period - kTimeTolerance) pending_ = true;
  const double ahead = t + parameters_.latency + 2.0 * dt_;
  std::size_t k = std::max<std::size_t>(feet.firstStep, 1);
  while (k < n && feet.stepTime(k) < ahead) ++k;
  if (k >= n) return;  // no boundary left to replan from: the walk ends with this plan
  std::optional<planner::FootholdCorrection> correction = dueCorrection(k);
  if (!pending_ && !correction) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (state_ != State::kIdle) return;  // one request at a time: this one waits
  pending_ = false;
  lastTrigger_ = t;
  request_ = {t, k, t + parameters_.latency, correction};
  state_ = State::kQueued;
  wake_.notify_all();
}

// The latest report of a foot that still stands on the same foothold at t_k, if it is off the
// plan by more than the threshold.
std::optional<planner::FootholdCorrection> OnlinePlanner::dueCorrection(std::size_t k) const {
  std::optional<planner::FootholdCorrection> due;
  const planner::FootMotion& feet = inForce_->feet();
  const double t_k = feet.stepTime(k);
  for (int f = 0; f < 2; ++f) {
    const Report& r = reports_[f];
    if (!r.valid || r.t > t_k || (due && reports_[due->side == planner::Side::kLeft ? 0 : 1].t > r.t)) continue;
    const planner::Side side = f == 0 ? planner::Side::kLeft : planner::Side::kRight;
    const planner::FootTrajectory& foot = feet.foot(side);
    if (r.t < foot.x.startTime() || (foot.position(r.t) - foot.position(t_k)).norm() > 1e-9) continue;
    const double dz = r.z - foot.position(t_k).z();
    if (std::abs(dz) > parameters_.minFootholdCorrection) due = planner::FootholdCorrection{side, dz, t_k};
  }
  return due;
}

void OnlinePlanner::reportFoothold(planner::Side side, double z, double t) {
  if (parameters_.fromLandedFootholds) reports_[side == planner::Side::kLeft ? 0 : 1] = {true, z, t};
}

bool OnlinePlanner::update(double t) {
  const bool adopted = pickUp(t);
  trigger(t);
  return adopted;
}

ReplanStatistics OnlinePlanner::statistics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ReplanStatistics s;
  s.count = count_;
  s.missed = missed_;
  s.refused = refused_;
  s.refusedAt = refusedAt_;
  s.refusedDz = refusedDz_;
  if (!wallTimes_.empty()) {
    std::vector<double> sorted = wallTimes_;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size();
    s.median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
    s.max = sorted.back();
  }
  return s;
}

}  // namespace wpg::controllers
