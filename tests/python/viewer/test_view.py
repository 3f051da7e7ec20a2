"""wpg-view under a virtual X display (xvfb-run, tests/CMakeLists.txt): the viewer opens on a run,
a screenshot shows the robot (it differs from the same view of the empty scene), a perturbation set
the way the mouse sets it pushes the simulated robot, and the viewer exits on request."""
import os
import struct
import subprocess
import time

import mujoco
import mujoco.viewer
import numpy as np

import wpg
import wpg.view

ROOT = os.environ["WPG_SOURCE_DIR"]


def screenshot():
    """The X display's root window (xwd) as an (H, W) array of 32-bit pixels."""
    raw = subprocess.run(["xwd", "-root", "-silent", "-display", os.environ["DISPLAY"]], capture_output=True,
                         check=True).stdout
    header = struct.unpack(">25I", raw[:100])
    size, width, height, bpp, stride, ncolors = header[0], header[4], header[5], header[11], header[12], header[19]
    pixels = np.frombuffer(raw[size + 12 * ncolors:size + 12 * ncolors + height * stride], dtype=np.uint8)
    return pixels.reshape(height, stride)[:, :width * bpp // 8].reshape(height, width, bpp // 8)


def shot_of(model, data, frames=20):
    with mujoco.viewer.launch_passive(model, data) as v:
        v.cam.lookat[:] = [0.0, 0.0, 0.8]
        v.cam.distance, v.cam.azimuth, v.cam.elevation = 3.0, 90.0, -10.0
        for _ in range(frames):
            v.sync()
            time.sleep(0.05)
        image = screenshot()
    time.sleep(0.5)
    return image


def test_a_screenshot_shows_the_robot():
    sim = wpg.Simulation(wpg.load_scenario(os.path.join(ROOT, "scenarios", "flat_10_steps.yaml")))
    robot = shot_of(sim.model, sim.data)
    empty = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><light pos="0 0 5" dir="0 0 -1" directional="true"/>'
        '<geom type="plane" size="0 0 0.05"/></worldbody></mujoco>')
    nothing = shot_of(empty, mujoco.MjData(empty))
    differing = np.mean(np.any(robot != nothing, axis=2))
    assert differing > 0.02, "the robot covers %.1f %% of the screen" % (100 * differing)


def test_a_perturbation_pushes_the_robot_and_the_viewer_exits_on_request():
    args = wpg.view.arguments([os.path.join(ROOT, "scenarios", "flat_10_steps.yaml"), "--speed", "4",
                               "--sensors", "ideal"])
    seen = {"frames": 0, "forces": 0.0}

    def frame(viewer, sim):
        seen["frames"] += 1
        torso = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        if 2.0 < sim.plan_time < 2.3:  # in single support: pull the torso sideways as Ctrl + right drag does
            viewer.perturb.select = torso  # what mjv_initPerturb sets when the mouse picks the torso
            viewer.perturb.localmass = sim.model.body_subtreemass[torso]
            viewer.perturb.scale = 1.0
            viewer.perturb.active = int(mujoco.mjtPertBit.mjPERT_TRANSLATE)
            viewer.perturb.localpos[:] = 0.0
            viewer.perturb.refpos[:] = sim.data.xipos[torso] + np.array([0.0, 0.6, 0.0])
            seen["forces"] = max(seen["forces"], float(np.abs(sim.data.xfrc_applied[torso, :3]).max()))
        else:
            viewer.perturb.active = 0
        return sim.plan_time < 4.0  # then exit on request

    pushed = wpg.view.run(args, on_frame=frame)
    assert seen["frames"] > 10 and seen["forces"] > 1.0, seen
    calm = wpg.simulate(wpg.load_scenario(os.path.join(ROOT, "scenarios", "flat_10_steps.yaml")), sensors="ideal",
                        until=4.0, log_every=0)
    assert pushed["max_roll[deg]"] > 1.5 * calm.summary["max_roll[deg]"], (pushed["max_roll[deg]"],
                                                                          calm.summary["max_roll[deg]"])


def test_the_plan_is_drawn_space_pauses_the_arrow_steps_and_closing_ends_the_run():
    scenario = wpg.load_scenario(os.path.join(ROOT, "scenarios", "flat_10_steps.yaml"))
    args = wpg.view.arguments([scenario.source, "--speed", "2", "--sensors", "ideal"])
    controls = wpg.view.Controls()
    seen = {"paused_at": None, "times": [], "geoms": 0}

    def frame(viewer, sim):
        seen["geoms"] = max(seen["geoms"], viewer.user_scn.ngeom)
        if seen["paused_at"] is None and sim.plan_time > 1.0:
            controls.key(wpg.view.KEY_SPACE)  # what GLFW passes for the space bar
            seen["paused_at"] = sim.plan_time
        elif seen["paused_at"] is not None:
            seen["times"].append(sim.plan_time)
            if len(seen["times"]) == 20:  # twenty frames paused: three steps with the right arrow
                for _ in range(3):
                    controls.key(wpg.view.KEY_RIGHT)
        if len(seen["times"]) == 40:
            viewer.close()  # what closing the window does: the run ends cleanly, its summary returned
        return True

    summary = wpg.view.run(args, on_frame=frame, controls=controls)
    assert not summary["fell"] and len(seen["times"]) == 40
    times = np.array(seen["times"])
    # The first frame after the key may still show the ticks stepped before it; then it stands.
    assert np.ptp(times[1:20]) == 0.0, times[:20]
    assert abs(times[-1] - times[19] - 0.003) < 1e-9, (times[19], times[-1])
    # Footholds: a disc per contact phase of each foot (the two start feet and the scenario's
    # steps), the ZMP path a segment per 20 ms of the plan, the ZMP now up to three spheres.
    plan = wpg.plan(scenario)
    discs = 2 + scenario.steps
    segments = int(plan.end_time / 0.02 + 1e-9)
    assert discs + segments <= seen["geoms"] <= discs + segments + 3, (seen["geoms"], discs, segments)
