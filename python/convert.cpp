// Conversions the parts of the Python module share: joint vectors, the set= overrides, pandas.
#include <string>
#include <vector>

#include "bindings.hpp"

namespace fuzzyforce::python {

namespace {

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

}  // namespace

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

std::vector<Override> overrides_of(const py::object& set) {
  std::vector<Override> out;
  if (set.is_none()) return out;
  if (!py::isinstance<py::dict>(set)) {
    throw py::type_error(
        "set: expected a dict {\"key.path\": value}, e.g. {\"contact.stiffness\": 1e5}");
  }
  for (const auto& [k, v] : set.cast<py::dict>()) {
    out.push_back(parse_override(py::str(k).cast<std::string>() + "=" + override_text(v)));
  }
  return out;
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

}  // namespace fuzzyforce::python
