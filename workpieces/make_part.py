#!/usr/bin/python3
"""Writes workpieces/part.stl: a closed rounded block for the mesh surface, as binary STL.

The block is the superellipsoid |x/a|^p + |y/b|^p + |(z - c)/c|^p = 1 with a = 0.1 m, b = 0.075 m,
c = 0.04 m and p = 4: a 0.2 m x 0.15 m x 0.08 m block with rounded edges and corners, standing on
z = 0 and centred on the z axis. It is tessellated like a cube-sphere: the surface of the cube
[-1, 1]^3 is cut into N x N squares a face (N = 80), every lattice point u is pushed out along its
direction to the block, r(u) = (|u_x/a|^p + |u_y/b|^p + |u_z/c|^p)^(-1/p), and each square is
two triangles, counter-clockwise seen from outside. Lattice points shared by two or three faces
are one vertex, so the mesh is watertight by construction: 6 N^2 squares, 12 N^2 = 76800
triangles, 6 N^2 + 2 = 38402 vertices.

N = 80 is a fine export: the facets' centroids lie at most 0.054 mm inside the block (0.019 mm
on the top, where the shipped contour runs), the chord tolerance of a fine STL export from CAD.
A coarser tessellation is a real effect on contact, not only on looks: the force rings at every
facet edge the tool crosses (docs/scenario.md, scripts/mesh-facets.sh measures it for N = 20,
40, 80).

The enclosed volume tends to 8 a b c Gamma(1 + 1/p)^3 / Gamma(1 + 3/p) = 4.34e-3 m^3 as N grows
(the triangles cut chords: the mesh's volume is slightly below it).

    /usr/bin/python3 workpieces/make_part.py            # writes workpieces/part.stl
    /usr/bin/python3 workpieces/make_part.py OUT.stl    # writes elsewhere
    /usr/bin/python3 workpieces/make_part.py OUT.stl 20 # N = 20 squares a face (4800 triangles)
"""

import math
import os
import struct
import sys

A, B, C, P = 0.1, 0.075, 0.04, 4.0
N = 80


def on_block(u):
    """The lattice point u of the cube pushed out along its direction onto the block."""
    s = (abs(u[0] / A) ** P + abs(u[1] / B) ** P + abs(u[2] / C) ** P) ** (-1.0 / P)
    return (s * u[0], s * u[1], s * u[2] + C)


def faces():
    """The cube's six faces as (fixed axis, sign): lattice points (i, j) in [0, N]^2 on each."""
    for axis in range(3):
        for sign in (-1, 1):
            yield axis, sign


def lattice(axis, sign, i, j):
    """Integer cube coordinates in [0, N]^3 of point (i, j) of a face; (i, j, normal) right-handed."""
    k = N if sign > 0 else 0
    a, b = (axis + 1) % 3, (axis + 2) % 3
    p = [0, 0, 0]
    p[axis], p[a], p[b] = k, i, j
    return tuple(p)


def triangles():
    index = {}
    points = []

    def vertex(key):
        if key not in index:
            index[key] = len(points)
            u = tuple(2.0 * c / N - 1.0 for c in key)
            points.append(on_block(u))
        return index[key]

    tris = []
    for axis, sign in faces():
        for i in range(N):
            for j in range(N):
                q = [vertex(lattice(axis, sign, i + di, j + dj))
                     for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1))]
                # (i, j) axes then the outward normal are right-handed for sign > 0
                if sign < 0:
                    q.reverse()
                tris.append((q[0], q[1], q[2]))
                tris.append((q[0], q[2], q[3]))
    return points, tris


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    global N
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "part.stl")
    if len(sys.argv) > 2:
        if not sys.argv[2].isdigit() or int(sys.argv[2]) < 1:
            sys.exit(f"make_part.py: N: expected a positive integer, found '{sys.argv[2]}'")
        N = int(sys.argv[2])
    points, tris = triangles()
    data = bytearray(b"fuzzyforce workpiece: rounded block, workpieces/make_part.py".ljust(80, b" "))
    data += struct.pack("<I", len(tris))
    for t in tris:
        a, b, c = (points[i] for i in t)
        e1 = [b[k] - a[k] for k in range(3)]
        e2 = [c[k] - a[k] for k in range(3)]
        n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
             e1[0] * e2[1] - e1[1] * e2[0]]
        length = math.sqrt(sum(x * x for x in n))
        data += struct.pack("<3f", *(x / length for x in n))
        for v in (a, b, c):
            data += struct.pack("<3f", *v)
        data += struct.pack("<H", 0)
    with open(out, "wb") as f:
        f.write(data)


if __name__ == "__main__":
    main()
