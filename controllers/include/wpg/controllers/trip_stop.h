#pragma once
// A swing foot blocked by an obstacle the plan does not know (the riser of an unannounced platform):
// the foot steps over it onto its planned foothold, the robot stops there and stands (issue 30).
// The online WPG splices only at step boundaries, too late for a foot stuck mid-swing, so the SIK
// acts by itself, from the plan's state at the trip, with the LIPM's capture point (Pratt et al.,
// Humanoids 2006). A foot put down short instead (the lowering strategy) leaves the capture point
// of a walk at 0.375 m/s on the stance foot's toe edge: the robot cannot stop there (docs/robot.md).
// Parameters: TripParameters (parameters.h).

#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "wpg/controllers/estimated_state.h"
#include "wpg/controllers/parameters.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::controllers {

/// What stopped the walk.
struct Trip {
  double t = 0.0;                                   ///< plan time of the detection [s]
  int foot = 0;                                     ///< the blocked swing foot (0 left, 1 right)
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  ///< its horizontal F/T force then, world frame [N]
};

/// Detection: the plan has foot f in the air, moving horizontally at v_xy with |v_xy| >= minSpeed
/// (mid-swing), and its F/T force against that motion, -f . v_xy / |v_xy|, exceeds both `force`
/// and its vertical part |f_z| for `time`. A foot landing (slow, on a top or an edge: the
/// stabiliser's early contact) has |f_xy| <= mu f_z or no speed; one run into a riser has f_xy first.
///
/// The reference from the trip at t_s on (tau = t - t_s), from the plan's sample S there:
/// - CoM: the LIPM stopping on its capture point, c(tau) = c_s + (v_s / w)(1 - e^{-w tau}),
///   w = sqrt(g / (z_c - z_stance)), its ZMP p = xi = c_s + v_s / w throughout (p = c - c''/w^2);
///   c_s, v_s the plan's horizontal CoM position and velocity at t_s, the CoM height held.
/// - The blocked foot: from its planned position where it first touched, back by `retreat` along
///   the measured force (away from the obstacle) and up to `lift` above its planned foothold in
///   liftTime, at its foothold's yaw and flat; over the foothold in overTime (both quintics with
///   stationary ends); then down at lowerSpeed (slow: the foot is not where its target is when it
///   touches, by its speed over the IK's gain and the servos' lag) to the foothold's height, or
///   until it is in contact (update()): a top higher than the plan's. The plan has it in contact
///   from then on.
/// - Then the CoM moves to the middle m of the feet with a quintic w(u), u = (tau - T) / shiftTime
///   (T when the foot is on its foothold's height): c += w (m - xi), p = xi + (w - w''/w^2)(m - xi), double support,
///   the stance foot's load share 1 - w/2 (the ZMP lies ahead of it, where the plan's share formula,
///   planner::leftLoadShare, would jump).
/// - The stance foot and the torso stay as planned at t_s, at rest.
class TripStop {
 public:
  /// gravity [m/s^2] > 0.
  TripStop(const TripParameters& parameters, double gravity);

  /// Watches the plan's swing foot for a trip; true at the tick the walk stops (then begin() is
  /// called). dt [s].
  bool detect(const planner::PatternSample& planned, const EstimatedState& state, double dt);
  /// The foot that detect() found blocked (0 left, 1 right), -1 none.
  int blockedFoot() const { return foot_; }
  /// Stops from `planned`, the plan's sample at the trip; `foothold`: the blocked foot's as planned
  /// (its sample at its planned touchdown).
  void begin(const planner::PatternSample& planned, const planner::FootSample& foothold);
  bool stopped() const { return trip_.has_value(); }
  const std::optional<Trip>& trip() const { return trip_; }
  /// Once a tick while stopped, before sample(t): a foot on its way down that is in contact
  /// (state.feet[f].contact) has found its ground, its estimated sole height measured from the
  /// other foot, whose ground is at `otherGround` [m] (soleHeightFromOtherFoot): that becomes its
  /// foothold's height, and the CoM's shift starts.
  void update(double t, const EstimatedState& state, double otherGround);
  /// The stop's reference at plan time t >= t_s [s].
  planner::PatternSample sample(double t) const;
  /// When the CoM's shift ends and the robot stands at rest [s]: t_s + T + shiftTime, final once
  /// the blocked foot is on its found ground (T as in sample's shift).
  double restTime() const;

 private:
  planner::FootSample swingFoot(double tau) const;

  TripParameters p_;
  double gravity_;
  double blocked_ = 0.0;                               // how long the swing foot has been blocked [s]
  int foot_ = -1;                                      // the foot being blocked
  Eigen::Vector3d touched_ = Eigen::Vector3d::Zero();  // its planned position at the first blocked tick
  Eigen::Vector2d force_ = Eigen::Vector2d::Zero();
  std::optional<Trip> trip_;
  planner::PatternSample at_;             // the plan at the trip
  double omega_ = 0.0, touchdown_ = 0.0;  // touchdown_: tau when the foot is on its foothold's height [s]
  Eigen::Vector2d c0_, v0_, xi_, middle_;
  std::array<Eigen::Vector3d, 4> path_;  // touched, backed off and lifted, over the foothold, on it
  Eigen::Quaterniond flat_;
};

}  // namespace wpg::controllers
