// The CSV files wpg writes, one function per file (csv_files.h). Each goes through
// writeAtomically: complete under its name, or not there.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "wpg/sim/metrics.h"

namespace wpg::cli {

namespace {

/// The trajectories every dt seconds, a header row of names and units first.
void planRows(std::ostream& out, const planner::WalkingPattern& p, double dt) {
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

}  // namespace

void writePlanCsv(const std::string& path, const planner::WalkingPattern& p, double dt) {
  writeAtomically(path, [&](std::ostream& out) { planRows(out, p, dt); });
}

std::string summaryCsvHeader() {
  std::string header;
  for (const sim::SummaryField& f : sim::summaryFields(sim::RunSummary{}))
    header += (header.empty() ? "" : ",") + f.name;
  return header;
}

std::string summaryCsvRow(const sim::RunSummary& r) {
  std::string row;
  for (const sim::SummaryField& f : sim::summaryFields(r)) row += (row.empty() ? "" : ",") + f.value;
  return row;
}

void writeSimLogCsv(const std::string& path, const sim::RunLog& log) {
  writeAtomically(path, [&](std::ostream& out) { log.writeCsv(out); });
}

void writePlanSummaryCsv(const std::string& path, const planner::WalkingPattern& p, const planner::ModelZmpCheck& z,
                         const std::array<double, 8>& stageMedians) {
  const std::vector<std::pair<std::string, double>> fields = planner::planDiagnostics(p, z);
  writeAtomically(path, [&](std::ostream& out) {
    for (const auto& [name, value] : fields) out << name << ",";
    out << "plan_time[ms]\n" << std::setprecision(6);
    for (const auto& [name, value] : fields) out << value << ",";
    out << stageMedians[7] << "\n";
  });
}

void writeSummaryCsv(const std::string& path, const sim::RunSummary& r) {
  writeAtomically(path, [&](std::ostream& out) { out << summaryCsvHeader() << "\n" << summaryCsvRow(r) << "\n"; });
}

void writeModeSummariesCsv(const std::string& path, const std::vector<ModeRun>& modes) {
  writeAtomically(path, [&](std::ostream& out) {
    out << "mode," << summaryCsvHeader() << "\n";
    for (const ModeRun& m : modes) out << m.name << "," << summaryCsvRow(*m.summary) << "\n";
  });
}

void writeRuntimeCsv(const std::string& path, const std::vector<ModeRun>& modes) {
  writeAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(6) << "stage,paper[ms]";
    for (const ModeRun& m : modes) out << "," << m.name << "[ms]";
    out << "\n";
    for (int k = 0; k < 8; ++k) {
      out << kStageNames[k] << "," << kPaperStageTimesMs[k];
      for (const ModeRun& m : modes) out << "," << m.stageMedians[k];
      out << "\n";
    }
  });
}

void writeRobotCsv(const std::string& path, const planner::RobotParameters& robot) {
  writeAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(9) << "quantity,value\n"
        << "foot_length[m]," << robot.foot.length << "\nfoot_width[m]," << robot.foot.width << "\nknee_min[rad],"
        << robot.leg.knee.min << "\nknee_max[rad]," << robot.leg.knee.max << "\nankle_min[rad]," << robot.leg.ankle.min
        << "\nankle_max[rad]," << robot.leg.ankle.max << "\n";
  });
}

void writeStepsCsv(const std::string& path, const planner::Scenario& scenario, const planner::WalkingPattern& pattern) {
  std::ostringstream out;
  out << std::setprecision(9)
      << "step,side,t_start[s],t_end[s],x[m],y[m],z[m],yaw[rad],rise[m],window_start[s],window_end[s]\n";
  const auto& times = pattern.feet().stepTimes;
  const std::vector<sim::SteppingWindow> windows = sim::steppingWindows(pattern);
  for (const auto& [side, start] : {std::pair{"left", &scenario.startLeft}, std::pair{"right", &scenario.startRight}}) {
    out << "-1," << side << ",0,0," << start->position.x() << "," << start->position.y() << "," << start->position.z()
        << "," << start->yaw << ",0,0,0\n";
  }
  for (std::size_t i = 0; i < scenario.steps.size(); ++i) {
    const planner::Step& step = scenario.steps[i];
    out << i << "," << (step.side == planner::Side::kLeft ? "left" : "right") << "," << times[i] << "," << times[i + 1]
        << "," << step.target.position.x() << "," << step.target.position.y() << "," << step.target.position.z() << ","
        << step.target.yaw << "," << windows[i].rise << "," << windows[i].start << "," << windows[i].end << "\n";
  }
  writeAtomically(path, [&](std::ostream& o) { o << out.str(); });
}

void writeFootControlPointsCsv(const std::string& path, const planner::FootMotion& feet) {
  std::ostringstream out;
  out << std::setprecision(9) << "foot,quantity,t[s],value\n";
  for (const auto& [name, foot] : {std::pair{"left", &feet.left}, std::pair{"right", &feet.right}}) {
    for (const auto& [quantity, spline] : {std::pair{"x", &foot->x}, std::pair{"y", &foot->y}, std::pair{"z", &foot->z},
                                           std::pair{"phi_F", &foot->phi_F}, std::pair{"phi_T", &foot->phi_T}}) {
      for (double t : spline->breakpoints())
        out << name << "," << quantity << "," << t << "," << spline->evaluate(t) << "\n";
    }
  }
  writeAtomically(path, [&](std::ostream& o) { o << out.str(); });
}

void writeTorsoLimitsCsv(const std::string& path, const planner::TorsoHeight& h) {
  std::ostringstream out;
  out << std::setprecision(9) << "t[s],z_min[m],z_max[m],z_t[m],overlapping\n";
  for (std::size_t k = 0; k < h.controlTimes.size(); ++k) {
    out << h.controlTimes[k] << "," << h.zMin[k] << "," << h.zMax[k] << "," << h.controlValues[k] << ","
        << (h.overlapping[k] ? 1 : 0) << "\n";
  }
  writeAtomically(path, [&](std::ostream& o) { o << out.str(); });
}

void writeSweepResultsCsv(const std::string& path, const std::vector<std::string>& axes,
                          const std::vector<SweepResultRow>& rows) {
  writeAtomically(path, [&](std::ostream& out) {
    out << "run";
    for (const std::string& a : axes) out << "," << a;
    out << ",status," << summaryCsvHeader() << "\n";
    for (const SweepResultRow& r : rows) {
      out << r.run;
      for (const std::string& v : r.point) out << "," << v;
      out << "," << r.status << (r.summaryRow.empty() ? "" : ",") << r.summaryRow << "\n";
    }
  });
}

}  // namespace wpg::cli
