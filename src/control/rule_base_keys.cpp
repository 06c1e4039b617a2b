// controller.rule_base: a fuzzy rule base declared in the scenario file (docs/scenario.md)
#include "keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fuzzyforce::detail {

namespace {

std::vector<std::string_view> signal_names() {
  return {fuzzy::kSignalNames.begin(), fuzzy::kSignalNames.end()};
}

// the entries of a map field as fields (path key.path.entry, line of the entry)
std::vector<std::pair<std::string, Field>> entries(const Reader& r, const Field& map) {
  std::vector<std::pair<std::string, Field>> out;
  for (const auto& e : map.node->entries) out.emplace_back(e.key, r.child(map, e.key));
  return out;
}

fuzzy::InputSpec read_input(const Reader& r, const Field& f, std::string_view name) {
  r.require_map(f, "a map with optional k_p, k_n (slopes of eq. 13-14; {} for 1 and 1)");
  r.check_keys(f, {"k_p", "k_n"});
  fuzzy::InputSpec in;
  in.name = std::string(name);
  in.k_p = r.number_or(r.child(f, "k_p"), positive(), in.k_p);
  in.k_n = r.number_or(r.child(f, "k_n"), positive(), in.k_n);
  return in;
}

fuzzy::OutputSpec read_output(const Reader& r, const Field& f, std::string_view name,
                              const char* unit) {
  r.require_map(f,
                "a map with small, medium, big (centres) and optional k_small, k_medium, "
                "k_big (gaussian widths)");
  r.check_keys(f, {"small", "medium", "big", "k_small", "k_medium", "k_big"});
  fuzzy::OutputSpec out;
  out.name = std::string(name);
  out.c_small = r.number(r.child(f, "small"), non_negative(unit));
  out.c_medium = r.number(r.child(f, "medium"), non_negative(unit));
  out.c_big = r.number(r.child(f, "big"), non_negative(unit));
  out.k_small = r.number_or(r.child(f, "k_small"), positive(), out.k_small);
  out.k_medium = r.number_or(r.child(f, "k_medium"), positive(), out.k_medium);
  out.k_big = r.number_or(r.child(f, "k_big"), positive(), out.k_big);
  return out;
}

std::vector<std::string_view> input_names(const RuleBaseSpec& spec) {
  std::vector<std::string_view> names;
  for (const auto& in : spec.inputs) names.push_back(in.name);
  return names;
}

std::string declared(const RuleBaseSpec& spec) { return join(input_names(spec)); }

fuzzy::RuleSpec read_rule(const Reader& r, const Field& f, const RuleBaseSpec& spec) {
  r.require_map(f,
                "a rule {if: {INPUT: positive|negative, ...}, then: {d_m: small|medium|big"
                "[, k_m: ...]}}");
  r.check_keys(f, {"if", "then"});
  fuzzy::RuleSpec rule;
  rule.antecedents.assign(spec.inputs.size(), fuzzy::InputTerm::kAny);
  rule.consequents.assign(spec.outputs.size(), fuzzy::OutputTerm::kMedium);

  const Field when = r.child(f, "if");
  r.require_map(when,
                fmt::format("a map from inputs ({}) to positive or negative", declared(spec)));
  if (when.node->entries.empty()) {
    r.expected(when, fmt::format("at least one input ({}) with a term", declared(spec)),
               "an empty map");
  }
  for (const auto& [key, value] : entries(r, when)) {
    std::size_t i = 0;
    while (i < spec.inputs.size() && spec.inputs[i].name != key) ++i;
    if (i == spec.inputs.size()) {
      if (fuzzy::parse_signal(key)) {
        r.fail(value, fmt::format("'{}' is not an input of this rule base (declare it under "
                                  "controller.rule_base.inputs; declared: {})",
                                  key, declared(spec)));
      }
      r.fail(value, fmt::format("unknown input, expected one of {}{}", declared(spec),
                                did_you_mean(key, input_names(spec))));
    }
    rule.antecedents[i] = r.choice(value, {"positive", "negative"}) == 0
                              ? fuzzy::InputTerm::kPositive
                              : fuzzy::InputTerm::kNegative;
  }

  const Field then = r.child(f, "then");
  std::vector<std::string_view> outputs;
  for (const auto& o : spec.outputs) outputs.push_back(o.name);
  r.require_map(then, fmt::format("a map giving every output ({}) a term small, medium or big",
                                  join(outputs)));
  for (const auto& [key, value] : entries(r, then)) {
    if (std::find(outputs.begin(), outputs.end(), key) != outputs.end()) continue;
    if (key == "d_m" || key == "k_m") {
      r.fail(value, fmt::format("'{}' is not an output of this rule base (declare it under "
                                "controller.rule_base.outputs; declared: {})",
                                key, join(outputs)));
    }
    r.check_keys(then, outputs);
  }
  for (std::size_t j = 0; j < spec.outputs.size(); ++j) {
    const Field term = r.child(then, spec.outputs[j].name);
    if (term.node == nullptr) {
      r.expected(term, fmt::format("a term small, medium or big (every rule gives every output: "
                                   "{})",
                                   join(outputs)));
    }
    const std::size_t t = r.choice(term, {"small", "medium", "big"});
    rule.consequents[j] = t == 0   ? fuzzy::OutputTerm::kSmall
                          : t == 1 ? fuzzy::OutputTerm::kMedium
                                   : fuzzy::OutputTerm::kBig;
  }
  return rule;
}

}  // namespace

