// fuzzylite peer of BM_RuleSet2_ClosedForm and BM_RuleSet2_Engine: the same Rule Set 2, built by
// importing our FLL export (Sigmoid terms, AlgebraicProduct conjunction, Constant output terms,
// WeightedAverage TakagiSugeno), run through Engine::process().

#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bench_inputs.hpp"
#include "fuzzyforce/fuzzy/fll.hpp"
#include "fuzzyforce/fuzzy/rule_sets.hpp"

namespace fuzzyforce::bench {
namespace {

void BM_RuleSet2_Fuzzylite(benchmark::State& state) {
  // fire every rule of non-zero strength, as the paper's product inference does
  fl::fuzzylite::setMachEps(0.0);
  const fuzzy::RuleBase rules = fuzzy::make_rule_set_2();
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fuzzy::to_fll(rules, "rs2")));
  std::string status;
  if (!engine || !engine->isReady(&status)) {
    state.SkipWithError(("fuzzylite engine not ready: " + status).c_str());
    return;
  }
  fl::InputVariable* s = engine->getInputVariable("s");
  fl::InputVariable* a = engine->getInputVariable("A");
  fl::InputVariable* b = engine->getInputVariable("B");
  fl::OutputVariable* d_m = engine->getOutputVariable("d_m");
  const auto inputs = rule_set_2_inputs();
  // the peer must compute the same thing: check every input once before timing
  for (const auto& x : inputs) {
    s->setValue(x[0]);
    a->setValue(x[1]);
    b->setValue(x[2]);
    engine->process();
    std::array<double, 1> y{};
    (void)rules.evaluate(std::span<const double>(x), std::span<double>(y));
    if (!(std::abs(d_m->getValue() - y[0]) <= 1e-9 * std::abs(y[0]))) {
      state.SkipWithError("fuzzylite and RuleBase::evaluate disagree");
      return;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& x = inputs[i];
    s->setValue(x[0]);
    a->setValue(x[1]);
    b->setValue(x[2]);
    engine->process();
    double y = d_m->getValue();
    benchmark::DoNotOptimize(y);
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_RuleSet2_Fuzzylite);

}  // namespace
}  // namespace fuzzyforce::bench
