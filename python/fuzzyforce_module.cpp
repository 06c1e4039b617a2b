// The Python module `fuzzyforce` (pybind11): scenarios, runs, a steppable simulator with a
// controller written in Python, the arm models, the fuzzy engine, sweeps and margins. Every
// number comes from the C++ library; this file only converts (docs/python.md).
//
// Threads: run, sweep, margin and Simulator.run release the GIL around the C++ work; a Python
// controller re-takes it for each update. Errors: fuzzyforce::ScenarioError becomes
// fuzzyforce.ScenarioError (a ValueError) with the CLI's one-line message (without "error: ").

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <exception>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/fuzzy/fll.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/scenario/detail/tree.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "fuzzyforce/sim/timeseries.hpp"
#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/sweep/runner.hpp"
#include "fuzzyforce/sweep/spec.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace fuzzyforce;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// ---------------------------------------------------------------------------------------------
// conversions

template <class V>
Array vector_array(const V& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  auto r = a.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(v.size()); ++i) r(i) = v[i];
  return a;
}

template <class M>
Array matrix_array(const M& m) {
  Array a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  }
  return a;
}

// a 1-D sequence of `n` numbers (numpy array, list, tuple) as a joint vector
VectorQ joint_vector(const py::handle& obj, int n, const char* what) {
  const Array a = Array::ensure(obj);
  if (!a || a.ndim() != 1 || a.shape(0) != n) {
    throw py::value_error(fmt::format("{}: expected {} numbers (one per joint), found {}", what, n,
                                      py::str(py::repr(obj)).cast<std::string>()));
  }
  VectorQ v(n);
  const auto r = a.unchecked<1>();
  for (int i = 0; i < n; ++i) v[i] = r(i);
  return v;
}

// a Python value as the text of a --set override (YAML): floats in their shortest round-trip
// form (repr), so `set={"k": 1e5}` and `--set k=1e5` give the same double
std::string override_text(const py::handle& v) {
  if (v.is_none()) return "null";
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) {
    return py::str(py::repr(v)).cast<std::string>();
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::dict>(v)) {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, x] : v.cast<py::dict>()) {
      out += (first ? "" : ", ") + py::str(k).cast<std::string>() + ": " + override_text(x);
      first = false;
    }
    return out + "}";
  }
  if (py::isinstance<py::sequence>(v) || py::isinstance<py::array>(v)) {
    std::string out = "[";
    bool first = true;
    for (const auto& x : v) {
      out += (first ? "" : ", ") + override_text(x);
      first = false;
    }
    return out + "]";
  }
  return py::str(v).cast<std::string>();
}

std::vector<Override> overrides_of(const py::object& set) {
  std::vector<Override> out;
  if (set.is_none()) return out;
  if (!py::isinstance<py::dict>(set)) {
    throw py::type_error("set: expected a dict {\"key.path\": value}, e.g. {\"contact.stiffness\": 1e5}");
  }
  for (const auto& [k, v] : set.cast<py::dict>()) {
    out.push_back(parse_override(py::str(k).cast<std::string>() + "=" + override_text(v)));
  }
  return out;
}

// a YAML node as Python: maps as dicts (file order), lists, plain scalars as bool / int /
// float / None when they read as one, everything else as str
py::object tree_object(const detail::TreeNode& n) {
  using K = detail::TreeNode::Kind;
  switch (n.kind) {
    case K::kNull: return py::none();
    case K::kList: {
      py::list l;
      for (const auto& item : n.items) l.append(tree_object(item));
      return l;
    }
    case K::kMap: {
      py::dict d;
      for (const auto& e : n.entries) d[py::str(e.key)] = tree_object(e.value);
      return d;
    }
    case K::kScalar: break;
  }
  if (n.plain) {
    const std::string& t = n.text;
    if (t == "true" || t == "True" || t == "TRUE") return py::bool_(true);
    if (t == "false" || t == "False" || t == "FALSE") return py::bool_(false);
    if (t == "null" || t == "~" || t == "Null" || t == "NULL") return py::none();
    long long i = 0;
    const char* b = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(b, t.data() + t.size(), i);
    if (!t.empty() && ec == std::errc() && end == t.data() + t.size()) return py::int_(i);
    if (const auto v = detail::parse_number(n)) return py::float_(*v);
  }
  return py::str(n.text);
}

// ---------------------------------------------------------------------------------------------
// Scenario

/// A loaded, validated scenario with the text and overrides it came from (for to_dict).
struct PyScenario {
  Scenario sc;
  std::string text;
  std::vector<Override> overrides;
};

PyScenario load_py(const std::string& path, const py::object& set) {
  PyScenario p;
  p.overrides = overrides_of(set);
  p.sc = load_scenario(path, p.overrides);
  p.text = detail::read_scenario_file(path);
  return p;
}

PyScenario loads_py(const std::string& text, const std::string& source, const py::object& set) {
  PyScenario p;
  p.overrides = overrides_of(set);
  p.sc = load_scenario_from_string(text, source, p.overrides);
  p.text = text;
  return p;
}

