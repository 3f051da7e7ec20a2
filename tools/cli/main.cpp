// wpg: the command line of the walking-pattern testbed.
//
//   wpg plan <scenario.yaml> [--collocation quintic|cubic] [--csv FILE] [--dt S] [--repeat N]
//            [--robot FILE]
//
// Exit codes: 0 success, 2 bad input (the message names file, line and field).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/controllers/closed_loop.h"
#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/renderer.h"
#include "wpg/sim/video.h"

namespace {

using namespace wpg;

constexpr int kBadInput = 2;

/// Bad command-line input: printed with the usage, exit code 2.
struct UsageError {
  std::string message;
};

const char* kUsage =
    "usage: wpg plan <scenario.yaml> [--collocation quintic|cubic] [--csv FILE] [--dt S] [--repeat N]\n"
    "                [--robot FILE]\n"
    "       wpg sim <scenario.yaml> [--collocation quintic|cubic] [--log FILE] [--until S] [--robot FILE]\n"
    "                [--controller FILE]\n"
    "                [--video FILE.mp4] [--frames DIR] [render options]\n"
    "       wpg snapshot <scenario.yaml> --time S --out FILE.png [--collocation ...] [render options]\n"
    "       wpg compare <scenario.yaml> [--robot FILE] [--controller FILE]\n"
    "       wpg report <scenario.yaml> --out DIR [--robot FILE] [--controller FILE]\n"
    "  --collocation  Stage 4 method (default: the scenario's, else quintic)\n"
    "  --csv FILE     write the trajectories sampled every --dt seconds (default 0.01 s)\n"
    "  --repeat N     plan N times, report the median time of each stage (default 1)\n"
    "  --robot FILE   robot parameters (default: models/lola/robot.yaml of this project)\n"
    "  --controller FILE  (sim, snapshot, compare, report) gains and limits of the SIK layer\n"
    "                 (default: models/lola/controller.yaml of this project)\n"
    "  --log FILE     (sim) write every control step as CSV\n"
    "  --until S      (sim) stop at plan time S seconds\n"
    "  --video FILE   (sim) render the run headless (OSMesa) into an H.264 MP4 (needs ffmpeg)\n"
    "  --frames DIR   (sim) render the run into DIR/frame_000000.png, ... (DIR new or empty)\n"
    "  --time S, --out FILE.png  (snapshot) render the closed loop at plan time S into a PNG\n"
    "  --out DIR      (report) HTML report with the paper's figures (needs python3-matplotlib)\n"
    "render options:\n"
    "  --fps F        frames per second of --video / --frames (default 30)\n"
    "  --width W --height H  frame size in pixels (default 1280 x 720)\n"
    "  --camera C     track (follows the robot, default), side, front or iso\n"
    "  --quality Q    fast (no shadows, no multisampling; default) or good (shadows, 4x MSAA)\n"
    "  --overlays L   comma list of footholds,zmp_path,zmp,measured_zmp,com,support,text\n"
    "                 (default: all; none: no overlays)\n"
    "  --offscreen WxH  off-screen buffer size when the frame exceeds the model's\n"
    "sim exits with 1 when the robot falls.\n";

struct PlanArguments {
  std::string scenario;
  std::string robot = std::string(WPG_SOURCE_DIR) + "/models/lola/robot.yaml";
  std::string controller = std::string(WPG_SOURCE_DIR) + "/models/lola/controller.yaml";
  std::string csv;
  bool collocationGiven = false;
  planner::CollocationMode collocation = planner::CollocationMode::kQuintic;
  double dt = 0.01;
  int repeat = 1;
  std::string log;
  double until = -1.0;
  // Rendering (sim, snapshot).
  std::string video, frames, out;
  double fps = 30.0;
  double time = -1.0;  ///< snapshot time [s]
  sim::RenderSettings render;
  bool renderOptionGiven = false;
  std::set<std::string> given;  ///< the options on the command line

  /// UsageError unless every given option is one `command` takes.
  void allowOnly(const char* command, const std::set<std::string>& allowed) const {
    for (const std::string& option : given) {
      if (!allowed.count(option))
        throw UsageError{std::string(command) + ": option " + option + " does not apply here"};
    }
  }
};

const std::set<std::string> kRenderOptions = {"--fps",     "--width",    "--height",   "--camera",
                                              "--quality", "--overlays", "--offscreen"};
std::set<std::string> with(std::set<std::string> a, const std::set<std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

/// "footholds,zmp,..." -> the overlays switched on.
sim::Overlays parseOverlays(const std::string& list) {
  sim::Overlays o;
  if (list == "all") return o;
  o = {false, false, false, false, false, false, false};
  if (list == "none") return o;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    if (item == "footholds") {
      o.footholds = true;
    } else if (item == "zmp_path") {
      o.zmpPath = true;
    } else if (item == "zmp") {
      o.plannedZmp = true;
    } else if (item == "measured_zmp") {
      o.measuredZmp = true;
    } else if (item == "com") {
      o.comProjection = true;
    } else if (item == "support") {
      o.supportPolygon = true;
    } else if (item == "text") {
      o.text = true;
    } else {
      throw UsageError{"--overlays: unknown overlay '" + item +
                       "' (expected all, none or a comma list of footholds, zmp_path, zmp, measured_zmp, com, "
                       "support, text)"};
    }
  }
  return o;
}

double parseNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(value)) {
    throw UsageError{option + ": expected a number, got '" + text + "'"};
  }
  return value;
}

