// The soak test (issue 28): 30 simulated minutes of walking (laps of straight walking, curves,
// sidesteps and stepping in place, footsteps from velocity commands, the WPG replanning online) on
// the compliant robot with LOLA's sensors (their seed), the log streaming to a temporary file.
// Requirements: no fall; resident memory flat (at most 10 % above simulated minute 5's until
// minute 30); the per-step metrics (the drift-free step error and ZMP tracking of each landing)
// without a trend that changes them by 10 % over the run; the drift printed (position per step,
// and heading: the IMU's yaw drift turns the walk, as on the real robot); the log complete, then
// deleted. Measured 2026-12-22: docs/results.md, "Long runs". And the 200-step straight walk
// against the 10-step one (below).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/sim/closed_loop.h"
#include "wpg/sim/output_files.h"
#include "wpg/sim/run_log.h"

namespace wpg::sim {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
constexpr int kLogEvery = 100;  // control steps per log row: 10 Hz, 18 MB for the 30 minutes

/// This process's resident memory [bytes] (/proc/self/statm).
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

/// The change a least-squares line through (t_k, v_k) makes over [t_0, t_n], relative to the mean of v.
double trendShare(const std::vector<double>& t, const std::vector<double>& v) {
  const auto n = static_cast<double>(t.size());
  double st = 0.0, sv = 0.0, stt = 0.0, stv = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) st += t[k], sv += v[k], stt += t[k] * t[k], stv += t[k] * v[k];
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  return std::abs(slope * (t.back() - t.front())) / (sv / n);
}

/// The log's rows, and whether every value of every row is a finite number.
std::pair<std::size_t, bool> readLog(const std::string& path, std::size_t columns) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header
  std::size_t rows = 0;
  bool finite = true;
  while (std::getline(in, line)) {
    ++rows;
    std::size_t fields = 1;
    for (char c : line) fields += c == ',';
    finite =
        finite && fields == columns && line.find("nan") == std::string::npos && line.find("inf") == std::string::npos;
  }
  return {rows, finite};
}

TEST(Soak, ThirtyMinutesOfWalkingKeepMemoryAndMetricsFlat) {
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  const planner::Scenario s = config::loadScenario(kRoot + "/tests/soak/soak_30_minutes.yaml", robot).plan;
  ClosedLoopOptions o;
  o.parameters = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
  o.controllerModel = kRoot + "/models/lola/lola.xml";
  o.sensors = config::loadSensorParameters(kRoot + "/models/lola/sensors.yaml");
  Simulation sim(kRoot + "/models/lola/lola_elastic.xml", World{s.terrain, {}}, {}, robotStart(s));

  const std::string path =
      (std::filesystem::temp_directory_path() / ("wpg_soak_" + std::to_string(getpid()) + ".csv")).string();
  double resident[31] = {};  // [simulated minute]
  std::size_t columns = 0, rows = 0;
  {
    PartialFile file(path);
    RunLog log(sim.model(), kLogEvery, &file.stream());
    columns = log.columns().size();
    o.onStep = [&](const StepRecord& r) {
      log.record(r);
      file.check();
      const double minute = r.t / 60.0;
      if (minute < 31.0 && std::abs(minute - std::round(minute)) < 0.5e-3 / 60.0) {
        resident[static_cast<int>(std::round(minute))] = residentBytes();
      }
    };
    const RunSummary r = runScenario(s, robot, {}, sim, o, false);
    rows = log.rows();
    file.commit();
    ASSERT_FALSE(r.fall.fallen()) << r.fall.detail << " at " << r.fall.time << " s";
    ASSERT_GT(r.plannedTime, 1800.0) << "s";

    constexpr double kDegrees = 180.0 / M_PI;
    std::printf(
        "soak: %.1f min simulated, %zu landings, drift %.1f mm at the end, %.3f mm per step, heading %+.2f deg\n",
        r.simulatedTime / 60.0, r.landings.size(), r.drift * 1e3, r.driftPerStep * 1e3,
        r.landings.back().yawOffset * kDegrees);
    std::printf("soak: %d replans, WPG median %.2f ms, max %.2f ms (wall clock)\n", r.replans, r.replanMedian * 1e3,
                r.replanMax * 1e3);
    RecordProperty("drift_per_step_mm", std::to_string(r.driftPerStep * 1e3));
    RecordProperty("drift_mm", std::to_string(r.drift * 1e3));
    RecordProperty("heading_drift_deg", std::to_string(r.landings.back().yawOffset * kDegrees));

    // The per-step metrics from minute 1 on (the first lap starts from standing).
    std::vector<double> t, step, zmp;
    for (const Landing& l : r.landings) {
      if (l.time < 60.0) continue;
      t.push_back(l.time), step.push_back(l.stepError), zmp.push_back(l.zmpTrackingRmsSupport);
    }
    ASSERT_GT(t.size(), 2000u);
    const double stepTrend = trendShare(t, step), zmpTrend = trendShare(t, zmp);
    std::printf("soak: trend over the run: step error %+.1f %%, ZMP tracking (support frame) %+.1f %%\n",
                100.0 * stepTrend, 100.0 * zmpTrend);
    EXPECT_LT(stepTrend, 0.10);
    EXPECT_LT(zmpTrend, 0.10);
  }

  for (int minute : {5, 30}) ASSERT_GT(resident[minute], 0.0) << "minute " << minute << " not sampled";
  double largest = 0.0;
  for (int minute = 5; minute <= 30; ++minute) largest = std::max(largest, resident[minute]);
  std::printf("soak: resident %.1f MB at minute 5, %.1f MB at 30, %.1f MB at most between\n", resident[5] / 1e6,
              resident[30] / 1e6, largest / 1e6);
  EXPECT_LE(largest, 1.10 * resident[5]);

  const auto [logged, finite] = readLog(path, columns);
  EXPECT_EQ(logged, rows);
  EXPECT_GT(logged, static_cast<std::size_t>(1800.0 * 1000.0 / kLogEvery)) << "rows";
  EXPECT_TRUE(finite) << path << ": a row with a wrong field count or a value that is not finite";
  EXPECT_TRUE(std::filesystem::remove(path));
}

