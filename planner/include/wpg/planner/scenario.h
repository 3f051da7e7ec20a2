#pragma once
// A walking scenario as the planner sees it: where the feet start, the foothold sequence, the
// terrain as the plan believes it; loaded from scenarios/*.yaml by wpg::config (the file's world
// and test bounds go to the simulation and the tests: config::ScenarioFile).

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace wpg::planner {

enum class Side { kLeft, kRight };

/// Which collocation Stage 4 uses; everything else is shared.
enum class CollocationMode { kQuintic, kCubic };

/// Position of a foot's reference point on the sole [m] and its yaw about z [rad]; the foot is flat.
struct FootPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

/// One physical step: the `side` foot moves to `target` during [t_i, t_i + duration]; the first
/// 20 % are double support, the rest single support (Sec. IV, Stage 1).
struct Step {
  Side side = Side::kLeft;
  FootPose target;
  double duration = 0.0;  ///< T_step [s]
};

/// An axis-aligned box of terrain (a platform, a stair) [m]. The planner's boxes are where the plan
/// believes them; the simulation's (sim::World) are where they are.
struct TerrainBox {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< full extents along x, y, z

  double top() const { return center.z() + 0.5 * size.z(); }
};

/// The torso's lean relative to upright [rad] (torsoRotation): pitch about its y axis (positive
/// forward), roll about its x axis.
struct TorsoLean {
  double pitch = 0.0;
  double roll = 0.0;
  bool upright() const { return pitch == 0.0 && roll == 0.0; }
};

/// At plan time `time` the footholds from step `fromStep` on become `steps` (a new goal, a shortened
/// step, stop now, a box that was not announced). The online planner learns it at its first
/// trigger at or after `time` (online_input.h).
struct StepEvent {
  std::string name;
  double time = 0.0;         ///< [s], plan time
  std::size_t fromStep = 0;  ///< the first step replaced
  std::vector<Step> steps;   ///< at least one
};

/// From plan time `time` on, walk at (vx, vy) [m/s] in the frame of the feet's mean heading,
/// turning at omega [rad/s]; piecewise constant until the next command.
struct VelocityCommand {
  double time = 0.0;
  double vx = 0.0, vy = 0.0, omega = 0.0;
};

/// The velocity-command mode: footsteps generated online from the command in force (online_input.h).
///
/// | field        | unit | meaning                                                            |
/// |--------------|------|--------------------------------------------------------------------|
/// | commands     | -    | by time, the first at 0; the last must be zero: the robot stops     |
/// | stepDuration | s    | T_step of every generated step                                     |
/// | width        | m    | lateral distance of the feet when walking straight (stance frame)  |
/// | maxTurn      | rad  | largest yaw of a swing foot relative to the stance foot            |
/// | maxAcceleration | m/s^2 | the walking velocity follows a command change at most this fast |
/// | maxAngularAcceleration | rad/s^2 | ... and the yaw rate                                 |
struct CommandMode {
  std::vector<VelocityCommand> commands;
  double stepDuration = 0.8;
  double width = 0.2;
  double maxTurn = 0.3;
  double maxAcceleration = 0.1;
  double maxAngularAcceleration = 0.1;
  bool active() const { return !commands.empty(); }
};

struct Scenario {
  std::string name;
  std::string description;
  FootPose startLeft, startRight;
  std::vector<Step> steps;
  double stepHeight = 0.0;          ///< Delta z_step [m]
  double finalDoubleSupport = 0.0;  ///< standing after the last step [s]
  /// Standing in double support before the first step's own (0.2 T_step) [s]: the weight shift
  /// that lets the ZMP start the CoM moving from rest within the support polygon (Stage 4's
  /// boundary corrections); 0 is the paper's timing.
  double initialDoubleSupport = 0.3;
  CollocationMode collocation = CollocationMode::kQuintic;
  TorsoLean torsoLean;  ///< reached over the first double support, held after
  std::vector<TerrainBox> terrain;
  std::vector<StepEvent> events;  ///< by time; they need replanning in the closed loop
  CommandMode command;            ///< active: `steps` is empty, the footsteps come from it
  /// Receding horizon: every plan holds at most this many steps from the replanning step on,
  /// and ends standing (0: the whole walk). 2 is the paper's previous method.
  int horizon = 0;
};

}  // namespace wpg::planner