PlanArguments parsePlanArguments(const std::vector<std::string>& args) {
  PlanArguments a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{arg + ": missing value"};
      return args[++i];
    };
    if (!arg.empty() && arg[0] == '-') a.given.insert(arg);
    if (arg == "--collocation") {
      const std::string mode = value();
      if (mode != "quintic" && mode != "cubic")
        throw UsageError{"--collocation: expected quintic or cubic, got '" + mode + "'"};
      a.collocation = mode == "quintic" ? planner::CollocationMode::kQuintic : planner::CollocationMode::kCubic;
      a.collocationGiven = true;
    } else if (arg == "--csv") {
      a.csv = value();
    } else if (arg == "--dt") {
      a.dt = parseNumber(arg, value());
      if (!(a.dt > 0.0)) throw UsageError{"--dt: expected a time step > 0 s"};
    } else if (arg == "--repeat") {
      const double n = parseNumber(arg, value());
      if (!(n >= 1 && n <= 100000 && n == std::floor(n))) throw UsageError{"--repeat: expected a whole number >= 1"};
      a.repeat = static_cast<int>(n);
    } else if (arg == "--log") {
      a.log = value();
    } else if (arg == "--until") {
      a.until = parseNumber(arg, value());
      if (!(a.until >= 0.0)) throw UsageError{"--until: expected a time >= 0 s"};
    } else if (arg == "--robot") {
      a.robot = value();
    } else if (arg == "--controller") {
      a.controller = value();
    } else if (arg == "--video") {
      a.video = value();
    } else if (arg == "--frames") {
      a.frames = value();
    } else if (arg == "--out") {
      a.out = value();
    } else if (arg == "--time") {
      a.time = parseNumber(arg, value());
      if (!(a.time >= 0.0)) throw UsageError{"--time: expected a plan time >= 0 s"};
    } else if (arg == "--fps") {
      a.fps = parseNumber(arg, value());
      if (!(a.fps > 0.0 && a.fps <= 240.0)) throw UsageError{"--fps: expected a frame rate in (0, 240]"};
      a.renderOptionGiven = true;
    } else if (arg == "--width" || arg == "--height") {
      const double n = parseNumber(arg, value());
      if (!(n >= 16 && n <= 8192 && n == std::floor(n)))
        throw UsageError{arg + ": expected whole pixels in [16, 8192]"};
      (arg == "--width" ? a.render.width : a.render.height) = static_cast<int>(n);
      a.renderOptionGiven = true;
    } else if (arg == "--offscreen") {
      const std::string v = value();
      int w = 0, h = 0;
      char x = 0, rest = 0;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 16 || h < 16 || w > 8192 ||
          h > 8192) {
        throw UsageError{"--offscreen: expected WIDTHxHEIGHT in pixels (16..8192), got '" + v + "'"};
      }
      a.render.offscreenWidth = w;
      a.render.offscreenHeight = h;
      a.renderOptionGiven = true;
    } else if (arg == "--camera") {
      const std::string c = value();
      if (c == "track") {
        a.render.camera = sim::CameraView::kTrack;
      } else if (c == "side") {
        a.render.camera = sim::CameraView::kSide;
      } else if (c == "front") {
        a.render.camera = sim::CameraView::kFront;
      } else if (c == "iso") {
        a.render.camera = sim::CameraView::kIso;
      } else {
        throw UsageError{"--camera: expected track, side, front or iso, got '" + c + "'"};
      }
      a.renderOptionGiven = true;
    } else if (arg == "--quality") {
      const std::string q = value();
      if (q != "fast" && q != "good") throw UsageError{"--quality: expected fast or good, got '" + q + "'"};
      a.render.quality = q == "fast" ? sim::RenderQuality::kFast : sim::RenderQuality::kGood;
      a.renderOptionGiven = true;
    } else if (arg == "--overlays") {
      a.render.overlays = parseOverlays(value());
      a.renderOptionGiven = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"unknown option '" + arg + "'"};
    } else if (a.scenario.empty()) {
      a.scenario = arg;
    } else {
      throw UsageError{"more than one scenario given ('" + a.scenario + "', '" + arg + "')"};
    }
  }
  if (a.scenario.empty()) throw UsageError{"no scenario given"};
  return a;
}

/// The robot, the scenario and the planner options a command works on.
struct Inputs {
  planner::RobotParameters robot;
  planner::Scenario scenario;
  planner::PlannerOptions options;
  controllers::ClosedLoopOptions loop;  ///< from the controller file
};

/// The robot and the scenario; the controller file too when the command runs the closed loop.
Inputs loadInputs(const PlanArguments& a, bool closedLoop = true) {
  Inputs in;
  in.robot = config::loadRobotParameters(a.robot);
  in.scenario = config::loadScenario(a.scenario, in.robot);
  in.options.collocation = a.collocationGiven ? a.collocation : in.scenario.collocation;
  if (closedLoop) in.loop = config::loadControllerParameters(a.controller);
  return in;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void printRuntimeTable(const std::vector<planner::StageTimes>& runs) {
  // Paper, Sec. V: i7-4770S, platform scenario, 20 steps, 17.6 s.
  const double paper[8] = {0.251, 0.203, 0.027, 1.309, 1.245, 5.221, 0.214, 8.470};
  auto stage = [&](auto member) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(member(r) * 1e3);
    return median(v);
  };
  const double ours[8] = {stage([](const auto& r) { return r.footMotion; }),
                          stage([](const auto& r) { return r.zmp; }),
                          stage([](const auto& r) { return r.torsoHeightDesired; }),
                          stage([](const auto& r) { return r.torsoHeightLimits; }),
                          stage([](const auto& r) { return r.provisionalCollocation; }),
                          stage([](const auto& r) { return r.collocation; }),
                          stage([](const auto& r) { return r.com; }),
                          stage([](const auto& r) { return r.total(); })};
  std::printf("runtime [ms], median of %zu  stage 1    2      3.1    3.2    4.1    4.2    5      total\n", runs.size());
  std::printf("  paper (i7-4770S, platform)    ");
  for (double v : paper) std::printf(" %6.3f", v);
  std::printf("\n  wpg                           ");
  for (double v : ours) std::printf(" %6.3f", v);
  std::printf("\n");
}

