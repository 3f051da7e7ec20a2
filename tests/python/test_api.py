"""The Python API against the CLI it shares its core with: the same plans, runs, logs and errors."""
import csv
import math
import os
import re

import mujoco
import numpy as np
import pytest

import wpg
from conftest import ROOT, scenario


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_plan_arrays_equal_the_cli_csv(cli, tmp_path):
    """plan(...).arrays(0.01) holds the trajectories `wpg plan --csv` writes (9 digits there)."""
    assert cli("plan", scenario("platform_12_5cm"), "--collocation", "cubic", "--csv", tmp_path / "p.csv").returncode == 0
    header, rows = read_csv(tmp_path / "p.csv")
    column = lambda name: np.array([float(r[header.index(name)]) for r in rows])
    arrays = wpg.plan(wpg.load_scenario(scenario("platform_12_5cm")), collocation="cubic").arrays(0.01)
    assert arrays["com"].shape == (len(rows), 3) and arrays["t"].shape == (len(rows),)
    for key, prefix in (("com", "com_"), ("rmt", "rmt_"), ("left_foot", "left_"), ("right_foot", "right_")):
        for k, axis in enumerate("xyz"):
            np.testing.assert_allclose(arrays[key][:, k], column(prefix + axis + "[m]"), rtol=1e-8, atol=1e-9)
    np.testing.assert_allclose(arrays["zmp"][:, :2], np.c_[column("zmp_x[m]"), column("zmp_y[m]")], atol=1e-9)
    ds = np.array([r[header.index("phase")] == "DS" for r in rows], dtype=float)
    np.testing.assert_array_equal(arrays["phase"], ds)


def test_plan_diagnostics_and_timings_are_wpg_plans(cli, tmp_path):
    assert cli("plan", scenario("platform_12_5cm"), "--summary", tmp_path / "s.csv").returncode == 0
    header, rows = read_csv(tmp_path / "s.csv")
    p = wpg.plan(wpg.load_scenario(scenario("platform_12_5cm")))
    for name, text in zip(header, rows[0]):
        if name != "plan_time[ms]":
            assert p.diagnostics[name] == pytest.approx(float(text), rel=1e-5), name
    assert p.diagnostics["model_zmp_max[mm]"] <= 25.0  # the plan is consistent with its model
    times = p.stage_times
    assert times["total"] == pytest.approx(sum(v for k, v in times.items() if k != "total"), rel=1e-9)
    sample = p.sample(1.0)
    np.testing.assert_allclose(sample["com"], p.arrays(0.5)["com"][2], atol=1e-12)


def test_simulate_gives_wpg_sims_summary_and_log(cli, tmp_path):
    """The same names and values as `wpg sim --summary`, and the log of `wpg sim --log` (7 digits)."""
    until = 1.5
    done = cli("sim", scenario("push_recovery"), "--until", until, "--summary", tmp_path / "s.csv", "--log",
               tmp_path / "l.csv")
    assert done.returncode == 0, done.stderr
    header, rows = read_csv(tmp_path / "s.csv")
    run = wpg.simulate(wpg.load_scenario(scenario("push_recovery")), until=until)
    assert list(run.summary) == header
    for name, text in zip(header, rows[0]):
        if name != "real_time_factor":
            expected = {"yes": True, "no": False, "-": None}.get(text, text)
            value = run.summary[name]
            assert (value == float(expected)) if isinstance(value, float) else (value == expected), name
    assert not run.fell
    log_header, log_rows = read_csv(tmp_path / "l.csv")
    assert run.log["t"].shape == (len(log_rows),)
    values = np.array(log_rows, dtype=float)
    np.testing.assert_allclose(run.log["com"], values[:, [log_header.index("com_" + a + "[m]") for a in "xyz"]],
                               rtol=1e-6, atol=1e-9)
    assert run.log_units["com"] == "m" and run.log["torso_pitch"].shape == run.log["t"].shape
    assert [e["what"].split(",")[0] for e in run.events][:1] == ["push on torso"]


