// wpg._wpg: the C++ core for Python (pybind11). Thin: the Python package (python/wpg) gives it
// its names, defaults and docstrings with units; numbers cross as numpy arrays and dicts.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"
#include "wpg/error.h"
#include "wpg/planner/online_input.h"
#include "wpg/planner/walking_pattern.h"
#include "wpg/sim/closed_loop.h"
#include "wpg/sim/run_log.h"

namespace py = pybind11;
using namespace wpg;

namespace {

/// A scenario file and the robot it was checked against.
struct Scenario {
  planner::RobotParameters robot;
  config::ScenarioFile file;
  std::string source;
};

/// How to plan: the CLI's --collocation (empty: the scenario's), --zmp-ends, --vertical.
planner::PlannerOptions plannerOptions(const Scenario& s, const std::string& collocation, const std::string& zmpEnds,
                                       const std::string& vertical) {
  planner::PlannerOptions o;
  o.collocation = s.file.plan.collocation;
  if (collocation == "quintic" || collocation == "cubic") {
    o.collocation = collocation == "quintic" ? planner::CollocationMode::kQuintic : planner::CollocationMode::kCubic;
  } else if (!collocation.empty()) {
    throw InputError("collocation: expected quintic or cubic, got '" + collocation + "'");
  }
  if (zmpEnds != "corrected" && zmpEnds != "as-planned")
    throw InputError("zmp_ends: expected corrected or as-planned, got '" + zmpEnds + "'");
  if (zmpEnds == "as-planned") o.useZmpAsPlanned();
  if (vertical != "limits" && vertical != "stretched")
    throw InputError("vertical: expected limits or stretched, got '" + vertical + "'");
  o.vertical = vertical == "limits" ? planner::VerticalBounds::kLimits : planner::VerticalBounds::kStretched;
  return o;
}

planner::Scenario withHorizon(const Scenario& s, int horizon) {
  planner::Scenario plan = s.file.plan;
  if (horizon < 0 || horizon == 1) throw InputError("horizon: expected 0 (the scenario's) or >= 2 steps");
  if (horizon > 0) plan.horizon = horizon;
  return plan;
}

/// An (N, 3) array of one vector per sample.
py::array_t<double> rows3(const std::vector<Eigen::Vector3d>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int k = 0; k < 3; ++k) r(i, k) = v[i][k];
  }
  return a;
}

/// The planned trajectories every dt [s] from the start (0, or later for the online WPG's plan in
/// force, which keeps only the recent past) to the end, as named arrays.
py::dict arrays(const planner::WalkingPattern& p, double dt) {
  if (!(dt > 0.0)) throw InputError("arrays: dt must be > 0 s");
  const auto steps = static_cast<long>(std::floor(p.endTime() / dt + 1e-9));
  const auto first = static_cast<long>(std::ceil(p.startTime() / dt - 1e-9));
  std::vector<double> t, phase, stance, leftContact, rightContact;
  std::vector<Eigen::Vector3d> v[12];
  const char* names[12] = {
      "left_foot",    "right_foot",       "rmt", "rmt_velocity", "rmt_acceleration",   "com",
      "com_velocity", "com_acceleration", "zmp", "torso",        "left_foot_velocity", "right_foot_velocity"};
  for (long k = first; k <= steps; ++k) {
    const planner::PatternSample s = p.sample(std::min(p.endTime(), k * dt));
    t.push_back(s.t);
    phase.push_back(s.doubleSupport ? 1.0 : 0.0);
    stance.push_back(s.stance == planner::Side::kLeft ? 0.0 : 1.0);
    leftContact.push_back(s.left.inContact), rightContact.push_back(s.right.inContact);
    const Eigen::Vector3d ypr = s.torsoOrientation.toRotationMatrix().eulerAngles(2, 1, 0);
    const Eigen::Vector3d values[12] = {s.left.motion.position,
                                        s.right.motion.position,
                                        s.rmt.position,
                                        s.rmt.velocity,
                                        s.rmt.acceleration,
                                        s.com.position,
                                        s.com.velocity,
                                        s.com.acceleration,
                                        s.zmp,
                                        Eigen::Vector3d(ypr[2], ypr[1], ypr[0]),
                                        s.left.motion.velocity,
                                        s.right.motion.velocity};
    for (int i = 0; i < 12; ++i) v[i].push_back(values[i]);
  }
  py::dict d;
  d["t"] = py::array_t<double>(t.size(), t.data());
  d["phase"] = py::array_t<double>(phase.size(), phase.data());
  d["stance"] = py::array_t<double>(stance.size(), stance.data());
  d["left_contact"] = py::array_t<double>(leftContact.size(), leftContact.data());
  d["right_contact"] = py::array_t<double>(rightContact.size(), rightContact.data());
  for (int i = 0; i < 12; ++i) d[names[i]] = rows3(v[i]);
  return d;
}

