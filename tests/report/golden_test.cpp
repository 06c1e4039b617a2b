// Replays the paper scenarios and compares their metrics with tests/golden/*.metrics.json.
//
// Tolerance: 1e-6 relative (plus 1e-9 absolute for values near 0). The runs are deterministic
// (fixed step, no threads, no randomness); what can differ between machines is the last bit of
// libm's sin/cos/exp and the compiler's contraction of a*b+c into FMA. The closed loop is
// dissipative and not chaotic (the transients decay within about a second), so such 1e-16
// perturbations stay many orders of magnitude below 1e-6, while any real change of behaviour
// (a model term, the step, a rule) moves these metrics by 1e-4 or more.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"

namespace fuzzyforce {
namespace {

void replay(const std::string& name) {
  const std::string dir = FF_SOURCE_DIR;
  const Scenario sc = load_scenario(dir + "/scenarios/" + name + ".yaml");
  const Metrics m = run_scenario(sc);
  ASSERT_TRUE(m.ok) << m.failure;
  // metrics.json is JSON, which YAML reads
  const YAML::Node golden = YAML::LoadFile(dir + "/tests/golden/" + name + ".metrics.json");
  int compared = 0;
  for (const auto& [key, value] : m.numeric()) {
    if (key == "wall_time_s") continue;
    ASSERT_TRUE(golden[key]) << name << ": golden file lacks " << key;
    const double want = golden[key].as<double>();
    EXPECT_NEAR(value, want, 1e-6 * std::abs(want) + 1e-9) << name << ": " << key;
    ++compared;
  }
  EXPECT_EQ(golden["status"].as<std::string>(), "ok");
  EXPECT_EQ(m.limit_cycle, golden["limit_cycle"].as<bool>()) << name;
  EXPECT_GE(compared, 16);
}

TEST(Golden, Huang2003Impedance) { replay("huang2003-impedance"); }
TEST(Golden, Huang2003Fuzzy) { replay("huang2003-fuzzy"); }

}  // namespace
}  // namespace fuzzyforce