void printSummary(const planner::Scenario& s, const planner::WalkingPattern& p, planner::CollocationMode mode) {
  int overlapping = 0;
  for (bool o : p.torsoHeight().overlapping) overlapping += o;
  std::printf("scenario          %s (%zu steps, %.2f s)\n", s.name.c_str(), s.steps.size(), p.endTime());
  std::printf("collocation       %s, %zu knots\n", mode == planner::CollocationMode::kQuintic ? "quintic" : "cubic",
              p.horizontal().knots.size());
  std::printf("residual RMS      x %.3f N m, y %.3f N m (eq. 5, between the knots)\n", p.horizontal().residualRmsX,
              p.horizontal().residualRmsY);
  std::printf("z_t limits        min distance %.4f m; limits overlap at %d of %zu control points\n",
              p.minimumLimitDistance(), overlapping, p.torsoHeight().controlTimes.size());
}

/// Replaces `path` by what `write` puts into a temporary file, only if `write` succeeds.
template <class Write>
void writeAtomically(const std::string& path, Write&& write) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw config::ConfigError(path + ": cannot open for writing");
    write(out);
    if (!out) {
      std::remove(temporary.c_str());
      throw config::ConfigError(path + ": error while writing");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw config::ConfigError(path + ": cannot write (" + std::strerror(errno) + ")");
  }
}

/// Writes the sampled trajectories to `path` through a temporary file renamed at the end, so a
/// failure leaves no half-written file.
void writePlanCsv(std::ostream& out, const planner::WalkingPattern& p, double dt);

void writeCsv(const std::string& path, const planner::WalkingPattern& p, double dt) {
  writeAtomically(path, [&](std::ostream& out) { writePlanCsv(out, p, dt); });
}

/// The trajectories every dt seconds, a header row of names and units first.
void writePlanCsv(std::ostream& out, const planner::WalkingPattern& p, double dt) {
  {
    out << std::setprecision(9);
    out << "t[s],phase,stance";
    for (const char* name : {"left", "right"}) {
      for (const char* q : {"x[m]", "y[m]", "z[m]", "vx[m/s]", "vy[m/s]", "vz[m/s]", "ax[m/s2]", "ay[m/s2]", "az[m/s2]",
                            "qw", "qx", "qy", "qz", "phi_F[rad]", "phi_T[rad]", "contact"}) {
        out << "," << name << "_" << q;
      }
    }
    for (const char* name : {"rmt", "com"}) {
      for (const char* q :
           {"x[m]", "y[m]", "z[m]", "vx[m/s]", "vy[m/s]", "vz[m/s]", "ax[m/s2]", "ay[m/s2]", "az[m/s2]"}) {
        out << "," << name << "_" << q;
      }
    }
    out << ",zmp_x[m],zmp_y[m],zmp_z[m]\n";
    const auto steps = static_cast<long>(std::floor(p.endTime() / dt + 1e-9));
    for (long k = 0; k <= steps; ++k) {
      const planner::PatternSample s = p.sample(std::min(p.endTime(), k * dt));
      out << s.t << "," << (s.doubleSupport ? "DS" : "SS") << ","
          << (s.stance == planner::Side::kLeft ? "left" : "right");
      for (const planner::FootSample* f : {&s.left, &s.right}) {
        for (const Eigen::Vector3d* v : {&f->motion.position, &f->motion.velocity, &f->motion.acceleration}) {
          out << "," << v->x() << "," << v->y() << "," << v->z();
        }
        out << "," << f->orientation.w() << "," << f->orientation.x() << "," << f->orientation.y() << ","
            << f->orientation.z() << "," << f->phi_F << "," << f->phi_T << "," << f->inContact;
      }
      for (const planner::PointMotion* m : {&s.rmt, &s.com}) {
        for (const Eigen::Vector3d* v : {&m->position, &m->velocity, &m->acceleration}) {
          out << "," << v->x() << "," << v->y() << "," << v->z();
        }
      }
      out << "," << s.zmp.x() << "," << s.zmp.y() << "," << s.zmp.z() << "\n";
    }
  }
}

int plan(const std::vector<std::string>& args) {
  const PlanArguments a = parsePlanArguments(args);
  a.allowOnly("plan", {"--collocation", "--csv", "--dt", "--repeat", "--robot"});
  const Inputs in = loadInputs(a, false);
  const planner::RobotParameters& robot = in.robot;
  const planner::Scenario& scenario = in.scenario;
  const planner::PlannerOptions& options = in.options;
  std::vector<planner::StageTimes> runs;
  planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, options);
  runs.push_back(pattern.stageTimes());
  for (int i = 1; i < a.repeat; ++i) runs.push_back(planner::planWalkingPattern(scenario, robot, options).stageTimes());
  printRuntimeTable(runs);
  printSummary(scenario, pattern, options.collocation);
  if (!a.csv.empty()) {
    writeCsv(a.csv, pattern, a.dt);
    std::printf("csv               %s (every %.3f s)\n", a.csv.c_str(), a.dt);
  }
  return 0;
}

