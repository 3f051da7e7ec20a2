"""The examples (examples/) run as a user runs them, and their results hold what they claim; the
notebook examples/plan_fig8.ipynb executes without error on a Jupyter kernel (nbclient)."""
import ast
import os
import subprocess
import sys

# Mesa's surfaceless EGL (tools/debian-packages.txt) for mujoco.Renderer: MuJoCo reads it when it
# is first imported, so it is set before anything imports it.
os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import wpg  # noqa: E402

ROOT = os.environ.get("WPG_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
EXAMPLES = os.path.join(ROOT, "examples")
sys.path.insert(0, EXAMPLES)

import compare_modes  # noqa: E402
import load_sweep  # noqa: E402
import plan_fig8  # noqa: E402
import step_and_push  # noqa: E402


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 10000


def test_plan_fig8_draws_the_figure_and_quintic_smooths_the_jerk(tmp_path, capsys):
    plans = plan_fig8.main(["--out", str(tmp_path / "fig8.png")])
    assert is_png(tmp_path / "fig8.png")
    jumps = {mode: plan.diagnostics["lateral_jerk_jump[m/s3]"] for mode, plan in plans.items()}
    assert jumps["cubic"] > 1.0 and jumps["quintic"] < 0.1 * jumps["cubic"], jumps
    assert "largest jump of the lateral CoM jerk" in capsys.readouterr().out


def test_compare_modes_pairs_seeds_and_gives_a_verdict(capsys):
    runs, verdicts = compare_modes.main(["--seeds", "2"])
    assert sorted(runs) == [("cubic", 1), ("cubic", 2), ("quintic", 1), ("quintic", 2)]
    assert not any(run.fell for run in runs.values())
    # Paired: another seed is other noise, in each mode.
    assert runs["quintic", 1].summary["zmp_rms[mm]"] != runs["quintic", 2].summary["zmp_rms[mm]"]
    assert set(verdicts.values()) <= {"cannot be told apart", "quintic lower", "quintic higher"}
    assert capsys.readouterr().out.count("quintic - cubic") == len(compare_modes.METRICS)


def test_step_and_push_tilts_the_robot_and_renders_it(tmp_path):
    calm = step_and_push.main(["--force", "0"]).summary["max_roll[deg]"]
    pushed = step_and_push.main(["--force", "80", "--picture", str(tmp_path / "push.png")])
    assert not pushed.summary["fell"] and pushed.summary["max_roll[deg]"] > 1.5 * calm, calm
    from PIL import Image

    picture = np.asarray(Image.open(tmp_path / "push.png"))
    assert picture.shape == (480, 640, 3) and picture.std() > 10.0, "the picture shows something"


def test_load_sweep_plots_a_sweep_made_by_the_cli(tmp_path):
    sweep = tmp_path / "small.yaml"
    sweep.write_text("format: wpg-sweep 1\nname: small\nscenario: %s\nsensors: ideal\nuntil: 0.8\naxes:\n"
                     "  - {name: mode, collocation: [cubic, quintic]}\n"
                     "  - {name: push_y, file: scenario, path: \"disturbances.pushes[0].force[1]\", values: [0, 40]}\n"
                     % os.path.join(ROOT, "sweeps", "base", "push_flat.yaml"))
    wpg_cli = os.environ.get("WPG_CLI", os.path.join(ROOT, "build", "tools", "cli", "wpg"))
    done = subprocess.run([wpg_cli, "sweep", str(sweep), "--out", str(tmp_path / "out"), "--jobs", "2"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    table = load_sweep.main([str(tmp_path / "out"), "--axis", "push_y", "--out", str(tmp_path / "sweep.png")])
    assert sorted(zip(table["mode"], table["push_y"])) == [("cubic", 0), ("cubic", 40), ("quintic", 0),
                                                           ("quintic", 40)]
    assert is_png(tmp_path / "sweep.png")
    with pytest.raises(SystemExit):
        load_sweep.main([str(tmp_path / "out"), "--axis", "nothing"])


def test_the_notebook_executes():
    import nbclient
    import nbformat

    notebook = nbformat.read(os.path.join(EXAMPLES, "plan_fig8.ipynb"), as_version=4)
    nbclient.NotebookClient(notebook, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": EXAMPLES}}).execute()
    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    assert any("image/png" in o.get("data", {}) for o in outputs), "the figure is shown"
    jumps = ast.literal_eval(outputs[-1]["data"]["text/plain"])  # the last cell's jerk jumps [m/s^3]
    assert jumps["quintic"] < 0.1 * jumps["cubic"], jumps
