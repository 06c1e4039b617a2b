// Independent check of the fuzzy layer against fuzzylite 6: the paper's rule sets are built in
// fuzzylite from rule texts typed here from the paper (Sigmoid terms, AlgebraicProduct
// conjunction, Constant output terms at the centres, WeightedAverage TakagiSugeno), and the
// outputs are compared with RuleBase::evaluate. The FLL export is imported back and compared too.

#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <fstream>
#include <sstream>

#include "fuzzyforce/fuzzy/fll.hpp"
#include "fuzzyforce/fuzzy/rule_sets.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/build.hpp"

namespace fuzzyforce::fuzzy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRelTol = 1e-12;

bool rel_near(double a, double b, double tol = kRelTol) {
  return std::abs(a - b) <= tol * std::max({std::abs(a), std::abs(b), 1e-300});
}

double draw(std::mt19937_64& rng, double lo_exp, double hi_exp) {
  std::uniform_real_distribution<double> u(lo_exp, hi_exp);
  std::bernoulli_distribution sign(0.5);
  return (sign(rng) ? 1.0 : -1.0) * std::pow(10.0, u(rng));
}

// fuzzylite's settings that must not distort a Takagi-Sugeno weighted average
struct FlSettings {
  const char* implication = "";  // "" is none
  const char* aggregation = "";
};

void add_input(fl::Engine& engine, const std::string& name, double k_p, double k_n) {
  auto* v = new fl::InputVariable(name, -kFllInputRange, kFllInputRange);
  v->setLockValueInRange(false);
  v->addTerm(new fl::Sigmoid("positive", 0.0, k_p));   // eq. 13
  v->addTerm(new fl::Sigmoid("negative", 0.0, -k_n));  // eq. 14
  engine.addInputVariable(v);
}

void add_output(fl::Engine& engine, const std::string& name, double c_s, double c_med, double c_b,
                const FlSettings& settings) {
  auto* v = new fl::OutputVariable(name, std::min(c_s, c_b), std::max(c_s, c_b));
  v->setLockValueInRange(false);
  v->setDefuzzifier(new fl::WeightedAverage(fl::WeightedDefuzzifier::TakagiSugeno));
  v->setAggregation(fl::FactoryManager::instance()->snorm()->constructObject(settings.aggregation));
  v->setDefaultValue(c_med);
  v->addTerm(new fl::Constant("small", c_s));
  v->addTerm(new fl::Constant("medium", c_med));
  v->addTerm(new fl::Constant("big", c_b));
  engine.addOutputVariable(v);
}

void add_rules(fl::Engine& engine, const std::vector<std::string>& rules,
               const FlSettings& settings) {
  auto* block = new fl::RuleBlock("rules");
  block->setConjunction(new fl::AlgebraicProduct);  // product inference
  block->setDisjunction(fl::null);
  block->setImplication(
      fl::FactoryManager::instance()->tnorm()->constructObject(settings.implication));
  block->setActivation(new fl::General);
  for (const std::string& text : rules) block->addRule(fl::Rule::parse(text, &engine));
  engine.addRuleBlock(block);
}

// Fuzzy Rules Set 2, from the paper's text (A = e_fm - e_fmax, B = e_fm - e_fmin)
std::unique_ptr<fl::Engine> fl_rule_set_2(const RuleSetParams& p, const FlSettings& settings) {
  auto engine = std::make_unique<fl::Engine>("rule_set_2");
  add_input(*engine, "s", p.k_p, p.k_n);
  add_input(*engine, "A", p.force_k_p.value_or(p.k_p), p.force_k_n.value_or(p.k_n));
  add_input(*engine, "B", p.force_k_p.value_or(p.k_p), p.force_k_n.value_or(p.k_n));
  add_output(*engine, "d_m", p.d_small, p.d_medium, p.d_big, settings);
  add_rules(*engine,
            {
                "if s is positive and A is positive then d_m is small",
                "if s is positive and B is negative then d_m is big",
                "if s is negative and A is positive then d_m is big",
                "if s is negative and B is negative then d_m is small",
                "if B is positive and A is negative then d_m is medium",
            },
            settings);
  return engine;
}