const char* fallText(wpg::sim::FallReason reason) {
  switch (reason) {
    case wpg::sim::FallReason::kTorsoTooLow:
      return "torso too low";
    case wpg::sim::FallReason::kTorsoTilted:
      return "torso tilted";
    case wpg::sim::FallReason::kBodyContact:
      return "body contact";
    default:
      return "none";
  }
}

constexpr double kDegrees = 180.0 / M_PI;

/// Torso roll and pitch [rad] from the IMU quaternion.
Eigen::Vector2d rollPitch(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0))};
}

/// The closed loop's per-step CSV log (planned and measured CoM and ZMP, torso roll and pitch,
/// joint angles and targets, foot wrenches and contacts, planned and real sole positions), every
/// `every`-th control step, with a header row of names and units.
class SimLog {
 public:
  SimLog(const mjModel& m, int every) : every_(every) {
    out_ << std::setprecision(7);
    out_ << "t[s],com_plan_x[m],com_plan_y[m],com_plan_z[m],com_x[m],com_y[m],com_z[m],zmp_plan_x[m],zmp_plan_y[m],"
            "zmp_x[m],zmp_y[m],torso_roll[rad],torso_pitch[rad]";
    for (int i = 0; i < m.nu; ++i) out_ << "," << mj_id2name(&m, mjOBJ_ACTUATOR, i) << "[rad]";
    for (int i = 0; i < m.nu; ++i) out_ << "," << mj_id2name(&m, mjOBJ_ACTUATOR, i) << "_target[rad]";
    for (const char* side : {"left", "right"}) {
      for (const char* q : {"fx[N]", "fy[N]", "fz[N]", "tx[Nm]", "ty[Nm]", "tz[Nm]", "heel_contact", "toe_contact"}) {
        out_ << "," << side << "_" << q;
      }
    }
    for (const char* side : {"left", "right"}) {
      for (const char* q :
           {"sole_plan_x[m]", "sole_plan_y[m]", "sole_plan_z[m]", "sole_x[m]", "sole_y[m]", "sole_z[m]"}) {
        out_ << "," << side << "_" << q;
      }
    }
    out_ << "\n";
  }
  void record(const controllers::StepRecord& r) {
    if (steps_++ % every_ != 0) return;
    const sim::Simulation& s = *r.simulation;
    const mjModel& mm = s.model();
    const Eigen::Vector3d com = s.centerOfMass();
    const auto zmp = s.measuredZmp(r.plan->zmp.z());
    const Eigen::Vector2d tilt = rollPitch(s.imu().orientation);
    out_ << r.t << "," << r.plan->com.position.x() << "," << r.plan->com.position.y() << "," << r.plan->com.position.z()
         << "," << com.x() << "," << com.y() << "," << com.z() << "," << r.plan->zmp.x() << "," << r.plan->zmp.y()
         << "," << (zmp ? zmp->x() : NAN) << "," << (zmp ? zmp->y() : NAN) << "," << tilt.x() << "," << tilt.y();
    for (int i = 0; i < mm.nu; ++i) out_ << "," << s.data().qpos[mm.jnt_qposadr[mm.actuator_trnid[2 * i]]];
    for (int i = 0; i < mm.nu; ++i) out_ << "," << s.data().ctrl[i];
    for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
      const sim::Wrench w = s.footWrench(side);
      const sim::FootContact c = s.contact(side);
      out_ << "," << w.force.x() << "," << w.force.y() << "," << w.force.z() << "," << w.torque.x() << ","
           << w.torque.y() << "," << w.torque.z() << "," << c.heel << "," << c.toe;
    }
    for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
      const Eigen::Vector3d& planned = (side == planner::Side::kLeft ? r.plan->left : r.plan->right).motion.position;
      const Eigen::Vector3d real = s.soleCenter(side);
      out_ << "," << planned.x() << "," << planned.y() << "," << planned.z() << "," << real.x() << "," << real.y()
           << "," << real.z();
    }
    out_ << "\n";
  }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
  int every_, steps_ = 0;
};

