// Outputs several commands write: the plan and the closed loop's log as CSV.

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <csignal>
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

namespace wpg::cli {

void writeCsv(const std::string& path, const planner::WalkingPattern& p, double dt) {
  writeAtomically(path, [&](std::ostream& out) { writePlanCsv(out, p, dt); });
}

/// The trajectories every dt seconds, a header row of names and units first.
void writePlanCsv(std::ostream& out, const planner::WalkingPattern& p, double dt) {
  {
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
}

SimLog::SimLog(const mjModel& m, int every) : every_(every) {
  out_ << std::setprecision(7);
  out_ << "t[s],com_plan_x[m],com_plan_y[m],com_plan_z[m],com_x[m],com_y[m],com_z[m],com_est_x[m],com_est_y[m],"
          "com_est_z[m],base_x[m],base_y[m],base_z[m],base_est_x[m],base_est_y[m],base_est_z[m],zmp_plan_x[m],"
          "zmp_plan_y[m],zmp_x[m],zmp_y[m],zmp_desired_x[m],zmp_desired_y[m],torso_roll[rad],torso_pitch[rad]";
  for (int i = 0; i < m.nu; ++i) out_ << "," << mj_id2name(&m, mjOBJ_ACTUATOR, i) << "[rad]";
  for (int i = 0; i < m.nu; ++i) out_ << "," << mj_id2name(&m, mjOBJ_ACTUATOR, i) << "_target[rad]";
  for (const char* side : {"left", "right"}) {
    for (const char* q : {"fx[N]", "fy[N]", "fz[N]", "tx[Nm]", "ty[Nm]", "tz[Nm]", "heel_contact", "toe_contact",
                          "switches", "contact_est", "anchored_est"}) {
      out_ << "," << side << "_" << q;
    }
  }
  for (const char* side : {"left", "right"}) {
    for (const char* q :
         {"sole_plan_x[m]", "sole_plan_y[m]", "sole_plan_z[m]", "sole_x[m]", "sole_y[m]", "sole_z[m]"}) {
      out_ << "," << side << "_" << q;
    }
  }
  out_ << "\n";
}

void SimLog::record(const sim::StepRecord& r) {
  if (steps_++ % every_ != 0) return;
  const sim::Simulation& s = *r.simulation;
  const mjModel& mm = s.model();
  const controllers::EstimatedState& x = r.controller->estimate();
  const auto zmp = s.measuredZmp(r.plan->zmp.z());
  const Eigen::Vector2d tilt = rollPitch(s.imu().orientation);
  out_ << r.t;
  for (const Eigen::Vector3d& v : {r.plan->com.position, s.centerOfMass(), x.com, s.basePosition(), x.basePosition}) {
    out_ << "," << v.x() << "," << v.y() << "," << v.z();
  }
  const Eigen::Vector2d& desired = r.controller->stabilizer().desiredZmp();
  out_ << "," << r.plan->zmp.x() << "," << r.plan->zmp.y() << "," << (zmp ? zmp->x() : NAN) << ","
       << (zmp ? zmp->y() : NAN) << "," << desired.x() << "," << desired.y() << "," << tilt.x() << "," << tilt.y();
  for (int i = 0; i < mm.nu; ++i) out_ << "," << s.linkAngle(mm.actuator_trnid[2 * i]);
  for (int i = 0; i < mm.nu; ++i) out_ << "," << s.data().ctrl[i];
  for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
    const sim::Wrench w = s.footWrench(side);
    const sim::FootContact c = s.contact(side);
    out_ << "," << w.force.x() << "," << w.force.y() << "," << w.force.z() << "," << w.torque.x() << "," << w.torque.y()
         << "," << w.torque.z() << "," << c.heel << "," << c.toe;
    // The switches as bits (heel left 1, heel right 2, toe left 4, toe right 8), as the controller read them.
    const controllers::FootState& e = x.feet[side == planner::Side::kLeft ? 0 : 1];
    int bits = 0;
    for (int k = 0; k < 4; ++k) bits |= e.switches[k] ? 1 << k : 0;
    out_ << "," << bits << "," << e.contact << "," << e.anchored;
  }
  for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
    const Eigen::Vector3d& planned = (side == planner::Side::kLeft ? r.plan->left : r.plan->right).motion.position;
    const Eigen::Vector3d real = s.soleCenter(side);
    out_ << "," << planned.x() << "," << planned.y() << "," << planned.z() << "," << real.x() << "," << real.y() << ","
         << real.z();
  }
  out_ << "\n";
}

