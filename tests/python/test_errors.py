"""Bad input raises fuzzyforce.ScenarioError with the CLI's one-line message."""

import pytest

from conftest import cli, source_path

IMPEDANCE = source_path("scenarios", "huang2003-impedance.yaml")


def cli_error(*args):
    p = cli(*args, check=False)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ")
    return lines[0][len("error: "):]


def test_missing_file(ff, tmp_path):
    path = str(tmp_path / "nope.yaml")
    with pytest.raises(ff.ScenarioError) as e:
        ff.load(path)
    assert str(e.value) == cli_error("run", path)
    assert isinstance(e.value, ValueError)


@pytest.mark.parametrize("key,value", [
    ("contact.stiffness", -1),
    ("contact.stifness", 1e5),           # a typo: did you mean
    ("controller.type", "fuzzy"),
    ("simulation.dt", "fast"),
    ("disturbances[3].magnitude", 2.0),
])
def test_bad_override(ff, key, value):
    with pytest.raises(ff.ScenarioError) as e:
        ff.load(IMPEDANCE, set={key: value})
    # the CLI's line, the override named as Python gives it
    cli_line = cli_error("run", IMPEDANCE, "--set", f"{key}={value}")
    assert str(e.value) == cli_line.replace("(from --set)", "(from set=)")
    assert "--set" not in str(e.value)
    # run() and Simulator() raise the same
    with pytest.raises(ff.ScenarioError) as e2:
        ff.run(IMPEDANCE, set={key: value})
    assert str(e2.value) == str(e.value)


def test_bad_file(ff, tmp_path):
    text = open(IMPEDANCE).read().replace("radius: 0.3\n  solid", "radius: -0.3\n  solid", 1)
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ff.ScenarioError) as e:
        ff.load(str(path))
    message = cli_error("run", str(path))
    assert str(e.value) == message and "surface.radius" in message
    with pytest.raises(ff.ScenarioError):
        ff.Simulator(str(path))


def test_bad_yaml(ff, tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("name: x\nrobot: [1, 2\n")
    with pytest.raises(ff.ScenarioError) as e:
        ff.load(str(path))
    assert str(e.value) == cli_error("run", str(path))


def test_controller_errors(ff):
    with pytest.raises(TypeError):
        ff.run(IMPEDANCE, controller=42)

    def wrong_size(ci):
        return [0.0, 0.0, 0.0]

    with pytest.raises(ValueError, match="expected it to return 2 joint torques"):
        ff.run(IMPEDANCE, set={"simulation.duration": 0.01, "metrics.from": 0.0}, controller=wrong_size)

    class Boom(Exception):
        pass

    def boom(ci):
        if ci.t > 0.005:
            raise Boom("at %g" % ci.t)
        return [0.0, 0.0]

    with pytest.raises(Boom) as e:
        ff.run(IMPEDANCE, set={"simulation.duration": 0.01, "metrics.from": 0.0}, controller=boom)
    # its own exception, with a note (Python >= 3.11) of when it raised and on what input
    if hasattr(e.value, "add_note"):
        notes = getattr(e.value, "__notes__", [])
        assert len(notes) == 1 and notes[0].startswith("raised by the Python controller at t = ")
        assert "given q = [" in notes[0] and "dq = [" in notes[0] and "force = [" in notes[0]
    sim = ff.Simulator(IMPEDANCE, controller=boom, set={"simulation.duration": 0.01, "metrics.from": 0.0})
    with pytest.raises(Boom):
        sim.run()
    assert sim.t > 0.005 - 1e-12


def test_controller_returning_nan_is_named(ff):
    # the callable is blamed, with the time and the input it was given, not the scenario
    def nan_after(ci):
        return [float("nan"), 0.0] if ci.t > 0.003 else [0.0, 0.0]

    short = {"simulation.duration": 0.01, "metrics.from": 0.0}
    with pytest.raises(ValueError) as e:
        ff.run(IMPEDANCE, set=short, controller=nan_after)
    message = str(e.value)
    assert not isinstance(e.value, ff.ScenarioError), message
    assert message.startswith("controller: returned a torque that is not finite, [nan, 0]"), message
    t = float(message.split("at t = ")[1].split(" s")[0])
    assert 0.003 < t < 0.0045, message
    assert "given q = [" in message and "force = [" in message
    sim = ff.Simulator(IMPEDANCE, controller=nan_after, set=short)
    with pytest.raises(ValueError, match="not finite"):
        sim.run()


def test_two_keys_that_go_together_are_named(ff):
    # shortening the run below metrics.from: the error says to set both
    with pytest.raises(ff.ScenarioError) as e:
        ff.load(IMPEDANCE, set={"simulation.duration": 0.2})
    assert "metrics.from" in str(e.value)
    assert "set both, e.g. simulation.duration=0.2 and metrics.from=0" in str(e.value)
    ff.load(IMPEDANCE, set={"simulation.duration": 0.2, "metrics.from": 0.0})


def test_failed_run_is_a_status(ff):
    # a torque law that throws the arm away: the run fails numerically, no exception
    r = ff.run(IMPEDANCE, set={"simulation.duration": 0.5, "metrics.from": 0.0},
               controller=lambda ci: [1e9, -1e9])
    assert r.status == "failed" and r.failure and r.metrics["status"] == "failed"
    sim = ff.Simulator(IMPEDANCE, controller=lambda ci: [1e9, -1e9],
                       set={"simulation.duration": 0.5, "metrics.from": 0.0})
    with pytest.raises(ff.SimulationError):
        sim.run()
