// fuzzyforce.sweep, margin: a sweep file run by the library's run_sweep (its rows taken in
// memory as typed columns, sweep/table.hpp) and the contact-retention margin (sim/margin.hpp).
#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <filesystem>
#include <string>

#include "bindings.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sweep/runner.hpp"
#include "fuzzyforce/sweep/spec.hpp"
#include "fuzzyforce/sweep/table.hpp"

namespace fuzzyforce::python {

namespace {

namespace fs = std::filesystem;

// numpy's longlong / ulonglong / double, as the module has always returned
template <class T, class V>
py::array_t<T> numpy_array(const std::vector<V>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// a column as int64 / uint64 / float64 (empty cells NaN) or a list of str, as typed by the library
py::object column_object(const SweepColumn& c) {
  switch (c.type) {
    case SweepColumn::Type::kInteger:
      return numpy_array<long long>(c.integers);
    case SweepColumn::Type::kUnsigned:
      return numpy_array<unsigned long long>(c.unsigneds);
    case SweepColumn::Type::kNumber:
      return numpy_array<double>(c.numbers);
    case SweepColumn::Type::kText:
      break;
  }
  py::list l;
  for (const auto& t : c.texts) l.append(t);
  return l;
}

py::object sweep_py(const std::string& path, int jobs, const std::optional<std::string>& out,
                    bool pandas, std::size_t max_runs) {
  const SweepSpec spec = load_sweep(path);
  SweepOptions opt;
  opt.jobs = jobs;
  opt.plot = false;
  opt.progress = ProgressStyle::kNone;
  opt.max_runs = max_runs;
  std::vector<std::vector<SweepCell>> rows;
  opt.rows = &rows;
  std::string tmp;
  if (out) {
    opt.out_dir = *out;
    opt.force = true;
  } else {
    std::string templ = (fs::temp_directory_path() / "fuzzyforce-sweep-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) {
      throw std::runtime_error("sweep: cannot create a temporary folder");
    }
    tmp = opt.out_dir = templ;
    opt.force = true;
  }
  try {
    py::gil_scoped_release nogil;
    run_sweep(spec, opt);
  } catch (...) {
    if (!tmp.empty()) fs::remove_all(tmp);
    throw;
  }
  if (!tmp.empty()) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  py::dict table;
  for (const SweepColumn& c : sweep_columns(spec.columns(), rows)) {
    table[py::str(c.name)] = column_object(c);
  }
  if (pandas) return to_pandas(table);
  return table;
}

py::dict margin_py(const py::object& scenario, const py::object& set, std::size_t disturbance,
                   double rel_tol, double first_guess, double max_magnitude, double settle) {
  const PyScenario p = scenario_of(scenario, set);
  MarginOptions o;
  o.disturbance = disturbance;
  o.rel_tol = rel_tol;
  o.first_guess = first_guess;
  o.max_magnitude = max_magnitude;
  o.settle = settle;
  MarginResult r;
  {
    py::gil_scoped_release nogil;
    r = contact_margin(p.sc, o);
  }
  py::dict d;
  d["margin"] = r.margin;
  d["low"] = r.low;
  d["high"] = r.high;
  d["bracketed"] = r.bracketed;
  d["opens_without_disturbance"] = r.opens_without_disturbance;
  d["runs"] = r.runs;
  d["failed"] = r.failed;
  return d;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("sweep", &sweep_py, py::arg("path"), py::arg("jobs") = 2, py::arg("out") = py::none(),
        py::arg("pandas") = false, py::arg("max_runs") = 0,
        R"(Run a sweep file (docs/sweeps.md), as `fuzzyforce sweep PATH --jobs JOBS --no-plot`.

    out:      folder for results.csv (default: a temporary one, removed afterwards).
    pandas:   return a pandas.DataFrame instead of a dict.
    max_runs: stop after this many runs (0: all).

Returns the results table: dict column -> numpy array (int64 / uint64 / float64, empty cells
NaN) or a list of str for text columns (status, controller.type). GIL released.)");

  m.def("margin", &margin_py, py::arg("scenario"), py::arg("set") = py::none(),
        py::arg("disturbance") = 0, py::arg("rel_tol") = 0.01, py::arg("first_guess") = 2.0,
        py::arg("max_magnitude") = 4096.0, py::arg("settle") = 2.0,
        R"(The contact-retention margin: the smallest magnitude (N) of disturbance pulse
`disturbance` that opens the contact, by bracketing and bisection to rel_tol.

Returns {"margin", "low", "high", "bracketed", "opens_without_disturbance", "runs", "failed"}.
GIL released.)");
}

}  // namespace fuzzyforce::python
