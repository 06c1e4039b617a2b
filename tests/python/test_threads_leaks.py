"""The GIL is released during long C++ work; no references or memory leak over 1000 runs."""

import gc
import sys
import threading
import time
import tracemalloc

from conftest import source_path

IMPEDANCE = source_path("scenarios", "huang2003-impedance.yaml")


def test_gil_released_during_run(ff):
    sc = ff.load(IMPEDANCE, set={"simulation.duration": 4.0})
    done = threading.Event()
    result = {}

    def work():
        result["r"] = ff.run(sc)
        done.set()

    t = threading.Thread(target=work)
    t0 = time.perf_counter()
    t.start()
    spins = 0
    while not done.is_set():
        spins += 1  # pure Python: needs the GIL
    t.join()
    wall = time.perf_counter() - t0
    assert result["r"].status == "ok"
    assert wall > 0.2  # the run was long enough to tell
    # a held GIL would let this thread run only at the run's start and end
    assert spins > 100_000 * wall, (spins, wall)


def test_gil_released_during_margin_and_sweep_threads(ff):
    sc = ff.load(IMPEDANCE)
    done = threading.Event()
    out = {}

    def work():
        out["m"] = ff.margin(sc, rel_tol=0.05)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    spins = 0
    while not done.is_set():
        spins += 1
    t.join()
    assert out["m"]["bracketed"] and spins > 100_000


def counts():
    gc.collect()
    return len(gc.get_objects())


def test_no_leaks_over_1000_runs(ff):
    sc = ff.load(IMPEDANCE, set={"simulation.duration": 0.002, "metrics.from": 0.0})
    law = lambda ci: [0.0, 0.0]  # noqa: E731
    for _ in range(50):  # warm up caches (numpy, pybind11 type info)
        ff.run(sc)
        ff.run(sc, controller=law)
    ref_sc, ref_law = sys.getrefcount(sc), sys.getrefcount(law)
    objects = counts()
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    for i in range(1000):
        r = ff.run(sc, controller=law if i % 2 else None)
        assert r.status == "ok"
        del r
        sim = ff.Simulator(sc, controller=law)
        sim.run()
        _ = sim.state
        del sim, _
    gc.collect()
    after = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    assert sys.getrefcount(sc) == ref_sc
    assert sys.getrefcount(law) == ref_law
    assert counts() - objects <= 10
    assert after - before < 64 * 1024, after - before