def test_landings_hold_the_drift_and_the_steps_as_made():
    """Run.landings: one entry per foot planned down, in order, its offset the drift of the summary."""
    run = wpg.simulate(wpg.load_scenario(scenario("flat_10_steps")), log_every=0)
    landings = run.landings
    assert landings["offset"].shape == (10, 2) and landings["time"].shape == (10,)
    assert landings["side"] == ["right", "left"] * 5  # the scenario's steps
    assert np.all(np.diff(landings["time"]) > 0.7)  # s: 0.8 s steps
    assert run.summary["drift[mm]"] == pytest.approx(1e3 * np.linalg.norm(landings["offset"][-1]), rel=1e-5)
    assert run.summary["landing_step[mm]"] == pytest.approx(1e3 * landings["step_error"].max(), rel=1e-5)
    assert run.summary["landing[mm]"] == pytest.approx(1e3 * np.linalg.norm(landings["offset"], axis=1).max(), rel=1e-5)
    k = np.arange(1, 11)
    slope = np.polyfit(k, landings["offset"], 1)[0]  # [m per step], x and y
    assert run.summary["drift_per_step[mm]"] == pytest.approx(1e3 * np.linalg.norm(slope), rel=1e-4)
    assert np.all(landings["zmp_rms_support"][1:] > 0)
    assert landings["yaw_offset"].shape == (10,)  # rad: a straight walk lands each foot within 2 degrees
    assert np.all(np.abs(landings["yaw_offset"]) < np.radians(2.0)) and np.any(landings["yaw_offset"] != 0.0)


def test_the_verdict_is_wpg_sims_with_the_modes_bounds():
    """Run.summary's verdict and violations: the scenario's expect: bounds of the run's mode judge it
    (Scenario.expect per mode), as `wpg sim` does."""
    flat = wpg.load_scenario(scenario("flat_10_steps"))
    assert set(flat.expect) == {"quintic", "cubic"} and "max_torso_error_deg" in flat.expect["cubic"]
    walked = wpg.simulate(flat, log_every=0, until=3.0)
    assert walked.summary["verdict"] == "walked" and walked.summary["violations"] == 0
    text = open(scenario("flat_10_steps")).read()
    tight = re.sub(r"(  cubic:\n    max_torso_error_deg:) [0-9.]+", r"\1 0.01", text)
    assert tight != text
    path = os.path.join(os.environ.get("TMPDIR", "/tmp"), "wpg_tight_%d.yaml" % os.getpid())
    with open(path, "w") as f:
        f.write(tight)
    try:
        s = wpg.load_scenario(path)
        assert s.expect["cubic"]["max_torso_error_deg"] == 0.01 and s.expect["quintic"]["max_torso_error_deg"] > 0.01
        cubic = wpg.simulate(s, collocation="cubic", log_every=0, until=3.0)
        quintic = wpg.simulate(s, collocation="quintic", log_every=0, until=3.0)
    finally:
        os.remove(path)
    assert cubic.summary["verdict"] == "violated" and cubic.summary["violations"] == 1
    assert quintic.summary["verdict"] == "walked"


def test_runs_are_deterministic():
    s = wpg.load_scenario(scenario("flat_10_steps"))
    a, b = (wpg.simulate(s, until=1.0, log_every=10) for _ in range(2))
    assert {k: v for k, v in a.summary.items() if k != "real_time_factor"} == \
           {k: v for k, v in b.summary.items() if k != "real_time_factor"}
    np.testing.assert_array_equal(a.log["com"], b.log["com"])