py::dict stageTimes(const planner::StageTimes& t) {
  py::dict d;
  d["foot_motion"] = t.footMotion, d["zmp"] = t.zmp, d["torso_height_desired"] = t.torsoHeightDesired;
  d["provisional_collocation"] = t.provisionalCollocation, d["torso_height_limits"] = t.torsoHeightLimits;
  d["collocation"] = t.collocation, d["com"] = t.com, d["total"] = t.total();
  return d;
}

py::dict sampleDict(const planner::PatternSample& s) {
  py::dict d;
  d["t"] = s.t, d["left_foot"] = s.left.motion.position, d["right_foot"] = s.right.motion.position;
  d["rmt"] = s.rmt.position, d["com"] = s.com.position, d["zmp"] = s.zmp;
  d["double_support"] = s.doubleSupport, d["stance"] = s.stance == planner::Side::kLeft ? "left" : "right";
  return d;
}

/// A plan and what it was planned for.
struct Plan {
  std::shared_ptr<planner::WalkingPattern> pattern;
  planner::RobotParameters robot;
};

Plan plan(const Scenario& s, const std::string& collocation, const std::string& zmpEnds, const std::string& vertical,
          int horizon) {
  const planner::Scenario input = planner::initialInput(withHorizon(s, horizon), s.robot);
  try {
    return {std::make_shared<planner::WalkingPattern>(
                planner::planWalkingPattern(input, s.robot, plannerOptions(s, collocation, zmpEnds, vertical))),
            s.robot};
  } catch (const InvalidArgumentError& e) {
    throw InputError(s.source + ": " + e.what());
  } catch (const SingularSystemError& e) {
    throw InputError(s.source + ": " + e.what());
  }
}

py::dict diagnostics(const Plan& p) {
  py::dict d;
  for (const auto& [name, value] :
       planner::planDiagnostics(*p.pattern, planner::checkModelZmp(*p.pattern, p.robot, 0.001)))
    d[py::str(name)] = value;
  return d;
}

/// The limits and consistency conditions the plan breaks (planner::planViolations), as wpg plan
/// reports them (its exit code 6).
py::list violations(const Plan& p) {
  py::list out;
  for (const planner::PlanViolation& v :
       planner::planViolations(*p.pattern, planner::checkModelZmp(*p.pattern, p.robot, 0.001))) {
    py::dict d;
    d["time"] = v.time, d["step"] = v.step, d["what"] = v.what;
    out.append(d);
  }
  return out;
}

/// What the closed loop runs with: the CLI's --controller, --sensors, --model-error, --joints, --replan.
struct LoopSetup {
  std::string model, controllerModel, controller, sensors, modelError;
  bool replan = false;
  double until = -1.0;
  long long seed = -1;  ///< the sensor noise's (negative: the sensors file's)
};

sim::ClosedLoopOptions loopOptions(const LoopSetup& l) {
  sim::ClosedLoopOptions o;
  o.parameters = config::loadControllerParameters(l.controller);
  o.sensors = l.sensors == "ideal" ? sim::SensorModelParameters::ideal() : config::loadSensorParameters(l.sensors);
  if (l.seed >= 0) o.sensors.seed = static_cast<std::uint64_t>(l.seed);
  o.controllerModel = l.controllerModel;
  o.until = l.until;
  return o;
}