// a Scenario or a path (with overrides applied to a copy of either)
PyScenario scenario_of(const py::object& obj, const py::object& set) {
  if (py::isinstance<PyScenario>(obj)) {
    const PyScenario& given = obj.cast<const PyScenario&>();
    if (set.is_none()) return given;
    std::vector<Override> ov = given.overrides;
    for (auto& o : overrides_of(set)) ov.push_back(std::move(o));
    PyScenario p;
    p.sc = load_scenario_from_string(given.text, given.sc.source, ov);
    p.text = given.text;
    p.overrides = std::move(ov);
    return p;
  }
  if (py::isinstance<py::str>(obj) || py::hasattr(obj, "__fspath__")) {
    return load_py(py::str(obj).cast<std::string>(), set);
  }
  throw py::type_error("expected a fuzzyforce.Scenario or the path of a scenario file");
}

py::dict scenario_dict(const PyScenario& p) {
  detail::TreeNode root = detail::parse_document(p.text, p.sc.source);
  for (const Override& o : p.overrides) detail::apply_override(root, o, p.sc.source);
  return tree_object(root).cast<py::dict>();
}

// ---------------------------------------------------------------------------------------------
// a controller written in Python

/// What a Python controller is called with: a copy of the C++ ControlInput (numpy arrays).
struct PyControlInput {
  ControlInput in;
};

/// What a Python controller leaves behind for the caller: its first exception, its call count.
/// Shared, so that it outlives the simulator that owned the controller.
struct PythonControllerSlot {
  std::optional<py::error_already_set> error;
  long calls = 0;
  /// Re-raise a kept Python exception (with the GIL held), once.
  void rethrow() {
    if (!error) return;
    py::error_already_set e = std::move(*error);
    error.reset();
    throw e;
  }
};

/// A Controller whose update() calls a Python callable f(ControlInput) -> tau with the GIL
/// re-taken. An exception in Python is kept in the slot (and re-raised by whoever ran the
/// simulation) and the update returns kNonFinite, which stops the run. Unlike the built-in
/// controllers its update allocates (the Python call does).
class PythonController final : public Controller {
 public:
  PythonController(py::object f, int dof, std::shared_ptr<PythonControllerSlot> slot)
      : f_(std::move(f)), dof_(dof), slot_(std::move(slot)) {
    if (py::hasattr(f_, "advance")) advance_ = f_.attr("advance");
    if (py::hasattr(f_, "reset")) reset_ = f_.attr("reset");
  }
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    f_ = py::object();
    advance_ = py::object();
    reset_ = py::object();
  }

  void activate() noexcept override {
    if (!reset_ || slot_->error) return;
    py::gil_scoped_acquire gil;
    try {
      reset_();
    } catch (py::error_already_set& e) {
      keep(e);
    }
  }
  void advance(double dt) noexcept override {
    if (!advance_ || slot_->error) return;
    py::gil_scoped_acquire gil;
    try {
      advance_(dt);
    } catch (py::error_already_set& e) {
      keep(e);
    }
  }
  Status update(const ControlInput& in, ControlOutput& out) noexcept override {
    out.tau.setZero();
    if (slot_->error) return Status::kNonFinite;
    py::gil_scoped_acquire gil;
    try {
      ++slot_->calls;
      const py::object r = f_(PyControlInput{in});
      const Array a = Array::ensure(r);
      if (!a || a.ndim() != 1 || a.shape(0) != dof_) {
        PyErr_Clear();  // Array::ensure's own conversion error, if any
        const std::string message =
            fmt::format("controller: expected it to return {} joint torques (N m), found {}",
                        dof_, py::str(py::repr(r)).cast<std::string>());
        PyErr_SetString(PyExc_ValueError, message.c_str());
        throw py::error_already_set();
      }
      const auto v = a.unchecked<1>();
      for (int i = 0; i < dof_; ++i) out.tau[i] = v(i);
      out.d_m = out.k_m = out.s = 0.0;
      out.f_m = in.force.size() == in.normal.size() ? in.normal.dot(in.force) : 0.0;
      if (!out.tau.allFinite()) {
        out.tau.setZero();
        return Status::kNonFinite;
      }
      return Status::kOk;
    } catch (py::error_already_set& e) {
      keep(e);
    } catch (const std::exception& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
      py::error_already_set kept;
      keep(kept);
    }
    out.tau.setZero();
    return Status::kNonFinite;
  }
  const char* type_name() const noexcept override { return "python"; }
  GainRange gain_range() const noexcept override {
    // nothing known about the law: no impedance warning; the contact sees the arm's own mass
    const double inf = std::numeric_limits<double>::infinity();
    return {0.0, 0.0, inf, inf};
  }

 private:
  void keep(py::error_already_set& e) noexcept {
    if (!slot_->error) slot_->error.emplace(std::move(e));
  }
  py::object f_, advance_, reset_;
  int dof_;
  std::shared_ptr<PythonControllerSlot> slot_;
};

