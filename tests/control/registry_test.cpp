// The controller registry's built-in rows: complete, in the order of ControllerType, each
// documented where users read about it, each building a controller of its own name.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/model/planar_2link.hpp"

namespace {

using namespace fuzzyforce;

std::string read_doc(const std::string& name) {
  std::ifstream in(std::string(FF_SOURCE_DIR) + "/docs/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ControllerRegistry, BuiltInRowsAreTheEnumInOrder) {
  const auto& kinds = controller_kinds();
  ASSERT_EQ(kinds.size(), kControllerTypeNames.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(kinds[i].type, static_cast<ControllerType>(i));
    EXPECT_EQ(kinds[i].name, kControllerTypeNames[i]);
    EXPECT_EQ(find_controller_kind(kinds[i].name), &kinds[i]);
    EXPECT_FALSE(kinds[i].doc.empty()) << kinds[i].name;
    EXPECT_TRUE(kinds[i].build) << kinds[i].name;
    EXPECT_TRUE(kinds[i].read) << kinds[i].name;
    // an untuned kind says why; a tuned one starts inside its box
    EXPECT_EQ(kinds[i].tunables.empty(), !kinds[i].not_tuned_because.empty()) << kinds[i].name;
    for (const TunableGain& g : kinds[i].tunables) {
      EXPECT_LT(g.lo, g.hi) << kinds[i].name << " " << g.name;
      EXPECT_GE(g.start, g.lo) << kinds[i].name << " " << g.name;
      EXPECT_LE(g.start, g.hi) << kinds[i].name << " " << g.name;
      EXPECT_EQ(g.keys.size(), g.factors.size()) << kinds[i].name << " " << g.name;
    }
  }
  EXPECT_EQ(find_controller_kind("registered"), nullptr);  // kRegistered is not a name
  EXPECT_EQ(find_controller_kind("nope"), nullptr);
}

// every kind has its section in docs/controllers.md and its name in docs/scenario.md's table
TEST(ControllerRegistry, EveryKindIsDocumented) {
  const std::string controllers = read_doc("controllers.md");
  const std::string scenario = read_doc("scenario.md");
  ASSERT_FALSE(controllers.empty());
  ASSERT_FALSE(scenario.empty());
  for (const ControllerKind& k : controller_kinds()) {
    EXPECT_NE(controllers.find("`" + k.name + "`"), std::string::npos) << k.name;
    EXPECT_NE(scenario.find("`" + k.name + "`"), std::string::npos) << k.name;
  }
}

// each row builds the controller it names, from the defaults its reader would leave (with the
// paper's m_m, d_m, k_m for the kinds that require them)
TEST(ControllerRegistry, EveryRowBuildsItsOwnKind) {
  const auto arm = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const ForceTargets targets{10.0, 12.0, 1.0};
  for (const ControllerKind& k : controller_kinds()) {
    if (k.type == ControllerType::kFuzzyRuleBase) continue;  // needs a declared rule base
    ControllerSpec spec;
    spec.type = k.type;
    spec.inertia = 1.2;
    spec.damping = 15.0;
    spec.stiffness = 60.0;
    const auto c = k.build(spec, arm, targets);
    ASSERT_NE(c, nullptr) << k.name;
    EXPECT_EQ(std::string(c->type_name()), k.name);
  }
}

}  // namespace
