// Benchmarks of the walking-pattern generator (issue 3) on the paper's platform scenario
// (20 steps, 17.6 s): every stage separately on the inputs the previous stages produce, and the
// whole plan, for quintic and cubic collocation. Run: tools/bench --benchmark_filter=Stage
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/planner/replanning.h"
#include "wpg/planner/walking_pattern.h"

namespace {

using namespace wpg::planner;

// Freed memory stays in the process, as in `wpg` (tools/cli/main.cpp, keepFreedMemory): the
// stage times then agree with what `wpg plan --repeat` prints.
const int kKeepFreedMemory = mallopt(M_TRIM_THRESHOLD, 256 << 20);

struct Platform {
  RobotParameters robot;
  Scenario scenario;
  FootMotion feet;
  ZmpPlan zmp;
  PiecewisePolynomial z_des;
  HorizontalMotion provisional;
  TorsoHeight height;
  HorizontalMotion horizontal;

  explicit Platform(CollocationMode mode) {
    const std::string root = WPG_SOURCE_DIR;
    robot = wpg::config::loadRobotParameters(root + "/models/lola/robot.yaml");
    scenario = wpg::config::loadScenario(root + "/scenarios/platform_12_5cm.yaml", robot).plan;
    feet = planFootMotion(scenario, robot);
    zmp = planZmp(scenario, feet, robot);
    z_des = planTorsoHeight(scenario, feet, robot);
    const PlannerOptions o;  // as planWalkingPattern runs the stages
    provisional = collocateHorizontal(feet, zmp, z_des, robot, mode, o.provisionalSpacing, 0, o.zmpEnds);
    height = planTorsoHeightWithinLimits(feet, provisional, z_des, robot, o.controlPointSpacing);
    horizontal = collocateHorizontal(feet, zmp, height.z_t, robot, mode, o.collocationSpacing, o.residualSamples,
                                     o.zmpEnds, o.refineAbove);
  }
};

const Platform& platform(CollocationMode mode) {
  static const Platform quintic(CollocationMode::kQuintic), cubic(CollocationMode::kCubic);
  return mode == CollocationMode::kQuintic ? quintic : cubic;
}

CollocationMode modeOf(const benchmark::State& state) {
  return state.range(0) == 0 ? CollocationMode::kQuintic : CollocationMode::kCubic;
}

void BM_Stage1_FootMotion(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  for (auto _ : state) benchmark::DoNotOptimize(planFootMotion(p.scenario, p.robot));
}
void BM_Stage2_Zmp(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  for (auto _ : state) benchmark::DoNotOptimize(planZmp(p.scenario, p.feet, p.robot));
}
void BM_Stage3_1_TorsoHeightDesired(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  for (auto _ : state) benchmark::DoNotOptimize(planTorsoHeight(p.scenario, p.feet, p.robot));
}
void BM_Stage4_1_ProvisionalCollocation(benchmark::State& state) {
  const Platform& p = platform(modeOf(state));
  for (auto _ : state) {
    const PlannerOptions o;
    benchmark::DoNotOptimize(
        collocateHorizontal(p.feet, p.zmp, p.z_des, p.robot, modeOf(state), o.provisionalSpacing, 0, o.zmpEnds));
  }
}
void BM_Stage3_2_TorsoHeightLimits(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  for (auto _ : state) {
    benchmark::DoNotOptimize(planTorsoHeightWithinLimits(p.feet, p.provisional, p.z_des, p.robot, 0.1));
  }
}
void BM_Stage4_2_Collocation(benchmark::State& state) {
  const Platform& p = platform(modeOf(state));
  for (auto _ : state) {
    const PlannerOptions o;
    benchmark::DoNotOptimize(collocateHorizontal(p.feet, p.zmp, p.height.z_t, p.robot, modeOf(state),
                                                 o.collocationSpacing, o.residualSamples, o.zmpEnds, o.refineAbove));
  }
}
void BM_Stage5_Com(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  const double m = p.robot.totalMass(), wt = p.robot.torsoMass / m, wf = p.robot.footMass / m;
  for (auto _ : state) {
    for (int axis = 0; axis < 3; ++axis) {
      const PiecewisePolynomial* torso[3] = {&p.horizontal.x_t, &p.horizontal.y_t, &p.height.z_t};
      const PiecewisePolynomial* left[3] = {&p.feet.left.x, &p.feet.left.y, &p.feet.left.z};
      const PiecewisePolynomial* right[3] = {&p.feet.right.x, &p.feet.right.y, &p.feet.right.z};
      benchmark::DoNotOptimize(linearCombination({wt, wf, wf}, {torso[axis], left[axis], right[axis]}));
    }
  }
}
// The whole plan; its counters are the stage times measured inside the pipeline (the planner's
// StageTimes, medians over the iterations, us), what `wpg plan --repeat` prints. A stage timed in
// the pipeline runs on caches the previous stage filled with its own data; the Stage benchmarks
// above repeat one stage on the same inputs, warm.
void BM_PlanWalkingPattern(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  PlannerOptions options;
  options.collocation = modeOf(state);
  std::array<std::vector<double>, 8> stages;
  for (auto _ : state) {
    const WalkingPattern w = planWalkingPattern(p.scenario, p.robot, options);
    const StageTimes& t = w.stageTimes();
    const double v[8] = {
        t.footMotion, t.zmp,    t.torsoHeightDesired, t.torsoHeightLimits, t.provisionalCollocation, t.collocation,
        t.com,        t.total()};
    for (int i = 0; i < 8; ++i) stages[i].push_back(v[i] * 1e6);
    benchmark::DoNotOptimize(w);
  }
  const char* names[8] = {"s1_us", "s2_us", "s3_1_us", "s3_2_us", "s4_1_us", "s4_2_us", "s5_us", "sum_us"};
  for (int i = 0; i < 8; ++i) {
    std::vector<double>& v = stages[i];
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    state.counters[names[i]] = v[v.size() / 2];
  }
}

// Replanning during the walk (issue 14): the platform plan replanned at the start of step k with
// the same steps, a remainder of 20 - k steps (the wall-clock time of planning and splicing).
void BM_ReplanWalkingPattern(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  const PlannerOptions options;
  const WalkingPattern current = planWalkingPattern(p.scenario, p.robot, options);
  const auto k = static_cast<std::size_t>(state.range(0));
  double slowest = 0.0;  // one replan's wall-clock time [us], the largest of the iterations
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(replanWalkingPattern(current, p.scenario, k, p.robot, options));
    slowest =
        std::max(slowest, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["max_us"] = slowest;
}

// Issue 14's bound: replanning a 20-step remainder, <= 0.3 ms median and <= 1 ms max (one control
// tick). A straight walk of 21 steps of 0.3 m, 0.8 s, replanned at the start of step 1; with
// range(0) = 1 the remainder's steps are 5 cm shorter than planned (a changed input: the start's
// correction is fitted), with 0 they are the same.
void BM_ReplanTwentyStepRemainder(benchmark::State& state) {
  const Platform& p = platform(CollocationMode::kQuintic);
  Scenario walk = p.scenario;
  walk.terrain.clear();
  walk.steps.clear();
  for (int i = 0; i < 21; ++i) {
    const Side side = i % 2 == 0 ? Side::kRight : Side::kLeft;
    const double x = i == 20 ? 0.3 * 19 : 0.15 + 0.3 * i;
    walk.steps.push_back({side, {Eigen::Vector3d(x, side == Side::kLeft ? 0.1 : -0.1, 0.0), 0.0}, 0.8});
  }
  const PlannerOptions options;
  const WalkingPattern current = planWalkingPattern(walk, p.robot, options);
  Scenario changed = walk;
  if (state.range(0) == 1) {
    for (std::size_t i = 1; i < changed.steps.size(); ++i) changed.steps[i].target.position.x() -= 0.05 * i / 20.0;
  }
  double slowest = 0.0;  // [us]
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(replanWalkingPattern(current, changed, 1, p.robot, options));
    slowest =
        std::max(slowest, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["max_us"] = slowest;
}

BENCHMARK(BM_Stage1_FootMotion)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stage2_Zmp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stage3_1_TorsoHeightDesired)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stage4_1_ProvisionalCollocation)->ArgName("cubic")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stage3_2_TorsoHeightLimits)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stage4_2_Collocation)->ArgName("cubic")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stage5_Com)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReplanWalkingPattern)->ArgName("k")->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReplanTwentyStepRemainder)->ArgName("changed")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanWalkingPattern)->ArgName("cubic")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