// Fuzzy Rules Set 1, from the paper's text
std::unique_ptr<fl::Engine> fl_rule_set_1(const RuleSetParams& p, const FlSettings& settings) {
  auto engine = std::make_unique<fl::Engine>("rule_set_1");
  add_input(*engine, "de", p.k_p, p.k_n);
  add_input(*engine, "e", p.k_p, p.k_n);
  add_input(*engine, "A", p.force_k_p.value_or(p.k_p), p.force_k_n.value_or(p.k_n));
  add_input(*engine, "B", p.force_k_p.value_or(p.k_p), p.force_k_n.value_or(p.k_n));
  add_output(*engine, "d_m", p.d_small, p.d_medium, p.d_big, settings);
  add_output(*engine, "k_m", p.km_small.value_or(p.lambda * p.d_small),
             p.km_medium.value_or(p.lambda * p.d_medium), p.km_big.value_or(p.lambda * p.d_big),
             settings);
  add_rules(*engine,
            {
                "if de is positive and e is positive and A is positive "
                "then d_m is small and k_m is small",
                "if de is positive and e is positive and B is negative "
                "then d_m is big and k_m is big",
                "if de is positive and e is negative and A is positive "
                "then d_m is small and k_m is big",
                "if de is positive and e is negative and B is negative "
                "then d_m is big and k_m is small",
                "if de is negative and e is positive and A is positive "
                "then d_m is big and k_m is small",
                "if de is negative and e is positive and B is negative "
                "then d_m is small and k_m is big",
                "if de is negative and e is negative and A is positive "
                "then d_m is big and k_m is big",
                "if de is negative and e is negative and B is negative "
                "then d_m is small and k_m is small",
                "if B is positive and A is negative then d_m is medium and k_m is medium",
            },
            settings);
  return engine;
}

// runs fuzzylite on one input vector; inputs and outputs in variable order
void fl_eval(fl::Engine& engine, std::span<const double> in, std::span<double> out) {
  for (std::size_t i = 0; i < in.size(); ++i) engine.getInputVariable(i)->setValue(in[i]);
  engine.process();
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = engine.getOutputVariable(j)->getValue();
}

std::vector<RuleSetParams> param_sets() {
  std::vector<RuleSetParams> sets(3);
  sets[1].k_p = 2.5;
  sets[1].k_n = 0.7;
  sets[1].d_small = 1.0 / 3.0;
  sets[1].km_big = 222.2;
  sets[2].force_k_p = 0.3;
  sets[2].force_k_n = 1.7;
  sets[2].d_small = 25.0;
  sets[2].d_big = 5.0;
  sets[2].lambda = 2.0;
  return sets;
}

class FuzzyliteCheck : public ::testing::Test {
 protected:
  // fuzzylite fires a rule only when its strength exceeds macheps (1e-6 by default); with 0 it
  // fires every rule of non-zero strength, as the paper's product inference does
  void SetUp() override {
    saved_macheps_ = fl::fuzzylite::macheps();
    fl::fuzzylite::setMachEps(0.0);
  }
  void TearDown() override { fl::fuzzylite::setMachEps(saved_macheps_); }

  // compares n random inputs (plus a few special ones) of our engine and a fuzzylite engine
  template <std::size_t NIn, std::size_t NOut>
  void compare(const RuleBase& ours, fl::Engine& theirs, int n, std::uint64_t seed) {
    std::string status;
    ASSERT_TRUE(theirs.isReady(&status)) << status;
    ASSERT_EQ(theirs.numberOfInputVariables(), NIn);
    ASSERT_EQ(theirs.numberOfOutputVariables(), NOut);
    std::mt19937_64 rng(seed);
    std::vector<std::array<double, NIn>> inputs;
    for (int k = 0; k < n; ++k) {
      std::array<double, NIn> x{};
      for (double& v : x) v = draw(rng, -4.0, 3.0);
      if (k % 50 == 0) x[k % NIn] = 0.0;
      inputs.push_back(x);
    }
    std::array<double, NIn> nan_all{};
    nan_all.fill(kNaN);
    inputs.push_back(nan_all);  // no rule fires: medium centres / fuzzylite's default value
    std::array<double, NIn> nan_first = inputs.front();
    nan_first[0] = kNaN;
    inputs.push_back(nan_first);
    int checked = 0;
    for (const auto& x : inputs) {
      std::array<double, NOut> y_ours{};
      std::array<double, NOut> y_fl{};
      (void)ours.evaluate(x, y_ours);
      fl_eval(theirs, x, y_fl);
      for (std::size_t i = 0; i < NIn; ++i) {
        const double v = theirs.getInputVariable(i)->getValue();
        ASSERT_TRUE(v == x[i] || (std::isnan(v) && std::isnan(x[i]))) << "fuzzylite clamped";
      }
      for (std::size_t j = 0; j < NOut; ++j) {
        ASSERT_TRUE(rel_near(y_ours[j], y_fl[j]))
            << "output " << j << ": ours " << y_ours[j] << " fuzzylite " << y_fl[j] << " at input "
            << ::testing::PrintToString(x);
      }
      ++checked;
    }
    EXPECT_EQ(checked, n + 2);
  }