def test_bad_input_raises_input_error_naming_file_and_field(tmp_path):
    text = open(scenario("flat_10_steps")).read().replace("duration: 0.8", "duration: soon", 1)
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(wpg.InputError, match=r"bad\.yaml:\d+:\d+: steps\[0\]\.duration"):
        wpg.load_scenario(bad)
    assert issubclass(wpg.InputError, ValueError)
    with pytest.raises(wpg.InputError, match=r"<dict>.*step_height"):
        wpg.load_scenario({"format": "wpg-scenario 1", "name": "x"})
    with pytest.raises(wpg.InputError, match="nowhere.yaml: cannot read"):
        wpg.load_scenario(tmp_path / "nowhere.yaml")
    s = wpg.load_scenario(scenario("flat_10_steps"))
    with pytest.raises(wpg.InputError, match="collocation: expected quintic or cubic, got 'linear'"):
        wpg.plan(s, collocation="linear")
    with pytest.raises(wpg.InputError, match="joints: expected elastic or rigid"):
        wpg.simulate(s, joints="soft")


def test_a_scenario_from_a_dict_plans_as_the_file_does():
    d = {"format": "wpg-scenario 1", "name": "two", "step_height": 0.03, "final_double_support": 1.0,
         "start": {"left": {"x": 0.0, "y": 0.1}, "right": {"x": 0.0, "y": -0.1}},
         "steps": [{"side": "right", "x": 0.3, "y": -0.1, "duration": 0.8},
                   {"side": "left", "x": 0.3, "y": 0.1, "duration": 0.8}]}
    s = wpg.load_scenario(d)
    assert s.name == "two" and s.steps == 2 and s.source == "<dict>"
    assert wpg.plan(s).end_time == pytest.approx(0.3 + 1.6 + 1.0, abs=1e-9)


