"""Step the closed loop tick by tick from Python and push the robot: a sideways shove on the torso
in single support, the stabiliser's answer in the torso roll and the ZMP, and a picture of the
moment with mujoco.Renderer when a GL context can be made (MUJOCO_GL, e.g. egl or osmesa).

    python examples/step_and_push.py [--force 80] [--picture push.png]
"""
import argparse

import numpy as np

import wpg


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="scenarios/flat_10_steps.yaml")
    p.add_argument("--force", type=float, default=80.0, help="sideways push on the torso [N] for 0.1 s")
    p.add_argument("--picture", help="render the robot 0.2 s after the push into this PNG")
    a = p.parse_args(argv)
    sim = wpg.Simulation(wpg.load_scenario(a.scenario), sensors="ideal")
    while sim.plan_time < 2.0:  # into the first steps' single support
        sim.step(10)
    sim.push("torso", [0.0, a.force, 0.0], 0.1)
    offset = []
    while sim.plan_time < 3.0 and not sim.ended:
        sim.step(1)
        zmp = sim.zmp
        offset.append(float(np.linalg.norm(zmp["measured"] - zmp["planned"][:2])))
        if a.picture and abs(sim.plan_time - 2.2) < 5e-4:
            save_picture(sim, a.picture)
    print("push %.0f N for 0.1 s at t = 2.0 s: largest torso roll %.2f deg, measured ZMP up to %.1f mm off the "
          "plan, %s" % (a.force, sim.summary["max_roll[deg]"], 1000 * np.nanmax(offset),
                        "FELL" if sim.summary["fell"] else "walks on"))
    return sim


def save_picture(sim, path):
    import mujoco
    from PIL import Image

    with mujoco.Renderer(sim.model, 480, 640) as renderer:
        camera = mujoco.MjvCamera()
        camera.lookat[:] = sim.data.subtree_com[0]
        camera.distance, camera.azimuth, camera.elevation = 3.0, 150.0, -15.0
        renderer.update_scene(sim.data, camera)
        Image.fromarray(renderer.render()).save(path)


if __name__ == "__main__":
    main()
