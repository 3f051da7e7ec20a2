// The options of the wpg commands, each declared once in the group of commands that share it, and
// the inputs they name.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli.h"

namespace wpg::cli {

const char* const kExitCodes =
    "exit codes: 0 done; 1 the robot fell (sim, snapshot, compare), a run failed (sweep) or the report's\n"
    "robot fell (report); 2 bad input (a message names the file, field or option and the problem);\n"
    "3 internal error (a bug); 4 I/O failed (disk full, directory gone, ffmpeg or python died);\n"
    "5 the simulation failed (MuJoCo met a bad number); 6 the robot walked with violations (sim, compare,\n"
    "check: a joint beyond its range, a drive at its torque limit, the scenario's expect: bounds) or the\n"
    "plan breaks its own limits or consistency (plan); 130 interrupted (SIGINT, SIGTERM).\n"
    "Nothing half-written is left behind.\n";

namespace {

/// An option taking one of `choices`' names; `set` gets the value of the name given. Any other
/// name is an error listing the choices.
template <typename T>
CLI::Option* addChoice(CLI::App& command, const std::string& name,
                       const std::vector<std::pair<std::string, T>>& choices, std::function<void(T)> set,
                       const std::string& help) {
  std::string names, list;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    names += (i ? "|" : "") + choices[i].first;
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  }
  auto parse = [=](const std::string& text) {
    for (const auto& [key, value] : choices) {
      if (key == text) return set(value);
    }
    throw CLI::ValidationError(name, "expected " + list + ", got '" + text + "'");
  };
  return command.add_option_function<std::string>(name, parse, help)->type_name(names);
}

/// "footholds,zmp,..." -> the overlays switched on.
sim::Overlays parseOverlays(const std::string& list) {
  const std::vector<std::pair<std::string, bool sim::Overlays::*>> names = {
      {"footholds", &sim::Overlays::footholds}, {"zmp_path", &sim::Overlays::zmpPath},
      {"zmp", &sim::Overlays::plannedZmp},      {"measured_zmp", &sim::Overlays::measuredZmp},
      {"com", &sim::Overlays::comProjection},   {"support", &sim::Overlays::supportPolygon},
      {"ground", &sim::Overlays::ground},       {"text", &sim::Overlays::text}};
  sim::Overlays o;
  if (list == "all") return o;
  for (const auto& [name, member] : names) o.*member = false;
  if (list == "none") return o;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    const auto it = std::find_if(names.begin(), names.end(), [&](const auto& n) { return n.first == item; });
    if (it == names.end()) {
      throw CLI::ValidationError("--overlays", "unknown overlay '" + item +
                                                   "' (expected all, none or a comma list of footholds, zmp_path, "
                                                   "zmp, measured_zmp, com, support, ground, text)");
    }
    o.*(it->second) = true;
  }
  return o;
}

/// "WIDTHxHEIGHT" in pixels, each in [16, 8192].
std::pair<int, int> parsePixelSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 16 || h < 16 || w > 8192 ||
      h > 8192) {
    throw CLI::ValidationError("--offscreen", "expected WIDTHxHEIGHT in pixels (16..8192), got '" + text + "'");
  }
  return {w, h};
}

}  // namespace

CLI::Validator number(double low, double high, const std::string& unit) {
  const std::string range =
      std::isinf(high) ? (low == 0.0 ? ">= 0" : "> 0") : "in (0, " + CLI::detail::to_string(high) + "]";
  auto check = [=](std::string& text) -> std::string {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    const bool ok = !text.empty() && *end == '\0' && std::isfinite(v) && (low == 0.0 ? v >= 0.0 : v > 0.0) && v <= high;
    return ok ? std::string() : "expected a number " + range + " [" + unit + "], got '" + text + "'";
  };
  return CLI::Validator(check, "");
}

CLI::App* addCommand(CLI::App& wpg, const std::string& name, const std::string& description) {
  CLI::App* command = wpg.add_subcommand(name, description);
  command->footer(kExitCodes);
  return command;
}

void addRobotFileOption(CLI::App& command, std::string& robot) {
  command.add_option("--robot", robot, "robot parameters, format wpg-robot 1")
      ->type_name("FILE")
      ->default_str("models/lola/robot.yaml of this project");
}

