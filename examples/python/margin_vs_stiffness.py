#!/usr/bin/env python3
"""Contact-retention margin of the paper's two controllers against the contact stiffness.

For each stiffness k_e the margin is the smallest outward disturbance pulse (at 2 s, 0.06 s
long) that opens the contact, found by bisection (fuzzyforce.margin). The margins run on two
Python threads at once: fuzzyforce releases the GIL while it simulates. Writes
margin_vs_stiffness.png and prints the table.

    python3 examples/python/margin_vs_stiffness.py [--out DIR] [--points N]
"""

import argparse
import os
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fuzzyforce as ff  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.join(HERE, "..", "..", "scenarios")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join("out", "python"), help="folder for the figure")
    ap.add_argument("--points", type=int, default=4, help="stiffness values, 1e3 to 1e5 N/m")
    ap.add_argument("--rel-tol", type=float, default=0.05, help="relative bisection tolerance")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    stiffness = np.logspace(3, 5, args.points)
    controllers = {
        "impedance": ff.load(os.path.join(SCENARIOS, "huang2003-impedance.yaml")),
        "fuzzy_unidirectional": ff.load(os.path.join(SCENARIOS, "huang2003-fuzzy.yaml")),
    }
    jobs = [(name, k) for name in controllers for k in stiffness]

    def margin(job):
        name, k = job
        return ff.margin(controllers[name], set={"contact.stiffness": float(k)},
                         rel_tol=args.rel_tol)

    with ThreadPoolExecutor(max_workers=2) as pool:
        results = dict(zip(jobs, pool.map(margin, jobs)))

    print(f"{'k_e (N/m)':>12}" + "".join(f"{name:>24}" for name in controllers))
    for k in stiffness:
        print(f"{k:12.4g}" + "".join(f"{results[(n, k)]['margin']:>22.4g} N" for n in controllers))

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name in controllers:
        ax.plot(stiffness, [results[(name, k)]["margin"] for k in stiffness], "o-", label=name)
    ax.set_xscale("log")
    ax.set_xlabel("contact stiffness k_e (N/m)")
    ax.set_ylabel("contact-retention margin (N)")
    ax.set_title("smallest outward pulse that opens the contact")
    ax.grid(True, which="both", lw=0.3)
    ax.legend()
    fig.tight_layout()
    path = os.path.join(args.out, "margin_vs_stiffness.png")
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
