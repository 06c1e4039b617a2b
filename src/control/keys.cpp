// the keys of impedance, the paper's fuzzy rule sets and our unidirectional law
// (docs/scenario.md, docs/controllers.md)
#include <fmt/format.h>

#include <limits>
#include <string_view>
#include <vector>

#include "keys.hpp"

namespace fuzzyforce::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FuzzySpec read_fuzzy(const Reader& r, const Field& f, bool rule_set_1) {
  static const std::vector<std::string_view> kCommon{
      "d_small", "d_medium", "d_big", "lambda", "k_p", "k_n", "k_small", "k_medium", "k_big"};
  static const std::vector<std::string_view> kAll{"d_small", "d_medium", "d_big",     "lambda",
                                                  "k_p",     "k_n",      "k_small",   "k_medium",
                                                  "k_big",   "km_small", "km_medium", "km_big"};
  r.require_map(f, "a map of fuzzy parameters (d_small, d_medium, d_big, lambda, k_p, k_n, ...)");
  if (rule_set_1) {
    r.check_keys(f, kAll);
  } else {
    r.check_keys(f, kCommon, "controller type", "fuzzy_unidirectional",
                 {{"fuzzy_rule_set_1", kAll}});
  }
  FuzzySpec spec;
  const auto read = [&](std::string_view key, double& value, const char* unit) {
    value = r.number_or(r.child(f, key), positive(unit), value);
  };
  read("d_small", spec.d_small, "N s/m");
  read("d_medium", spec.d_medium, "N s/m");
  read("d_big", spec.d_big, "N s/m");
  read("lambda", spec.lambda, "1/s");
  read("k_p", spec.k_p, "");
  read("k_n", spec.k_n, "");
  read("k_small", spec.k_small, "");
  read("k_medium", spec.k_medium, "");
  read("k_big", spec.k_big, "");
  if (rule_set_1) {
    read("km_small", spec.km_small, "N/m");
    read("km_medium", spec.km_medium, "N/m");
    read("km_big", spec.km_big, "N/m");
  }
  return spec;
}

// controller (type unidirectional): the keys of our law, all optional (control/spec.hpp)
UnidirectionalSpec read_unidirectional(const Reader& r, const Field& f) {
  UnidirectionalSpec spec;
  const auto read = [&](std::string_view key, double& value, const Range& range) {
    value = r.number_or(r.child(f, key), range, value);
  };
  read("force_gain", spec.force_gain, non_negative(""));
  read("integral_rate", spec.integral_rate, non_negative("1/s"));
  read("integral_limit", spec.integral_limit, non_negative("N"));
  read("normal_damping", spec.normal_damping, non_negative("1/s"));
  read("approach_damping", spec.approach_damping, non_negative("1/s"));
  read("push_min", spec.push_min, schema::any_number("N"));
  read("push_max", spec.push_max,
       between(spec.push_min, true, kInf, true, "N",
               fmt::format("> controller.push_min = {}", show(spec.push_min))));
  read("floor_force", spec.floor_force, non_negative("N"));
  read("floor_gain", spec.floor_gain, non_negative(""));
  read("tangent_stiffness", spec.tangent_stiffness, non_negative("1/s^2"));
  read("tangent_damping", spec.tangent_damping, non_negative("1/s"));
  return spec;
}

}  // namespace

void read_impedance_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  spec.damping = r.number(r.child(f, "damping"), non_negative("N s/m"));
  spec.stiffness = r.number(r.child(f, "stiffness"), non_negative("N/m"));
}

void read_rule_set_2_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  const Field fuzzy = r.child(f, "fuzzy");
  if (fuzzy.node) spec.fuzzy = read_fuzzy(r, fuzzy, false);
}

void read_rule_set_1_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  const Field fuzzy = r.child(f, "fuzzy");
  if (fuzzy.node) spec.fuzzy = read_fuzzy(r, fuzzy, true);
}

void read_unidirectional_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  spec.unidirectional = read_unidirectional(r, f);
}

}  // namespace fuzzyforce::detail
