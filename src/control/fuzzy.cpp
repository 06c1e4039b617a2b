#include "fuzzyforce/control/fuzzy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "fuzzyforce/core/fixed_size.hpp"

namespace fuzzyforce {

namespace {

// every signal of fuzzy/signals.hpp at this update (e, e_dot from prepare()), for M task rows
// (2: the planar arm's fixed-size path, kAnySize: any task; core/fixed_size.hpp)
template <int M>
fuzzy::SignalValues signals_sized(const ControlInput& in, const VectorX& force, const VectorX& e,
                                  const VectorX& e_dot, const ForceTargets& t,
                                  double lambda) noexcept {
  const auto n = sized<M>(in.normal);
  return fuzzy::signal_values(n.dot(sized<M>(e_dot)), n.dot(sized<M>(e)), lambda,
                              n.dot(sized<M>(force)), t.f_dm, t.f_min, t.f_max);
}

fuzzy::SignalValues signals_of(bool planar_2x2, const ControlInput& in, const VectorX& force,
                               const VectorX& e, const VectorX& e_dot, const ForceTargets& t,
                               double lambda) noexcept {
  return planar_2x2 ? signals_sized<2>(in, force, e, e_dot, t, lambda)
                    : signals_sized<kAnySize>(in, force, e, e_dot, t, lambda);
}

// w_r / sum w on success, zeros on the fallback
void normalise_strengths(const fuzzy::EvalResult& res, std::span<const double> w,
                         ControlOutput& out) noexcept {
  const double sum = res.ok() ? res.strength_sum : 1.0;
  for (std::size_t r = 0; r < w.size(); ++r) out.strengths[r] = res.ok() ? w[r] / sum : 0.0;
}

// CSV names of the rule strengths: r1..rN
std::vector<std::string> rule_names(std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t r = 0; r < n; ++r) names.push_back(fmt::format("r{}", r + 1));
  return names;
}

// output 0 is d_m; output 1, when declared, is k_m, else k_m = lambda d_m (eq. 19); both act on
// eq. 7's m_m
GainRange rule_base_gains(const fuzzy::RuleBase& rules, double lambda, double m_m) noexcept {
  const auto largest = [](const fuzzy::OutputSpec& o) {
    return std::max({o.c_small, o.c_medium, o.c_big});
  };
  const double d_max = largest(rules.outputs()[0]);
  const double k_max = rules.n_outputs() > 1 ? largest(rules.outputs()[1]) : lambda * d_max;
  return {d_max, k_max, m_m, m_m};
}

}  // namespace

FuzzyUnidirectionalController::FuzzyUnidirectionalController(
    std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets, double m_m,
    const fuzzy::RuleSetParams& params)
    : TaskSpaceController(std::move(nominal), targets, m_m),
      params_(params),
      rules_(fuzzy::make_rule_set_2(params)) {}

Status FuzzyUnidirectionalController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  // eq. 11-12 and 18
  using fuzzy::Signal;
  const fuzzy::SignalValues v =
      signals_of(planar_2x2_, in, force(in), e(), e_dot(), targets_, params_.lambda);
  const double s = value(v, Signal::kSlidingVariable);
  // eq. 20, then k_m = lambda d_m (eq. 19)
  const auto cf = fuzzy::rule_set_2_closed_form(s, value(v, Signal::kForceBelowMin),
                                                value(v, Signal::kForceAboveMax), params_);
  out.s = s;
  out.fuzzy_fallback = !cf.ok();
  out.strengths[0] = cf.w1;
  out.strengths[1] = cf.w2;
  out.strengths[2] = cf.w3;
  return torque(in, cf.d_m, params_.lambda * cf.d_m, out);
}

FuzzyRuleSet1Controller::FuzzyRuleSet1Controller(std::shared_ptr<const RobotModel> nominal,
                                                 const ForceTargets& targets, double m_m,
                                                 const fuzzy::RuleSetParams& params)
    : TaskSpaceController(std::move(nominal), targets, m_m),
      params_(params),
      rules_(fuzzy::make_rule_set_1(params)) {}

