// The classic controller types in scenario files (docs/scenario.md, docs/controllers.md): the
// defaults of `controller: {type: X}` alone, every key landing in the spec, and every bad input
// one line `FILE:LINE: key.path: expected ..., found ...`.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

const std::string kSource = "classic.yaml";

// the paper's setting with the controller last, so a controller block's lines are easy to count
const std::string kHead = R"(name: classic
robot:
  type: planar_2link
  link_lengths: [0.6, 0.6]
  masses: [0.1, 0.1]
  com: [0.3, 0.3]
  inertias: [0.3, 0.3]
  gravity: [0.0, -9.81]
surface: {type: circle, center: [0.8, -0.4], radius: 0.3, solid: inside}
contact: {model: kelvin_voigt, stiffness: 1.0e4, damping: 0.0}
trajectory: {type: circle, center: [0.8, -0.4], radius: 0.3, angular_velocity: 1.0}
force: {desired: 10.0, max: 12.0, min: 1.0}
simulation: {duration: 1.0, dt: 1.0e-4}
output: {sample_period: 1.0e-3}
controller:
)";
// the line of the controller block's first key
const int kFirst = 1 + static_cast<int>(std::count(kHead.begin(), kHead.end(), '\n'));

std::string error_of(const std::string& text) {
  try {
    load_scenario_from_string(text, kSource);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception type) ") + e.what();
  }
  return "(no error)";
}

TEST(ClassicControllers, TypeAloneTakesTheDocumentedDefaults) {
  const ClassicSpec d;
  for (const char* type : {"force_pi", "admittance", "hybrid", "parallel"}) {
    const Scenario s = load_scenario_from_string(kHead + "  type: " + type + "\n", kSource);
    EXPECT_EQ(to_string(s.controller.type), type);
    const ClassicSpec& c = s.controller.classic;
    EXPECT_EQ(c.force_pi.ki, d.force_pi.ki);
    EXPECT_EQ(c.force_pi_motion.stiffness, d.force_pi_motion.stiffness);
    EXPECT_EQ(c.admittance_normal.damping, d.admittance_normal.damping);
    EXPECT_EQ(c.inner_bandwidth, d.inner_bandwidth);
    EXPECT_EQ(c.hybrid.ki, d.hybrid.ki);
    EXPECT_EQ(c.parallel.kp, d.parallel.kp);
    EXPECT_EQ(c.parallel_position.stiffness, d.parallel_position.stiffness);
  }
  // documented values (docs/controllers.md)
  EXPECT_EQ(d.force_pi.kp, 0.0);
  EXPECT_EQ(d.force_pi.ki, 10.0);
  EXPECT_EQ(d.force_pi.damping, 100.0);
  EXPECT_EQ(d.force_pi_motion.stiffness, 1000.0);
  EXPECT_EQ(d.inner_bandwidth, 20.0);
  EXPECT_EQ(d.inner_damping_ratio, 1.0);
  EXPECT_EQ(d.admittance_normal.damping, 300.0);
  EXPECT_EQ(d.admittance_normal.stiffness, 0.0);
}