// the C++ controller of `controller` (None: the scenario's own, and a null slot)
std::unique_ptr<Controller> controller_of(const py::object& controller, const Scenario& sc,
                                          std::shared_ptr<PythonControllerSlot>& slot) {
  slot.reset();
  if (controller.is_none()) return nullptr;
  if (!PyCallable_Check(controller.ptr())) {
    throw py::type_error("controller: expected None or a callable f(ControlInput) -> tau");
  }
  const int dof = make_robot(sc.robot)->dof();
  slot = std::make_shared<PythonControllerSlot>();
  return std::make_unique<PythonController>(controller, dof, slot);
}

// ---------------------------------------------------------------------------------------------
// Result

py::dict metrics_dict(const Metrics& m) {
  py::dict d;
  for (const auto& [k, v] : m.numeric()) {
    if (k == "separations" || k == "steps") {
      d[py::str(k)] = py::int_(static_cast<long long>(v));
    } else {
      d[py::str(k)] = py::float_(v);
    }
  }
  d["status"] = m.status;
  d["failure"] = m.failure;
  return d;
}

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

py::object to_pandas(const py::dict& columns) {
  py::module_ pd;
  try {
    pd = py::module_::import("pandas");
  } catch (py::error_already_set&) {
    throw py::import_error("to_pandas: pandas is not installed (apt-get install python3-pandas)");
  }
  return pd.attr("DataFrame")(columns);
}

