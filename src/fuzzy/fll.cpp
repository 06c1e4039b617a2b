#include "fuzzyforce/fuzzy/fll.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace fuzzyforce::fuzzy {

std::string to_fll(const RuleBase& rule_base, std::string engine_name) {
  std::replace_if(
      engine_name.begin(), engine_name.end(),
      [](char c) { return c == '\n' || c == '\r' || c == '#'; }, '_');

  std::string out;
  auto line = [&out](fmt::string_view format, auto&&... args) {
    fmt::vformat_to(std::back_inserter(out), format, fmt::make_format_args(args...));
    out.push_back('\n');
  };

  line("Engine: {}", engine_name);
  line("description: fuzzyforce rule base; singleton fuzzifier, product inference, centre average");
  line("# fuzzylite fires a rule only above fl::fuzzylite::macheps() (default 1e-6)");

  for (const InputSpec& in : rule_base.inputs()) {
    line("InputVariable: {}", in.name);
    line("  enabled: true");
    line("  range: {} {}", -kFllInputRange, kFllInputRange);
    line("  lock-range: false");
    line("  term: positive Sigmoid 0 {}", in.k_p);
    line("  term: negative Sigmoid 0 {}", -in.k_n);
  }

  for (const OutputSpec& o : rule_base.outputs()) {
    const double lo = std::min({o.c_small, o.c_medium, o.c_big});
    const double hi = std::max({o.c_small, o.c_medium, o.c_big});
    line("OutputVariable: {}", o.name);
    line(
        "  description: gaussian widths k_small {} k_medium {} k_big {} (eq. 15-17) do not "
        "change a centre average",
        o.k_small, o.k_medium, o.k_big);
    line("  enabled: true");
    line("  range: {} {}", lo, hi);
    line("  lock-range: false");
    line("  aggregation: none");
    line("  defuzzifier: WeightedAverage TakagiSugeno");
    line("  default: {}", o.c_medium);
    line("  lock-previous: false");
    line("  term: small Constant {}", o.c_small);
    line("  term: medium Constant {}", o.c_medium);
    line("  term: big Constant {}", o.c_big);
  }

  line("RuleBlock: rules");
  line("  enabled: true");
  line("  conjunction: AlgebraicProduct");
  line("  disjunction: none");
  line("  implication: none");
  line("  activation: General");
  for (const RuleSpec& rule : rule_base.rules()) {
    std::string text = "if";
    bool first = true;
    for (std::size_t i = 0; i < rule.antecedents.size(); ++i) {
      if (rule.antecedents[i] == InputTerm::kAny) continue;
      text += fmt::format("{} {} is {}", first ? "" : " and", rule_base.input(i).name,
                          to_string(rule.antecedents[i]));
      first = false;
    }
    text += " then";
    for (std::size_t j = 0; j < rule.consequents.size(); ++j) {
      text += fmt::format("{} {} is {}", j == 0 ? "" : " and", rule_base.output(j).name,
                          to_string(rule.consequents[j]));
    }
    line("  rule: {}", text);
  }
  return out;
}

}  // namespace fuzzyforce::fuzzy
