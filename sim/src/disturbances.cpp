#include "wpg/sim/disturbances.h"

#include <algorithm>
#include <cstdio>

#include "wpg/controllers/robot_model.h"

namespace wpg::sim {
namespace {

bool within(double t, double start, double duration) { return t >= start - 1e-9 && t < start + duration - 1e-9; }

std::string vector(const Eigen::Vector3d& v, const char* unit) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g) %s", v.x(), v.y(), v.z(), unit);
  return text;
}

}  // namespace

DisturbanceSchedule::DisturbanceSchedule(const Disturbances& disturbances, const Simulation& simulation) {
  const mjModel& m = simulation.model();
  d_.dropouts = disturbances.dropouts;
  d_.biases = disturbances.biases;
  d_.patches = disturbances.patches;
  for (const FtDropout& f : d_.dropouts) {
    char text[96];
    std::snprintf(text, sizeof text, "%s F/T dropout for %.2f s", f.foot == 0 ? "left" : "right", f.duration);
    outcomes_.push_back({text, f.time, false});
  }
  for (const ImuBiasStep& b : d_.biases) {
    outcomes_.push_back(
        {"IMU bias step, gyro " + vector(b.gyro, "rad/s") + ", attitude " + vector(b.attitude, "rad"), b.time, false});
  }
  for (const FrictionPatch& p : d_.patches) {
    patchGeoms_.push_back(controllers::modelId(
        m, "disturbances: friction patches: the world of " + simulation.modelPath(), mjOBJ_GEOM, "patch_" + p.name));
    char text[128];
    std::snprintf(text, sizeof text, "friction patch %s (friction %g)", p.name.c_str(), p.friction);
    outcomes_.push_back({text, 0.0, false});
  }
  for (const Push& p : disturbances.pushes) addPush(p, simulation);
}

void DisturbanceSchedule::addPush(const Push& p, const Simulation& simulation) {
  const int id =
      controllers::modelId(simulation.model(), "disturbances: pushes: " + simulation.modelPath(), mjOBJ_BODY, p.body);
  if (id == 0) throw InputError("disturbances: pushes: the world body is no body of the robot");
  char text[160];
  std::snprintf(text, sizeof text, "push on %s, %s for %.2f s", p.body.c_str(), vector(p.force, "N").c_str(),
                p.duration);
  // The outcomes are in the order pushes, dropouts, biases, patches.
  outcomes_.insert(outcomes_.begin() + static_cast<std::ptrdiff_t>(d_.pushes.size()), {text, p.time, false});
  d_.pushes.push_back(p);
  pushBodies_.push_back(id);
}

void DisturbanceSchedule::apply(double t, Simulation& simulation, SensorModel& sensors) {
  if (pushing_) {
    for (int body : pushBodies_) simulation.setExternalForce(body, Eigen::Vector3d::Zero());
  }
  pushing_ = false;
  for (std::size_t i = 0; i < d_.pushes.size(); ++i) {
    if (!within(t, d_.pushes[i].time, d_.pushes[i].duration)) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();  // the pushes on the same body add up
    for (std::size_t j = 0; j < d_.pushes.size(); ++j) {
      if (pushBodies_[j] == pushBodies_[i] && within(t, d_.pushes[j].time, d_.pushes[j].duration)) {
        sum += d_.pushes[j].force;
      }
    }
    simulation.setExternalForce(pushBodies_[i], sum);
    pushing_ = true;
  }
  SensorModel::Faults faults;
  for (const FtDropout& f : d_.dropouts) {
    if (within(t, f.time, f.duration)) faults.ftDropout[static_cast<std::size_t>(f.foot)] = true;
  }
  for (const ImuBiasStep& b : d_.biases) {
    if (t >= b.time - 1e-9) faults.gyroBias += b.gyro, faults.attitudeBias += b.attitude;
  }
  sensors.setFaults(faults);
}

void DisturbanceSchedule::record(double t, double torsoError, const Simulation& simulation) {
  const std::size_t timed = d_.pushes.size() + d_.dropouts.size() + d_.biases.size();
  const mjData& data = simulation.data();
  for (std::size_t i = 0; i < outcomes_.size(); ++i) {
    DisturbanceOutcome& o = outcomes_[i];
    if (!o.happened && i < timed && t >= o.time - 1e-9) o.happened = true;
    for (int c = 0; !o.happened && i >= timed && c < data.ncon; ++c) {  // a patch: its first contact
      if (data.contact[c].geom1 == patchGeoms_[i - timed] || data.contact[c].geom2 == patchGeoms_[i - timed]) {
        o.happened = true;
        o.time = t;
      }
    }
    if (o.happened && t < o.time + kWindow) o.peakTorsoError = std::max(o.peakTorsoError, torsoError);
  }
}

std::vector<DisturbanceOutcome> DisturbanceSchedule::outcomes(const FallStatus& fall, double fallPlanTime) const {
  std::vector<DisturbanceOutcome> out = outcomes_;
  for (DisturbanceOutcome& o : out) {
    if (!o.happened) continue;
    o.recovered = !fall.fallen() || fallPlanTime < o.time;
    if (!o.recovered) o.fellAfter = fallPlanTime - o.time;
  }
  return out;
}

}  // namespace wpg::sim
