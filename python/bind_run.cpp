// fuzzyforce.Result, run: a scenario run to its end by the library's run_scenario, as the CLI's
// `fuzzyforce run` (metrics.json as a dict, timeseries.csv as numpy columns).
#include <cmath>
#include <exception>
#include <string>

#include "bindings.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/timeseries.hpp"

namespace fuzzyforce::python {

py::dict metrics_dict(const Metrics& m) {
  py::dict d;
  for (const auto& [k, v] : m.numeric()) {
    if (k == "separations" || k == "steps" || k == "reapproaches") {
      d[py::str(k)] = py::int_(static_cast<long long>(v));
    } else {
      d[py::str(k)] = py::float_(v);
    }
  }
  d["limit_cycle"] = py::bool_(m.limit_cycle);
  d["limit_cycle_amplitude_N"] = py::float_(m.limit_cycle_amplitude_N);
  d["limit_cycle_period_s"] = py::float_(m.limit_cycle_period_s);
  d["limit_cycle_t_s"] = py::float_(m.limit_cycle_t_s);
  // the keys metrics.json holds only when they apply (docs/outputs.md)
  if (m.phases) {
    py::dict phases;
    for (int i = 1; i < kPhaseCount; ++i) {
      phases[py::str(std::string(kPhaseNames[static_cast<std::size_t>(i)]))] =
          py::float_(m.phase_s[static_cast<std::size_t>(i)]);
    }
    d["phase_s"] = phases;
  }
  if (!m.warnings.empty()) d["warnings"] = m.warnings;
  if (!m.safety_stop_reason.empty()) d["safety_stop_reason"] = m.safety_stop_reason;
  d["plant_engine"] = m.plant_engine;
  d["status"] = m.status;
  d["failure"] = m.failure;
  return d;
}

namespace {

/// A finished run: metrics (the keys of metrics.json), status, and the timeseries.
struct PyResult {
  py::dict metrics;
  std::string status, failure;
  std::vector<std::string> warnings, columns;
  py::dict timeseries;
};

py::dict table_dict(const TimeseriesTable& t) {
  py::dict d;
  const std::size_t n = t.rows(), c = t.columns.size();
  for (std::size_t j = 0; j < c; ++j) {
    Array a(static_cast<py::ssize_t>(n));
    auto r = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) r(static_cast<py::ssize_t>(i)) = t.values[i * c + j];
    d[py::str(t.columns[j])] = a;
  }
  return d;
}

PyResult run_py(const py::object& scenario, const py::object& set,
                const std::optional<double>& sample_period, const py::object& controller) {
  PyScenario p = scenario_of(scenario, set);
  if (sample_period) {
    if (!(*sample_period >= p.sc.simulation.dt) || !std::isfinite(*sample_period)) {
      throw py::value_error(
          fmt::format("sample_period: expected a finite number >= simulation.dt ({} s), found {}",
                      p.sc.simulation.dt, *sample_period));
    }
    p.sc.output.sample_period = *sample_period;
  }
  std::shared_ptr<PythonControllerSlot> slot;
  std::unique_ptr<Controller> c = controller_of(controller, p.sc, slot);
  TimeseriesTable table;
  RunOptions opt;
  opt.table = &table;
  Metrics m;
  std::exception_ptr failure;
  {
    py::gil_scoped_release nogil;
    try {
      m = run_scenario(p.sc, opt, std::move(c));
    } catch (...) {
      failure = std::current_exception();
    }
  }
  // an exception of the Python controller first (it may have caused a ScenarioError: a start
  // state that cannot be simulated)
  if (slot) slot->rethrow();
  if (failure) std::rethrow_exception(failure);
  PyResult r;
  r.metrics = metrics_dict(m);
  r.status = m.status;
  r.failure = m.failure;
  r.warnings = m.warnings;
  r.columns = table.columns;
  r.timeseries = table_dict(table);
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<PyResult>(m, "Result", "A finished run (fuzzyforce.run).")
      .def_readonly("metrics", &PyResult::metrics,
                    "dict of the metrics.json keys (docs/outputs.md), numbers as float, "
                    "separations and steps as int, status and failure as str")
      .def_readonly("status", &PyResult::status,
                    "'ok', 'failed', 'safety_stop' or 'no_contact' (docs/outputs.md)")
      .def_readonly("failure", &PyResult::failure, "why the run failed ('' when ok)")
      .def_readonly("warnings", &PyResult::warnings, "load-time warnings (dt too coarse, ...)")
      .def_readonly("columns", &PyResult::columns, "the timeseries.csv columns, in order")
      .def_readonly("timeseries", &PyResult::timeseries,
                    "dict column -> numpy float64 array (one per row of timeseries.csv, the "
                    "same names and the same doubles)")
      .def(
          "to_pandas", [](const PyResult& r) { return to_pandas(r.timeseries); },
          "The timeseries as a pandas.DataFrame (ImportError without pandas).")
      .def("__repr__", [](const PyResult& r) {
        return fmt::format("<fuzzyforce.Result status={} rows={}>", r.status,
                           r.columns.empty() ? 0 : py::len(r.timeseries[py::str(r.columns[0])]));
      });

  m.def("run", &run_py, py::arg("scenario"), py::arg("set") = py::none(),
        py::arg("sample_period") = py::none(), py::arg("controller") = py::none(),
        R"(Run a scenario to its end (or to the first failing step), as `fuzzyforce run`.

    scenario:      a Scenario or the path of a scenario file.
    set:           overrides {"key.path": value}, applied on top (as --set).
    sample_period: s between timeseries rows (default output.sample_period).
    controller:    None (the scenario's controller) or a Python callable
                   f(ControlInput) -> tau (see Simulator).

Returns a Result: .metrics equals metrics.json and .timeseries timeseries.csv of the CLI, bit
for bit. A run that fails numerically returns status 'failed' (no exception); bad input raises
ScenarioError. The GIL is released while it runs.)");
}

}  // namespace fuzzyforce::python