int simulate(const std::vector<std::string>& args) {
  const PlanArguments a = parsePlanArguments(args);
  a.allowOnly("sim", with(kRenderOptions,
                          {"--collocation", "--log", "--until", "--robot", "--controller", "--video", "--frames"}));
  const Inputs in = loadInputs(a);
  const planner::RobotParameters& robot = in.robot;
  const planner::Scenario& scenario = in.scenario;
  const planner::PlannerOptions& options = in.options;
  const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, options);
  const std::string model = std::string(WPG_SOURCE_DIR) + "/models/lola/lola.xml";
  sim::Simulation simulation(model, scenario.terrain);
  controllers::ClosedLoopOptions loop = in.loop;
  loop.until = a.until;
  if (a.renderOptionGiven && a.video.empty() && a.frames.empty()) {
    throw UsageError{"render options (--fps, --width, --camera, ...) need --video or --frames"};
  }
  if (!a.log.empty()) sim::checkWritable(a.log);

  // Rendering: only with --video or --frames (otherwise no GL context exists). Outputs are
  // checked (ffmpeg, writable paths, buffer size) before the run starts.
  const std::string mode = options.collocation == planner::CollocationMode::kQuintic ? "quintic" : "cubic";
  std::unique_ptr<sim::VideoEncoder> video;
  std::unique_ptr<sim::FrameDirectory> frames;
  std::unique_ptr<sim::OffscreenRenderer> renderer;
  if (!a.video.empty() || !a.frames.empty()) {
    renderer = std::make_unique<sim::OffscreenRenderer>(simulation, a.render,
                                                        sim::overlayPlan(scenario, robot, pattern, mode));
    if (!a.video.empty()) video = std::make_unique<sim::VideoEncoder>(a.video, a.render.width, a.render.height, a.fps);
    if (!a.frames.empty()) frames = std::make_unique<sim::FrameDirectory>(a.frames, a.render.width, a.render.height);
  }
  // Frame k shows plan time k / fps; the frames cover [0, end of the run): ceil(T fps) of them.
  const double runEnd = a.until >= 0.0 ? a.until : pattern.endTime() + loop.holdTime;
  int nextFrame = 0;
  auto renderStep = [&](const controllers::StepRecord& r) {
    if (!renderer || r.t + 1e-9 < nextFrame / a.fps || nextFrame / a.fps > runEnd - 1e-9) return;
    const std::vector<unsigned char>& rgb = renderer->render(*r.simulation, r.plan, r.t);
    if (video) video->write(rgb);
    if (frames) frames->write(rgb);
    ++nextFrame;
  };

  std::unique_ptr<SimLog> log;
  if (!a.log.empty()) log = std::make_unique<SimLog>(simulation.model(), 1);
  loop.onStep = [&](const controllers::StepRecord& r) {
    renderStep(r);
    if (log) log->record(r);
  };
  const controllers::ClosedLoopSummary r = controllers::runClosedLoop(pattern, robot, simulation, loop);
  std::printf("scenario          %s, %s collocation, %.2f s planned + %.1f s standing\n", scenario.name.c_str(),
              options.collocation == planner::CollocationMode::kQuintic ? "quintic" : "cubic", pattern.endTime(),
              loop.holdTime);
  if (r.fall.fallen()) {
    std::printf("result            FELL at %.3f s: %s (%s)\n", r.fall.time, fallText(r.fall.reason),
                r.fall.detail.c_str());
  } else {
    std::printf("result            no fall (%.2f s simulated)\n", r.simulatedTime);
  }
  std::printf("torso error       max |roll| %.2f deg, max |pitch| %.2f deg (IMU vs upright)\n",
              r.maxTorsoRollError * kDegrees, r.maxTorsoPitchError * kDegrees);
  std::printf("ZMP tracking      RMS %.1f mm (F/T vs plan)\n", r.zmpTrackingRms * 1e3);
  std::printf("reserves          knee %.3f rad, ankle %.3f rad (least distance to a limit)\n", r.minKneeReserve,
              r.minAnkleReserve);
  std::printf("landing           max %.1f mm from the planned foothold\n", r.maxLandingError * 1e3);
  std::printf(
      "arms              max |L_z| %.3f N m s commanded (%.3f without the arms' null-space motion), "
      "max |foot yaw torque| %.1f N m\n",
      r.maxVerticalMomentum, r.maxVerticalMomentumWithoutArms, r.maxFootYawTorque);
  std::printf("real-time factor  %.1f\n", r.realTimeFactor);
  if (!a.log.empty()) {
    writeAtomically(a.log, [&](std::ostream& out) { out << log->text(); });
    std::printf("log               %s\n", a.log.c_str());
  }
  if (video) {
    video->finish();
    std::printf("video             %s (%d frames, %d x %d px, %g frames/s)\n", a.video.c_str(), video->frames(),
                a.render.width, a.render.height, a.fps);
  }
  if (frames) {
    frames->finish();
    std::printf("frames            %s/frame_*.png (%d frames, %d x %d px)\n", a.frames.c_str(), frames->frames(),
                a.render.width, a.render.height);
  }
  return r.fall.fallen() ? 1 : 0;
}

/// One rendered frame of the closed loop at a chosen plan time.
int snapshot(const std::vector<std::string>& args) {
  const PlanArguments a = parsePlanArguments(args);
  a.allowOnly("snapshot", with(kRenderOptions, {"--collocation", "--time", "--out", "--robot", "--controller"}));
  if (a.out.empty()) throw UsageError{"snapshot: --out FILE.png is required"};
  if (a.time < 0.0) throw UsageError{"snapshot: --time S is required"};
  const Inputs in = loadInputs(a);
  const planner::WalkingPattern pattern = planner::planWalkingPattern(in.scenario, in.robot, in.options);
  controllers::ClosedLoopOptions loop = in.loop;
  if (a.time > pattern.endTime() + loop.holdTime) {
    std::ostringstream s;
    s << "snapshot: --time " << a.time << " s is after the run's end (" << pattern.endTime() + loop.holdTime << " s)";
    throw UsageError{s.str()};
  }
  sim::checkWritable(a.out);
  sim::Simulation simulation(std::string(WPG_SOURCE_DIR) + "/models/lola/lola.xml", in.scenario.terrain);
  const std::string mode = in.options.collocation == planner::CollocationMode::kQuintic ? "quintic" : "cubic";
  sim::OffscreenRenderer renderer(simulation, a.render, sim::overlayPlan(in.scenario, in.robot, pattern, mode));
  loop.until = a.time;
  planner::PatternSample last;
  double lastTime = 0.0;
  loop.onStep = [&](const controllers::StepRecord& r) {
    last = *r.plan;
    lastTime = r.t;
  };
  const controllers::ClosedLoopSummary r = controllers::runClosedLoop(pattern, in.robot, simulation, loop);
  sim::writePng(a.out, renderer.render(simulation, &last, lastTime), renderer.width(), renderer.height());
  if (r.fall.fallen()) {
    std::printf("snapshot          %s at %.3f s: the robot FELL at %.3f s (%s)\n", a.out.c_str(), lastTime, r.fall.time,
                fallText(r.fall.reason));
    return 1;
  }
  std::printf("snapshot          %s (%d x %d px, %s at %.3f s)\n", a.out.c_str(), renderer.width(), renderer.height(),
              in.scenario.name.c_str(), lastTime);
  return 0;
}

