#pragma once
/// \file rule_base.hpp
/// Fuzzy rule engine of the paper (Huang, Ge, Lee 2003, Section 3): singleton fuzzifier, product
/// inference (product t-norm over the antecedents) and centre-average defuzzifier, eq. 20:
///
///     y_j = sum_r w_r c_j(r) / sum_r w_r,   w_r = prod_i mu_(term r,i)(x_i)
///
/// where mu is eq. 13 (positive) or eq. 14 (negative) and c_j(r) is the centre of the term that
/// rule r gives output j. The gaussian widths of the output terms (eq. 15-17) do not enter a
/// centre average: they are kept only for documentation and the FLL export.
///
/// Rules are data: a RuleBase is built once (may allocate, throws std::invalid_argument on a bad
/// table) and evaluated in real time (noexcept, no allocation, fixed-capacity arrays).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzyforce::fuzzy {

/// Largest number of inputs of a rule base.
inline constexpr std::size_t kMaxInputs = 8;
/// Largest number of outputs of a rule base.
inline constexpr std::size_t kMaxOutputs = 4;
/// Largest number of rules of a rule base.
inline constexpr std::size_t kMaxRules = 32;

/// Antecedent term of one input in one rule.
enum class InputTerm : std::uint8_t {
  kAny,       ///< don't care: the input does not appear in the rule
  kPositive,  ///< "x is positive", eq. 13
  kNegative,  ///< "x is negative", eq. 14
};

/// Consequent term of one output in one rule.
enum class OutputTerm : std::uint8_t {
  kSmall,   ///< centre d_s (eq. 16)
  kMedium,  ///< centre d_med (eq. 17)
  kBig,     ///< centre d_b (eq. 15)
};

/// Every antecedent term, in enum order (their names: to_string), for a front end that reads
/// terms by name.
inline constexpr std::array<InputTerm, 3> kInputTerms{InputTerm::kAny, InputTerm::kPositive,
                                                      InputTerm::kNegative};
/// Every consequent term, in enum order (their names: to_string).
inline constexpr std::array<OutputTerm, 3> kOutputTerms{OutputTerm::kSmall, OutputTerm::kMedium,
                                                        OutputTerm::kBig};

/// Lowercase name of a term ("any", "positive", "negative").
[[nodiscard]] std::string_view to_string(InputTerm t) noexcept;
/// Lowercase name of a term ("small", "medium", "big").
[[nodiscard]] std::string_view to_string(OutputTerm t) noexcept;

/// One input variable: its name and the slopes of its positive/negative terms (eq. 13-14).
struct InputSpec {
  std::string name;  ///< identifier [A-Za-z_][A-Za-z0-9_]*, unique in the rule base
  double k_p = 1.0;  ///< slope of "positive", finite and > 0
  double k_n = 1.0;  ///< slope of "negative", finite and > 0
};

/// One output variable: its name, the centres of small/medium/big, and their gaussian widths
/// (eq. 15-17). The widths do not change a centre average; they are exported to FLL only.
struct OutputSpec {
  std::string name;       ///< identifier, unique in the rule base
  double c_small = 0.0;   ///< d_s (or the k_m counterpart), finite
  double c_medium = 0.0;  ///< d_med, finite; also the fallback value
  double c_big = 0.0;     ///< d_b, finite
  double k_small = 1.0;   ///< k_s, finite and > 0 (documentation/FLL only)
  double k_medium = 1.0;  ///< k_med, finite and > 0 (documentation/FLL only)
  double k_big = 1.0;     ///< k_b, finite and > 0 (documentation/FLL only)

  /// Centre of a term.
  [[nodiscard]] double centre(OutputTerm t) const noexcept;
};

/// One rule: IF x_0 is a_0 and ... THEN y_0 is b_0 and ...; one entry per input and per output.
struct RuleSpec {
  std::vector<InputTerm> antecedents;   ///< size n_inputs, kAny for inputs not in the rule
  std::vector<OutputTerm> consequents;  ///< size n_outputs
};

/// Outcome of an evaluation.
enum class EvalStatus : std::uint8_t {
  kOk,           ///< at least one rule fired; outputs are the centre average (eq. 20)
  kNoRuleFired,  ///< the sum of strengths was 0 or not finite; outputs are the medium centres
  kBadSize,      ///< a span had the wrong size; outputs (as far as they exist) are the medium
                 ///< centres and strengths are 0
};

