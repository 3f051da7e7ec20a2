#pragma once
// The MuJoCo simulation of the robot in a scenario's world: fixed time step, sensors, contact
// states, measured ZMP, full-body CoM and fall detection. Deterministic for the same inputs.
//
// What the controller reads comes from the MJCF sensors only, through the sensor model
// (sensor_model.h). Everything else here is ground truth, for metrics, logs and rendering;
// it is given in the scenario's frame (see WorldPlacement).
//
// Time step: the model's, 1 ms. Rigid model (lola.xml): MuJoCo's semi-implicit Euler (damping
// implicit, stiffness explicit); stiff position servos (kp = 10^4 N m/rad on the legs) stay stable
// because the joints carry armature (0.2 kg m^2, the reflected rotor inertia) and damping
// (100 N m s/rad): the fastest joint time constant, armature / damping = 2 ms, and the contact
// time constant (12 ms, the sole pads') are at least twice the step. Elastic model
// (lola_elastic.xml): MuJoCo's implicit integrator (the velocity derivatives of damping and of the
// Coriolis terms implicit, stiffness explicit, as in Euler); with Euler the platform's torso
// verdict moved by 0.10 deg from 1 to 0.5 ms (docs/mujoco.md). Each leg joint has two modes,
// 34-60 Hz (the leg on servo and spring) and 96-211 Hz (the link against the spring, the foot's
// ankle joints the fastest); the slow ones get 17-29 samples per period, the fast ones 5-10 and
// are held by the spring's implicit damping: one step shrinks every mode (spectral radius
// <= 0.94, tests/sim/elastic_joints_test.cpp), at 4 ms one grows. Against 0.25 ms, the knee was off
// by 0.24 mrad at 1 ms and 0.08 mrad at 0.5 ms (MuJoCo 2.2.2, Euler; not re-measured).

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wpg/controllers/estimated_state.h"
#include "wpg/controllers/sensor_readings.h"
#include "wpg/error.h"
#include "wpg/planner/scenario.h"
#include "wpg/sim/parameters.h"

