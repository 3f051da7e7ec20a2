// The command-line arguments and the inputs they name.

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
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"

namespace wpg::cli {
namespace {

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

}  // namespace

const std::set<std::string> kRenderOptions = {"--fps",     "--width",    "--height",    "--camera",
                                              "--quality", "--overlays", "--offscreen", "--gl"};
std::set<std::string> with(std::set<std::string> a, const std::set<std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

CommandArguments parseCommandArguments(const std::vector<std::string>& args) {
  CommandArguments a;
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
    } else if (arg == "--zmp-ends") {
      const std::string ends = value();
      if (ends != "corrected" && ends != "as-planned")
        throw UsageError{"--zmp-ends: expected corrected or as-planned, got '" + ends + "'"};
      a.zmpEndsAsPlanned = ends == "as-planned";
    } else if (arg == "--vertical") {
      const std::string bounds = value();
      if (bounds != "limits" && bounds != "stretched")
        throw UsageError{"--vertical: expected limits or stretched, got '" + bounds + "'"};
      a.vertical = bounds == "limits" ? planner::VerticalBounds::kLimits : planner::VerticalBounds::kStretched;
    } else if (arg == "--horizon") {
      const double n = parseNumber(arg, value());
      if (!(n >= 2.0) || n != std::floor(n) || n > 1000.0) {
        throw UsageError{"--horizon: expected a whole number of steps >= 2"};
      }
      a.horizon = static_cast<int>(n);
    } else if (arg == "--summary") {
      a.summary = value();
    } else if (arg == "--replan") {
      a.replan = true;
    } else if (arg == "--ablation") {
      a.ablation = true;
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
    } else if (arg == "--model-error") {
      a.modelError = value();
    } else if (arg == "--joints") {
      const std::string joints = value();
      if (joints != "elastic" && joints != "rigid")
        throw UsageError{"--joints: expected elastic or rigid, got '" + joints + "'"};
      a.elasticJoints = joints == "elastic";
    } else if (arg == "--sensors") {
      a.sensors = value();
      if (a.sensors.empty()) throw UsageError{"--sensors: expected ideal, lola or a file"};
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
    } else if (arg == "--gl") {
      a.render.gl = sim::parseGlBackend(value(), "--gl");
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

/// The robot and the scenario; the controller file too when the command runs the closed loop.
Inputs loadInputs(const CommandArguments& a, bool closedLoop) {
  Inputs in;
  in.robot = config::loadRobotParameters(a.robot);
  in.scenario = config::loadScenario(a.scenario, in.robot);
  in.options.collocation = a.collocationGiven ? a.collocation : in.scenario.collocation;
  in.options.vertical = a.vertical;
  if (a.horizon > 0) in.scenario.horizon = a.horizon;
  in.replan = a.replan || planner::needsReplanning(in.scenario);
  if (a.zmpEndsAsPlanned) {  // the paper's Stage 4: Stage 2's ZMP as it is, no refinement
    in.options.zmpEnds = planner::ZmpEnds::kAsPlanned;
    in.options.refineAbove = std::numeric_limits<double>::infinity();
  }
  if (closedLoop) {
    in.loop.parameters = config::loadControllerParameters(a.controller);
    in.loop.sensors = a.sensors == "ideal"  ? sim::SensorModelParameters::ideal()
                      : a.sensors == "lola" ? config::loadSensorParameters(dataPath("models/lola/sensors.yaml"))
                                            : config::loadSensorParameters(a.sensors);
    if (!a.modelError.empty()) in.modelError = config::loadModelError(a.modelError);
    in.loop.controllerModel = nominalModelPath();
    in.loop.disturbances = config::loadDisturbances(a.scenario);
    in.elasticJoints = a.elasticJoints;
  }
  return in;
}

std::unique_ptr<sim::Simulation> simulationFor(const Inputs& in) {
  auto simulation = std::make_unique<sim::Simulation>(simulatedModelPath(in.elasticJoints), in.scenario.terrain,
                                                      sim::WorldPlacement{}, sim::robotStart(in.scenario),
                                                      in.loop.disturbances.patches);
  if (!in.modelError.empty()) simulation->applyModelError(in.modelError);
  return simulation;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::array<double, 8> medianStageTimesMs(const std::vector<planner::StageTimes>& runs) {
  std::array<std::vector<double>, 8> stages;
  for (const planner::StageTimes& t : runs) {
    const double v[8] = {
        t.footMotion, t.zmp,    t.torsoHeightDesired, t.torsoHeightLimits, t.provisionalCollocation, t.collocation,
        t.com,        t.total()};
    for (int i = 0; i < 8; ++i) stages[i].push_back(v[i] * 1e3);
  }
  std::array<double, 8> medians{};
  for (int i = 0; i < 8; ++i) medians[i] = median(stages[i]);
  return medians;
}

}  // namespace wpg::cli
