#!/usr/bin/env python3
"""The paper's question as one command (issue 31, item 3): is the new method more stable, and where?

Runs every study sweep (sweeps/paper_*.yaml: paper-old against paper-new over one condition at a
time around the platform or on flat ground, and one map over two), each on all cores or as a Slurm
job array (`wpg sweep`), then `wpg study` on each (paired differences per cell, t intervals at the
level that agrees with Holm's test over the cells, Holm-adjusted p-values), and draws:
  OUT/<sweep>.png  the difference of the largest torso error (stepping up, down, over the walk) with
                   its band at Holm's level over the axis, a cell marked where the methods cannot be
                   told apart;
  OUT/map.png      the two-axis map: helps / hurts / cannot be told apart, per cell;
  OUT/<sweep>.md   the table of results.md: per cell the survival, and per metric new - old with
                   its interval at Holm's level and the verdict.
Prints the run count and the wall time. Usage:
  paper_study.py WPG OUT [--slurm] [--jobs N] [--only NAME,...] [--sweeps DIR]
"""
import argparse
import csv
import glob
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TORSO = (("max_up[deg]", "stepping up"), ("max_down[deg]", "stepping down"), ("max_torso[deg]", "over the walk"))


def fail(message):
    print("paper_study.py: " + message, file=sys.stderr)
    sys.exit(2)


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode not in (0, 1, 6):
        fail(f"{' '.join(command)} failed ({done.returncode}): {done.stderr.strip() or done.stdout[-400:]}")
    return done.stdout


def cells(path):
    """The rows of `wpg study --csv`, by metric: [(cell, row), ...] in the file's order."""
    out = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            out.setdefault(row["metric"], []).append(row)
    return out


def axis_value(cell):
    """'actuator_ticks=4' -> ('actuator_ticks', 4.0); several axes -> dict."""
    parts = dict(p.split("=", 1) for p in cell.split(", "))
    return {k: float(v) for k, v in parts.items()}


COLUMNS = TORSO + (("knee_reserve[rad]", "knee"), ("ankle_reserve[rad]", "ankle"), ("arm_momentum[Nms]", "arms L_z"))


def write_table(rows, out_md):
    """A markdown table per cell: the survival, and per metric new - old [the interval at Holm's
    level] and the verdict (helps, hurts, or "≈": cannot be told apart); "—" without two pairs."""
    cells = [r["cell"] for r in rows.get("walked", []) if r["method"] == r["baseline"]]
    lines = ["| cell | walked old / new | " + " | ".join(label for _, label in COLUMNS) + " |",
             "| --- " * (len(COLUMNS) + 2) + "|"]
    for cell in cells:
        walked = ", ".join(r["verdict"] for r in rows["walked"] if r["cell"] == cell)
        violated = [r["verdict"].split("/")[0] for r in rows.get("with_violations", []) if r["cell"] == cell]
        if any(v != "0" for v in violated):
            walked += " (with violations: " + ", ".join(violated) + ")"
        entries = []
        for column, _ in COLUMNS:
            r = next((x for x in rows.get(column, []) if x["cell"] == cell), None)
            if r is None or int(r["pairs"]) < 2:
                entries.append("—")
                continue
            d, lo, hi = (float(r[k]) for k in ("difference", "low_holm", "high_holm"))
            verdict = "≈" if r["verdict"] == "cannot be told apart" else r["verdict"]
            entries.append(f"{d:+.2g} [{lo:+.2g}, {hi:+.2g}] {verdict}")
        lines.append(f"| {cell} | {walked} | " + " | ".join(entries) + " |")
    with open(out_md, "w") as f:
        f.write("\n".join(lines) + "\n")


