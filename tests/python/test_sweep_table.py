"""fuzzyforce.sweep takes its rows in memory (sweep/table.hpp): the table equals the one read
from the results.csv the same sweep writes (same keys, dtypes and values), for grid values,
draws, text columns, invalid rows (empty cells) and a bisect axis."""

import csv
import math

import numpy as np

from conftest import source_path

IMPEDANCE = source_path("scenarios", "huang2003-impedance.yaml")

GRID = """base: {base}
set:
  simulation.duration: 0.3
  metrics.from: 0.0
axes:
  - {{key: "disturbances[0].direction", values: [outward_normal, tangent]}}
random:
  count: 6
  seed: 11
  draws:
    - {{key: force.desired, normal: [10.0, 3.0]}}
    - {{key: "disturbances[0].magnitude", uniform: [0.0, 10.0]}}
"""

BISECT = """base: {base}
set:
  simulation.duration: 2.3
axes:
  - key: "disturbances[0].magnitude"
    bisect: {{low: 0.0, high: 64.0, tolerance: 8.0, until: "separations > 0"}}
random:
  count: 3
  seed: 5
  draws:
    - {{key: force.desired, normal: [10.0, 3.0]}}
"""


def csv_table(path):
    """results.csv read as the module read it before it took the rows in memory."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    table = {}
    for j, name in enumerate(header):
        cells = [r[j] if j < len(r) else "" for r in rows]

        def ints(lo, hi):
            try:
                values = [int(c, 10) for c in cells]
            except ValueError:
                return None
            ok = all(lo <= v <= hi and c.strip() == c and "_" not in c and not c.startswith("+")
                     for v, c in zip(values, cells))
            return values if ok else None

        if (v := ints(-2**63, 2**63 - 1)) is not None and all(c[0] in "-0123456789" for c in cells):
            table[name] = np.array(v, dtype=np.int64)
        elif (v := ints(0, 2**64 - 1)) is not None and all(c[0] in "0123456789" for c in cells):
            table[name] = np.array(v, dtype=np.uint64)
        else:
            try:
                table[name] = np.array([float(c) if c else math.nan for c in cells])
            except ValueError:
                table[name] = cells
    return table


def same(a, b):
    assert list(a) == list(b)
    for k in a:
        x, y = a[k], b[k]
        assert type(x) is type(y), k
        if isinstance(x, list):
            assert x == y, k
        else:
            assert x.dtype == y.dtype, (k, x.dtype, y.dtype)
            assert x.shape == y.shape, k
            assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), k


def check(ff, tmp_path, text):
    path = tmp_path / "sweep.yaml"
    path.write_text(text.format(base=IMPEDANCE))
    out = tmp_path / "out"
    table = ff.sweep(str(path), jobs=2, out=str(out))
    same(table, csv_table(out / "results.csv"))
    # without out= the same table (from a temporary folder, removed)
    same(ff.sweep(str(path), jobs=1), table)
    return table


def test_grid_draws_text_and_invalid_rows(ff, tmp_path):
    t = check(ff, tmp_path, GRID)
    assert t["run"].dtype == np.int64 and len(t["run"]) == 12
    assert isinstance(t["disturbances[0].direction"], list) and isinstance(t["status"], list)
    assert t["force.desired"].dtype == np.float64
    invalid = [s == "invalid" for s in t["status"]]
    assert 0 < sum(invalid) < 12  # force.desired drawn out of (force.min, force.max): no metrics
    assert np.isnan(t["max_penetration_m"][invalid]).all()
    assert not np.isnan(t["max_penetration_m"][np.logical_not(invalid)]).any()


def test_bisect_rows(ff, tmp_path):
    t = check(ff, tmp_path, BISECT)
    assert len(t["run"]) == 3 and t["seed"].dtype == np.uint64
    assert t["disturbances[0].magnitude.runs"].dtype == np.int64
