#include "fuzzyforce/fuzzy/rule_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "fuzzyforce/fuzzy/membership.hpp"

namespace fuzzyforce::fuzzy {

namespace {

// words the fll rule parser reads as keywords or hedges
constexpr std::array<std::string_view, 12> kReservedWords = {
    "if",  "is",  "then",      "and",    "or",       "with",
    "not", "any", "extremely", "seldom", "somewhat", "very"};

bool is_identifier(std::string_view name) {
  if (name.empty()) return false;
  const auto alpha = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!alpha(name.front())) return false;
  return std::all_of(name.begin(), name.end(), [&](char c) { return alpha(c) || digit(c); });
}

void check_name(std::string_view what, std::string_view name) {
  if (!is_identifier(name)) {
    throw std::invalid_argument(fmt::format(
        "fuzzy rule base: {} name '{}' is not an identifier [A-Za-z_][A-Za-z0-9_]*", what, name));
  }
  if (std::find(kReservedWords.begin(), kReservedWords.end(), name) != kReservedWords.end()) {
    throw std::invalid_argument(
        fmt::format("fuzzy rule base: {} name '{}' is a reserved rule keyword", what, name));
  }
}

void check_positive(std::string_view what, std::string_view name, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw std::invalid_argument(
        fmt::format("fuzzy rule base: {} of '{}' must be finite and > 0, got {}", what, name, v));
  }
}

void check_finite(std::string_view what, std::string_view name, double v) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(
        fmt::format("fuzzy rule base: {} of '{}' must be finite, got {}", what, name, v));
  }
}

}  // namespace

std::string_view to_string(InputTerm t) noexcept {
  switch (t) {
    case InputTerm::kAny:
      return "any";
    case InputTerm::kPositive:
      return "positive";
    case InputTerm::kNegative:
      return "negative";
  }
  return "unknown";
}

std::string_view to_string(OutputTerm t) noexcept {
  switch (t) {
    case OutputTerm::kSmall:
      return "small";
    case OutputTerm::kMedium:
      return "medium";
    case OutputTerm::kBig:
      return "big";
  }
  return "unknown";
}

std::string_view to_string(EvalStatus s) noexcept {
  switch (s) {
    case EvalStatus::kOk:
      return "ok";
    case EvalStatus::kNoRuleFired:
      return "no rule fired";
    case EvalStatus::kBadSize:
      return "bad span size";
  }
  return "unknown";
}

double OutputSpec::centre(OutputTerm t) const noexcept {
  switch (t) {
    case OutputTerm::kSmall:
      return c_small;
    case OutputTerm::kMedium:
      return c_medium;
    case OutputTerm::kBig:
      return c_big;
  }
  return c_medium;
}

RuleBase::RuleBase(std::vector<InputSpec> inputs, std::vector<OutputSpec> outputs,
                   std::vector<RuleSpec> rules)
    : inputs_(std::move(inputs)), outputs_(std::move(outputs)), rules_(std::move(rules)) {
  if (inputs_.empty() || inputs_.size() > kMaxInputs) {
    throw std::invalid_argument(
        fmt::format("fuzzy rule base: needs 1..{} inputs, got {}", kMaxInputs, inputs_.size()));
  }
  if (outputs_.empty() || outputs_.size() > kMaxOutputs) {
    throw std::invalid_argument(
        fmt::format("fuzzy rule base: needs 1..{} outputs, got {}", kMaxOutputs, outputs_.size()));
  }
  if (rules_.empty() || rules_.size() > kMaxRules) {
    throw std::invalid_argument(
        fmt::format("fuzzy rule base: needs 1..{} rules, got {}", kMaxRules, rules_.size()));
  }
  n_in_ = inputs_.size();
  n_out_ = outputs_.size();
  n_rules_ = rules_.size();

  for (std::size_t i = 0; i < n_in_; ++i) {
    const InputSpec& in = inputs_[i];
    check_name("input", in.name);
    for (std::size_t k = 0; k < i; ++k) {
      if (inputs_[k].name == in.name) {
        throw std::invalid_argument(
            fmt::format("fuzzy rule base: input name '{}' is used twice", in.name));
      }
    }
    check_positive("k_p", in.name, in.k_p);
    check_positive("k_n", in.name, in.k_n);
    k_p_[i] = in.k_p;
    k_n_[i] = in.k_n;
  }

  for (std::size_t j = 0; j < n_out_; ++j) {
    const OutputSpec& out = outputs_[j];
    check_name("output", out.name);
    for (std::size_t k = 0; k < j; ++k) {
      if (outputs_[k].name == out.name) {
        throw std::invalid_argument(
            fmt::format("fuzzy rule base: output name '{}' is used twice", out.name));
      }
    }
    for (const InputSpec& in : inputs_) {
      if (in.name == out.name) {
        throw std::invalid_argument(
            fmt::format("fuzzy rule base: '{}' is both an input and an output", out.name));
      }
    }
    check_finite("c_small", out.name, out.c_small);
    check_finite("c_medium", out.name, out.c_medium);
    check_finite("c_big", out.name, out.c_big);
    check_positive("k_small", out.name, out.k_small);
    check_positive("k_medium", out.name, out.k_medium);
    check_positive("k_big", out.name, out.k_big);
    medium_[j] = out.c_medium;
    lo_[j] = std::min({out.c_small, out.c_medium, out.c_big});
    hi_[j] = std::max({out.c_small, out.c_medium, out.c_big});
  }

  for (std::size_t r = 0; r < n_rules_; ++r) {
    const RuleSpec& rule = rules_[r];
    if (rule.antecedents.size() != n_in_) {
      throw std::invalid_argument(
          fmt::format("fuzzy rule base: rule {} has {} antecedents, expected one per input ({})",
                      r + 1, rule.antecedents.size(), n_in_));
    }
    if (rule.consequents.size() != n_out_) {
      throw std::invalid_argument(
          fmt::format("fuzzy rule base: rule {} has {} consequents, expected one per output ({})",
                      r + 1, rule.consequents.size(), n_out_));
    }
    bool any_term = false;
    for (std::size_t i = 0; i < n_in_; ++i) {
      const InputTerm t = rule.antecedents[i];
      if (t != InputTerm::kAny && t != InputTerm::kPositive && t != InputTerm::kNegative) {
        throw std::invalid_argument(fmt::format(
            "fuzzy rule base: rule {} has an invalid term for input '{}'", r + 1, inputs_[i].name));
      }
      any_term = any_term || t != InputTerm::kAny;
      antecedents_[r][i] = t;
    }
    if (!any_term) {
      throw std::invalid_argument(
          fmt::format("fuzzy rule base: rule {} has only \"don't care\" antecedents", r + 1));
    }
    for (std::size_t j = 0; j < n_out_; ++j) {
      const OutputTerm t = rule.consequents[j];
      if (t != OutputTerm::kSmall && t != OutputTerm::kMedium && t != OutputTerm::kBig) {
        throw std::invalid_argument(
            fmt::format("fuzzy rule base: rule {} has an invalid term for output '{}'", r + 1,
                        outputs_[j].name));
      }
      centres_[r][j] = outputs_[j].centre(t);
    }
  }
}

