#!/usr/bin/env bash
# How the tessellation of a workpiece shows in the contact force: runs scenarios/ur5e-mesh-contour.yaml
# on the shipped block (workpieces/make_part.py) tessellated with N = 20, 40 and 80 squares a cube
# face (4800, 19200, 76800 triangles; the shipped part.stl is N = 80) and prints, for each, how
# far the facets lie inside the true block on the contour's region, the steady normal-force
# deviation and the tool-axis error (the windows of tests/sim/spatial_run_test.cpp: t in
# [1, 1.9] s or t >= 3 s, the whole 9 s run); then the peak joint torque when the same waypoints are
# projected onto the mesh (trajectory.project: true, which docs/scenario.md advises against). The
# numbers in docs/scenario.md come from this.
#
#   scripts/mesh-facets.sh [BUILD_DIR]      (default build; needs its fuzzyforce)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
ff="$build/fuzzyforce"
[ -x "$ff" ] || { echo "mesh-facets.sh: $ff: expected the fuzzyforce binary (build first)" >&2; exit 2; }
py=/usr/bin/python3
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "| squares a face | triangles | deepest facet centroid below the block on the contour's region | steady max abs(f_n - f_dm) | as a share of f_dm | steady max tool-axis error | projected onto the mesh: peak abs(tau) in the 1 ms samples | samples over 100 N m |"
echo "|---|---|---|---|---|---|---|---|"
for n in 20 40 80; do
  "$py" "$here/workpieces/make_part.py" "$tmp/part$n.stl" "$n"
  "$ff" run "$here/scenarios/ur5e-mesh-contour.yaml" --out "$tmp/run$n" \
    --set "surface.file=$tmp/part$n.stl" >/dev/null
  "$ff" run "$here/scenarios/ur5e-mesh-contour.yaml" --out "$tmp/projected$n" \
    --set "surface.file=$tmp/part$n.stl" --set trajectory.project=true >/dev/null
  "$py" - "$here/workpieces/make_part.py" "$tmp/run$n/timeseries.csv" "$n" "$tmp/projected$n/timeseries.csv" <<'PY'
import csv, importlib.util, math, sys
spec = importlib.util.spec_from_file_location("make_part", sys.argv[1])
mp = importlib.util.module_from_spec(spec)
spec.loader.exec_module(mp)
mp.N = int(sys.argv[3])
points, tris = mp.triangles()
gap = 0.0
for t in tris:
    m = [sum(points[i][k] for i in t) / 3.0 for k in range(3)]
    u = (m[0], m[1], m[2] - mp.C)
    if not (abs(u[0]) < 0.06 and abs(u[1]) < 0.05 and m[2] > 0.07):
        continue  # the contour's region: the top, x within 6 cm and y within 5 cm of the centre
    s = (abs(u[0] / mp.A) ** mp.P + abs(u[1] / mp.B) ** mp.P + abs(u[2] / mp.C) ** mp.P) ** (-1.0 / mp.P)
    gap = max(gap, math.sqrt(sum(x * x for x in u)) * (s - 1.0))
f_dm = 10.0
dev = rot = 0.0
for r in csv.DictReader(open(sys.argv[2])):
    t = float(r["t"])
    if (1.0 <= t <= 1.9) or t >= 3.0:
        dev = max(dev, abs(float(r["fn"]) - f_dm))
        rot = max(rot, float(r["rot_err"]))
peak = 0.0
over = 0
for r in csv.DictReader(open(sys.argv[4])):
    tau = max(abs(float(v)) for k, v in r.items() if k.startswith("tau"))
    peak = max(peak, tau)
    over += tau > 100.0
print(f"| {mp.N} | {len(tris)} | {gap * 1e3:.3f} mm | {dev:.3f} N | {100 * dev / f_dm:.2f} % | "
      f"{math.degrees(rot):.2f} deg | {peak:.0f} N m | {over} |")
PY
done
