"""wpg: walking-pattern generation by quintic spline collocation, closed-loop in MuJoCo.

The planner of Seiwald et al. (Stages 1-5) and the closed loop on the compliant LOLA, from Python::

    import wpg
    scenario = wpg.load_scenario("scenarios/platform_12_5cm.yaml")
    plan = wpg.plan(scenario)                  # quintic collocation
    com = plan.arrays(0.01)["com"]             # (N, 3) [m]
    run = wpg.simulate(scenario)               # the closed loop in MuJoCo, headless
    run.summary["max_pitch[deg]"], run.fell

Names follow the paper and the C++ API; every quantity is in SI units unless its name says
otherwise (the summary's names carry their units, as `wpg sim --summary` writes them). MuJoCo is
the pinned `mujoco` package's library, shared with `import mujoco`.
"""
import csv
import json
import os

import numpy as np

from . import _wpg

__all__ = ["InputError", "IoError", "SimulationError", "Scenario", "Plan", "Run", "Simulation", "load_scenario",
           "plan", "footholds", "simulate", "load_sweep", "data_path"]

InputError = _wpg.InputError  #: bad input (a ValueError): the message names the file, the field and the problem
IoError = _wpg.IoError  #: reading or writing failed on the system's side (an OSError)
SimulationError = _wpg.SimulationError  #: the physics failed (a RuntimeError)
Scenario = _wpg.Scenario
Plan = _wpg.Plan

_HERE = os.path.dirname(os.path.abspath(__file__))


def _data_directory():
    """The project's data: wpg/data in an installed package, else the source tree of a build tree."""
    installed = os.path.join(_HERE, "data")
    if os.path.isdir(os.path.join(installed, "models")):
        return installed
    source = os.environ.get("WPG_SOURCE_DIR") or _wpg.source_dir
    if os.path.isdir(os.path.join(source, "models")):
        return source
    raise IoError("wpg: no data directory (neither %s nor %s holds models/)" % (installed, source))


def data_path(relative):
    """The path of a file of the project's data, e.g. data_path("scenarios/flat_10_steps.yaml")."""
    return os.path.join(_data_directory(), relative)


def _robot(robot):
    return robot if robot is not None else data_path("models/lola/robot.yaml")


def load_scenario(source, robot=None):
    """A scenario (format wpg-scenario 1, docs/scenarios.md) from a file path or a dict.

    The same validation and messages as the CLI: bad input raises InputError naming the file (or
    "<dict>") and the field. `robot` is a wpg-robot file (default: LOLA's, models/lola/robot.yaml).
    A relative path is looked up where given, then in the project's data.
    """
    if isinstance(source, dict):
        return _wpg.parse_scenario(json.dumps(source), "<dict>", _robot(robot))
    path = os.fspath(source)
    if not os.path.exists(path) and os.path.exists(data_path(path)):
        path = data_path(path)
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise InputError("%s: cannot read: %s" % (path, e.strerror)) from None
    return _wpg.parse_scenario(text, path, _robot(robot))


def plan(scenario, collocation=None, zmp_ends="corrected", vertical="limits", horizon=0):
    """The walking pattern of `scenario` (Stages 1-5), as `wpg plan` makes it.

    collocation: "quintic" or "cubic" (None: the scenario's); zmp_ends: "corrected" or "as-planned"
    (the paper's Stage 4); vertical: "limits" or "stretched" (the previous method's bound);
    horizon: steps per plan (0: the scenario's). With a horizon or a command, the first plan.
    Returns a Plan: .sample(t) (t [s]), .arrays(dt) (dt [s]: a dict of numpy arrays, (N,) or
    (N, 3): t, phase (1 double support), stance (0 left, 1 right), left_foot, right_foot, rmt, com,
    zmp [m], their velocities and accelerations, torso (roll, pitch, yaw) [rad]), .stage_times [s],
    .diagnostics (the names of `wpg plan --summary`) and .violations (the limits and consistency
    conditions it breaks, each {time [s], step, what}: those for which `wpg plan` exits 6).
    """
    return _wpg.plan(scenario, collocation or "", zmp_ends, vertical, horizon)


