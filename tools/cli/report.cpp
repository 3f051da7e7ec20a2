// wpg report and wpg compare: both collocation modes on one scenario.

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

#include "cli.h"
#include "wpg/sim/video.h"

namespace wpg::cli {
namespace {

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

}  // namespace

/// A report of one scenario: the plan and the closed-loop runs of both collocation modes as CSV
/// (DIR/data), the paper's figures made from them by tools/report/make_report.py (matplotlib) and
/// DIR/index.html. Everything is made in DIR.partial and renamed to DIR at the end.
int report(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const PlanArguments a = parsePlanArguments(args);
  a.allowOnly("report", {"--out", "--robot", "--controller"});
  if (a.out.empty()) throw UsageError{"report: --out DIR is required"};
  const std::string temporary = sim::stagingDirectoryFor(a.out);
  const std::string python = reportPython();
  const std::string script = std::string(WPG_SOURCE_DIR) + "/tools/report/make_report.py";
  std::string output;
  if (runCommand(sim::shellQuoted(python) + " -c 'import matplotlib'", output) != 0) {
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
    std::array<double, 8> stageMedians{};  ///< [ms], stages 1 ... 5 and the total, of 11 plans
  } runs[2] = {{"cubic", planner::CollocationMode::kCubic, nullptr, "", {}, {}},
               {"quintic", planner::CollocationMode::kQuintic, nullptr, "", {}, {}}};
  for (Run& run : runs) {
    planner::PlannerOptions options;
    options.collocation = run.mode;
    std::vector<planner::StageTimes> times;
    for (int k = 0; k < 11; ++k) {
      run.pattern = std::make_unique<planner::WalkingPattern>(planner::planWalkingPattern(scenario, robot, options));
      times.push_back(run.pattern->stageTimes());
    }
    run.stageMedians = medianStageTimesMs(times);
    sim::Simulation simulation(modelPath(), scenario.terrain);
    SimLog log(simulation.model(), 10);  // every 10 ms
    controllers::ClosedLoopOptions loop = in.loop;
    loop.onStep = [&](const controllers::StepRecord& r) {
      stopIfInterrupted();
      log.record(r);
    };
    run.summary = controllers::runClosedLoop(*run.pattern, robot, simulation, loop);
    run.log = log.text();
    std::printf(
        "%-8s closed loop: %s\n", run.name,
        run.summary.fall.fallen() ? ("FELL at " + std::to_string(run.summary.fall.time) + " s").c_str() : "no fall");
  }

  sim::createStagingDirectory(temporary);
  std::error_code error;
  auto cleanUp = [&] { fs::remove_all(temporary, error); };
  try {
    sim::createStagingDirectory(temporary + "/data");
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
      const std::vector<double> rise = stepRises(scenario);
      out << "-1,left,0,0," << scenario.startLeft.position.x() << "," << scenario.startLeft.position.y() << ","
          << scenario.startLeft.position.z() << "," << scenario.startLeft.yaw << ",0\n";
      out << "-1,right,0,0," << scenario.startRight.position.x() << "," << scenario.startRight.position.y() << ","
          << scenario.startRight.position.z() << "," << scenario.startRight.yaw << ",0\n";
      for (std::size_t i = 0; i < scenario.steps.size(); ++i) {
        const planner::Step& step = scenario.steps[i];
        out << i << "," << (step.side == planner::Side::kLeft ? "left" : "right") << "," << times[i] << ","
            << times[i + 1] << "," << step.target.position.x() << "," << step.target.position.y() << ","
            << step.target.position.z() << "," << step.target.yaw << "," << rise[i] << "\n";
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
      // The paper's Sec. V next to ours: this machine, this scenario, median of 11 plans.
      out << std::setprecision(6) << "stage,paper[ms],cubic[ms],quintic[ms]\n";
      for (int k = 0; k < 8; ++k) {
        out << kStageNames[k] << "," << kPaperStageTimesMs[k];
        for (const Run& run : runs) out << "," << run.stageMedians[k];
        out << "\n";
      }
    });
    writeAtomically(data + "scenario.txt", [&](std::ostream& out) {
      out << scenario.name << "\n" << scenario.description << "\n";
    });

    output.clear();
    if (runCommand(sim::shellQuoted(python) + " " + sim::shellQuoted(script) + " " + sim::shellQuoted(temporary),
                   output) != 0) {
      throw wpg::Error("report: making the figures failed:\n" + output);
    }
    sim::commitStagingDirectory(temporary, a.out);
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
    sim::Simulation simulation(modelPath(), scenario.terrain);
    controllers::ClosedLoopOptions loop = in.loop;
    // Stepping up: a rise > 1 cm, stepping down: < -1 cm.
    const std::vector<double> rise = stepRises(scenario);
    // Torso error (IMU roll or pitch) while stepping up and while stepping down.
    loop.onStep = [&](const controllers::StepRecord& r) {
      stopIfInterrupted();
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

}  // namespace wpg::cli
