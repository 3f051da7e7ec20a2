// Real-time factor of the MuJoCo simulation (issue 4): LOLA standing under position control at
// the model's time step (1 ms), no rendering. Reported as the counter "rtf" (simulated seconds
// per wall-clock second).
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "wpg/sim/simulation.h"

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

}  // namespace