def plot_axis(rows, out_png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4), sharex=True)
    for ax, (column, label) in zip(axes, TORSO):
        data = [r for r in rows.get(column, []) if r["pairs"] not in ("", "0", "1")]
        if not data:
            ax.set_visible(False)
            continue
        name = list(axis_value(data[0]["cell"]))[0]
        x = [axis_value(r["cell"])[name] for r in data]
        d, lo, hi = ([float(r[k]) for r in data] for k in ("difference", "low_holm", "high_holm"))
        ax.fill_between(x, lo, hi, alpha=0.3, label="interval at Holm's level")
        ax.plot(x, d, "o-", label="new - old")
        for xi, di, r in zip(x, d, data):
            if r["verdict"] == "cannot be told apart":
                ax.plot([xi], [di], "o", color="grey")
        ax.axhline(0.0, color="black", linewidth=0.8)
        ax.set_title(f"torso error {label}")
        ax.set_xlabel(name)
        ax.set_ylabel("paper-new - paper-old [deg]")
    axes[0].legend(fontsize=8)
    fig.suptitle(title + " (grey: cannot be told apart after Holm)")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def plot_map(rows, out_png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    data = rows.get("max_torso[deg]", [])
    if not data:
        return
    names = list(axis_value(data[0]["cell"]))
    xs = sorted({axis_value(r["cell"])[names[0]] for r in data})
    ys = sorted({axis_value(r["cell"])[names[1]] for r in data})
    colour = {"helps": "tab:green", "hurts": "tab:red", "cannot be told apart": "lightgrey"}
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for r in data:
        v = axis_value(r["cell"])
        i, j = xs.index(v[names[0]]), ys.index(v[names[1]])
        ax.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1, color=colour[r["verdict"]]))
        ax.text(i, j, f"{float(r['difference']):+.2f}", ha="center", va="center", fontsize=9)
    ax.set_xlim(-0.5, len(xs) - 0.5)
    ax.set_ylim(-0.5, len(ys) - 0.5)
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    ax.set_title(title + "\nlargest torso error, new - old [deg]: green helps, red hurts, grey neither")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("wpg")
    p.add_argument("out")
    p.add_argument("--slurm", action="store_true", help="each sweep as a Slurm job array (wpg sweep --slurm)")
    p.add_argument("--jobs", type=int, default=0, help="runs at a time (default: all cores)")
    p.add_argument("--only", default="", help="comma list of sweep names (default: every sweeps/paper_*.yaml)")
    p.add_argument("--sweeps", default=os.path.join(ROOT, "sweeps"), help="where the paper_*.yaml are (default: sweeps/)")
    a = p.parse_args(argv)
    sweeps = sorted(glob.glob(os.path.join(a.sweeps, "paper_*.yaml")))
    if not sweeps:
        fail(f"{a.sweeps}: no paper_*.yaml sweep")
    if a.only:
        wanted = set(a.only.split(","))
        sweeps = [s for s in sweeps if os.path.splitext(os.path.basename(s))[0] in wanted]
        if len(sweeps) != len(wanted):
            fail(f"--only {a.only}: not every name is a paper_*.yaml in {a.sweeps}")
    os.makedirs(a.out, exist_ok=True)
    start, total = time.time(), 0
    names = [os.path.splitext(os.path.basename(s))[0] for s in sweeps]
    if a.slurm:  # every sweep as a job array at once, then wait for them and collect
        jobs = []
        for sweep, name in zip(sweeps, names):
            text = run([a.wpg, "sweep", sweep, "--out", os.path.join(a.out, name), "--slurm"])
            jobs.append(text.split(", job ")[1].split(";")[0])
        while any(run(["squeue", "-h", "-j", job]).strip() for job in jobs):
            time.sleep(10)
    for sweep, name in zip(sweeps, names):
        directory = os.path.join(a.out, name)
        command = [a.wpg, "sweep", "--collect", directory] if a.slurm else [a.wpg, "sweep", sweep, "--out", directory]
        if a.jobs > 0 and not a.slurm:
            command += ["--jobs", str(a.jobs)]
        text = run(command)
        runs = [line for line in text.splitlines() if line.startswith("results ")]
        total += int(runs[0].split("(")[1].split()[0]) if runs else 0
        table = os.path.join(a.out, name + ".csv")
        run([a.wpg, "study", directory, "--csv", table])
        rows = cells(table)
        write_table(rows, os.path.join(a.out, name + ".md"))
        first = rows.get("max_torso[deg]", [{}])[0].get("cell", "")
        if first.count("=") >= 2:
            plot_map(rows, os.path.join(a.out, "map.png"), name)
        else:
            plot_axis(rows, os.path.join(a.out, name + ".png"), name)
        print(f"study             {name}: {directory}, {table}")
    print(f"study             {len(sweeps)} sweeps, {total} closed-loop runs, {time.time() - start:.0f} s wall")


if __name__ == "__main__":
    main(sys.argv[1:])
