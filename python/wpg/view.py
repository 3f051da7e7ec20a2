"""wpg-view: a scenario's closed loop live in MuJoCo's viewer (also `python -m wpg.view`).

    wpg-view scenarios/platform_12_5cm.yaml [--speed 0.5] [--joints rigid] [--sensors ideal]

The run goes at `--speed` times real time; space pauses and resumes, the right arrow steps while
paused (MuJoCo's viewer keys). A mouse perturbation (double-click a body, Ctrl + right drag) pushes
the simulated robot: the viewer writes its force into data.xfrc_applied, which reaches the
simulation at the next tick. Closing the window ends the run. Exit code 2 for bad input.
"""
import argparse
import sys
import time

import wpg


def arguments(argv):
    p = argparse.ArgumentParser(prog="wpg-view", description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", help="the scenario file (docs/scenarios.md)")
    p.add_argument("--speed", type=float, default=1.0, help="times real time (default 1)")
    p.add_argument("--collocation", choices=("quintic", "cubic"), help="Stage 4's (default: the scenario's)")
    p.add_argument("--joints", choices=("elastic", "rigid"), default="elastic", help="the simulated robot")
    p.add_argument("--sensors", default="lola", help="lola (default), ideal or a wpg-sensors file")
    p.add_argument("--until", type=float, help="stop at this plan time [s]")
    a = p.parse_args(argv)
    if not a.speed > 0:
        p.error("--speed: expected a number > 0")
    return a


def run(a, on_frame=None):
    """Opens the viewer on the run; returns the run's summary when the run ends, the window closes
    or `on_frame(viewer, simulation)`, called before every frame, returns False (for tests)."""
    import mujoco.viewer

    sim = wpg.Simulation(wpg.load_scenario(a.scenario), collocation=a.collocation, joints=a.joints,
                         sensors=a.sensors, until=a.until)
    period = 0.001  # one control tick [s]
    with mujoco.viewer.launch_passive(sim.model, sim.data) as viewer:
        start, ticks = time.monotonic(), 0
        while viewer.is_running() and not sim.ended:
            if on_frame is not None and on_frame(viewer, sim) is False:
                break
            behind = (time.monotonic() - start) * a.speed / period - ticks
            n = max(1, min(int(behind), 50))
            with viewer.lock():
                sim.step(n)
            ticks += n
            viewer.sync()
            ahead = (ticks * period / a.speed) - (time.monotonic() - start)
            if ahead > 0:
                time.sleep(ahead)
    return sim.summary


def main(argv=None):
    a = arguments(sys.argv[1:] if argv is None else argv)
    try:
        summary = run(a)
    except wpg.InputError as e:
        print("wpg-view: %s" % e, file=sys.stderr)
        return 2
    print("wpg-view: %s, %s" % ("FELL" if summary["fell"] else "no fall", ", ".join(
        "%s %s" % (k, summary[k]) for k in ("max_roll[deg]", "max_pitch[deg]", "zmp_rms[mm]"))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