void addScenarioArguments(CLI::App& command, ScenarioArguments& a) {
  command
      .add_option("scenario", a.scenario, "the scenario file (docs/scenarios.md), e.g. scenarios/flat_10_steps.yaml")
      ->required()
      ->type_name("SCENARIO.yaml");
  addRobotFileOption(command, a.robot);
}

void addPlannerArguments(CLI::App& command, PlannerArguments& a) {
  using planner::CollocationMode, planner::VerticalBounds;
  addChoice<CollocationMode>(
      command, "--collocation", {{"quintic", CollocationMode::kQuintic}, {"cubic", CollocationMode::kCubic}},
      [&a](CollocationMode m) { a.collocation = m; }, "Stage 4's collocation (default: the scenario's, else quintic)");
  addChoice<bool>(
      command, "--zmp-ends", {{"corrected", false}, {"as-planned", true}}, [&a](bool p) { a.zmpEndsAsPlanned = p; },
      "corrected (default: Stage 4 moves the ZMP near the ends so that the plan is consistent with its model, and "
      "refines its knots) or as-planned (the paper: Stage 2's ZMP as it is)");
  addChoice<VerticalBounds>(
      command, "--vertical", {{"limits", VerticalBounds::kLimits}, {"stretched", VerticalBounds::kStretched}},
      [&a](VerticalBounds v) { a.vertical = v; },
      "Stage 3.2's bounds: limits (default: the exact knee, ankle and hip limits) or stretched (the previous "
      "method: below the fully stretched knee only)");
  command
      .add_option("--horizon", a.horizon,
                  "a receding horizon: every plan holds N >= 2 steps and ends standing (the previous method: 2; "
                  "default: the scenario's); plan: the first of them")
      ->type_name("N")
      ->check(CLI::Range(2, 1000));
}

void addRobotArguments(CLI::App& command, RobotArguments& a) {
  command.add_option("--controller", a.controller, "gains and limits of the SIK layer, format wpg-controller 1")
      ->type_name("FILE")
      ->default_str("models/lola/controller.yaml of this project");
  command
      .add_option("--sensors", a.sensors,
                  "what the controller reads and how the drives act: lola (default, models/lola/sensors.yaml: "
                  "noise, biases, offsets, quantisation, filter, delay; the leg drives' friction, backlash and "
                  "torque-speed limit), ideal (none of them) or a wpg-sensors file")
      ->type_name("ideal|lola|FILE")
      ->check(CLI::Validator([](std::string& s) { return s.empty() ? "expected ideal, lola or a file" : ""; }, ""));
  command
      .add_option_function<std::uint64_t>(
          "--seed", [&a](std::uint64_t seed) { a.seed = seed; },
          "the sensor noise's seed, a whole number >= 0 (default: the sensors file's seed:)")
      ->check(CLI::Validator(
          [](std::string& s) {
            return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos
                       ? ""
                       : "expected a whole number >= 0, got " + s;
          },
          ""))
      ->type_name("N");
  command
      .add_option("--model-error", a.modelError,
                  "a wpg-model-error file: the simulated robot's bodies differ from the nominal model (mass scale, "
                  "CoM offset, joint_stiffness_scale); the planner and the controller keep the nominal one")
      ->type_name("FILE");
  addChoice<bool>(
      command, "--joints", {{"elastic", true}, {"rigid", false}}, [&a](bool e) { a.elasticJoints = e; },
      "the simulated robot: elastic (default: series-elastic leg joints, models/lola/lola_elastic.xml) or rigid "
      "(models/lola/lola.xml: no springs and no sole pads, so neither drive model nor pads); the controller's "
      "model is always the rigid, nominal one");
}

void addReplanArgument(CLI::App& command, bool& replan) {
  command.add_flag("--replan", replan,
                   "the WPG online, replanning at every step's start and every 0.6 s (controller.yaml: replanning) "
                   "even when the scenario needs none; a scenario with events, a command or a horizon always replans");
}