def footholds(arrays):
    """The footholds of a plan's arrays (Plan.arrays): a list of (position (3,) [m], "left" or
    "right"), a foot's position at the middle of each of its contact phases, in time order per foot."""
    out = []
    for side in ("left", "right"):
        contact = np.asarray(arrays[side + "_contact"]) > 0.5
        edges = np.flatnonzero(np.diff(np.concatenate(([0], contact.astype(int), [0]))))
        for begin, end in zip(edges[::2], edges[1::2]):
            out.append((arrays[side + "_foot"][(begin + end - 1) // 2], side))
    return out


def _run(scenario, collocation=None, zmp_ends="corrected", vertical="limits", horizon=0, sensors="lola",
         joints="elastic", controller=None, model_error=None, replan=False, until=None, log_every=1, seed=None):
    """The C++ closed loop of `scenario` with the options of `wpg sim` (simulate's, Simulation's)."""
    models = data_path("models/lola")
    if joints not in ("elastic", "rigid"):
        raise InputError("joints: expected elastic or rigid, got '%s'" % joints)
    model = os.path.join(models, "lola_elastic.xml" if joints == "elastic" else "lola.xml")
    if seed is not None and (not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or seed < 0):
        raise InputError("seed: expected a whole number >= 0, got %r" % (seed,))
    sensor_file = {"lola": os.path.join(models, "sensors.yaml"), "ideal": "ideal"}.get(sensors, sensors)
    setup = _wpg.LoopSetup(model, os.path.join(models, "lola.xml"),
                           os.fspath(controller or os.path.join(models, "controller.yaml")), os.fspath(sensor_file),
                           os.fspath(model_error or ""), bool(replan), -1.0 if until is None else float(until),
                           -1 if seed is None else int(seed))
    return _wpg.Run(scenario, setup, collocation or "", zmp_ends, vertical, horizon, log_every)


def _log_dict(columns, values):
    """The log's columns as arrays: 'name[unit]' -> name; name_x, name_y, name_z -> name (N, 3)."""
    names = [c.split("[")[0] for c in columns]
    out, used = {}, set()
    for i, name in enumerate(names):
        if name.endswith("_x") and name[:-2] + "_y" in names:
            base = name[:-2]
            parts = [names.index(base + s) for s in ("_x", "_y", "_z") if base + s in names]
            out[base] = values[:, parts]
            used.update(parts)
    for i, name in enumerate(names):
        if i not in used:
            out[name] = values[:, i]
    return out


class Run:
    """A closed-loop run's outcome: .summary (the names and values of `wpg sim --summary`), .fell,
    .result (fall time [s], reason, simulated and planned time [s], replans), .events (the
    disturbances and what they did), .log (the 1 kHz log as arrays, names as `wpg sim --log`
    without units; .log_units gives them), .landings (every foot planned down: "time" [s], "side",
    "offset" (n x 2, true - planned foothold, world frame [m]: the drift), "yaw_offset" (true -
    planned sole yaw [rad]), "step_error" (the step as
    made against as planned, from the other sole [m]), "zmp_rms_support" (the drift-free ZMP
    tracking since the previous landing [m]))."""

    def __init__(self, core):
        summary, self.result, self.events = core.outcome()
        self.summary = {k: _value(v) for k, v in summary.items()}
        self.landings = core.landings
        columns, values = core.log_table
        self.log = _log_dict(columns, values)
        units = {c.split("[")[0]: (c.split("[")[1][:-1] if "[" in c else "") for c in columns}
        self.log_units = {k: units.get(k, units.get(k + "_x", "")) for k in self.log}

    @property
    def fell(self):
        return bool(self.result["fell"])


def _value(text):
    if text in ("yes", "no"):
        return text == "yes"
    if text == "-":
        return None
    try:
        return float(text)
    except ValueError:
        return text


def simulate(scenario, collocation=None, zmp_ends="corrected", vertical="limits", horizon=0, sensors="lola",
             joints="elastic", controller=None, model_error=None, replan=False, until=None, log_every=1, seed=None):
    """`scenario` closed loop in MuJoCo, headless, as `wpg sim` runs it (the same options).

    sensors: "lola", "ideal" or a wpg-sensors file; joints: "elastic" (the compliant robot) or
    "rigid"; controller, model_error: files; replan: the WPG online; until: stop at this plan time
    [s]; log_every: record every n-th control step (0: no log); seed: the sensor noise's (None:
    the sensors file's seed). Returns a Run.
    """
    core = _run(scenario, collocation, zmp_ends, vertical, horizon, sensors, joints, controller, model_error, replan,
                until, log_every, seed)
    core.step(-1)
    return Run(core)


class Simulation:
    """The closed loop tick by tick: .step(n), .time and .plan_time [s], .readings (what the
    controller read), .commands (joint targets [rad]), .zmp, .plan(), .push(body, force, duration),
    .summary.

    .model and .data are a mujoco.MjModel (a copy of the simulated model, made once) and a
    mujoco.MjData mirrored from the simulation after every .step() (its state and kinematics; call
    .sync(full=True) for forces, contacts and sensors), so that mujoco.Renderer and mujoco.viewer
    work on them. Forces a viewer writes into data.xfrc_applied
    reach the simulated robot at the next step.
    """

    def __init__(self, scenario, **options):
        """`options`: those of simulate() (log_every default 0 here: no log)."""
        import mujoco

        self._core = _run(scenario, **{"log_every": 0, **options})
        self.model = mujoco.MjModel._from_model_ptr(self._core.copy_model())
        self.data = mujoco.MjData(self.model)
        self.sync(full=True)

    def step(self, n=1):
        """n control ticks (1 ms each); False once the run has ended (a fall, or its end)."""
        return self._core.step_mirrored(int(n), self.model._address, self.data._address, False)

    def sync(self, full=False):
        """Copies the simulation's state into .data (qpos, qvel, act, ctrl, time) and computes its
        kinematics (mj_kinematics, mj_comPos, mj_camlight: what mujoco.Renderer and mujoco.viewer
        draw from, 4 us); full=True runs mj_forward instead (forces, contacts, sensors: 70 us on the
        elastic robot). .step() does the former itself; forces in data.xfrc_applied go the other
        way, into the simulation, at every step."""
        self._core.step_mirrored(0, self.model._address, self.data._address, bool(full))

    def push(self, body, force, duration):
        """A push on `body` of `force` (3 numbers [N], the scenario's frame) for `duration` [s]."""
        self._core.push(body, np.asarray(force, dtype=float), float(duration))

    time = property(lambda self: self._core.time, doc="simulation time [s]")
    plan_time = property(lambda self: self._core.plan_time, doc="the controller's plan time [s]")
    ended = property(lambda self: self._core.ended)
    readings = property(lambda self: self._core.readings, doc="the controller's last readings")
    commands = property(lambda self: self._core.commands, doc="the last joint targets [rad]")
    zmp = property(lambda self: self._core.zmp, doc="the last tick's ZMP [m]: 'planned' (x, y, z), 'measured' "
                   "from the contact forces and 'desired' by the stabiliser (x, y; measured NaN without load)")

    def plan(self):
        """A copy of the plan in force (a Plan; it changes when the WPG replans online, and then holds
        only the recent past: it begins at .start_time [s], the start of the step before the one
        under way at the last replan)."""
        return self._core.plan()

    @property
    def summary(self):
        """The run's metrics so far (the names of `wpg sim --summary`)."""
        return {k: _value(v) for k, v in self._core.summary.items()}


def load_sweep(directory):
    """A sweep's results.csv (`wpg sweep`) as a dict of columns: numbers as float arrays, the
    rest as lists of text."""
    path = os.path.join(os.fspath(directory), "results.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError("%s: cannot read: %s" % (path, e.strerror)) from None
    table = {}
    for name in (rows[0].keys() if rows else []):
        column = [r[name] for r in rows]
        try:
            table[name] = np.array([float(v) if v not in ("", "-") else np.nan for v in column])
        except ValueError:
            table[name] = column
    return table
