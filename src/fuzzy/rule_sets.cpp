#include "fuzzyforce/fuzzy/rule_sets.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzyforce/fuzzy/membership.hpp"

namespace fuzzyforce::fuzzy {

namespace {

void require_positive(const char* what, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw std::invalid_argument(
        fmt::format("fuzzy rule set parameters: {} must be finite and > 0, got {}", what, v));
  }
}

void check_params(const RuleSetParams& p) {
  require_positive("d_small", p.d_small);
  require_positive("d_medium", p.d_medium);
  require_positive("d_big", p.d_big);
  require_positive("lambda", p.lambda);
  require_positive("k_p", p.k_p);
  require_positive("k_n", p.k_n);
  require_positive("k_small", p.k_small);
  require_positive("k_medium", p.k_medium);
  require_positive("k_big", p.k_big);
  if (p.km_small) require_positive("km_small", *p.km_small);
  if (p.km_medium) require_positive("km_medium", *p.km_medium);
  if (p.km_big) require_positive("km_big", *p.km_big);
  if (p.force_k_p) require_positive("force_k_p", *p.force_k_p);
  if (p.force_k_n) require_positive("force_k_n", *p.force_k_n);
}

InputSpec motion_input(const char* name, const RuleSetParams& p) { return {name, p.k_p, p.k_n}; }

InputSpec force_input(const char* name, const RuleSetParams& p) {
  return {name, p.force_k_p.value_or(p.k_p), p.force_k_n.value_or(p.k_n)};
}

OutputSpec d_output(const RuleSetParams& p) {
  return {"d_m", p.d_small, p.d_medium, p.d_big, p.k_small, p.k_medium, p.k_big};
}

OutputSpec k_output(const RuleSetParams& p) {
  return {"k_m",
          p.km_small.value_or(p.lambda * p.d_small),
          p.km_medium.value_or(p.lambda * p.d_medium),
          p.km_big.value_or(p.lambda * p.d_big),
          p.k_small,
          p.k_medium,
          p.k_big};
}

template <std::size_t NIn, std::size_t NOut, std::size_t NRules>
std::vector<RuleSpec> to_rules(const std::array<RuleRow<NIn, NOut>, NRules>& rows) {
  std::vector<RuleSpec> rules;
  rules.reserve(NRules);
  for (const auto& row : rows) {
    rules.push_back({{row.when.begin(), row.when.end()}, {row.then.begin(), row.then.end()}});
  }
  return rules;
}

}  // namespace

RuleBase make_rule_set_1(const RuleSetParams& params) {
  check_params(params);
  return RuleBase({motion_input("n_de", params), motion_input("n_e", params),
                   force_input("A", params), force_input("B", params)},
                  {d_output(params), k_output(params)}, to_rules(rule_set_1::kTable));
}

RuleBase make_rule_set_2(const RuleSetParams& params) {
  check_params(params);
  return RuleBase({motion_input("s", params), force_input("A", params), force_input("B", params)},
                  {d_output(params)}, to_rules(rule_set_2::kTable));
}

namespace {

// positive(x, k_p) and negative(x, k_n); with k_p == k_n (the paper's case) both come from one
// exp, bit for bit equal to the two separate calls (the cost of the closed form is its exps)
inline void membership_pair(double x, double k_p, double k_n, double& pos, double& neg) noexcept {
  if (k_p != k_n) {
    pos = positive(x, k_p);
    neg = negative(x, k_n);
    return;
  }
  const double z = k_p * x;
  if (std::isnan(z)) {
    pos = neg = 0.0;
    return;
  }
  const double e = std::exp(-std::abs(z));
  const double big = 1.0 / (1.0 + e), small = e / (1.0 + e);
  pos = z >= 0.0 ? big : small;
  neg = z > 0.0 ? small : big;
}

}  // namespace

RuleSet2ClosedForm rule_set_2_closed_form(double s, double a, double b,
                                          const RuleSetParams& params) noexcept {
  RuleSet2ClosedForm r;
  r.nan_input = std::isnan(s) || std::isnan(a) || std::isnan(b);
  const double kp_f = params.force_k_p.value_or(params.k_p);
  const double kn_f = params.force_k_n.value_or(params.k_n);
  double ps, ns, pa, na, pb, nb;
  membership_pair(s, params.k_p, params.k_n, ps, ns);
  membership_pair(a, kp_f, kn_f, pa, na);
  membership_pair(b, kp_f, kn_f, pb, nb);

  const double small = ps * pa + ns * nb;
  const double big = ps * nb + ns * pa;
  const double medium = pb * na;
  r.w = (ps + ns) * (pa + nb) + medium;
  if (!(r.w > 0.0) || !std::isfinite(r.w)) {
    r.d_m = params.d_medium;
    r.status = EvalStatus::kNoRuleFired;
    return r;
  }
  r.w1 = small / r.w;
  r.w2 = big / r.w;
  r.w3 = medium / r.w;
  const double lo = std::min({params.d_small, params.d_medium, params.d_big});
  const double hi = std::max({params.d_small, params.d_medium, params.d_big});
  r.d_m = std::clamp(r.w1 * params.d_small + r.w2 * params.d_big + r.w3 * params.d_medium, lo, hi);
  r.status = EvalStatus::kOk;
  return r;
}

}  // namespace fuzzyforce::fuzzy