/// The closed loop of a scenario, tick by tick (sim::ScenarioLoop), with its world and log owned here.
class Run {
 public:
  Run(const Scenario& s, const LoopSetup& l, const std::string& collocation, const std::string& zmpEnds,
      const std::string& vertical, int horizon, int logEvery)
      : scenario_(withHorizon(s, horizon)), robot_(s.robot), options_(loopOptions(l)) {
    simulation_ =
        std::make_unique<sim::Simulation>(l.model, s.file.world, sim::WorldPlacement{}, sim::robotStart(scenario_));
    if (!l.modelError.empty()) simulation_->applyModelError(config::loadModelError(l.modelError));
    if (logEvery > 0) {
      log_ = sim::RunLog(simulation_->model(), logEvery);
      options_.onStep = [this](const sim::StepRecord& r) { log_.record(r); };
    }
    const planner::PlannerOptions planning = plannerOptions(s, collocation, zmpEnds, vertical);
    options_.expect = s.file.expectFor(planning.collocation);  // the verdict as wpg sim's
    run_ = std::make_unique<sim::ScenarioLoop>(scenario_, s.robot, planning, *simulation_, options_, l.replan);
  }
  /// n ticks (all of them: n < 0); false once the run has ended.
  bool step(long n) {
    for (long i = 0; (n < 0 || i < n) && loop().tick(); ++i) {
    }
    return !loop().ended();
  }
  sim::ClosedLoop& loop() { return run_->loop(); }
  sim::Simulation& simulation() { return *simulation_; }
  const sim::RunLog& log() const { return log_; }
  /// A copy of the plan in force (it changes when the WPG replans).
  Plan plan() const { return {std::make_shared<planner::WalkingPattern>(run_->pattern()), robot_}; }

 private:
  planner::Scenario scenario_;
  planner::RobotParameters robot_;
  sim::ClosedLoopOptions options_;
  std::unique_ptr<sim::Simulation> simulation_;
  sim::RunLog log_;
  std::unique_ptr<sim::ScenarioLoop> run_;
};

py::dict summaryDict(const sim::RunSummary& r) {
  py::dict d;
  for (const sim::SummaryField& f : sim::summaryFields(r)) d[py::str(f.name)] = f.value;
  return d;
}

py::list events(const sim::RunSummary& r) {
  py::list out;
  for (const sim::DisturbanceOutcome& o : r.disturbances) {
    py::dict d;
    d["what"] = o.what, d["time"] = o.time, d["happened"] = o.happened, d["recovered"] = o.recovered;
    d["fell_after"] = o.fellAfter, d["peak_torso_error"] = o.peakTorsoError;
    out.append(d);
  }
  return out;
}

py::dict result(const sim::RunSummary& r) {
  py::dict d;
  d["fell"] = r.fall.fallen(), d["fall_time"] = r.fall.time, d["fall_reason"] = sim::fallText(r.fall.reason);
  d["fall_detail"] = r.fall.detail, d["simulated_time"] = r.simulatedTime, d["planned_time"] = r.plannedTime;
  d["replans"] = r.replans;
  return d;
}

/// The run's landings as arrays (metrics.h): time [s], side, offset (n x 2, true - planned, world)
/// [m], yaw_offset (true - planned) [rad], step_error [m], zmp_rms_support [m].
py::dict landingsDict(const sim::RunSummary& r) {
  const auto n = static_cast<py::ssize_t>(r.landings.size());
  py::array_t<double> time(n), offset({n, py::ssize_t{2}}), yaw(n), step(n), zmp(n);
  py::list side;
  for (py::ssize_t i = 0; i < n; ++i) {
    const sim::Landing& l = r.landings[static_cast<std::size_t>(i)];
    time.mutable_at(i) = l.time, step.mutable_at(i) = l.stepError, zmp.mutable_at(i) = l.zmpTrackingRmsSupport;
    offset.mutable_at(i, 0) = l.offset.x(), offset.mutable_at(i, 1) = l.offset.y();
    yaw.mutable_at(i) = l.yawOffset;
    side.append(l.side == planner::Side::kLeft ? "left" : "right");
  }
  py::dict d;
  d["time"] = time, d["side"] = side, d["offset"] = offset, d["yaw_offset"] = yaw, d["step_error"] = step,
  d["zmp_rms_support"] = zmp;
  return d;
}

py::tuple logTable(const sim::RunLog& log) {
  py::array_t<double> values({static_cast<py::ssize_t>(log.rows()), static_cast<py::ssize_t>(log.columns().size())});
  std::copy(log.values().begin(), log.values().end(), values.mutable_data());
  return py::make_tuple(log.columns(), values);
}

