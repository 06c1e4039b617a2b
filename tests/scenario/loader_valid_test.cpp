// scenario loader: the shipped scenarios and valid files load with the documented values
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "scenario/loader_fixture.hpp"

namespace fuzzyforce::loader_test {
namespace {

TEST(ShippedScenarios, ImpedanceHasThePaperValues) {
  const std::string path = scenario_path("huang2003-impedance.yaml");
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.name, "huang2003-impedance");
  EXPECT_EQ(s.source, path);
  expect_paper_common(s);
  EXPECT_EQ(to_string(s.controller.type), "impedance");
  expect_new_keys_default(s);
  EXPECT_DOUBLE_EQ(s.controller.damping, 15.0);
  EXPECT_DOUBLE_EQ(s.controller.stiffness, 60.0);
}

// every file in scenarios/ loads, is named after its file, and differs from the paper's
// Section 4 setting only in its controller
// the planar scenarios (the paper's, its rule-base variants, and the paper through the URDF
// layer); the 3-D ones (a urdf arm with a position or pose task) are checked where they run
TEST(ShippedScenarios, EveryPlanarScenarioIsThePaperSettingWithItsOwnController) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(std::string(FF_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    if (load_scenario(entry.path().string()).surface.type != "circle") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = load_scenario(entry.path().string());
    EXPECT_EQ(s.name, entry.path().stem().string());
    expect_paper_common(s);
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(ShippedScenarios, FuzzyHasThePaperValues) {
  const Scenario s = load_scenario(scenario_path("huang2003-fuzzy.yaml"));
  EXPECT_EQ(s.name, "huang2003-fuzzy");
  expect_paper_common(s);
  EXPECT_EQ(to_string(s.controller.type), "fuzzy_unidirectional");
  expect_new_keys_default(s);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.d_small, 5.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.d_medium, 15.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.d_big, 25.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.lambda, 5.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.k_p, 1.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.k_n, 1.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.km_small, -1.0);
}

TEST(ValidScenarios, BaseLoads) {
  EXPECT_EQ(error_of(kBase), "(no error)");
  const Scenario s = load_scenario_from_string(kBase, kSource);
  expect_paper_common(s);
  // kBase's plant changes the masses and restates the inertias; the rest comes from robot
  EXPECT_TRUE(s.plant_given);
  EXPECT_EQ(s.plant.type, "planar_2link");
  EXPECT_EQ(s.plant.masses, (std::vector<double>{0.12, 0.1}));
  EXPECT_EQ(s.plant.inertias, s.robot.inertias);
  EXPECT_EQ(s.plant.link_lengths, s.robot.link_lengths);
  EXPECT_EQ(s.plant.com, s.robot.com);
  EXPECT_EQ(s.plant.gravity, s.robot.gravity);
  EXPECT_EQ(s.robot.masses, (std::vector<double>{0.1, 0.1}));
  EXPECT_EQ(s.actuators.torque_limits, (std::vector<double>{20.0, 20.0}));
  EXPECT_FALSE(s.sensor.active());
  EXPECT_EQ(s.sensor.seed, 1u);
}

TEST(ValidScenarios, OptionalKeysTakeTheDocumentedDefaults) {
  std::string text = kBase;
  for (const char* cut : {"  gravity: [0.0, -9.81]\n", "  damping: 0.0\n", "  phase: 0.0\n",
                          "  integrator: rk4\n", "  control_period: 0.0\n"}) {
    text = replace_once(text, cut, "");
  }
  for (const char* cut : {"  normal: geometry\n", "  normal_min_force: 0.5\n",
                          "  singular_threshold: 1.0e-3\n", "  singular_damping: 0.02\n",
                          "  max_penetration: 0.05\n", "  max_kinetic_energy: 1.0e3\n"}) {
    text = replace_once(text, cut, "");
  }
  for (const char* section :
       {"disturbances:", "initial:", "output:", "metrics:", "plant:", "sensor:", "actuators:"}) {
    const std::size_t begin = text.find(std::string("\n") + section) + 1;
    std::size_t end = text.find('\n', begin);
    while (end + 1 < text.size() && text[end + 1] == ' ') end = text.find('\n', end + 1);
    text.erase(begin, end + 1 - begin);
  }
  const Scenario s = load_scenario_from_string(text, kSource);
  const Scenario defaults;
  EXPECT_EQ(s.robot.gravity, RobotSpec{}.gravity);
  EXPECT_EQ(s.contact.damping, ContactSpec{}.damping);
  EXPECT_EQ(s.trajectory.phase, 0.0);
  EXPECT_EQ(s.simulation.integrator, IntegratorType::kRk4);
  EXPECT_EQ(s.simulation.control_period, 0.0);
  EXPECT_TRUE(s.disturbances.empty());
  EXPECT_TRUE(s.initial.at_reference);
  EXPECT_TRUE(s.initial.elbow_positive);
  EXPECT_EQ(s.output.sample_period, defaults.output.sample_period);
  EXPECT_EQ(s.metrics.from, defaults.metrics.from);
  expect_new_keys_default(s);
}

TEST(ValidScenarios, EmptySensorAndActuatorMapsAreTheDefaults) {
  std::string text = replace_once(kBase,
                                  "sensor:\n  force_noise: 0.0\n  force_bias: [0.0, 0.0]\n"
                                  "  force_cutoff: 0.0\n  force_delay: 0.0\n  position_noise: 0.0\n"
                                  "  velocity_noise: 0.0\n  seed: 1\n",
                                  "sensor: {}\n");
  text = replace_once(text, "actuators:\n  torque_limits: [20.0, 20.0]\n", "actuators: {}\n");
  const Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_FALSE(s.sensor.active());
  EXPECT_EQ(s.sensor.seed, SensorSpec{}.seed);
  EXPECT_TRUE(s.actuators.torque_limits.empty());
}

TEST(ValidScenarios, NewKeysLandInTheStruct) {
  std::string text = replace_once(kBase, "plant:\n  masses: [0.12, 0.1]\n  inertias: [0.3, 0.3]\n",
                                  "plant:\n  link_lengths: [0.55, 0.65]\n  masses: [0.2, 0.15]\n"
                                  "  com: [0.25, 0.35]\n  inertias: [0.25, 0.2]\n"
                                  "  gravity: [0.5, -9.7]\n");
  text = replace_once(text, "force_noise: 0.0", "force_noise: 0.2");
  text = replace_once(text, "force_bias: [0.0, 0.0]", "force_bias: [0.1, -0.3]");
  text = replace_once(text, "force_cutoff: 0.0", "force_cutoff: 4999.5");
  text = replace_once(text, "force_delay: 0.0", "force_delay: 0.0003");
  text = replace_once(text, "position_noise: 0.0", "position_noise: 1.0e-4");
  text = replace_once(text, "velocity_noise: 0.0", "velocity_noise: 2.0e-3");
  text = replace_once(text, "seed: 1", "seed: 18446744073709551615");
  text = replace_once(text, "torque_limits: [20.0, 20.0]", "torque_limits: [5, 2.5]");
  text = replace_once(text, "normal: geometry", "normal: measured_force");
  text = replace_once(text, "normal_min_force: 0.5", "normal_min_force: 1.5");
  text = replace_once(text, "singular_threshold: 1.0e-3", "singular_threshold: 0");
  text = replace_once(text, "singular_damping: 0.02", "singular_damping: 0");
  text = replace_once(text, "max_penetration: 0.05", "max_penetration: 0.01");
  text = replace_once(text, "max_kinetic_energy: 1.0e3", "max_kinetic_energy: 50");
  text = replace_once(text, "direction: outward_normal",
                      "direction: normal_angle\n    angle: -30\n"
                      "  - {start: 3, duration: 0.1, magnitude: 1, direction: normal_angle, "
                      "angle: 450}");
  const Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_TRUE(s.plant_given);
  EXPECT_EQ(s.plant.link_lengths, (std::vector<double>{0.55, 0.65}));
  EXPECT_EQ(s.plant.masses, (std::vector<double>{0.2, 0.15}));
  EXPECT_EQ(s.plant.com, (std::vector<double>{0.25, 0.35}));
  EXPECT_EQ(s.plant.inertias, (std::vector<double>{0.25, 0.2}));
  EXPECT_EQ(s.plant.gravity, (std::vector<double>{0.5, -9.7}));
  // the nominal model is untouched
  EXPECT_EQ(s.robot.link_lengths, (std::vector<double>{0.6, 0.6}));
  EXPECT_EQ(s.robot.masses, (std::vector<double>{0.1, 0.1}));
  EXPECT_EQ(s.robot.gravity, (std::vector<double>{0.0, -9.81}));
  EXPECT_TRUE(s.sensor.active());
  EXPECT_DOUBLE_EQ(s.sensor.force_noise, 0.2);
  EXPECT_EQ(s.sensor.force_bias, (std::vector<double>{0.1, -0.3}));
  EXPECT_DOUBLE_EQ(s.sensor.force_cutoff, 4999.5);
  EXPECT_DOUBLE_EQ(s.sensor.force_delay, 3e-4);
  EXPECT_DOUBLE_EQ(s.sensor.position_noise, 1e-4);
  EXPECT_DOUBLE_EQ(s.sensor.velocity_noise, 2e-3);
  EXPECT_EQ(s.sensor.seed, 18446744073709551615ull);
  EXPECT_EQ(s.actuators.torque_limits, (std::vector<double>{5.0, 2.5}));
  EXPECT_EQ(s.controller.normal, NormalSource::kMeasuredForce);
  EXPECT_DOUBLE_EQ(s.controller.normal_min_force, 1.5);
  EXPECT_EQ(s.controller.singular_threshold, 0.0);
  EXPECT_EQ(s.controller.singular_damping, 0.0);
  EXPECT_DOUBLE_EQ(s.simulation.max_penetration, 0.01);
  EXPECT_DOUBLE_EQ(s.simulation.max_kinetic_energy, 50.0);
  ASSERT_EQ(s.disturbances.size(), 2u);
  EXPECT_EQ(s.disturbances[0].direction, DisturbanceDirection::kNormalAngle);
  EXPECT_DOUBLE_EQ(s.disturbances[0].angle, -30.0);
  EXPECT_EQ(s.disturbances[1].direction, DisturbanceDirection::kNormalAngle);
  EXPECT_DOUBLE_EQ(s.disturbances[1].angle, 450.0);
}

TEST(ValidScenarios, PlantTakesWhatItDoesNotSetFromRobot) {
  // only gravity: every list is robot's
  std::string text = replace_once(kBase, "  masses: [0.12, 0.1]\n  inertias: [0.3, 0.3]\n",
                                  "  gravity: [0, -9.7]\n");
  Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_TRUE(s.plant_given);
  EXPECT_EQ(s.plant.masses, s.robot.masses);
  EXPECT_EQ(s.plant.com, s.robot.com);
  EXPECT_EQ(s.plant.gravity, (std::vector<double>{0.0, -9.7}));
  // shorter links that still hold robot's centres of mass (0.3): the bound is inclusive
  text = replace_once(kBase, "  masses: [0.12, 0.1]\n", "  link_lengths: [0.3, 0.45]\n");
  s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.plant.link_lengths, (std::vector<double>{0.3, 0.45}));
  EXPECT_EQ(s.plant.com, s.robot.com);
  EXPECT_EQ(s.plant.masses, s.robot.masses);
  // a com beyond robot's link but within the plant's
  text = replace_once(kBase, "  masses: [0.12, 0.1]\n",
                      "  link_lengths: [0.6, 0.8]\n  com: [0.3, 0.7]\n");
  s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.plant.com, (std::vector<double>{0.3, 0.7}));
  EXPECT_EQ(s.robot.com, (std::vector<double>{0.3, 0.3}));
}

