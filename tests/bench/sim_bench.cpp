// Real-time factors (counter "rtf": simulated seconds per wall-clock second), no rendering:
//  - LOLA standing under position control at the model's time step (1 ms): physics alone (issue 4);
//  - the platform scenario closed loop: plan + sensor model + SIK (estimation, stabiliser, IK) +
//    physics at 1 kHz with the shipped controller file, with LOLA's sensor model (sensors=1) or
//    ideal sensors (0), with and without the arms' angular-momentum term, on the compliant robot
//    (elastic=1, models/lola/lola_elastic.xml, what `wpg` simulates by default) or the rigid one;
//    the time includes loading the model;
//  - the same run rendered headless into an MP4 (issue 6) at 30 frames/s, 640 x 480, in both
//    quality settings (counter "frames"; the time is the whole run's wall-clock time).
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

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
  const auto scenario = wpg::config::loadScenario(root + "/scenarios/platform_12_5cm.yaml", robot);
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
    wpg::sim::Simulation sim(simulatedModel, scenario.terrain);
    const auto summary = wpg::sim::runClosedLoop(pattern, robot, sim, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += sim.time();
    if (summary.fall.fallen()) state.SkipWithError("the robot fell");
  }
  state.counters["rtf"] = simulated / wall;
}
void BM_RenderPlatformVideo(benchmark::State& state) {
  const std::string root = WPG_SOURCE_DIR;
  const auto robot = wpg::config::loadRobotParameters(root + "/models/lola/robot.yaml");
  const auto scenario = wpg::config::loadScenario(root + "/scenarios/platform_12_5cm.yaml", robot);
  wpg::sim::ClosedLoopOptions options;
  options.parameters = wpg::config::loadControllerParameters(root + "/models/lola/controller.yaml");
  options.sensors = wpg::config::loadSensorParameters(root + "/models/lola/sensors.yaml");
  wpg::sim::RenderSettings settings;
  settings.width = 640;
  settings.height = 480;
  settings.quality = state.range(0) == 0 ? wpg::sim::RenderQuality::kFast : wpg::sim::RenderQuality::kGood;
  const double fps = 30.0;
  const std::string path = "/tmp/wpg_bench_platform.mp4";
  int frames = 0;
  for (auto _ : state) {
    const auto pattern = wpg::planner::planWalkingPattern(scenario, robot, {});
    wpg::sim::Simulation sim(root + "/models/lola/lola.xml", scenario.terrain);
    wpg::sim::OffscreenRenderer renderer(sim, settings, wpg::sim::overlayPlan(scenario, robot, pattern, "quintic"));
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
BENCHMARK(BM_RenderPlatformVideo)
    ->ArgName("good")
    ->Arg(0)
    ->Arg(1)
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