TEST(ClassicControllers, EveryKeyLandsInTheSpec) {
  Scenario s = load_scenario_from_string(
      kHead +
          "  type: force_pi\n  force_gains: {kp: 0.5, ki: 7, damping: 90, integral_limit: 20}\n"
          "  motion: {stiffness: 800, damping: 50}\n  normal: measured_force\n",
      kSource);
  EXPECT_EQ(s.controller.classic.force_pi.kp, 0.5);
  EXPECT_EQ(s.controller.classic.force_pi.ki, 7.0);
  EXPECT_EQ(s.controller.classic.force_pi.damping, 90.0);
  EXPECT_EQ(s.controller.classic.force_pi.integral_limit, 20.0);
  EXPECT_EQ(s.controller.classic.force_pi_motion.stiffness, 800.0);
  EXPECT_EQ(s.controller.classic.force_pi_motion.damping, 50.0);
  EXPECT_EQ(s.controller.normal, NormalSource::kMeasuredForce);

  s = load_scenario_from_string(kHead +
                                    "  type: impedance_force_tracking\n  inertia: 1.2\n"
                                    "  damping: 15\n  stiffness: 60\n"
                                    "  adaptation: {rate: 0.01, max_offset: 0.02}\n",
                                kSource);
  EXPECT_EQ(s.controller.inertia, 1.2);
  EXPECT_EQ(s.controller.damping, 15.0);
  EXPECT_EQ(s.controller.stiffness, 60.0);
  EXPECT_EQ(s.controller.classic.adaptation_rate, 0.01);
  EXPECT_EQ(s.controller.classic.adaptation_max_offset, 0.02);

  s = load_scenario_from_string(
      kHead +
          "  type: admittance\n  admittance:\n    normal: {mass: 2, damping: 150, stiffness: 10}\n"
          "    tangent: {mass: 3, damping: 40, stiffness: 500}\n    max_offset: 0.03\n"
          "  inner_loop: {bandwidth: 15, damping_ratio: 0.8}\n",
      kSource);
  const ClassicSpec& a = s.controller.classic;
  EXPECT_EQ(a.admittance_normal.mass, 2.0);
  EXPECT_EQ(a.admittance_normal.damping, 150.0);
  EXPECT_EQ(a.admittance_normal.stiffness, 10.0);
  EXPECT_EQ(a.admittance_tangent.mass, 3.0);
  EXPECT_EQ(a.admittance_tangent.damping, 40.0);
  EXPECT_EQ(a.admittance_tangent.stiffness, 500.0);
  EXPECT_EQ(a.admittance_max_offset, 0.03);
  EXPECT_EQ(a.inner_bandwidth, 15.0);
  EXPECT_EQ(a.inner_damping_ratio, 0.8);

  s = load_scenario_from_string(
      kHead + "  type: hybrid\n  force_gains: {kp: 0.2, ki: 5, damping: 60, integral_limit: 9}\n"
              "  position: {stiffness: 300, damping: 30}\n",
      kSource);
  EXPECT_EQ(s.controller.classic.hybrid.kp, 0.2);
  EXPECT_EQ(s.controller.classic.hybrid.ki, 5.0);
  EXPECT_EQ(s.controller.classic.hybrid.damping, 60.0);
  EXPECT_EQ(s.controller.classic.hybrid.integral_limit, 9.0);
  EXPECT_EQ(s.controller.classic.hybrid_position.stiffness, 300.0);
  EXPECT_EQ(s.controller.classic.hybrid_position.damping, 30.0);

  s = load_scenario_from_string(
      kHead + "  type: parallel\n  force_gains: {kp: 0.002, ki: 0.004, integral_limit: 0.01}\n"
              "  position: {stiffness: 500, damping: 44}\n",
      kSource);
  EXPECT_EQ(s.controller.classic.parallel.kp, 0.002);
  EXPECT_EQ(s.controller.classic.parallel.ki, 0.004);
  EXPECT_EQ(s.controller.classic.parallel.integral_limit, 0.01);
  EXPECT_EQ(s.controller.classic.parallel_position.stiffness, 500.0);
  EXPECT_EQ(s.controller.classic.parallel_position.damping, 44.0);
}

struct Bad {
  const char* name;
  const char* block;    // the controller block (each line "  key: ...")
  int line;             // offset of the reported line from the block's first line
  const char* path;     // key path the message must name
  const char* message;  // text that must follow "path: "
};