def test_the_simulation_steps_pushes_and_mirrors_mujoco():
    s = wpg.load_scenario(scenario("flat_10_steps"))
    calm, pushed = wpg.Simulation(s, sensors="ideal"), wpg.Simulation(s, sensors="ideal")
    assert isinstance(calm.model, mujoco.MjModel) and isinstance(calm.data, mujoco.MjData)
    for sim in (calm, pushed):
        sim.step(2000)  # 1.5 s of settling, then into the first step's single support
    pushed.push("torso", [0.0, 80.0, 0.0], 0.1)  # 8 N s sideways
    for sim in (calm, pushed):
        assert sim.step(700)
    assert pushed.summary["max_roll[deg]"] > 1.5 * calm.summary["max_roll[deg]"]
    torso = mujoco.mj_name2id(calm.model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    assert not np.allclose(calm.data.xpos[torso], pushed.data.xpos[torso], atol=1e-3), "the mirror follows"
    assert calm.readings["q"].shape == (calm.model.nu,) and calm.commands.shape == (calm.model.nu,)
    # A force written into data.xfrc_applied (as MuJoCo's viewer does with the mouse) reaches the robot.
    viewer = wpg.Simulation(s, sensors="ideal")
    viewer.step(2000)
    viewer.data.xfrc_applied[torso, :3] = [0.0, 80.0, 0.0]
    viewer.step(100)
    viewer.data.xfrc_applied[:] = 0.0
    viewer.step(600)
    assert viewer.summary["max_roll[deg]"] > 1.5 * calm.summary["max_roll[deg]"]


def test_load_sweep_reads_results_csv(tmp_path):
    (tmp_path / "results.csv").write_text("run,mode,status,fell,max_pitch[deg]\n0,cubic,ok,no,1.5\n1,quintic,fell,yes,-\n")
    table = wpg.load_sweep(tmp_path)
    np.testing.assert_array_equal(table["run"], [0.0, 1.0])
    assert table["mode"] == ["cubic", "quintic"] and math.isnan(table["max_pitch[deg]"][1])
    with pytest.raises(wpg.InputError, match="results.csv: cannot read"):
        wpg.load_sweep(tmp_path / "none")


def test_the_package_pins_are_the_projects():
    """pyproject.toml's pins are those of tools/python-requirements.txt, the project's one place."""
    pins = dict(re.findall(r"^([A-Za-z0-9_.-]+)==([0-9][^ #\n]*)", open(os.path.join(ROOT, "tools", "python-requirements.txt")).read(), re.M))
    pyproject = open(os.path.join(ROOT, "pyproject.toml")).read()
    for name, version in re.findall(r'"([A-Za-z0-9_.-]+)==([^"]+)"', pyproject):
        assert pins.get(name) == version, name
    assert wpg._wpg.mujoco_version == int(mujoco.mj_version())


def test_the_seed_is_the_clis(cli, tmp_path):
    """seed= is `wpg sim --seed`: the same numbers for the same seed, others for another."""
    s = wpg.load_scenario(scenario("flat_10_steps"))
    done = cli("sim", scenario("flat_10_steps"), "--until", 0.5, "--seed", 3, "--summary", tmp_path / "s.csv")
    assert done.returncode == 0, done.stderr
    header, rows = read_csv(tmp_path / "s.csv")
    three, four = (wpg.simulate(s, until=0.5, log_every=0, seed=k) for k in (3, 4))
    assert three.summary["zmp_rms[mm]"] == float(rows[0][header.index("zmp_rms[mm]")])
    assert four.summary["zmp_rms[mm]"] != three.summary["zmp_rms[mm]"]
    for bad in (-1, 1.5, "2", True):
        with pytest.raises(wpg.InputError, match="seed: expected a whole number >= 0"):
            wpg.simulate(s, until=0.1, seed=bad)


def test_the_simulation_gives_the_zmp_now_and_the_plan_in_force():
    s = wpg.load_scenario(scenario("flat_10_steps"))
    sim = wpg.Simulation(s, sensors="ideal")
    sim.step(1800)  # 0.3 s into the plan: double support, the ZMP moving to the first stance foot
    planned = wpg.plan(s).sample(sim.plan_time)["zmp"]
    np.testing.assert_allclose(sim.zmp["planned"], planned, atol=1e-12)
    # Measured from the contact forces: within the stabiliser's reach of the plan (5 cm), not NaN.
    assert np.linalg.norm(sim.zmp["measured"] - planned[:2]) < 0.05, sim.zmp
    assert np.linalg.norm(sim.zmp["desired"] - planned[:2]) < 0.05, sim.zmp
    assert sim.plan().end_time == pytest.approx(wpg.plan(s).end_time, abs=1e-12)
    assert sim.plan().start_time == 0.0  # planned once: the whole walk


def test_the_online_plan_in_force_starts_with_the_recent_past():
    """With replanning the plan in force holds only the recent past: its arrays begin at start_time."""
    sim = wpg.Simulation(wpg.load_scenario(scenario("command_walk")), sensors="ideal")
    sim.step(1500 + 6000)  # settling, then 6 s of walking
    plan = sim.plan()
    assert 3.0 < plan.start_time < sim.plan_time, plan.start_time  # s: the step before the one under way
    t = plan.arrays(0.01)["t"]
    assert t[0] >= plan.start_time and t[0] - plan.start_time < 0.01
    np.testing.assert_allclose(plan.sample(sim.plan_time)["zmp"], sim.zmp["planned"], atol=1e-12)


def test_plan_violations_are_wpg_plans(cli):
    """Plan.violations lists what `wpg plan` reports before it exits 6; none for a shipped scenario."""
    platform = wpg.load_scenario(scenario("platform_12_5cm"))
    assert wpg.plan(platform).violations == []
    broken = wpg.plan(platform, zmp_ends="as-planned").violations  # the paper's Stage 4: inconsistent ends
    done = cli("plan", scenario("platform_12_5cm"), "--zmp-ends", "as-planned")
    assert done.returncode == 6 and broken
    for v in broken:
        step = "steps[%d]" % v["step"] if v["step"] >= 0 else "the final double support"
        assert "%s, t = %.3f s: %s" % (step, v["time"], v["what"]) in done.stderr
    walk = os.path.join(os.path.dirname(scenario("x")), "..", "tests", "property", "fixed", "random_walk_81.yaml")
    with pytest.raises(wpg.InputError, match=r"steps\[1\], t = [0-9.]+ s: the legs cannot reach the footholds"):
        wpg.plan(wpg.load_scenario(walk))
