"""The Python package's cost (issue 26), measured as tools/bench --python runs it, pinned to one core:

1. wpg.simulate against `wpg sim` on the same scenario and options: wall-clock time of a whole run
   (the scenario loaded, the model compiled, the run, the summary), interleaved, median of the
   repetitions; target: the ratio <= 1.05.
2. Stepping from Python: Simulation.step(1) tick by tick (mirroring into MjData and its
   kinematics included) against the same ticks stepped in C++ 100 at a time; the difference per
   tick; target: <= 20 us.

    python tests/bench/python_bench.py [--scenario S] [--repetitions 7] [--check]

--check exits 1 when a target is missed. Both programs must be Release builds.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import wpg

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def run_cli(cli, scenario, out):
    start = time.perf_counter()
    subprocess.run([cli, "sim", scenario, "--summary", out], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def run_python(scenario):
    start = time.perf_counter()
    wpg.simulate(wpg.load_scenario(scenario), log_every=0)
    return time.perf_counter() - start


def stepping_overhead(scenario, ticks, block=100):
    """[s] per tick: Simulation.step(1) tick by tick minus the same ticks in one C++ call each
    `block` ticks, from one state, the two alternating block by block (the machine's drift cancels)."""
    s = wpg.load_scenario(scenario)
    by_tick, in_one = wpg.Simulation(s), wpg.Simulation(s)
    for sim in (by_tick, in_one):
        sim.step(1600)  # settled, into the walk
    python = cpp = 0.0
    for _ in range(ticks // block):
        start = time.perf_counter()
        for _ in range(block):
            by_tick.step(1)
        python += time.perf_counter() - start
        start = time.perf_counter()
        in_one._core.step(block)
        cpp += time.perf_counter() - start
    assert by_tick.time == in_one.time
    n = block * (ticks // block)
    return (python - cpp) / n, python / n, cpp / n


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "flat_10_steps.yaml"))
    p.add_argument("--cli", default=os.environ.get("WPG_CLI", os.path.join(ROOT, "build", "tools", "cli", "wpg")))
    p.add_argument("--repetitions", type=int, default=7)
    p.add_argument("--ticks", type=int, default=3000)
    p.add_argument("--check", action="store_true")
    a = p.parse_args(argv)
    print("affinity: cores %s; MuJoCo %s" % (sorted(os.sched_getaffinity(0)), wpg._wpg.mujoco_version))
    cli, python = [], []
    with tempfile.TemporaryDirectory() as scratch:
        for _ in range(a.repetitions):
            cli.append(run_cli(a.cli, a.scenario, os.path.join(scratch, "summary.csv")))
            python.append(run_python(a.scenario))
    ratio = statistics.median(python) / statistics.median(cli)
    print("whole run of %s: wpg sim median %.3f s, wpg.simulate median %.3f s, ratio %.3f (target <= 1.05)"
          % (os.path.basename(a.scenario), statistics.median(cli), statistics.median(python), ratio))
    overheads = [stepping_overhead(a.scenario, a.ticks) for _ in range(a.repetitions)]
    extra = statistics.median(o[0] for o in overheads)
    print("one tick: from Python %.1f us, in C++ %.1f us; Python's extra median %.1f us (target <= 20 us)"
          % (1e6 * statistics.median(o[1] for o in overheads), 1e6 * statistics.median(o[2] for o in overheads),
             1e6 * extra))
    missed = ratio > 1.05 or extra > 20e-6
    return 1 if a.check and missed else 0


if __name__ == "__main__":
    sys.exit(main())
