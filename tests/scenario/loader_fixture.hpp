#pragma once
// shared by the scenario loader tests (loader_*_test.cpp): the base scenario kBase, its
// table of mutations (each must give one error line naming file, line and key), the error
// helpers, a temporary folder, and the checks of the shipped paper scenarios

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/sim/simulator.hpp"

#include "fuzzyforce/scenario/loader.hpp"
#include "support/temp_dir.hpp"

namespace fuzzyforce::loader_test {

namespace fs = std::filesystem;

inline const std::string kSource = "test.yaml";

// block style, one key a line, so the expected lines are easy to compute
inline const std::string kBase = R"(name: test
robot:
  type: planar_2link
  link_lengths: [0.6, 0.6]
  masses: [0.1, 0.1]
  com: [0.3, 0.3]
  inertias: [0.3, 0.3]
  gravity: [0.0, -9.81]
surface:
  type: circle
  center: [0.8, -0.4]
  radius: 0.3
  solid: inside
contact:
  model: kelvin_voigt
  stiffness: 1.0e4
  damping: 0.0
trajectory:
  type: circle
  center: [0.8, -0.4]
  radius: 0.3
  angular_velocity: 1.0
  phase: 0.0
force:
  desired: 10.0
  max: 12.0
  min: 1.0
disturbances:
  - start: 2.0
    duration: 0.06
    magnitude: 2.0
    direction: outward_normal
controller:
  type: impedance
  inertia: 1.2
  damping: 15.0
  stiffness: 60.0
  normal: geometry
  normal_min_force: 0.5
  singular_threshold: 1.0e-3
  singular_damping: 0.02
initial:
  at: reference
  elbow: positive
  velocity: zero
simulation:
  duration: 10.0
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0
  max_penetration: 0.05
  max_kinetic_energy: 1.0e3
output:
  sample_period: 1.0e-3
metrics:
  from: 0.5
plant:
  masses: [0.12, 0.1]
  inertias: [0.3, 0.3]
sensor:
  force_noise: 0.0
  force_bias: [0.0, 0.0]
  force_cutoff: 0.0
  force_delay: 0.0
  position_noise: 0.0
  velocity_noise: 0.0
  seed: 1
actuators:
  torque_limits: [20.0, 20.0]
)";

// the line just past kBase, where text appended to it starts
inline const int kAfterBase = 1 + static_cast<int>(std::count(kBase.begin(), kBase.end(), '\n'));

// the controller block replaced by a fuzzy one whose `fuzzy:` map starts on the edit line + 3
inline const char* const kImpedanceBlock =
    "  type: impedance\n  inertia: 1.2\n  damping: 15.0\n  stiffness: 60.0\n";
#define FF_FUZZY(type, body) "  type: " type "\n  inertia: 1.2\n  fuzzy:\n" body
// a raster trajectory section (type on the edit line + 1, origin + 2, ..., ramp_time + 9) and a
// waypoints section (points + 2, time_law + 3, the timing keys from + 4)
#define FF_RASTER(origin, u, v, length, width, spacing, speed, ramp)                             \
  "trajectory:\n  type: raster\n  origin: " origin "\n  u: " u "\n  v: " v "\n  length: " length \
  "\n  width: " width "\n  lane_spacing: " spacing "\n  speed: " speed "\n  ramp_time: " ramp "\n"
#define FF_WAYPOINTS(points, law, timing) \
  "trajectory:\n  type: waypoints\n  points: " points "\n  time_law: " law "\n" timing

inline std::string error_of(const std::string& text, const std::vector<Override>& overrides = {},
                     const std::string& source = kSource) {
  try {
    load_scenario_from_string(text, source, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception type) ") + e.what();
  }
  return "(no error)";
}

inline std::string file_error_of(const std::string& path, const std::vector<Override>& overrides = {}) {
  try {
    load_scenario(path, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception type) ") + e.what();
  }
  return "(no error)";
}

