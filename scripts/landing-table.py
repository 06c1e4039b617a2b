#!/usr/bin/python3
"""The landing of a supervised approach against the estimate v sqrt(k_e m_app) (docs/controllers.md).

Runs the Panda of scenarios/panda-plane-circle.yaml from a 1 cm standoff (phases on) onto the
plane at several approach speeds v and contact stiffnesses k_e, and prints a Markdown table:

- m_app, the arm's apparent mass along the normal at the posture of the touch, from
  `fuzzyforce dynamics` (M and J there): 1 / (n^T A_pp n), A = J M^-1 J^T (rotations free), and
  1 / (n^T (Lambda_pp)^-1 n), Lambda = A^-1 (the orientation held);
- the estimate v sqrt(k_e m_app) for both;
- "guarded": the peak fn over the first half period pi sqrt(m_app / k_e) after the touch with the
  supervisor's guarded move alone (approach.detect_force 1e4 N: no hand-over), the physics the
  estimate describes;
- the landing of two laws after the hand-over at 1 N (the default detect_force): the largest fn
  in the 50 ms after the touch (the ramp adds 40 N/s x 0.05 s = 2 N at most), for the paper's
  fuzzy controller (m_m = 1.2 kg) and ours (unidirectional).

    scripts/landing-table.py [BUILD_DIR]      (default build; needs BUILD_DIR/fuzzyforce)
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, sys.argv[1] if len(sys.argv) > 1 else "build", "fuzzyforce")
SCENARIO = os.path.join(ROOT, "scenarios", "panda-plane-circle.yaml")
STANDOFF = 0.01
WINDOW = 0.05  # s after the touch for the laws' landing


def run(v, k, extra, folder):
    duration = STANDOFF / v + 0.5
    sets = [
        f"contact.stiffness={k}", "initial.at=standoff", f"initial.standoff={STANDOFF}",
        "disturbances=[]", f"simulation.duration={duration:.4f}", "metrics.from=0",
        "output.sample_period=1.0e-4",
    ] + extra
    args = [BIN, "run", SCENARIO, "--out", folder, "--force"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "timeseries.csv")) as f:
        return list(csv.DictReader(f))


def touch(rows):
    for i, r in enumerate(rows):
        if float(r["fn"]) > 0.0:
            return i
    raise SystemExit("no contact")


def apparent_masses(row):
    q = ",".join(row[f"q{j}"] for j in range(1, 8))
    out = subprocess.run([BIN, "dynamics", SCENARIO, f"--q={q}"], check=True,
                         capture_output=True, text=True).stdout
    d = json.loads(out)
    M, J = np.array(d["M"]), np.array(d["J"])
    n = np.array([float(row[c]) for c in ("nx", "ny", "nz")])
    A = J @ np.linalg.solve(M, J.T)
    free = 1.0 / (n @ A[:3, :3] @ n)
    held = 1.0 / (n @ np.linalg.inv(np.linalg.inv(A)[:3, :3]) @ n)
    return free, held


def main():
    speeds = [0.005, 0.01, 0.02, 0.03]
    stiffnesses = [1.0e4, 1.0e5, 1.0e6]
    laws = [("fuzzy", []), ("unidirectional", ["controller={type: unidirectional}"])]
    print("| k_e (N/m) | v (mm/s) | m_app (kg) | estimate (N) | guarded (N) | fuzzy (N) | unidirectional (N) |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for k in stiffnesses:
            for v in speeds:
                ph = f"phases={{approach: {{speed: {v}, detect_force: 1.0e4, timeout: 10}}}}"
                rows = run(v, k, [ph], tmp)
                i = touch(rows)
                free, held = apparent_masses(rows[i])
                # the first half period of the arm on the contact spring (the servo's push,
                # 400 1/s^2 per unit mass, is slow beside it on the stiffer surfaces)
                t0, half = float(rows[i]["t"]), math.pi * math.sqrt(free / k)
                peak = max(float(r["fn"]) for r in rows[i:] if float(r["t"]) <= t0 + half)
                landed = []
                for _, extra in laws:
                    ph = f"phases={{approach: {{speed: {v}}}}}"
                    rows = run(v, k, [ph] + extra, tmp)
                    i = touch(rows)
                    t0 = float(rows[i]["t"])
                    landed.append(max(float(r["fn"]) for r in rows[i:] if float(r["t"]) <= t0 + WINDOW))
                est = (v * math.sqrt(k * free), v * math.sqrt(k * held))
                print(f"| {k:.0e} | {v * 1e3:g} | {free:.2f}-{held:.2f} | {est[0]:.2f}-{est[1]:.2f} "
                      f"| {peak:.2f} | {landed[0]:.2f} | {landed[1]:.2f} |")


if __name__ == "__main__":
    main()
