"""Simulate a scenario in both collocation modes over several sensor-noise seeds and compare the
largest torso-rotation errors stepping up and down (the paper's Fig. 10 question).

    python examples/compare_modes.py [--scenario scenarios/platform_12_5cm.yaml] [--seeds 4]

The seeds are paired: seed k gives both modes the same sensor noise, so the difference of a pair
is the modes' difference alone. The mean difference is printed with its standard deviation over
the pairs; where the interval mean +- 2 standard errors contains zero, the modes cannot be told
apart on this scenario.
"""
import argparse
import math

import numpy as np

import wpg

METRICS = ("max_up[deg]", "max_down[deg]", "zmp_rms[mm]")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="scenarios/platform_12_5cm.yaml")
    p.add_argument("--seeds", type=int, default=4, help="paired seeds 1..N (default 4)")
    p.add_argument("--until", type=float, help="stop at this plan time [s]")
    a = p.parse_args(argv)
    scenario = wpg.load_scenario(a.scenario)
    runs = {(mode, seed): wpg.simulate(scenario, collocation=mode, seed=seed, until=a.until, log_every=0)
            for mode in ("cubic", "quintic") for seed in range(1, a.seeds + 1)}
    for (mode, seed), run in runs.items():
        print("%-8s seed %d: %s%s" % (mode, seed, ", ".join("%s %.3f" % (m, run.summary[m]) for m in METRICS),
                                      ", FELL" if run.fell else ""))
    verdicts = {}
    for m in METRICS:
        d = np.array([runs["quintic", k].summary[m] - runs["cubic", k].summary[m] for k in range(1, a.seeds + 1)])
        spread = float(np.std(d, ddof=1)) if len(d) > 1 else math.nan
        half = 2.0 * spread / math.sqrt(len(d))
        verdicts[m] = "cannot be told apart" if not abs(d.mean()) > half else (
            "quintic lower" if d.mean() < 0 else "quintic higher")
        print("quintic - cubic, %-14s %+.3f +- %.3f (sd over %d pairs): %s" % (m, d.mean(), spread, len(d), verdicts[m]))
    return runs, verdicts


if __name__ == "__main__":
    main()
