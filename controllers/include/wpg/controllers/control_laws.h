#pragma once
// The stabiliser's control laws, one each, on the estimated state (hybrid position/force control
// after Kajita et al., IROS 2010, as in lipm_walking_controller). Each modifies the IK targets of
// the planned sample; Stabilizer (stabilizer.h) applies them in order. Gains: parameters.h.

#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "wpg/controllers/estimated_state.h"
#include "wpg/controllers/leaky_integrator.h"
#include "wpg/controllers/parameters.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::controllers {

/// The yaw of an orientation: its rotation about the world z axis, in (-pi, pi] [rad].
double yawOf(const Eigen::Quaterniond& q);

/// Torso-inclination feedback: a torso leaning ahead of its planned orientation moves the desired
/// ZMP the same way, whose contact moment rights it:
///   dp = K_phi (e_y, -e_x) + K_omega (w_y, -w_x),  |dp| <= maxZmpShift,
/// e the rotation vector of torso * planned^-1 and w the torso's angular velocity, both in the
/// world frame (a positive rotation about y leans forward, about x leans to -y). [m]
Eigen::Vector2d torsoInclinationZmpShift(const Eigen::Quaterniond& torso, const Eigen::Quaterniond& planned,
                                         const Eigen::Vector3d& rate, const StabilizerParameters& k);

/// Where the contact force should act.
struct ZmpDistribution {
  double leftShare = 1.0;                         ///< share of the normal force on the left foot, in [0, 1]
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  ///< desired ZMP (x, y) [m]
  std::array<Eigen::Vector2d, 2> cop;             ///< desired centre of pressure per foot [m]
};

/// ZMP/CoP distribution. The normal force splits by where the planned ZMP p lies between the
/// planned feet l, r: s_left = clamp((p - r).(l - r) / |l - r|^2, 0, 1) in double support, 1 or 0
/// in single support (planner::leftLoadShare). All references move with the offset o_f of the estimated feet from the
/// planned ones (a foot that landed 2 cm short moves its centre of pressure with it):
///   zmp = p + s_l o_l + (1 - s_l) o_r + dp,
///   cop_f = the point of foot f's planned sole rectangle closest to p + dp, plus o_f.
ZmpDistribution distributeZmp(const planner::PatternSample& sample, const std::array<Eigen::Vector2d, 2>& footOffset,
                              const Eigen::Vector2d& tiltShift, const planner::FootGeometry& foot);

/// Foot admittance: a loaded foot turns about the world x and y axes at
///   d(rot)/dt = K_a (tau_measured - tau_desired)_xy - rot / T_a,  |rot| <= maxRotation,
/// tau_desired = (cop - point) x f, the moment about the sensor of the measured force f acting at
/// the desired centre of pressure (on the sole plane, z = soleHeight). An unloaded foot only leaks.
class FootAdmittance {
 public:
  explicit FootAdmittance(const StabilizerParameters& k)
      : gain_(k.admittance), rotation_(k.admittanceLeak, k.maxRotation, Eigen::Vector2d::Zero()) {}
  /// The foot's (roll, pitch) modification [rad].
  const Eigen::Vector2d& update(const Wrench& measured, const Eigen::Vector2d& cop, double soleHeight, bool loaded,
                                double dt);
  /// `orientation` turned by the modification (roll about world x, then pitch about world y).
  Eigen::Quaterniond apply(const Eigen::Quaterniond& orientation) const;

 private:
  double gain_;
  LeakyIntegrator<Eigen::Vector2d> rotation_;
};

/// Force difference control (double support): the feet move apart vertically so that the
/// difference of their normal forces follows the distribution,
///   d(dz)/dt = K_f ((f_l - f_r) - (2 s_l - 1)(f_l + f_r)) - dz / T_f,  |dz| <= maxHeightShift;
/// the left foot rises by dz / 2, the right one lowers by dz / 2 (an overloaded foot is raised).
class ForceDifferenceControl {
 public:
  explicit ForceDifferenceControl(const StabilizerParameters& k)
      : gain_(k.forceGain), height_(k.forceLeak, k.maxHeightShift, 0.0) {}
  /// dz [m]; `active` false (single support, unloaded) only leaks.
  double update(double leftForce, double rightForce, double leftShare, bool active, double dt);

 private:
  double gain_;
  LeakyIntegrator<double> height_;
};

