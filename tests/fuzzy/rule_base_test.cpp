#include "fuzzyforce/fuzzy/rule_base.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzyforce/fuzzy/membership.hpp"

namespace fuzzyforce::fuzzy {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr auto P = InputTerm::kPositive;
constexpr auto N = InputTerm::kNegative;
constexpr auto X = InputTerm::kAny;
constexpr auto S = OutputTerm::kSmall;
constexpr auto M = OutputTerm::kMedium;
constexpr auto B = OutputTerm::kBig;

void expect_invalid(const std::function<void()>& build, const std::string& needle) {
  try {
    build();
    ADD_FAILURE() << "no exception, expected one mentioning '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message '" << e.what() << "' does not mention '" << needle << "'";
  }
}

OutputSpec out_spec(const char* name, double s, double m, double b) {
  return {name, s, m, b, 1.0, 1.0, 1.0};
}

// y = small + (big - small) * mu_positive(x) for the two rules x pos -> big, x neg -> small
TEST(RuleBase, TwoRulesGiveLogisticInterpolation) {
  const double k = 0.8;
  const RuleBase rb({{"x", k, k}}, {out_spec("y", 2.0, 5.0, 9.0)}, {{{P}, {B}}, {{N}, {S}}});
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x_dist(-40.0, 40.0);
  for (int n = 0; n < 10000; ++n) {
    const double x = x_dist(rng);
    std::array<double, 1> in{x};
    std::array<double, 1> out{};
    std::array<double, 2> w{};
    const EvalResult r = rb.evaluate(in, out, w);
    ASSERT_TRUE(r.ok());
    const double mu = 1.0 / (1.0 + std::exp(-k * x));
    EXPECT_NEAR(out[0], 2.0 + 7.0 * mu, 1e-13);
    EXPECT_NEAR(w[0], mu, 1e-15);
    EXPECT_NEAR(w[1], 1.0 - mu, 1e-15);
    EXPECT_NEAR(r.strength_sum, 1.0, 1e-15);
  }
}

TEST(RuleBase, SingleRuleGivesItsCentreExactly) {
  const RuleBase rb({{"x", 1.0, 1.0}}, {out_spec("y", 2.0, 5.0, 9.0)}, {{{N}, {B}}});
  for (double x : {-1e3, -1.0, 0.0, 3.0, 30.0}) {
    std::array<double, 1> in{x};
    std::array<double, 1> out{};
    ASSERT_TRUE(rb.evaluate(in, out).ok());
    EXPECT_EQ(out[0], 9.0) << x;
  }
}

TEST(RuleBase, StrengthsAreProductsOfMemberships) {
  const RuleBase rb({{"a", 0.5, 2.0}, {"b", 3.0, 0.25}, {"c", 1.0, 1.0}},
                    {out_spec("y", 1.0, 2.0, 4.0), out_spec("z", -3.0, 0.0, 3.0)},
                    {{{P, N, X}, {S, B}}, {{N, X, P}, {B, S}}, {{X, P, N}, {M, M}}});
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> x_dist(-5.0, 5.0);
  for (int n = 0; n < 5000; ++n) {
    const std::array<double, 3> in{x_dist(rng), x_dist(rng), x_dist(rng)};
    std::array<double, 2> out{};
    std::array<double, 3> w{};
    ASSERT_TRUE(rb.evaluate(in, out, w).ok());
    const double w0 = positive(in[0], 0.5) * negative(in[1], 0.25);
    const double w1 = negative(in[0], 2.0) * positive(in[2], 1.0);
    const double w2 = positive(in[1], 3.0) * negative(in[2], 1.0);
    EXPECT_NEAR(w[0], w0, 1e-15);
    EXPECT_NEAR(w[1], w1, 1e-15);
    EXPECT_NEAR(w[2], w2, 1e-15);
    const double sum = w0 + w1 + w2;
    // each output uses its own centres
    EXPECT_NEAR(out[0], (w0 * 1.0 + w1 * 4.0 + w2 * 2.0) / sum, 1e-13);
    EXPECT_NEAR(out[1], (w0 * 3.0 + w1 * -3.0 + w2 * 0.0) / sum, 1e-13);
  }
}

TEST(RuleBase, DontCareInputHasNoInfluence) {
  const RuleBase rb({{"a", 1.0, 1.0}, {"b", 1.0, 1.0}}, {out_spec("y", 1.0, 2.0, 4.0)},
                    {{{P, X}, {S}}, {{N, X}, {B}}});
  for (double a : {-2.0, 0.3, 4.0}) {
    std::array<double, 1> ref{};
    std::array<double, 2> in{a, 0.0};
    ASSERT_TRUE(rb.evaluate(in, ref).ok());
    for (double b : {-1e300, -3.0, 7.0, kInf, kNaN}) {
      in = {a, b};
      std::array<double, 1> out{};
      const EvalResult r = rb.evaluate(in, out);
      EXPECT_EQ(out[0], ref[0]) << "a=" << a << " b=" << b;
      EXPECT_TRUE(r.ok());
      EXPECT_EQ(r.nan_input, std::isnan(b));
    }
  }
}

TEST(RuleBase, FallbackWhenNoRuleFires) {
  const RuleBase rb({{"a", 1.0, 1.0}, {"b", 1.0, 1.0}},
                    {out_spec("y", 1.0, 2.5, 4.0), out_spec("z", 10.0, 20.0, 30.0)},
                    {{{P, X}, {S, B}}, {{X, N}, {B, S}}});
  struct Input {
    double a;
    double b;
    bool nan;
  };
  // nan (membership 0), -inf/+inf limits and underflow all leave every strength at 0
  for (const Input& c : {Input{kNaN, kNaN, true}, Input{-kInf, kInf, false},
                         Input{-1e4, 1e4, false}, Input{kNaN, 1e3, true}}) {
    std::array<double, 2> in{c.a, c.b};
    std::array<double, 2> out{123.0, 456.0};  // stale values must be overwritten
    std::array<double, 2> w{7.0, 8.0};
    const EvalResult r = rb.evaluate(in, out, w);
    EXPECT_EQ(r.status, EvalStatus::kNoRuleFired) << c.a << " " << c.b;
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.nan_input, c.nan);
    EXPECT_EQ(r.strength_sum, 0.0);
    EXPECT_EQ(out[0], 2.5);
    EXPECT_EQ(out[1], 20.0);
    EXPECT_EQ(w[0], 0.0);
    EXPECT_EQ(w[1], 0.0);
  }
}

