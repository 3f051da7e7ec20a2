#pragma once
// The closed loop's log: a row per recorded control step, each column named with its unit. What
// `wpg sim --log` and the report's sim_MODE.csv write, and what Python's Run.log holds.

#include <mujoco/mujoco.h>

#include <ostream>
#include <string>
#include <vector>

#include "wpg/sim/closed_loop.h"

namespace wpg::sim {

/// | column group | unit | what |
/// |---|---|---|
/// | t | s | plan time |
/// | com_plan, com, com_est | m | planned, true and estimated CoM (x, y, z) |
/// | base, base_est | m | true and estimated base (pelvis) position |
/// | zmp_plan, zmp, zmp_desired | m | planned, true (F/T) and the stabiliser's desired ZMP (x, y) |
/// | torso_roll, torso_pitch | rad | the IMU's tilt |
/// | ACTUATOR, ACTUATOR_target | rad | each joint's link angle and target |
/// | SIDE_fx ... SIDE_tz | N, N m | each foot's F/T wrench |
/// | SIDE_heel_contact, SIDE_toe_contact | - | true ground contact of the foot's segments (0, 1) |
/// | SIDE_switches | - | the contact switches as the controller read them, bits heel left 1, heel right 2, toe left 4,
/// toe right 8 | | SIDE_contact_est, SIDE_anchored_est | - | the estimator's contact and anchor flags (0, 1) | |
/// SIDE_sole_plan, SIDE_sole | m | planned and true sole centre |
class RunLog {
 public:
  RunLog() = default;
  /// The columns for model `m`'s actuators; every `every`-th control step is recorded (>= 1). With
  /// a `sink`, the header and each row go to it as CSV (writeCsv's format) as they are recorded and
  /// nothing is held: memory independent of the run's length; values() stays empty.
  RunLog(const mjModel& m, int every, std::ostream* sink = nullptr);
  void record(const StepRecord& r);

  const std::vector<std::string>& columns() const { return columns_; }
  /// The rows recorded (streamed ones included).
  std::size_t rows() const { return rows_; }
  /// Row-major, rows() x columns() (without a sink).
  const std::vector<double>& values() const { return values_; }
  /// A header row, then a row per record, 7 significant digits.
  void writeCsv(std::ostream& out) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
  std::ostream* sink_ = nullptr;
  std::size_t rows_ = 0;
  int every_ = 1, steps_ = 0;
  void writeHeader(std::ostream& out) const;
  void writeRow(std::ostream& out, const double* row) const;
};

}  // namespace wpg::sim