/// Lowercase name of a status.
[[nodiscard]] std::string_view to_string(EvalStatus s) noexcept;

/// Flags and totals of one evaluation.
struct EvalResult {
  EvalStatus status = EvalStatus::kNoRuleFired;
  bool nan_input = false;     ///< some input was NaN (its memberships were taken as 0)
  double strength_sum = 0.0;  ///< sum of the firing strengths, w in eq. 20

  /// True when the outputs are a genuine centre average (not the fallback).
  [[nodiscard]] constexpr bool ok() const noexcept { return status == EvalStatus::kOk; }
};

/// A product-inference rule base with centre-average defuzzification (eq. 20).
class RuleBase {
 public:
  /// Builds and validates a rule base.
  /// \throws std::invalid_argument with a message naming the offending input, output or rule
  ///         (sizes beyond kMaxInputs/kMaxOutputs/kMaxRules, bad names, non-finite or
  ///         non-positive slopes or widths, non-finite centres, wrong row sizes, a rule whose
  ///         antecedents are all "don't care").
  RuleBase(std::vector<InputSpec> inputs, std::vector<OutputSpec> outputs,
           std::vector<RuleSpec> rules);

  /// Fires every rule and defuzzifies every output (eq. 20). Real-time safe.
  /// \param inputs crisp inputs, size n_inputs(), in input order
  /// \param outputs receives one value per output, size n_outputs(); always finite and inside
  ///        [min centre, max centre] of its output
  /// \param strengths receives the firing strength w_r of each rule, size n_rules(), or empty
  ///        when not wanted
  /// \return the status: when no rule fires (sum of strengths 0 or not finite) every output is
  ///         its medium centre and status is kNoRuleFired; never NaN, never a stale value
  [[nodiscard]] EvalResult evaluate(std::span<const double> inputs, std::span<double> outputs,
                                    std::span<double> strengths) const noexcept;

  /// Same as evaluate(inputs, outputs, {}).
  [[nodiscard]] EvalResult evaluate(std::span<const double> inputs,
                                    std::span<double> outputs) const noexcept {
    return evaluate(inputs, outputs, {});
  }

  [[nodiscard]] std::size_t n_inputs() const noexcept { return inputs_.size(); }
  [[nodiscard]] std::size_t n_outputs() const noexcept { return outputs_.size(); }
  [[nodiscard]] std::size_t n_rules() const noexcept { return rules_.size(); }
  [[nodiscard]] const InputSpec& input(std::size_t i) const { return inputs_.at(i); }
  [[nodiscard]] const OutputSpec& output(std::size_t j) const { return outputs_.at(j); }
  [[nodiscard]] const RuleSpec& rule(std::size_t r) const { return rules_.at(r); }
  [[nodiscard]] const std::vector<InputSpec>& inputs() const noexcept { return inputs_; }
  [[nodiscard]] const std::vector<OutputSpec>& outputs() const noexcept { return outputs_; }
  [[nodiscard]] const std::vector<RuleSpec>& rules() const noexcept { return rules_; }

  /// Index of the input with this name, or n_inputs() if there is none.
  [[nodiscard]] std::size_t input_index(std::string_view name) const noexcept;
  /// Index of the output with this name, or n_outputs() if there is none.
  [[nodiscard]] std::size_t output_index(std::string_view name) const noexcept;

 private:
  void fallback(std::span<double> outputs, std::span<double> strengths) const noexcept;

  // configuration, for introspection and export; evaluation reads only the arrays below
  std::vector<InputSpec> inputs_;
  std::vector<OutputSpec> outputs_;
  std::vector<RuleSpec> rules_;

  std::size_t n_in_ = 0;
  std::size_t n_out_ = 0;
  std::size_t n_rules_ = 0;
  std::array<double, kMaxInputs> k_p_{};
  std::array<double, kMaxInputs> k_n_{};
  std::array<std::array<InputTerm, kMaxInputs>, kMaxRules> antecedents_{};
  std::array<std::array<double, kMaxOutputs>, kMaxRules> centres_{};
  std::array<double, kMaxOutputs> medium_{};
  std::array<double, kMaxOutputs> lo_{};
  std::array<double, kMaxOutputs> hi_{};
};

}  // namespace fuzzyforce::fuzzy
