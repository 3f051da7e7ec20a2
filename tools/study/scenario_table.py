#!/usr/bin/env python3
"""Every shipped scenario closed loop in both collocation modes: the scenario table of docs/results.md.

usage: scenario_table.py WPG [--joints elastic|rigid] [--jobs N] [--only NAME,...]

Runs `WPG sim SCENARIO --collocation quintic|cubic --joints J --summary FILE` for every file in
scenarios/ (LOLA's sensors, the shipped controller) and prints one Markdown row per scenario:
the largest torso error, the drift-free ZMP tracking RMS and landing error, the drift per step (quintic / cubic), the
knee and ankle reserves (quintic), the CoM estimation RMS (quintic / cubic) and its maximum
(quintic). A run that falls is marked FELL with its time. Exit 1 if any run fell, 2 for bad
arguments (an unknown scenario in --only among them).
"""
import argparse
import concurrent.futures
import csv
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(wpg, scenario, mode, joints, out, seed=None):
    """The summary row of `WPG sim` (the sensors file's seed, or `seed`)."""
    summary = os.path.join(out, f"{os.path.basename(scenario)}_{mode}_{seed}.csv")
    command = [wpg, "sim", scenario, "--collocation", mode, "--joints", joints, "--summary", summary]
    done = subprocess.run(command + (["--seed", str(seed)] if seed is not None else []), capture_output=True, text=True)
    if done.returncode not in (0, 1, 6):  # walked, fell, walked with violations
        sys.exit(f"{scenario} ({mode}): wpg exited {done.returncode}: {done.stderr.strip()}")
    with open(summary, newline="") as f:
        return next(csv.DictReader(f))


def fell(r):
    return r["fell"] == "yes"


def row(name, q, c):
    def both(key, digits=1):
        return " / ".join(f"FELL {float(r['fall_time[s]']):.1f} s" if fell(r) else f"{float(r[key]):.{digits}f}"
                          for r in (q, c))
    for r in (q, c):
        r["torso"] = max(float(r["max_roll[deg]"]), float(r["max_pitch[deg]"]))
    return (f"| {name} | {both('torso', digits=2)} | {both('zmp_rms_walking[mm]')} | {both('landing_step[mm]')} | "
            f"{both('drift_per_step[mm]', digits=2)} | "
            f"{float(q['knee_reserve[rad]']):.2f} / {float(q['ankle_reserve[rad]']):.3f} | "
            f"{both('com_estimation_rms[mm]')} ({float(q['com_estimation_max[mm]']):.1f}) |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("wpg")
    parser.add_argument("--joints", choices=("elastic", "rigid"), default="elastic")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--only", help="comma list of scenario names (default: every file in scenarios/)")
    a = parser.parse_args()
    directory = os.path.join(ROOT, "scenarios")
    scenarios = sorted(os.path.join(directory, f) for f in os.listdir(directory) if f.endswith(".yaml"))
    if a.only:
        names = a.only.split(",")
        unknown = [n for n in names if os.path.join(directory, n + ".yaml") not in scenarios]
        if unknown:
            parser.error(f"--only: no scenario {', '.join(unknown)} in {directory}")
        scenarios = [os.path.join(directory, n + ".yaml") for n in names]
    with tempfile.TemporaryDirectory() as out, concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        jobs = {(s, m): pool.submit(run, a.wpg, s, m, a.joints, out) for s in scenarios for m in ("quintic", "cubic")}
        results = {k: j.result() for k, j in jobs.items()}
    print("| scenario | max torso error [deg] | ZMP RMS while walking, support frame [mm] | landing vs the step [mm] | drift per step [mm] "
          "| knee / ankle reserve [rad] (quintic) | CoM estimation RMS [mm] (max, quintic) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for s in scenarios:
        print(row(os.path.basename(s)[:-5], results[(s, "quintic")], results[(s, "cubic")]))
    return 1 if any(fell(r) for r in results.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