/// `s` walked closed loop on the compliant robot with LOLA's sensors (seed 1).
RunSummary walk(const planner::Scenario& s, const planner::RobotParameters& robot) {
  ClosedLoopOptions o;
  o.parameters = config::loadControllerParameters(kRoot + "/models/lola/controller.yaml");
  o.controllerModel = kRoot + "/models/lola/lola.xml";
  o.sensors = config::loadSensorParameters(kRoot + "/models/lola/sensors.yaml");
  Simulation sim(kRoot + "/models/lola/lola_elastic.xml", World{s.terrain, {}}, {}, robotStart(s));
  return runScenario(s, robot, {}, sim, o, false);
}

// Issue 28's target: the 200-step straight walk (flat_10_steps' 0.3 m steps of 0.8 s continued to
// 59.55 m, 162 s) walks, and its drift-free ZMP tracking while walking is within 10 % of
// flat_10_steps'. Measured 2026-12-23: 24.7 against 23.2 mm (docs/results.md, "Long runs").
TEST(Soak, TwoHundredStepsTrackTheZmpAsTenStepsDo) {
  const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  const planner::Scenario ten = config::loadScenario(kRoot + "/scenarios/flat_10_steps.yaml", robot).plan;
  planner::Scenario long_walk = ten;
  long_walk.steps.clear();
  for (int k = 0; k < 199; ++k) {  // the same steps as flat_10_steps' first nine, on and on
    planner::Step step = ten.steps[k % 2];
    step.target.position.x() = 0.15 + 0.3 * k;
    long_walk.steps.push_back(step);
  }
  planner::Step last = ten.steps.back();  // closing beside the last
  last.target.position.x() = long_walk.steps.back().target.position.x();
  long_walk.steps.push_back(last);
  ASSERT_EQ(ten.steps[0].side, planner::Side::kRight);
  ASSERT_EQ(ten.steps[1].side, planner::Side::kLeft);

  const RunSummary r10 = walk(ten, robot), r200 = walk(long_walk, robot);
  ASSERT_FALSE(r10.fall.fallen()) << r10.fall.detail << " at " << r10.fall.time << " s";
  ASSERT_FALSE(r200.fall.fallen()) << r200.fall.detail << " at " << r200.fall.time << " s";
  ASSERT_EQ(r200.landings.size(), 200u);
  std::printf(
      "200 steps: ZMP tracking while walking %.1f mm (10 steps: %.1f mm), whole run %.1f mm (%.1f mm), drift "
      "%.1f mm, %.2f mm per step\n",
      r200.zmpTrackingRmsWalking * 1e3, r10.zmpTrackingRmsWalking * 1e3, r200.zmpTrackingRmsSupport * 1e3,
      r10.zmpTrackingRmsSupport * 1e3, r200.drift * 1e3, r200.driftPerStep * 1e3);
  EXPECT_LE(r200.zmpTrackingRmsWalking, 1.10 * r10.zmpTrackingRmsWalking);
}

}  // namespace
}  // namespace wpg::sim