 private:
  double saved_macheps_ = 0.0;
};

TEST_F(FuzzyliteCheck, RuleSet2MatchesFuzzylite) {
  std::uint64_t seed = 100;
  for (const RuleSetParams& p : param_sets()) {
    auto engine = fl_rule_set_2(p, {});
    compare<3, 1>(make_rule_set_2(p), *engine, 10000, seed++);
  }
}

TEST_F(FuzzyliteCheck, RuleSet1MatchesFuzzylite) {
  std::uint64_t seed = 200;
  for (const RuleSetParams& p : param_sets()) {
    auto engine = fl_rule_set_1(p, {});
    compare<4, 2>(make_rule_set_1(p), *engine, 10000, seed++);
  }
}

// implication and aggregation operators play no part in fuzzylite's Takagi-Sugeno weighted
// average (it reads each activated term's degree and constant directly)
TEST_F(FuzzyliteCheck, ImplicationAndAggregationDoNotDistort) {
  const RuleSetParams p;
  for (const FlSettings s :
       {FlSettings{"Minimum", "Maximum"}, FlSettings{"AlgebraicProduct", "AlgebraicSum"},
        FlSettings{"Minimum", "BoundedSum"}}) {
    auto rs2 = fl_rule_set_2(p, s);
    compare<3, 1>(make_rule_set_2(p), *rs2, 2000, 300);
    auto rs1 = fl_rule_set_1(p, s);
    compare<4, 2>(make_rule_set_1(p), *rs1, 2000, 301);
  }
}

TEST_F(FuzzyliteCheck, FllRoundTrip) {
  std::uint64_t seed = 400;
  for (const RuleSetParams& p : param_sets()) {
    const RuleBase rs2 = make_rule_set_2(p);
    const RuleBase rs1 = make_rule_set_1(p);
    std::unique_ptr<fl::Engine> e2(fl::FllImporter().fromString(to_fll(rs2, "rule_set_2")));
    std::unique_ptr<fl::Engine> e1(fl::FllImporter().fromString(to_fll(rs1, "rule_set_1")));
    // the importer only logs a rule that fails to load: check every rule is there and loaded
    for (const auto* e : {e1.get(), e2.get()}) {
      ASSERT_EQ(e->numberOfRuleBlocks(), 1u);
      for (const fl::Rule* r : e->getRuleBlock(0)->rules()) {
        EXPECT_TRUE(r->isLoaded()) << r->getText();
      }
    }
    ASSERT_EQ(e2->getRuleBlock(0)->numberOfRules(), 5u);
    ASSERT_EQ(e1->getRuleBlock(0)->numberOfRules(), 9u);
    EXPECT_EQ(e2->getName(), "rule_set_2");
    const auto* neg =
        dynamic_cast<const fl::Sigmoid*>(e2->getInputVariable("s")->getTerm("negative"));
    ASSERT_NE(neg, nullptr);
    EXPECT_EQ(neg->getSlope(), -p.k_n);
    const auto* small =
        dynamic_cast<const fl::Constant*>(e2->getOutputVariable(0)->getTerm("small"));
    ASSERT_NE(small, nullptr);
    EXPECT_EQ(small->getValue(), p.d_small);  // exact: shortest round-trip numbers
    EXPECT_FALSE(e2->getInputVariable(1)->isLockValueInRange());
    EXPECT_EQ(e2->getInputVariable(1)->getMaximum(), kFllInputRange);
    compare<3, 1>(rs2, *e2, 10000, seed++);
    compare<4, 2>(rs1, *e1, 10000, seed++);
  }
}

