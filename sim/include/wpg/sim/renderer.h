#pragma once
// Headless off-screen rendering of a simulation with MuJoCo's renderer in an EGL or OSMesa context
// (gl_context.h; no X server, no GPU needed): RGB frames of the robot, its world and the walking
// pattern's overlays.
//
// Only the objects of this header create a GL context; a simulation without one pays nothing.
//
// | setting          | unit | meaning                                                         |
// |------------------|------|-----------------------------------------------------------------|
// | width, height    | px   | frame size; at most the off-screen buffer                        |
// | offscreenWidth,  | px   | off-screen buffer to allocate (0: the model's <visual><global    |
// |  offscreenHeight |      | offwidth offheight>); must hold width x height                   |
// | camera           | -    | track (follows the pelvis, default), side, front, iso            |
// | quality          | -    | fast: no shadows, no multisampling; good: shadows, 4x MSAA,      |
// |                  |      | reflections (several times slower in software)                   |
// | overlays         | -    | which of the walking pattern's overlays are drawn                 |
// | gl               | -    | egl or osmesa; unset: $WPG_GL, else EGL where it works, else      |
// |                  |      | OSMesa (chooseGlBackend)                                          |

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wpg/error.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"
#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/gl_context.h"
#include "wpg/sim/simulation.h"

namespace wpg::sim {

// Rendering's errors: InputError for settings that cannot work (frame size, buffer), IoError when
// the GL context or a file fails.

enum class CameraView { kTrack, kSide, kFront, kIso };
enum class RenderQuality { kFast, kGood };

/// Which overlays are drawn (all by default).
struct Overlays {
  bool footholds = true;       ///< the planned footholds, outlined soles
  bool zmpPath = true;         ///< the planned ZMP path of the whole pattern
  bool plannedZmp = true;      ///< the current planned ZMP (green)
  bool measuredZmp = true;     ///< the ZMP from the F/T sensors (red)
  bool comProjection = true;   ///< the full-body CoM projected onto the support height (blue)
  bool supportPolygon = true;  ///< the current planned support polygon (yellow)
  bool ground = true;          ///< the ground the controller has each standing foot on (magenta soles)
  bool text = true;            ///< scenario, collocation mode, time
};

struct RenderSettings {
  int width = 1280, height = 720;
  int offscreenWidth = 0, offscreenHeight = 0;
  CameraView camera = CameraView::kTrack;
  RenderQuality quality = RenderQuality::kFast;
  Overlays overlays;
  std::optional<GlBackend> gl;
};

/// What the overlays show that does not change during a run.
struct OverlayPlan {
  std::vector<planner::FootPose> footholds;  ///< start poses and every step's target
  planner::FootGeometry foot;
  std::vector<Eigen::Vector3d> zmpPath;  ///< the planned ZMP sampled along the pattern [m]
  std::string scenario, collocation;     ///< for the text overlay
};

/// The footholds, sole size and ZMP path of `pattern` for the overlays.
OverlayPlan overlayPlan(const planner::Scenario& scenario, const planner::RobotParameters& robot,
                        const planner::WalkingPattern& pattern, const std::string& collocation);

/// Renders frames of one simulation. Throws InputError if the frame does not fit the off-screen
/// buffer (the message says how to raise it) or the GL backend's library is missing, IoError if it
/// cannot make a context.
class OffscreenRenderer {
 public:
  OffscreenRenderer(const Simulation& simulation, const RenderSettings& settings, OverlayPlan plan);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// The simulation's current state with the overlays of `sample` (nullptr: no sample overlays),
  /// as width x height RGB pixels, rows from the top; planTime [s] goes into the text overlay.
  /// `ground`, if given: the ground height [m] the controller believes under each foot (left,
  /// right; WalkingController::believedGround), drawn as a sole at the planned foot's place.
  const std::vector<unsigned char>& render(const Simulation& simulation, const planner::PatternSample* sample,
                                           double planTime, const std::array<double, 2>* ground = nullptr);

  int width() const { return settings_.width; }
  int height() const { return settings_.height; }
  /// The GL backend rendering, and why it was chosen.
  const GlChoice& glChoice() const { return glChoice_; }

 private:
  struct Gl;  // the GL context and MuJoCo's rendering state
  void addOverlays(const Simulation& simulation, const planner::PatternSample* sample,
                   const std::array<double, 2>* ground);
  void placeCamera(const Simulation& simulation);

  RenderSettings settings_;
  GlChoice glChoice_;
  OverlayPlan plan_;
  std::unique_ptr<Gl> gl_;
  std::vector<unsigned char> upsideDown_, pixels_;
  std::vector<int> footGeoms_;  // drawn translucent under ZMP overlays
  int pelvis_ = 0;              // body the tracking camera follows
  Eigen::Vector3d pathCenter_ = Eigen::Vector3d::Zero();
  double pathExtent_ = 1.0;
  double lineWidth_ = 2.0;  // px
};

/// Writes RGB pixels as a PNG file, through a temporary name renamed at the end. IoError on failure.
void writePng(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

}  // namespace wpg::sim