RuleBaseSpec read_rule_base(const Reader& r, const Field& f) {
  r.require_map(f, "a map with inputs, outputs, rules and optionally lambda");
  r.check_keys(f, {"lambda", "inputs", "outputs", "rules"});
  RuleBaseSpec spec;
  spec.lambda = r.number_or(r.child(f, "lambda"), positive("1/s"), spec.lambda);

  // inputs: signal -> slopes, in file order
  const Field inputs = r.child(f, "inputs");
  const std::string signals = join(signal_names());
  r.require_map(inputs,
                fmt::format("a map from signals ({}) to their slopes {{k_p, k_n}}", signals));
  if (inputs.node->entries.empty()) {
    r.expected(inputs, fmt::format("at least one input signal ({})", signals), "an empty map");
  }
  for (const auto& [key, value] : entries(r, inputs)) {
    const auto signal = fuzzy::parse_signal(key);
    if (!signal) {
      r.fail(value, fmt::format("unknown signal, expected one of {}{}", signals,
                                did_you_mean(key, signal_names())));
    }
    spec.signals.push_back(*signal);
    spec.inputs.push_back(read_input(r, value, key));
  }

  // outputs: d_m (required), k_m (optional: k_m = lambda d_m otherwise, eq. 19)
  const Field outputs = r.child(f, "outputs");
  r.require_map(outputs, "a map with d_m and optionally k_m, each {small, medium, big}");
  r.check_keys(outputs, {"d_m", "k_m"});
  spec.outputs.push_back(read_output(r, r.child(outputs, "d_m"), "d_m", "N s/m"));
  const Field k_m = r.child(outputs, "k_m");
  if (k_m.node) spec.outputs.push_back(read_output(r, k_m, "k_m", "N/m"));

  // rules
  const Field rules = r.child(f, "rules");
  const std::string rule_list =
      fmt::format("a list of 1 to {} rules {{if: {{...}}, then: {{...}}}}", fuzzy::kMaxRules);
  const std::vector<Field> items = r.items(rules, rule_list);
  if (items.empty() || items.size() > fuzzy::kMaxRules) {
    r.expected(rules, rule_list, fmt::format("{} rules", items.size()));
  }
  for (std::size_t k = 0; k < items.size(); ++k) {
    fuzzy::RuleSpec rule = read_rule(r, items[k], spec);
    for (std::size_t m = 0; m < k; ++m) {
      if (spec.rules[m].antecedents == rule.antecedents) {
        r.fail(r.child(items[k], "if"),
               fmt::format("same antecedents as {} (a rule base fires each condition once: "
                           "merge the two rules or change one)",
                           items[m].path));
      }
    }
    spec.rules.push_back(std::move(rule));
  }

  // every declared input is used by some rule (an unused one changes nothing: a typo, surely)
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const bool used = std::any_of(spec.rules.begin(), spec.rules.end(), [i](const auto& rule) {
      return rule.antecedents[i] != fuzzy::InputTerm::kAny;
    });
    if (!used) {
      r.fail(r.child(inputs, spec.inputs[i].name),
             "declared but used by no rule (an input that no rule reads changes nothing; "
             "remove it or use it in a rule)");
    }
  }
  return spec;
}

}  // namespace fuzzyforce::detail

namespace fuzzyforce::detail {

void read_rule_base_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  spec.rule_base = read_rule_base(r, r.child(f, "rule_base"));
}

}  // namespace fuzzyforce::detail
