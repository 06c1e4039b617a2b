// controller type unidirectional in a scenario file: `{type: unidirectional}` alone is valid and
// gives the documented defaults, every key is read, and each bad input is one line naming the
// file, the line and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {
namespace {

const std::string kSource = "unidirectional.yaml";

// the shipped fuzzy scenario with its controller block replaced by `block` (which starts on the
// line of `controller:`)
std::string with_controller(const std::string& block) {
  std::ifstream in(std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::size_t a = text.find("\ncontroller:");
  const std::size_t b = text.find("\ninitial:");
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  return text.substr(0, a + 1) + block + text.substr(b + 1);
}

int controller_line() {
  const std::string text = with_controller("controller:\n");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("controller:"), '\n'));
}

std::string error_of(const std::string& text) {
  try {
    load_scenario_from_string(text, kSource);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UnidirectionalLoader, TypeAloneGivesTheDefaults) {
  const Scenario sc =
      load_scenario_from_string(with_controller("controller: {type: unidirectional}\n"), kSource);
  EXPECT_EQ(sc.controller.type, ControllerType::kUnidirectional);
  // no inertia key and none invented: the law's gains are per unit mass, and the controller
  // reports the unit inertia itself (UnidirectionalController::gain_range)
  EXPECT_EQ(sc.controller.inertia, ControllerSpec{}.inertia);
  const UnidirectionalSpec d;
  const UnidirectionalSpec& u = sc.controller.unidirectional;
  EXPECT_EQ(u.force_gain, d.force_gain);
  EXPECT_EQ(u.integral_rate, d.integral_rate);
  EXPECT_EQ(u.integral_limit, d.integral_limit);
  EXPECT_EQ(u.normal_damping, d.normal_damping);
  EXPECT_EQ(u.approach_damping, d.approach_damping);
  EXPECT_EQ(u.push_min, d.push_min);
  EXPECT_EQ(u.push_max, d.push_max);
  EXPECT_EQ(u.floor_force, d.floor_force);
  EXPECT_EQ(u.floor_gain, d.floor_gain);
  EXPECT_EQ(u.tangent_stiffness, d.tangent_stiffness);
  EXPECT_EQ(u.tangent_damping, d.tangent_damping);
  // and it builds and runs a step
  Simulator sim(sc);
  EXPECT_STREQ(sim.controller().type_name(), "unidirectional");
  EXPECT_EQ(sim.step(), Status::kOk);
}

TEST(UnidirectionalLoader, ReadsEveryKey) {
  const Scenario sc = load_scenario_from_string(
      with_controller("controller:\n  type: unidirectional\n  force_gain: 0.1\n"
                      "  integral_rate: 2\n  integral_limit: 3\n  normal_damping: 4\n"
                      "  approach_damping: 5\n  push_min: -6\n  push_max: 7\n  floor_force: 8\n"
                      "  floor_gain: 9\n  tangent_stiffness: 10\n  tangent_damping: 11\n"
                      "  normal: measured_force\n"),
      kSource);
  const UnidirectionalSpec& u = sc.controller.unidirectional;
  EXPECT_EQ(u.force_gain, 0.1);
  EXPECT_EQ(u.integral_rate, 2.0);
  EXPECT_EQ(u.integral_limit, 3.0);
  EXPECT_EQ(u.normal_damping, 4.0);
  EXPECT_EQ(u.approach_damping, 5.0);
  EXPECT_EQ(u.push_min, -6.0);
  EXPECT_EQ(u.push_max, 7.0);
  EXPECT_EQ(u.floor_force, 8.0);
  EXPECT_EQ(u.floor_gain, 9.0);
  EXPECT_EQ(u.tangent_stiffness, 10.0);
  EXPECT_EQ(u.tangent_damping, 11.0);
  EXPECT_EQ(sc.controller.normal, NormalSource::kMeasuredForce);
}

struct Bad {
  const char* name;
  const char* key_line;  // the line after `  type: unidirectional`
  const char* path;
  const char* message;
};

class UnidirectionalLoaderBad : public ::testing::TestWithParam<Bad> {};

TEST_P(UnidirectionalLoaderBad, NamesFileLineAndKey) {
  const Bad& b = GetParam();
  const std::string error = error_of(
      with_controller(std::string("controller:\n  type: unidirectional\n") + b.key_line + "\n"));
  const std::string prefix =
      kSource + ":" + std::to_string(controller_line() + 2) + ": " + b.path + ": ";
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(error.rfind(prefix, 0), 0u) << "expected prefix " << prefix << "\n got " << error;
  EXPECT_NE(error.find(b.message), std::string::npos) << "expected " << b.message << "\n got " << error;
}

INSTANTIATE_TEST_SUITE_P(
    Keys, UnidirectionalLoaderBad,
    ::testing::Values(
        Bad{"inertia", "  inertia: 1.2", "controller.inertia",
            "unknown key, expected one of type, force_gain, integral_rate"},
        Bad{"inertia_why", "  inertia: 1.2", "controller.inertia",
            "('inertia' applies to type impedance, fuzzy_unidirectional, fuzzy_rule_set_1, "
            "fuzzy_rule_base, impedance_force_tracking, not unidirectional)"},
        Bad{"fuzzy", "  fuzzy: {d_small: 5}", "controller.fuzzy",
            "('fuzzy' applies to type fuzzy_unidirectional, fuzzy_rule_set_1, not unidirectional)"},
        Bad{"misspelt", "  floor_gian: 2", "controller.floor_gian", "(did you mean 'floor_gain'?)"},
        Bad{"force_gain_negative", "  force_gain: -1", "controller.force_gain",
            "expected a number >= 0, found -1"},
        Bad{"integral_rate_nan", "  integral_rate: .nan", "controller.integral_rate",
            "expected a finite number >= 0 (1/s), found .nan"},
        Bad{"integral_limit_string", "  integral_limit: lots", "controller.integral_limit",
            "expected a number >= 0 (N), found 'lots'"},
        Bad{"normal_damping_negative", "  normal_damping: -5", "controller.normal_damping",
            "expected a number >= 0 (1/s), found -5"},
        Bad{"approach_damping_list", "  approach_damping: [1, 2]", "controller.approach_damping",
            "found a list of 2 items"},
        Bad{"push_min_inf", "  push_min: .inf", "controller.push_min",
            "expected a finite number (N), found .inf"},
        Bad{"push_max_below_min", "  push_max: -200", "controller.push_max",
            "expected a number > controller.push_min = -100 (N), found -200"},
        Bad{"floor_force_negative", "  floor_force: -1", "controller.floor_force",
            "expected a number >= 0 (N), found -1"},
        Bad{"tangent_stiffness_null", "  tangent_stiffness:", "controller.tangent_stiffness",
            "found nothing (null)"},
        Bad{"tangent_damping_string", "  tangent_damping: fast", "controller.tangent_damping",
            "expected a number >= 0 (1/s), found 'fast'"}),
    [](const ::testing::TestParamInfo<Bad>& i) { return std::string(i.param.name); });

// a key of ours on another type names the type it belongs to
TEST(UnidirectionalLoader, OurKeyOnAnotherTypeNamesItsType) {
  const std::string error = error_of(with_controller(
      "controller:\n  type: impedance\n  inertia: 1.2\n  damping: 15\n  stiffness: 60\n"
      "  normal_damping: 5\n"));
  EXPECT_NE(error.find("controller.normal_damping: unknown key"), std::string::npos) << error;
  EXPECT_NE(error.find("('normal_damping' applies to type unidirectional, not impedance)"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace fuzzyforce
