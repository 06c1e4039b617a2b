// The Python module `fuzzyforce` (pybind11): scenarios, runs, a steppable simulator with a
// controller written in Python, the arm models, the fuzzy engine, sweeps and margins. Every
// number comes from the C++ library; this file registers the errors and calls the parts
// (python/bind_*.cpp, declared in python/bindings.hpp), which only convert (docs/python.md).
//
// Threads: run, sweep, margin and Simulator.run release the GIL around the C++ work; a Python
// controller re-takes it for each update. Errors: fuzzyforce::ScenarioError becomes
// fuzzyforce.ScenarioError (a ValueError) with the CLI's one-line message (without "error: "),
// an override named `set=` instead of `--set`.

#include "bindings.hpp"

namespace py = pybind11;
using namespace fuzzyforce;

PYBIND11_MODULE(fuzzyforce, m) {
  m.doc() = R"(fuzzyforce: unidirectional force control of constrained robot manipulators.

The C++ library of Huang, Ge and Lee (2003) and its extensions, from Python: load and run
scenario files (numpy timeseries, the metrics of metrics.json), step a simulation with a
controller written in Python, the arm models (M, C dq, G, J), the fuzzy rule engine, sweeps and
contact-retention margins. See docs/python.md.

    import fuzzyforce as ff
    r = ff.run("scenarios/huang2003-fuzzy.yaml", set={"contact.stiffness": 1e5})
    r.metrics["min_normal_force_N"], r.timeseries["fn"]
)";
  m.attr("__version__") = "0.1.0";

  auto& scenario_error =
      py::register_exception<ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  scenario_error.attr("__doc__") =
      "Bad input: a scenario (or sweep, URDF) that cannot be loaded, built or simulated. str(e) is "
      "the CLI's one-line message `FILE:LINE: key.path: expected ..., found ...` (the CLI prints "
      "it after 'error: ').";
  // the same line as the CLI's, but an override is named as Python gives it (set=, not --set)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      const std::string message =
          e.structured() && e.parts().from_set ? format_error(e.parts(), "set=") : e.what();
      py::object type = py::module_::import("fuzzyforce").attr("ScenarioError");
      PyErr_SetString(type.ptr(), message.c_str());
    }
  });
  auto& simulation_error =
      py::register_exception<python::SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  simulation_error.attr("__doc__") =
      "A simulation step failed numerically; str(e) is the probable cause (the metrics' failure).";

  python::bind_scenario(m);
  python::bind_run(m);
  python::bind_simulator(m);
  python::bind_robot(m);
  python::bind_fuzzy(m);
  python::bind_sweep(m);
}