/// CoM-ZMP feedback (Kajita et al. 2010): the CoM target moves by s,
///   ds/dt = K_zmp (p_measured - p_desired) + K_com (c_target - c_estimated) - s / T_c,
///   |s| <= maxComShift.
/// For an inverted pendulum of frequency omega the CoM error e obeys
/// (K_zmp / omega^2) e'' + e' + (K_com - K_zmp) e = 0: stable for K_com > K_zmp > 0 (the ZMP term
/// alone is unstable: a CoM behind its plan puts the ZMP behind, which moves the target back).
class ComZmpFeedback {
 public:
  explicit ComZmpFeedback(const StabilizerParameters& k)
      : zmpGain_(k.zmpGain), comGain_(k.comGain), shift_(k.zmpLeak, k.maxComShift, Eigen::Vector2d::Zero()) {}
  /// s [m]; without a measured ZMP (no load) only the CoM term acts.
  const Eigen::Vector2d& update(const Eigen::Vector2d& comTarget, const Eigen::Vector2d& comEstimated,
                                const std::optional<Eigen::Vector2d>& zmpMeasured, const Eigen::Vector2d& zmpDesired,
                                double dt);
  const Eigen::Vector2d& shift() const { return shift_.value(); }

 private:
  double zmpGain_, comGain_;
  LeakyIntegrator<Eigen::Vector2d> shift_;
};

/// Landing: a swing foot that takes load before its planned touchdown (heel first, a sagging
/// stance leg) gives way upwards instead of pushing the robot over onto the other foot:
///   dh/dt = K_land f_z - h / T_f  while the plan has it in the air and f_z > minLoad,
///   dh/dt = -h / T_f  otherwise,   0 <= h <= maxHeightShift.
class LandingControl {
 public:
  explicit LandingControl(const StabilizerParameters& k)
      : gain_(k.landingGain), minLoad_(k.minLoad), lift_(k.forceLeak, k.maxHeightShift, 0.0) {}
  /// h [m].
  double update(double normalForce, bool plannedContact, double dt);

 private:
  double gain_, minLoad_;
  LeakyIntegrator<double> lift_;
};

/// Early contact's "touching" of a swing foot: its F/T loaded above minLoad and a contact switch
/// closed, or, while the plan moves the foot horizontally faster than edgeContactSpeed [m/s], the F/T
/// alone: an obstacle's edge under the middle of the sole closes none of the switches at its
/// corners, and a foot pressed onto an edge mid-swing is dragged over it. Slower, near its
/// touchdown, a tilted foot's heel or toe may load the F/T first; the switches confirm the ground.
bool touchingEarly(const FootState& foot, double plannedHorizontalSpeed, const StabilizerParameters& k);

/// Early and late contact: the foot's height target is the plan's plus dz [m] (the ground the
/// foot found instead of the planned one).
/// - Early: the plan has the foot in the air and descending (z'_plan < 0) but it touches
///   (switches and F/T): at the first such tick dz = z_sole - z_plan, the target moves to where the
///   foot is (its estimated sole height z_sole: a swing foot lags its target by up to 12 mm, and a
///   target left inside the ground lifts the body by as much), then dz' = -z'_plan, the target
///   stays there, and the foot takes the load there.
/// - Late: the plan has the foot in contact and it has found no ground (no contact) since its
///   planned touchdown: dz' = -v_d down to dz = -lateContactDepth, where v_d = (z_apex - z_td) / (t_td -
///   t_apex) is the plan's mean descent speed from its swing apex to touchdown.
/// - dz is kept through the stance and the rise of the next swing; while that swing descends
///   without contact it returns to 0 with touchdownRelease (0: it stays, the ground the foot last
///   found, until the next contact measures it again).
class TouchdownControl {
 public:
  explicit TouchdownControl(const StabilizerParameters& k) : depth_(k.lateContactDepth), release_(k.touchdownRelease) {}
  /// dz [m] from the planned foot height z [m] and rate zdot [m/s] at time t [s]; `touching`:
  /// the foot touches something (early contact), `contact`: it stands on the ground (ends a late
  /// search).
  /// `soleZ`: the foot's estimated sole height [m], in the frame of the plan.
  double update(double t, double z, double zdot, bool plannedContact, bool touching, bool contact, double soleZ,
                double dt);
  double offset() const { return dz_; }
  /// A replan took over d [m] of the offset into the plan (its foothold moved by d): dz -= d.
  void giveToPlan(double d) { dz_ -= d; }