py::dict readingsDict(const controllers::SensorReadings& r) {
  py::dict d;
  d["t"] = r.t, d["q"] = r.q, d["qdot"] = r.qdot;
  d["imu_orientation"] =
      Eigen::Vector4d(r.imu.orientation.w(), r.imu.orientation.x(), r.imu.orientation.y(), r.imu.orientation.z());
  d["gyro"] = r.imu.gyro, d["accelerometer"] = r.imu.accelerometer;
  d["left_force"] = r.feet[0].force, d["left_torque"] = r.feet[0].torque;
  d["right_force"] = r.feet[1].force, d["right_torque"] = r.feet[1].torque;
  return d;
}

/// The ZMP [m] of the last tick: planned (3 numbers), measured from the true contact forces at the
/// planned ZMP's height and the stabiliser's desired one (x, y; the measured one NaN without load).
py::dict zmpDict(Run& r) {
  const planner::PatternSample& planned = r.loop().controller().sample();
  const auto measured = r.simulation().measuredZmp(planned.zmp.z());
  py::dict d;
  d["planned"] = planned.zmp;
  d["measured"] = measured ? Eigen::Vector2d(*measured) : Eigen::Vector2d::Constant(NAN);
  d["desired"] = Eigen::Vector2d(r.loop().controller().stabilizer().desiredZmp());
  return d;
}

/// A property giving a writable numpy view of one of the simulation's mjData arrays (`size(model)`
/// numbers long), alive as long as the Run.
template <typename Size>
auto dataView(Size size, mjtNum* mjData::*array) {
  return [size, array](py::object self) {
    sim::Simulation& s = self.cast<Run&>().simulation();
    const py::ssize_t n = size(s.model());
    return py::array_t<double>({n}, {py::ssize_t{sizeof(double)}}, s.data().*array, self);
  };
}

/// Mirrors the simulation into `mirror` (an mjData of a copy of its model, from mujoco.MjData's
/// address): first the forces a viewer wrote into mirror->xfrc_applied go to the simulation, then n
/// ticks, then qpos, qvel, act, ctrl and time come back and the mirror's kinematics are computed
/// (mj_kinematics, mj_comPos, mj_camlight; `full`: mj_forward). False once the run has ended.
bool stepMirrored(Run& r, long n, std::uintptr_t modelAddress, std::uintptr_t dataAddress, bool full) {
  const mjModel* m = reinterpret_cast<const mjModel*>(modelAddress);
  mjData* mirror = reinterpret_cast<mjData*>(dataAddress);
  sim::Simulation& s = r.simulation();
  const mjModel& sm = s.model();
  if (m->nq != sm.nq || m->nv != sm.nv || m->na != sm.na || m->nu != sm.nu || m->nbody != sm.nbody)
    throw InputError("Simulation: the mirrored model's sizes are not the simulated model's");
  mju_copy(s.data().xfrc_applied, mirror->xfrc_applied, 6 * sm.nbody);
  bool going = true;
  {
    py::gil_scoped_release unlocked;
    going = r.step(n);
  }
  const mjData& d = s.data();
  mju_copy(mirror->qpos, d.qpos, sm.nq), mju_copy(mirror->qvel, d.qvel, sm.nv);
  mju_copy(mirror->act, d.act, sm.na), mju_copy(mirror->ctrl, d.ctrl, sm.nu);
  mirror->time = d.time;
  if (full) {
    mj_forward(m, mirror);
  } else {
    mj_kinematics(m, mirror), mj_comPos(m, mirror), mj_camlight(m, mirror);
    if (m->ntendon) mj_tendon(m, mirror);
  }
  return going;
}

