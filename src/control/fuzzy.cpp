#include "fuzzyforce/control/fuzzy.hpp"

#include <array>
#include <cmath>
#include <string>

namespace fuzzyforce {

FuzzyUnidirectionalController::FuzzyUnidirectionalController(const RobotModel& nominal,
                                                             const ForceTargets& targets,
                                                             double m_m,
                                                             const fuzzy::RuleSetParams& params)
    : TaskSpaceController(nominal, targets, m_m),
      params_(params),
      rules_(fuzzy::make_rule_set_2(params)) {}

Status FuzzyUnidirectionalController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  // eq. 11-12 and 18
  const double f_m = in.normal.dot(in.force);
  const double e_fm = targets_.f_dm - f_m;
  const double e_fmin = targets_.f_dm - targets_.f_max;
  const double e_fmax = targets_.f_dm - targets_.f_min;
  const double s = in.normal.dot(e_dot()) + params_.lambda * in.normal.dot(e());
  // eq. 20, then k_m = lambda d_m (eq. 19)
  const auto cf = fuzzy::rule_set_2_closed_form(s, e_fm - e_fmax, e_fm - e_fmin, params_);
  out.s = s;
  out.fuzzy_fallback = !cf.ok();
  out.strengths[0] = cf.w1;
  out.strengths[1] = cf.w2;
  out.strengths[2] = cf.w3;
  return torque(in, cf.d_m, params_.lambda * cf.d_m, out);
}

FuzzyRuleSet1Controller::FuzzyRuleSet1Controller(const RobotModel& nominal,
                                                 const ForceTargets& targets, double m_m,
                                                 const fuzzy::RuleSetParams& params)
    : TaskSpaceController(nominal, targets, m_m),
      params_(params),
      rules_(fuzzy::make_rule_set_1(params)) {}

std::vector<std::string> FuzzyRuleSet1Controller::strength_names() const {
  std::vector<std::string> names;
  for (std::size_t r = 0; r < fuzzy::rule_set_1::kNumRules; ++r) {
    names.push_back("r" + std::to_string(r + 1));
  }
  return names;
}

Status FuzzyRuleSet1Controller::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  namespace rs1 = fuzzy::rule_set_1;
  const double f_m = in.normal.dot(in.force);
  const double e_fm = targets_.f_dm - f_m;
  const double e_fmin = targets_.f_dm - targets_.f_max;
  const double e_fmax = targets_.f_dm - targets_.f_min;
  std::array<double, rs1::kNumInputs> x{};
  x[rs1::kDe] = in.normal.dot(e_dot());
  x[rs1::kE] = in.normal.dot(e());
  x[rs1::kA] = e_fm - e_fmax;
  x[rs1::kB] = e_fm - e_fmin;
  std::array<double, rs1::kNumOutputs> y{};
  std::array<double, rs1::kNumRules> w{};
  const auto res = rules_.evaluate(x, y, w);
  out.s = x[rs1::kDe] + params_.lambda * x[rs1::kE];
  out.fuzzy_fallback = !res.ok();
  const double sum = res.ok() ? res.strength_sum : 1.0;
  for (std::size_t r = 0; r < rs1::kNumRules; ++r) out.strengths[r] = res.ok() ? w[r] / sum : 0.0;
  return torque(in, y[rs1::kDm], y[rs1::kKm], out);
}

}  // namespace fuzzyforce
