#!/usr/bin/env python3
"""Cost of a controller written in Python against the built-in one, per call.

On scenarios/huang2003-impedance.yaml (2-link arm, Kelvin-Voigt contact, RK4, dt 1e-4 s,
continuous control: the controller runs at each of the 4 integrator stages) for --duration s:
  builtin   the scenario's impedance controller (C++, eq. 7)
  callback  a Python callable that returns a constant numpy array (the cost of the call
            boundary: GIL, the ControlInput copy, the numpy conversion of tau)
  eq7       eq. 7 written in numpy (tests/python/test_simulator.py), which reproduces builtin
Each is run --repeat times; the best wall time counts. Per call = (wall - builtin wall) / calls.

    python3 bench/python_controller.py [--duration S] [--repeat N]
"""

import argparse
import os
import sys
import time

import numpy as np

import fuzzyforce as ff

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "python"))
from test_simulator import eq7_controller  # noqa: E402


def best(f, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        t.append(time.perf_counter() - t0)
    return min(t), out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=0.5)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    path = os.path.join(HERE, "..", "scenarios", "huang2003-impedance.yaml")
    sc = ff.load(path, set={"simulation.duration": args.duration, "metrics.from": 0.0})

    def simulate(controller):
        sim = ff.Simulator(sc, controller=controller)
        sim.run()
        return sim

    t_builtin, sim = best(lambda: simulate(None), args.repeat)
    steps = sim.steps
    tau0 = np.array(sim.state.tau)  # not used for physics; only the call's cost matters
    constant = lambda ci: tau0  # noqa: E731
    law = eq7_controller(ff, sc)
    rows = [("builtin (C++ impedance)", t_builtin, 0, steps)]
    for name, c in [("callback (constant tau)", constant), ("eq7 in numpy", law)]:
        try:
            t, s = best(lambda: simulate(c), args.repeat)
            rows.append((name, t, s.controller_calls, s.steps))
        except ff.SimulationError:
            # a constant torque may throw the arm off; time what ran, per call
            s = ff.Simulator(sc, controller=c)
            t0 = time.perf_counter()
            try:
                s.run()
            except ff.SimulationError:
                pass
            rows.append((name + f" ({s.steps} steps)", time.perf_counter() - t0,
                         s.controller_calls, s.steps))
    print(f"{steps} steps of dt {sc.dt} s, {args.repeat} repeats, best wall time")
    print(f"{'controller':34}{'wall s':>10}{'calls':>10}{'us/step':>10}{'us/call over builtin':>24}")
    per_step_builtin = t_builtin / steps
    for name, t, calls, n_steps in rows:
        over = "" if not calls else f"{(t - per_step_builtin * n_steps) / calls * 1e6:.2f}"
        print(f"{name:34}{t:10.3f}{calls:10d}{t / n_steps * 1e6:10.2f}{over:>24}")


if __name__ == "__main__":
    main()
