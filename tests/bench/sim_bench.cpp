// Real-time factors (counter "rtf": simulated seconds per wall-clock second), no rendering:
//  - LOLA standing under position control at the model's time step (1 ms): physics alone (issue 4);
//  - the platform scenario closed loop: plan + sensor model + SIK (estimation, stabiliser, IK) +
//    physics at 1 kHz with the shipped controller file, with LOLA's sensor model (sensors=1) or
//    ideal sensors (0), with and without the arms' angular-momentum term, on the compliant robot
//    (elastic=1, models/lola/lola_elastic.xml, what `wpg` simulates by default) or the rigid one;
//    the time includes loading the model;
//  - the same run rendered headless into an MP4 (issue 6) at 30 frames/s, 640 x 480, in both
//    quality settings and with either GL backend (counter "frames"; the time is the whole run's
//    wall-clock time);
//  - the compliant robot's platform run per integrator (Euler, RK4, implicitfast) and physics time
//    step (1, 0.5 ms): speed and what the run gives (fell, largest torso error, ZMP RMS);
//  - the closed loop against the bare physics of the same run: the controls the closed loop sent,
//    replayed through mj_step alone from the same start (counter "loop_over_physics"), with MuJoCo's
//    own timers splitting one tick's physics (counters "*_us", microseconds per tick).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/closed_loop.h"
#include "wpg/sim/renderer.h"
#include "wpg/sim/simulation.h"
#include "wpg/sim/video.h"

namespace {

void BM_StandingRealTimeFactor(benchmark::State& state) {
  const std::string model = std::string(WPG_SOURCE_DIR) + "/models/lola/lola.xml";
  wpg::sim::Simulation sim(model, {});
  const int steps = 1000;  // one simulated second per iteration
  double simulated = 0.0, wall = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) sim.step();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += steps * sim.timestep();
  }
  state.counters["rtf"] = simulated / wall;
}
BENCHMARK(BM_StandingRealTimeFactor)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopPlatform(benchmark::State& state) {
  const std::string root = WPG_SOURCE_DIR;
  const auto robot = wpg::config::loadRobotParameters(root + "/models/lola/robot.yaml");
  const wpg::config::ScenarioFile file = wpg::config::loadScenario(root + "/scenarios/platform_12_5cm.yaml", robot);
  const wpg::planner::Scenario& scenario = file.plan;
  wpg::sim::ClosedLoopOptions options;
  options.parameters = wpg::config::loadControllerParameters(root + "/models/lola/controller.yaml");
  if (state.range(0) == 0) options.parameters.controller.ik.armMomentumGain = 0.0;
  if (state.range(1) == 1) options.sensors = wpg::config::loadSensorParameters(root + "/models/lola/sensors.yaml");
  options.controllerModel = root + "/models/lola/lola.xml";  // the controller's nominal model
  const std::string simulatedModel =
      root + (state.range(2) == 1 ? "/models/lola/lola_elastic.xml" : "/models/lola/lola.xml");
  double simulated = 0.0, wall = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto pattern = wpg::planner::planWalkingPattern(scenario, robot, {});
    wpg::sim::Simulation sim(simulatedModel, file.world);
    const auto summary = wpg::sim::runClosedLoop(pattern, robot, sim, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += sim.time();
    if (summary.fall.fallen()) state.SkipWithError("the robot fell");
  }
  state.counters["rtf"] = simulated / wall;
}
// Loads the shipped robot, the platform scenario and the controller with LOLA's sensor model.
struct PlatformRun {
  std::string root = WPG_SOURCE_DIR;
  wpg::planner::RobotParameters robot = wpg::config::loadRobotParameters(root + "/models/lola/robot.yaml");
  wpg::config::ScenarioFile file = wpg::config::loadScenario(root + "/scenarios/platform_12_5cm.yaml", robot);
  wpg::planner::Scenario scenario = file.plan;
  wpg::planner::WalkingPattern pattern = wpg::planner::planWalkingPattern(scenario, robot, {});
  wpg::sim::ClosedLoopOptions options;
  std::string elastic = root + "/models/lola/lola_elastic.xml";
  PlatformRun() {
    options.parameters = wpg::config::loadControllerParameters(root + "/models/lola/controller.yaml");
    options.sensors = wpg::config::loadSensorParameters(root + "/models/lola/sensors.yaml");
    options.controllerModel = root + "/models/lola/lola.xml";
  }
};