namespace wpg::sim {

// A model or world that cannot be used (missing file, MJCF error, unknown names, terrain in the way
// of the start pose) is a wpg::InputError; physics that fail while running is a wpg::SimulationError
// (wpg/error.h).

using controllers::ImuReading;
using controllers::Wrench;

/// Where the scenario's world lies in MuJoCo's: turned by `yaw` [rad] about the vertical and moved
/// horizontally by `offset` [m] (terrain and robot alike; the floor is the same plane). The
/// default is the identity. A controller must not be able to tell the difference.
struct WorldPlacement {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  double yaw = 0.0;
};

/// Where the robot stands at the start, in the scenario's frame: the midpoint of its two sole
/// centres [m] and its heading [rad] (the home pose faces +x at yaw 0).
struct RobotStart {
  Eigen::Vector3d midSole = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double width = 0.0;  ///< the soles' lateral distance [m]; > 0: the legs spread (hip and ankle roll) to it
};
/// Whether `body` is a sole segment's pad plate (lola_elastic.xml): a body on one slide joint.
bool isPadPlate(const mjModel& m, int body);

/// A scenario's start: the midpoint of the start footholds, the mean of their yaws and their
/// lateral distance, left minus right across the mean yaw.
RobotStart robotStart(const planner::Scenario& scenario);

/// The robot's MJCF with a floor, the world's terrain boxes (a world body "terrain_<name>" each,
/// placed by `placement`) and its friction patches (each a geom "patch_<name>" 2 mm thick on the
/// floor whose contact parameters win over the soles', MuJoCo's geom priority) added to its
/// worldbody. Throws InputError when the text has no <worldbody>.
std::string composeWorld(const std::string& robotXml, const World& world, const WorldPlacement& placement = {});

/// Ground contact of one foot's segments.
struct FootContact {
  bool heel = false;
  bool toe = false;
};

enum class FallReason { kNone, kTorsoTooLow, kTorsoTilted, kBodyContact };

struct FallStatus {
  FallReason reason = FallReason::kNone;
  double time = 0.0;   ///< simulation time of the check [s]
  std::string detail;  ///< e.g. the body that touched the ground
  bool fallen() const { return reason != FallReason::kNone; }
};

/// The force range [low, high] a drive of peak torques [peakLow, peakHigh] (MJCF forcerange) has
/// at link speed `speed` [rad/s]: driving (force along the speed) up to cornerSpeed the peak, then
/// falling linearly to 0 at noLoadSpeed and 0 beyond; braking the peak (noLoadSpeed 0: the peaks).
Eigen::Vector2d driveTorqueRange(double peakLow, double peakHigh, double speed, const DriveParameters& drives);

class Simulation {
 public:
  /// Loads the robot model at `modelPath` in `world` (a floor, the terrain as it is, the friction
  /// patches), in the model's "home" keyframe, standing at `start` if given (on terrain too; else
  /// where the model puts it). Throws InputError for a missing or malformed file, a model without
  /// the keyframe, a part or a sensor the project needs, or terrain that intersects the robot at
  /// the start.
  Simulation(const std::string& modelPath, const World& world, const WorldPlacement& placement = {},
             const std::optional<RobotStart>& start = std::nullopt);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const mjModel& model() const { return *model_; }
  const std::string& modelPath() const { return modelPath_; }
  const WorldPlacement& placement() const { return placement_; }
  /// The world it was loaded in; the closed loop applies its disturbances (pushes, sensor faults).
  const World& world() const { return world_; }
  const mjData& data() const { return *data_; }
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  /// Advances by one time step. SimulationError when MuJoCo met a bad number (and reset the state)
  /// or ran out of room for contacts or constraints.
  void step();
  /// Changes the time step to dt [s] (> 0, else InvalidArgumentError), e.g. to check convergence.
  void setTimestep(double dt);
  /// Changes the integrator (mjINT_EULER, mjINT_RK4, mjINT_IMPLICIT, mjINT_IMPLICITFAST), e.g. to
  /// compare them; InvalidArgumentError for another value.
  void setIntegrator(int integrator);
  /// The time the MJCF sensors' values describe [s]: MuJoCo computes them at the start of a step,
  /// so after a step they show the state one time step ago (after mj_forward: now).
  double sensorTime() const { return sensorTime_; }

  /// The drive model of the series-elastic joints from now on (parameters.h): the gear's Coulomb
  /// and viscous friction on the motor hinge (added to the MJCF's), play of +-backlash/2 in the spring (it carries
  /// -K dz(delta), dz the dead zone), the motor's torque-speed limit on the actuator's force range
  /// (driveTorqueRange). Joints without a spring keep theirs: the rigid model is the ideal one. The
  /// velocity feedforward share acts on every servo with velocity feedback (setTargets).
  void setDrives(const DriveParameters& drives);

  /// Elastomer pads under the soles from now on (parameters.h). Each sole segment's box sits on a
  /// plate that slides vertically on the joint "<side>_<segment>_pad" (lola_elastic.xml), held by a
  /// joint equality; this makes the equality the pad's spring k = E A / h and damper c = eta k / omega
  /// (MuJoCo's soft constraint, solved with the contacts, so the stiff pad needs no explicit spring),
  /// in series with the sole's own contact. Modulus 0 locks the plates again (the MJCF's equality:
  /// the sole's contact alone). A model without plates (lola.xml) keeps its contact. Throws
  /// InputError, changing nothing, for a pad the time step cannot hold: (w dt)^2 + 2 b dt > 3 for
  /// the plate's own mode (simulation.cpp), and InvalidArgumentError for a negative or NaN value.
  void setSolePads(const SolePads& pads);

