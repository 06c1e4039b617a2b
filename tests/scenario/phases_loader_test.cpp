// The task supervisor's keys (phases, safety, initial.at standoff): the documented defaults,
// every key read, and each bad input one error line naming the file and the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

const std::string kFile = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";

Scenario with(const std::vector<Override>& o) { return load_scenario(kFile, o); }

std::string error_of(const std::vector<Override>& o) {
  try {
    with(o);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PhasesKeys, WithoutThemNothingIsOn) {
  const Scenario s = with({});
  EXPECT_FALSE(s.phases.enabled);
  EXPECT_FALSE(s.safety.enabled());
  EXPECT_EQ(s.initial.standoff, 0.0);
  EXPECT_TRUE(s.initial.at_reference);
}

TEST(PhasesKeys, AnEmptyMapTurnsThePhasesOnWithTheDefaults) {
  const Scenario s = with({{"phases", "{}"}});
  EXPECT_TRUE(s.phases.enabled);
  EXPECT_DOUBLE_EQ(s.phases.approach.speed, 0.01);
  EXPECT_DOUBLE_EQ(s.phases.approach.detect_force, 1.0);
  EXPECT_DOUBLE_EQ(s.phases.approach.timeout, 4.0);
  EXPECT_DOUBLE_EQ(s.phases.approach.slow_distance, 0.0);
  EXPECT_DOUBLE_EQ(s.phases.ramp.rate, 40.0);
  EXPECT_DOUBLE_EQ(s.phases.on_loss.detect_below, 0.5);
  EXPECT_DOUBLE_EQ(s.phases.on_loss.hold, 0.005);
  EXPECT_TRUE(s.phases.on_loss.reapproach);
  EXPECT_FALSE(s.phases.retract.enabled);
}

TEST(PhasesKeys, EveryKeyIsRead) {
  const Scenario s = with(
      {{"initial", "{at: standoff, standoff: 0.02}"},
       {"phases",
        "{approach: {speed: 0.02, detect_force: 2.0, timeout: 3.0, slow_distance: 0.005, "
        "slow_speed: 0.004}, ramp: {rate: 20.0}, on_loss: {detect_below: 0.7, hold: 0.01, "
        "reapproach: false}, retract: {at: 9.0, speed: 0.04, distance: 0.03}}"},
       {"safety", "{max_force: 30.0, max_tool_speed: 0.25, max_force_rate: 2000.0}"}});
  EXPECT_TRUE(s.initial.at_reference);  // the posture as for at: reference
  EXPECT_DOUBLE_EQ(s.initial.standoff, 0.02);
  const PhasesSpec& p = s.phases;
  EXPECT_DOUBLE_EQ(p.approach.speed, 0.02);
  EXPECT_DOUBLE_EQ(p.approach.detect_force, 2.0);
  EXPECT_DOUBLE_EQ(p.approach.timeout, 3.0);
  EXPECT_DOUBLE_EQ(p.approach.slow_distance, 0.005);
  EXPECT_DOUBLE_EQ(p.approach.slow_speed, 0.004);
  EXPECT_DOUBLE_EQ(p.ramp.rate, 20.0);
  EXPECT_DOUBLE_EQ(p.on_loss.detect_below, 0.7);
  EXPECT_DOUBLE_EQ(p.on_loss.hold, 0.01);
  EXPECT_FALSE(p.on_loss.reapproach);
  EXPECT_TRUE(p.retract.enabled);
  EXPECT_DOUBLE_EQ(p.retract.at, 9.0);
  EXPECT_DOUBLE_EQ(p.retract.speed, 0.04);
  EXPECT_DOUBLE_EQ(p.retract.distance, 0.03);
  EXPECT_DOUBLE_EQ(s.safety.max_force, 30.0);
  EXPECT_DOUBLE_EQ(s.safety.max_tool_speed, 0.25);
  EXPECT_DOUBLE_EQ(s.safety.max_force_rate, 2000.0);
}

TEST(PhasesKeys, EachBadInputIsOneLineNamingTheKey) {
  struct Case {
    std::vector<Override> o;
    std::string key, says;
  };
  const std::vector<Case> cases = {
      {{{"initial.at", "standoff"}}, "initial.standoff", "found nothing"},
      {{{"initial.at", "standoff"}, {"initial.standoff", "-0.01"}}, "initial.standoff", "> 0"},
      {{{"initial.standoff", "0.02"}}, "initial.standoff", "only with at: standoff"},
      {{{"initial.at", "above"}}, "initial.at", "standoff"},
      {{{"phases", "{aproach: {}}"}}, "phases", "approach"},
      {{{"phases", "{approach: {speed: 0}}"}}, "phases.approach.speed", "> 0"},
      {{{"phases", "{approach: {slow_distance: 0.01}}"}}, "phases.approach.slow_speed",
       "together with slow_distance"},
      {{{"phases", "{approach: {slow_speed: 0.001}}"}}, "phases.approach.slow_speed",
       "without slow_distance"},
      {{{"phases", "{approach: {slow_distance: 0.01, slow_speed: 0.02}}"}},
       "phases.approach.slow_speed", "phases.approach.speed"},
      {{{"phases", "{on_loss: {detect_below: 1.0}}"}}, "phases.on_loss.detect_below",
       "phases.approach.detect_force"},
      {{{"phases", "{on_loss: {reapproach: maybe}}"}}, "phases.on_loss.reapproach", "true"},
      {{{"phases", "{retract: {speed: 0.05}}"}}, "phases.retract.at", "found nothing"},
      {{{"phases", "{retract: {at: 11.0}}"}}, "phases.retract.at", "simulation.duration"},
      {{{"phases", "{ramp: {rate: -1}}"}}, "phases.ramp.rate", "> 0"},
      {{{"safety", "{max_force: 0}"}}, "safety.max_force", "> 0"},
      {{{"safety", "{max_speed: 1}"}}, "safety", "max_tool_speed"},
      {{{"safety", "3"}}, "safety", "max_force"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.o);
    SCOPED_TRACE(c.o.back().path + "=" + c.o.back().value);
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_NE(e.find("huang2003-fuzzy.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(c.key), std::string::npos) << e;
    EXPECT_NE(e.find(c.says), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace fuzzyforce
