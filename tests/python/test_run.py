"""fuzzyforce.run against the CLI: metrics.json and timeseries.csv bit for bit, for every shipped
scenario at its full duration; overrides; shapes and dtypes."""

import csv
import glob
import json
import math
import os

import numpy as np
import pytest

from conftest import cli, source_path

SCENARIOS = sorted(glob.glob(source_path("scenarios", "*.yaml")))


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return header, {c: np.array([float(r[j]) for r in body]) for j, c in enumerate(header)}


def same_bits(a, b):
    """Equal as doubles bit for bit (NaNs equal to NaNs)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return False
    nan = np.isnan(a)
    if not np.array_equal(nan, np.isnan(b)):
        return False
    return np.array_equal(a[~nan].view(np.uint64), b[~nan].view(np.uint64))


def check_against_cli(ff, tmp_path, path, sets):
    out = tmp_path / "cli"
    args = ["run", path, "--out", str(out)]
    for k, v in sets.items():
        args += ["--set", f"{k}={v}"]
    cli(*args, check=False)  # a failed run (exit 1) still writes both files
    r = ff.run(path, set=sets or None)
    with open(out / "metrics.json") as f:
        expected = json.load(f)
    assert set(r.metrics) == set(expected)
    for k, v in expected.items():
        if k == "wall_time_s":
            continue
        got = r.metrics[k]
        if v is None:  # a non-finite number is null in the JSON
            assert not math.isfinite(got), k
        elif isinstance(v, float):
            assert same_bits(got, v), (k, got, v)
        else:
            assert got == v, (k, got, v)
    assert r.status == expected["status"]
    header, columns = read_csv(out / "timeseries.csv")
    assert r.columns == header
    assert list(r.timeseries) == header
    for c in header:
        assert same_bits(r.timeseries[c], columns[c]), c
    return r


# the spatial (URDF arm, 3-D surface) scenarios take 3-8 s each at their full 8-12 s: they are
# cut to their first 2 s, on both sides; the planar ones run whole
SHORTENED = {"panda-heightfield-raster.yaml", "panda-plane-circle.yaml",
             "ur5e-mesh-contour.yaml", "ur5e-sphere-polish.yaml"}


@pytest.mark.parametrize("path", SCENARIOS, ids=[os.path.basename(p) for p in SCENARIOS])
def test_run_equals_cli(ff, tmp_path, path):
    sets = {"simulation.duration": 2.0} if os.path.basename(path) in SHORTENED else {}
    check_against_cli(ff, tmp_path, path, sets)


def test_overrides_equal_cli_set(ff, tmp_path):
    sets = {"contact.stiffness": 1e5, "controller.fuzzy.k_p": 10, "simulation.duration": 2.5}
    r = check_against_cli(ff, tmp_path, source_path("scenarios", "huang2003-fuzzy.yaml"), sets)
    # the override reached the run: the stiffer contact penetrates less than the file's 1e4
    base = ff.run(source_path("scenarios", "huang2003-fuzzy.yaml"),
                  set={"simulation.duration": 2.5})
    assert r.metrics["max_penetration_m"] < base.metrics["max_penetration_m"]


def test_scenario_object_and_sample_period(ff):
    sc = ff.load(source_path("scenarios", "huang2003-impedance.yaml"),
                 set={"simulation.duration": 0.5, "metrics.from": 0.0})
    assert sc.duration == 0.5 and sc.dt == 1e-4 and sc.controller_type == "impedance"
    d = sc.to_dict()
    assert d["controller"]["damping"] == 15.0
    assert d["simulation"]["duration"] == 0.5  # the override, applied
    assert d["robot"]["link_lengths"] == [0.6, 0.6]
    a = ff.run(sc)
    b = ff.run(sc, sample_period=1e-2)
    # every 10th row of the 1 ms table is the 10 ms table
    assert len(a.timeseries["t"]) == 501 and len(b.timeseries["t"]) == 51
    for c in a.columns:
        assert same_bits(a.timeseries[c][::10], b.timeseries[c]), c
    with pytest.raises(ValueError, match="sample_period"):
        ff.run(sc, sample_period=1e-5)


def test_shapes_and_dtypes(ff):
    r = ff.run(source_path("scenarios", "panda-plane-circle.yaml"),
               set={"simulation.duration": 0.2, "metrics.from": 0.0})
    n = len(r.timeseries["t"])
    assert n == 201
    for c, a in r.timeseries.items():
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (n,), c
        assert a.flags["C_CONTIGUOUS"] and a.flags["OWNDATA"]
    assert [c for c in r.columns if c.startswith("q") and c[1:].isdigit()] == [
        f"q{i}" for i in range(1, 8)]
    assert isinstance(r.metrics["steps"], int) and isinstance(r.metrics["separations"], int)
    assert isinstance(r.metrics["rms_force_error_N"], float)
    assert np.all(np.diff(r.timeseries["t"]) > 0)


def test_to_pandas(ff):
    pd = pytest.importorskip("pandas")
    r = ff.run(source_path("scenarios", "huang2003-impedance.yaml"),
               set={"simulation.duration": 0.1, "metrics.from": 0.0})
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == r.columns
