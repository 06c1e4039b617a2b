// the load-time dt warnings read the parts that are active: the contact's own stiffness and the
// active controller's own gain range (a declared rule base: its declared output centres)
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/paper_scenario.hpp"

namespace fuzzyforce {
namespace {

const std::string kRuleBase = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-rule-base.yaml";

bool has_impedance_warning(const Simulator& sim, const std::string& safe_dt) {
  return std::any_of(sim.warnings().begin(), sim.warnings().end(), [&](const std::string& w) {
    return w.find("too coarse for the impedance") != std::string::npos &&
           w.find("largest safe dt " + safe_dt + " s") != std::string::npos;
  });
}

// d_m up to 1e4 N s/m with m_m = 1.2 kg: dt * d_m / m_m = 1e-4 * 1e4 / 1.2 = 0.83 > 0.5, the
// largest safe dt 0.5 * 1.2 / 1e4 = 6e-05 s; the built-in defaults (25 N s/m) would say nothing
TEST(DtWarning, ReadsTheDeclaredRuleBaseOutputs) {
  const Scenario stiff = load_scenario(
      kRuleBase, {{"simulation.duration", "1.0"},
                  {"metrics.from", "0"},
                  {"controller.rule_base.outputs.d_m", "{small: 5, medium: 15, big: 1.0e4}"}});
  EXPECT_TRUE(has_impedance_warning(Simulator(stiff), "6e-05"));
  const Scenario paper =
      load_scenario(kRuleBase, {{"simulation.duration", "1.0"}, {"metrics.from", "0"}});
  EXPECT_TRUE(Simulator(paper).warnings().empty());
}

// a declared k_m output sets the stiffness side: sqrt(k_m / m_m) dt = sqrt(1e9 / 1.2) 1e-4
// = 2.9, the largest safe dt 0.5 / sqrt(1e9 / 1.2) = 1.73e-05 s
TEST(DtWarning, ReadsADeclaredStiffnessOutput) {
  const Scenario sc = load_scenario(
      kRuleBase, {{"simulation.duration", "1.0"},
                  {"metrics.from", "0"},
                  {"controller.rule_base.outputs",
                   "{d_m: {small: 5, medium: 15, big: 25}, k_m: {small: 1, medium: 2, big: 1.0e9}}"},
                  {"controller.rule_base.rules",
                   "[{if: {s: positive}, then: {d_m: small, k_m: big}}, "
                   "{if: {s: negative}, then: {d_m: big, k_m: small}}]"},
                  {"controller.rule_base.inputs", "{s: {k_p: 1, k_n: 1}}"}});
  EXPECT_TRUE(has_impedance_warning(Simulator(sc), "1.73e-05"));
}

// the impedance warning asks the controller for the mass its gains act on, never the scenario:
// unidirectional's gains are per unit mass (normal damping 1200 1/s by default), so at dt 5e-4 s
// dt * 1200 = 0.6 > 0.5 and the largest safe dt is 0.5 / 1200 = 0.000417 s whatever
// controller.inertia holds (the law has no such key: a Scenario built in code leaves it 0)
TEST(DtWarning, AsksTheControllerForItsInertia) {
  Scenario sc = testing::paper_scenario();
  sc.controller = ControllerSpec{};
  sc.controller.type = ControllerType::kUnidirectional;
  sc.simulation.dt = 5e-4;
  EXPECT_EQ(sc.controller.inertia, 0.0);
  const Simulator unset(sc);
  EXPECT_TRUE(has_impedance_warning(unset, "0.000417"));
  sc.controller.inertia = 50.0;
  EXPECT_EQ(Simulator(sc).warnings(), unset.warnings());
}

}  // namespace
}  // namespace fuzzyforce
