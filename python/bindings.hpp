#pragma once
// Private to the Python module `fuzzyforce` (not installed): what its parts share. Each part
// python/bind_X.cpp exposes one area with bind_X(m), called in order from
// fuzzyforce_module.cpp; the conversions they share live in convert.cpp, the controller written in
// Python in python_controller.cpp. Every number comes from the C++ library: the parts convert
// and never compute (docs/python.md).

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzyforce/contact/registry.hpp"
#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/scenario/loader.hpp"

#include "fuzzyforce/sim/metrics.hpp"

namespace fuzzyforce::python {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// ---- the parts, in the order the module calls them (a class before the functions that name it)
void bind_scenario(py::module_& m);   ///< Scenario, load, loads
void bind_run(py::module_& m);        ///< Result, run
void bind_simulator(py::module_& m);  ///< ControlInput, State, Simulator
void bind_robot(py::module_& m);      ///< Robot, robot
void bind_fuzzy(py::module_& m);      ///< RuleBase, rule_base
void bind_sweep(py::module_& m);      ///< sweep, margin

// ---- conversions (convert.cpp)

/// A vector (Eigen or std) as a 1-D float64 array.
template <class V>
Array vector_array(const V& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  auto r = a.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(v.size()); ++i) r(i) = v[i];
  return a;
}

/// A matrix as a 2-D float64 array.
template <class M>
Array matrix_array(const M& m) {
  Array a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  }
  return a;
}

/// A 1-D sequence of `n` numbers (numpy array, list, tuple) as a joint vector; ValueError
/// naming `what` otherwise.
VectorQ joint_vector(const py::handle& obj, int n, const char* what);

/// The `set=` argument (None or a dict {"key.path": value}) as --set overrides.
std::vector<Override> overrides_of(const py::object& set);

/// A dict of columns as a pandas.DataFrame (ImportError without pandas).
py::object to_pandas(const py::dict& columns);
/// metrics.json as a dict (docs/outputs.md): the numbers, the supervisor's keys when they apply,
/// status and failure (bind_run.cpp).
py::dict metrics_dict(const Metrics& m);

// ---- scenarios (bind_scenario.cpp)

/// A loaded, validated scenario with the text and overrides it came from (for to_dict).
struct PyScenario {
  Scenario sc;
  std::string text;
  std::vector<Override> overrides;
};

/// A Scenario or a path (with the overrides of `set` applied to a copy of either).
PyScenario scenario_of(const py::object& obj, const py::object& set);

// ---- a controller written in Python (python_controller.cpp)

/// What a Python controller leaves behind for the caller: its first exception, its call count.
/// Shared, so that it outlives the simulator that owned the controller.
struct PythonControllerSlot {
  std::optional<py::error_already_set> error;
  long calls = 0;
  /// Re-raise a kept Python exception (with the GIL held), once.
  void rethrow();
};

/// What a Python controller is called with: a copy of the C++ ControlInput (numpy arrays).
struct PyControlInput {
  ControlInput in;
  double f_d = 0.0;  ///< the desired normal force now (force.desired, or the supervisor's ramp)
};

/// The C++ controller of `controller`: None gives nullptr (the scenario's own) and a null slot;
/// a callable f(ControlInput) -> tau a controller calling it, with its slot. TypeError otherwise.
std::unique_ptr<Controller> controller_of(const py::object& controller, const Scenario& sc,
                                          std::shared_ptr<PythonControllerSlot>& slot);

// ---- errors the module registers (fuzzyforce_module.cpp)

/// fuzzyforce.SimulationError: a simulation step failed numerically.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fuzzyforce::python