void BM_ElasticIntegrators(benchmark::State& state) {
  PlatformRun run;
  const int integrator = static_cast<int>(state.range(0));
  const double step = 1e-6 * static_cast<double>(state.range(1));
  double simulated = 0.0, wall = 0.0;
  wpg::sim::RunSummary summary;
  for (auto _ : state) {
    wpg::sim::Simulation sim(run.elastic, run.file.world);
    sim.setIntegrator(integrator);
    sim.setTimestep(step);
    const auto start = std::chrono::steady_clock::now();
    try {
      summary = wpg::sim::runClosedLoop(run.pattern, run.robot, sim, run.options);
    } catch (const wpg::SimulationError& e) {
      state.SkipWithError(e.what());  // unstable: MuJoCo met a bad number
      return;
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += sim.time();
  }
  state.counters["rtf"] = simulated / wall;
  state.counters["fell"] = summary.fall.fallen() ? 1 : 0;
  state.counters["torso_deg"] = std::max(summary.maxTorsoRollError, summary.maxTorsoPitchError) * 180.0 / M_PI;
  state.counters["zmp_mm"] = 1e3 * summary.zmpTrackingRms;
}
// mjtIntegrator: 0 Euler, 1 RK4, 2 implicit, 3 implicitfast.
BENCHMARK(BM_ElasticIntegrators)
    ->ArgNames({"integrator", "step_us"})
    ->ArgsProduct({{0, 1, 2, 3}, {1000, 500}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3);

// MuJoCo's timers (mjData.timer) count only with a clock installed.
mjtNum wallClockMicroseconds() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void BM_ClosedLoopOverPhysics(benchmark::State& state) {
  PlatformRun run;
  const std::string model = state.range(0) == 1 ? run.elastic : run.root + "/models/lola/lola.xml";
  double loopWall = 0.0, physicsWall = 0.0;
  int ticks = 0;
  double tick = 0.0;  // [s], the physics time step (one step a tick)
  bool identical = true;
  mjtNum timers[mjNTIMER] = {};
  for (auto _ : state) {
    // The closed loop, with the controls it sends recorded: at each tick, before the controller
    // answers, the simulation holds the targets the tick's physics steps ran with.
    std::vector<Eigen::VectorXd> controls;
    wpg::sim::Simulation loop(model, run.file.world);
    wpg::sim::ClosedLoopOptions options = run.options;
    options.onTick = [&](const wpg::controllers::SensorReadings&, const wpg::controllers::JointCommands&) {
      controls.push_back(loop.targets());
    };
    controls.reserve(20000);
    auto start = std::chrono::steady_clock::now();
    wpg::sim::runClosedLoop(run.pattern, run.robot, loop, options);
    loopWall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The same controls through mj_step alone from the same start: once untimed (the ratio), once
    // with MuJoCo's timers on (where a step's time goes; the clock calls cost a little).
    for (const bool timed : {false, true}) {
      wpg::sim::Simulation physics(model, run.file.world);
      wpg::sim::placeOnPlanStart(run.pattern, physics);
      physics.setDrives(run.options.sensors.drives);  // as the closed loop does
      physics.setSolePads(run.options.sensors.solePads);
      mjcb_time = timed ? wallClockMicroseconds : nullptr;
      start = std::chrono::steady_clock::now();
      for (const Eigen::VectorXd& u : controls) {
        physics.setTargets(u);
        physics.step();
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      mjcb_time = nullptr;
      const mjData& d = physics.data();
      if (timed) {
        for (int i = 0; i < mjNTIMER; ++i) timers[i] += d.timer[i].duration;
      } else {
        physicsWall += wall;
      }
      for (int i = 0; i < loop.model().nq; ++i) identical = identical && loop.data().qpos[i] == d.qpos[i];
    }
    ticks += static_cast<int>(controls.size());
    tick = loop.timestep();
  }
  if (!identical) state.SkipWithError("the replay did not reproduce the closed loop's motion");
  state.counters["loop_over_physics"] = loopWall / physicsWall;
  state.counters["rtf_loop"] = ticks * tick / loopWall;
  state.counters["rtf_physics"] = ticks * tick / physicsWall;
  const double perTick = 1.0 / ticks;
  state.counters["step_us"] = timers[mjTIMER_STEP] * perTick;
  state.counters["collision_us"] = timers[mjTIMER_POS_COLLISION] * perTick;
  state.counters["constraint_us"] = timers[mjTIMER_CONSTRAINT] * perTick;
  state.counters["velocity_passive_us"] = timers[mjTIMER_VELOCITY] * perTick;
  state.counters["advance_us"] = timers[mjTIMER_ADVANCE] * perTick;  // the integrator
  state.counters["position_other_us"] = (timers[mjTIMER_POSITION] - timers[mjTIMER_POS_COLLISION]) * perTick;
  state.counters["loop_us"] = 1e6 * loopWall * perTick;
}
BENCHMARK(BM_ClosedLoopOverPhysics)
    ->ArgName("elastic")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3);

void BM_RenderPlatformVideo(benchmark::State& state) {
  const std::string root = WPG_SOURCE_DIR;
  const auto robot = wpg::config::loadRobotParameters(root + "/models/lola/robot.yaml");
  const wpg::config::ScenarioFile file = wpg::config::loadScenario(root + "/scenarios/platform_12_5cm.yaml", robot);
  const wpg::planner::Scenario& scenario = file.plan;
  wpg::sim::ClosedLoopOptions options;
  options.parameters = wpg::config::loadControllerParameters(root + "/models/lola/controller.yaml");
  options.sensors = wpg::config::loadSensorParameters(root + "/models/lola/sensors.yaml");
  wpg::sim::RenderSettings settings;
  settings.width = 640;
  settings.height = 480;
  settings.quality = state.range(0) == 0 ? wpg::sim::RenderQuality::kFast : wpg::sim::RenderQuality::kGood;
  settings.gl = state.range(1) == 0 ? wpg::sim::GlBackend::kEgl : wpg::sim::GlBackend::kOsmesa;
  const double fps = 30.0;
  const std::string path = "/tmp/wpg_bench_platform.mp4";
  int frames = 0;
  for (auto _ : state) {
    const auto pattern = wpg::planner::planWalkingPattern(scenario, robot, {});
    wpg::sim::Simulation sim(root + "/models/lola/lola.xml", file.world);
    std::unique_ptr<wpg::sim::OffscreenRenderer> made;
    try {
      made = std::make_unique<wpg::sim::OffscreenRenderer>(sim, settings,
                                                           wpg::sim::overlayPlan(scenario, robot, pattern, "quintic"));
    } catch (const wpg::InputError& e) {  // the other backend already renders in this process
      state.SkipWithError(e.what());
      return;
    }
    wpg::sim::OffscreenRenderer& renderer = *made;
    wpg::sim::VideoEncoder video(path, settings.width, settings.height, fps);
    const double end = pattern.endTime() + options.parameters.holdTime;
    options.onStep = [&](const wpg::sim::StepRecord& r) {
      if (r.t + 1e-9 >= video.frames() / fps && video.frames() / fps < end - 1e-9) {
        video.write(renderer.render(*r.simulation, r.plan, r.t));
      }
    };
    wpg::sim::runClosedLoop(pattern, robot, sim, options);
    video.finish();
    frames = video.frames();
  }
  std::remove(path.c_str());
  state.counters["frames"] = frames;
}
// One process renders with one GL backend (MuJoCo binds its GL functions once): run the osmesa
// cases in a process of their own, --benchmark_filter='RenderPlatformVideo/good:./osmesa:1'.
BENCHMARK(BM_RenderPlatformVideo)
    ->ArgNames({"good", "osmesa"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(1);

BENCHMARK(BM_ClosedLoopPlatform)
    ->ArgNames({"arms", "sensors", "elastic"})
    ->Args({1, 1, 1})
    ->Args({1, 1, 0})
    ->Args({1, 0, 1})
    ->Args({0, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->Repetitions(3);

}  // namespace