const char* const kSummaryCsvHeader =
    "fell,fall_time[s],fall_reason,max_roll[deg],max_pitch[deg],max_up[deg],max_down[deg],zmp_rms[mm],"
    "zmp_rms_desired[mm],knee_reserve[rad],ankle_reserve[rad],landing[mm],com_estimation_rms[mm],"
    "com_estimation_max[mm],base_estimation_rms[mm],base_estimation_max[mm],real_time_factor";

std::string summaryCsvRow(const sim::RunSummary& r) {
  std::ostringstream out;
  out << std::setprecision(6) << (r.fall.fallen() ? "yes" : "no") << ","
      << (r.fall.fallen() ? std::to_string(r.fall.time) : std::string("-")) << ","
      << (r.fall.fallen() ? fallText(r.fall.reason) : "none") << "," << r.maxTorsoRollError * kDegrees << ","
      << r.maxTorsoPitchError * kDegrees << "," << r.maxTorsoErrorUp * kDegrees << "," << r.maxTorsoErrorDown * kDegrees
      << "," << r.zmpTrackingRms * 1e3 << "," << r.zmpTrackingRmsDesired * 1e3 << "," << r.minKneeReserve << ","
      << r.minAnkleReserve << "," << r.maxLandingError * 1e3 << "," << r.comEstimation.rms * 1e3 << ","
      << r.comEstimation.max * 1e3 << "," << r.baseEstimation.rms * 1e3 << "," << r.baseEstimation.max * 1e3 << ","
      << r.realTimeFactor;
  return out.str();
}

/// The Python interpreter with Debian's matplotlib: $WPG_PYTHON, else /usr/bin/python3 (Debian's
/// python3-matplotlib installs for it, not for other interpreters on PATH), else python3 on PATH.
std::string pythonForPlots() {
  if (const char* p = std::getenv("WPG_PYTHON"); p && *p) return p;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  const std::string onPath = sim::findOnPath("python3");
  if (onPath.empty()) throw wpg::InputError("no python3 found (tools/setup installs python3-matplotlib)");
  return onPath;
}

/// Runs a shell command, returns its exit status and its combined output.
std::string dataDirectory() {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error).parent_path();
  if (error) throw wpg::IoError("cannot find wpg's own path (/proc/self/exe): " + error.message());
  if (fs::equivalent(self, WPG_BUILD_DIR, error)) return WPG_SOURCE_DIR;  // the build tree's wpg
  return (self / WPG_DATA_FROM_BIN).lexically_normal().string();
}

int runCommand(const std::string& command, std::string& output) {
  int pipeEnds[2];
  if (::pipe(pipeEnds) != 0) throw wpg::IoError("cannot run '" + command + "': pipe: " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipeEnds[0]), ::close(pipeEnds[1]);
    throw wpg::IoError("cannot run '" + command + "': fork: " + std::strerror(errno));
  }
  if (pid == 0) {  // the child: its own process group, so that a stop reaches all of it
    ::setpgid(0, 0);
    ::dup2(pipeEnds[1], STDOUT_FILENO);
    ::dup2(pipeEnds[1], STDERR_FILENO);
    ::close(pipeEnds[0]), ::close(pipeEnds[1]);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  ::close(pipeEnds[1]);
  char buffer[4096];
  for (;;) {
    pollfd readable{pipeEnds[0], POLLIN, 0};
    const int ready = ::poll(&readable, 1, 100);
    if (stopRequested()) break;
    if (ready <= 0) continue;  // a time-out, or EINTR from the stop signal
    const ssize_t n = ::read(pipeEnds[0], buffer, sizeof buffer);
    if (n <= 0) break;  // the command closed its output
    output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipeEnds[0]);
  if (stopRequested()) ::kill(-pid, SIGTERM);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  stopIfInterrupted();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace wpg::cli