 private:
  double depth_, release_;
  double dz_ = 0.0;
  bool found_ = true;       // ground found since the planned touchdown
  bool wasPlanned_ = true;  // the plan's contact flag last tick
  bool held_ = false;       // early: stopped where it touched, in this swing
  double apexZ_ = 0.0, apexT_ = 0.0, descentSpeed_ = 0.0;
};

/// Re-anchoring of the plan to the feet where they are: all targets move with the load-weighted
/// offset o = s_l o_l + (1 - s_l) o_r of the estimated feet from the planned ones, and the feet's
/// orientations turn about z with the load-weighted yaw offset psi = s_l psi_l + (1 - s_l) psi_r
/// (a standing foot that has twisted on the ground; the torso keeps its planned yaw: turning it
/// too doubled the torso pitch error on stairs_up_down), both low-pass filtered with anchorTime
/// while the feet carry load. A swing foot lets go of them with swingAnchorTime on its way, so that it lands on
/// its foothold in the world, at its yaw (terrain edges are there), not where the anchor would put
/// it: the drift of a step does not carry over to the next.
/// With ownYaw (LOLA's, since GroundFrame) each foot in planned contact turns with its own filtered yaw
/// offset psi_f instead of psi: a foot that lands at its planned yaw beside a stance foot twisted
/// by 10 deg is then not turned by the other's twist at its touchdown (with psi its heel hit the
/// other's toe). psi_f needs no contact foot to be turned away from the yaw it has.
/// With swingAimStanceYaw a swing foot f lets go of them towards the planned step turned by the
/// yaw psi_o of the foot o it steps from, p_f + (R(psi_o) - I)(p_f - p_o) (p the planned sole
/// centres): the step is made in the stance foot's frame, as planned, when that foot has turned on
/// the ground; f's own yaw still goes to its planned one in the world.
class PlanAnchor {
 public:
  explicit PlanAnchor(const StabilizerParameters& k)
      : time_(k.anchorTime),
        swingTime_(k.swingAnchorTime),
        ownYaw_(k.anchorOwnYaw),
        stanceYawAim_(k.swingAimStanceYaw) {}
  /// footOffset: estimated - planned sole centre [m]; footYawOffset: estimated - planned sole yaw [rad];
  /// plannedSole: the planned sole centres p_f [m].
  void update(const std::array<Eigen::Vector2d, 2>& footOffset, const std::array<double, 2>& footYawOffset,
              double leftShare, bool loaded, const std::array<bool, 2>& plannedContact,
              const std::array<Eigen::Vector2d, 2>& plannedSole, double dt);
  const Eigen::Vector2d& offset() const { return anchor_; }            ///< for the CoM [m]
  const Eigen::Vector2d& foot(int f) const { return footAnchor_[f]; }  ///< for foot f [m]
  double yaw() const { return yaw_; }                                  ///< psi, filtered [rad]
  double footYaw(int f) const { return footYaw_[f]; }                  ///< for foot f [rad]

 private:
  double time_, swingTime_;
  bool ownYaw_, stanceYawAim_;
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, 2> footAnchor_ = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double yaw_ = 0.0;
  std::array<double, 2> footYaw_ = {0.0, 0.0};
};