/// The Python interpreter with Debian's matplotlib: $WPG_PYTHON, else /usr/bin/python3 (Debian's
/// python3-matplotlib installs for it, not for other interpreters on PATH), else python3 on PATH.
std::string reportPython() {
  if (const char* p = std::getenv("WPG_PYTHON"); p && *p) return p;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  const std::string onPath = sim::findOnPath("python3");
  if (onPath.empty()) throw wpg::Error("report: no python3 found (tools/setup installs python3-matplotlib)");
  return onPath;
}

/// Runs a shell command, returns its exit status and its combined output.
int runCommand(const std::string& command, std::string& output) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A report of one scenario: the plan and the closed-loop runs of both collocation modes as CSV
/// (DIR/data), the paper's figures made from them by tools/report/make_report.py (matplotlib) and
/// DIR/index.html. Everything is made in DIR.partial and renamed to DIR at the end.
int report(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const PlanArguments a = parsePlanArguments(args);
  a.allowOnly("report", {"--out", "--robot", "--controller"});
  if (a.out.empty()) throw UsageError{"report: --out DIR is required"};
  std::error_code error;
  if (fs::exists(a.out, error) && !(fs::is_directory(a.out, error) && fs::is_empty(a.out, error))) {
    throw wpg::Error("report: " + a.out + " exists and is not an empty directory");
  }
  std::string trimmed = a.out;
  while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
  const std::string temporary = trimmed + ".partial";
  sim::checkWritable(temporary);
  const std::string python = reportPython();
  const std::string script = std::string(WPG_SOURCE_DIR) + "/tools/report/make_report.py";
  std::string output;
  if (runCommand(shellQuoted(python) + " -c 'import matplotlib'", output) != 0) {
    throw wpg::Error("report: " + python +
                     " cannot import matplotlib; install Debian's python3-matplotlib (tools/setup "
                     "does)");
  }
  const Inputs in = loadInputs(a);
  const planner::Scenario& scenario = in.scenario;
  const planner::RobotParameters& robot = in.robot;

  // Plan and run both modes first: a scenario that fails to plan leaves nothing behind.
  struct Run {
    const char* name;
    planner::CollocationMode mode;
    std::unique_ptr<planner::WalkingPattern> pattern;
    std::string log;
    controllers::ClosedLoopSummary summary;
    std::array<double, 8> stageMedians{};  ///< [s], stages 1 ... 5 and the total, of 11 plans
  } runs[2] = {{"cubic", planner::CollocationMode::kCubic, nullptr, "", {}, {}},
               {"quintic", planner::CollocationMode::kQuintic, nullptr, "", {}, {}}};
  for (Run& run : runs) {
    planner::PlannerOptions options;
    options.collocation = run.mode;
    run.pattern = std::make_unique<planner::WalkingPattern>(planner::planWalkingPattern(scenario, robot, options));
    std::array<std::vector<double>, 8> stages;
    for (int k = 0; k < 11; ++k) {
      const planner::StageTimes t = planner::planWalkingPattern(scenario, robot, options).stageTimes();
      const double v[8] = {
          t.footMotion, t.zmp,    t.torsoHeightDesired, t.torsoHeightLimits, t.provisionalCollocation, t.collocation,
          t.com,        t.total()};
      for (int i = 0; i < 8; ++i) stages[i].push_back(v[i]);
    }
    for (int i = 0; i < 8; ++i) run.stageMedians[i] = median(stages[i]);
    sim::Simulation simulation(std::string(WPG_SOURCE_DIR) + "/models/lola/lola.xml", scenario.terrain);
    SimLog log(simulation.model(), 10);  // every 10 ms
    controllers::ClosedLoopOptions loop = in.loop;
    loop.onStep = [&](const controllers::StepRecord& r) { log.record(r); };
    run.summary = controllers::runClosedLoop(*run.pattern, robot, simulation, loop);
    run.log = log.text();
    std::printf(
        "%-8s closed loop: %s\n", run.name,
        run.summary.fall.fallen() ? ("FELL at " + std::to_string(run.summary.fall.time) + " s").c_str() : "no fall");
  }

  fs::remove_all(temporary, error);
  fs::create_directories(temporary + "/data", error);
  if (error) throw wpg::Error("report: cannot create " + temporary + "/data (" + error.message() + ")");
  auto cleanUp = [&] { fs::remove_all(temporary, error); };
  try {
    const std::string data = temporary + "/data/";
    for (const Run& run : runs) {
      writeCsv(data + "plan_" + run.name + ".csv", *run.pattern, 0.01);
      writeAtomically(data + "sim_" + run.name + ".csv", [&](std::ostream& out) { out << run.log; });
      // Stage 3.2: the control points with their limits.
      writeAtomically(data + "torso_limits_" + run.name + ".csv", [&](std::ostream& out) {
        const planner::TorsoHeight& h = run.pattern->torsoHeight();
        out << std::setprecision(9) << "t[s],z_min[m],z_max[m],z_t[m],overlapping\n";
        for (std::size_t k = 0; k < h.controlTimes.size(); ++k) {
          out << h.controlTimes[k] << "," << h.zMin[k] << "," << h.zMax[k] << "," << h.controlValues[k] << ","
              << (h.overlapping[k] ? 1 : 0) << "\n";
        }
      });
    }
    // Stage 1's control points (the breakpoints of the swing-foot splines).
    writeAtomically(data + "foot_control_points.csv", [&](std::ostream& out) {
      out << std::setprecision(9) << "foot,quantity,t[s],value\n";
      const planner::FootMotion& feet = runs[1].pattern->feet();
      for (const auto& [name, foot] : {std::pair{"left", &feet.left}, std::pair{"right", &feet.right}}) {
        for (const auto& [quantity, spline] :
             {std::pair{"x", &foot->x}, std::pair{"y", &foot->y}, std::pair{"z", &foot->z},
              std::pair{"phi_F", &foot->phi_F}, std::pair{"phi_T", &foot->phi_T}}) {
          for (double t : spline->breakpoints())
            out << name << "," << quantity << "," << t << "," << spline->evaluate(t) << "\n";
        }
      }
    });
    writeAtomically(data + "steps.csv", [&](std::ostream& out) {
      out << std::setprecision(9) << "step,side,t_start[s],t_end[s],x[m],y[m],z[m],yaw[rad],rise[m]\n";
      const auto& times = runs[1].pattern->feet().stepTimes;
      double footZ[2] = {scenario.startLeft.position.z(), scenario.startRight.position.z()};
      out << "-1,left,0,0," << scenario.startLeft.position.x() << "," << scenario.startLeft.position.y() << ","
          << scenario.startLeft.position.z() << "," << scenario.startLeft.yaw << ",0\n";
      out << "-1,right,0,0," << scenario.startRight.position.x() << "," << scenario.startRight.position.y() << ","
          << scenario.startRight.position.z() << "," << scenario.startRight.yaw << ",0\n";
      for (std::size_t i = 0; i < scenario.steps.size(); ++i) {
        const planner::Step& step = scenario.steps[i];
        double& z = footZ[step.side == planner::Side::kLeft ? 0 : 1];
        out << i << "," << (step.side == planner::Side::kLeft ? "left" : "right") << "," << times[i] << ","
            << times[i + 1] << "," << step.target.position.x() << "," << step.target.position.y() << ","
            << step.target.position.z() << "," << step.target.yaw << "," << step.target.position.z() - z << "\n";
        z = step.target.position.z();
      }
    });
    writeAtomically(data + "robot.csv", [&](std::ostream& out) {
      out << std::setprecision(9) << "quantity,value\n"
          << "foot_length[m]," << robot.foot.length << "\nfoot_width[m]," << robot.foot.width << "\nknee_min[rad],"
          << robot.leg.knee.min << "\nknee_max[rad]," << robot.leg.knee.max << "\nankle_min[rad],"
          << robot.leg.ankle.min << "\nankle_max[rad]," << robot.leg.ankle.max << "\n";
    });
    writeAtomically(data + "summary.csv", [&](std::ostream& out) {
      out << std::setprecision(6)
          << "mode,fell,fall_time[s],fall_reason,max_roll[deg],max_pitch[deg],zmp_rms[mm],knee_reserve[rad],"
             "ankle_reserve[rad],landing[mm],real_time_factor\n";
      for (const Run& run : runs) {
        const auto& r = run.summary;
        out << run.name << "," << (r.fall.fallen() ? "yes" : "no") << ","
            << (r.fall.fallen() ? std::to_string(r.fall.time) : std::string("-")) << ","
            << (r.fall.fallen() ? fallText(r.fall.reason) : "none") << "," << r.maxTorsoRollError * kDegrees << ","
            << r.maxTorsoPitchError * kDegrees << "," << r.zmpTrackingRms * 1e3 << "," << r.minKneeReserve << ","
            << r.minAnkleReserve << "," << r.maxLandingError * 1e3 << "," << r.realTimeFactor << "\n";
      }
    });
    writeAtomically(data + "runtime.csv", [&](std::ostream& out) {
      // Paper, Sec. V: i7-4770S, platform scenario; ours: this machine, this scenario, median of 11.
      const double paper[8] = {0.251, 0.203, 0.027, 1.309, 1.245, 5.221, 0.214, 8.470};
      const char* names[8] = {"1", "2", "3.1", "3.2", "4.1", "4.2", "5", "total"};
      out << std::setprecision(6) << "stage,paper[ms],cubic[ms],quintic[ms]\n";
      for (int k = 0; k < 8; ++k) {
        out << names[k] << "," << paper[k];
        for (const Run& run : runs) out << "," << run.stageMedians[k] * 1e3;
        out << "\n";
      }
    });
    writeAtomically(data + "scenario.txt", [&](std::ostream& out) {
      out << scenario.name << "\n" << scenario.description << "\n";
    });

    output.clear();
    if (runCommand(shellQuoted(python) + " " + shellQuoted(script) + " " + shellQuoted(temporary), output) != 0) {
      throw wpg::Error("report: making the figures failed:\n" + output);
    }
    fs::remove_all(a.out, error);  // empty, checked above
    fs::rename(temporary, a.out, error);
    if (error) throw wpg::Error("report: cannot rename " + temporary + " to " + a.out + " (" + error.message() + ")");
  } catch (...) {
    cleanUp();
    throw;
  }
  std::printf("report            %s/index.html (figures: %s/*.png, data: %s/data/*.csv)\n", a.out.c_str(),
              a.out.c_str(), a.out.c_str());
  return 0;
}

