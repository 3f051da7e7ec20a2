"""The paper's Fig. 8 from Python: the planned ZMP, RMT and CoM paths over the footholds (top), and
the lateral CoM acceleration of cubic (C2) against quintic (C4) spline collocation (below).

    python examples/plan_fig8.py [--scenario scenarios/platform_12_5cm.yaml] [--out fig8.png]

Prints each mode's largest jump of the lateral CoM jerk at a spline breakpoint (the plan's
diagnostic lateral_jerk_jump[m/s3]): cubic collocation's jerk jumps at its knots, quintic's stays
continuous there. The notebook plan_fig8.ipynb goes through the
same steps.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import wpg  # noqa: E402

SOLE = (0.276, 0.16)  # LOLA's sole, length and width [m] (models/lola/robot.yaml)


def plan_both(scenario):
    """Both modes' plans of `scenario`: {"cubic": Plan, "quintic": Plan}."""
    return {mode: wpg.plan(scenario, collocation=mode) for mode in ("cubic", "quintic")}


def draw(plans, dt=0.001):
    """Fig. 8: the quintic plan's paths over its footholds (drawn without their yaw), and the lateral
    CoM acceleration of both modes, sampled every dt [s]."""
    modes = {mode: plan.arrays(dt) for mode, plan in plans.items()}
    new = modes["quintic"]
    fig, (paths, lateral) = plt.subplots(2, 1, figsize=(11, 7))
    for position, side in wpg.footholds(new):
        paths.add_patch(plt.Rectangle((position[0] - SOLE[0] / 2, position[1] - SOLE[1] / 2), *SOLE, fill=False,
                                      color="tab:blue" if side == "left" else "tab:orange"))
    for name, style in (("zmp", "g-"), ("rmt", "k--"), ("com", "r-")):
        paths.plot(new[name][:, 0], new[name][:, 1], style, label=name.upper())
    paths.set(xlabel="x [m]", ylabel="y [m]", title="planned paths (quintic)", aspect="equal")
    paths.legend()
    for mode, arrays in modes.items():
        lateral.plot(arrays["t"], arrays["com_acceleration"][:, 1], label=mode)
    lateral.set(xlabel="t [s]", ylabel="lateral CoM acceleration [m/s^2]", title="cubic against quintic")
    lateral.legend()
    fig.tight_layout()
    return fig


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="scenarios/platform_12_5cm.yaml")
    p.add_argument("--out", default="fig8.png", help="the figure (PNG)")
    a = p.parse_args(argv)
    plans = plan_both(wpg.load_scenario(a.scenario))
    for mode, plan in plans.items():
        print("%-8s largest jump of the lateral CoM jerk: %.3f m/s^3" % (
            mode, plan.diagnostics["lateral_jerk_jump[m/s3]"]))
    draw(plans).savefig(a.out, dpi=100)
    print("wrote", a.out)
    return plans


if __name__ == "__main__":
    main()
