#!/usr/bin/env python3
"""The paper's two controllers and a force law of your own on the same plant.

Runs scenarios/huang2003-impedance.yaml (eq. 7 with fixed gains), scenarios/huang2003-fuzzy.yaml
(the fuzzy unidirectional controller, Rule Set 2) and, on the same scenario, a PD force law
written here in Python: gravity and Coriolis compensation, a tangential PD on the position error
and, along the surface normal, the desired force plus a proportional force error and a damping
of the normal velocity (the derivative of the force on a spring-like contact). All three see the
same arm, contact, disturbance pulse (2 N outward at 2 s) and sensors. Writes one figure,
compare_controllers.png, and prints the metrics side by side.

    python3 examples/python/compare_controllers.py [--out DIR] [--duration S]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fuzzyforce as ff  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.join(HERE, "..", "..", "scenarios")


def pd_force_law(scenario, kp_t=400.0, kd_t=40.0, kf=0.5, kd_n=150.0):
    """A user's own law: tau = J^T F + C dq + G, with
    F = T T^T (kp_t e + kd_t e_dot) - kd_n n n^T r_dot - (f_d + kf (f_d - f_m)) n,
    where T spans the tangent, f_m = n^T f the measured normal force and f_d the target."""
    arm = ff.robot(scenario)
    f_d = scenario.desired_force

    def law(ci):
        d = arm.compute(ci.q, ci.dq)
        J = d["J"]
        n = ci.normal
        P = np.eye(len(n)) - np.outer(n, n)  # projector onto the tangent
        e = ci.x_d - d["x_task"]
        rdot = J @ ci.dq
        e_dot = ci.v_d - rdot
        f_m = n @ ci.force
        F = P @ (kp_t * e + kd_t * e_dot) - kd_n * n * (n @ rdot) - (f_d + kf * (f_d - f_m)) * n
        return J.T @ F + d["c"] + d["g"]

    return law


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join("out", "python"), help="folder for the figure")
    # the whole scenario (10 s) by default: a shorter window hides the PD law's late dip
    ap.add_argument("--duration", type=float, default=None,
                    help="simulated seconds (default: the scenario's own duration)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    sets = {} if args.duration is None else {"simulation.duration": args.duration}

    impedance = ff.load(os.path.join(SCENARIOS, "huang2003-impedance.yaml"), set=sets)
    fuzzy = ff.load(os.path.join(SCENARIOS, "huang2003-fuzzy.yaml"), set=sets)
    runs = {
        "impedance (eq. 7)": ff.run(impedance),
        "fuzzy unidirectional": ff.run(fuzzy),
        "PD force law (Python)": ff.run(impedance, controller=pd_force_law(impedance)),
    }

    keys = ["min_normal_force_after_disturbance_N", "min_normal_force_N", "max_normal_force_N",
            "peak_force_N", "peak_force_t_s", "separations",
            "contact_lost_s", "rms_force_error_N", "rms_position_error_m", "status"]
    print(f"{'metric':40}" + "".join(f"{name:>24}" for name in runs))
    for k in keys:
        print(f"{k:40}" + "".join(f"{str(r.metrics[k]) if isinstance(r.metrics[k], str) else f'{r.metrics[k]:.6g}':>24}"
                                  for r in runs.values()))

    fig, (ax_f, ax_e) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name, r in runs.items():
        ts = r.timeseries
        ax_f.plot(ts["t"], ts["fn"], label=name, lw=1)
        ax_e.plot(ts["t"], 1e3 * np.hypot(ts["ex"], ts["ey"]), label=name, lw=1)
    ax_f.axhline(impedance.desired_force, color="k", ls=":", lw=0.8)
    ax_f.axhline(0.0, color="k", lw=0.5)
    ax_f.set_ylabel("normal force f_n (N)")
    ax_f.axvspan(2.0, 2.06, color="0.85", label="disturbance pulse")
    ax_f.legend(fontsize=8)
    ax_e.set_ylabel("|r_d - r| (mm)")
    ax_e.set_xlabel("t (s)")
    ax_f.set_title("Huang, Ge, Lee (2003) Section 4: three force laws, one plant")
    fig.tight_layout()
    path = os.path.join(args.out, "compare_controllers.png")
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
