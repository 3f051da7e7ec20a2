#!/usr/bin/env python3
"""Derives the shipped scenarios' `expect:` bounds from closed-loop runs by one rule, and writes them.

usage: derive_bounds.py WPG [--keys KEY,...] [--seeds N] [--jobs N] [--only NAME,...] [--write]

Runs `WPG sim SCENARIO --collocation quintic|cubic --seed S --summary FILE` for every scenario in
scenarios/ (or --only), both modes, sensor-noise seeds 1..N (default 8), and derives each bound per
mode over its runs (issue 29):
  max_*: 1.3 x the largest value measured, but no tighter than mean + 4 standard deviations;
  min_*: the smallest value divided by 1.3.
Rounded outwards, to 0.1 mm or deg and 0.001 rad. Prints a Markdown table (per mode: measured
range, mean, standard deviation, the bound now in the file and the derived one); with --write,
replaces each file's `expect:` section by a `quintic:` and a `cubic:` block of the derived bounds
(all keys: every bound is derived, none is edited by hand). Run it after an intended change of
behaviour, never to make a failing change pass. Exit 1 if a run fell (nothing is written then),
2 for bad arguments.
"""
import argparse
import concurrent.futures
import math
import os
import re
import statistics
import sys
import tempfile

from scenario_table import ROOT, fell, run

# expect: key -> (the summary's column, how to get the value from a summary row, "max" or "min")
METRICS = {
    "max_torso_error_deg": lambda r: max(float(r["max_roll[deg]"]), float(r["max_pitch[deg]"])),
    "max_landing_error_mm": lambda r: float(r["landing_step[mm]"]),
    "max_zmp_tracking_rms_mm": lambda r: float(r["zmp_rms_walking[mm]"]),
    "min_knee_reserve_rad": lambda r: float(r["knee_reserve[rad]"]),
    "min_ankle_reserve_rad": lambda r: float(r["ankle_reserve[rad]"]),
}


def derive(key, values):
    """The bound for `key` from its measured values (the rule above), rounded outwards."""
    step = 0.001 if key.endswith("_rad") else 0.1
    if key.startswith("max_"):
        spread = statistics.stdev(values) if len(values) > 1 else 0.0
        bound = max(1.3 * max(values), statistics.mean(values) + 4.0 * spread)
        return round(math.ceil(bound / step - 1e-9) * step, 3)
    return round(math.floor(min(values) / 1.3 / step + 1e-9) * step, 3)


MODES = ("quintic", "cubic")
COMMENTS = {
    "max_torso_error_deg": "|roll| and |pitch| of the IMU vs the plan",
    "max_landing_error_mm": "a landed foot vs the step as planned, from the other sole",
    "max_zmp_tracking_rms_mm": "measured (F/T) vs planned ZMP, each in its support's frame, while walking",
    "min_knee_reserve_rad": "knee flexion distance to its limits",
    "min_ankle_reserve_rad": "ankle flexion distance to its limits",
}


def current(path, key, mode):
    """The bound in the file for `mode`: its block's, else the section's one for both modes."""
    with open(path) as f:
        text = f.read()
    section = re.search(r"^expect:.*?(?=^\S|\Z)", text, re.M | re.S)
    if not section:
        return None
    block = re.search(rf"^  {mode}:.*?(?=^  \S|\Z)", section.group(0), re.M | re.S)
    m = re.search(rf"^\s+{key}:\s*([-0-9.eE+]+)", block.group(0) if block else section.group(0), re.M)
    return float(m.group(1)) if m else None


def expect_section(bounds, seeds, stops):
    """The `expect:` section: a block per mode, each key with its comment; max_stops (a requirement
    of the scenario, not a measurement) kept as the file has it."""
    lines = [f"expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-{seeds}"]
    for mode in MODES:
        lines.append(f"  {mode}:")
        for key, value in bounds[mode].items():
            lines.append(f"    {key}: {value:g}".ljust(34) + f"# {COMMENTS[key]}")
        if stops[mode] is not None:
            lines.append(f"    max_stops: {stops[mode]:g}".ljust(34) + "# expected: the walk stops at a blocked foot")
    return "\n".join(lines) + "\n"


def write(path, bounds, seeds):
    stops = {m: current(path, "max_stops", m) for m in MODES}
    with open(path) as f:
        text = f.read()
    section = expect_section(bounds, seeds, stops)
    text, n = re.subn(r"^expect:.*?(?=^\S|\Z)", lambda m: section, text, flags=re.M | re.S)
    if n == 0:
        text = text.rstrip("\n") + "\n" + section
    with open(path + ".partial", "w") as f:
        f.write(text)
    os.replace(path + ".partial", path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("wpg")
    parser.add_argument("--keys", default=",".join(METRICS), help="comma list of expect: keys (default: all)")
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--only", help="comma list of scenario names (default: every file in scenarios/)")
    parser.add_argument("--write", action="store_true", help="write the derived bounds into the files")
    a = parser.parse_args()
    keys = a.keys.split(",")
    if a.write and set(keys) != set(METRICS):
        parser.error("--write derives every bound: no --keys with it")
    if any(k not in METRICS for k in keys):
        parser.error(f"--keys: unknown key(s) {', '.join(k for k in keys if k not in METRICS)}")
    if a.seeds < 1:
        parser.error("--seeds must be at least 1")
    directory = os.path.join(ROOT, "scenarios")
    names = a.only.split(",") if a.only else sorted(f[:-5] for f in os.listdir(directory) if f.endswith(".yaml"))
    paths = {n: os.path.join(directory, n + ".yaml") for n in names}
    missing = [n for n, p in paths.items() if not os.path.isfile(p)]
    if missing:
        parser.error(f"--only: no scenario {', '.join(missing)} in {directory}")
    runs = [(n, m, s) for n in names for m in ("quintic", "cubic") for s in range(1, a.seeds + 1)]
    with tempfile.TemporaryDirectory() as out, concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        jobs = {k: pool.submit(run, a.wpg, paths[k[0]], k[1], "elastic", out, seed=k[2]) for k in runs}
        results = {k: j.result() for k, j in jobs.items()}
    falls = [k for k, r in results.items() if fell(r)]
    for n, m, s in falls:
        print(f"{n} ({m}, seed {s}) FELL at {float(results[(n, m, s)]['fall_time[s]']):.2f} s", file=sys.stderr)
    print(f"| scenario | mode | bound | measured (seeds 1-{a.seeds}) | mean ± sd | in the file | derived |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for n in names:
        bounds = {m: {} for m in MODES}
        for key in keys:
            for m in MODES:
                values = [METRICS[key](results[(n, m, s)]) for s in range(1, a.seeds + 1)]
                bounds[m][key] = derive(key, values)
                sd = statistics.stdev(values) if len(values) > 1 else 0.0
                print(f"| {n} | {m} | {key} | {min(values):.3g}–{max(values):.3g} | {statistics.mean(values):.3g} ± "
                      f"{sd:.2g} | {current(paths[n], key, m)} | {bounds[m][key]:g} |")
        if a.write and not falls:
            write(paths[n], bounds, a.seeds)
    return 1 if falls else 0


if __name__ == "__main__":
    sys.exit(main())
