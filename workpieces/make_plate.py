#!/usr/bin/python3
"""Writes workpieces/plate.csv: an uneven plate for the heightfield surface.

A 0.4 m x 0.4 m plate sampled every 5 mm (81 x 81 heights, m), rows along y (the first line is
y = 0), columns along x (the first value is x = 0), heights relative to the plate's origin:

    h(x, y) = sum_k a_k exp(-((x - x_k)^2 + (y - y_k)^2) / (2 s_k^2))
              + w sin(2 pi x / L) sin(2 pi y / L)

with four smooth bumps and dents (a_k from -2.5 to +4 mm, s_k from 25 to 45 mm) and a gentle
wave (w = 0.5 mm, L = 0.2 m). Deterministic: running it again writes the same bytes.

    /usr/bin/python3 workpieces/make_plate.py            # writes workpieces/plate.csv
    /usr/bin/python3 workpieces/make_plate.py OUT.csv    # writes elsewhere
"""

import math
import os
import sys

SIZE = 0.4      # m, the plate's side
SPACING = 0.005  # m, between heights
BUMPS = [  # (x_k, y_k, a_k, s_k), m
    (0.12, 0.14, 0.004, 0.045),
    (0.27, 0.25, -0.0025, 0.035),
    (0.20, 0.31, 0.003, 0.025),
    (0.31, 0.09, 0.002, 0.030),
]
WAVE = 0.0005   # m
WAVELENGTH = 0.2  # m


def height(x, y):
    h = sum(a * math.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2.0 * s * s))
            for cx, cy, a, s in BUMPS)
    return h + WAVE * math.sin(2.0 * math.pi * x / WAVELENGTH) * math.sin(
        2.0 * math.pi * y / WAVELENGTH)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "plate.csv")
    n = round(SIZE / SPACING) + 1
    lines = [
        "# uneven plate for surface.type heightfield, written by workpieces/make_plate.py",
        f"# {n} x {n} heights (m) every {SPACING} m: rows along y, columns along x",
    ]
    for j in range(n):
        y = j * SPACING
        lines.append(",".join(f"{height(i * SPACING, y):.9f}" for i in range(n)))
    with open(out, "w", encoding="ascii", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