std::vector<std::string> FuzzyRuleSet1Controller::strength_names() const {
  return rule_names(fuzzy::rule_set_1::kNumRules);
}

Status FuzzyRuleSet1Controller::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  namespace rs1 = fuzzy::rule_set_1;
  using fuzzy::Signal;
  const fuzzy::SignalValues v =
      signals_of(planar_2x2_, in, force(in), e(), e_dot(), targets_, params_.lambda);
  std::array<double, rs1::kNumInputs> x{};
  x[rs1::kDe] = value(v, Signal::kNormalVelocityError);
  x[rs1::kE] = value(v, Signal::kNormalPositionError);
  x[rs1::kA] = value(v, Signal::kForceBelowMin);
  x[rs1::kB] = value(v, Signal::kForceAboveMax);
  std::array<double, rs1::kNumOutputs> y{};
  std::array<double, rs1::kNumRules> w{};
  const auto res = rules_.evaluate(x, y, w);
  out.s = value(v, Signal::kSlidingVariable);
  out.fuzzy_fallback = !res.ok();
  normalise_strengths(res, std::span<const double>(w), out);
  return torque(in, y[rs1::kDm], y[rs1::kKm], out);
}

FuzzyRuleBaseController::FuzzyRuleBaseController(std::shared_ptr<const RobotModel> nominal,
                                                 const ForceTargets& targets, double m_m,
                                                 fuzzy::RuleBase rules,
                                                 const std::vector<fuzzy::Signal>& signals,
                                                 double lambda)
    : TaskSpaceController(std::move(nominal), targets, m_m),
      rules_(std::move(rules)),
      lambda_(lambda) {
  if (!std::isfinite(lambda) || !(lambda > 0.0)) {
    throw std::invalid_argument(
        fmt::format("fuzzy_rule_base: lambda must be finite and > 0, got {}", lambda));
  }
  if (signals.size() != rules_.n_inputs()) {
    throw std::invalid_argument(
        fmt::format("fuzzy_rule_base: {} signals for a rule base with {} inputs", signals.size(),
                    rules_.n_inputs()));
  }
  if (rules_.n_outputs() < 1 || rules_.n_outputs() > 2) {
    throw std::invalid_argument(fmt::format(
        "fuzzy_rule_base: expected 1 output (d_m) or 2 (d_m, k_m), got {}", rules_.n_outputs()));
  }
  std::copy(signals.begin(), signals.end(), signals_.begin());
}

std::vector<std::string> FuzzyRuleBaseController::strength_names() const {
  return rule_names(rules_.n_rules());
}

Status FuzzyRuleBaseController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  const fuzzy::SignalValues v =
      signals_of(planar_2x2_, in, force(in), e(), e_dot(), targets_, lambda_);
  const std::size_t n_in = rules_.n_inputs();
  std::array<double, fuzzy::kMaxInputs> x{};
  for (std::size_t i = 0; i < n_in; ++i) x[i] = value(v, signals_[i]);
  std::array<double, fuzzy::kMaxOutputs> y{};
  std::array<double, fuzzy::kMaxRules> w{};
  const std::span<double> strengths(w.data(), rules_.n_rules());
  const auto res = rules_.evaluate(std::span<const double>(x.data(), n_in),
                                   std::span<double>(y.data(), rules_.n_outputs()), strengths);
  out.s = value(v, fuzzy::Signal::kSlidingVariable);
  out.fuzzy_fallback = !res.ok();
  normalise_strengths(res, strengths, out);
  const double d_m = y[0];
  const double k_m = rules_.n_outputs() > 1 ? y[1] : lambda_ * d_m;  // eq. 19
  return torque(in, d_m, k_m, out);
}

}  // namespace fuzzyforce

namespace fuzzyforce {

GainRange FuzzyUnidirectionalController::gain_range() const noexcept {
  return rule_base_gains(rules_, params_.lambda, m_m_);
}

GainRange FuzzyRuleSet1Controller::gain_range() const noexcept {
  return rule_base_gains(rules_, params_.lambda, m_m_);
}

GainRange FuzzyRuleBaseController::gain_range() const noexcept {
  return rule_base_gains(rules_, lambda_, m_m_);
}

}  // namespace fuzzyforce