TEST(RuleBase, SubnormalStrengthsStillAverageCorrectly) {
  // both strengths are exp(-740) (subnormal): w * c alone would lose most digits
  const RuleBase rb({{"a", 1.0, 1.0}, {"b", 1.0, 1.0}}, {out_spec("y", 0.3, 0.5, 0.7)},
                    {{{P, X}, {S}}, {{X, P}, {B}}});
  std::array<double, 2> in{-740.0, -740.0};
  std::array<double, 1> out{};
  std::array<double, 2> w{};
  const EvalResult r = rb.evaluate(in, out, w);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(w[0], 0.0);
  EXPECT_LT(w[0], std::numeric_limits<double>::min());
  EXPECT_NEAR(out[0], 0.5, 1e-15);
}

TEST(RuleBase, OutputsFiniteAndInsideCentresForExtremeInputs) {
  const RuleBase rb(
      {{"a", 1e3, 1e-3}, {"b", 1.0, 7.0}, {"c", 1e-6, 1e6}},
      {out_spec("y", -4.0, 1.0, 9.0), out_spec("z", 3.0, 2.0, 1.0)},
      {{{P, N, X}, {S, B}}, {{N, X, P}, {B, S}}, {{X, P, N}, {M, M}}, {{P, P, P}, {B, B}}});
  const std::array<double, 11> values = {0.0,  -0.0,  1e-310, -1e-310, 1e300, -1e300,
                                         kInf, -kInf, kNaN,   3.5,     -2.25};
  for (double a : values) {
    for (double b : values) {
      for (double c : values) {
        std::array<double, 3> in{a, b, c};
        std::array<double, 2> out{};
        std::array<double, 4> w{};
        const EvalResult r = rb.evaluate(in, out, w);
        ASSERT_NE(r.status, EvalStatus::kBadSize);
        for (double y : out) ASSERT_TRUE(std::isfinite(y));
        ASSERT_GE(out[0], -4.0);
        ASSERT_LE(out[0], 9.0);
        ASSERT_GE(out[1], 1.0);
        ASSERT_LE(out[1], 3.0);
        for (double wr : w) {
          ASSERT_GE(wr, 0.0);
          ASSERT_LE(wr, 1.0);
        }
        if (!r.ok()) {
          EXPECT_EQ(out[0], 1.0);
          EXPECT_EQ(out[1], 2.0);
        }
      }
    }
  }
}

