// fuzzyforce.Scenario, load, loads: a scenario file loaded and validated by the library's loader.
#include <charconv>
#include <string>

#include "bindings.hpp"
#include "fuzzyforce/schema/tree.hpp"

namespace fuzzyforce::python {

namespace {

// a YAML node as Python: maps as dicts (file order), lists, plain scalars as bool / int /
// float / None when they read as one, everything else as str
py::object tree_object(const schema::TreeNode& n) {
  using K = schema::TreeNode::Kind;
  switch (n.kind) {
    case K::kNull:
      return py::none();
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
    case K::kScalar:
      break;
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
    if (const auto v = schema::parse_number(n)) return py::float_(*v);
  }
  return py::str(n.text);
}

PyScenario load_py(const std::string& path, const py::object& set) {
  PyScenario p;
  p.overrides = overrides_of(set);
  p.sc = load_scenario(path, p.overrides);
  p.text = schema::read_scenario_file(path);
  return p;
}

PyScenario loads_py(const std::string& text, const std::string& source, const py::object& set) {
  PyScenario p;
  p.overrides = overrides_of(set);
  p.sc = load_scenario_from_string(text, source, p.overrides);
  p.text = text;
  return p;
}

py::dict scenario_dict(const PyScenario& p) {
  schema::TreeNode root = schema::parse_document(p.text, p.sc.source);
  for (const Override& o : p.overrides) schema::apply_override(root, o, p.sc.source);
  return tree_object(root).cast<py::dict>();
}

}  // namespace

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

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", R"(A loaded, validated scenario file (fuzzyforce.load).

Attributes give the most used settings; to_dict() the whole file with the overrides applied.)")
      .def("to_dict", &scenario_dict,
           "The scenario as written (file order) with the set= overrides applied: nested dicts "
           "and lists; numbers as int / float, true/false as bool. Keys left out of the file "
           "keep their defaults (docs/scenario.md) and do not appear.")
      .def_property_readonly("name", [](const PyScenario& p) { return p.sc.name; })
      .def_property_readonly(
          "source", [](const PyScenario& p) { return p.sc.source; },
          "The file (or source name) it came from.")
      .def_property_readonly(
          "dt", [](const PyScenario& p) { return p.sc.simulation.dt; }, "simulation.dt, s")
      .def_property_readonly(
          "duration", [](const PyScenario& p) { return p.sc.simulation.duration; },
          "simulation.duration, s")
      .def_property_readonly(
          "control_period", [](const PyScenario& p) { return p.sc.simulation.control_period; },
          "simulation.control_period, s (0: continuous, the controller at every integrator stage)")
      .def_property_readonly(
          "sample_period", [](const PyScenario& p) { return p.sc.output.sample_period; },
          "output.sample_period, s: rows of the timeseries")
      .def_property_readonly(
          "controller_type",
          [](const PyScenario& p) { return std::string(controller_name(p.sc.controller)); })
      .def_property_readonly(
          "contact_model",
          [](const PyScenario& p) { return contact_name(p.sc.contact); })
      .def_property_readonly(
          "desired_force", [](const PyScenario& p) { return p.sc.force.desired; },
          "force.desired f_dm, N")
      .def_property_readonly(
          "inertia", [](const PyScenario& p) { return p.sc.controller.inertia; },
          "controller.inertia m_m, kg (0 for unidirectional, which has no m_m)")
      .def("__repr__", [](const PyScenario& p) {
        return fmt::format("<fuzzyforce.Scenario '{}' from {}: {} controller, {} contact>",
                           p.sc.name, p.sc.source, controller_name(p.sc.controller),
                           contact_name(p.sc.contact));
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
}

}  // namespace fuzzyforce::python
