#pragma once
/// \file rule_sets.hpp
/// The paper's two rule bases (Huang, Ge, Lee 2003, Section 3) as tables, builders for the
/// RuleBase engine, and the closed form eq. 20 of Rule Set 2.
///
/// Force inputs, with e_fm = f_dm - f_m, e_fmin = f_dm - f_max, e_fmax = f_dm - f_min:
///   A = e_fm - e_fmax = f_min - f_m   (A positive: the contact force is below f_min)
///   B = e_fm - e_fmin = f_max - f_m   (B negative: the contact force is above f_max)
/// "B positive and A negative" is the admissible band f_min < f_m < f_max (eq. 10, 12).

#include <array>
#include <cstddef>
#include <optional>

#include "fuzzyforce/fuzzy/rule_base.hpp"

namespace fuzzyforce::fuzzy {

/// One row of a rule table: the antecedent term of every input, the consequent of every output.
template <std::size_t NIn, std::size_t NOut>
struct RuleRow {
  std::array<InputTerm, NIn> when;
  std::array<OutputTerm, NOut> then;
};

/// Short names for writing rule tables.
namespace table {
inline constexpr InputTerm kPos = InputTerm::kPositive;
inline constexpr InputTerm kNeg = InputTerm::kNegative;
inline constexpr InputTerm kAny = InputTerm::kAny;
inline constexpr OutputTerm kSmall = OutputTerm::kSmall;
inline constexpr OutputTerm kMed = OutputTerm::kMedium;
inline constexpr OutputTerm kBig = OutputTerm::kBig;
}  // namespace table

/// Parameters of both rule sets. Defaults are the paper's Section 4 values (d_s = 5,
/// d_med = 15, d_b = 25, lambda = 5, k_p = k_n = 1); the gaussian widths are not given there.
struct RuleSetParams {
  double d_small = 5.0;    ///< d_s, centre of "d_m is small" (eq. 16), > 0
  double d_medium = 15.0;  ///< d_med, centre of "d_m is medium" (eq. 17), > 0; the fallback
  double d_big = 25.0;     ///< d_b, centre of "d_m is big" (eq. 15), > 0
  double lambda = 5.0;     ///< lambda of eq. 18-19 (s = n^T de + lambda n^T e, k_m = lambda d_m)
  double k_p = 1.0;        ///< slope of "positive" (eq. 13) for every input, > 0
  double k_n = 1.0;        ///< slope of "negative" (eq. 14) for every input, > 0
  double k_small = 1.0;    ///< k_s, gaussian width of "small" (eq. 16); FLL/documentation only
  double k_medium = 1.0;   ///< k_med, gaussian width of "medium" (eq. 17); FLL/documentation only
  double k_big = 1.0;      ///< k_b, gaussian width of "big" (eq. 15); FLL/documentation only
  std::optional<double> km_small;   ///< centre of "k_m is small"; default lambda * d_small
  std::optional<double> km_medium;  ///< centre of "k_m is medium"; default lambda * d_medium
  std::optional<double> km_big;     ///< centre of "k_m is big"; default lambda * d_big
  /// Slopes for the force inputs A and B only (forces in newtons and errors in metres live on
  /// different scales); default k_p and k_n, as in the paper.
  std::optional<double> force_k_p;
  std::optional<double> force_k_n;  ///< see force_k_p
};

/// Fuzzy Rules Set 1: inputs n^T de_r, n^T e_r, A, B; outputs d_m and k_m; 9 rules.
namespace rule_set_1 {
inline constexpr std::size_t kDe = 0;  ///< input n^T de_r (normal velocity error)
inline constexpr std::size_t kE = 1;   ///< input n^T e_r (normal position error)
inline constexpr std::size_t kA = 2;   ///< input A = e_fm - e_fmax
inline constexpr std::size_t kB = 3;   ///< input B = e_fm - e_fmin
inline constexpr std::size_t kDm = 0;  ///< output d_m
inline constexpr std::size_t kKm = 1;  ///< output k_m
inline constexpr std::size_t kNumInputs = 4;
inline constexpr std::size_t kNumOutputs = 2;
inline constexpr std::size_t kNumRules = 9;

using table::kAny;
using table::kBig;
using table::kMed;
using table::kNeg;
using table::kPos;
using table::kSmall;

/// The rules in the paper's order.
// clang-format off
inline constexpr std::array<RuleRow<kNumInputs, kNumOutputs>, kNumRules> kTable = {{
    //  n^T de  n^T e  A      B          d_m     k_m
    {{kPos,   kPos,  kPos,  kAny},   {kSmall, kSmall}},  // 1
    {{kPos,   kPos,  kAny,  kNeg},   {kBig,   kBig  }},  // 2
    {{kPos,   kNeg,  kPos,  kAny},   {kSmall, kBig  }},  // 3
    {{kPos,   kNeg,  kAny,  kNeg},   {kBig,   kSmall}},  // 4
    {{kNeg,   kPos,  kPos,  kAny},   {kBig,   kSmall}},  // 5
    {{kNeg,   kPos,  kAny,  kNeg},   {kSmall, kBig  }},  // 6
    {{kNeg,   kNeg,  kPos,  kAny},   {kBig,   kBig  }},  // 7
    {{kNeg,   kNeg,  kAny,  kNeg},   {kSmall, kSmall}},  // 8
    {{kAny,   kAny,  kNeg,  kPos},   {kMed,   kMed  }},  // 9
}};
// clang-format on
}  // namespace rule_set_1

/// Fuzzy Rules Set 2: inputs s, A, B; output d_m; 5 rules.
namespace rule_set_2 {
inline constexpr std::size_t kS = 0;   ///< input s = n^T de_r + lambda n^T e_r (eq. 18)
inline constexpr std::size_t kA = 1;   ///< input A = e_fm - e_fmax
inline constexpr std::size_t kB = 2;   ///< input B = e_fm - e_fmin
inline constexpr std::size_t kDm = 0;  ///< output d_m
inline constexpr std::size_t kNumInputs = 3;
inline constexpr std::size_t kNumOutputs = 1;
inline constexpr std::size_t kNumRules = 5;

using table::kAny;
using table::kBig;
using table::kMed;
using table::kNeg;
using table::kPos;
using table::kSmall;

/// The rules in the paper's order.
// clang-format off
inline constexpr std::array<RuleRow<kNumInputs, kNumOutputs>, kNumRules> kTable = {{
    //  s      A      B          d_m
    {{kPos,  kPos,  kAny},   {kSmall}},  // 1
    {{kPos,  kAny,  kNeg},   {kBig  }},  // 2
    {{kNeg,  kPos,  kAny},   {kBig  }},  // 3
    {{kNeg,  kAny,  kNeg},   {kSmall}},  // 4
    {{kAny,  kNeg,  kPos},   {kMed  }},  // 5
}};
// clang-format on
}  // namespace rule_set_2

/// Builds Rule Set 1 (inputs "n_de", "n_e", "A", "B"; outputs "d_m", "k_m").
/// \throws std::invalid_argument if a slope, width, centre or lambda is not finite and > 0
[[nodiscard]] RuleBase make_rule_set_1(const RuleSetParams& params = {});

/// Builds Rule Set 2 (inputs "s", "A", "B"; output "d_m").
/// \throws std::invalid_argument if a slope, width, centre or lambda is not finite and > 0
[[nodiscard]] RuleBase make_rule_set_2(const RuleSetParams& params = {});

/// Result of the closed form eq. 20.
struct RuleSet2ClosedForm {
  double d_m = 0.0;  ///< w1 d_s + w2 d_b + w3 d_med, or d_med on fallback
  double w1 = 0.0;   ///< normalised weight of "small" (rules 1 and 4); 0 on fallback
  double w2 = 0.0;   ///< normalised weight of "big" (rules 2 and 3); 0 on fallback
  double w3 = 0.0;   ///< normalised weight of "medium" (rule 5); 0 on fallback
  double w = 0.0;    ///< sum of the five firing strengths (the paper's w)
  EvalStatus status = EvalStatus::kNoRuleFired;
  bool nan_input = false;  ///< s, a or b was NaN (its memberships were taken as 0)

  /// True when d_m is a genuine centre average (not the fallback).
  [[nodiscard]] constexpr bool ok() const noexcept { return status == EvalStatus::kOk; }
};

/// Rule Set 2 in the closed form of eq. 20, without the engine:
///   w1 = [mu_p(s) mu_p(A) + mu_n(s) mu_n(B)] / w,  w2 = [mu_p(s) mu_n(B) + mu_n(s) mu_p(A)] / w,
///   w3 = mu_p(B) mu_n(A) / w,  w = [mu_p(s) + mu_n(s)] [mu_p(A) + mu_n(B)] + mu_p(B) mu_n(A),
///   d_m = w1 d_s + w2 d_b + w3 d_med.
/// Same results and fallback (w = 0 or not finite: d_m = d_med) as make_rule_set_2's engine.
/// \param s s of eq. 18
/// \param a A = e_fm - e_fmax
/// \param b B = e_fm - e_fmin
/// \param params slopes and centres (assumed valid, as make_rule_set_2 checks them)
[[nodiscard]] RuleSet2ClosedForm rule_set_2_closed_form(double s, double a, double b,
                                                        const RuleSetParams& params) noexcept;

}  // namespace fuzzyforce::fuzzy
