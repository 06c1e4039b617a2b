// scenario loader: --set overrides (parse, apply before validation, errors name their origin)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "scenario/loader_fixture.hpp"

namespace fuzzyforce::loader_test {
namespace {

// ---- overrides -------------------------------------------------------------------------------

TEST(Overrides, ParseSplitsAtTheFirstEquals) {
  const Override o = parse_override("controller.fuzzy.k_p=a=b");
  EXPECT_EQ(o.path, "controller.fuzzy.k_p");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_EQ(parse_override("disturbances[0].magnitude=3").path, "disturbances[0].magnitude");
  EXPECT_EQ(parse_override("contact.damping=").value, "");
}

TEST(Overrides, ParseRejectsMalformedText) {
  const auto error = [](const std::string& text) {
    try {
      parse_override(text);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error("contact.stiffness").find("found no '='"), std::string::npos);
  EXPECT_NE(error("=5").find("found an empty key path"), std::string::npos);
  for (const char* bad : {"a..b=1", "a.=1", "[0]=1", "a[x]=1", "a[0=1", "a b=1", ".a=1"}) {
    const std::string e = error(bad);
    EXPECT_EQ(e.rfind(std::string("--set '") + bad + "': expected key.path=value", 0), 0u) << e;
    EXPECT_NE(e.find("malformed key path"), std::string::npos) << e;
  }
}

TEST(Overrides, ApplyBeforeValidation) {
  const Scenario s = load_scenario_from_string(
      kBase, kSource,
      {parse_override("contact.stiffness=1e5"), parse_override("disturbances[0].magnitude=3"),
       parse_override("disturbances[0].direction=[1, 0]"), parse_override("name=swept"),
       parse_override("simulation.integrator=semi_implicit_euler"),
       parse_override("contact.stiffness=2e5")});
  EXPECT_DOUBLE_EQ(s.contact.stiffness, 2e5);
  EXPECT_DOUBLE_EQ(s.disturbances[0].magnitude, 3.0);
  EXPECT_EQ(s.disturbances[0].direction, DisturbanceDirection::kFixed);
  EXPECT_EQ(s.disturbances[0].vector, (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(s.name, "swept");
  EXPECT_EQ(s.simulation.integrator, IntegratorType::kSemiImplicitEuler);
}

TEST(Overrides, OnShippedFuzzyScenario) {
  const Scenario s = load_scenario(scenario_path("huang2003-fuzzy.yaml"),
                                   {parse_override("controller.fuzzy.k_p=2"),
                                    parse_override("disturbances[0].direction=tangent"),
                                    parse_override("controller.fuzzy.k_small=0.25")});
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.k_p, 2.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.k_small, 0.25);
  EXPECT_EQ(s.disturbances[0].direction, DisturbanceDirection::kTangent);
}

TEST(Overrides, NewKeysAndWholeMaps) {
  std::string text = kBase;
  const std::size_t begin = text.find("initial:");
  text.erase(begin, text.find("simulation:") - begin);
  Scenario s = load_scenario_from_string(text, kSource, {parse_override("initial.q=[0.1, 0.2]")});
  EXPECT_FALSE(s.initial.at_reference);
  EXPECT_EQ(s.initial.q, (std::vector<double>{0.1, 0.2}));
  s = load_scenario_from_string(
      kBase, kSource,
      {parse_override("controller={type: fuzzy_unidirectional, inertia: 2, fuzzy: {lambda: 3}}")});
  EXPECT_EQ(to_string(s.controller.type), "fuzzy_unidirectional");
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.lambda, 3.0);
  s = load_scenario_from_string(kBase, kSource, {parse_override("disturbances=[]")});
  EXPECT_TRUE(s.disturbances.empty());
}

TEST(Overrides, ErrorsNameThePathAndTheOrigin) {
  EXPECT_EQ(error_of(kBase, {parse_override("contact.stiffness=-5")}),
            "test.yaml: contact.stiffness (from --set): expected a number > 0 (N/m), found -5");
  EXPECT_EQ(error_of(kBase, {parse_override("contact.stiffness=.nan")}),
            "test.yaml: contact.stiffness (from --set): expected a finite number > 0 (N/m), "
            "found .nan");
  EXPECT_EQ(error_of(kBase, {parse_override("contact.stifness=1")}),
            "test.yaml: contact.stifness (from --set): unknown key, expected one of model, "
            "stiffness, damping, friction (did you mean 'stiffness'?)");
  EXPECT_EQ(error_of(kBase, {parse_override("disturbances[3].magnitude=1")}),
            "test.yaml: disturbances[3] (from --set): expected an index below 1 (the list has 1 "
            "item), found 3");
  EXPECT_EQ(error_of(kBase, {parse_override("contact[0]=1")}),
            "test.yaml: contact (from --set): expected a list to take item [0] of, found a map");
  EXPECT_EQ(error_of(kBase, {parse_override("name.first=1")}),
            "test.yaml: name (from --set): expected a map to set 'first' in, found 'test'");
  EXPECT_EQ(error_of(kBase, {parse_override("surface.center[2]=1")}),
            "test.yaml: surface.center[2] (from --set): expected an index below 2 (the list has "
            "2 items), found 2");
  const std::string yaml = error_of(kBase, {parse_override("contact.stiffness=[1")});
  EXPECT_EQ(yaml.rfind("test.yaml: contact.stiffness (from --set): expected valid YAML", 0), 0u)
      << yaml;
  EXPECT_EQ(error_of(kBase, {parse_override("controller={type: impedance, inertia: 1}")}),
            "test.yaml: controller.damping (from --set): expected a number >= 0 (N s/m), found "
            "nothing (missing key)");
  EXPECT_EQ(error_of(kBase, {parse_override("controller.fuzzy={d_small: 1}")}),
            "test.yaml: controller.fuzzy (from --set): unknown key, expected one of type, "
            "inertia, damping, stiffness, normal, normal_min_force, singular_threshold, "
            "singular_damping, null_space, orientation, payload_compensation ('fuzzy' applies to "
            "type fuzzy_unidirectional, fuzzy_rule_set_1, not impedance)");
  EXPECT_EQ(error_of(kBase, {parse_override("force={a: 1, a: 2}")}),
            "test.yaml: force.a (from --set): duplicate key, expected each key once in a map");
  const std::string bad_path = error_of(kBase, {Override{"a..b", "1"}});
  EXPECT_NE(bad_path.find("found a malformed path"), std::string::npos) << bad_path;
}

TEST(Overrides, NormalAngleNeedsItsDirection) {
  // an angle alone would be ignored by an outward_normal pulse: the message says what to add
  EXPECT_EQ(error_of(kBase, {parse_override("disturbances[0].angle=30")}),
            "test.yaml: disturbances[0].angle (from --set): expected angle only with direction "
            "normal_angle (set disturbances[0].direction=normal_angle too), found it with "
            "direction outward_normal");
  const int item_line = line_at(kBase, kBase.find("  - start: 2.0"));
  EXPECT_EQ(error_of(kBase, {parse_override("disturbances[0].direction=normal_angle")}),
            fmt::format("test.yaml:{}: disturbances[0].angle: expected a number (degrees), found "
                        "nothing (missing key)",
                        item_line));
  const Scenario s =
      load_scenario_from_string(kBase, kSource,
                                {parse_override("disturbances[0].direction=normal_angle"),
                                 parse_override("disturbances[0].angle=30")});
  EXPECT_EQ(s.disturbances[0].direction, DisturbanceDirection::kNormalAngle);
  EXPECT_DOUBLE_EQ(s.disturbances[0].angle, 30.0);
  EXPECT_EQ(error_of(kBase, {parse_override("disturbances[0].direction=normal_angle"),
                             parse_override("disturbances[0].angle=.nan")}),
            "test.yaml: disturbances[0].angle (from --set): expected a finite number (degrees), "
            "found .nan");
}

TEST(Overrides, NewSectionsOnShippedScenario) {
  const Scenario s = load_scenario(
      scenario_path("huang2003-fuzzy.yaml"),
      {parse_override("sensor.force_noise=0.1"), parse_override("sensor.seed=7"),
       parse_override("sensor.force_delay=2e-4"), parse_override("actuators.torque_limits=[8, 8]"),
       parse_override("plant.masses=[0.12, 0.12]"),
       parse_override("controller.normal=measured_force"),
       parse_override("simulation.max_penetration=0.02"),
       parse_override("disturbances[0].direction=normal_angle"),
       parse_override("disturbances[0].angle=45")});
  EXPECT_DOUBLE_EQ(s.sensor.force_noise, 0.1);
  EXPECT_EQ(s.sensor.seed, 7u);
  EXPECT_DOUBLE_EQ(s.sensor.force_delay, 2e-4);
  EXPECT_EQ(s.actuators.torque_limits, (std::vector<double>{8.0, 8.0}));
  EXPECT_TRUE(s.plant_given);
  EXPECT_EQ(s.plant.masses, (std::vector<double>{0.12, 0.12}));
  EXPECT_EQ(s.plant.inertias, s.robot.inertias);
  EXPECT_EQ(s.controller.normal, NormalSource::kMeasuredForce);
  EXPECT_DOUBLE_EQ(s.simulation.max_penetration, 0.02);
  EXPECT_EQ(s.disturbances[0].direction, DisturbanceDirection::kNormalAngle);
  EXPECT_DOUBLE_EQ(s.disturbances[0].angle, 45.0);

  const std::string path = scenario_path("huang2003-impedance.yaml");
  EXPECT_EQ(file_error_of(path, {parse_override("sensor.seed=1.5")}),
            path + ": sensor.seed (from --set): expected an integer in [0, 2^64), found 1.5");
  EXPECT_EQ(file_error_of(path, {parse_override("sensor.force_cutoff=6000")}),
            path +
                ": sensor.force_cutoff (from --set): expected a number in [0, 1/(2 "
                "simulation.dt)) = [0, 5000) (Hz), found 6000");
  EXPECT_EQ(file_error_of(path, {parse_override("plant={}")}),
            path +
                ": plant (from --set): expected at least one of engine, link_lengths, masses, "
                "com, inertias, gravity (the robot keys to change), found an empty map");
  EXPECT_EQ(file_error_of(path, {parse_override("plant.type=planar_2link")}),
            path +
                ": plant.type (from --set): unknown key, expected one of engine, link_lengths, "
                "masses, com, inertias, gravity (the plant always has robot.type)");
  EXPECT_EQ(file_error_of(path, {parse_override("actuators.torque_limits=[8]")}),
            path +
                ": actuators.torque_limits (from --set): expected a list of 2 numbers > 0 (N "
                "m), found a list of 1 item");
}

TEST(Overrides, FileErrorsComeBeforeOverrides) {
  const TempDir dir;
  const std::string path = (dir.path() / "none.yaml").string();
  EXPECT_NE(file_error_of(path, {parse_override("a=1")}).find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace fuzzyforce::loader_test