std::size_t RuleBase::input_index(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (inputs_[i].name == name) return i;
  }
  return inputs_.size();
}

std::size_t RuleBase::output_index(std::string_view name) const noexcept {
  for (std::size_t j = 0; j < outputs_.size(); ++j) {
    if (outputs_[j].name == name) return j;
  }
  return outputs_.size();
}

void RuleBase::fallback(std::span<double> outputs, std::span<double> strengths) const noexcept {
  const std::size_t n_out = std::min(outputs.size(), n_out_);
  for (std::size_t j = 0; j < n_out; ++j) outputs[j] = medium_[j];
  for (double& w : strengths) w = 0.0;
}

EvalResult RuleBase::evaluate(std::span<const double> inputs, std::span<double> outputs,
                              std::span<double> strengths) const noexcept {
  EvalResult result;
  if (inputs.size() != n_in_ || outputs.size() != n_out_ ||
      (!strengths.empty() && strengths.size() != n_rules_)) {
    result.status = EvalStatus::kBadSize;
    fallback(outputs, strengths);
    return result;
  }

  // singleton fuzzifier: memberships of every input in both terms
  std::array<double, kMaxInputs> mu_pos{};
  std::array<double, kMaxInputs> mu_neg{};
  for (std::size_t i = 0; i < n_in_; ++i) {
    const double x = inputs[i];
    result.nan_input = result.nan_input || std::isnan(x);
    mu_pos[i] = positive(x, k_p_[i]);
    mu_neg[i] = negative(x, k_n_[i]);
  }

  // product inference: w_r = prod of the antecedent memberships
  std::array<double, kMaxRules> w{};
  double sum = 0.0;
  double w_max = 0.0;
  for (std::size_t r = 0; r < n_rules_; ++r) {
    double p = 1.0;
    for (std::size_t i = 0; i < n_in_; ++i) {
      switch (antecedents_[r][i]) {
        case InputTerm::kPositive:
          p *= mu_pos[i];
          break;
        case InputTerm::kNegative:
          p *= mu_neg[i];
          break;
        case InputTerm::kAny:
          break;
      }
    }
    w[r] = p;
    sum += p;
    w_max = std::max(w_max, p);
  }
  result.strength_sum = sum;

  if (!(w_max > 0.0) || !std::isfinite(sum)) {
    result.status = EvalStatus::kNoRuleFired;
    fallback(outputs, strengths);
    return result;
  }

  // centre average; the strengths are scaled by the largest one so that tiny (even subnormal)
  // strengths still give a convex combination of the centres
  std::array<double, kMaxRules> q{};
  double den = 0.0;
  for (std::size_t r = 0; r < n_rules_; ++r) {
    q[r] = w[r] / w_max;
    den += q[r];
  }
  for (std::size_t j = 0; j < n_out_; ++j) {
    double num = 0.0;
    for (std::size_t r = 0; r < n_rules_; ++r) num += q[r] * centres_[r][j];
    outputs[j] = std::clamp(num / den, lo_[j], hi_[j]);
  }
  if (!strengths.empty()) {
    for (std::size_t r = 0; r < n_rules_; ++r) strengths[r] = w[r];
  }
  result.status = EvalStatus::kOk;
  return result;
}

}  // namespace fuzzyforce::fuzzy
