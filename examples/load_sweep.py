"""Load a sweep's results (`wpg sweep SWEEP --out DIR`) and plot a metric against an axis, one line
per collocation mode.

    wpg sweep sweeps/lateral_push.yaml --out pushes
    python examples/load_sweep.py pushes --axis push_y_N --metric "max_roll[deg]" [--out sweep.png]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import wpg  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("directory", help="the sweep's output directory (holds results.csv)")
    p.add_argument("--axis", required=True, help="the column on the x axis")
    p.add_argument("--metric", default="max_roll[deg]")
    p.add_argument("--out", default="sweep.png")
    a = p.parse_args(argv)
    table = wpg.load_sweep(a.directory)
    for column in (a.axis, a.metric, "mode"):
        if column not in table:
            p.error("%s/results.csv has no column %s (it has %s)" % (a.directory, column, ", ".join(table)))
    fig, ax = plt.subplots(figsize=(6, 4))
    for mode in sorted(set(table["mode"])):
        rows = np.array([m == mode for m in table["mode"]])
        order = np.argsort(table[a.axis][rows])
        ax.plot(table[a.axis][rows][order], table[a.metric][rows][order], "o-", label=mode)
        print("%-8s %s" % (mode, ", ".join("%g: %.3f" % xy for xy in zip(table[a.axis][rows][order],
                                                                        table[a.metric][rows][order]))))
    ax.set(xlabel=a.axis, ylabel=a.metric)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print("wrote", a.out)
    return table


if __name__ == "__main__":
    main()