const Bad kBad[] = {
    // force_pi
    {"force_pi_inertia", "  type: force_pi\n  inertia: 1.2\n", 1, "controller.inertia",
     "unknown key"},
    {"force_pi_gains_list", "  type: force_pi\n  force_gains: [1, 2]\n", 1,
     "controller.force_gains", "expected a map with any of kp, ki, damping, integral_limit"},
    {"force_pi_kp_negative", "  type: force_pi\n  force_gains:\n    kp: -1\n", 2,
     "controller.force_gains.kp", "expected a number >= 0, found -1"},
    {"force_pi_ki_string", "  type: force_pi\n  force_gains:\n    ki: fast\n", 2,
     "controller.force_gains.ki", "expected a number >= 0 (1/s), found 'fast'"},
    {"force_pi_damping_nan", "  type: force_pi\n  force_gains:\n    damping: .nan\n", 2,
     "controller.force_gains.damping", "expected a finite number >= 0 (N s/m), found .nan"},
    {"force_pi_limit_zero", "  type: force_pi\n  force_gains:\n    integral_limit: 0\n", 2,
     "controller.force_gains.integral_limit", "expected a number > 0 (N), found 0"},
    {"force_pi_gains_misspelt", "  type: force_pi\n  force_gains:\n    kI: 3\n", 2,
     "controller.force_gains.kI", "(did you mean 'ki'?)"},
    {"force_pi_motion_negative", "  type: force_pi\n  motion:\n    stiffness: -5\n", 2,
     "controller.motion.stiffness", "expected a number >= 0 (N/m), found -5"},
    {"force_pi_motion_damping_inf", "  type: force_pi\n  motion:\n    damping: .inf\n", 2,
     "controller.motion.damping", "expected a finite number >= 0 (N s/m), found .inf"},
    {"force_pi_motion_extra", "  type: force_pi\n  motion:\n    mass: 1\n", 2,
     "controller.motion.mass", "unknown key, expected one of stiffness, damping"},
    {"force_pi_position", "  type: force_pi\n  position: {stiffness: 1}\n", 1,
     "controller.position", "('position' applies to type hybrid, parallel, not force_pi)"},
    // impedance_force_tracking
    {"ift_inertia_missing", "  type: impedance_force_tracking\n  damping: 15\n  stiffness: 60\n",
     0, "controller.inertia", "expected a number > 0 (kg), found nothing (missing key)"},
    {"ift_damping_missing", "  type: impedance_force_tracking\n  inertia: 1.2\n  stiffness: 60\n",
     0, "controller.damping", "expected a number >= 0 (N s/m), found nothing (missing key)"},
    {"ift_stiffness_zero",
     "  type: impedance_force_tracking\n  inertia: 1.2\n  damping: 15\n  stiffness: 0\n", 3,
     "controller.stiffness", "expected a number > 0 (N/m), found 0"},
    {"ift_rate_negative",
     "  type: impedance_force_tracking\n  inertia: 1.2\n  damping: 15\n  stiffness: 60\n"
     "  adaptation:\n    rate: -0.1\n",
     5, "controller.adaptation.rate", "expected a number >= 0 (m/(N s)), found -0.1"},
    {"ift_max_offset_zero",
     "  type: impedance_force_tracking\n  inertia: 1.2\n  damping: 15\n  stiffness: 60\n"
     "  adaptation:\n    max_offset: 0\n",
     5, "controller.adaptation.max_offset", "expected a number > 0 (m), found 0"},
    {"ift_adaptation_scalar",
     "  type: impedance_force_tracking\n  inertia: 1.2\n  damping: 15\n  stiffness: 60\n"
     "  adaptation: 0.1\n",
     4, "controller.adaptation", "expected a map with rate and max_offset"},
    {"ift_adaptation_misspelt",
     "  type: impedance_force_tracking\n  inertia: 1.2\n  damping: 15\n  stiffness: 60\n"
     "  adaptation:\n    rates: 0.1\n",
     5, "controller.adaptation.rates", "(did you mean 'rate'?)"},
    // admittance
    {"admittance_scalar", "  type: admittance\n  admittance: 5\n", 1, "controller.admittance",
     "expected a map with normal, tangent and max_offset"},
    {"admittance_mass_zero", "  type: admittance\n  admittance:\n    normal:\n      mass: 0\n", 3,
     "controller.admittance.normal.mass", "expected a number > 0 (kg), found 0"},
    {"admittance_damping_negative",
     "  type: admittance\n  admittance:\n    tangent:\n      damping: -1\n", 3,
     "controller.admittance.tangent.damping", "expected a number >= 0 (N s/m), found -1"},
    {"admittance_stiffness_string",
     "  type: admittance\n  admittance:\n    normal:\n      stiffness: stiff\n", 3,
     "controller.admittance.normal.stiffness", "found 'stiff'"},
    {"admittance_direction_list", "  type: admittance\n  admittance:\n    normal: [1, 2]\n", 2,
     "controller.admittance.normal", "expected a map with mass, damping and stiffness"},
    {"admittance_direction_misspelt", "  type: admittance\n  admittance:\n    normals: {}\n", 2,
     "controller.admittance.normals", "(did you mean 'normal'?)"},
    {"admittance_max_offset_negative",
     "  type: admittance\n  admittance:\n    max_offset: -0.1\n", 2,
     "controller.admittance.max_offset", "expected a number > 0 (m), found -0.1"},
    {"inner_bandwidth_zero", "  type: admittance\n  inner_loop:\n    bandwidth: 0\n", 2,
     "controller.inner_loop.bandwidth", "expected a number > 0 (Hz), found 0"},
    {"inner_damping_ratio_negative",
     "  type: admittance\n  inner_loop:\n    damping_ratio: -1\n", 2,
     "controller.inner_loop.damping_ratio", "expected a number > 0, found -1"},
    {"inner_loop_misspelt", "  type: admittance\n  inner_loop:\n    bandwith: 10\n", 2,
     "controller.inner_loop.bandwith", "(did you mean 'bandwidth'?)"},
    {"admittance_motion", "  type: admittance\n  motion: {stiffness: 1}\n", 1,
     "controller.motion", "('motion' applies to type force_pi, not admittance)"},
    // hybrid
    {"hybrid_ki_negative", "  type: hybrid\n  force_gains:\n    ki: -2\n", 2,
     "controller.force_gains.ki", "expected a number >= 0 (1/s), found -2"},
    {"hybrid_damping_negative", "  type: hybrid\n  force_gains:\n    damping: -2\n", 2,
     "controller.force_gains.damping", "expected a number >= 0 (1/s), found -2"},
    {"hybrid_position_negative", "  type: hybrid\n  position:\n    stiffness: -400\n", 2,
     "controller.position.stiffness", "expected a number >= 0 (1/s^2), found -400"},
    {"hybrid_position_list", "  type: hybrid\n  position: [1, 2]\n", 1, "controller.position",
     "expected a map with stiffness and damping"},
    // parallel
    {"parallel_damping", "  type: parallel\n  force_gains:\n    damping: 3\n", 2,
     "controller.force_gains.damping", "unknown key, expected one of kp, ki, integral_limit"},
    {"parallel_kp_negative", "  type: parallel\n  force_gains:\n    kp: -0.001\n", 2,
     "controller.force_gains.kp", "expected a number >= 0 (m/N), found -0.001"},
    {"parallel_ki_string", "  type: parallel\n  force_gains:\n    ki: slow\n", 2,
     "controller.force_gains.ki", "expected a number >= 0 (m/(N s)), found 'slow'"},
    {"parallel_limit_zero", "  type: parallel\n  force_gains:\n    integral_limit: 0\n", 2,
     "controller.force_gains.integral_limit", "expected a number > 0 (m), found 0"},
    {"parallel_position_damping_nan", "  type: parallel\n  position:\n    damping: .nan\n", 2,
     "controller.position.damping", "expected a finite number >= 0 (1/s), found .nan"},
    {"parallel_fuzzy", "  type: parallel\n  fuzzy: {lambda: 3}\n", 1, "controller.fuzzy",
     "unknown key"},
};

class ClassicBadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(ClassicBadInput, IsOneLineNamingFileLineAndKey) {
  const Bad& b = GetParam();
  const std::string error = error_of(kHead + b.block);
  const std::string prefix =
      kSource + ":" + std::to_string(kFirst + b.line) + ": " + b.path + ": ";
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(error.rfind(prefix, 0), 0u) << "expected prefix: " << prefix << "\n got: " << error;
  EXPECT_NE(error.find(b.message), std::string::npos)
      << "expected: " << b.message << "\n got: " << error;
}

INSTANTIATE_TEST_SUITE_P(Keys, ClassicBadInput, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

// a classic type from an override of a shipped scenario, as the sweep, robustness and arena
// commands do: the whole controller map, or only the type where the keys carry over
TEST(ClassicControllers, ReachableFromAShippedScenarioByOverride) {
  const std::string path = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml";
  for (const char* type : {"force_pi", "admittance", "hybrid", "parallel"}) {
    const Scenario s =
        load_scenario(path, {parse_override(std::string("controller={type: ") + type + "}")});
    EXPECT_EQ(to_string(s.controller.type), type);
  }
  const Scenario s = load_scenario(path, {parse_override("controller.type=impedance_force_tracking")});
  EXPECT_EQ(s.controller.type, ControllerType::kImpedanceForceTracking);
  EXPECT_EQ(s.controller.stiffness, 60.0);
}

}  // namespace
}  // namespace fuzzyforce