PyResult run_py(const py::object& scenario, const py::object& set,
                const std::optional<double>& sample_period, const py::object& controller) {
  PyScenario p = scenario_of(scenario, set);
  if (sample_period) {
    if (!(*sample_period >= p.sc.simulation.dt) || !std::isfinite(*sample_period)) {
      throw py::value_error(fmt::format(
          "sample_period: expected a finite number >= simulation.dt ({} s), found {}",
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

// ---------------------------------------------------------------------------------------------
// Simulator

/// The state at one instant, copied out of the simulator.
struct PyState {
  double t = 0.0, fn = 0.0, delta = 0.0;
  long step = 0;
  bool contact = false, saturated = false;
  Array q, dq, x, xdot, force, normal, tau, x_d;
};

PyState state_of(const Simulator& s) {
  const SimSample& a = s.sample();
  PyState st;
  st.t = a.t;
  st.fn = a.fn;
  st.delta = a.delta;
  st.step = s.step_index();
  st.contact = a.fn > 0.0;
  st.saturated = a.saturated;
  st.q = vector_array(a.q);
  st.dq = vector_array(a.dq);
  st.x = vector_array(a.x);
  st.xdot = vector_array(a.xdot);
  st.force = vector_array(a.force);
  st.normal = vector_array(a.normal);
  st.tau = vector_array(a.tau);
  st.x_d = vector_array(a.ref.x);
  return st;
}

class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A steppable simulation of one scenario, with the scenario's controller or a Python one.
class PySimulator {
 public:
  PySimulator(const py::object& scenario, const py::object& controller, const py::object& set)
      : p_(scenario_of(scenario, set)), controller_obj_(controller) {
    std::unique_ptr<Controller> c = controller_of(controller, p_.sc, slot_);
    try {
      sim_ = std::make_unique<Simulator>(p_.sc, std::move(c));
    } catch (...) {
      if (slot_) slot_->rethrow();
      throw;
    }
    if (slot_) slot_->rethrow();
    start_ = sim_->snapshot();
  }

  void step() {
    Status st;
    {
      py::gil_scoped_release nogil;
      st = sim_->step();
    }
    check(st);
  }

  void run(const std::optional<double>& until) {
    const long n = until ? std::min(sim_->total_steps(),
                                    static_cast<long>(std::llround(*until / sim_->dt())))
                         : sim_->total_steps();
    Status st = Status::kOk;
    {
      py::gil_scoped_release nogil;
      while (sim_->step_index() < n) {
        st = sim_->step();
        if (st != Status::kOk) break;
      }
    }
    check(st);
  }

  void reset() {
    // the simulator and a built-in controller's state (the snapshot holds both); a Python
    // controller's own state through its reset()
    sim_->restore(start_);
    failed_ = false;
    if (slot_) {
      slot_->error.reset();
      if (py::hasattr(controller_obj_, "reset")) controller_obj_.attr("reset")();
    }
  }

  PyState state() const { return state_of(*sim_); }
  const Simulator& sim() const { return *sim_; }
  const PyScenario& scenario() const { return p_; }
  long calls() const { return slot_ ? slot_->calls : 0; }

 private:
  void check(Status st) {
    if (slot_) slot_->rethrow();
    if (st != Status::kOk) {
      failed_ = true;
      throw SimulationError(sim_->failure().empty() ? std::string(to_string(st))
                                                    : sim_->failure());
    }
  }
  PyScenario p_;
  py::object controller_obj_;
  std::shared_ptr<PythonControllerSlot> slot_;
  std::unique_ptr<Simulator> sim_;
  Simulator::Snapshot start_;
  bool failed_ = false;
};

// ---------------------------------------------------------------------------------------------
// robot models

struct PyRobot {
  std::shared_ptr<const RobotModel> model;
};

bool looks_like_urdf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError(
        fmt::format("{}: expected a URDF or scenario file, found no readable file", path));
  }
  char c = 0;
  int n = 0;
  while (in.get(c) && n++ < 4096) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0xEF || u == 0xBB || u == 0xBF || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      continue;
    }
    return c == '<';
  }
  return false;
}

PyRobot robot_py(const py::object& what, const std::optional<std::string>& base,
                 const std::optional<std::string>& tip, const std::optional<std::string>& task,
                 const std::optional<std::vector<double>>& gravity) {
  RobotSpec spec;
  std::string source;
  if (py::isinstance<PyScenario>(what)) {
    spec = what.cast<const PyScenario&>().sc.robot;
    source = what.cast<const PyScenario&>().sc.source;
  } else {
    source = py::str(what).cast<std::string>();
    if (looks_like_urdf(source)) {
      spec.type = "urdf";
      spec.file = source;
      if (!base || !tip) {
        throw ScenarioError(fmt::format(
            "{}: robot: expected base= and tip= (the links the chain starts from and the tool is "
            "attached to) with a URDF file",
            source));
      }
      spec.task = TaskKind::kPose;
      spec.gravity = urdf_default_gravity();
    } else {
      spec = load_scenario(source).robot;
    }
  }
  if (base) spec.base = *base;
  if (tip) spec.tip = *tip;
  if (task) {
    const std::vector<std::string>& names = task_names();
    std::size_t i = 0;
    while (i < names.size() && names[i] != *task) ++i;
    if (i == names.size()) {
      throw ScenarioError(fmt::format("task: expected one of planar, position, pose, found '{}'",
                                      *task));
    }
    spec.task = static_cast<TaskKind>(i);
  }
  if (gravity) spec.gravity = *gravity;
  try {
    return PyRobot{make_robot(spec)};
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(fmt::format("{}: {}", source, e.what()));
  }
}

py::dict compute_py(const PyRobot& r, const py::object& q, const py::object& dq) {
  const RobotModel& m = *r.model;
  const VectorQ qv = joint_vector(q, m.dof(), "q");
  const VectorQ dqv = dq.is_none() ? VectorQ::Zero(m.dof()) : joint_vector(dq, m.dof(), "dq");
  RobotData d = make_data(m);
  m.compute(qv, dqv, d);
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  m.tool_frame(qv, p, R);
  py::dict out;
  out["M"] = matrix_array(d.M);
  out["c"] = vector_array(d.c);
  out["g"] = vector_array(d.g);
  out["J"] = matrix_array(d.J);
  out["Jdot_dq"] = vector_array(d.Jdot_dq);
  out["x"] = vector_array(p);
  out["R"] = matrix_array(R);
  out["x_task"] = vector_array(d.x);
  out["xdot"] = vector_array(d.xdot);
  out["kinetic_energy"] = m.kinetic_energy(qv, dqv);
  out["potential_energy"] = m.potential_energy(qv);
  return out;
}

// ---------------------------------------------------------------------------------------------
// rule bases

struct PyRuleBase {
  std::shared_ptr<fuzzy::RuleBase> rb;
};

template <class Term>
Term term_of(const std::string& word, const std::vector<std::pair<const char*, Term>>& names,
             const std::string& where) {
  for (const auto& [n, t] : names) {
    if (word == n) return t;
  }
  std::string options;
  for (const auto& [n, t] : names) options += (options.empty() ? "" : ", ") + std::string(n);
  throw py::value_error(fmt::format("{}: expected one of {}, found '{}'", where, options, word));
}

PyRuleBase rule_base_py(const py::object& scenario, const py::object& inputs,
                        const py::object& outputs, const py::object& rules) {
  if (!scenario.is_none()) {
    const PyScenario p = scenario_of(scenario, py::none());
    try {
      return PyRuleBase{std::make_shared<fuzzy::RuleBase>(make_rule_base(p.sc.controller))};
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(fmt::format("{}: {}", p.sc.source, e.what()));
    }
  }
  if (inputs.is_none() || outputs.is_none() || rules.is_none()) {
    throw py::type_error(
        "rule_base: expected a scenario (its controller's rule base) or inputs=, outputs= and "
        "rules=");
  }
  std::vector<fuzzy::InputSpec> in;
  for (const auto& i : inputs) {
    fuzzy::InputSpec s;
    if (py::isinstance<py::str>(i)) {
      s.name = i.cast<std::string>();
    } else {
      const py::dict d = i.cast<py::dict>();
      s.name = d["name"].cast<std::string>();
      if (d.contains("k_p")) s.k_p = d["k_p"].cast<double>();
      if (d.contains("k_n")) s.k_n = d["k_n"].cast<double>();
    }
    in.push_back(s);
  }
  std::vector<fuzzy::OutputSpec> out;
  for (const auto& o : outputs) {
    const py::dict d = o.cast<py::dict>();
    fuzzy::OutputSpec s;
    s.name = d["name"].cast<std::string>();
    s.c_small = d["small"].cast<double>();
    s.c_medium = d["medium"].cast<double>();
    s.c_big = d["big"].cast<double>();
    out.push_back(s);
  }
  const std::vector<std::pair<const char*, fuzzy::InputTerm>> in_terms{
      {"any", fuzzy::InputTerm::kAny},
      {"positive", fuzzy::InputTerm::kPositive},
      {"negative", fuzzy::InputTerm::kNegative}};
  const std::vector<std::pair<const char*, fuzzy::OutputTerm>> out_terms{
      {"small", fuzzy::OutputTerm::kSmall},
      {"medium", fuzzy::OutputTerm::kMedium},
      {"big", fuzzy::OutputTerm::kBig}};
  std::vector<fuzzy::RuleSpec> rs;
  std::size_t k = 0;
  for (const auto& r : rules) {
    const py::sequence pair = r.cast<py::sequence>();
    if (pair.size() != 2) {
      throw py::value_error(fmt::format(
          "rules[{}]: expected (antecedents, consequents), two lists of term names", k));
    }
    fuzzy::RuleSpec spec;
    for (const auto& a : pair[0]) {
      spec.antecedents.push_back(
          term_of(a.cast<std::string>(), in_terms, fmt::format("rules[{}] antecedent", k)));
    }
    for (const auto& c : pair[1]) {
      spec.consequents.push_back(
          term_of(c.cast<std::string>(), out_terms, fmt::format("rules[{}] consequent", k)));
    }
    rs.push_back(std::move(spec));
    ++k;
  }
  return PyRuleBase{std::make_shared<fuzzy::RuleBase>(std::move(in), std::move(out), std::move(rs))};
}

py::dict evaluate_py(const PyRuleBase& r, const py::object& inputs, bool strengths) {
  const fuzzy::RuleBase& rb = *r.rb;
  std::vector<double> x(rb.n_inputs(), 0.0);
  if (py::isinstance<py::dict>(inputs)) {
    const py::dict d = inputs.cast<py::dict>();
    for (const auto& [k, v] : d) {
      const std::string name = py::str(k).cast<std::string>();
      const std::size_t i = rb.input_index(name);
      if (i == rb.n_inputs()) throw py::key_error(fmt::format("evaluate: no input '{}'", name));
      x[i] = v.cast<double>();
    }
    for (std::size_t i = 0; i < rb.n_inputs(); ++i) {
      if (!d.contains(rb.input(i).name)) {
        throw py::key_error(fmt::format("evaluate: input '{}' missing", rb.input(i).name));
      }
    }
  } else {
    const Array a = Array::ensure(inputs);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != rb.n_inputs()) {
      throw py::value_error(
          fmt::format("evaluate: expected {} inputs (in input order) or a dict by name",
                      rb.n_inputs()));
    }
    for (std::size_t i = 0; i < rb.n_inputs(); ++i) x[i] = a.at(static_cast<py::ssize_t>(i));
  }
  std::vector<double> y(rb.n_outputs()), w(rb.n_rules());
  const fuzzy::EvalResult res = rb.evaluate(x, y, w);
  py::dict out;
  for (std::size_t j = 0; j < rb.n_outputs(); ++j) out[py::str(rb.output(j).name)] = y[j];
  if (strengths) {
    py::dict full;
    full["outputs"] = out;
    full["strengths"] = vector_array(Eigen::Map<const Eigen::VectorXd>(w.data(), w.size()));
    full["status"] = std::string(fuzzy::to_string(res.status));
    full["strength_sum"] = res.strength_sum;
    return full;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// sweeps: results.csv as columns


// a column as int64 / uint64 / float64 (empty cells NaN, only for floats) or, when any cell is
// not a number, a list of str
py::object column_object(const std::vector<std::string>& cells) {
  const auto all = [&](auto&& pred) {
    for (const auto& c : cells) {
      if (!pred(c)) return false;
    }
    return true;
  };
  const auto parses = [](const std::string& c, auto& v) {
    const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
    return !c.empty() && ec == std::errc() && end == c.data() + c.size();
  };
  if (all([&](const std::string& c) { long long v; return parses(c, v); })) {
    py::array_t<long long> a(static_cast<py::ssize_t>(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) parses(cells[i], a.mutable_at(i));
    return a;
  }
  if (all([&](const std::string& c) { unsigned long long v; return parses(c, v); })) {
    py::array_t<unsigned long long> a(static_cast<py::ssize_t>(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) parses(cells[i], a.mutable_at(i));
    return a;
  }
  const auto number = [](const std::string& c, double& v) {
    if (c.empty()) {
      v = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    char* end = nullptr;
    v = std::strtod(c.c_str(), &end);
    return end == c.c_str() + c.size();
  };
  if (all([&](const std::string& c) { double v; return number(c, v); })) {
    Array a(static_cast<py::ssize_t>(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) number(cells[i], a.mutable_at(i));
    return a;
  }
  py::list l;
  for (const auto& c : cells) l.append(c);
  return l;
}

py::dict read_results(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the sweep's results", path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = sweep_detail::csv_split(line);
  std::vector<std::vector<std::string>> cols(header.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f = sweep_detail::csv_split(line);
    f.resize(header.size());
    for (std::size_t j = 0; j < header.size(); ++j) cols[j].push_back(std::move(f[j]));
  }
  py::dict d;
  for (std::size_t j = 0; j < header.size(); ++j) d[py::str(header[j])] = column_object(cols[j]);
  return d;
}

py::object sweep_py(const std::string& path, int jobs, const std::optional<std::string>& out,
                    bool pandas, std::size_t max_runs) {
  const SweepSpec spec = load_sweep(path);
  SweepOptions opt;
  opt.jobs = jobs;
  opt.plot = false;
  opt.progress = ProgressStyle::kNone;
  opt.max_runs = max_runs;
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
  SweepSummary summary;
  try {
    py::gil_scoped_release nogil;
    summary = run_sweep(spec, opt);
  } catch (...) {
    if (!tmp.empty()) fs::remove_all(tmp);
    throw;
  }
  py::dict table = read_results(summary.results);
  if (!tmp.empty()) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  if (pandas) return to_pandas(table);
  return table;
}

// ---------------------------------------------------------------------------------------------
// margins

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

  auto& scenario_error = py::register_exception<ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  scenario_error.attr("__doc__") =
      "Bad input: a scenario (or sweep, URDF) that cannot be loaded, built or simulated. str(e) is "
      "the CLI's one-line message `FILE:LINE: key.path: expected ..., found ...` (the CLI prints "
      "it after 'error: ').";
  auto& simulation_error =
      py::register_exception<SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  simulation_error.attr("__doc__") =
      "A simulation step failed numerically; str(e) is the probable cause (the metrics' failure).";

  // ---- Scenario
  py::class_<PyScenario>(m, "Scenario", R"(A loaded, validated scenario file (fuzzyforce.load).

Attributes give the most used settings; to_dict() the whole file with the overrides applied.)")
      .def("to_dict", &scenario_dict,
           "The scenario as written (file order) with the set= overrides applied: nested dicts "
           "and lists; numbers as int / float, true/false as bool. Keys left out of the file "
           "keep their defaults (docs/scenario.md) and do not appear.")
      .def_property_readonly("name", [](const PyScenario& p) { return p.sc.name; })
      .def_property_readonly("source", [](const PyScenario& p) { return p.sc.source; },
                             "The file (or source name) it came from.")
      .def_property_readonly("dt", [](const PyScenario& p) { return p.sc.simulation.dt; },
                             "simulation.dt, s")
      .def_property_readonly("duration",
                             [](const PyScenario& p) { return p.sc.simulation.duration; },
                             "simulation.duration, s")
      .def_property_readonly(
          "control_period", [](const PyScenario& p) { return p.sc.simulation.control_period; },
          "simulation.control_period, s (0: continuous, the controller at every integrator stage)")
      .def_property_readonly(
          "sample_period", [](const PyScenario& p) { return p.sc.output.sample_period; },
          "output.sample_period, s: rows of the timeseries")
      .def_property_readonly(
          "controller_type",
          [](const PyScenario& p) { return std::string(to_string(p.sc.controller.type)); })
      .def_property_readonly(
          "contact_model",
          [](const PyScenario& p) { return std::string(to_string(p.sc.contact.model)); })
      .def_property_readonly("desired_force",
                             [](const PyScenario& p) { return p.sc.force.desired; },
                             "force.desired f_dm, N")
      .def_property_readonly("inertia", [](const PyScenario& p) { return p.sc.controller.inertia; },
                             "controller.inertia m_m, kg")
      .def("__repr__", [](const PyScenario& p) {
        return fmt::format("<fuzzyforce.Scenario '{}' from {}: {} controller, {} contact>",
                           p.sc.name, p.sc.source, to_string(p.sc.controller.type),
                           to_string(p.sc.contact.model));
      });

  m.def("load", &load_py, py::arg("path"), py::arg("set") = py::none(),
        R"(Load and validate a scenario file.

    path: a scenario YAML file (docs/scenario.md).
    set:  overrides {"key.path": value}, as the CLI's --set key.path=value
          (e.g. {"contact.stiffness": 1e5, "disturbances[0].direction": "tangent"}).

Returns a Scenario. Raises fuzzyforce.ScenarioError with the CLI's one-line message.)");
  m.def("loads", &loads_py, py::arg("text"), py::arg("source") = "<string>",
        py::arg("set") = py::none(),
        "Same as load() from the text of a scenario; `source` names it in messages.");

  // ---- run
  py::class_<PyResult>(m, "Result", "A finished run (fuzzyforce.run).")
      .def_readonly("metrics", &PyResult::metrics,
                    "dict of the metrics.json keys (docs/outputs.md), numbers as float, "
                    "separations and steps as int, status and failure as str")
      .def_readonly("status", &PyResult::status, "'ok' or 'failed'")
      .def_readonly("failure", &PyResult::failure, "why the run failed ('' when ok)")
      .def_readonly("warnings", &PyResult::warnings, "load-time warnings (dt too coarse, ...)")
      .def_readonly("columns", &PyResult::columns, "the timeseries.csv columns, in order")
      .def_readonly("timeseries", &PyResult::timeseries,
                    "dict column -> numpy float64 array (one per row of timeseries.csv, the "
                    "same names and the same doubles)")
      .def("to_pandas", [](const PyResult& r) { return to_pandas(r.timeseries); },
           "The timeseries as a pandas.DataFrame (ImportError without pandas).")
      .def("__repr__", [](const PyResult& r) {
        return fmt::format("<fuzzyforce.Result status={} rows={}>", r.status,
                           r.columns.empty() ? 0
                                             : py::len(r.timeseries[py::str(r.columns[0])]));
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

  // ---- ControlInput, Simulator
  py::class_<PyControlInput>(m, "ControlInput",
                             R"(What a controller reads at one update (copies, numpy float64).

    t: s; q, dq: measured joints (dof); force: measured contact force on the robot (task rows,
    N); normal: outward unit surface normal; x_d, v_d, a_d: reference position, velocity,
    acceleration; R_d: desired tool rotation (pose tasks).)")
      .def_property_readonly("t", [](const PyControlInput& c) { return c.in.t; })
      .def_property_readonly("q", [](const PyControlInput& c) { return vector_array(c.in.q); })
      .def_property_readonly("dq", [](const PyControlInput& c) { return vector_array(c.in.dq); })
      .def_property_readonly("force",
                             [](const PyControlInput& c) { return vector_array(c.in.force); })
      .def_property_readonly("normal",
                             [](const PyControlInput& c) { return vector_array(c.in.normal); })
      .def_property_readonly("x_d", [](const PyControlInput& c) { return vector_array(c.in.x_d); })
      .def_property_readonly("v_d", [](const PyControlInput& c) { return vector_array(c.in.v_d); })
      .def_property_readonly("a_d", [](const PyControlInput& c) { return vector_array(c.in.a_d); })
      .def_property_readonly("R_d", [](const PyControlInput& c) { return matrix_array(c.in.R_d); });

  py::class_<PyState>(m, "State", "The simulation state at one instant (copies).")
      .def_readonly("t", &PyState::t, "s")
      .def_readonly("step", &PyState::step, "steps done")
      .def_readonly("q", &PyState::q, "joint positions (dof), rad or m")
      .def_readonly("dq", &PyState::dq, "joint velocities (dof)")
      .def_readonly("x", &PyState::x, "tool position (position rows of the task), m")
      .def_readonly("xdot", &PyState::xdot, "task velocity J dq (task rows)")
      .def_readonly("x_d", &PyState::x_d, "reference position, m")
      .def_readonly("force", &PyState::force, "contact force on the robot (task rows), N")
      .def_readonly("fn", &PyState::fn, "signed normal force along the outward normal, N")
      .def_readonly("normal", &PyState::normal, "outward surface normal")
      .def_readonly("contact", &PyState::contact, "fn > 0")
      .def_readonly("delta", &PyState::delta, "signed distance into the solid, m")
      .def_readonly("tau", &PyState::tau, "applied joint torques, N m")
      .def_readonly("saturated", &PyState::saturated, "a torque limit clipped the controller")
      .def("__repr__", [](const PyState& s) {
        return fmt::format("<fuzzyforce.State t={:.6g} fn={:.6g} contact={}>", s.t, s.fn,
                           s.contact);
      });

  py::class_<PySimulator>(m, "Simulator", R"(A steppable simulation of one scenario.

    Simulator(scenario, controller=None, set=None)

scenario: a Scenario or a path; controller: None for the scenario's own controller, or a
Python callable f(ControlInput) -> tau (a numpy array of dof joint torques, N m), called at the
control period inside the real simulator (same plant, contact, sensors, actuator limits,
disturbances) exactly where the built-in controller would be: with continuous control
(simulation.control_period 0) at every integrator stage, so f must be a function of its input
(keep state in an optional f.advance(dt), called once per control period before the updates,
and reset it in an optional f.reset()). An exception in f stops the run and is re-raised.)")
      .def(py::init<const py::object&, const py::object&, const py::object&>(),
           py::arg("scenario"), py::arg("controller") = py::none(), py::arg("set") = py::none())
      .def("step", &PySimulator::step,
           "Advance one dt. Raises SimulationError when the step fails numerically.")
      .def("run", &PySimulator::run, py::arg("until") = py::none(),
           "Step until time `until` (s; default the scenario's end), GIL released (a Python "
           "controller re-takes it).")
      .def("reset", &PySimulator::reset, "Back to the start state (and the controller's reset).")
      .def_property_readonly("state", &PySimulator::state, "The State now.")
      .def_property_readonly("t", [](const PySimulator& s) { return s.sim().time(); }, "s")
      .def_property_readonly("dt", [](const PySimulator& s) { return s.sim().dt(); }, "s")
      .def_property_readonly("steps", [](const PySimulator& s) { return s.sim().step_index(); },
                             "steps done")
      .def_property_readonly("total_steps",
                             [](const PySimulator& s) { return s.sim().total_steps(); })
      .def_property_readonly("done", [](const PySimulator& s) {
        return s.sim().step_index() >= s.sim().total_steps();
      })
      .def_property_readonly("controller_calls", &PySimulator::calls,
                             "How often a Python controller was called.")
      .def_property_readonly("warnings",
                             [](const PySimulator& s) { return s.sim().warnings(); })
      .def_property_readonly("scenario", &PySimulator::scenario);

  // ---- robots
  py::class_<PyRobot>(m, "Robot", "An arm model (fuzzyforce.robot).")
      .def_property_readonly("dof", [](const PyRobot& r) { return r.model->dof(); })
      .def_property_readonly("task_dim", [](const PyRobot& r) { return r.model->task_dim(); })
      .def_property_readonly("type", [](const PyRobot& r) { return std::string(r.model->type_name()); })
      .def("compute", &compute_py, py::arg("q"), py::arg("dq") = py::none(),
           R"(The dynamics at (q, dq) (dq default zeros), as `fuzzyforce dynamics` prints them:

    M (dof x dof), c = C(q, dq) dq, g = G(q), J (task x dof), Jdot_dq, x and R (the tool
    frame), plus x_task (the task position, 2 rows for a planar task), xdot = J dq and the
    kinetic and potential energies. numpy float64.)")
      .def("forward_kinematics", [](const PyRobot& r, const py::object& q) {
        VectorX x = VectorX::Zero(position_rows(r.model->task_dim()));
        r.model->forward_kinematics(joint_vector(q, r.model->dof(), "q"), x);
        return vector_array(x);
      }, py::arg("q"), "The task position phi(q) (eq. 2), m.");

  m.def("robot", &robot_py, py::arg("source"), py::arg("base") = py::none(),
        py::arg("tip") = py::none(), py::arg("task") = py::none(),
        py::arg("gravity") = py::none(),
        R"(An arm model: from a Scenario, a scenario file (its robot), or a URDF file with base=
and tip= (task= planar / position / pose, default pose; gravity= default 0, 0, -9.81 for a
URDF). Returns a Robot; Robot.compute(q, dq) gives M, c, g, J, Jdot_dq.)");

  // ---- rule bases
  py::class_<PyRuleBase>(m, "RuleBase", "A fuzzy rule base (product inference, centre average, eq. 20).")
      .def("evaluate", &evaluate_py, py::arg("inputs"), py::arg("strengths") = false,
           R"(Evaluate at crisp inputs (a sequence in input order, or a dict by name).

Returns {output: value}; with strengths=True {"outputs": ..., "strengths": numpy array of the
rule firing strengths, "status": "ok" / "no rule fired", "strength_sum": ...}.)")
      .def_property_readonly("inputs", [](const PyRuleBase& r) {
        std::vector<std::string> n;
        for (const auto& i : r.rb->inputs()) n.push_back(i.name);
        return n;
      })
      .def_property_readonly("outputs", [](const PyRuleBase& r) {
        std::vector<std::string> n;
        for (const auto& o : r.rb->outputs()) n.push_back(o.name);
        return n;
      })
      .def_property_readonly("n_rules", [](const PyRuleBase& r) { return r.rb->n_rules(); })
      .def("to_fll", [](const PyRuleBase& r, const std::string& name) {
        return fuzzy::to_fll(*r.rb, name);
      }, py::arg("name") = "fuzzyforce", "The rule base in fuzzylite's FLL format.");

  m.def("rule_base", &rule_base_py, py::arg("scenario") = py::none(), py::kw_only(),
        py::arg("inputs") = py::none(), py::arg("outputs") = py::none(),
        py::arg("rules") = py::none(),
        R"(The fuzzy engine on its own.

    rule_base(scenario)  the rule base of a scenario's fuzzy controller (Scenario or path).
    rule_base(inputs=[{"name": "s", "k_p": 1.0, "k_n": 1.0}, ...],
              outputs=[{"name": "d", "small": 5, "medium": 15, "big": 40}, ...],
              rules=[(["positive"], ["big"]), (["negative"], ["small"]), ...])
        terms: any / positive / negative; small / medium / big.

Returns a RuleBase; .evaluate(inputs) -> {output: value}.)");

  // ---- sweeps and margins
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
