// `unidirectional` on the paper's arm and circle under the realistic digital conditions of
// issue 14 (1 kHz zero-order hold, 1 ms force delay, 0.5 N force noise, 100 Hz low-pass, torque
// limits, +10 % mass and inertia), and under each sensing imperfection alone, with no pulse: the
// paper's fuzzy controller chatters off a rigid unilateral surface, ours keeps contact; and its
// contact-retention margin on the softest surface is at least twice the fuzzy one's.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/run.hpp"

namespace fuzzyforce {
namespace {

const std::string kScenario = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";

// the torque limit of scripts/unidirectional-study.sh (docs/controllers.md), N m
const char* const kTorqueLimits = "actuators.torque_limits=[20, 20]";

std::vector<std::string> realistic() {
  return {"simulation.control_period=1.0e-3", "sensor.force_delay=1.0e-3",
          "sensor.force_noise=0.5", "sensor.force_cutoff=100", kTorqueLimits,
          "plant={masses: [0.11, 0.11], inertias: [0.33, 0.33]}"};
}

Scenario scenario(const std::vector<std::string>& sets, const char* controller,
                  const char* contact, bool pulse) {
  std::vector<Override> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  ov.push_back(parse_override(std::string("contact=") + contact));
  if (controller != nullptr) ov.push_back(parse_override(controller));
  if (!pulse) ov.push_back(parse_override("disturbances[0].magnitude=0"));
  return load_scenario(kScenario, ov);
}

constexpr const char* kOurs = "controller={type: unidirectional}";
constexpr const char* kRigid = "{model: rigid_unilateral, restitution: 0}";

struct Condition {
  const char* name;
  std::vector<std::string> sets;
};

class RigidUnilateralNoPulse : public ::testing::TestWithParam<Condition> {};

// over the whole 10 s run from t = 0.5 s: the fuzzy controller separates, ours never does, and
// its RMS normal-force error is below the fuzzy one's
TEST_P(RigidUnilateralNoPulse, FuzzySeparatesUnidirectionalKeepsContact) {
  const Condition& c = GetParam();
  const Metrics fuzzy = run_scenario(scenario(c.sets, nullptr, kRigid, false));
  const Metrics ours = run_scenario(scenario(c.sets, kOurs, kRigid, false));
  ASSERT_TRUE(fuzzy.ok) << fuzzy.failure;
  ASSERT_TRUE(ours.ok) << ours.failure;
  EXPECT_GE(fuzzy.separations, 5) << c.name;
  EXPECT_GT(fuzzy.contact_lost_s, 0.0) << c.name;
  EXPECT_EQ(ours.separations, 0) << c.name;
  EXPECT_EQ(ours.contact_lost_s, 0.0) << c.name;
  EXPECT_GT(ours.min_normal_force_N, 0.5 * 10.0) << c.name;
  EXPECT_LT(ours.rms_force_error_N, fuzzy.rms_force_error_N) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Issue14, RigidUnilateralNoPulse,
    ::testing::Values(Condition{"realistic", realistic()},
                      Condition{"noise", {"sensor.force_noise=0.5"}},
                      Condition{"delay", {"sensor.force_delay=1.0e-3"}},
                      Condition{"zoh_lowpass",
                                {"simulation.control_period=1.0e-3", "sensor.force_cutoff=100"}},
                      Condition{"zoh_noise",
                                {"simulation.control_period=1.0e-3", "sensor.force_noise=0.5"}}),
    [](const ::testing::TestParamInfo<Condition>& i) { return std::string(i.param.name); });

// the contact-retention margin (sim/margin.hpp) under the realistic conditions on Kelvin-Voigt
// 1e3 N/m, where the fuzzy controller keeps contact with no pulse and its margin is largest
TEST(UnidirectionalMargin, AtLeastTwiceTheFuzzyOnKelvinVoigt1e3) {
  const char* soft = "{model: kelvin_voigt, stiffness: 1.0e3, damping: 0}";
  const MarginResult fuzzy = contact_margin(scenario(realistic(), nullptr, soft, true));
  const MarginResult ours = contact_margin(scenario(realistic(), kOurs, soft, true));
  ASSERT_FALSE(fuzzy.failed);
  ASSERT_FALSE(ours.failed);
  ASSERT_FALSE(fuzzy.opens_without_disturbance);
  ASSERT_FALSE(ours.opens_without_disturbance);
  EXPECT_GT(fuzzy.margin, 2.0);  // the printed pulse does not open it
  EXPECT_GE(ours.margin, 2.0 * fuzzy.margin) << ours.margin << " vs " << fuzzy.margin;
}

}  // namespace
}  // namespace fuzzyforce