/// wpg._wpg.Run: the closed loop tick by tick, its outcome, and MuJoCo's state as numpy views.
void bindRun(py::module_& m) {
  py::class_<Run>(m, "Run")
      .def(py::init<const Scenario&, const LoopSetup&, std::string, std::string, std::string, int, int>())
      .def("step", &Run::step, py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("ended", [](Run& r) { return r.loop().ended(); })
      .def_property_readonly("plan_time", [](Run& r) { return r.loop().planTime(); })
      .def_property_readonly("time", [](Run& r) { return r.simulation().time(); })
      .def_property_readonly("summary", [](Run& r) { return summaryDict(r.loop().summary()); })
      // The summary, the result and the events of one sim::RunSummary.
      .def("outcome",
           [](Run& r) {
             const sim::RunSummary summary = r.loop().summary();
             return py::make_tuple(summaryDict(summary), result(summary), events(summary));
           })
      .def_property_readonly("log_table", [](Run& r) { return logTable(r.log()); })
      .def_property_readonly("landings", [](Run& r) { return landingsDict(r.loop().summary()); })
      .def_property_readonly("readings", [](Run& r) { return readingsDict(r.loop().readings()); })
      .def_property_readonly("zmp", &zmpDict)
      .def("plan", &Run::plan)
      .def_property_readonly("commands", [](Run& r) { return Eigen::VectorXd(r.loop().commands().position); })
      .def("push", [](Run& r, const std::string& body, const Eigen::Vector3d& force,
                      double duration) { r.loop().push(body, force, duration); })
      // A copy of the simulated model for mujoco.MjModel._from_model_ptr, which takes ownership of it.
      .def("step_mirrored", &stepMirrored)
      .def("copy_model",
           [](Run& r) { return reinterpret_cast<std::uintptr_t>(mj_copyModel(nullptr, &r.simulation().model())); })
      .def_property_readonly("qpos", dataView([](const mjModel& m) { return m.nq; }, &mjData::qpos))
      .def_property_readonly("qvel", dataView([](const mjModel& m) { return m.nv; }, &mjData::qvel))
      .def_property_readonly("ctrl", dataView([](const mjModel& m) { return m.nu; }, &mjData::ctrl))
      .def_property_readonly("act", dataView([](const mjModel& m) { return m.na; }, &mjData::act))
      .def_property_readonly("xfrc_applied",
                             dataView([](const mjModel& m) { return 6 * m.nbody; }, &mjData::xfrc_applied));
}

}  // namespace

PYBIND11_MODULE(_wpg, m) {
  m.doc() = "The C++ core of wpg; use the package wpg.";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<IoError>(m, "IoError", PyExc_OSError);
  py::register_exception<SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  m.attr("mujoco_version") = mjVERSION_HEADER;
  m.attr("source_dir") = WPG_SOURCE_DIR;  // the data of a build tree's package

  py::class_<Scenario>(m, "Scenario")
      .def_property_readonly("name", [](const Scenario& s) { return s.file.plan.name; })
      .def_property_readonly("description", [](const Scenario& s) { return s.file.plan.description; })
      .def_property_readonly("steps", [](const Scenario& s) { return s.file.plan.steps.size(); })
      .def_property_readonly("source", [](const Scenario& s) { return s.source; })
      .def_property_readonly("expect",
                             [](const Scenario& s) {  // {"quintic": {...}, "cubic": {...}}
                               std::map<std::string, config::Expectations> out;
                               for (const auto& [mode, bounds] : s.file.expect)
                                 out[mode == planner::CollocationMode::kQuintic ? "quintic" : "cubic"] = bounds;
                               return out;
                             })
      .def_property_readonly("replans", [](const Scenario& s) { return planner::needsReplanning(s.file.plan); });
  m.def("parse_scenario", [](const std::string& text, const std::string& source, const std::string& robot) {
    Scenario s{config::loadRobotParameters(robot), {}, source};
    s.file = config::parseScenario(text, source, s.robot);
    return s;
  });

  py::class_<Plan>(m, "Plan")
      .def_property_readonly("end_time", [](const Plan& p) { return p.pattern->endTime(); })
      .def_property_readonly("start_time", [](const Plan& p) { return p.pattern->startTime(); })
      .def("sample", [](const Plan& p, double t) { return sampleDict(p.pattern->sample(t)); })
      .def("arrays", [](const Plan& p, double dt) { return arrays(*p.pattern, dt); })
      .def_property_readonly("stage_times", [](const Plan& p) { return stageTimes(p.pattern->stageTimes()); })
      .def_property_readonly("diagnostics", &diagnostics)
      .def_property_readonly("violations", &violations);
  m.def("plan", &plan);

  py::class_<LoopSetup>(m, "LoopSetup")
      .def(py::init<std::string, std::string, std::string, std::string, std::string, bool, double, long long>());

  bindRun(m);
}