// a rule base of one's own, declared in a scenario file: loaded, exported to FLL, imported by
// fuzzylite, and compared on 10^4 seeded inputs (the rules are typed here, not generated)
TEST_F(FuzzyliteCheck, RuleBaseDeclaredInAScenarioMatchesFuzzylite) {
  std::ifstream in(std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-rule-base.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto begin = text.find("\ncontroller:") + 1;
  const auto end = text.find("\ninitial:");
  text.replace(begin, end - begin, R"(controller:
  type: fuzzy_rule_base
  inertia: 1.2
  rule_base:
    lambda: 2.5
    inputs:
      B: {k_p: 0.4, k_n: 1.9}
      n_e: {k_p: 300, k_n: 250}
      n_de: {k_p: 20}
      A: {}
    outputs:
      d_m: {small: 4, medium: 12.5, big: 33}
      k_m: {small: 0, medium: 60, big: 180, k_big: 0.01}
    rules:
      - {if: {B: negative}, then: {d_m: big, k_m: small}}
      - {if: {A: positive, n_e: positive}, then: {d_m: small, k_m: big}}
      - {if: {A: positive, n_e: negative}, then: {d_m: medium, k_m: big}}
      - {if: {A: negative, B: positive, n_de: positive}, then: {d_m: small, k_m: medium}}
      - {if: {A: negative, B: positive, n_de: negative}, then: {d_m: big, k_m: medium}}
      - {if: {n_de: positive, n_e: positive, B: positive}, then: {d_m: medium, k_m: small}}
      - {if: {n_de: negative, n_e: negative, A: negative, B: negative}, then: {d_m: big, k_m: big}}
)");
  const Scenario sc = load_scenario_from_string(text, "declared.yaml");
  const RuleBase ours = make_rule_base(sc.controller);
  ASSERT_EQ(ours.n_rules(), 7u);
  std::unique_ptr<fl::Engine> theirs(fl::FllImporter().fromString(to_fll(ours, sc.name)));
  ASSERT_EQ(theirs->getRuleBlock(0)->numberOfRules(), 7u);
  for (const fl::Rule* r : theirs->getRuleBlock(0)->rules()) {
    EXPECT_TRUE(r->isLoaded()) << r->getText();
  }
  // the FLL rule text names the scenario's terms, antecedents in input order
  EXPECT_EQ(theirs->getRuleBlock(0)->getRule(3)->getText(),
            "if B is positive and n_de is positive and A is negative then d_m is small and k_m "
            "is medium");
  compare<4, 2>(ours, *theirs, 10000, 500);

  // and fuzzylite built by hand from the same rules, independently of the FLL export
  auto hand = std::make_unique<fl::Engine>("hand");
  add_input(*hand, "B", 0.4, 1.9);
  add_input(*hand, "n_e", 300, 250);
  add_input(*hand, "n_de", 20, 1);
  add_input(*hand, "A", 1, 1);
  add_output(*hand, "d_m", 4, 12.5, 33, {});
  add_output(*hand, "k_m", 0, 60, 180, {});
  add_rules(*hand,
            {
                "if B is negative then d_m is big and k_m is small",
                "if A is positive and n_e is positive then d_m is small and k_m is big",
                "if A is positive and n_e is negative then d_m is medium and k_m is big",
                "if A is negative and B is positive and n_de is positive "
                "then d_m is small and k_m is medium",
                "if A is negative and B is positive and n_de is negative "
                "then d_m is big and k_m is medium",
                "if n_de is positive and n_e is positive and B is positive "
                "then d_m is medium and k_m is small",
                "if n_de is negative and n_e is negative and A is negative and B is negative "
                "then d_m is big and k_m is big",
            },
            {});
  compare<4, 2>(ours, *hand, 10000, 501);
}

// why SetUp sets macheps to 0: with fuzzylite's default 1e-6, rules 3 and 4 (strength
// mu_n(20) ~ 2e-9) are skipped and the weighted average moves by ~1e-10
TEST_F(FuzzyliteCheck, DefaultMachEpsDropsWeakRules) {
  const RuleSetParams p;
  const RuleBase ours = make_rule_set_2(p);
  auto theirs = fl_rule_set_2(p, {});
  const std::array<double, 3> x{20.0, -2.0, 3.0};
  std::array<double, 1> y_ours{};
  std::array<double, 1> y_fl{};
  std::array<double, 5> w{};
  ASSERT_TRUE(ours.evaluate(x, y_ours, w).ok());
  EXPECT_LT(w[2], 1e-6);
  EXPECT_LT(w[3], 1e-6);
  EXPECT_GT(w[2], 0.0);

  fl_eval(*theirs, x, y_fl);
  EXPECT_TRUE(rel_near(y_ours[0], y_fl[0]));

  fl::fuzzylite::setMachEps(1e-6);
  fl_eval(*theirs, x, y_fl);
  EXPECT_FALSE(rel_near(y_ours[0], y_fl[0]));
  EXPECT_TRUE(rel_near(y_ours[0], y_fl[0], 1e-6));
  // dropping rules 3 and 4 is the same as our engine with those strengths set to 0
  const double ws = w[0] + w[1] + w[4];
  const double expected = (w[0] * p.d_small + w[1] * p.d_big + w[4] * p.d_medium) / ws;
  EXPECT_TRUE(rel_near(y_fl[0], expected)) << y_fl[0] << " vs " << expected;
}

}  // namespace
}  // namespace fuzzyforce::fuzzy