TEST(ValidScenarios, NewControllerKeysOnEveryType) {
  for (const char* type : {"fuzzy_unidirectional", "fuzzy_rule_set_1"}) {
    const std::string text =
        replace_once(kBase, kImpedanceBlock,
                     std::string("  type: ") + type + "\n  inertia: 1.2\n  fuzzy: {lambda: 4}\n");
    const Scenario s =
        load_scenario_from_string(text, kSource,
                                  {parse_override("controller.normal=measured_force"),
                                   parse_override("controller.singular_damping=0.05")});
    EXPECT_EQ(to_string(s.controller.type), type);
    EXPECT_EQ(s.controller.normal, NormalSource::kMeasuredForce);
    EXPECT_DOUBLE_EQ(s.controller.normal_min_force, 0.5);
    EXPECT_DOUBLE_EQ(s.controller.singular_threshold, 1e-3);
    EXPECT_DOUBLE_EQ(s.controller.singular_damping, 0.05);
    EXPECT_DOUBLE_EQ(s.controller.fuzzy.lambda, 4.0);
  }
}

TEST(ValidScenarios, SensorLimitsAreRelativeToDt) {
  // dt = 1e-3: Nyquist 500 Hz, delays in whole milliseconds
  std::string text = replace_once(kBase, "dt: 1.0e-4", "dt: 1.0e-3");
  text = replace_once(text, "force_cutoff: 0.0", "force_cutoff: 499.9");
  text = replace_once(text, "force_delay: 0.0", "force_delay: 0.007");
  const Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_DOUBLE_EQ(s.sensor.force_cutoff, 499.9);
  EXPECT_DOUBLE_EQ(s.sensor.force_delay, 0.007);
  EXPECT_EQ(error_of(replace_once(text, "force_cutoff: 499.9", "force_cutoff: 500")),
            fmt::format("test.yaml:{}: sensor.force_cutoff: expected a number in [0, 1/(2 "
                        "simulation.dt)) = [0, 500) (Hz), found 500",
                        line_at(text, text.find("force_cutoff:"))));
  EXPECT_NE(error_of(replace_once(text, "force_delay: 0.007", "force_delay: 0.0075"))
                .find("sensor.force_delay: expected 0 or a positive integer multiple of "
                      "simulation.dt = 0.001 (s), found 0.0075"),
            std::string::npos);
  // seeds: 0 and an explicit '+'
  EXPECT_EQ(
      load_scenario_from_string(replace_once(text, "seed: 1", "seed: 0"), kSource).sensor.seed, 0u);
  EXPECT_EQ(
      load_scenario_from_string(replace_once(text, "seed: 1", "seed: +42"), kSource).sensor.seed,
      42u);
}

