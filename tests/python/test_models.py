"""fuzzyforce.robot (the same numbers as `fuzzyforce dynamics`, and physics checks),
fuzzyforce.rule_base (eq. 20 by hand, the CLI's FLL), sweep and margin against the CLI."""

import json
import math

import numpy as np
import pytest

from conftest import cli, source_path

IMPEDANCE = source_path("scenarios", "huang2003-impedance.yaml")
FUZZY = source_path("scenarios", "huang2003-fuzzy.yaml")


def dynamics_json(*args):
    return json.loads(cli("dynamics", *args).stdout)


@pytest.mark.parametrize("case", [
    (IMPEDANCE, {}, [0.3, -1.1], [0.7, 0.2]),
    (source_path("robots", "panda.urdf"), {"base": "panda_link0", "tip": "panda_link8"},
     [0.1, -0.785, 0.2, -2.356, 0.3, 1.571, 0.785], [0.1, 0.2, -0.3, 0.4, 0.5, -0.6, 0.7]),
    (source_path("scenarios", "ur5e-sphere-polish.yaml"), {},
     [0.1, -1.2, 1.3, -1.6, -1.5, 0.2], [0.3, 0.1, -0.2, 0.4, 0.0, 0.1]),
], ids=["planar_2link", "panda_urdf", "ur5e_scenario"])
def test_compute_equals_cli_dynamics(ff, case):
    path, opts, q, dq = case
    args = [path, "--q=" + ",".join(map(repr, q)), "--dq=" + ",".join(map(repr, dq))]
    for k, v in opts.items():
        args += [f"--{k}", v]
    expected = dynamics_json(*args)
    d = ff.robot(path, **opts).compute(np.array(q), dq)
    for k in ["M", "c", "g", "J", "Jdot_dq", "x", "R"]:
        assert np.array_equal(d[k], np.array(expected[k], dtype=np.float64)), k
        assert d[k].dtype == np.float64
    assert d["kinetic_energy"] == expected["kinetic_energy"]
    assert d["potential_energy"] == expected["potential_energy"]
    n = len(q)
    assert d["M"].shape == (n, n) and d["J"].shape[1] == n


def test_model_physics(ff):
    arm = ff.robot(IMPEDANCE)
    q, dq = np.array([0.4, -1.3]), np.array([0.9, -0.5])
    d = arm.compute(q, dq)
    # M symmetric positive definite, the kinetic energy 1/2 dq^T M dq, xdot = J dq
    assert np.allclose(d["M"], d["M"].T, atol=1e-15)
    assert np.all(np.linalg.eigvalsh(d["M"]) > 0)
    assert d["kinetic_energy"] == pytest.approx(0.5 * dq @ d["M"] @ dq, rel=1e-14)
    assert np.allclose(d["xdot"], d["J"] @ dq, atol=1e-15)
    # J is the derivative of the forward kinematics (central differences)
    h = 1e-6
    for j in range(2):
        e = np.zeros(2)
        e[j] = h
        fd = (arm.forward_kinematics(q + e) - arm.forward_kinematics(q - e)) / (2 * h)
        assert np.allclose(fd, d["J"][:, j], atol=1e-8)
    assert np.array_equal(arm.forward_kinematics(q), d["x_task"])
    with pytest.raises(ValueError, match="expected 2 numbers"):
        arm.compute([0.1, 0.2, 0.3])


def test_rule_base_eq20_by_hand(ff):
    rb = ff.rule_base(inputs=[{"name": "s", "k_p": 2.0, "k_n": 3.0}],
                      outputs=[{"name": "d", "small": 5.0, "medium": 15.0, "big": 40.0}],
                      rules=[(["positive"], ["big"]), (["negative"], ["small"])])
    assert rb.inputs == ["s"] and rb.outputs == ["d"] and rb.n_rules == 2
    for s in [-2.0, -0.3, 0.0, 0.1, 1.5]:
        mu_p = 1.0 / (1.0 + math.exp(-2.0 * s))  # eq. 13
        mu_n = 1.0 / (1.0 + math.exp(3.0 * s))   # eq. 14
        expected = (mu_p * 40.0 + mu_n * 5.0) / (mu_p + mu_n)
        assert rb.evaluate([s])["d"] == pytest.approx(expected, rel=1e-14)
        full = rb.evaluate({"s": s}, strengths=True)
        assert full["status"] == "ok"
        assert np.allclose(full["strengths"], [mu_p, mu_n], rtol=1e-14)
    with pytest.raises(ValueError, match="expected one of small, medium, big"):
        ff.rule_base(inputs=["s"], outputs=[{"name": "d", "small": 1, "medium": 2, "big": 3}],
                     rules=[(["positive"], ["huge"])])


def test_rule_base_of_scenario_equals_cli_fll(ff):
    sc = ff.load(FUZZY)
    rb = ff.rule_base(sc)
    assert rb.to_fll(sc.name) == cli("fll", FUZZY).stdout
    with pytest.raises(ff.ScenarioError) as e:
        ff.rule_base(IMPEDANCE)
    assert str(e.value) == cli("fll", IMPEDANCE, check=False).stderr.strip()[len("error: "):]


SWEEP = """base: {base}
set:
  simulation.duration: 2.5
axes:
  - {{key: contact.stiffness, values: [3.0e3, 1.0e4, 3.0e4]}}
  - {{key: controller.damping, values: [10.0, 20.0]}}
"""


def test_sweep_equals_cli(ff, tmp_path):
    path = tmp_path / "small.yaml"
    path.write_text(SWEEP.format(base=IMPEDANCE))
    table = ff.sweep(str(path), jobs=2)
    cli("sweep", str(path), "--out", str(tmp_path / "cli"), "--jobs", "2", "--no-plot")
    lines = (tmp_path / "cli" / "results.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert list(table) == header
    assert len(table["run"]) == 6 and table["run"].dtype == np.int64
    for i, line in enumerate(lines[1:]):
        for c, cell in zip(header, line.split(",")):
            v = table[c][i]
            if isinstance(v, str):
                assert v == cell, c
            elif cell == "":
                assert math.isnan(v), c
            else:
                assert v == type(v)(float(cell) if "." in cell or "e" in cell else int(cell)), c
    # a stiffer contact at the same force penetrates less
    assert table["max_penetration_m"][0] > table["max_penetration_m"][2] > table[
        "max_penetration_m"][4]


def test_margin_brackets_the_opening(ff):
    sc = ff.load(IMPEDANCE)
    m = ff.margin(sc, rel_tol=0.02)
    assert m["bracketed"] and not m["failed"] and m["low"] < m["margin"] == m["high"]
    assert m["high"] - m["low"] <= 0.02 * m["high"] + 1e-12
    # the trial runs end 2 s after the pulse (2 s + 0.06 s): at high the contact opens, at low not
    trial = {"simulation.duration": 4.06}
    hi = ff.run(sc, set={**trial, "disturbances[0].magnitude": m["high"]})
    lo = ff.run(sc, set={**trial, "disturbances[0].magnitude": m["low"]})
    assert hi.metrics["separations"] > 0 and lo.metrics["separations"] == 0
    with pytest.raises(ff.ScenarioError):
        ff.margin(sc, disturbance=5)
