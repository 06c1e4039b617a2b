// controller.rule_base: a fuzzy rule base declared in the scenario file. The shipped example
// loads as the paper's Rule Set 2; every key's failure modes give one line naming FILE:LINE and
// the key; overrides reach into the rules.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/fuzzy/rule_sets.hpp"
#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

using fuzzy::InputTerm;
using fuzzy::OutputTerm;
using fuzzy::Signal;

const std::string kSource = "rb.yaml";

std::string example_text() {
  std::ifstream in(std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-rule-base.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// the example with its controller section replaced
std::string with_controller(const std::string& controller) {
  const std::string text = example_text();
  const auto begin = text.find("\ncontroller:");
  const auto end = text.find("\ninitial:");
  return text.substr(0, begin + 1) + controller + text.substr(end);
}

int line_of(const std::string& text, const std::string& marker) {
  const auto pos = text.find(marker);
  if (pos == std::string::npos) return -1;
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

std::string load_error(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    (void)load_scenario_from_string(text, kSource, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(RuleBaseLoader, ShippedExampleIsRuleSetTwo) {
  const Scenario sc = load_scenario(std::string(FF_SOURCE_DIR) +
                                    "/scenarios/huang2003-rule-base.yaml");
  EXPECT_EQ(to_string(sc.controller.type), "fuzzy_rule_base");
  const RuleBaseSpec& rb = sc.controller.rule_base;
  EXPECT_EQ(rb.lambda, 5.0);
  ASSERT_EQ(rb.signals, (std::vector<Signal>{Signal::kSlidingVariable, Signal::kForceBelowMin,
                                              Signal::kForceAboveMax}));
  const fuzzy::RuleBase paper = fuzzy::make_rule_set_2();
  ASSERT_EQ(rb.inputs.size(), paper.n_inputs());
  for (std::size_t i = 0; i < rb.inputs.size(); ++i) {
    EXPECT_EQ(rb.inputs[i].name, paper.input(i).name);
    EXPECT_EQ(rb.inputs[i].k_p, paper.input(i).k_p);
    EXPECT_EQ(rb.inputs[i].k_n, paper.input(i).k_n);
  }
  ASSERT_EQ(rb.outputs.size(), 1u);
  EXPECT_EQ(rb.outputs[0].name, "d_m");
  EXPECT_EQ(rb.outputs[0].c_small, 5.0);
  EXPECT_EQ(rb.outputs[0].c_medium, 15.0);
  EXPECT_EQ(rb.outputs[0].c_big, 25.0);
  ASSERT_EQ(rb.rules.size(), fuzzy::rule_set_2::kNumRules);
  for (std::size_t r = 0; r < rb.rules.size(); ++r) {
    EXPECT_EQ(rb.rules[r].antecedents, paper.rule(r).antecedents) << "rule " << r + 1;
    EXPECT_EQ(rb.rules[r].consequents, paper.rule(r).consequents) << "rule " << r + 1;
  }
}

TEST(RuleBaseLoader, ShippedForceAwareExample) {
  const Scenario sc = load_scenario(std::string(FF_SOURCE_DIR) +
                                    "/scenarios/rule-base-force-aware.yaml");
  const RuleBaseSpec& rb = sc.controller.rule_base;
  ASSERT_EQ(rb.signals, (std::vector<Signal>{Signal::kForceBelowMin, Signal::kForceAboveMax}));
  ASSERT_EQ(rb.outputs.size(), 2u);
  EXPECT_EQ(rb.outputs[1].name, "k_m");
  ASSERT_EQ(rb.rules.size(), 3u);
  // in the band the outputs are the paper's impedance (d_m 15, k_m 60: huang2003-impedance)
  EXPECT_EQ(rb.rules[1].consequents,
            (std::vector<OutputTerm>{OutputTerm::kMedium, OutputTerm::kMedium}));
  EXPECT_EQ(rb.outputs[0].c_medium, 15.0);
  EXPECT_EQ(rb.outputs[1].c_medium, 60.0);
}

TEST(RuleBaseLoader, EveryKeyOfAFullDeclaration) {
  const Scenario sc = load_scenario_from_string(with_controller(R"(controller:
  type: fuzzy_rule_base
  inertia: 2.0
  normal: measured_force
  rule_base:
    lambda: 3
    inputs:
      B: {k_p: 0.5, k_n: 2}
      n_de: {k_n: 4}
      n_e: {}
    outputs:
      d_m: {small: 2, medium: 10, big: 40, k_small: 0.1, k_medium: 0.2, k_big: 0.3}
      k_m: {small: 0, medium: 50, big: 100}
    rules:
      - if: {B: negative}
        then: {d_m: big, k_m: small}
      - if: {n_de: positive, n_e: negative}
        then: {k_m: big, d_m: small}
      - {if: {n_e: positive, B: positive, n_de: negative}, then: {d_m: medium, k_m: medium}}
)"),
                                                kSource);
  const RuleBaseSpec& rb = sc.controller.rule_base;
  EXPECT_EQ(sc.controller.inertia, 2.0);
  EXPECT_EQ(sc.controller.normal, NormalSource::kMeasuredForce);
  EXPECT_EQ(rb.lambda, 3.0);
  // file order is input order
  ASSERT_EQ(rb.signals, (std::vector<Signal>{Signal::kForceAboveMax, Signal::kNormalVelocityError,
                                              Signal::kNormalPositionError}));
  EXPECT_EQ(rb.inputs[0].name, "B");
  EXPECT_EQ(rb.inputs[0].k_p, 0.5);
  EXPECT_EQ(rb.inputs[0].k_n, 2.0);
  EXPECT_EQ(rb.inputs[1].k_p, 1.0);  // default
  EXPECT_EQ(rb.inputs[1].k_n, 4.0);
  EXPECT_EQ(rb.inputs[2].k_p, 1.0);
  EXPECT_EQ(rb.inputs[2].k_n, 1.0);
  ASSERT_EQ(rb.outputs.size(), 2u);
  EXPECT_EQ(rb.outputs[0].c_big, 40.0);
  EXPECT_EQ(rb.outputs[0].k_medium, 0.2);
  EXPECT_EQ(rb.outputs[1].name, "k_m");
  EXPECT_EQ(rb.outputs[1].c_small, 0.0);  // zero stiffness is allowed, as for impedance
  EXPECT_EQ(rb.outputs[1].k_big, 1.0);    // default width
  ASSERT_EQ(rb.rules.size(), 3u);
  EXPECT_EQ(rb.rules[0].antecedents,
            (std::vector<InputTerm>{InputTerm::kNegative, InputTerm::kAny, InputTerm::kAny}));
  EXPECT_EQ(rb.rules[0].consequents, (std::vector<OutputTerm>{OutputTerm::kBig, OutputTerm::kSmall}));
  // the order of the keys inside then does not matter: consequents follow the outputs
  EXPECT_EQ(rb.rules[1].consequents, (std::vector<OutputTerm>{OutputTerm::kSmall, OutputTerm::kBig}));
  EXPECT_EQ(rb.rules[2].antecedents, (std::vector<InputTerm>{InputTerm::kPositive,
                                                             InputTerm::kNegative,
                                                             InputTerm::kPositive}));
  // and the declaration makes a valid engine
  EXPECT_NO_THROW(fuzzy::RuleBase(rb.inputs, rb.outputs, rb.rules));
}

TEST(RuleBaseLoader, LambdaDefaultsToThePapersValue) {
  std::string text = example_text();
  const std::string line = text.substr(text.find("    lambda: 5"), text.find('\n', text.find("    lambda: 5")) - text.find("    lambda: 5") + 1);
  text.erase(text.find(line), line.size());
  const Scenario sc = load_scenario_from_string(text, kSource);
  EXPECT_EQ(sc.controller.rule_base.lambda, 5.0);
}

TEST(RuleBaseLoader, OverridesReachIntoTheRules) {
  const Scenario sc = load_scenario_from_string(
      example_text(), kSource,
      {parse_override("controller.rule_base.rules[1].then.d_m=medium"),
       parse_override("controller.rule_base.inputs.s.k_p=4"),
       parse_override("controller.rule_base.outputs.d_m.big=30")});
  const RuleBaseSpec& rb = sc.controller.rule_base;
  EXPECT_EQ(rb.rules[1].consequents[0], OutputTerm::kMedium);
  EXPECT_EQ(rb.inputs[0].k_p, 4.0);
  EXPECT_EQ(rb.outputs[0].c_big, 30.0);
  const std::string err = load_error(
      example_text(), {parse_override("controller.rule_base.rules[0].if.s=maybe")});
  EXPECT_NE(err.find("rb.yaml: controller.rule_base.rules[0].if.s (from --set): expected one of "
                     "positive, negative, found 'maybe'"),
            std::string::npos)
      << err;
}

// one bad edit of the example each: the message, its key path and its line
struct BadCase {
  const char* name;
  const char* find;     // text of the example to replace
  const char* replace;  // replacement
  const char* at;       // text whose line the message must name (in the edited file)
  const char* path;
  const char* message;  // must appear after "path: "
};

const BadCase kBad[] = {
    {"rule_base_missing", "  rule_base:\n", "  rule_bas:\n", "  rule_bas:",
     "controller.rule_bas",
     "unknown key, expected one of type, inertia, rule_base, normal, normal_min_force, "
     "singular_threshold, singular_damping, null_space, orientation, payload_compensation (did "
     "you mean 'rule_base'?)"},
    {"lambda_zero", "    lambda: 5 ", "    lambda: 0 ", "    lambda: 0", "controller.rule_base.lambda",
     "expected a number > 0 (1/s), found 0"},
    {"lambda_string", "    lambda: 5 ", "    lambda: five ", "    lambda: five",
     "controller.rule_base.lambda", "expected a number > 0 (1/s), found 'five'"},
    {"unknown_section_key", "    lambda: 5 ", "    lamda: 5 ", "    lamda: 5",
     "controller.rule_base.lamda",
     "unknown key, expected one of lambda, inputs, outputs, rules (did you mean 'lambda'?)"},
    {"inputs_missing", "    inputs:", "    input:", "    input:", "controller.rule_base.input",
     "unknown key, expected one of lambda, inputs, outputs, rules (did you mean 'inputs'?)"},
    {"inputs_list",
     "      s: {k_p: 1, k_n: 1}   # s = n^T de + lambda n^T e (eq. 18)\n"
     "      A: {k_p: 1, k_n: 1}   # A = e_fm - e_fmax = f_min - f_m\n"
     "      B: {k_p: 1, k_n: 1}   # B = e_fm - e_fmin = f_max - f_m",
     "      - s\n      - A\n      - B", "      - s", "controller.rule_base.inputs",
     "expected a map from signals (n_de, n_e, s, A, B) to their slopes {k_p, k_n}, found a list"},
    {"input_unknown_signal", "      A: {k_p: 1, k_n: 1}", "      F: {k_p: 1, k_n: 1}",
     "      F: {", "controller.rule_base.inputs.F",
     "unknown signal, expected one of n_de, n_e, s, A, B"},
    {"input_typo", "      A: {k_p: 1, k_n: 1}", "      n_ed: {k_p: 1, k_n: 1}", "      n_ed:",
     "controller.rule_base.inputs.n_ed",
     "unknown signal, expected one of n_de, n_e, s, A, B (did you mean 'n_de'?)"},
    {"input_not_a_map", "      A: {k_p: 1, k_n: 1}", "      A: 1", "      A: 1",
     "controller.rule_base.inputs.A", "expected a map with optional k_p, k_n"},
    {"input_null", "      A: {k_p: 1, k_n: 1}", "      A:", "      A:",
     "controller.rule_base.inputs.A", "found nothing (null)"},
    {"input_k_p_zero", "      A: {k_p: 1, k_n: 1}", "      A: {k_p: 0, k_n: 1}", "      A: {",
     "controller.rule_base.inputs.A.k_p", "expected a number > 0, found 0"},
    {"input_k_n_inf", "      A: {k_p: 1, k_n: 1}", "      A: {k_p: 1, k_n: .inf}", "      A: {",
     "controller.rule_base.inputs.A.k_n", "expected a finite number > 0, found .inf"},
    {"input_bad_key", "      A: {k_p: 1, k_n: 1}", "      A: {k_p: 1, slope: 1}", "      A: {",
     "controller.rule_base.inputs.A.slope", "unknown key, expected one of k_p, k_n"},
    {"input_unused", "      B: {k_p: 1, k_n: 1}   #", "      n_e: {}\n      B: {k_p: 1, k_n: 1}   #",
     "      n_e: {}", "controller.rule_base.inputs.n_e", "declared but used by no rule"},
    {"outputs_missing", "    outputs:\n      d_m: {small: 5, medium: 15, big: 25}", "",
     "    lambda: 5", "controller.rule_base.outputs",
     "expected a map with d_m and optionally k_m, each {small, medium, big}, found nothing "
     "(missing key)"},
    {"output_d_m_missing", "      d_m: {small: 5, medium: 15, big: 25}",
     "      k_m: {small: 5, medium: 15, big: 25}", "      k_m:",
     "controller.rule_base.outputs.d_m", "found nothing (missing key)"},
    {"output_unknown", "      d_m: {small: 5, medium: 15, big: 25}",
     "      d_m: {small: 5, medium: 15, big: 25}\n      f_m: {small: 1, medium: 2, big: 3}",
     "      f_m:", "controller.rule_base.outputs.f_m", "unknown key, expected one of d_m, k_m"},
    {"centre_missing", "d_m: {small: 5, medium: 15, big: 25}", "d_m: {small: 5, big: 25}",
     "      d_m:", "controller.rule_base.outputs.d_m.medium",
     "expected a number >= 0 (N s/m), found nothing (missing key)"},
    {"centre_negative", "d_m: {small: 5, medium: 15, big: 25}",
     "d_m: {small: -5, medium: 15, big: 25}", "      d_m:",
     "controller.rule_base.outputs.d_m.small", "expected a number >= 0 (N s/m), found -5"},
    {"centre_nan", "d_m: {small: 5, medium: 15, big: 25}",
     "d_m: {small: 5, medium: .nan, big: 25}", "      d_m:",
     "controller.rule_base.outputs.d_m.medium", "expected a finite number >= 0 (N s/m), found .nan"},
    {"width_zero", "d_m: {small: 5, medium: 15, big: 25}",
     "d_m: {small: 5, medium: 15, big: 25, k_big: 0}", "      d_m:",
     "controller.rule_base.outputs.d_m.k_big", "expected a number > 0, found 0"},
    {"k_m_centre_string", "d_m: {small: 5, medium: 15, big: 25}",
     "d_m: {small: 5, medium: 15, big: 25}\n      k_m: {small: low, medium: 75, big: 125}",
     "      k_m:", "controller.rule_base.outputs.k_m.small",
     "expected a number >= 0 (N/m), found 'low'"},
    {"rules_missing", "    rules:", "    rule:", "    rule:", "controller.rule_base.rule",
     "(did you mean 'rules'?)"},
    {"rules_map",
     "    rules:                  # Fuzzy Rules Set 2, in the paper's order\n"
     "      - {if: {s: positive, A: positive}, then: {d_m: small}}\n"
     "      - {if: {s: positive, B: negative}, then: {d_m: big}}\n"
     "      - {if: {s: negative, A: positive}, then: {d_m: big}}\n"
     "      - {if: {s: negative, B: negative}, then: {d_m: small}}\n"
     "      - {if: {A: negative, B: positive}, then: {d_m: medium}}",
     "    rules: {first: {if: {s: positive, A: positive, B: negative}, then: {d_m: small}}}",
     "    rules: {", "controller.rule_base.rules", "expected a list of 1 to 32 rules"},
    {"rule_not_a_map", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - if s is positive then d_m is small", "      - if s",
     "controller.rule_base.rules[0]", "expected a rule {if: {INPUT: positive|negative, ...}"},
    {"rule_without_if", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {then: {d_m: small}}", "      - {then:", "controller.rule_base.rules[0].if",
     "expected a map from inputs (s, A, B) to positive or negative, found nothing (missing key)"},
    {"rule_empty_if", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {}, then: {d_m: small}}", "      - {if: {}", "controller.rule_base.rules[0].if",
     "expected at least one input (s, A, B) with a term, found an empty map"},
    {"rule_without_then", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positive, A: positive}}", "      - {if: {s: positive, A: positive}}",
     "controller.rule_base.rules[0].then", "found nothing (missing key)"},
    {"rule_extra_key", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positive, A: positive}, then: {d_m: small}, else: {d_m: big}}",
     "      - {if: {s: positive, A: positive}, then: {d_m: small}, else",
     "controller.rule_base.rules[0].else", "unknown key, expected one of if, then"},
    {"rule_unknown_input", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positive, a: positive}, then: {d_m: small}}", "      - {if: {s: positive, a",
     "controller.rule_base.rules[0].if.a",
     "unknown input, expected one of s, A, B (did you mean 'A'?)"},
    {"rule_undeclared_signal", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positive, n_e: positive}, then: {d_m: small}}", "      - {if: {s: positive, n_e",
     "controller.rule_base.rules[0].if.n_e",
     "'n_e' is not an input of this rule base (declare it under controller.rule_base.inputs; "
     "declared: s, A, B)"},
    {"rule_bad_input_term", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positiv, A: positive}, then: {d_m: small}}", "      - {if: {s: positiv,",
     "controller.rule_base.rules[0].if.s",
     "expected one of positive, negative, found 'positiv' (did you mean 'positive'?)"},
    {"rule_input_term_list", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: [positive], A: positive}, then: {d_m: small}}", "      - {if: {s: [",
     "controller.rule_base.rules[0].if.s", "expected one of positive, negative, found a list"},
    {"rule_bad_output_term", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positive, A: positive}, then: {d_m: tiny}}", "then: {d_m: tiny}",
     "controller.rule_base.rules[0].then.d_m", "expected one of small, medium, big, found 'tiny'"},
    {"rule_missing_k_m", "d_m: {small: 5, medium: 15, big: 25}",
     "d_m: {small: 5, medium: 15, big: 25}\n      k_m: {small: 25, medium: 75, big: 125}",
     "      - {if: {s: positive, A: positive}", "controller.rule_base.rules[0].then.k_m",
     "expected a term small, medium or big (every rule gives every output: d_m, k_m), found "
     "nothing (missing key)"},
    {"rule_undeclared_k_m", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positive, A: positive}, then: {d_m: small, k_m: big}}", "k_m: big}}",
     "controller.rule_base.rules[0].then.k_m",
     "'k_m' is not an output of this rule base (declare it under controller.rule_base.outputs; "
     "declared: d_m)"},
    {"rule_unknown_output", "      - {if: {s: positive, A: positive}, then: {d_m: small}}",
     "      - {if: {s: positive, A: positive}, then: {d_m: small, f: big}}", "f: big}}",
     "controller.rule_base.rules[0].then.f", "unknown key, expected one of d_m"},
    {"rule_duplicate", "      - {if: {s: negative, B: negative}, then: {d_m: small}}",
     "      - {if: {A: positive, s: positive}, then: {d_m: big}}", "      - {if: {A: positive, s",
     "controller.rule_base.rules[3].if",
     "same antecedents as controller.rule_base.rules[0] (a rule base fires each condition once: "
     "merge the two rules or change one)"},
    {"fuzzy_key_on_rule_base", "  rule_base:\n", "  fuzzy: {d_small: 5}\n  rule_base:\n",
     "  fuzzy:", "controller.fuzzy",
     "('fuzzy' applies to type fuzzy_unidirectional, fuzzy_rule_set_1, not fuzzy_rule_base)"},
};

class RuleBaseLoaderBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(RuleBaseLoaderBad, OneLineNamingFileLineAndKey) {
  const BadCase& c = GetParam();
  std::string text = example_text();
  const auto pos = text.find(c.find);
  ASSERT_NE(pos, std::string::npos) << c.find;
  text.replace(pos, std::string(c.find).size(), c.replace);
  const int line = line_of(text, c.at);
  ASSERT_GT(line, 0) << c.at;
  const std::string err = load_error(text);
  const std::string prefix = kSource + ":" + std::to_string(line) + ": " + c.path + ": ";
  EXPECT_EQ(err.rfind(prefix, 0), 0u) << "expected prefix " << prefix << "\n got " << err;
  EXPECT_NE(err.find(c.message), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

INSTANTIATE_TEST_SUITE_P(EveryKey, RuleBaseLoaderBad, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RuleBaseLoader, RuleBaseIsRequiredAndExclusiveToItsType) {
  const std::string none = with_controller("controller:\n  type: fuzzy_rule_base\n  inertia: 1\n");
  const std::string err = load_error(none);
  EXPECT_NE(err.find("controller.rule_base: expected a map with inputs, outputs, rules and "
                     "optionally lambda, found nothing (missing key)"),
            std::string::npos)
      << err;
  const std::string list = with_controller(
      "controller:\n  type: fuzzy_rule_base\n  inertia: 1\n  rule_base: [1, 2]\n");
  EXPECT_NE(load_error(list).find("controller.rule_base: expected a map with inputs, outputs, "
                                  "rules and optionally lambda, found a list of 2 items"),
            std::string::npos)
      << load_error(list);
  const std::string on_impedance = with_controller(
      "controller:\n  type: impedance\n  inertia: 1\n  damping: 1\n  stiffness: 1\n"
      "  rule_base: {}\n");
  EXPECT_NE(load_error(on_impedance)
                .find("('rule_base' applies to type fuzzy_rule_base, not impedance)"),
            std::string::npos)
      << load_error(on_impedance);
}

// the 2^5 sign patterns over all five signals: 32 distinct rules, the engine's capacity
std::string all_patterns_rule_base(bool one_more) {
  std::string text =
      "controller:\n  type: fuzzy_rule_base\n  inertia: 1.2\n  rule_base:\n    inputs: {n_de: {}, "
      "n_e: {}, s: {}, A: {}, B: {}}\n    outputs:\n      d_m: {small: 5, medium: 15, big: 25}\n"
      "    rules:\n";
  const char* names[] = {"n_de", "n_e", "s", "A", "B"};
  const char* terms[] = {"negative", "positive"};
  const char* outs[] = {"small", "medium", "big"};
  for (unsigned r = 0; r < 32; ++r) {
    text += "      - if: {";
    for (unsigned i = 0; i < 5; ++i) {
      text += std::string(i ? ", " : "") + names[i] + ": " + terms[(r >> i) & 1U];
    }
    text += std::string("}\n        then: {d_m: ") + outs[r % 3] + "}\n";
  }
  if (one_more) text += "      - {if: {n_de: positive}, then: {d_m: big}}\n";
  return with_controller(text);
}

TEST(RuleBaseLoader, AtMostThirtyTwoRules) {
  const Scenario sc = load_scenario_from_string(all_patterns_rule_base(false), kSource);
  EXPECT_EQ(sc.controller.rule_base.rules.size(), 32u);
  const std::string text = all_patterns_rule_base(true);
  const std::string err = load_error(text);
  EXPECT_EQ(err.rfind(kSource + ":" + std::to_string(line_of(text, "      - if:")) +
                          ": controller.rule_base.rules: expected a list of 1 to 32 rules",
                      0),
            0u)
      << err;
  EXPECT_NE(err.find("found 33 rules"), std::string::npos) << err;
  const std::string empty = with_controller(
      "controller:\n  type: fuzzy_rule_base\n  inertia: 1.2\n  rule_base:\n    inputs: {s: {}}\n"
      "    outputs: {d_m: {small: 1, medium: 2, big: 3}}\n    rules: []\n");
  EXPECT_NE(load_error(empty).find("controller.rule_base.rules: expected a list of 1 to 32 rules "
                                   "{if: {...}, then: {...}}, found 0 rules"),
            std::string::npos)
      << load_error(empty);
}

}  // namespace
}  // namespace fuzzyforce
