#pragma once
// The CSV files of the wpg command line, one function per file, each written whole or not at all
// (sim::writeAtomically); every column's name carries its unit. Included through cli.h.

#include <mujoco/mujoco.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/closed_loop.h"
#include "wpg/sim/run_log.h"

namespace wpg::cli {

/// plan --csv, report data/plan_MODE.csv: the sampled trajectories every dt seconds (feet, RMT,
/// CoM: position, velocity, acceleration; foot angles and contact; ZMP).
void writePlanCsv(const std::string& path, const planner::WalkingPattern& p, double dt);

/// sim --log, report data/sim_MODE.csv.
void writeSimLogCsv(const std::string& path, const sim::RunLog& log);

/// A run's metrics (metrics.h) as one CSV row, in the columns of summaryCsvHeader() (report's
/// summary.csv, sim --summary, the sweeps' results.csv).
std::string summaryCsvHeader();
std::string summaryCsvRow(const sim::RunSummary& r);
/// plan --summary: how the plan is consistent with its model and its limits (the numbers `wpg plan`
/// prints), a header and one row; plan_time is the median total of the --repeat plans [ms].
void writePlanSummaryCsv(const std::string& path, const planner::WalkingPattern& p, const planner::ModelZmpCheck& z,
                         const std::array<double, 8>& stageMedians);
/// sim --summary: the header and the run's row.
void writeSummaryCsv(const std::string& path, const sim::RunSummary& r);

/// One collocation mode of a report: its name, its run's metrics, its stage times.
struct ModeRun {
  const char* name;
  const sim::RunSummary* summary;
  std::array<double, 8> stageMedians;  ///< [ms], kStageNames' order
};
/// report data/summary.csv: a row per mode.
void writeModeSummariesCsv(const std::string& path, const std::vector<ModeRun>& modes);
/// report data/runtime.csv: per stage, the paper's time and each mode's median [ms].
void writeRuntimeCsv(const std::string& path, const std::vector<ModeRun>& modes);
/// report data/robot.csv: the foot's size and the knee and ankle limits.
void writeRobotCsv(const std::string& path, const planner::RobotParameters& robot);
/// report data/steps.csv: each step's side, times, foothold, rise and stepping window.
void writeStepsCsv(const std::string& path, const planner::Scenario& scenario, const planner::WalkingPattern& pattern);
/// report data/foot_control_points.csv: the feet's spline breakpoints and values (Fig. 4).
void writeFootControlPointsCsv(const std::string& path, const planner::FootMotion& feet);
/// report data/torso_limits_MODE.csv: Stage 3.2's bounds and z_t at its control points (Fig. 7).
void writeTorsoLimitsCsv(const std::string& path, const planner::TorsoHeight& h);

/// One run of a sweep in results.csv: its number, its axis values, its status (ok, fell, failed,
/// missing) and, when it ran, its summary row.
struct SweepResultRow {
  std::size_t run;
  std::vector<std::string> point;
  std::string status, summaryRow;
};
/// sweep DIR/results.csv: a column per axis, the status, the summary's columns.
void writeSweepResultsCsv(const std::string& path, const std::vector<std::string>& axes,
                          const std::vector<SweepResultRow>& rows);

}  // namespace wpg::cli
