#!/usr/bin/env python3
"""How the torso error of the closed loop responds to the joint stiffness, cubic against quintic.

Runs `wpg compare` on a scenario (default: the platform) with the compliant robot (--joints
elastic, LOLA's sensors) for each scale of the elastic joints' stiffness (a wpg-model-error file
with joint_stiffness_scale; 1 is models/lola/lola_elastic.xml as generated), and once with the
rigid robot. Writes OUT_DIR/<scenario>_stiffness.csv and OUT_DIR/<scenario>_stiffness.png (max
torso error stepping up and down against the knee stiffness, read from the model).

usage: stiffness.py WPG OUT_DIR [SCENARIO] [--scales 0.33,0.5,...]

WPG is the wpg command (e.g. tools/wpg). Exit code 2 for bad arguments or a run that did not
produce its numbers; the outputs are written under temporary names and renamed at the end.
"""
import csv
import os
import re
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def knee_stiffness(root):
    """The knee spring's stiffness at scale 1 [N m/rad], read from the compliant model."""
    path = os.path.join(root, "models", "lola", "lola_elastic.xml")
    try:
        text = open(path).read()
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    m = re.search(r'name="left_knee_spring"[^>]*stiffness="([0-9.eE+-]+)"', text)
    if not m:
        fail(f"{path}: no stiffness on the hinge left_knee_spring")
    return float(m.group(1))

DEFAULT_SCALES = (0.33, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
ROWS = ("up", "down")  # the columns max_up[deg], max_down[deg] of `wpg compare --csv`


def fail(message):
    print("stiffness.py: " + message, file=sys.stderr)
    sys.exit(2)


def compare(wpg, scenario, extra):
    """The cubic and quintic max torso errors [deg] stepping up and down, and whether each fell,
    from the rows of `wpg compare --csv`."""
    with tempfile.TemporaryDirectory() as scratch:
        table = os.path.join(scratch, "compare.csv")
        run = subprocess.run([wpg, "compare", scenario, "--methods", "cubic,quintic", "--seeds", "1", "--csv", table] + extra,
                             capture_output=True, text=True)
        if run.returncode not in (0, 1, 6) or not os.path.exists(table):  # walked, fell, with violations
            fail(f"wpg compare {' '.join(extra)} failed ({run.returncode}): {run.stderr.strip()}")
        with open(table, newline="") as f:
            rows = {row["method"]: row for row in csv.DictReader(f)}
    if set(rows) != {"cubic", "quintic"}:
        fail(f"wpg compare {' '.join(extra)}: rows {sorted(rows)}, expected cubic and quintic")
    modes = ("cubic", "quintic")
    values = {"fell": {mode: rows[mode]["fell"] == "yes" for mode in modes}}
    if run.returncode == 1 and not any(values["fell"].values()):
        fail(f"wpg compare {' '.join(extra)}: exit 1 but no run says it fell")
    for key in ROWS:
        values[key] = tuple(float(rows[mode][f"max_{key}[deg]"]) for mode in modes)
    return values


def main(argv):
    args, scales = [], DEFAULT_SCALES
    i = 0
    while i < len(argv):
        if argv[i] == "--scales":
            if i + 1 >= len(argv):
                fail("--scales: missing value")
            try:
                scales = tuple(float(s) for s in argv[i + 1].split(","))
            except ValueError:
                fail(f"--scales: expected comma-separated numbers, got '{argv[i + 1]}'")
            if not scales or any(not s > 0 for s in scales):
                fail("--scales: expected scales > 0")
            i += 2
        else:
            args.append(argv[i])
            i += 1
    if len(args) not in (2, 3):
        fail("usage: stiffness.py WPG OUT_DIR [SCENARIO] [--scales 0.33,0.5,...]")
    wpg, out = args[0], args[1]
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    scenario = args[2] if len(args) == 3 else os.path.join(root, "scenarios", "platform_12_5cm.yaml")
    if not os.path.isdir(out):
        fail(f"{out}: not a directory")
    stiffness = knee_stiffness(root)

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scale in scales:
            error = os.path.join(tmp, f"stiffness_{scale:g}.yaml")
            with open(error, "w") as f:
                f.write(f"format: wpg-model-error 1\njoint_stiffness_scale: {scale:g}\n")
            v = compare(wpg, scenario, ["--model-error", error])
            rows.append({"joints": "elastic", "scale": scale, "stiffness": scale * stiffness, **v})
            fell = [m for m, f in v["fell"].items() if f]
            print(f"scale {scale:g}: up {v['up']}, down {v['down']}" + (f" ({', '.join(fell)} fell)" if fell else ""))
    rigid = compare(wpg, scenario, ["--joints", "rigid"])
    rows.append({"joints": "rigid", "scale": float("inf"), "stiffness": float("inf"), **rigid})
    print(f"rigid: up {rigid['up']}, down {rigid['down']}")

    stem = os.path.splitext(os.path.basename(scenario))[0]
    csv_path = os.path.join(out, stem + "_stiffness.csv")
    png_path = os.path.join(out, stem + "_stiffness.png")
    with open(csv_path + ".partial", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["joints", "stiffness_scale", "knee_stiffness[N m/rad]", "up_cubic[deg]", "up_quintic[deg]",
                    "down_cubic[deg]", "down_quintic[deg]", "fell_cubic", "fell_quintic"])
        for r in rows:
            w.writerow([r["joints"], r["scale"], r["stiffness"], r["up"][0], r["up"][1], r["down"][0], r["down"][1],
                        int(r["fell"]["cubic"]), int(r["fell"]["quintic"])])

    elastic = [r for r in rows if r["joints"] == "elastic"]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True, sharey=True)
    for ax, key, title in ((axes[0], "up", "stepping up"), (axes[1], "down", "stepping down")):
        for mode, colour, index in (("cubic", "#d62728", 0), ("quintic", "#1f77b4", 1)):
            label = "cubic (old)" if index == 0 else "quintic (new)"
            walked = [r for r in elastic if not r["fell"][mode]]
            ax.plot([r["stiffness"] for r in walked], [r[key][index] for r in walked], "o-", color=colour, label=label)
            fell = [r for r in elastic if r["fell"][mode]]
            if key == "up" and fell:  # until the fall; stepping down is never reached
                ax.plot([r["stiffness"] for r in fell], [r[key][index] for r in fell], "x", color=colour, markersize=9,
                        label=f"{mode}: fell (error until then)")
            ax.axhline(rigid[key][index], color=colour, linestyle=":", label=f"{mode}, rigid joints (servo 1e4)")
        ax.set_xscale("log")
        ax.set_xlabel("knee stiffness [N m/rad] (every spring scaled alike)")
        ax.set_title(f"max torso error {title}")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("max |roll|, |pitch| error [deg]")
    axes[0].legend(fontsize=8)
    fig.suptitle(os.path.basename(scenario) + ": closed loop, LOLA's sensors, series-elastic legs")
    fig.tight_layout()
    fig.savefig(png_path + ".partial.png", dpi=100)
    os.replace(csv_path + ".partial", csv_path)
    os.replace(png_path + ".partial.png", png_path)
    print(f"wrote {csv_path} and {png_path}")


if __name__ == "__main__":
    main(sys.argv[1:])