inline int line_at(const std::string& text, std::size_t pos) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

inline bool one_line(const std::string& s) { return s.find('\n') == std::string::npos && !s.empty(); }

inline std::string replace_once(std::string text, const std::string& find, const std::string& with) {
  const std::size_t pos = text.find(find);
  EXPECT_NE(pos, std::string::npos) << find;
  if (pos != std::string::npos) text.replace(pos, find.size(), with);
  return text;
}

// a temporary directory removed at the end of the test
using fuzzyforce::testing::TempDir;

// ---- table of mutations of kBase -------------------------------------------------------------

inline constexpr int kSection = -1;  // line of the first key of the edited section (a missing key)
inline constexpr int kRoot = -2;     // line 1 (a missing top-level key)

struct Mutation {
  const char* name;
  const char* section;  // top-level key whose block is edited, "" for the whole text
  const char* find;     // replaced text (first occurrence in the section); "*": whole section
  const char* replace;
  const char* path;     // key path the message must name
  const char* message;  // text that must follow "path: "
  int line = 0;         // >= 0: offset from the edit's line; kSection; kRoot
};

struct Applied {
  std::string text;
  int line = 0;
};

inline Applied apply(const Mutation& m) {
  Applied out{kBase, 0};
  std::size_t section = 0;
  if (*m.section != '\0') {
    section = out.text.find("\n" + std::string(m.section) + ":");
    EXPECT_NE(section, std::string::npos) << m.section;
    section += 1;
  }
  std::size_t pos = 0;
  std::size_t length = 0;
  if (std::string(m.find) == "*") {
    pos = section;
    std::size_t end = out.text.find('\n', section);
    while (end + 1 < out.text.size() && out.text[end + 1] == ' ')
      end = out.text.find('\n', end + 1);
    length = end + 1 - pos;
  } else {
    pos = out.text.find(m.find, section);
    EXPECT_NE(pos, std::string::npos) << m.find;
    length = std::string(m.find).size();
  }
  out.text.replace(pos, length, m.replace);
  if (m.line == kRoot) {
    out.line = 1;
  } else if (m.line == kSection) {
    out.line = line_at(out.text, section) + 1;
  } else {
    out.line = line_at(out.text, pos) + m.line;
  }
  return out;
}

class MutationTest : public ::testing::TestWithParam<Mutation> {};

// the parts of the mutation table, in the order the table is run (loader_mutations_test.cpp)
std::vector<Mutation> motion_mutations();   // trajectory, force, disturbances
std::vector<Mutation> control_mutations();  // controller, initial, simulation, output, metrics, sensor, actuators

inline std::string scenario_path(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/scenarios/" + name;
}

// the shipped files set none of the sensor, actuator, plant or fault keys
inline void expect_new_keys_default(const Scenario& s) {
  const SensorSpec sensor;
  EXPECT_FALSE(s.sensor.active());
  EXPECT_EQ(s.sensor.seed, sensor.seed);
  EXPECT_TRUE(s.actuators.torque_limits.empty());
  EXPECT_FALSE(s.plant_given);
  EXPECT_EQ(s.plant.link_lengths, s.robot.link_lengths);
  EXPECT_EQ(s.plant.masses, s.robot.masses);
  EXPECT_EQ(s.plant.com, s.robot.com);
  EXPECT_EQ(s.plant.inertias, s.robot.inertias);
  EXPECT_EQ(s.plant.gravity, s.robot.gravity);
  const ControllerSpec controller;
  EXPECT_EQ(s.controller.normal, NormalSource::kGeometry);
  EXPECT_EQ(s.controller.normal_min_force, controller.normal_min_force);
  EXPECT_EQ(s.controller.singular_threshold, controller.singular_threshold);
  EXPECT_EQ(s.controller.singular_damping, controller.singular_damping);
  const SimulationSpec simulation;
  EXPECT_EQ(s.simulation.max_penetration, simulation.max_penetration);
  EXPECT_EQ(s.simulation.max_kinetic_energy, simulation.max_kinetic_energy);
  for (const DisturbanceSpec& d : s.disturbances) EXPECT_EQ(d.angle, 0.0);
}

