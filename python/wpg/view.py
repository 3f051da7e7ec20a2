"""wpg-view: a scenario's closed loop live in MuJoCo's viewer (also `python -m wpg.view`).

    wpg-view scenarios/platform_12_5cm.yaml [--speed 0.5] [--joints rigid] [--sensors ideal]

The run goes at `--speed` times real time; space pauses and resumes, the right arrow steps one
control tick (1 ms) while paused. The scene shows the plan's footholds and ZMP path and the ZMP
now (planned green, measured red, desired white). A mouse perturbation (double-click a body, Ctrl + right drag) pushes
the simulated robot: the viewer writes its force into data.xfrc_applied, which reaches the
simulation at the next tick. Closing the window ends the run. Exit code 2 for bad input.
"""
import argparse
import sys
import threading
import time

import numpy as np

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


KEY_SPACE, KEY_RIGHT = 32, 262  # GLFW's key codes, as MuJoCo's viewer passes them to key_callback


class Controls:
    """The keys: space pauses and resumes, the right arrow steps one tick while paused."""

    def __init__(self):
        self.paused, self.single_steps = False, 0

    def key(self, keycode):
        if keycode == KEY_SPACE:
            self.paused = not self.paused
        elif keycode == KEY_RIGHT and self.paused:
            self.single_steps += 1


class Overlay:
    """The plan drawn into the viewer's user scene: footholds (discs, left blue, right orange), the
    planned ZMP path (a line), and every frame the ZMP now: planned (green), measured from the
    contact forces (red) and the stabiliser's desired one (white)."""

    RGBA = {"left": (0.2, 0.4, 1.0, 0.6), "right": (1.0, 0.5, 0.1, 0.6), "path": (0.1, 0.8, 0.2, 1.0),
            "planned": (0.1, 0.8, 0.2, 1.0), "measured": (1.0, 0.1, 0.1, 1.0), "desired": (1.0, 1.0, 1.0, 1.0)}

    def __init__(self, scene):
        self.scene, self.fixed, self.plan_replans = scene, 0, None

    def draw_plan(self, plan):
        import mujoco

        arrays = plan.arrays(0.02)
        self.scene.ngeom = 0
        for position, side in wpg.footholds(arrays):
            self._geom(mujoco.mjtGeom.mjGEOM_CYLINDER, [0.05, 0.05, 0.002], position + [0, 0, 0.002], side)
        zmp = arrays["zmp"]
        for a, b in zip(zmp[:-1], zmp[1:]):
            if self.scene.ngeom < self.scene.maxgeom - 3:
                geom = self._geom(mujoco.mjtGeom.mjGEOM_LINE, [0, 0, 0], [0, 0, 0], "path")
                mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_LINE, 3.0, a + [0, 0, 0.003], b + [0, 0, 0.003])
        self.fixed = self.scene.ngeom

    def draw_now(self, zmp):
        import mujoco

        self.scene.ngeom = self.fixed
        z = zmp["planned"][2] + 0.005
        for name, radius in (("planned", 0.015), ("measured", 0.015), ("desired", 0.008)):
            if np.all(np.isfinite(zmp[name][:2])):
                self._geom(mujoco.mjtGeom.mjGEOM_SPHERE, [radius, 0, 0], [zmp[name][0], zmp[name][1], z], name)

    def update(self, sim):
        replans = sim.summary.get("replans")
        if replans != self.plan_replans:
            self.draw_plan(sim.plan())
            self.plan_replans = replans
        self.draw_now(sim.zmp)

    def _geom(self, kind, size, position, colour):
        """The scene's next geom, every field set (mjv_initGeom: the scene's memory holds old geoms)."""
        import mujoco

        geom = self.scene.geoms[self.scene.ngeom]
        self.scene.ngeom += 1
        mujoco.mjv_initGeom(geom, kind, np.asarray(size, float), np.asarray(position, float), np.eye(3).ravel(),
                            np.asarray(self.RGBA[colour], np.float32))
        return geom


def loop(viewer, sim, speed, period, controls, on_frame):
    """Steps `sim` at `speed` times real time and draws the overlay until the run ends, the window
    closes or on_frame returns False."""
    overlay = Overlay(viewer.user_scn)
    clock = time.monotonic()  # the wall-clock time of simulated tick 0 at `speed`, moved on by pauses
    ticks = 0
    while viewer.is_running() and not sim.ended:
        if on_frame is not None and on_frame(viewer, sim) is False:
            break
        if controls.paused:
            n, controls.single_steps = controls.single_steps, 0
            clock = time.monotonic() - ticks * period / speed
        else:
            n = max(1, min(int((time.monotonic() - clock) * speed / period) - ticks, 50))
        with viewer.lock():
            if n:
                sim.step(n)
            overlay.update(sim)
        ticks += n
        viewer.sync()
        ahead = (ticks * period / speed) - (time.monotonic() - clock)
        time.sleep(ahead if ahead > 0 else (0.01 if controls.paused else 0))


def run(a, on_frame=None, controls=None):
    """Opens the viewer on the run; returns the run's summary when the run ends, the window closes
    or `on_frame(viewer, simulation)`, called before every frame, returns False. `controls` (a
    Controls) receives the viewer's keys; tests press keys through it."""
    import mujoco.viewer

    sim = wpg.Simulation(wpg.load_scenario(a.scenario), collocation=a.collocation, joints=a.joints,
                         sensors=a.sensors, until=a.until)
    controls = controls or Controls()
    period = 0.001  # one control tick [s]
    before = set(threading.enumerate())
    viewer = mujoco.viewer.launch_passive(sim.model, sim.data, key_callback=controls.key)
    ui_threads = set(threading.enumerate()) - before
    try:
        loop(viewer, sim, a.speed, period, controls, on_frame)
    finally:
        # The viewer's thread reads the overlay (viewer.user_scn) until it ends: close it and wait for
        # it, so that the scene is not freed under it.
        with viewer.lock():
            viewer.user_scn.ngeom = 0
        viewer.close()
        for thread in ui_threads:
            thread.join(timeout=10.0)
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
