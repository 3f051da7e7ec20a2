#!/usr/bin/env python3
"""Compares the platform's whole plan between two builds of wpg_planner_bench (tools/bench --against).

Each round runs BM_PlanWalkingPattern/cubic:0 once in every build, in turn, pinned to core 1 (the
machine drifts between minutes, so the builds share every minute). Prints per build the medians
over the rounds of each stage's time (the pipeline's own StageTimes, us) and the median, smallest
and largest ratio of the builds' totals, round by round.
"""
import argparse
import json
import statistics
import subprocess
import sys

STAGES = ["s1_us", "s2_us", "s3_1_us", "s3_2_us", "s4_1_us", "s4_2_us", "s5_us", "sum_us"]
HEADER = ["1", "2", "3.1", "3.2", "4.1", "4.2", "5", "total"]


def run_once(program):
    """The stage counters of one run of the benchmark [us]."""
    out = subprocess.run(
        ["taskset", "-c", "1", program, "--realtime-malloc", "--benchmark_filter=^BM_PlanWalkingPattern/cubic:0$",
         "--benchmark_min_time=1", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    if len(runs) != 1:
        sys.exit(f"compare_builds: {program} ran {len(runs)} BM_PlanWalkingPattern/cubic:0 benchmarks, not 1")
    return [runs[0][name] for name in STAGES]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=10)
    parser.add_argument("builds", nargs=2, metavar="NAME=PROGRAM")
    args = parser.parse_args()
    if args.rounds < 1:
        sys.exit("compare_builds: --rounds must be at least 1")
    builds = [b.split("=", 1) for b in args.builds]
    times = {name: [] for name, _ in builds}
    for _ in range(args.rounds):
        for name, program in builds:
            times[name].append(run_once(program))
    width = max(len(name) for name, _ in builds)
    print(f"{'median [us]':<{width}}  " + "  ".join(f"{h:>6}" for h in HEADER))
    for name, _ in builds:
        medians = [statistics.median(r[i] for r in times[name]) for i in range(len(STAGES))]
        print(f"{name:<{width}}  " + "  ".join(f"{m:6.1f}" for m in medians))
    (base, _), (new, _) = builds
    ratios = [n[-1] / b[-1] for b, n in zip(times[base], times[new])]
    print(f"total, {new} / {base} over {args.rounds} rounds: median {statistics.median(ratios):.3f}, "
          f"smallest {min(ratios):.3f}, largest {max(ratios):.3f}")


if __name__ == "__main__":
    main()
