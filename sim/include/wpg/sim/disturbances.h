#pragma once
// A scenario's disturbances as the closed loop applies them (parameters.h, Disturbances): every
// tick, before the physics steps, the pushes' forces on their bodies and the sensor faults of the
// sensor model; the friction patches are part of the world (Simulation). Afterwards, per
// disturbance, what it did: the largest torso error in the 2 s after its start and whether the
// robot recovered, i.e. did not fall before the run's end (which is at least holdTime after the
// plan's).

#include <string>
#include <vector>

#include "wpg/sim/parameters.h"
#include "wpg/sim/sensor_model.h"
#include "wpg/sim/simulation.h"

namespace wpg::sim {

/// What one disturbance did to the run.
struct DisturbanceOutcome {
  std::string what;             ///< e.g. "push on torso, (0, 80, 0) N for 0.10 s"
  double time = 0.0;            ///< its start [s], plan time (a patch: when a sole first stood on it)
  bool happened = true;         ///< false: the run ended before it (or never stood on the patch)
  bool recovered = false;       ///< no fall after it
  double fellAfter = 0.0;       ///< [s] from its start, when it did not recover
  double peakTorsoError = 0.0;  ///< max(|roll|, |pitch|) error in the 2 s after its start [rad]
};

class DisturbanceSchedule {
 public:
  static constexpr double kWindow = 2.0;  ///< [s] after a disturbance's start, for its torso error

  /// Checks the pushes' bodies and the patches against `simulation` (InputError naming the model and them).
  DisturbanceSchedule(const Disturbances& disturbances, const Simulation& simulation);

  /// One more push, e.g. from Python while the robot walks (InputError naming an unknown body);
  /// its outcome comes after the other pushes'.
  void addPush(const Push& push, const Simulation& simulation);
  /// Before the physics steps of the tick at plan time t: the forces and the faults in force then.
  void apply(double t, Simulation& simulation, SensorModel& sensors);
  /// After the tick at plan time t: the true torso error [rad]; the patches' first contact.
  void record(double t, double torsoError, const Simulation& simulation);
  /// Per disturbance, in the order pushes, dropouts, biases, patches.
  std::vector<DisturbanceOutcome> outcomes(const FallStatus& fall, double fallPlanTime) const;

 private:
  Disturbances d_;
  std::vector<int> pushBodies_, patchGeoms_;
  std::vector<DisturbanceOutcome> outcomes_;
  bool pushing_ = false;  // a force was set last tick
};

}  // namespace wpg::sim
