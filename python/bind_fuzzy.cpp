// fuzzyforce.RuleBase, rule_base: the library's fuzzy engine (eq. 20) on its own, from a
// scenario's controller or from tables given in Python.
#include <span>
#include <string>

#include "bindings.hpp"
#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/fuzzy/fll.hpp"
#include "fuzzyforce/fuzzy/rule_base.hpp"

namespace fuzzyforce::python {

namespace {

struct PyRuleBase {
  std::shared_ptr<fuzzy::RuleBase> rb;
};

// the term of `terms` named `word` (fuzzy::to_string); ValueError listing them otherwise
template <class Term, std::size_t N>
Term term_of(const std::string& word, const std::array<Term, N>& terms, const std::string& where) {
  for (const Term t : terms) {
    if (word == fuzzy::to_string(t)) return t;
  }
  std::string options;
  for (const Term t : terms)
    options += (options.empty() ? "" : ", ") + std::string(fuzzy::to_string(t));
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
      spec.antecedents.push_back(term_of(a.cast<std::string>(), fuzzy::kInputTerms,
                                         fmt::format("rules[{}] antecedent", k)));
    }
    for (const auto& c : pair[1]) {
      spec.consequents.push_back(term_of(c.cast<std::string>(), fuzzy::kOutputTerms,
                                         fmt::format("rules[{}] consequent", k)));
    }
    rs.push_back(std::move(spec));
    ++k;
  }
  return PyRuleBase{
      std::make_shared<fuzzy::RuleBase>(std::move(in), std::move(out), std::move(rs))};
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
      throw py::value_error(fmt::format(
          "evaluate: expected {} inputs (in input order) or a dict by name", rb.n_inputs()));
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

}  // namespace

void bind_fuzzy(py::module_& m) {
  py::class_<PyRuleBase>(m, "RuleBase",
                         "A fuzzy rule base (product inference, centre average, eq. 20).")
      .def("evaluate", &evaluate_py, py::arg("inputs"), py::arg("strengths") = false,
           R"(Evaluate at crisp inputs (a sequence in input order, or a dict by name).

Returns {output: value}; with strengths=True {"outputs": ..., "strengths": numpy array of the
rule firing strengths, "status": "ok" / "no rule fired", "strength_sum": ...}.)")
      .def_property_readonly("inputs",
                             [](const PyRuleBase& r) {
                               std::vector<std::string> n;
                               for (const auto& i : r.rb->inputs()) n.push_back(i.name);
                               return n;
                             })
      .def_property_readonly("outputs",
                             [](const PyRuleBase& r) {
                               std::vector<std::string> n;
                               for (const auto& o : r.rb->outputs()) n.push_back(o.name);
                               return n;
                             })
      .def_property_readonly("n_rules", [](const PyRuleBase& r) { return r.rb->n_rules(); })
      .def(
          "to_fll",
          [](const PyRuleBase& r, const std::string& name) { return fuzzy::to_fll(*r.rb, name); },
          py::arg("name") = "fuzzyforce", "The rule base in fuzzylite's FLL format.");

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
}

}  // namespace fuzzyforce::python