TEST(ValidScenarios, FlowStyleIntegersAndEmptyDisturbances) {
  const std::string text =
      "name: flow\n"
      "robot: {type: planar_2link, link_lengths: [1, 1], masses: [1, 2], com: [0, 1], "
      "inertias: [0, 0]}\n"
      "surface: {type: line, point: [0, -1], normal: [0, 2], solid: outside}\n"
      "contact: {model: hunt_crossley, stiffness: 100000, exponent: 1.5, damping: 0.2}\n"
      "trajectory: {type: line, start: [1, 0], velocity: [0, 0.1]}\n"
      "force: {desired: 5, max: 10, min: 0}\n"
      "disturbances: []\n"
      "controller: {type: fuzzy_rule_set_1, inertia: 1, fuzzy: {km_small: 30, k_small: 0.5}}\n"
      "initial: {q: [0.1, 0.2]}\n"
      "simulation: {duration: 1, dt: 0.001, integrator: semi_implicit_euler, "
      "control_period: 0.002}\n"
      "output: {sample_period: 0.01}\n";
  const Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.robot.masses, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(s.surface.type, "line");
  EXPECT_EQ(s.surface.normal, (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(s.surface.solid, Solid::kOutside);
  EXPECT_EQ(s.contact.model, ContactModelType::kHuntCrossley);
  EXPECT_DOUBLE_EQ(s.contact.stiffness, 1e5);
  EXPECT_DOUBLE_EQ(s.contact.exponent, 1.5);
  EXPECT_EQ(s.trajectory.type, TrajectoryType::kLine);
  EXPECT_EQ(s.trajectory.velocity, (std::vector<double>{0.0, 0.1}));
  EXPECT_TRUE(s.disturbances.empty());
  EXPECT_EQ(to_string(s.controller.type), "fuzzy_rule_set_1");
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.km_small, 30.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.km_medium, -1.0);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.k_small, 0.5);
  EXPECT_DOUBLE_EQ(s.controller.fuzzy.d_big, 25.0);
  EXPECT_FALSE(s.initial.at_reference);
  EXPECT_EQ(s.initial.q, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(s.initial.dq, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(s.simulation.integrator, IntegratorType::kSemiImplicitEuler);
  EXPECT_DOUBLE_EQ(s.simulation.control_period, 0.002);
  EXPECT_DOUBLE_EQ(s.output.sample_period, 0.01);
  EXPECT_DOUBLE_EQ(s.metrics.from, 0.0);
}

TEST(ValidScenarios, OtherVariants) {
  std::string text = replace_once(kBase, "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
                                  "type: ellipse\n  center: [0.8, -0.4]\n  semi_axes: [0.3, 0.2]\n"
                                  "  angle: 0.5");
  text = replace_once(text, "model: kelvin_voigt\n  stiffness: 1.0e4\n  damping: 0.0",
                      "model: rigid_unilateral\n  restitution: 0.5\n  baumgarte_frequency: 20");
  text = replace_once(text, "direction: outward_normal", "direction: [3, -4]");
  text = replace_once(text, "elbow: positive", "elbow: negative");
  Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.surface.type, "ellipse");
  EXPECT_EQ(s.surface.semi_axes, (std::vector<double>{0.3, 0.2}));
  EXPECT_DOUBLE_EQ(s.surface.angle, 0.5);
  EXPECT_EQ(s.contact.model, ContactModelType::kRigidUnilateral);
  EXPECT_DOUBLE_EQ(s.contact.restitution, 0.5);
  EXPECT_DOUBLE_EQ(s.contact.baumgarte_frequency, 20.0);
  EXPECT_EQ(s.disturbances[0].direction, DisturbanceDirection::kFixed);
  EXPECT_DOUBLE_EQ(s.disturbances[0].vector[0], 0.6);
  EXPECT_DOUBLE_EQ(s.disturbances[0].vector[1], -0.8);
  EXPECT_FALSE(s.initial.elbow_positive);

  text = replace_once(kBase, "model: kelvin_voigt\n  stiffness: 1.0e4\n  damping: 0.0",
                      "model: rigid_bilateral");
  text = replace_once(text,
                      "trajectory:\n  type: circle\n  center: [0.8, -0.4]\n  radius: 0.3\n"
                      "  angular_velocity: 1.0\n  phase: 0.0",
                      "trajectory:\n  type: hold\n  point: [0.8, -0.1]");
  s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.contact.model, ContactModelType::kRigidBilateral);
  EXPECT_DOUBLE_EQ(s.contact.baumgarte_frequency, ContactSpec{}.baumgarte_frequency);
  EXPECT_EQ(s.trajectory.type, TrajectoryType::kHold);
  EXPECT_EQ(s.trajectory.point, (std::vector<double>{0.8, -0.1}));
}