void addRenderArguments(CLI::App& command, RenderArguments& a) {
  CLI::Option_group* g = command.add_option_group("render options", "how --video, --frames and snapshot render");
  a.group = g;
  sim::RenderSettings& r = a.render;
  g->add_option("--fps", a.fps, "frames per second of --video and --frames")
      ->check(number(kPositive, 240.0, "1/s"))
      ->capture_default_str();
  g->add_option("--width", r.width, "frame width [px]")->check(CLI::Range(16, 8192))->capture_default_str();
  g->add_option("--height", r.height, "frame height [px]")->check(CLI::Range(16, 8192))->capture_default_str();
  using sim::CameraView;
  addChoice<CameraView>(
      *g, "--camera",
      {{"track", CameraView::kTrack},
       {"side", CameraView::kSide},
       {"front", CameraView::kFront},
       {"iso", CameraView::kIso}},
      [&r](CameraView c) { r.camera = c; }, "track (follows the robot, default), side, front or iso");
  addChoice<sim::RenderQuality>(
      *g, "--quality", {{"fast", sim::RenderQuality::kFast}, {"good", sim::RenderQuality::kGood}},
      [&r](sim::RenderQuality q) { r.quality = q; },
      "fast (no shadows, no multisampling; default) or good (shadows, 4x MSAA, reflections)");
  g->add_option_function<std::string>(
       "--overlays", [&r](const std::string& list) { r.overlays = parseOverlays(list); },
       "comma list of footholds, zmp_path, zmp, measured_zmp, com, support, text; all (default) or none")
      ->type_name("LIST");
  g->add_option_function<std::string>(
       "--offscreen",
       [&r](const std::string& size) { std::tie(r.offscreenWidth, r.offscreenHeight) = parsePixelSize(size); },
       "off-screen buffer size when the frame exceeds the model's")
      ->type_name("WxH");
  g->add_option_function<std::string>(
       "--gl", [&r](const std::string& b) { r.gl = sim::parseGlBackend(b, "--gl"); },
       "headless GL backend (default: $WPG_GL, else EGL where it works, else OSMesa; the choice is printed)")
      ->type_name("egl|osmesa");
}

Inputs loadInputs(const ScenarioArguments& s, const PlannerArguments* planner, const RobotArguments* robot,
                  bool replan) {
  Inputs in;
  in.robot = config::loadRobotParameters(s.robot);
  config::ScenarioFile file = config::loadScenario(s.scenario, in.robot);
  in.scenario = std::move(file.plan);
  in.world = std::move(file.world);
  in.options.collocation = in.scenario.collocation;
  if (planner) {
    if (planner->collocation) in.options.collocation = *planner->collocation;
    in.options.vertical = planner->vertical;
    if (planner->horizon > 0) in.scenario.horizon = planner->horizon;
    if (planner->zmpEndsAsPlanned) in.options.useZmpAsPlanned();
  }
  in.replan = replan || planner::needsReplanning(in.scenario);
  in.expect = file.expect;
  in.loop.expect = file.expectFor(in.options.collocation);
  if (robot) {
    in.loop.parameters = config::loadControllerParameters(robot->controller);
    in.loop.sensors = robot->sensors == "ideal"  ? sim::SensorModelParameters::ideal()
                      : robot->sensors == "lola" ? config::loadSensorParameters(dataPath("models/lola/sensors.yaml"))
                                                 : config::loadSensorParameters(robot->sensors);
    if (robot->seed) in.loop.sensors.seed = *robot->seed;
    if (!robot->modelError.empty()) in.modelError = config::loadModelError(robot->modelError);
    in.loop.controllerModel = nominalModelPath();
    in.elasticJoints = robot->elasticJoints;
  }
  return in;
}

std::unique_ptr<sim::Simulation> simulationFor(const Inputs& in) {
  auto simulation = std::make_unique<sim::Simulation>(simulatedModelPath(in.elasticJoints), in.world,
                                                      sim::WorldPlacement{}, sim::robotStart(in.scenario));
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

void printGlChoice(const sim::GlChoice& choice) {
  std::printf("rendering         GL backend %s (%s)\n", sim::glBackendName(choice.backend), choice.reason.c_str());
}

void addJobsOption(CLI::App& command, int& jobs) {
  command.add_option("--jobs", jobs, "runs at a time (default: one per core)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
}

void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& run,
                 const std::function<void(std::size_t)>& done) {
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::exception_ptr stop;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        run(i);
      } catch (...) {
        std::lock_guard<std::mutex> guard(lock);
        if (!stop) stop = std::current_exception();
        next = n;
        return;
      }
      std::lock_guard<std::mutex> guard(lock);
      done(i);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::min<int>(std::max(1, threads), static_cast<int>(n)); ++k) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (stop) std::rethrow_exception(stop);
}

}  // namespace wpg::cli