/// Paper Figs. 10 and 11: both collocation modes on one scenario.
int compare(const std::vector<std::string>& args) {
  const PlanArguments a = parsePlanArguments(args);
  a.allowOnly("compare", {"--robot", "--controller"});
  const Inputs in = loadInputs(a);
  const planner::RobotParameters& robot = in.robot;
  const planner::Scenario& scenario = in.scenario;
  struct Row {
    controllers::ClosedLoopSummary summary;
    double up = 0.0, down = 0.0, jerkJump = 0.0;
  } rows[2];
  const planner::CollocationMode modes[2] = {planner::CollocationMode::kCubic, planner::CollocationMode::kQuintic};
  for (int i = 0; i < 2; ++i) {
    planner::PlannerOptions options;
    options.collocation = modes[i];
    const planner::WalkingPattern pattern = planner::planWalkingPattern(scenario, robot, options);
    sim::Simulation simulation(std::string(WPG_SOURCE_DIR) + "/models/lola/lola.xml", scenario.terrain);
    controllers::ClosedLoopOptions loop = in.loop;
    // Height change of every step's swing foot: stepping up (> 1 cm) or down (< -1 cm).
    std::vector<double> rise;
    double footZ[2] = {scenario.startLeft.position.z(), scenario.startRight.position.z()};
    for (const planner::Step& step : scenario.steps) {
      double& z = footZ[step.side == planner::Side::kLeft ? 0 : 1];
      rise.push_back(step.target.position.z() - z);
      z = step.target.position.z();
    }
    // Torso error (IMU roll or pitch) while stepping up and while stepping down.
    loop.onStep = [&](const controllers::StepRecord& r) {
      const auto& times = pattern.feet().stepTimes;
      const auto it = std::upper_bound(times.begin(), times.end(), r.t);
      if (it == times.begin() || it == times.end()) return;
      const double dz = rise[static_cast<std::size_t>(it - times.begin()) - 1];
      const double error = rollPitch(r.simulation->imu().orientation).cwiseAbs().maxCoeff();
      if (dz > 0.01) rows[i].up = std::max(rows[i].up, error);
      if (dz < -0.01) rows[i].down = std::max(rows[i].down, error);
    };
    rows[i].summary = controllers::runClosedLoop(pattern, robot, simulation, loop);
    double jump = 0.0;
    const planner::PiecewisePolynomial& y = pattern.com(1);
    for (std::size_t k = 1; k < y.segmentCount(); ++k) {
      const double h = y.breakpoints()[k] - y.breakpoints()[k - 1];
      jump = std::max(jump, std::abs(y.segment(k - 1).evaluate(h, 3) - y.segment(k).evaluate(0.0, 3)));
    }
    rows[i].jerkJump = jump;
  }
  auto reduction = [](double previous, double proposed) {
    return previous > 0.0 ? 100.0 * (proposed - previous) / previous : 0.0;
  };
  std::printf("scenario %s                        cubic (old)   quintic (new)   change\n", scenario.name.c_str());
  for (int i = 0; i < 2; ++i) {
    if (rows[i].summary.fall.fallen()) {
      std::printf("  %s FELL at %.2f s (%s): the numbers below cover the run until then\n",
                  i == 0 ? "cubic" : "quintic", rows[i].summary.fall.time, fallText(rows[i].summary.fall.reason));
    }
  }
  std::printf("  max |torso error| stepping up    %8.2f deg  %8.2f deg    %+6.0f %%  (paper: -44 %%)\n",
              rows[0].up * kDegrees, rows[1].up * kDegrees, reduction(rows[0].up, rows[1].up));
  std::printf("  max |torso error| stepping down  %8.2f deg  %8.2f deg    %+6.0f %%  (paper: -42 %%)\n",
              rows[0].down * kDegrees, rows[1].down * kDegrees, reduction(rows[0].down, rows[1].down));
  std::printf("  lateral CoM jerk, largest jump   %8.2f m/s3 %8.2f m/s3\n", rows[0].jerkJump, rows[1].jerkJump);
  std::printf("  knee reserve                     %8.3f rad  %8.3f rad    %+6.0f %%  (paper: +54 %%)\n",
              rows[0].summary.minKneeReserve, rows[1].summary.minKneeReserve,
              reduction(rows[0].summary.minKneeReserve, rows[1].summary.minKneeReserve));
  std::printf("  ankle reserve                    %8.3f rad  %8.3f rad    %+6.0f %%  (paper: +222 %%)\n",
              rows[0].summary.minAnkleReserve, rows[1].summary.minAnkleReserve,
              reduction(rows[0].summary.minAnkleReserve, rows[1].summary.minAnkleReserve));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::fputs(kUsage, args.empty() ? stderr : stdout);
      return args.empty() ? kBadInput : 0;
    }
    if (args[0] == "plan") return plan({args.begin() + 1, args.end()});
    if (args[0] == "sim") return simulate({args.begin() + 1, args.end()});
    if (args[0] == "compare") return compare({args.begin() + 1, args.end()});
    if (args[0] == "snapshot") return snapshot({args.begin() + 1, args.end()});
    if (args[0] == "report") return report({args.begin() + 1, args.end()});
    throw UsageError{"unknown command '" + args[0] + "'"};
  } catch (const UsageError& e) {
    std::fprintf(stderr, "wpg: %s\n%s", e.message.c_str(), kUsage);
    return kBadInput;
  } catch (const wpg::Error& e) {
    std::fprintf(stderr, "wpg: %s\n", e.what());
    return kBadInput;
  }
}
