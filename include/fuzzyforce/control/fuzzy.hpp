#pragma once
/// \file fuzzy.hpp
/// The paper's fuzzy unidirectional force controllers (Section 3): eq. 7 with d_m (and k_m)
/// tuned at every update by a fuzzy rule base from the normal errors and the force-error bounds.
///
/// Signals (eq. 11-12, 18), with f_m = n^T f the measured normal force:
///   e_fm = f_dm - f_m,  e_fmin = f_dm - f_max,  e_fmax = f_dm - f_min,
///   A = e_fm - e_fmax = f_min - f_m,  B = e_fm - e_fmin = f_max - f_m,
///   s = n^T e_dot + lambda n^T e.

#include <string>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/fuzzy/rule_base.hpp"
#include "fuzzyforce/fuzzy/rule_sets.hpp"

namespace fuzzyforce {

/// `fuzzy_unidirectional`: Rule Set 2 in the closed form of eq. 20 gives d_m, k_m = lambda d_m
/// (eq. 19). Reports the normalised weights w1 (small), w2 (big), w3 (medium).
class FuzzyUnidirectionalController final : public TaskSpaceController {
 public:
  /// Throws std::invalid_argument for invalid parameters.
  FuzzyUnidirectionalController(const RobotModel& nominal, const ForceTargets& targets, double m_m,
                                const fuzzy::RuleSetParams& params);
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "fuzzy_unidirectional"; }
  std::vector<std::string> strength_names() const override { return {"w1", "w2", "w3"}; }
  const fuzzy::RuleSetParams& params() const noexcept { return params_; }
  /// The rule base the closed form implements (for FLL export and checks).
  const fuzzy::RuleBase& rule_base() const noexcept { return rules_; }

 private:
  fuzzy::RuleSetParams params_;
  fuzzy::RuleBase rules_;
};

/// `fuzzy_rule_set_1`: Rule Set 1 (9 rules) gives d_m and k_m from n^T e_dot, n^T e, A and B,
/// each output with its own centres. Reports the nine normalised rule strengths r1..r9.
class FuzzyRuleSet1Controller final : public TaskSpaceController {
 public:
  FuzzyRuleSet1Controller(const RobotModel& nominal, const ForceTargets& targets, double m_m,
                          const fuzzy::RuleSetParams& params);
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "fuzzy_rule_set_1"; }
  std::vector<std::string> strength_names() const override;
  const fuzzy::RuleBase& rule_base() const noexcept { return rules_; }

 private:
  fuzzy::RuleSetParams params_;
  fuzzy::RuleBase rules_;
};

}  // namespace fuzzyforce
