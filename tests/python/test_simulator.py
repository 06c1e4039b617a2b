"""fuzzyforce.Simulator: stepping equals run(); a Python controller reimplementing eq. 7
reproduces the built-in impedance controller; reset; state shapes."""

import numpy as np
import pytest

from conftest import source_path

IMPEDANCE = source_path("scenarios", "huang2003-impedance.yaml")
# past the paper's disturbance pulse (2 s to 2.06 s)
SHORT = {"simulation.duration": 2.5}


def eq7_controller(ff, scenario):
    """Eq. 7 written in numpy from the model's joint-space M, C dq, G, J, dJ/dt dq:
    tau = J^T [M_r (a_d + m_m^-1 (d_m e_dot + k_m e + f - f_d)) + C_r r_dot + G_r - f],
    M_r = J^-T M J^-1, C_r r_dot = J^-T C dq - M_r Jdot dq, G_r = J^-T G, f_d = f_dm n."""
    model = ff.robot(scenario)
    c = scenario.to_dict()["controller"]
    m_m, d_m, k_m = c["inertia"], c["damping"], c["stiffness"]
    f_dm = scenario.desired_force

    def law(ci):
        d = model.compute(ci.q, ci.dq)
        J = d["J"]
        Jinv = np.linalg.inv(J)
        e = ci.x_d - d["x_task"]
        e_dot = ci.v_d - J @ ci.dq
        f = ci.force
        w = ci.a_d + (d_m * e_dot + k_m * e + f - f_dm * ci.normal) / m_m
        Mr = Jinv.T @ d["M"] @ Jinv
        Cr = Jinv.T @ d["c"] - Mr @ d["Jdot_dq"]
        Gr = Jinv.T @ d["g"]
        return J.T @ (Mr @ w + Cr + Gr - f)

    return law


def test_python_eq7_reproduces_impedance(ff):
    sc = ff.load(IMPEDANCE, set=SHORT)
    builtin = ff.run(sc)
    mine = ff.run(sc, controller=eq7_controller(ff, sc))
    assert builtin.status == mine.status == "ok"
    for c in ["q1", "q2", "dq1", "dq2", "x", "y", "fn", "fx", "fy", "tau1", "tau2"]:
        a, b = builtin.timeseries[c], mine.timeseries[c]
        scale = max(1.0, float(np.max(np.abs(a))))
        assert np.max(np.abs(a - b)) <= 1e-12 * scale, (c, np.max(np.abs(a - b)))
    for k in ["min_normal_force_N", "max_normal_force_N", "rms_force_error_N",
              "rms_position_error_m", "max_abs_torque_Nm", "max_penetration_m"]:
        assert mine.metrics[k] == pytest.approx(builtin.metrics[k], rel=1e-12, abs=1e-15), k
    assert mine.metrics["separations"] == builtin.metrics["separations"]


def test_python_controller_called_at_control_period(ff):
    # sampled control: one update per control period (kelvin-voigt, no algebraic loop)
    sets = {"simulation.duration": 0.1, "metrics.from": 0.0, "simulation.control_period": 1e-3}
    sc = ff.load(IMPEDANCE, set=sets)
    times = []
    law = eq7_controller(ff, sc)

    def spy(ci):
        times.append(ci.t)
        return law(ci)

    sim = ff.Simulator(sc, controller=spy)
    sim.run()
    # the start state's update (t = 0) and one at each control instant, t = 1 ms, ..., 100 ms
    assert sim.controller_calls == len(times) == 101
    instants = np.unique(times)
    assert len(instants) == 101
    assert np.allclose(np.diff(instants), 1e-3, rtol=0, atol=1e-12)
    # and the held torque equals the built-in one's under the same sampling
    builtin, mine = ff.run(sc), ff.run(sc, controller=law)
    assert np.max(np.abs(builtin.timeseries["fn"] - mine.timeseries["fn"])) < 1e-11


def test_step_equals_run(ff):
    sc = ff.load(IMPEDANCE, set={"simulation.duration": 0.2, "metrics.from": 0.0})
    r = ff.run(sc)
    sim = ff.Simulator(sc)
    assert sim.state.t == 0.0 and sim.total_steps == 2000
    fn = [sim.state.fn]
    while not sim.done:
        sim.step()
        if sim.steps % 10 == 0:
            fn.append(sim.state.fn)
    assert np.array_equal(np.array(fn), r.timeseries["fn"])
    end = sim.state
    sim.reset()
    assert sim.state.t == 0.0 and sim.steps == 0
    sim.run(until=0.1)
    assert sim.steps == 1000
    sim.run()
    assert np.array_equal(sim.state.q, end.q) and sim.state.fn == end.fn