  /// Position targets of the actuators, in the model's actuator order [rad]. A servo with velocity
  /// feedback (a position actuator with kv) tracks the targets' rate too: its control is
  /// q_d + (kv / kp) qdot_d, so that its force kp (q_d - q) + kv (qdot_d - qdot) damps the error, not
  /// the motion; qdot_d is the targets' change since the last call over the time between [rad/s],
  /// times the drives' velocityFeedforward (setDrives; 0 until then: the velocity loop damps).
  void setTargets(const Eigen::VectorXd& targets);
  /// The position targets the servos hold (the keyframe's until setTargets) [rad].
  const Eigen::VectorXd& targets() const { return targets_; }
  /// Index of the actuator, joint, sensor or site of that name (controllers::modelId: InputError
  /// naming the model and the name if there is none).
  int actuator(const std::string& name) const;
  int joint(const std::string& name) const;
  int sensor(const std::string& name) const;
  int site(const std::string& name) const;

  // Ground truth (metrics, logs, rendering), in the scenario's frame.

  /// The ankle force/torque sensor of a foot, noise-free: the wrench the foot receives through
  /// the sensor site from below it (ground contact, minus the weight and inertia of the part below
  /// the site), in world coordinates about the site.
  Wrench footWrench(planner::Side side) const;
  /// The torso IMU, noise-free, orientation in the scenario's frame.
  ImuReading imu() const;
  FootContact contact(planner::Side side) const;

  /// Link-side angle of a joint [rad]: its qpos, plus the deflection of its spring hinge
  /// "<name>_spring" when the joint is series-elastic (models/lola/lola_elastic.xml).
  double linkAngle(int joint) const;
  /// The spring hinge of a joint (-1: rigid).
  int springOf(int joint) const { return springs_[joint]; }
  /// A contact between two of the robot's own geoms (the legs and feet collide with each other).
  bool isSelfContact(const mjContact& contact) const;
  /// True when the model has series-elastic joints.
  bool elastic() const {
    return std::any_of(springs_.begin(), springs_.end(), [](int s) { return s >= 0; });
  }

  /// Full-body centre of mass [m].
  Eigen::Vector3d centerOfMass() const;
  /// ZMP on the plane z = groundHeight from the two ankle F/T sensors, with the weight of each foot
  /// below its sensor added at the foot's centre of mass (static compensation); empty without load.
  /// With minLoad > 0 [N], empty too while the feet's F/T sensors carry no more in total: the ZMP of a few
  /// newtons (a bounce at an impact) lies anywhere.
  std::optional<Eigen::Vector2d> measuredZmp(double groundHeight, double minLoad = 0.0) const;
  /// ZMP on the plane z = groundHeight from MuJoCo's contact forces on the feet.
  std::optional<Eigen::Vector2d> contactZmp(double groundHeight) const;

  FallStatus checkFall(const FallCriteria& criteria) const;

  /// Makes the simulated robot differ from its nominal model: each body's mass and inertia
  /// scaled, its CoM moved (MuJoCo's derived constants recomputed, the state kept). Call before
  /// running. InputError naming the file and the body for a body the model does not have.
  void applyModelError(const ModelError& error);

  /// Position [m] and orientation of the floating base (pelvis).
  Eigen::Vector3d basePosition() const;
  /// Moves the whole robot by `offset` [m] (its free joint), e.g. onto the scenario's start.
  void translateRobot(const Eigen::Vector3d& offset);

  /// An external force [N] on a body's centre of mass until changed (a push); InputError for
  /// an unknown body.
  void setExternalForce(const std::string& body, const Eigen::Vector3d& force);
  /// The same on the body with this id (no name lookup: for the control loop).
  void setExternalForce(int body, const Eigen::Vector3d& force);

  /// World position of a site [m].
  Eigen::Vector3d sitePosition(const std::string& name) const;
  /// World position of the centre of a foot's sole (site <side>_sole_site) [m].
  Eigen::Vector3d soleCenter(planner::Side side) const;
  /// Heading of a foot's sole in the scenario's frame: the angle of its x axis (toes) projected
  /// onto the ground, about z [rad].
  double soleYaw(planner::Side side) const;

