// the arena's tuner: known minima of closed-form costs, determinism, the box
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzyforce/arena/tune.hpp"

using namespace fuzzyforce;
using namespace fuzzyforce::arena;

namespace {

std::vector<TuneParameter> box() {
  return {{"a", {"a"}, {1.0}, 0.1, 10.0, 1.0, true},     // log scale
          {"b", {"b"}, {1.0}, -1.0, 1.0, 0.0, false}};   // linear
}

// minimum at a = 3 (log scale), b = 0.4
double bowl(const std::vector<double>& x) {
  const double u = std::log(x[0] / 3.0);
  return u * u + (x[1] - 0.4) * (x[1] - 0.4);
}

}  // namespace

TEST(Tuner, FindsTheMinimumOfAQuadraticBowl) {
  MinimiseOptions o;
  o.budget = 400;
  o.jobs = 2;
  const MinimiseResult r = minimise(box(), bowl, o);
  ASSERT_EQ(r.best.size(), 2u);
  // the compass search stops once its steps are below 1e-3 of each (log) range: the optimum to
  // that resolution (log range of a: 4.6, range of b: 2)
  EXPECT_NEAR(std::log(r.best[0] / 3.0), 0.0, 5e-3);
  EXPECT_NEAR(r.best[1], 0.4, 2e-3);
  EXPECT_LE(r.cost, 3e-5);
  EXPECT_LE(r.evaluations, o.budget);
  EXPECT_EQ(r.points.size(), r.evaluations);
  // the reported best is the smallest cost evaluated
  for (double c : r.costs) EXPECT_GE(c, r.cost);
}

TEST(Tuner, SameSeedSameResultWhateverTheThreads) {
  MinimiseOptions a;
  a.budget = 40;
  a.seed = 7;
  a.jobs = 1;
  MinimiseOptions b = a;
  b.jobs = 3;
  const MinimiseResult ra = minimise(box(), bowl, a);
  const MinimiseResult rb = minimise(box(), bowl, b);
  EXPECT_EQ(ra.points, rb.points);
  EXPECT_EQ(ra.best, rb.best);
  EXPECT_EQ(ra.cost, rb.cost);
  MinimiseOptions c = a;
  c.seed = 8;
  const MinimiseResult rc = minimise(box(), bowl, c);
  EXPECT_NE(ra.points, rc.points);  // another seed draws other points
  EXPECT_EQ(ra.points.front(), rc.points.front());  // both start at the defaults
}

TEST(Tuner, StaysInsideTheBoxAndEndsAtTheBoundTheCostPushesTo) {
  // decreasing in a and in b everywhere: the optimum over the box is its corner (10, 1)
  const auto slope = [](const std::vector<double>& x) { return -std::log(x[0]) - x[1]; };
  MinimiseOptions o;
  o.budget = 120;
  const MinimiseResult r = minimise(box(), slope, o);
  for (const auto& p : r.points) {
    EXPECT_GE(p[0], 0.1);
    EXPECT_LE(p[0], 10.0);
    EXPECT_GE(p[1], -1.0);
    EXPECT_LE(p[1], 1.0);
  }
  EXPECT_DOUBLE_EQ(r.best[0], 10.0);
  EXPECT_DOUBLE_EQ(r.best[1], 1.0);
}

TEST(Tuner, BudgetIsRespectedAndTheStartIsEvaluatedFirst) {
  MinimiseOptions o;
  o.budget = 5;
  const MinimiseResult r = minimise(box(), bowl, o);
  EXPECT_LE(r.evaluations, 5u);
  ASSERT_FALSE(r.points.empty());
  EXPECT_EQ(r.points.front(), (std::vector<double>{1.0, 0.0}));
  EXPECT_DOUBLE_EQ(r.costs.front(), bowl({1.0, 0.0}));
}

TEST(Tuner, RejectsABadBoxAndAnUnknownType) {
  auto b = box();
  b[0].lo = 0.0;  // log scale needs lo > 0
  EXPECT_THROW(minimise(b, bowl, {}), std::invalid_argument);
  b = box();
  b[1].start = 2.0;  // outside
  EXPECT_THROW(minimise(b, bowl, {}), std::invalid_argument);
  EXPECT_THROW(tune_parameters("fuzzy_rule_base"), std::invalid_argument);
  EXPECT_THROW(tune_parameters("nope"), std::invalid_argument);
}

TEST(Tuner, EveryTypesBoxHoldsItsDefaultsAndLoads) {
  const std::string scenario = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
  for (const std::string& type : arena_controller_types()) {
    const auto params = tune_parameters(type);
    std::vector<double> lo, hi, start;
    for (const auto& p : params) {
      EXPECT_LE(p.lo, p.start) << type << " " << p.name;
      EXPECT_GE(p.hi, p.start) << type << " " << p.name;
      lo.push_back(p.lo);
      hi.push_back(p.hi);
      start.push_back(p.start);
    }
    for (const auto& x : {lo, hi, start}) {
      EXPECT_NO_THROW(load_scenario(scenario, {{"controller", controller_at(type, x)}}))
          << type << ": " << controller_at(type, x);
    }
  }
}

TEST(Tuner, CostPenalisesContactLossForceAboveMaxAndFaults) {
  Metrics m;
  m.rms_force_error_N = 0.3;
  EXPECT_DOUBLE_EQ(tuning_cost(m), 0.3);
  m.separations = 2;
  m.contact_lost_s = 0.1;
  m.over_max_s = 0.05;
  EXPECT_DOUBLE_EQ(tuning_cost(m), 0.3 + 10.0 + 5.0 + 1.0);
  m.ok = false;
  EXPECT_GE(tuning_cost(m), 1000.0);
}