inline void expect_paper_common(const Scenario& s) {
  if (s.robot.type == "urdf") {
    // the paper's arm read from its URDF (robots/planar_2link.urdf, checked against Planar2Link
    // in serial_chain_test.cpp), in the plane, with the paper's gravity
    EXPECT_EQ(fs::path(s.robot.file).filename().string(), "planar_2link.urdf");
    EXPECT_EQ(s.robot.task, TaskKind::kPlanar);
    EXPECT_EQ(s.robot.gravity, (std::vector<double>{0.0, -9.81, 0.0}));
  } else {
    EXPECT_EQ(s.robot.type, "planar_2link");
    EXPECT_EQ(s.robot.link_lengths, (std::vector<double>{0.6, 0.6}));
    EXPECT_EQ(s.robot.masses, (std::vector<double>{0.1, 0.1}));
    EXPECT_EQ(s.robot.com, (std::vector<double>{0.3, 0.3}));
    EXPECT_EQ(s.robot.inertias, (std::vector<double>{0.3, 0.3}));
    EXPECT_EQ(s.robot.gravity, (std::vector<double>{0.0, -9.81}));
  }
  EXPECT_EQ(s.surface.type, "circle");
  EXPECT_EQ(s.surface.center, (std::vector<double>{0.8, -0.4}));
  EXPECT_DOUBLE_EQ(s.surface.radius, 0.3);
  EXPECT_EQ(s.surface.solid, Solid::kInside);
  EXPECT_EQ(s.contact.model, ContactModelType::kKelvinVoigt);
  EXPECT_DOUBLE_EQ(s.contact.stiffness, 1.0e4);
  EXPECT_DOUBLE_EQ(s.contact.damping, 0.0);
  EXPECT_EQ(s.trajectory.type, TrajectoryType::kCircle);
  EXPECT_EQ(s.trajectory.center, (std::vector<double>{0.8, -0.4}));
  EXPECT_DOUBLE_EQ(s.trajectory.radius, 0.3);
  EXPECT_DOUBLE_EQ(s.trajectory.angular_velocity, 1.0);
  EXPECT_DOUBLE_EQ(s.trajectory.phase, 0.0);
  EXPECT_DOUBLE_EQ(s.force.desired, 10.0);
  EXPECT_DOUBLE_EQ(s.force.max, 12.0);
  EXPECT_DOUBLE_EQ(s.force.min, 1.0);
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_DOUBLE_EQ(s.disturbances[0].start, 2.0);
  EXPECT_DOUBLE_EQ(s.disturbances[0].duration, 0.06);
  EXPECT_DOUBLE_EQ(s.disturbances[0].magnitude, 2.0);
  EXPECT_EQ(s.disturbances[0].direction, DisturbanceDirection::kOutwardNormal);
  EXPECT_DOUBLE_EQ(s.controller.inertia, 1.2);
  EXPECT_TRUE(s.initial.at_reference);
  EXPECT_TRUE(s.initial.elbow_positive);
  EXPECT_TRUE(s.initial.q.empty());
  EXPECT_DOUBLE_EQ(s.simulation.duration, 10.0);
  EXPECT_DOUBLE_EQ(s.simulation.dt, 1.0e-4);
  EXPECT_EQ(s.simulation.integrator, IntegratorType::kRk4);
  EXPECT_DOUBLE_EQ(s.simulation.control_period, 0.0);
  EXPECT_DOUBLE_EQ(s.output.sample_period, 1.0e-3);
  EXPECT_DOUBLE_EQ(s.metrics.from, 0.5);
}

}  // namespace fuzzyforce::loader_test