/// The ground a landed foot stands on, corrected from the leg kinematics, and the swing foot's aim.
/// A late foot's search ends when it touches, and a foot running ahead of its target touches
/// while the target is still above it (by 11-15 mm after a 2 cm late landing): the foot then stands
/// on ground lower than it believes (plan + touchdown offset), and the IK's targets lie above the
/// real feet. A swing foot placed from them lands that much lower in the world: on the same ground
/// that is right (the ground found continues), but a planned step down to other ground becomes an
/// early strike. So:
/// - Belief: once per stance, when the landed foot f has been in contact and flat in the plan for
///   settleTime, f is measured from the other foot o: m = b_o + (z_f - z_o), z the lowest points
///   of the estimated soles (a trailing toe's tip), b = plan + offset + delta the believed ground
///   (o's from when it was last flat). If o is in the air (a late foot that found the ground after
///   o lifted off), b_o and z_o are those of where o last stood. If |m - (plan_f + offset_f)| >
///   groundDeadband, delta_f = m - (plan_f + offset_f), else 0: the few mm per step that chaining
///   gathers on flat ground do not creep in. delta_f = 0 again when f lifts off.
/// - Frame: the targets of the feet in planned contact lie e = sum_f s_f (c_f - delta_f) above the
///   ground they believe (s_f the plan's load shares, c_f each foot's target height shift). A swing foot
///   whose foothold the plan has more than groundDeadband above or below the stance foot's ground,
///   or on another planned terrain box (the ground the stance foot found on its box says nothing of
///   the floor beside it: a box the plan has flush with the floor may stand higher), moves c_f to e
///   with swingAnchorTime: it lands at its planned height in the world. Otherwise c_f goes to the
///   stance foot's c: it lands as the stance foot stands (a planned box found lower is lower on
///   all of its top). Every change of planned box is other ground, even at equal planned height:
///   at a seam between two boxes the plan has level, a foot aims at its planned height too. A foot on the ground
///   keeps its c_f; the CoM target moves by sum_f s_f c_f (filtered with anchorTime), with the feet
///   that carry it. While a swing foot aims at its planned height in the world, the CoM target
///   moves by min(sum_f s_f c_f, e): the body goes down with it, by the stance foot's delta_o > 0
///   (else the swing leg reaches delta_o further than planned: on a 2 cm box the plan does not
///   know, the swing knee's least reserve went from 0.44 to 0.40 rad), never up (a stance foot
///   standing lower than believed would be stretched).
///   groundDeadband 0: off (c = delta = 0).
class GroundFrame {
 public:
  /// One foot's inputs, in the plan's frame [m, N].
  struct Foot {
    double planned = 0.0;   ///< the plan's sole height
    double offset = 0.0;    ///< its touchdown offset (TouchdownControl)
    double lowest = 0.0;    ///< the estimated sole's lowest point (lowestSolePoint)
    double foothold = 0.0;  ///< a swing foot's next planned touchdown height, or where it stands while flat
    int box = -1;           ///< the planned terrain box under that foothold (planner::boxUnder; -1: none)
    bool plannedContact = false, flat = false, contact = false;  ///< flat: phi_F = phi_T = 0 in the plan
  };
  explicit GroundFrame(const StabilizerParameters& k)
      : deadband_(k.groundDeadband),
        swingTime_(k.swingAnchorTime),
        settleTime_(k.groundSettleTime),
        comTime_(k.anchorTime) {}
  /// leftShare: the plan's load share of the left foot (distributeZmp). dt [s].
  void update(const std::array<Foot, 2>& feet, double leftShare, double dt);
  double error(int f) const { return delta_[f]; }  ///< delta_f, the believed ground's correction [m]
  double foot(int f) const { return shift_[f]; }   ///< c_f, foot f's target height shift [m]
  double com() const { return com_; }              ///< the CoM target's height shift [m]
  /// A replan moved foot f's planned ground by d [m] (a correction from where it landed): the part of
  /// delta_f that d covers goes into the plan, and c_f and the CoM's shift give it back, so that
  /// the targets stay where they are. Returns that part; the touchdown offset gives back the rest.
  /// The frame e is unchanged, so while a swing foot aims at other ground the CoM's shift then
  /// returns to e, s_f x above where it was: the plan's torso height, which has that ground now,
  /// takes over the part of the body's height the frame had kept low.
  double giveToPlan(int f, double d);

 private:
  void measure(const std::array<Foot, 2>& feet, double dt);
  /// Swing foot f's foothold is other ground than its stance foot's: it aims at its planned height.
  bool aimsAtOtherGround(const std::array<Foot, 2>& feet, int f) const;

  double deadband_, swingTime_, settleTime_, comTime_;
  std::array<double, 2> delta_ = {0.0, 0.0}, shift_ = {0.0, 0.0}, settled_ = {0.0, 0.0};
  std::array<double, 2> ground_ = {0.0, 0.0}, plannedGround_ = {0.0, 0.0};  // when last flat in planned contact
  std::array<int, 2> plannedBox_ = {-1, -1};                                // ... and its planned box
  std::array<bool, 2> measured_ = {true, true};  // this stance's measurement taken (none before a first swing)
  // Where each foot last stood: its believed ground b and lowest point z, while in contact.
  std::array<double, 2> stoodGround_ = {0.0, 0.0}, stoodLowest_ = {0.0, 0.0};
  double frame_ = 0.0, com_ = 0.0;
  double leftShare_ = 0.5;  // the last update's, for giveToPlan's CoM share (a replan comes before the update)
};

}  // namespace wpg::controllers
