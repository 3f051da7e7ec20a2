#!/usr/bin/env python3
"""The plots of a sweep (wpg sweep): DIR/survival.png, the share of runs that did not fall over
the first numeric axis, and, with two numeric axes or more, DIR/fall_map.png over the first two;
one curve or panel per collocation mode, side by side.

usage: plots.py DIR MODE_AXIS|- AXIS [AXIS ...]   (the axes in the order of results.csv)
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out, mode_axis, axes = sys.argv[1], sys.argv[2], sys.argv[3:]
    with open(os.path.join(out, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] in ("ok", "violated", "fell")]
    if not rows or not axes:
        return
    modes = sorted({r[mode_axis] for r in rows}) if mode_axis != "-" else ["all"]
    mode_of = (lambda r: r[mode_axis]) if mode_axis != "-" else (lambda r: "all")
    first = axes[0]

    share = defaultdict(lambda: defaultdict(lambda: [0, 0]))  # mode -> value -> [survived, runs]
    for r in rows:
        cell = share[mode_of(r)][float(r[first])]
        cell[0] += r["status"] != "fell"  # survived: no fall
        cell[1] += 1
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for mode in modes:
        values = sorted(share[mode])
        ax.plot(values, [share[mode][v][0] / share[mode][v][1] for v in values], "o-", label=mode)
    ax.set_xlabel(first)
    ax.set_ylabel("share of runs without a fall")
    ax.set_ylim(-0.05, 1.05)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "survival.png"), dpi=120)

    if len(axes) >= 2:
        second = axes[1]
        fig, panels = plt.subplots(1, len(modes), figsize=(4.5 * len(modes), 3.8), squeeze=False)
        for ax, mode in zip(panels[0], modes):
            mine = [r for r in rows if mode_of(r) == mode]
            for status, marker, colour in (("ok", "o", "tab:green"), ("violated", "^", "tab:orange"),
                                           ("fell", "x", "tab:red")):
                pts = [(float(r[first]), float(r[second])) for r in mine if r["status"] == status]
                if pts:
                    label = {"ok": "walked", "violated": "walked with violations", "fell": "fell"}[status]
                    ax.scatter(*zip(*pts), marker=marker, c=colour, label=label)
            ax.set_title(mode)
            ax.set_xlabel(first)
            ax.set_ylabel(second)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "fall_map.png"), dpi=120)


if __name__ == "__main__":
    main()
