#include "fuzzyforce/fuzzy/rule_sets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "fuzzyforce/fuzzy/membership.hpp"

namespace fuzzyforce::fuzzy {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool rel_near(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({std::abs(a), std::abs(b), 1e-300});
}

// sign * 10^u, u uniform: covers several decades of both signs
double draw(std::mt19937_64& rng, double lo_exp, double hi_exp) {
  std::uniform_real_distribution<double> u(lo_exp, hi_exp);
  std::bernoulli_distribution sign(0.5);
  return (sign(rng) ? 1.0 : -1.0) * std::pow(10.0, u(rng));
}

std::vector<RuleSetParams> param_sets() {
  std::vector<RuleSetParams> sets(4);
  sets[1].k_p = 2.5;
  sets[1].k_n = 0.7;
  sets[2].d_small = 3.0;
  sets[2].d_medium = 11.0;
  sets[2].d_big = 40.0;
  sets[2].force_k_p = 0.3;
  sets[2].force_k_n = 1.7;
  sets[3].k_p = 40.0;
  sets[3].k_n = 40.0;
  sets[3].d_small = 25.0;  // reversed centres are allowed
  sets[3].d_big = 5.0;
  return sets;
}

TEST(RuleSet2, ClosedFormEqualsEngine) {
  std::mt19937_64 rng(20030101);
  for (const RuleSetParams& p : param_sets()) {
    const RuleBase rb = make_rule_set_2(p);
    for (int n = 0; n < 100000 / 4; ++n) {
      const std::array<double, 3> in{draw(rng, -4.0, 3.0), draw(rng, -4.0, 3.0),
                                     draw(rng, -4.0, 3.0)};
      std::array<double, 1> out{};
      std::array<double, 5> w{};
      const EvalResult r = rb.evaluate(in, out, w);
      const RuleSet2ClosedForm c = rule_set_2_closed_form(in[0], in[1], in[2], p);
      ASSERT_TRUE(r.ok());
      ASSERT_TRUE(c.ok());
      ASSERT_TRUE(rel_near(out[0], c.d_m, 1e-12)) << out[0] << " vs " << c.d_m;
      ASSERT_TRUE(rel_near(r.strength_sum, c.w, 1e-12));
      // w1: rules 1 and 4 (small), w2: rules 2 and 3 (big), w3: rule 5 (medium)
      const double sum = r.strength_sum;
      ASSERT_NEAR(c.w1, (w[0] + w[3]) / sum, 1e-12);
      ASSERT_NEAR(c.w2, (w[1] + w[2]) / sum, 1e-12);
      ASSERT_NEAR(c.w3, w[4] / sum, 1e-12);
      ASSERT_NEAR(c.w1 + c.w2 + c.w3, 1.0, 1e-15);
    }
  }
}

TEST(RuleSet2, ClosedFormMatchesEq20Literally) {
  const RuleSetParams p;
  std::mt19937_64 rng(5);
  for (int n = 0; n < 10000; ++n) {
    const double s = draw(rng, -3.0, 1.0);
    const double a = draw(rng, -2.0, 2.0);
    const double b = draw(rng, -2.0, 2.0);
    const double ps = 1.0 / (1.0 + std::exp(-s));
    const double ns = 1.0 / (1.0 + std::exp(s));
    const double pa = 1.0 / (1.0 + std::exp(-a));
    const double na = 1.0 / (1.0 + std::exp(a));
    const double pb = 1.0 / (1.0 + std::exp(-b));
    const double nb = 1.0 / (1.0 + std::exp(b));
    const double w = (ps + ns) * (pa + nb) + pb * na;
    const double w1 = (ps * pa + ns * nb) / w;
    const double w2 = (ps * nb + ns * pa) / w;
    const double w3 = pb * na / w;
    const RuleSet2ClosedForm c = rule_set_2_closed_form(s, a, b, p);
    ASSERT_NEAR(c.w, w, 1e-14);
    ASSERT_NEAR(c.w1, w1, 1e-14);
    ASSERT_NEAR(c.w2, w2, 1e-14);
    ASSERT_NEAR(c.w3, w3, 1e-14);
    ASSERT_NEAR(c.d_m, w1 * 5.0 + w2 * 25.0 + w3 * 15.0, 1e-12);
  }
}

// when every membership is saturated, exactly one rule of each set fires; the expected terms
// are typed from the paper's rule lists, independently of the kTable rows
TEST(RuleSet2, CrispCornersFollowThePaper) {
  const RuleSetParams p;
  const RuleBase rb = make_rule_set_2(p);
  const double big = 1e3;
  struct Corner {
    double s, a, b, d_m;
  };
  const std::array<Corner, 6> corners = {{
      {+big, +big, +big, p.d_small},   // s pos, e_fm - e_fmax pos -> small
      {+big, -big, -big, p.d_big},     // s pos, e_fm - e_fmin neg -> big
      {-big, +big, +big, p.d_big},     // s neg, e_fm - e_fmax pos -> big
      {-big, -big, -big, p.d_small},   // s neg, e_fm - e_fmin neg -> small
      {+big, -big, +big, p.d_medium},  // e_fm - e_fmin pos, e_fm - e_fmax neg -> medium
      {-big, -big, +big, p.d_medium},
  }};
  for (const Corner& c : corners) {
    std::array<double, 3> in{c.s, c.a, c.b};
    std::array<double, 1> out{};
    ASSERT_TRUE(rb.evaluate(in, out).ok());
    EXPECT_EQ(out[0], c.d_m) << c.s << " " << c.a << " " << c.b;
    EXPECT_EQ(rule_set_2_closed_form(c.s, c.a, c.b, p).d_m, c.d_m);
  }
}

TEST(RuleSet1, CrispCornersFollowThePaper) {
  RuleSetParams p;
  p.km_small = 40.0;
  p.km_medium = 70.0;
  p.km_big = 130.0;
  const RuleBase rb = make_rule_set_1(p);
  const double big = 1e3;
  const double ds = p.d_small, dm = p.d_medium, db = p.d_big;
  const double ks = 40.0, km = 70.0, kb = 130.0;
  struct Corner {
    double de, e, a, b, d_m, k_m;
  };
  // A pos (a = b = +big) selects the "e_fm - e_fmax positive" rules, B neg (a = b = -big) the
  // "e_fm - e_fmin negative" rules
  const std::array<Corner, 10> corners = {{
      {+big, +big, +big, +big, ds, ks},
      {+big, +big, -big, -big, db, kb},
      {+big, -big, +big, +big, ds, kb},
      {+big, -big, -big, -big, db, ks},
      {-big, +big, +big, +big, db, ks},
      {-big, +big, -big, -big, ds, kb},
      {-big, -big, +big, +big, db, kb},
      {-big, -big, -big, -big, ds, ks},
      {+big, -big, -big, +big, dm, km},
      {-big, +big, -big, +big, dm, km},
  }};
  for (const Corner& c : corners) {
    std::array<double, 4> in{c.de, c.e, c.a, c.b};
    std::array<double, 2> out{};
    ASSERT_TRUE(rb.evaluate(in, out).ok());
    EXPECT_EQ(out[rule_set_1::kDm], c.d_m) << c.de << " " << c.e << " " << c.a << " " << c.b;
    EXPECT_EQ(out[rule_set_1::kKm], c.k_m) << c.de << " " << c.e << " " << c.a << " " << c.b;
  }
}

TEST(RuleSet1, DefaultStiffnessCentresAreLambdaTimesDamping) {
  RuleSetParams p;
  p.lambda = 3.5;
  const RuleBase rb = make_rule_set_1(p);
  ASSERT_EQ(rb.n_outputs(), 2u);
  const OutputSpec& k = rb.output(rule_set_1::kKm);
  EXPECT_EQ(k.name, "k_m");
  EXPECT_EQ(k.c_small, 3.5 * 5.0);
  EXPECT_EQ(k.c_medium, 3.5 * 15.0);
  EXPECT_EQ(k.c_big, 3.5 * 25.0);
  EXPECT_EQ(rb.output(rule_set_1::kDm).c_big, 25.0);
}

TEST(RuleSets, Shapes) {
  const RuleBase rs1 = make_rule_set_1();
  const RuleBase rs2 = make_rule_set_2();
  EXPECT_EQ(rs1.n_inputs(), 4u);
  EXPECT_EQ(rs1.n_rules(), 9u);
  EXPECT_EQ(rs2.n_inputs(), 3u);
  EXPECT_EQ(rs2.n_outputs(), 1u);
  EXPECT_EQ(rs2.n_rules(), 5u);
  EXPECT_EQ(rs1.input_index("n_de"), rule_set_1::kDe);
  EXPECT_EQ(rs1.input_index("n_e"), rule_set_1::kE);
  EXPECT_EQ(rs1.input_index("A"), rule_set_1::kA);
  EXPECT_EQ(rs1.input_index("B"), rule_set_1::kB);
  EXPECT_EQ(rs2.input_index("s"), rule_set_2::kS);
  EXPECT_EQ(rs2.input_index("A"), rule_set_2::kA);
  EXPECT_EQ(rs2.input_index("B"), rule_set_2::kB);
  EXPECT_EQ(rs2.output_index("d_m"), rule_set_2::kDm);
}

TEST(RuleSets, ForceSlopesApplyToAAndBOnly) {
  RuleSetParams p;
  p.k_p = 2.0;
  p.k_n = 3.0;
  p.force_k_p = 0.5;
  p.force_k_n = 0.25;
  const RuleBase rs1 = make_rule_set_1(p);
  const RuleBase rs2 = make_rule_set_2(p);
  EXPECT_EQ(rs1.input(rule_set_1::kDe).k_p, 2.0);
  EXPECT_EQ(rs1.input(rule_set_1::kE).k_n, 3.0);
  EXPECT_EQ(rs1.input(rule_set_1::kA).k_p, 0.5);
  EXPECT_EQ(rs1.input(rule_set_1::kB).k_n, 0.25);
  EXPECT_EQ(rs2.input(rule_set_2::kS).k_p, 2.0);
  EXPECT_EQ(rs2.input(rule_set_2::kA).k_n, 0.25);
}

// one of mu_p(x), mu_n(x) is >= 1/2 for any non-nan x, so w = [mu_p(s) + mu_n(s)] [mu_p(A) +
// mu_n(B)] + mu_p(B) mu_n(A) >= 1/4 (A >= 0, B <= 0 or else the last product): the fallback of
// the paper's rule set can only come from nan inputs, whatever the slopes
TEST(RuleSet2, StrengthSumIsBoundedBelowForNonNanInputs) {
  std::mt19937_64 rng(17);
  const std::array<double, 4> special = {kInf, -kInf, 0.0, 1e300};
  for (const RuleSetParams& p : param_sets()) {
    for (int n = 0; n < 20000; ++n) {
      std::array<double, 3> x{draw(rng, -3.0, 3.0), draw(rng, -3.0, 3.0), draw(rng, -3.0, 3.0)};
      if (n % 10 == 0) x[n % 3] = special[(n / 10) % 4];
      const RuleSet2ClosedForm c = rule_set_2_closed_form(x[0], x[1], x[2], p);
      ASSERT_TRUE(c.ok());
      ASSERT_GE(c.w, 0.25);
    }
  }
}

// with k_p = k_n and d_med = (d_s + d_b) / 2, d_m - d_med = -(d_b - d_s)/2 tanh(k s / 2)
// (mu_p(A) - mu_n(B)) / w: at s = 0 the force inputs have no effect at all
TEST(RuleSet2, SymmetricCentresGiveMediumAtZeroS) {
  const RuleSetParams p;
  const RuleBase rb = make_rule_set_2(p);
  std::mt19937_64 rng(23);
  for (int n = 0; n < 10000; ++n) {
    const double a = draw(rng, -3.0, 2.0);
    const double b = draw(rng, -3.0, 2.0);
    const double s = draw(rng, -4.0, 1.0);
    const RuleSet2ClosedForm c = rule_set_2_closed_form(s, a, b, p);
    const double pa = positive(a, 1.0);
    const double nb = negative(b, 1.0);
    const double expected =
        p.d_medium - 0.5 * (p.d_big - p.d_small) * std::tanh(0.5 * s) * (pa - nb) / c.w;
    ASSERT_NEAR(c.d_m, expected, 1e-12);
    std::array<double, 3> in{0.0, a, b};
    std::array<double, 1> out{};
    ASSERT_TRUE(rb.evaluate(in, out).ok());
    ASSERT_NEAR(out[0], p.d_medium, 1e-12);
  }
}

TEST(RuleSet2, NanInputs) {
  const RuleSetParams p;
  const RuleBase rb = make_rule_set_2(p);
  // s nan: rules 1-4 do not fire, rule 5 (A neg, B pos) alone gives d_med
  {
    const RuleSet2ClosedForm c = rule_set_2_closed_form(kNaN, -3.0, 2.0, p);
    EXPECT_TRUE(c.ok());
    EXPECT_TRUE(c.nan_input);
    EXPECT_EQ(c.d_m, p.d_medium);
    EXPECT_EQ(c.w1, 0.0);
    EXPECT_EQ(c.w2, 0.0);
    EXPECT_EQ(c.w3, 1.0);
    std::array<double, 3> in{kNaN, -3.0, 2.0};
    std::array<double, 1> out{};
    const EvalResult r = rb.evaluate(in, out);
    EXPECT_TRUE(r.ok());
    EXPECT_TRUE(r.nan_input);
    EXPECT_EQ(out[0], p.d_medium);
  }
  // A and B nan: nothing fires, fallback
  {
    const RuleSet2ClosedForm c = rule_set_2_closed_form(0.3, kNaN, kNaN, p);
    EXPECT_EQ(c.status, EvalStatus::kNoRuleFired);
    EXPECT_EQ(c.d_m, p.d_medium);
    EXPECT_EQ(c.w1 + c.w2 + c.w3, 0.0);
    std::array<double, 3> in{0.3, kNaN, kNaN};
    std::array<double, 1> out{-1.0};
    const EvalResult r = rb.evaluate(in, out);
    EXPECT_EQ(r.status, EvalStatus::kNoRuleFired);
    EXPECT_EQ(out[0], p.d_medium);
  }
}

TEST(RuleSet1, OutputsStayInsideCentres) {
  const RuleSetParams p;
  const RuleBase rb = make_rule_set_1(p);
  std::mt19937_64 rng(31);
  for (int n = 0; n < 20000; ++n) {
    std::array<double, 4> in{draw(rng, -5.0, 3.0), draw(rng, -5.0, 3.0), draw(rng, -2.0, 3.0),
                             draw(rng, -2.0, 3.0)};
    std::array<double, 2> out{};
    std::array<double, 9> w{};
    const EvalResult r = rb.evaluate(in, out, w);
    ASSERT_TRUE(r.ok());
    ASSERT_GE(out[0], 5.0);
    ASSERT_LE(out[0], 25.0);
    ASSERT_GE(out[1], 25.0);
    ASSERT_LE(out[1], 125.0);
    // rules 1-8 factor as [mu_p(de) + mu_n(de)] [mu_p(e) + mu_n(e)] [mu_p(A) + mu_n(B)]
    double sum8 = 0.0;
    for (int k = 0; k < 8; ++k) sum8 += w[k];
    const double factored = positive(in[2], 1.0) + negative(in[3], 1.0);
    ASSERT_NEAR(sum8, factored, 1e-14);
    ASSERT_NEAR(w[8], negative(in[2], 1.0) * positive(in[3], 1.0), 1e-15);
  }
}

// flipping the signs of both motion errors swaps small and big in rules 1-8, so with symmetric
// centres and k_p = k_n the force inputs cannot move the outputs when n^T de = n^T e = 0
TEST(RuleSet1, SymmetricCentresGiveMediumAtZeroMotionErrors) {
  const RuleSetParams p;
  const RuleBase rb = make_rule_set_1(p);
  std::mt19937_64 rng(37);
  for (int n = 0; n < 10000; ++n) {
    std::array<double, 4> in{0.0, 0.0, draw(rng, -3.0, 2.0), draw(rng, -3.0, 2.0)};
    std::array<double, 2> out{};
    ASSERT_TRUE(rb.evaluate(in, out).ok());
    ASSERT_NEAR(out[0], p.d_medium, 1e-12);
    ASSERT_NEAR(out[1], p.lambda * p.d_medium, 1e-12);
    // and (de, e) -> (-de, -e) mirrors the outputs about the medium centres
    const double de = draw(rng, -3.0, 1.0);
    const double e = draw(rng, -3.0, 1.0);
    std::array<double, 4> a{de, e, in[2], in[3]};
    std::array<double, 4> b{-de, -e, in[2], in[3]};
    std::array<double, 2> ya{};
    std::array<double, 2> yb{};
    ASSERT_TRUE(rb.evaluate(a, ya).ok());
    ASSERT_TRUE(rb.evaluate(b, yb).ok());
    ASSERT_NEAR(ya[0] + yb[0], 2.0 * p.d_medium, 1e-12);
    ASSERT_NEAR(ya[1] + yb[1], 2.0 * p.lambda * p.d_medium, 1e-11);
  }
}

TEST(RuleSets, ParameterValidation) {
  auto bad = [](auto mutate) {
    RuleSetParams p;
    mutate(p);
    EXPECT_THROW((void)make_rule_set_1(p), std::invalid_argument);
    EXPECT_THROW((void)make_rule_set_2(p), std::invalid_argument);
  };
  bad([](RuleSetParams& p) { p.d_small = 0.0; });
  bad([](RuleSetParams& p) { p.d_medium = kNaN; });
  bad([](RuleSetParams& p) { p.d_big = -1.0; });
  bad([](RuleSetParams& p) { p.lambda = 0.0; });
  bad([](RuleSetParams& p) { p.k_p = kInf; });
  bad([](RuleSetParams& p) { p.k_n = -1.0; });
  bad([](RuleSetParams& p) { p.k_medium = 0.0; });
  bad([](RuleSetParams& p) { p.km_big = kNaN; });
  bad([](RuleSetParams& p) { p.force_k_n = 0.0; });
  try {
    RuleSetParams p;
    p.lambda = -2.0;
    (void)make_rule_set_2(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lambda"), std::string::npos) << e.what();
  }
}

TEST(RuleSet2, ClosedFormIsNoexcept) {
  const RuleSetParams p;
  static_assert(noexcept(rule_set_2_closed_form(0.0, 0.0, 0.0, p)));
}

}  // namespace
}  // namespace fuzzyforce::fuzzy