def test_state_shapes(ff):
    sim = ff.Simulator(source_path("scenarios", "panda-plane-circle.yaml"),
                       set={"simulation.duration": 0.01, "metrics.from": 0.0})
    s = sim.state
    assert s.q.shape == (7,) and s.dq.shape == (7,) and s.tau.shape == (7,)
    assert s.x.shape == (3,) and s.force.shape == (6,) and s.normal.shape == (6,)
    assert s.q.dtype == np.float64 and isinstance(s.contact, bool)
    seen = {}

    def zero(ci):
        seen.update(q=ci.q.shape, force=ci.force.shape, x_d=ci.x_d.shape, R_d=ci.R_d.shape)
        return np.zeros(7)

    ff.Simulator(source_path("scenarios", "panda-plane-circle.yaml"), controller=zero,
                 set={"simulation.duration": 0.001, "metrics.from": 0.0}).run()
    assert seen == {"q": (7,), "force": (6,), "x_d": (6,), "R_d": (3, 3)}


def test_controller_state_hooks(ff):
    sets = {"simulation.duration": 0.01, "metrics.from": 0.0, "simulation.control_period": 1e-3}

    class Counting:
        def __init__(self):
            self.advanced = 0.0
            self.resets = 0

        def reset(self):
            self.resets += 1
            self.advanced = 0.0

        def advance(self, dt):
            self.advanced += dt

        def __call__(self, ci):
            self.last_t = ci.t
            return [0.0, 0.0]

    c = Counting()
    sim = ff.Simulator(IMPEDANCE, controller=c, set=sets)
    assert c.resets == 1
    sim.run()
    # the controller's state moved forward exactly to the last control instant
    assert c.advanced == pytest.approx(c.last_t, abs=1e-12) and c.last_t > 0.008
    sim.reset()
    assert c.resets == 2 and c.advanced == 0.0


def test_supervisor_phase_and_metrics(ff):
    """The task supervisor through Simulator: the phase now, the status and the new metrics,
    equal to run()'s (docs/outputs.md)."""
    sets = {"contact.stiffness": 1e5, "initial.at": "standoff", "initial.standoff": 0.02,
            "phases": "{}", "disturbances": "[]", "simulation.duration": 2.6, "metrics.from": 0}
    path = source_path("scenarios", "panda-plane-circle.yaml")
    sim = ff.Simulator(path, set=sets)
    assert sim.phase == "approach" and sim.state.phase == "approach"
    sim.run(until=1.0)
    assert sim.phase == "approach" and sim.metrics["phase_s"]["approach"] > 0.99
    sim.run()
    assert sim.phase == "track" and sim.status == "ok"
    m, r = sim.metrics, ff.run(path, set=sets)
    for k in ("first_contact_s", "first_contact_peak_N", "reapproaches", "phase_s"):
        assert m[k] == r.metrics[k], k
    assert 1.99 < m["first_contact_s"] < 2.01 and m["first_contact_peak_N"] < 12.0
    assert "phase" in r.columns
    stopped = ff.Simulator(path, set=dict(sets, safety="{max_force: 8.0}"))
    stopped.run()
    assert stopped.status == "safety_stop" and stopped.phase == "stop"
    assert stopped.safety_stop_reason.startswith("max_force: 8")
    sim.reset()
    assert sim.phase == "approach" and sim.metrics["phase_s"]["approach"] == 0.0


def test_python_controller_follows_the_supervisors_ramp(ff):
    """Under a task supervisor a Python law reads the ramp's f_d (ControlInput.f_d): from the
    detected force up to force.desired at ramp.rate, then force.desired; without phases,
    force.desired throughout."""
    sc = ff.load(source_path("scenarios", "huang2003-impedance.yaml"))
    arm = ff.robot(sc)
    m_m, d_m, k_m = 1.2, 15.0, 60.0
    seen = []

    def eq7(ci):
        seen.append((ci.t, ci.f_d))
        d = arm.compute(ci.q, ci.dq)
        J, Jinv = d["J"], np.linalg.inv(d["J"])
        e, e_dot = ci.x_d - d["x_task"], ci.v_d - d["J"] @ ci.dq
        w = ci.a_d + (d_m * e_dot + k_m * e + ci.force - ci.f_d * ci.normal) / m_m
        Mr = Jinv.T @ d["M"] @ Jinv
        return J.T @ (Mr @ w + Jinv.T @ d["c"] - Mr @ d["Jdot_dq"] + Jinv.T @ d["g"] - ci.force)

    rate = 40.0
    sets = {"initial.at": "standoff", "initial.standoff": 0.005, "disturbances": "[]",
            "phases": f"{{ramp: {{rate: {rate}}}}}", "simulation.duration": 1.5,
            "simulation.control_period": 1e-3, "metrics.from": 0}
    r = ff.run(sc, controller=eq7, set=sets)
    assert r.status == "ok", r.failure
    f_d = sc.desired_force
    values = [v for _, v in seen]
    # the law runs from the ramp on: its first target is the detected force, below f_d
    assert 0.0 < values[0] < f_d
    assert values[-1] == f_d
    # non-decreasing, at most rate x the control period per update
    steps = np.diff(values)
    assert steps.min() >= 0.0 and steps.max() <= rate * 1e-3 + 1e-12
    assert r.metrics["phase_s"]["ramp"] == pytest.approx((f_d - values[0]) / rate, abs=2e-3)
    seen.clear()
    plain = ff.run(sc, controller=eq7, set={"simulation.duration": 0.2, "metrics.from": 0})
    assert plain.status == "ok" and {v for _, v in seen} == {f_d}