TEST(RuleBase, BadSpanSizes) {
  const RuleBase rb({{"a", 1.0, 1.0}, {"b", 1.0, 1.0}}, {out_spec("y", 1.0, 2.5, 4.0)},
                    {{{P, X}, {S}}, {{X, N}, {B}}});
  std::array<double, 2> in{0.1, 0.2};
  std::array<double, 1> in_short{0.1};
  std::array<double, 1> out{99.0};
  std::array<double, 2> out_long{99.0, 98.0};
  std::array<double, 3> w_long{5.0, 5.0, 5.0};
  std::array<double, 2> w{5.0, 5.0};

  EXPECT_EQ(rb.evaluate(in_short, out, w).status, EvalStatus::kBadSize);
  EXPECT_EQ(out[0], 2.5);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[1], 0.0);

  out[0] = 99.0;
  EXPECT_EQ(rb.evaluate(in, out, w_long).status, EvalStatus::kBadSize);
  EXPECT_EQ(out[0], 2.5);
  EXPECT_EQ(w_long[2], 0.0);

  EXPECT_EQ(rb.evaluate(in, out_long, w).status, EvalStatus::kBadSize);
  EXPECT_EQ(out_long[0], 2.5);
  EXPECT_EQ(out_long[1], 98.0);  // past n_outputs, untouched

  EXPECT_TRUE(rb.evaluate(in, out, {}).ok());  // empty strengths: not wanted
}

TEST(RuleBase, Introspection) {
  const RuleBase rb({{"a", 1.0, 2.0}, {"b", 3.0, 4.0}}, {out_spec("y", 1.0, 2.5, 4.0)},
                    {{{P, X}, {S}}, {{X, N}, {B}}});
  EXPECT_EQ(rb.n_inputs(), 2u);
  EXPECT_EQ(rb.n_outputs(), 1u);
  EXPECT_EQ(rb.n_rules(), 2u);
  EXPECT_EQ(rb.input_index("b"), 1u);
  EXPECT_EQ(rb.input_index("nope"), 2u);
  EXPECT_EQ(rb.output_index("y"), 0u);
  EXPECT_EQ(rb.output_index("a"), 1u);
  EXPECT_EQ(rb.input(1).k_n, 4.0);
  EXPECT_EQ(rb.output(0).centre(OutputTerm::kMedium), 2.5);
  EXPECT_EQ(rb.rule(1).antecedents[1], N);
  EXPECT_EQ(to_string(InputTerm::kAny), "any");
  EXPECT_EQ(to_string(OutputTerm::kBig), "big");
  EXPECT_EQ(to_string(EvalStatus::kNoRuleFired), "no rule fired");
}

TEST(RuleBase, EvaluateIsNoexcept) {
  const RuleBase rb({{"a", 1.0, 1.0}}, {out_spec("y", 1.0, 2.0, 3.0)}, {{{P}, {S}}});
  std::array<double, 1> in{};
  std::array<double, 1> out{};
  static_assert(noexcept(rb.evaluate(in, out, {})));
  static_assert(noexcept(rb.evaluate(in, out)));
}

TEST(RuleBase, CapacityLimits) {
  std::vector<InputSpec> ins;
  for (std::size_t i = 0; i < kMaxInputs; ++i) ins.push_back({"x" + std::to_string(i), 1.0, 1.0});
  std::vector<RuleSpec> rules;
  for (std::size_t r = 0; r < kMaxRules; ++r) {
    RuleSpec rule{std::vector<InputTerm>(kMaxInputs, X), {r % 2 ? S : B}};
    rule.antecedents[r % kMaxInputs] = r % 3 ? P : N;
    rules.push_back(rule);
  }
  const RuleBase full(ins, {out_spec("y", 1.0, 2.0, 3.0)}, rules);
  std::array<double, kMaxInputs> in{};
  std::array<double, 1> out{};
  std::array<double, kMaxRules> w{};
  const EvalResult r = full.evaluate(in, out, w);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.strength_sum, 0.5 * kMaxRules, 1e-12);  // every membership is 1/2 at 0
  EXPECT_NEAR(out[0], 2.0, 1e-15);                      // as many big as small rules

  auto more_rules = rules;
  more_rules.push_back(rules.front());
  expect_invalid([&] { (void)RuleBase(ins, {out_spec("y", 1.0, 2.0, 3.0)}, more_rules); }, "rules");
  auto more_ins = ins;
  more_ins.push_back({"extra", 1.0, 1.0});
  expect_invalid([&] { (void)RuleBase(more_ins, {out_spec("y", 1.0, 2.0, 3.0)}, rules); },
                 "inputs");
  std::vector<OutputSpec> outs(kMaxOutputs + 1, out_spec("y", 1.0, 2.0, 3.0));
  expect_invalid([&] { (void)RuleBase(ins, outs, rules); }, "outputs");
}