// raster and waypoints load with every key, and the simulator projects the reference onto the
// scenario's surface (the paper's circle: the reference stays on it, 0.3 m from the centre)
TEST(ValidScenarios, RasterAndWaypoints) {
  const std::string circle_block =
      "trajectory:\n  type: circle\n  center: [0.8, -0.4]\n  radius: 0.3\n"
      "  angular_velocity: 1.0\n  phase: 0.0";
  std::string text = replace_once(kBase, circle_block,
                                  "trajectory:\n  type: raster\n  origin: [0.7, -0.12]\n"
                                  "  u: [1, 0]\n  v: [0, 1]\n  length: 0.2\n  width: 0.04\n"
                                  "  lane_spacing: 0.02\n  speed: 0.1\n  ramp_time: 0.5\n"
                                  "  project: true");
  text = replace_once(text, "duration: 10.0", "duration: 1.0");
  Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.trajectory.type, TrajectoryType::kRaster);
  EXPECT_EQ(s.trajectory.origin, (std::vector<double>{0.7, -0.12}));
  EXPECT_EQ(s.trajectory.u, (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(s.trajectory.v, (std::vector<double>{0.0, 1.0}));
  EXPECT_DOUBLE_EQ(s.trajectory.length, 0.2);
  EXPECT_DOUBLE_EQ(s.trajectory.width, 0.04);
  EXPECT_DOUBLE_EQ(s.trajectory.lane_spacing, 0.02);
  EXPECT_DOUBLE_EQ(s.trajectory.speed, 0.1);
  EXPECT_DOUBLE_EQ(s.trajectory.ramp_time, 0.5);
  EXPECT_TRUE(s.trajectory.project);
  EXPECT_EQ(s.trajectory.orientation.mode, OrientationMode::kNormal);
  Simulator sim(s);
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(sim.step(), Status::kOk);
    const VectorX& x = sim.sample().ref.x;
    EXPECT_NEAR(std::hypot(x[0] - 0.8, x[1] + 0.4), 0.3, 1e-12) << "t " << sim.time();
  }

  text = replace_once(kBase, circle_block,
                      "trajectory:\n  type: waypoints\n  points: [[0.8, -0.1], [0.9, -0.15], "
                      "[0.7, -0.12]]\n  times: [0.5, 1.5, 3]");
  s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.trajectory.type, TrajectoryType::kWaypoints);
  EXPECT_EQ(s.trajectory.points.size(), 3u);
  EXPECT_EQ(s.trajectory.points[1], (std::vector<double>{0.9, -0.15}));
  EXPECT_EQ(s.trajectory.time_law, TimeLaw::kQuintic);
  EXPECT_EQ(s.trajectory.times, (std::vector<double>{0.5, 1.5, 3.0}));
  EXPECT_TRUE(s.trajectory.durations.empty());
  EXPECT_FALSE(s.trajectory.project);
  text = replace_once(text, "times: [0.5, 1.5, 3]",
                      "time_law: trapezoidal\n  max_velocity: 0.2\n  max_acceleration: 1.5");
  s = load_scenario_from_string(text, kSource);
  EXPECT_EQ(s.trajectory.time_law, TimeLaw::kTrapezoidal);
  EXPECT_DOUBLE_EQ(s.trajectory.max_velocity, 0.2);
  EXPECT_DOUBLE_EQ(s.trajectory.max_acceleration, 1.5);
  EXPECT_TRUE(s.trajectory.times.empty());
}

TEST(ValidScenarios, MultiplesToleratePeriodRounding) {
  std::string text = replace_once(kBase, "control_period: 0.0", "control_period: 0.0003");
  text = replace_once(text, "sample_period: 1.0e-3", "sample_period: 0.0007");
  const Scenario s = load_scenario_from_string(text, kSource);
  EXPECT_DOUBLE_EQ(s.simulation.control_period, 3e-4);
  EXPECT_DOUBLE_EQ(s.output.sample_period, 7e-4);
}

}  // namespace
}  // namespace fuzzyforce::loader_test