 private:
  // The constructor's steps, in order.
  void loadWorld(const std::string& xml);  // model_ and data_ from the composed world's MJCF
  void placeWithWorld();                   // the keyframe's robot moved and turned with the world placement
  void findSprings();                      // springs_: joint "X_spring" of each joint X
  void findServos();                       // targets_ from the keyframe, servoLead_ = kv / kp per servo
  void findSensors();                      // the feet's F/T sensors and sole sites, the IMU
  void requireFreeStart() const;           // InputError for terrain that intersects the start pose
  /// The sole segments' pad plates (lola_elastic.xml; none in lola.xml), looked up once: all four or none.
  void findPads();
  /// The plates' contacts regularised as their segments' bodies' (body_invweight0), after every mj_setConst.
  void regularisePlateContacts();
  void checkPhysics() const;
  bool isFootGeom(int geom) const;
  void placeRobot(const RobotStart& start);
  /// Spreads the legs by hip and ankle roll until the soles are `width` [m] apart sideways, feet flat.
  void spreadLegs(double width);
  Eigen::Vector3d toScenario(const mjtNum* world) const;  // a point
  Eigen::Vector3d rotateToScenario(const Eigen::Vector3d& v) const;
  Eigen::Vector3d rotateToWorld(const Eigen::Vector3d& v) const;

  /// Ids of what the control loop reads every step, looked up once.
  struct FootIds {
    int force = -1, torque = -1;  // sensors
    int sensorSite = -1, body = -1, soleSite = -1;
  };
  const FootIds& foot(planner::Side side) const { return feet_[side == planner::Side::kLeft ? 0 : 1]; }

  std::string modelPath_;
  World world_;
  WorldPlacement placement_;
  Eigen::Matrix3d yaw_ = Eigen::Matrix3d::Identity();  // rotation of the placement
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, ModelDeleter> model_;  // owned (RAII), also on the constructor's errors
  std::unique_ptr<mjData, DataDeleter> data_;
  FootIds feet_[2];
  int imuOrientation_ = -1, imuGyro_ = -1, imuAccelerometer_ = -1;
  std::vector<int> footGeoms_[2][2];  // [left, right][heel, toe]
  struct Pad {
    int geom = -1, equality = -1;                     // the sole geom on the plate, the joint equality holding it
    std::string name;                                 // the plate's slide joint
    mjtNum solref[mjNREF] = {}, solimp[mjNIMP] = {};  // the MJCF's lock
  };
  std::vector<Pad> pads_;  // [left heel, left toe, right heel, right toe], or none
  int rootBody_ = -1;
  std::vector<int> springs_;  // per joint: its spring hinge, or -1
  double sensorTime_ = 0.0;
  Eigen::VectorXd targets_, targetRate_;  // [rad], [rad/s]
  Eigen::VectorXd servoLead_;             // per actuator: kv / kp [s] (0: no velocity feedback)
  double targetTime_ = -1.0;              // of the last setTargets [s] (negative: none yet)
  /// A series-elastic drive: its actuator, motor hinge, spring and the force range of the MJCF.
  struct Drive {
    int actuator = -1, motorDof = -1, springDof = -1, springQpos = -1;
    double stiffness = 0.0;                // of the spring [N m/rad]
    double peakLow = 0.0, peakHigh = 0.0;  // [N m]
    double friction = 0.0, damping = 0.0;  // of the motor hinge in the MJCF [N m], [N m s/rad]
  };
  void applyDrives();  // play and torque-speed limit for the step to come
  std::vector<Drive> drives_;
  DriveParameters driveParameters_;
  bool perStep_ = false;  // play or a torque-speed limit to apply before each step
};

}  // namespace wpg::sim