TEST(RuleBase, ConstructionErrors) {
  const std::vector<InputSpec> ins = {{"a", 1.0, 1.0}, {"b", 1.0, 1.0}};
  const std::vector<OutputSpec> outs = {out_spec("y", 1.0, 2.0, 3.0)};
  const std::vector<RuleSpec> rules = {{{P, X}, {S}}};
  EXPECT_NO_THROW((void)RuleBase(ins, outs, rules));

  expect_invalid([&] { (void)RuleBase({}, outs, rules); }, "inputs");
  expect_invalid([&] { (void)RuleBase(ins, {}, rules); }, "outputs");
  expect_invalid([&] { (void)RuleBase(ins, outs, {}); }, "rules");
  expect_invalid([&] { (void)RuleBase({{"a", 1.0, 1.0}, {"a", 1.0, 1.0}}, outs, rules); }, "twice");
  expect_invalid([&] { (void)RuleBase({{"1a", 1.0, 1.0}, {"b", 1.0, 1.0}}, outs, rules); }, "'1a'");
  expect_invalid(
      [&] {
        (void)RuleBase({{"a b", 1.0, 1.0}, {"b", 1.0, 1.0}}, outs, rules);
      },
      "'a b'");
  expect_invalid(
      [&] {
        (void)RuleBase({{"", 1.0, 1.0}, {"b", 1.0, 1.0}}, outs, rules);
      },
      "identifier");
  expect_invalid(
      [&] {
        (void)RuleBase({{"is", 1.0, 1.0}, {"b", 1.0, 1.0}}, outs, rules);
      },
      "reserved");
  expect_invalid(
      [&] {
        (void)RuleBase({{"a", 0.0, 1.0}, {"b", 1.0, 1.0}}, outs, rules);
      },
      "k_p of 'a'");
  expect_invalid(
      [&] {
        (void)RuleBase({{"a", 1.0, -2.0}, {"b", 1.0, 1.0}}, outs, rules);
      },
      "k_n of 'a'");
  expect_invalid([&] { (void)RuleBase({{"a", kInf, 1.0}, {"b", 1.0, 1.0}}, outs, rules); }, "k_p");
  expect_invalid(
      [&] {
        (void)RuleBase({{"a", 1.0, 1.0}, {"b", kNaN, 1.0}}, outs, rules);
      },
      "k_p of 'b'");
  expect_invalid([&] { (void)RuleBase(ins, {out_spec("a", 1.0, 2.0, 3.0)}, rules); }, "both");
  expect_invalid([&] { (void)RuleBase(ins, {out_spec("y", kNaN, 2.0, 3.0)}, rules); }, "c_small");
  expect_invalid([&] { (void)RuleBase(ins, {out_spec("y", 1.0, kInf, 3.0)}, rules); }, "c_medium");
  expect_invalid(
      [&] {
        (void)RuleBase(ins, {{"y", 1.0, 2.0, 3.0, 1.0, 1.0, 0.0}}, rules);
      },
      "k_big");
  expect_invalid([&] { (void)RuleBase(ins, outs, {{{P}, {S}}}); }, "rule 1 has 1 antecedents");
  expect_invalid(
      [&] {
        (void)RuleBase(ins, outs, {{{P, X}, {S}}, {{P, X}, {S, B}}});
      },
      "rule 2 has 2 consequents");
  expect_invalid([&] { (void)RuleBase(ins, outs, {{{X, X}, {S}}}); }, "don't care");
  expect_invalid(
      [&] {
        (void)RuleBase(ins, outs, {{{static_cast<InputTerm>(9), X}, {S}}});
      },
      "invalid term for input 'a'");
  expect_invalid(
      [&] {
        (void)RuleBase(ins, outs, {{{P, X}, {static_cast<OutputTerm>(9)}}});
      },
      "invalid term for output 'y'");
}

}  // namespace
}  // namespace fuzzyforce::fuzzy
