// scenario loader: shipped scenarios, every key's failure modes, file-level errors, overrides
#include "fuzzyforce/scenario/loader.hpp"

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

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

const std::string kSource = "test.yaml";

// block style, one key a line, so the expected lines are easy to compute
const std::string kBase = R"(name: test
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
const int kAfterBase = 1 + static_cast<int>(std::count(kBase.begin(), kBase.end(), '\n'));

// the controller block replaced by a fuzzy one whose `fuzzy:` map starts on the edit line + 3
const char* const kImpedanceBlock =
    "  type: impedance\n  inertia: 1.2\n  damping: 15.0\n  stiffness: 60.0\n";
#define FF_FUZZY(type, body) "  type: " type "\n  inertia: 1.2\n  fuzzy:\n" body
// a raster trajectory section (type on the edit line + 1, origin + 2, ..., ramp_time + 9) and a
// waypoints section (points + 2, time_law + 3, the timing keys from + 4)
#define FF_RASTER(origin, u, v, length, width, spacing, speed, ramp)                             \
  "trajectory:\n  type: raster\n  origin: " origin "\n  u: " u "\n  v: " v "\n  length: " length \
  "\n  width: " width "\n  lane_spacing: " spacing "\n  speed: " speed "\n  ramp_time: " ramp "\n"
#define FF_WAYPOINTS(points, law, timing) \
  "trajectory:\n  type: waypoints\n  points: " points "\n  time_law: " law "\n" timing

std::string error_of(const std::string& text, const std::vector<Override>& overrides = {},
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

std::string file_error_of(const std::string& path, const std::vector<Override>& overrides = {}) {
  try {
    load_scenario(path, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception type) ") + e.what();
  }
  return "(no error)";
}

int line_at(const std::string& text, std::size_t pos) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

bool one_line(const std::string& s) { return s.find('\n') == std::string::npos && !s.empty(); }

std::string replace_once(std::string text, const std::string& find, const std::string& with) {
  const std::size_t pos = text.find(find);
  EXPECT_NE(pos, std::string::npos) << find;
  if (pos != std::string::npos) text.replace(pos, find.size(), with);
  return text;
}

// a temporary directory removed at the end of the test
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("ff_scenario_test_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path p = path_ / name;
    std::ofstream out(p, std::ios::binary);
    out << content;
    return p.string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ---- table of mutations of kBase -------------------------------------------------------------

constexpr int kSection = -1;  // line of the first key of the edited section (a missing key)
constexpr int kRoot = -2;     // line 1 (a missing top-level key)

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

Applied apply(const Mutation& m) {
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

const Mutation kMutations[] = {
    // top level
    {"name_missing", "", "name: test\n", "", "name", "expected a scenario name", kRoot},
    {"name_list", "", "name: test", "name: [a]", "name", "found a list of 1 item"},
    {"name_empty", "", "name: test", "name: ''", "name", "found the string ''"},
    {"name_misspelt", "", "name: test", "nme: test", "nme",
     "unknown key, expected one of name, robot, plant, surface, contact, trajectory, force, "
     "disturbances, controller, sensor, actuators, initial, simulation, output, metrics (did you "
     "mean 'name'?)"},
    {"top_unknown", "", "name: test", "name: test\ncolour: red", "colour",
     "unknown key, expected one of name, robot", 1},
    // robot
    {"robot_missing", "robot", "*", "", "robot", "expected a map with type, link_lengths", kRoot},
    {"robot_scalar", "robot", "*", "robot: 5\n", "robot", "expected a map", 0},
    {"robot_misspelt", "robot", "robot:", "robt:", "robt", "unknown key, expected one of name"},
    {"robot_type_missing", "robot", "  type: planar_2link\n", "", "robot.type",
     "expected one of planar_2link, urdf, found nothing (missing key)", kSection},
    {"robot_type_bad", "robot", "type: planar_2link", "type: planar_3link", "robot.type",
     "expected one of planar_2link, urdf, found 'planar_3link' (did you mean 'planar_2link'?)"},
    {"robot_type_misspelt", "robot", "  type:", "  typ:", "robot.typ",
     "unknown key, expected one of type, link_lengths, masses, com, inertias, gravity (did you "
     "mean 'type'?)"},
    {"links_missing", "robot", "  link_lengths: [0.6, 0.6]\n", "", "robot.link_lengths",
     "expected a list of 2 numbers > 0 (m), found nothing (missing key)", kSection},
    {"links_scalar", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: 0.6", "robot.link_lengths",
     "expected a list of 2 numbers > 0 (m), found 0.6"},
    {"links_map", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: {a: 1}", "robot.link_lengths",
     "found a map"},
    {"links_short", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: [0.6]",
     "robot.link_lengths", "expected a list of 2 numbers > 0 (m), found a list of 1 item"},
    {"links_long", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: [0.6, 0.6, 0.6]",
     "robot.link_lengths", "found a list of 3 items"},
    {"links_negative", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: [0.6, -0.6]",
     "robot.link_lengths[1]", "expected a number > 0 (m), found -0.6"},
    {"links_zero", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: [0, 0.6]",
     "robot.link_lengths[0]", "expected a number > 0 (m), found 0"},
    {"links_nan", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: [.nan, 0.6]",
     "robot.link_lengths[0]", "expected a finite number > 0 (m), found .nan"},
    {"links_string", "robot", "link_lengths: [0.6, 0.6]", "link_lengths: [0.6, long]",
     "robot.link_lengths[1]", "expected a number > 0 (m), found 'long'"},
    {"links_misspelt", "robot", "link_lengths:", "link_length:", "robot.link_length",
     "(did you mean 'link_lengths'?)"},
    {"masses_missing", "robot", "  masses: [0.1, 0.1]\n", "", "robot.masses",
     "expected a list of 2 numbers > 0 (kg), found nothing (missing key)", kSection},
    {"masses_zero", "robot", "masses: [0.1, 0.1]", "masses: [0.1, 0]", "robot.masses[1]",
     "expected a number > 0 (kg), found 0"},
    {"masses_inf", "robot", "masses: [0.1, 0.1]", "masses: [.inf, 0.1]", "robot.masses[0]",
     "expected a finite number > 0 (kg), found .inf"},
    {"masses_huge", "robot", "masses: [0.1, 0.1]", "masses: [1e999, 0.1]", "robot.masses[0]",
     "expected a finite number > 0 (kg), found 1e999"},
    {"masses_string", "robot", "masses: [0.1, 0.1]", "masses: heavy", "robot.masses",
     "expected a list of 2 numbers > 0 (kg), found 'heavy'"},
    {"masses_quoted", "robot", "masses: [0.1, 0.1]", "masses: [0.1, \"0.1\"]", "robot.masses[1]",
     "expected a number > 0 (kg), found the string '0.1'"},
    {"masses_misspelt", "robot", "masses:", "mases:", "robot.mases", "(did you mean 'masses'?)"},
    {"com_missing", "robot", "  com: [0.3, 0.3]\n", "", "robot.com",
     "expected a list of 2 numbers >= 0 (m), found nothing (missing key)", kSection},
    {"com_beyond_link", "robot", "com: [0.3, 0.3]", "com: [0.3, 0.7]", "robot.com[1]",
     "expected a number in [0, robot.link_lengths[1]] = [0, 0.6] (m), found 0.7"},
    {"com_negative", "robot", "com: [0.3, 0.3]", "com: [-0.1, 0.3]", "robot.com[0]",
     "expected a number >= 0 (m), found -0.1"},
    {"com_nan", "robot", "com: [0.3, 0.3]", "com: [0.3, .NaN]", "robot.com[1]",
     "expected a finite number >= 0 (m), found .NaN"},
    {"com_map", "robot", "com: [0.3, 0.3]", "com: {x: 0.3}", "robot.com", "found a map"},
    {"com_misspelt", "robot", "com:", "comm:", "robot.comm", "(did you mean 'com'?)"},
    {"inertias_missing", "robot", "  inertias: [0.3, 0.3]\n", "", "robot.inertias",
     "expected a list of 2 numbers >= 0 (kg m^2), found nothing (missing key)", kSection},
    {"inertias_negative", "robot", "inertias: [0.3, 0.3]", "inertias: [-1, 0.3]",
     "robot.inertias[0]", "expected a number >= 0 (kg m^2), found -1"},
    {"inertias_inf", "robot", "inertias: [0.3, 0.3]", "inertias: [0.3, -.inf]", "robot.inertias[1]",
     "expected a finite number >= 0 (kg m^2), found -.inf"},
    {"inertias_map", "robot", "inertias: [0.3, 0.3]", "inertias: {a: 1}", "robot.inertias",
     "found a map"},
    {"inertias_misspelt", "robot", "inertias:", "inertia:", "robot.inertia",
     "(did you mean 'inertias'?)"},
    {"gravity_inf", "robot", "gravity: [0.0, -9.81]", "gravity: [0.0, .inf]", "robot.gravity[1]",
     "expected a finite number (m/s^2), found .inf"},
    {"gravity_string", "robot", "gravity: [0.0, -9.81]", "gravity: down", "robot.gravity",
     "expected a list of 2 numbers (m/s^2), found 'down'"},
    {"gravity_long", "robot", "gravity: [0.0, -9.81]", "gravity: [0, -9.81, 0]", "robot.gravity",
     "found a list of 3 items"},
    {"gravity_misspelt", "robot", "gravity:", "gravty:", "robot.gravty",
     "(did you mean 'gravity'?)"},
    // plant: any subset of robot's keys, the rest taken from robot
    {"plant_scalar", "plant", "*", "plant: 5\n", "plant",
     "expected a map with any of link_lengths, masses, com, inertias, gravity, found 5"},
    {"plant_null", "plant", "*", "plant:\n", "plant", "found nothing (null)"},
    {"plant_list", "plant", "*", "plant: [0.1, 0.1]\n", "plant", "found a list of 2 items"},
    {"plant_empty", "plant", "*", "plant: {}\n", "plant",
     "expected at least one of link_lengths, masses, com, inertias, gravity (the robot keys to "
     "change), found an empty map"},
    {"plant_misspelt", "plant", "plant:", "plnat:", "plnat", "(did you mean 'plant'?)"},
    {"plant_type", "plant", "  masses:", "  type: planar_2link\n  masses:", "plant.type",
     "unknown key, expected one of link_lengths, masses, com, inertias, gravity (the plant always "
     "has robot.type)"},
    {"plant_unknown_key", "plant", "  masses:", "  mass: [1, 1]\n  masses:", "plant.mass",
     "unknown key, expected one of link_lengths, masses, com, inertias, gravity (did you mean "
     "'masses'?)"},
    {"plant_masses_zero", "plant", "masses: [0.12, 0.1]", "masses: [0.12, 0]", "plant.masses[1]",
     "expected a number > 0 (kg), found 0"},
    {"plant_masses_nan", "plant", "masses: [0.12, 0.1]", "masses: [.nan, 0.1]", "plant.masses[0]",
     "expected a finite number > 0 (kg), found .nan"},
    {"plant_masses_string", "plant", "masses: [0.12, 0.1]", "masses: heavy", "plant.masses",
     "expected a list of 2 numbers > 0 (kg), found 'heavy'"},
    {"plant_masses_short", "plant", "masses: [0.12, 0.1]", "masses: [0.12]", "plant.masses",
     "expected a list of 2 numbers > 0 (kg), found a list of 1 item"},
    {"plant_masses_null", "plant", "masses: [0.12, 0.1]", "masses:", "plant.masses",
     "expected a list of 2 numbers > 0 (kg), found nothing (null)"},
    {"plant_masses_misspelt", "plant", "masses:", "masess:", "plant.masess",
     "(did you mean 'masses'?)"},
    {"plant_links_zero", "plant", "  masses:", "  link_lengths: [0.6, 0]\n  masses:",
     "plant.link_lengths[1]", "expected a number > 0 (m), found 0"},
    {"plant_links_inf", "plant", "  masses:", "  link_lengths: [.inf, 0.6]\n  masses:",
     "plant.link_lengths[0]", "expected a finite number > 0 (m), found .inf"},
    {"plant_links_long", "plant", "  masses:", "  link_lengths: [0.6, 0.6, 0.6]\n  masses:",
     "plant.link_lengths", "expected a list of 2 numbers > 0 (m), found a list of 3 items"},
    {"plant_links_below_robot_com", "plant",
     "  masses:", "  link_lengths: [0.6, 0.2]\n  masses:", "plant.link_lengths[1]",
     "expected a number >= robot.com[1] = 0.3 (m), the centre of mass plant takes from robot (or "
     "set plant.com too), found 0.2"},
    {"plant_com_beyond_robot_link", "plant", "  masses:", "  com: [0.3, 0.7]\n  masses:",
     "plant.com[1]", "expected a number in [0, robot.link_lengths[1]] = [0, 0.6] (m), found 0.7"},
    {"plant_com_beyond_plant_link", "plant",
     "  masses:", "  link_lengths: [0.6, 0.5]\n  com: [0.3, 0.55]\n  masses:", "plant.com[1]",
     "expected a number in [0, plant.link_lengths[1]] = [0, 0.5] (m), found 0.55", 1},
    {"plant_com_negative", "plant", "  masses:", "  com: [-0.1, 0.3]\n  masses:", "plant.com[0]",
     "expected a number >= 0 (m), found -0.1"},
    {"plant_com_string", "plant", "  masses:", "  com: middle\n  masses:", "plant.com",
     "expected a list of 2 numbers >= 0 (m), found 'middle'"},
    {"plant_inertias_negative", "plant", "inertias: [0.3, 0.3]", "inertias: [0.3, -1]",
     "plant.inertias[1]", "expected a number >= 0 (kg m^2), found -1"},
    {"plant_inertias_nan", "plant", "inertias: [0.3, 0.3]", "inertias: [.nan, 0.3]",
     "plant.inertias[0]", "expected a finite number >= 0 (kg m^2), found .nan"},
    {"plant_inertias_map", "plant", "inertias: [0.3, 0.3]", "inertias: {a: 1}", "plant.inertias",
     "found a map"},
    {"plant_inertias_misspelt", "plant", "inertias:", "inertia:", "plant.inertia",
     "(did you mean 'inertias'?)"},
    {"plant_gravity_inf", "plant", "  masses:", "  gravity: [0.0, -.inf]\n  masses:",
     "plant.gravity[1]", "expected a finite number (m/s^2), found -.inf"},
    {"plant_gravity_string", "plant", "  masses:", "  gravity: down\n  masses:", "plant.gravity",
     "expected a list of 2 numbers (m/s^2), found 'down'"},
    {"plant_gravity_misspelt", "plant",
     "  masses:", "  gravty: [0, -9.81]\n  masses:", "plant.gravty", "(did you mean 'gravity'?)"},
    // surface
    {"surface_missing", "surface", "*", "", "surface", "found nothing (missing key)", kRoot},
    {"surface_list", "surface", "*", "surface: [circle]\n", "surface", "found a list of 1 item"},
    {"surface_type_missing", "surface", "  type: circle\n", "", "surface.type",
     "expected one of circle, line, ellipse, plane, sphere, cylinder, heightfield, mesh, found "
     "nothing (missing key)",
     kSection},
    {"surface_type_bad", "surface", "type: circle", "type: square", "surface.type",
     "expected one of circle, line, ellipse, plane, sphere, cylinder, heightfield, mesh, found "
     "'square'"},
    {"surface_type_typo", "surface", "type: circle", "type: cirle", "surface.type",
     "found 'cirle' (did you mean 'circle'?)"},
    {"surface_type_key_typo", "surface", "  type: circle", "  tpye: circle", "surface.tpye",
     "unknown key, expected one of type, center, radius, solid, point, normal, semi_axes, angle, "
     "axis, file, origin, spacing, scale, crease_angle (did you mean 'type'?)"},
    {"surface_center_missing", "surface", "  center: [0.8, -0.4]\n", "", "surface.center",
     "expected a list of 2 numbers (m), found nothing (missing key)", kSection},
    {"surface_center_scalar", "surface", "center: [0.8, -0.4]", "center: 0.8", "surface.center",
     "found 0.8"},
    {"surface_center_nan", "surface", "center: [0.8, -0.4]", "center: [0.8, .nan]",
     "surface.center[1]", "expected a finite number (m), found .nan"},
    {"surface_radius_missing", "surface", "  radius: 0.3\n", "", "surface.radius",
     "expected a number > 0 (m), found nothing (missing key)", kSection},
    {"surface_radius_null", "surface", "radius: 0.3", "radius:", "surface.radius",
     "expected a number > 0 (m), found nothing (null)"},
    {"surface_radius_zero", "surface", "radius: 0.3", "radius: 0", "surface.radius",
     "expected a number > 0 (m), found 0"},
    {"surface_radius_negative", "surface", "radius: 0.3", "radius: -0.3", "surface.radius",
     "found -0.3"},
    {"surface_radius_inf", "surface", "radius: 0.3", "radius: .inf", "surface.radius",
     "expected a finite number > 0 (m), found .inf"},
    {"surface_radius_string", "surface", "radius: 0.3", "radius: big", "surface.radius",
     "expected a number > 0 (m), found 'big'"},
    {"surface_radius_misspelt", "surface", "radius:", "raduis:", "surface.raduis",
     "unknown key, expected one of type, center, radius, solid (did you mean 'radius'?)"},
    {"surface_solid_missing", "surface", "  solid: inside\n", "", "surface.solid",
     "expected one of inside, outside, found nothing (missing key)", kSection},
    {"surface_solid_bad", "surface", "solid: inside", "solid: both", "surface.solid",
     "expected one of inside, outside, found 'both'"},
    {"surface_solid_list", "surface", "solid: inside", "solid: [inside]", "surface.solid",
     "found a list of 1 item"},
    {"surface_solid_misspelt", "surface", "solid:", "solide:", "surface.solide",
     "(did you mean 'solid'?)"},
    {"line_with_radius", "surface", "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
     "type: line\n  point: [0.8, -0.1]\n  normal: [0, 1]\n  radius: 0.3", "surface.radius",
     "unknown key, expected one of type, point, normal, solid ('radius' applies to type circle, "
     "sphere, cylinder, not line)",
     3},
    {"line_normal_zero", "surface", "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
     "type: line\n  point: [0.8, -0.1]\n  normal: [0, 0.0]", "surface.normal",
     "expected a nonzero vector [x, y], found [0, 0]", 2},
    {"line_normal_missing", "surface", "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
     "type: line\n  point: [0.8, -0.1]", "surface.normal", "found nothing (missing key)", 0},
    {"line_point_nan", "surface", "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
     "type: line\n  point: [.nan, -0.1]\n  normal: [0, 1]", "surface.point[0]",
     "expected a finite number (m), found .nan", 1},
    {"ellipse_axis_zero", "surface", "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
     "type: ellipse\n  center: [0.8, -0.4]\n  semi_axes: [0.3, 0]\n  angle: 0",
     "surface.semi_axes[1]", "expected a number > 0 (m), found 0", 2},
    {"ellipse_angle_missing", "surface", "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
     "type: ellipse\n  center: [0.8, -0.4]\n  semi_axes: [0.3, 0.2]", "surface.angle",
     "expected a number (rad), found nothing (missing key)", 0},
    {"ellipse_angle_string", "surface", "type: circle\n  center: [0.8, -0.4]\n  radius: 0.3",
     "type: ellipse\n  center: [0.8, -0.4]\n  semi_axes: [0.3, 0.2]\n  angle: steep",
     "surface.angle", "expected a number (rad), found 'steep'", 3},
    // contact
    {"contact_missing", "contact", "*", "", "contact", "found nothing (missing key)", kRoot},
    {"contact_model_missing", "contact", "  model: kelvin_voigt\n", "", "contact.model",
     "expected one of kelvin_voigt, hunt_crossley, rigid_bilateral, rigid_unilateral, found "
     "nothing (missing key)",
     kSection},
    {"contact_model_bad", "contact", "model: kelvin_voigt", "model: spring", "contact.model",
     "found 'spring'"},
    {"contact_model_typo", "contact", "model: kelvin_voigt", "model: kelvin_vogt", "contact.model",
     "(did you mean 'kelvin_voigt'?)"},
    {"stiffness_missing", "contact", "  stiffness: 1.0e4\n", "", "contact.stiffness",
     "expected a number > 0 (N/m), found nothing (missing key)", kSection},
    {"stiffness_zero", "contact", "stiffness: 1.0e4", "stiffness: 0", "contact.stiffness",
     "expected a number > 0 (N/m), found 0"},
    {"stiffness_negative", "contact", "stiffness: 1.0e4", "stiffness: -1e4", "contact.stiffness",
     "found -1e4"},
    {"stiffness_nan", "contact", "stiffness: 1.0e4", "stiffness: .nan", "contact.stiffness",
     "expected a finite number > 0 (N/m), found .nan"},
    {"stiffness_string", "contact", "stiffness: 1.0e4", "stiffness: stiff", "contact.stiffness",
     "found 'stiff'"},
    {"stiffness_misspelt", "contact", "stiffness:", "stifness:", "contact.stifness",
     "unknown key, expected one of model, stiffness, damping, friction (did you mean 'stiffness'?)"},
    {"contact_damping_negative", "contact", "damping: 0.0", "damping: -1", "contact.damping",
     "expected a number >= 0 (N s/m), found -1"},
    {"contact_damping_inf", "contact", "damping: 0.0", "damping: .inf", "contact.damping",
     "expected a finite number >= 0 (N s/m), found .inf"},
    {"contact_damping_list", "contact", "damping: 0.0", "damping: [0]", "contact.damping",
     "found a list of 1 item"},
    {"contact_damping_misspelt", "contact", "damping:", "dampin:", "contact.dampin",
     "(did you mean 'damping'?)"},
    {"bilateral_stiffness", "contact", "model: kelvin_voigt", "model: rigid_bilateral",
     "contact.stiffness",
     "unknown key, expected one of model, baumgarte_frequency, friction ('stiffness' applies to model "
     "kelvin_voigt, hunt_crossley, not rigid_bilateral)",
     1},
    {"unilateral_restitution", "contact", "model: kelvin_voigt\n  stiffness: 1.0e4\n  damping: 0.0",
     "model: rigid_unilateral\n  restitution: 1.5", "contact.restitution",
     "expected a number in [0, 1], found 1.5", 1},
    {"unilateral_restitution_nan", "contact",
     "model: kelvin_voigt\n  stiffness: 1.0e4\n  damping: 0.0",
     "model: rigid_unilateral\n  restitution: .nan", "contact.restitution",
     "expected a finite number in [0, 1], found .nan", 1},
    {"baumgarte_zero", "contact", "model: kelvin_voigt\n  stiffness: 1.0e4\n  damping: 0.0",
     "model: rigid_unilateral\n  baumgarte_frequency: 0", "contact.baumgarte_frequency",
     "expected a number > 0 (rad/s), found 0", 1},
    {"baumgarte_misspelt", "contact", "model: kelvin_voigt\n  stiffness: 1.0e4\n  damping: 0.0",
     "model: rigid_bilateral\n  baumgarte_frequncy: 50", "contact.baumgarte_frequncy",
     "(did you mean 'baumgarte_frequency'?)", 1},
    {"hunt_crossley_exponent", "contact", "damping: 0.0", "damping: 0.0\n  exponent: 0.5",
     "contact.exponent",
     "unknown key, expected one of model, stiffness, damping, friction ('exponent' "
     "applies to model hunt_crossley, not kelvin_voigt)",
     1},
    {"hunt_crossley_exponent_low", "contact", "model: kelvin_voigt",
     "model: hunt_crossley\n  exponent: 0.5", "contact.exponent",
     "expected a number >= 1, found 0.5", 1},
    // trajectory
    {"trajectory_missing", "trajectory", "*", "", "trajectory", "found nothing (missing key)",
     kRoot},
    {"trajectory_type_missing", "trajectory", "  type: circle\n", "", "trajectory.type",
     "expected one of circle, line, hold, raster, waypoints, found nothing (missing key)",
     kSection},
    {"trajectory_type_bad", "trajectory", "type: circle", "type: spiral", "trajectory.type",
     "expected one of circle, line, hold, raster, waypoints, found 'spiral'"},
    {"trajectory_center_missing", "trajectory", "  center: [0.8, -0.4]\n", "", "trajectory.center",
     "found nothing (missing key)", kSection},
    {"trajectory_center_string", "trajectory", "center: [0.8, -0.4]", "center: origin",
     "trajectory.center", "expected a list of 2 numbers (m), found 'origin'"},
    {"trajectory_radius_zero", "trajectory", "radius: 0.3", "radius: 0.0", "trajectory.radius",
     "expected a number > 0 (m), found 0.0"},
    {"trajectory_radius_nan", "trajectory", "radius: 0.3", "radius: .nan", "trajectory.radius",
     "expected a finite number > 0 (m), found .nan"},
    {"trajectory_radius_missing", "trajectory", "  radius: 0.3\n", "", "trajectory.radius",
     "found nothing (missing key)", kSection},
    {"omega_missing", "trajectory", "  angular_velocity: 1.0\n", "", "trajectory.angular_velocity",
     "expected a number (rad/s), found nothing (missing key)", kSection},
    {"omega_string", "trajectory", "angular_velocity: 1.0", "angular_velocity: fast",
     "trajectory.angular_velocity", "found 'fast'"},
    {"omega_inf", "trajectory", "angular_velocity: 1.0", "angular_velocity: .inf",
     "trajectory.angular_velocity", "expected a finite number (rad/s), found .inf"},
    {"omega_misspelt", "trajectory", "angular_velocity:", "angular_velocty:",
     "trajectory.angular_velocty", "(did you mean 'angular_velocity'?)"},
    {"phase_nan", "trajectory", "phase: 0.0", "phase: .nan", "trajectory.phase",
     "expected a finite number (rad), found .nan"},
    {"phase_map", "trajectory", "phase: 0.0", "phase: {}", "trajectory.phase",
     "found an empty map"},
    {"phase_misspelt", "trajectory", "phase:", "phse:", "trajectory.phse",
     "(did you mean 'phase'?)"},
    {"line_trajectory_radius", "trajectory", "type: circle\n  center: [0.8, -0.4]",
     "type: line\n  start: [0.5, 0]\n  velocity: [0, 0.1]\n  center: [0.8, -0.4]",
     "trajectory.center",
     "unknown key, expected one of type, start, velocity, project, orientation ('center' applies "
     "to type circle, not line)",
     3},
    {"hold_point_short", "trajectory", "*", "trajectory:\n  type: hold\n  point: [1]\n",
     "trajectory.point", "expected a list of 2 numbers (m), found a list of 1 item", 2},
    // trajectory: the keys of every type (the surface is planar here, so are the vectors)
    {"circle_normal_planar", "trajectory", "phase: 0.0", "phase: 0.0\n  normal: [0, 0, 1]",
     "trajectory.normal",
     "expected no normal with a 2-D surface (a planar circle lies in the task's plane), found a "
     "list of 3 items",
     1},
    {"project_not_bool", "trajectory", "phase: 0.0", "phase: 0.0\n  project: yes",
     "trajectory.project", "expected one of true, false, found 'yes'", 1},
    {"project_misspelt", "trajectory", "phase: 0.0", "phase: 0.0\n  projet: true",
     "trajectory.projet", "(did you mean 'project'?)", 1},
    {"orientation_planar_robot", "trajectory", "phase: 0.0",
     "phase: 0.0\n  orientation: {mode: fixed, rpy: [0, 0, 0]}", "trajectory.orientation",
     "expected orientation only with robot.task: pose (no other task holds the tool's "
     "orientation), found it with robot.type: planar_2link",
     1},
    {"raster_origin_short", "trajectory", "*",
     FF_RASTER("[0.6]", "[0, 1]", "[-1, 0]", "0.2", "0.04", "0.02", "0.1", "0.5"),
     "trajectory.origin", "expected a list of 2 numbers (m), found a list of 1 item", 2},
    {"raster_u_zero", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 0]", "[-1, 0]", "0.2", "0.04", "0.02", "0.1", "0.5"),
     "trajectory.u", "expected a nonzero vector [x, y], found [0, 0]", 3},
    {"raster_v_parallel", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[0, -2]", "0.2", "0.04", "0.02", "0.1", "0.5"),
     "trajectory.v",
     "expected a direction not parallel to trajectory.u (the lanes step across it), found "
     "[0, -2], parallel to [0, 1]",
     4},
    {"raster_length_zero", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[-1, 0]", "0", "0.04", "0.02", "0.1", "0.5"),
     "trajectory.length", "expected a number > 0 (m), found 0", 5},
    {"raster_width_negative", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[-1, 0]", "0.2", "-0.04", "0.02", "0.1", "0.5"),
     "trajectory.width", "expected a number >= 0 (m), found -0.04", 6},
    {"raster_spacing_zero", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[-1, 0]", "0.2", "0.04", "0", "0.1", "0.5"),
     "trajectory.lane_spacing", "expected a number > 0 (m), found 0", 7},
    {"raster_too_many_lanes", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[-1, 0]", "0.2", "0.04", "1.0e-9", "0.1", "0.5"),
     "trajectory.lane_spacing",
     "expected a spacing that gives at most 1000000 lanes over width 0.04 (m), found 1e-09 "
     "(40000001 lanes)",
     7},
    {"raster_speed_string", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[-1, 0]", "0.2", "0.04", "0.02", "fast", "0.5"),
     "trajectory.speed", "expected a number > 0 (m/s), found 'fast'", 8},
    {"raster_speed_missing", "trajectory", "*",
     "trajectory:\n  type: raster\n  origin: [0.6, -0.3]\n  u: [0, 1]\n  v: [-1, 0]\n"
     "  length: 0.2\n  width: 0.04\n  lane_spacing: 0.02\n",
     "trajectory.speed", "expected a number > 0 (m/s), found nothing (missing key)", 1},
    {"raster_ramp_too_long", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[-1, 0]", "0.2", "0.04", "0.02", "0.1", "3"),
     "trajectory.ramp_time", "expected a number in [0, length / speed] = [0, 2] (s), found 3", 9},
    {"raster_radius", "trajectory", "*",
     FF_RASTER("[0.6, -0.3]", "[0, 1]", "[-1, 0]", "0.2", "0.04", "0.02", "0.1", "0.5")  //
     "  radius: 0.3\n",
     "trajectory.radius", "('radius' applies to type circle, not raster)", 10},
    {"waypoints_one_point", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1]]", "quintic", "  durations: []\n"), "trajectory.points",
     "expected a list of at least 2 points (each a list of 2 numbers, m), found a list of 1 item",
     2},
    {"waypoints_point_3d", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2, 0.1], [0.7, -0.3]]", "quintic",
                  "  durations: [1.0, 2.0]\n"),
     "trajectory.points[1]", "expected a list of 2 numbers (m), found a list of 3 items", 2},
    {"waypoints_points_map", "trajectory", "*",
     FF_WAYPOINTS("{a: 1}", "quintic", "  durations: [1.0, 2.0]\n"), "trajectory.points",
     "expected a list of at least 2 points (each a list of 2 numbers, m), found a map", 2},
    {"waypoints_time_law_bad", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintc", "  durations: [1.0, 2.0]\n"),
     "trajectory.time_law",
     "expected one of quintic, trapezoidal, found 'quintc' (did you mean 'quintic'?)", 3},
    {"waypoints_durations_count", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintic", "  durations: [1.0]\n"),
     "trajectory.durations", "expected a list of 2 numbers > 0 (s), found a list of 1 item", 4},
    {"waypoints_duration_zero", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintic", "  durations: [1.0, 0]\n"),
     "trajectory.durations[1]", "expected a number > 0 (s), found 0", 4},
    {"waypoints_no_timing", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintic", ""), "trajectory.durations",
     "expected durations (a list of 2 numbers > 0, s, one per segment) or times (a list of 3 "
     "increasing numbers >= 0, s, one per point) with time_law quintic, found nothing (missing "
     "key)",
     1},
    {"waypoints_durations_and_times", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintic",
                  "  durations: [1.0, 2.0]\n  times: [0, 1, 3]\n"),
     "trajectory.times", "expected either durations or times, found both", 5},
    {"waypoints_times_out_of_order", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintic",
                  "  times: [0.5, 1.5, 1.5]\n"),
     "trajectory.times[2]",
     "expected a number > trajectory.times[1] = 1.5 (s, the points in order), found 1.5", 4},
    {"waypoints_times_negative", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintic",
                  "  times: [-0.5, 1.5, 2.5]\n"),
     "trajectory.times[0]", "expected a number >= 0 (s), found -0.5", 4},
    {"waypoints_vmax_with_quintic", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "quintic",
                  "  durations: [1.0, 2.0]\n  max_velocity: 0.1\n"),
     "trajectory.max_velocity",
     "expected max_velocity only with time_law trapezoidal (set trajectory.time_law: "
     "trapezoidal), found it with time_law quintic",
     5},
    {"waypoints_trapezoidal_durations", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "trapezoidal",
                  "  durations: [1.0, 2.0]\n  max_velocity: 0.1\n  max_acceleration: 0.5\n"),
     "trajectory.durations",
     "expected no durations with time_law trapezoidal (its segments take the least time within "
     "max_velocity and max_acceleration), found a list of 2 items",
     4},
    {"waypoints_trapezoidal_no_vmax", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "trapezoidal",
                  "  max_acceleration: 0.5\n"),
     "trajectory.max_velocity", "expected a number > 0 (m/s), found nothing (missing key)", 1},
    {"waypoints_trapezoidal_amax_zero", "trajectory", "*",
     FF_WAYPOINTS("[[0.8, -0.1], [0.9, -0.2], [0.7, -0.3]]", "trapezoidal",
                  "  max_velocity: 0.1\n  max_acceleration: 0\n"),
     "trajectory.max_acceleration", "expected a number > 0 (m/s^2), found 0", 5},
    // force
    {"force_missing", "force", "*", "", "force", "expected a map with desired, max and min", kRoot},
    {"force_list", "force", "*", "force: [10, 12, 1]\n", "force",
     "expected a map with desired, max and min, found a list of 3 items"},
    {"desired_missing", "force", "  desired: 10.0\n", "", "force.desired",
     "found nothing (missing key)", kSection},
    {"max_missing", "force", "  max: 12.0\n", "", "force.max", "found nothing (missing key)",
     kSection},
    {"min_missing", "force", "  min: 1.0\n", "", "force.min",
     "expected a number >= 0 (N), found nothing (missing key)", kSection},
    {"desired_above_max", "force", "desired: 10.0", "desired: 15", "force.desired",
     "expected a number in (force.min, force.max) = (1, 12) (N), found 15"},
    {"desired_at_max", "force", "desired: 10.0", "desired: 12", "force.desired",
     "expected a number in (force.min, force.max) = (1, 12) (N), found 12"},
    {"desired_at_min", "force", "desired: 10.0", "desired: 1.0", "force.desired",
     "in (force.min, force.max) = (1, 12) (N), found 1.0"},
    {"desired_nan", "force", "desired: 10.0", "desired: .nan", "force.desired",
     "expected a finite number in (force.min, force.max) = (1, 12) (N), found .nan"},
    {"desired_string", "force", "desired: 10.0", "desired: ten", "force.desired", "found 'ten'"},
    {"max_below_min", "force", "max: 12.0", "max: 0.5", "force.max",
     "expected a number > force.min = 1 (N), found 0.5"},
    {"max_inf", "force", "max: 12.0", "max: .inf", "force.max",
     "expected a finite number > force.min = 1 (N), found .inf"},
    {"min_negative", "force", "min: 1.0", "min: -1", "force.min",
     "expected a number >= 0 (N), found -1"},
    {"min_list", "force", "min: 1.0", "min: [1]", "force.min", "found a list of 1 item"},
    {"desired_misspelt", "force", "desired:", "desire:", "force.desire",
     "unknown key, expected one of desired, max, min (did you mean 'desired'?)"},
    // disturbances
    {"disturbances_map", "disturbances", "*", "disturbances: {start: 2}\n", "disturbances",
     "expected a list of disturbances (maps with start, duration, magnitude, direction), found "
     "a map"},
    {"disturbances_null", "disturbances", "*", "disturbances:\n", "disturbances",
     "found nothing (null)"},
    {"disturbance_scalar", "disturbances", "*", "disturbances: [5]\n", "disturbances[0]",
     "expected a map with start, duration, magnitude and direction, found 5"},
    {"disturbance_start_missing", "disturbances", "  - start: 2.0\n    duration", "  - duration",
     "disturbances[0].start", "found nothing (missing key)", kSection},
    {"disturbance_start_negative", "disturbances", "start: 2.0", "start: -1",
     "disturbances[0].start", "expected a number >= 0 (s), found -1"},
    {"disturbance_start_nan", "disturbances", "start: 2.0", "start: .nan", "disturbances[0].start",
     "expected a finite number >= 0 (s), found .nan"},
    {"disturbance_duration_zero", "disturbances", "duration: 0.06", "duration: 0",
     "disturbances[0].duration", "expected a number > 0 (s), found 0"},
    {"disturbance_duration_missing", "disturbances", "    duration: 0.06\n", "",
     "disturbances[0].duration", "expected a number > 0 (s), found nothing (missing key)",
     kSection},
    {"disturbance_duration_string", "disturbances", "duration: 0.06", "duration: short",
     "disturbances[0].duration", "found 'short'"},
    {"disturbance_magnitude_negative", "disturbances", "magnitude: 2.0", "magnitude: -2",
     "disturbances[0].magnitude", "expected a number >= 0 (N), found -2"},
    {"disturbance_magnitude_inf", "disturbances", "magnitude: 2.0", "magnitude: .inf",
     "disturbances[0].magnitude", "expected a finite number >= 0 (N), found .inf"},
    {"disturbance_magnitude_missing", "disturbances", "    magnitude: 2.0\n", "",
     "disturbances[0].magnitude", "found nothing (missing key)", kSection},
    {"disturbance_magnitude_misspelt", "disturbances",
     "magnitude:", "magnitud:", "disturbances[0].magnitud", "(did you mean 'magnitude'?)"},
    {"disturbance_direction_missing", "disturbances", "    direction: outward_normal\n", "",
     "disturbances[0].direction",
     "expected one of outward_normal, inward_normal, tangent, normal_angle or a vector [fx, fy], "
     "found nothing (missing key)",
     kSection},
    {"disturbance_direction_bad", "disturbances", "direction: outward_normal", "direction: up",
     "disturbances[0].direction",
     "expected one of outward_normal, inward_normal, tangent, normal_angle or a vector [fx, fy], "
     "found 'up'"},
    {"disturbance_direction_typo", "disturbances", "direction: outward_normal",
     "direction: tangnet", "disturbances[0].direction", "(did you mean 'tangent'?)"},
    {"disturbance_direction_zero", "disturbances", "direction: outward_normal", "direction: [0, 0]",
     "disturbances[0].direction", "expected a nonzero vector [x, y], found [0, 0]"},
    {"disturbance_direction_nan", "disturbances", "direction: outward_normal",
     "direction: [1, .nan]", "disturbances[0].direction[1]", "expected a finite number"},
    {"disturbance_direction_map", "disturbances", "direction: outward_normal", "direction: {x: 1}",
     "disturbances[0].direction", "found a map"},
    {"second_disturbance", "disturbances", "direction: outward_normal",
     "direction: outward_normal\n  - {start: 3, duration: 0.1, magnitude: -1, direction: tangent}",
     "disturbances[1].magnitude", "expected a number >= 0 (N), found -1", 1},
    // disturbances: direction normal_angle with its angle (degrees)
    {"direction_normal_angle_typo", "disturbances", "direction: outward_normal",
     "direction: normal_angel", "disturbances[0].direction", "(did you mean 'normal_angle'?)"},
    {"normal_angle_without_angle", "disturbances", "direction: outward_normal",
     "direction: normal_angle", "disturbances[0].angle",
     "expected a number (degrees), found nothing (missing key)", kSection},
    {"normal_angle_angle_string", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angle: steep", "disturbances[0].angle",
     "expected a number (degrees), found 'steep'", 1},
    {"normal_angle_angle_quoted", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angle: '30'", "disturbances[0].angle",
     "expected a number (degrees), found the string '30'", 1},
    {"normal_angle_angle_list", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angle: [30]", "disturbances[0].angle",
     "expected a number (degrees), found a list of 1 item", 1},
    {"normal_angle_angle_null", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angle:", "disturbances[0].angle",
     "expected a number (degrees), found nothing (null)", 1},
    {"normal_angle_angle_nan", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angle: .nan", "disturbances[0].angle",
     "expected a finite number (degrees), found .nan", 1},
    {"normal_angle_angle_inf", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angle: -.inf", "disturbances[0].angle",
     "expected a finite number (degrees), found -.inf", 1},
    {"normal_angle_angle_huge", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angle: 1e999", "disturbances[0].angle",
     "expected a finite number (degrees), found 1e999", 1},
    {"angle_with_outward_normal", "disturbances", "direction: outward_normal",
     "direction: outward_normal\n    angle: 30", "disturbances[0].angle",
     "expected angle only with direction normal_angle (set disturbances[0].direction=normal_angle "
     "too), found it with direction outward_normal",
     1},
    {"angle_with_tangent", "disturbances", "direction: outward_normal",
     "angle: 90\n    direction: tangent", "disturbances[0].angle",
     "found it with direction tangent"},
    {"angle_with_vector", "disturbances", "direction: outward_normal",
     "direction: [1, 0]\n    angle: 30", "disturbances[0].angle",
     "found it with a vector direction", 1},
    {"angle_misspelt", "disturbances", "direction: outward_normal",
     "direction: normal_angle\n    angel: 30", "disturbances[0].angel",
     "unknown key, expected one of start, duration, magnitude, direction, angle (did you mean "
     "'angle'?)",
     1},
    {"second_disturbance_angle", "disturbances", "direction: outward_normal",
     "direction: outward_normal\n  - {start: 3, duration: 0.1, magnitude: 1, direction: "
     "normal_angle}",
     "disturbances[1].angle", "expected a number (degrees), found nothing (missing key)", 1},
    // controller
    {"controller_missing", "controller", "*", "", "controller", "found nothing (missing key)",
     kRoot},
    {"controller_type_missing", "controller", "  type: impedance\n", "", "controller.type",
     "expected one of impedance, fuzzy_unidirectional, fuzzy_rule_set_1, fuzzy_rule_base, "
     "force_pi, impedance_force_tracking, admittance, hybrid, parallel, unidirectional, "
     "found nothing (missing key)",
     kSection},
    {"controller_type_bad", "controller", "type: impedance", "type: pid", "controller.type",
     "found 'pid'"},
    {"inertia_missing", "controller", "  inertia: 1.2\n", "", "controller.inertia",
     "expected a number > 0 (kg), found nothing (missing key)", kSection},
    {"inertia_zero", "controller", "inertia: 1.2", "inertia: 0", "controller.inertia",
     "expected a number > 0 (kg), found 0"},
    {"inertia_nan", "controller", "inertia: 1.2", "inertia: .nan", "controller.inertia",
     "expected a finite number > 0 (kg), found .nan"},
    {"inertia_misspelt", "controller", "inertia:", "intertia:", "controller.intertia",
     "(did you mean 'inertia'?)"},
    {"impedance_damping_missing", "controller", "  damping: 15.0\n", "", "controller.damping",
     "expected a number >= 0 (N s/m), found nothing (missing key)", kSection},
    {"impedance_damping_negative", "controller", "damping: 15.0", "damping: -15",
     "controller.damping", "expected a number >= 0 (N s/m), found -15"},
    {"impedance_damping_string", "controller", "damping: 15.0", "damping: high",
     "controller.damping", "found 'high'"},
    {"impedance_stiffness_missing", "controller", "  stiffness: 60.0\n", "", "controller.stiffness",
     "expected a number >= 0 (N/m), found nothing (missing key)", kSection},
    {"impedance_stiffness_negative", "controller", "stiffness: 60.0", "stiffness: -60",
     "controller.stiffness", "expected a number >= 0 (N/m), found -60"},
    {"impedance_stiffness_inf", "controller", "stiffness: 60.0", "stiffness: .inf",
     "controller.stiffness", "expected a finite number >= 0 (N/m), found .inf"},
    {"impedance_stiffness_misspelt", "controller", "stiffness:", "stifness:", "controller.stifness",
     "(did you mean 'stiffness'?)"},
    {"impedance_with_fuzzy", "controller", "stiffness: 60.0",
     "stiffness: 60.0\n  fuzzy: {d_small: 5}", "controller.fuzzy",
     "unknown key, expected one of type, inertia, damping, stiffness, normal, normal_min_force, "
     "singular_threshold, singular_damping, null_space, orientation, payload_compensation "
     "('fuzzy' applies to type fuzzy_unidirectional, "
     "fuzzy_rule_set_1, not impedance)",
     1},
    {"fuzzy_with_damping", "controller", kImpedanceBlock,
     "  type: fuzzy_unidirectional\n  inertia: 1.2\n  damping: 15.0\n", "controller.damping",
     "('damping' applies to type impedance, impedance_force_tracking, not fuzzy_unidirectional)", 2},
    {"fuzzy_list", "controller", kImpedanceBlock,
     "  type: fuzzy_unidirectional\n  inertia: 1.2\n  fuzzy: [5, 15]\n", "controller.fuzzy",
     "expected a map of fuzzy parameters", 2},
    {"fuzzy_d_small_zero", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    d_small: 0\n"), "controller.fuzzy.d_small",
     "expected a number > 0 (N s/m), found 0", 3},
    {"fuzzy_d_medium_negative", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    d_medium: -15\n"), "controller.fuzzy.d_medium",
     "expected a number > 0 (N s/m), found -15", 3},
    {"fuzzy_d_big_nan", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    d_big: .nan\n"), "controller.fuzzy.d_big",
     "expected a finite number > 0 (N s/m), found .nan", 3},
    {"fuzzy_d_big_string", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    d_big: big\n"), "controller.fuzzy.d_big", "found 'big'",
     3},
    {"fuzzy_lambda_zero", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    lambda: 0\n"), "controller.fuzzy.lambda",
     "expected a number > 0 (1/s), found 0", 3},
    {"fuzzy_lambda_misspelt", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    lamda: 5\n"), "controller.fuzzy.lamda",
     "(did you mean 'lambda'?)", 3},
    {"fuzzy_k_p_string", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    d_small: 5\n    k_p: one\n"), "controller.fuzzy.k_p",
     "expected a number > 0, found 'one'", 4},
    {"fuzzy_k_n_negative", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    k_n: -1\n"), "controller.fuzzy.k_n",
     "expected a number > 0, found -1", 3},
    {"fuzzy_k_small_zero", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    k_small: 0\n"), "controller.fuzzy.k_small",
     "expected a number > 0, found 0", 3},
    {"fuzzy_k_medium_inf", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    k_medium: .inf\n"), "controller.fuzzy.k_medium",
     "expected a finite number > 0, found .inf", 3},
    {"fuzzy_k_big_negative", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    k_big: -0.5\n"), "controller.fuzzy.k_big", "found -0.5",
     3},
    {"fuzzy_km_on_rule_set_2", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_unidirectional", "    km_small: 25\n"), "controller.fuzzy.km_small",
     "('km_small' applies to controller type fuzzy_rule_set_1, not fuzzy_unidirectional)", 3},
    {"fuzzy_km_medium_zero", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_rule_set_1", "    km_medium: 0\n"), "controller.fuzzy.km_medium",
     "expected a number > 0 (N/m), found 0", 3},
    {"fuzzy_km_big_nan", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_rule_set_1", "    km_big: .nan\n"), "controller.fuzzy.km_big",
     "expected a finite number > 0 (N/m), found .nan", 3},
    {"fuzzy_km_misspelt", "controller", kImpedanceBlock,
     FF_FUZZY("fuzzy_rule_set_1", "    km_smal: 1\n"), "controller.fuzzy.km_smal",
     "(did you mean 'km_small'?)", 3},
    // controller: normal source and singularity handling, for every type
    {"normal_bad", "controller", "normal: geometry", "normal: camera", "controller.normal",
     "expected one of geometry, measured_force, found 'camera'"},
    {"normal_typo", "controller", "normal: geometry", "normal: measured_forces",
     "controller.normal", "found 'measured_forces' (did you mean 'measured_force'?)"},
    {"normal_list", "controller", "normal: geometry", "normal: [0, 1]", "controller.normal",
     "expected one of geometry, measured_force, found a list of 2 items"},
    {"normal_null", "controller", "normal: geometry", "normal:", "controller.normal",
     "found nothing (null)"},
    {"normal_misspelt", "controller", "normal: geometry", "nromal: geometry", "controller.nromal",
     "unknown key, expected one of type, inertia, damping, stiffness, normal, normal_min_force, "
     "singular_threshold, singular_damping, null_space, orientation, payload_compensation (did "
     "you mean 'normal'?)"},
    {"normal_bad_on_fuzzy", "controller",
     "  type: impedance\n  inertia: 1.2\n  damping: 15.0\n  stiffness: 60.0\n  normal: geometry\n",
     "  type: fuzzy_rule_set_1\n  inertia: 1.2\n  normal: force\n", "controller.normal",
     "expected one of geometry, measured_force, found 'force'", 2},
    {"normal_min_force_zero", "controller", "normal_min_force: 0.5", "normal_min_force: 0",
     "controller.normal_min_force", "expected a number > 0 (N), found 0"},
    {"normal_min_force_negative", "controller", "normal_min_force: 0.5", "normal_min_force: -1",
     "controller.normal_min_force", "expected a number > 0 (N), found -1"},
    {"normal_min_force_inf", "controller", "normal_min_force: 0.5", "normal_min_force: .inf",
     "controller.normal_min_force", "expected a finite number > 0 (N), found .inf"},
    {"normal_min_force_string", "controller", "normal_min_force: 0.5", "normal_min_force: small",
     "controller.normal_min_force", "expected a number > 0 (N), found 'small'"},
    {"normal_min_force_misspelt", "controller", "normal_min_force:", "normal_min_forse:",
     "controller.normal_min_forse", "(did you mean 'normal_min_force'?)"},
    {"singular_threshold_negative", "controller", "singular_threshold: 1.0e-3",
     "singular_threshold: -1e-3", "controller.singular_threshold",
     "expected a number >= 0 (m^2), found -1e-3"},
    {"singular_threshold_nan", "controller", "singular_threshold: 1.0e-3",
     "singular_threshold: .nan", "controller.singular_threshold",
     "expected a finite number >= 0 (m^2), found .nan"},
    {"singular_threshold_string", "controller", "singular_threshold: 1.0e-3",
     "singular_threshold: off", "controller.singular_threshold",
     "expected a number >= 0 (m^2), found 'off'"},
    {"singular_threshold_misspelt", "controller", "singular_threshold:", "singular_treshold:",
     "controller.singular_treshold", "(did you mean 'singular_threshold'?)"},
    {"singular_damping_negative", "controller", "singular_damping: 0.02", "singular_damping: -0.02",
     "controller.singular_damping", "expected a number >= 0 (m), found -0.02"},
    {"singular_damping_inf", "controller", "singular_damping: 0.02", "singular_damping: .inf",
     "controller.singular_damping", "expected a finite number >= 0 (m), found .inf"},
    {"singular_damping_list", "controller", "singular_damping: 0.02", "singular_damping: [0.02]",
     "controller.singular_damping", "found a list of 1 item"},
    {"singular_damping_misspelt", "controller", "singular_damping:", "singular_dampng:",
     "controller.singular_dampng", "(did you mean 'singular_damping'?)"},
    // initial
    {"initial_list", "initial", "*", "initial: [reference]\n", "initial",
     "expected a map with at, elbow, velocity, q_rest (or q, dq), found a list of 1 item"},
    {"initial_at_bad", "initial", "at: reference", "at: elsewhere", "initial.at",
     "expected one of reference, found 'elsewhere'"},
    {"initial_elbow_bad", "initial", "elbow: positive", "elbow: up", "initial.elbow",
     "expected one of positive, negative, found 'up'"},
    {"initial_elbow_misspelt", "initial", "elbow:", "elbw:", "initial.elbw",
     "unknown key, expected one of at, elbow, velocity, q_rest, q, dq (did you mean 'elbow'?)"},
    {"initial_velocity_bad", "initial", "velocity: zero", "velocity: moving", "initial.velocity",
     "expected one of zero, found 'moving'"},
    {"initial_q_with_at", "initial", "  elbow: positive\n  velocity: zero\n", "  q: [0.1, 0.2]\n",
     "initial.at",
     "expected either at: reference (with elbow, velocity) or an explicit q (with dq), found at "
     "together with q",
     kSection},
    {"initial_q_with_elbow", "initial", "  at: reference\n  elbow: positive\n  velocity: zero\n",
     "  q: [0.1, 0.2]\n  elbow: positive\n", "initial.elbow", "found elbow together with q", 1},
    {"initial_q_short", "initial", "  at: reference\n  elbow: positive\n  velocity: zero\n",
     "  q: [0.1]\n", "initial.q", "expected a list of 2 numbers (rad), found a list of 1 item"},
    {"initial_q_nan", "initial", "  at: reference\n  elbow: positive\n  velocity: zero\n",
     "  q: [.nan, 0.2]\n", "initial.q[0]", "expected a finite number (rad), found .nan"},
    {"initial_dq_long", "initial", "  at: reference\n  elbow: positive\n  velocity: zero\n",
     "  q: [0.1, 0.2]\n  dq: [1, 2, 3]\n", "initial.dq",
     "expected a list of 2 numbers (rad/s), found a list of 3 items", 1},
    {"initial_dq_without_q", "initial", "velocity: zero", "velocity: zero\n  dq: [0, 0]",
     "initial.dq", "expected dq only together with an explicit q, found dq without q", 1},
    // simulation
    {"simulation_missing", "simulation", "*", "", "simulation", "found nothing (missing key)",
     kRoot},
    {"duration_missing", "simulation", "  duration: 10.0\n", "", "simulation.duration",
     "expected a number > 0 (s), found nothing (missing key)", kSection},
    {"duration_zero", "simulation", "duration: 10.0", "duration: 0", "simulation.duration",
     "expected a number > 0 (s), found 0"},
    {"duration_inf", "simulation", "duration: 10.0", "duration: .inf", "simulation.duration",
     "expected a finite number > 0 (s), found .inf"},
    {"duration_string", "simulation", "duration: 10.0", "duration: long", "simulation.duration",
     "found 'long'"},
    {"dt_missing", "simulation", "  dt: 1.0e-4\n", "", "simulation.dt",
     "found nothing (missing key)", kSection},
    {"dt_zero", "simulation", "dt: 1.0e-4", "dt: 0", "simulation.dt",
     "expected a number > 0 and <= simulation.duration = 10 (s), found 0"},
    {"dt_above_duration", "simulation", "dt: 1.0e-4", "dt: 20", "simulation.dt",
     "expected a number > 0 and <= simulation.duration = 10 (s), found 20"},
    {"dt_nan", "simulation", "dt: 1.0e-4", "dt: .nan", "simulation.dt",
     "expected a finite number > 0 and <= simulation.duration = 10 (s), found .nan"},
    {"dt_misspelt", "simulation", "dt:", "dtt:", "simulation.dtt", "(did you mean 'dt'?)"},
    {"integrator_bad", "simulation", "integrator: rk4", "integrator: euler",
     "simulation.integrator", "expected one of rk4, semi_implicit_euler, found 'euler'"},
    {"integrator_misspelt", "simulation", "integrator:", "integrater:", "simulation.integrater",
     "(did you mean 'integrator'?)"},
    {"control_period_negative", "simulation", "control_period: 0.0", "control_period: -1",
     "simulation.control_period", "expected a number >= 0 (s), found -1"},
    {"control_period_not_multiple", "simulation", "control_period: 0.0", "control_period: 1.5e-4",
     "simulation.control_period",
     "expected 0 or a positive integer multiple of simulation.dt = 0.0001 (s), found 1.5e-4"},
    {"control_period_below_dt", "simulation", "control_period: 0.0", "control_period: 5e-5",
     "simulation.control_period", "integer multiple of simulation.dt"},
    {"control_period_nan", "simulation", "control_period: 0.0", "control_period: .nan",
     "simulation.control_period", "expected a finite number >= 0 (s), found .nan"},
    {"control_period_misspelt", "simulation", "control_period:", "controlperiod:",
     "simulation.controlperiod", "(did you mean 'control_period'?)"},
    {"max_penetration_zero", "simulation", "max_penetration: 0.05", "max_penetration: 0",
     "simulation.max_penetration", "expected a number > 0 (m), found 0"},
    {"max_penetration_negative", "simulation", "max_penetration: 0.05", "max_penetration: -0.05",
     "simulation.max_penetration", "expected a number > 0 (m), found -0.05"},
    {"max_penetration_inf", "simulation", "max_penetration: 0.05", "max_penetration: .inf",
     "simulation.max_penetration", "expected a finite number > 0 (m), found .inf"},
    {"max_penetration_string", "simulation", "max_penetration: 0.05", "max_penetration: deep",
     "simulation.max_penetration", "expected a number > 0 (m), found 'deep'"},
    {"max_penetration_misspelt", "simulation",
     "max_penetration:", "max_penetraton:", "simulation.max_penetraton",
     "unknown key, expected one of duration, dt, integrator, control_period, max_penetration, "
     "max_kinetic_energy (did you mean 'max_penetration'?)"},
    {"max_kinetic_energy_zero", "simulation", "max_kinetic_energy: 1.0e3", "max_kinetic_energy: 0",
     "simulation.max_kinetic_energy", "expected a number > 0 (J), found 0"},
    {"max_kinetic_energy_negative", "simulation", "max_kinetic_energy: 1.0e3",
     "max_kinetic_energy: -1", "simulation.max_kinetic_energy",
     "expected a number > 0 (J), found -1"},
    {"max_kinetic_energy_nan", "simulation", "max_kinetic_energy: 1.0e3",
     "max_kinetic_energy: .nan", "simulation.max_kinetic_energy",
     "expected a finite number > 0 (J), found .nan"},
    {"max_kinetic_energy_map", "simulation", "max_kinetic_energy: 1.0e3", "max_kinetic_energy: {}",
     "simulation.max_kinetic_energy", "found an empty map"},
    {"max_kinetic_energy_misspelt", "simulation", "max_kinetic_energy:", "max_kinetic_enrgy:",
     "simulation.max_kinetic_enrgy", "(did you mean 'max_kinetic_energy'?)"},
    // output
    {"output_list", "output", "*", "output: [1]\n", "output", "expected a map with sample_period"},
    {"sample_period_below_dt", "output", "sample_period: 1.0e-3", "sample_period: 5e-5",
     "output.sample_period", "expected a number >= simulation.dt = 0.0001 (s), found 5e-5"},
    {"sample_period_not_multiple", "output", "sample_period: 1.0e-3", "sample_period: 1.5e-4",
     "output.sample_period",
     "expected an integer multiple of simulation.dt = 0.0001 (s), found "
     "1.5e-4"},
    {"sample_period_nan", "output", "sample_period: 1.0e-3", "sample_period: .nan",
     "output.sample_period", "expected a finite number >= simulation.dt"},
    {"sample_period_string", "output", "sample_period: 1.0e-3", "sample_period: often",
     "output.sample_period", "found 'often'"},
    {"sample_period_misspelt", "output", "sample_period:", "sampleperiod:", "output.sampleperiod",
     "(did you mean 'sample_period'?)"},
    {"sample_period_default_bad", "output", "*", "", "output.sample_period",
     "found the default 0.001 (key not given)", kRoot},
    // metrics
    {"metrics_scalar", "metrics", "*", "metrics: 0.5\n", "metrics",
     "expected a map with from, found 0.5"},
    {"metrics_from_at_end", "metrics", "from: 0.5", "from: 10", "metrics.from",
     "expected a number in [0, simulation.duration) = [0, 10) (s), found 10"},
    {"metrics_from_negative", "metrics", "from: 0.5", "from: -1", "metrics.from", "found -1"},
    {"metrics_from_nan", "metrics", "from: 0.5", "from: .nan", "metrics.from",
     "expected a finite number in [0, simulation.duration) = [0, 10) (s), found .nan"},
    {"metrics_from_string", "metrics", "from: 0.5", "from: start", "metrics.from", "found 'start'"},
    {"metrics_from_misspelt", "metrics", "from:", "form:", "metrics.form",
     "unknown key, expected one of from (did you mean 'from'?)"},
    // sensor (needs simulation.dt = 1e-4: Nyquist 5000 Hz)
    {"sensor_scalar", "sensor", "*", "sensor: 0.1\n", "sensor",
     "expected a map with any of force_noise, force_bias, force_cutoff, force_delay, "
     "position_noise, velocity_noise, seed, found 0.1"},
    {"sensor_list", "sensor", "*", "sensor: [0.1]\n", "sensor", "found a list of 1 item"},
    {"sensor_null", "sensor", "*", "sensor:\n", "sensor", "found nothing (null)"},
    {"sensor_misspelt", "sensor", "sensor:", "sensors:", "sensors",
     "unknown key, expected one of name, robot, plant, surface, contact, trajectory, force, "
     "disturbances, controller, sensor, actuators, initial, simulation, output, metrics (did you "
     "mean 'sensor'?)"},
    {"force_noise_negative", "sensor", "force_noise: 0.0", "force_noise: -0.1",
     "sensor.force_noise", "expected a number >= 0 (N), found -0.1"},
    {"force_noise_nan", "sensor", "force_noise: 0.0", "force_noise: .nan", "sensor.force_noise",
     "expected a finite number >= 0 (N), found .nan"},
    {"force_noise_string", "sensor", "force_noise: 0.0", "force_noise: loud", "sensor.force_noise",
     "expected a number >= 0 (N), found 'loud'"},
    {"force_noise_list", "sensor", "force_noise: 0.0", "force_noise: [0.1, 0.1]",
     "sensor.force_noise", "found a list of 2 items"},
    {"force_noise_misspelt", "sensor", "force_noise:", "force_nosie:", "sensor.force_nosie",
     "unknown key, expected one of force_noise, force_bias, force_cutoff, force_delay, "
     "position_noise, velocity_noise, seed (did you mean 'force_noise'?)"},
    {"force_bias_scalar", "sensor", "force_bias: [0.0, 0.0]", "force_bias: 0.1",
     "sensor.force_bias", "expected a list of 2 numbers (N), found 0.1"},
    {"force_bias_short", "sensor", "force_bias: [0.0, 0.0]", "force_bias: [0.1]",
     "sensor.force_bias", "expected a list of 2 numbers (N), found a list of 1 item"},
    {"force_bias_inf", "sensor", "force_bias: [0.0, 0.0]", "force_bias: [0.0, .inf]",
     "sensor.force_bias[1]", "expected a finite number (N), found .inf"},
    {"force_bias_nan", "sensor", "force_bias: [0.0, 0.0]", "force_bias: [.NaN, 0]",
     "sensor.force_bias[0]", "expected a finite number (N), found .NaN"},
    {"force_bias_string", "sensor", "force_bias: [0.0, 0.0]", "force_bias: [0.0, up]",
     "sensor.force_bias[1]", "expected a number (N), found 'up'"},
    {"force_bias_misspelt", "sensor", "force_bias:", "force_bais:", "sensor.force_bais",
     "(did you mean 'force_bias'?)"},
    {"force_cutoff_negative", "sensor", "force_cutoff: 0.0", "force_cutoff: -1",
     "sensor.force_cutoff",
     "expected a number in [0, 1/(2 simulation.dt)) = [0, 5000) (Hz), found -1"},
    {"force_cutoff_at_nyquist", "sensor", "force_cutoff: 0.0", "force_cutoff: 5000",
     "sensor.force_cutoff",
     "expected a number in [0, 1/(2 simulation.dt)) = [0, 5000) (Hz), found 5000"},
    {"force_cutoff_above_nyquist", "sensor", "force_cutoff: 0.0", "force_cutoff: 1.0e4",
     "sensor.force_cutoff",
     "expected a number in [0, 1/(2 simulation.dt)) = [0, 5000) (Hz), found 1.0e4"},
    {"force_cutoff_inf", "sensor", "force_cutoff: 0.0", "force_cutoff: .inf", "sensor.force_cutoff",
     "expected a finite number in [0, 1/(2 simulation.dt)) = [0, 5000) (Hz), found .inf"},
    {"force_cutoff_string", "sensor", "force_cutoff: 0.0", "force_cutoff: low",
     "sensor.force_cutoff", "found 'low'"},
    {"force_cutoff_misspelt", "sensor", "force_cutoff:", "force_cutof:", "sensor.force_cutof",
     "(did you mean 'force_cutoff'?)"},
    {"force_delay_negative", "sensor", "force_delay: 0.0", "force_delay: -0.001",
     "sensor.force_delay", "expected a number >= 0 (s), found -0.001"},
    {"force_delay_not_multiple", "sensor", "force_delay: 0.0", "force_delay: 1.5e-4",
     "sensor.force_delay",
     "expected 0 or a positive integer multiple of simulation.dt = 0.0001 (s), found 1.5e-4"},
    {"force_delay_below_dt", "sensor", "force_delay: 0.0", "force_delay: 5e-5",
     "sensor.force_delay",
     "expected 0 or a positive integer multiple of simulation.dt = 0.0001 (s), found 5e-5"},
    {"force_delay_nan", "sensor", "force_delay: 0.0", "force_delay: .nan", "sensor.force_delay",
     "expected a finite number >= 0 (s), found .nan"},
    {"force_delay_string", "sensor", "force_delay: 0.0", "force_delay: 2ms", "sensor.force_delay",
     "expected a number >= 0 (s), found '2ms'"},
    {"force_delay_misspelt", "sensor", "force_delay:", "force_dealy:", "sensor.force_dealy",
     "(did you mean 'force_delay'?)"},
    {"position_noise_negative", "sensor", "position_noise: 0.0", "position_noise: -1e-4",
     "sensor.position_noise", "expected a number >= 0 (rad), found -1e-4"},
    {"position_noise_inf", "sensor", "position_noise: 0.0", "position_noise: .inf",
     "sensor.position_noise", "expected a finite number >= 0 (rad), found .inf"},
    {"position_noise_string", "sensor", "position_noise: 0.0", "position_noise: some",
     "sensor.position_noise", "found 'some'"},
    {"position_noise_misspelt", "sensor", "position_noise:", "positon_noise:",
     "sensor.positon_noise", "(did you mean 'position_noise'?)"},
    {"velocity_noise_negative", "sensor", "velocity_noise: 0.0", "velocity_noise: -1",
     "sensor.velocity_noise", "expected a number >= 0 (rad/s), found -1"},
    {"velocity_noise_nan", "sensor", "velocity_noise: 0.0", "velocity_noise: .nan",
     "sensor.velocity_noise", "expected a finite number >= 0 (rad/s), found .nan"},
    {"velocity_noise_map", "sensor", "velocity_noise: 0.0", "velocity_noise: {a: 1}",
     "sensor.velocity_noise", "found a map"},
    {"velocity_noise_misspelt", "sensor", "velocity_noise:", "velocity_nosie:",
     "sensor.velocity_nosie", "(did you mean 'velocity_noise'?)"},
    {"seed_float", "sensor", "seed: 1", "seed: 1.5", "sensor.seed",
     "expected an integer in [0, 2^64), found 1.5"},
    {"seed_integral_float", "sensor", "seed: 1", "seed: 2.0", "sensor.seed",
     "expected an integer in [0, 2^64), found 2.0"},
    {"seed_exponent", "sensor", "seed: 1", "seed: 1e3", "sensor.seed",
     "expected an integer in [0, 2^64), found 1e3"},
    {"seed_negative", "sensor", "seed: 1", "seed: -1", "sensor.seed",
     "expected an integer in [0, 2^64), found -1"},
    {"seed_too_big", "sensor", "seed: 1", "seed: 18446744073709551616", "sensor.seed",
     "expected an integer in [0, 2^64), found 18446744073709551616"},
    {"seed_nan", "sensor", "seed: 1", "seed: .nan", "sensor.seed",
     "expected an integer in [0, 2^64), found .nan"},
    {"seed_inf", "sensor", "seed: 1", "seed: .inf", "sensor.seed",
     "expected an integer in [0, 2^64), found .inf"},
    {"seed_string", "sensor", "seed: 1", "seed: lucky", "sensor.seed",
     "expected an integer in [0, 2^64), found 'lucky'"},
    {"seed_quoted", "sensor", "seed: 1", "seed: \"7\"", "sensor.seed",
     "expected an integer in [0, 2^64), found the string '7'"},
    {"seed_null", "sensor", "seed: 1", "seed:", "sensor.seed",
     "expected an integer in [0, 2^64), found nothing (null)"},
    {"seed_list", "sensor", "seed: 1", "seed: [1]", "sensor.seed",
     "expected an integer in [0, 2^64), found a list of 1 item"},
    {"seed_misspelt", "sensor", "seed:", "sed:", "sensor.sed", "(did you mean 'seed'?)"},
    // actuators
    {"actuators_scalar", "actuators", "*", "actuators: 20\n", "actuators",
     "expected a map with torque_limits, found 20"},
    {"actuators_null", "actuators", "*", "actuators:\n", "actuators",
     "expected a map with torque_limits, found nothing (null)"},
    {"actuators_misspelt", "actuators", "actuators:", "actuator:", "actuator",
     "(did you mean 'actuators'?)"},
    {"torque_limits_scalar", "actuators", "torque_limits: [20.0, 20.0]", "torque_limits: 20",
     "actuators.torque_limits", "expected a list of 2 numbers > 0 (N m), found 20"},
    {"torque_limits_short", "actuators", "torque_limits: [20.0, 20.0]", "torque_limits: [20]",
     "actuators.torque_limits", "expected a list of 2 numbers > 0 (N m), found a list of 1 item"},
    {"torque_limits_long", "actuators", "torque_limits: [20.0, 20.0]",
     "torque_limits: [20, 20, 20]", "actuators.torque_limits", "found a list of 3 items"},
    {"torque_limits_empty", "actuators", "torque_limits: [20.0, 20.0]", "torque_limits: []",
     "actuators.torque_limits", "expected a list of 2 numbers > 0 (N m), found an empty list"},
    {"torque_limits_zero", "actuators", "torque_limits: [20.0, 20.0]", "torque_limits: [20, 0]",
     "actuators.torque_limits[1]", "expected a number > 0 (N m), found 0"},
    {"torque_limits_negative", "actuators", "torque_limits: [20.0, 20.0]",
     "torque_limits: [-5, 20]", "actuators.torque_limits[0]",
     "expected a number > 0 (N m), found -5"},
    {"torque_limits_inf", "actuators", "torque_limits: [20.0, 20.0]", "torque_limits: [.inf, 20]",
     "actuators.torque_limits[0]", "expected a finite number > 0 (N m), found .inf"},
    {"torque_limits_nan", "actuators", "torque_limits: [20.0, 20.0]", "torque_limits: [20, .nan]",
     "actuators.torque_limits[1]", "expected a finite number > 0 (N m), found .nan"},
    {"torque_limits_string", "actuators", "torque_limits: [20.0, 20.0]",
     "torque_limits: [20, strong]", "actuators.torque_limits[1]",
     "expected a number > 0 (N m), found 'strong'"},
    {"torque_limits_misspelt", "actuators",
     "torque_limits:", "torque_limit:", "actuators.torque_limit",
     "unknown key, expected one of torque_limits (did you mean 'torque_limits'?)"},
};

class MutationTest : public ::testing::TestWithParam<Mutation> {};

TEST_P(MutationTest, NamesFileLineAndKey) {
  const Mutation& m = GetParam();
  Applied a = apply(m);
  if (std::string(m.name) == "sample_period_default_bad") {
    // the default sample period 1e-3 is no multiple of this dt
    a.text = replace_once(a.text, "dt: 1.0e-4", "dt: 3.0e-4");
  }
  const std::string error = error_of(a.text);
  const std::string prefix = kSource + ":" + std::to_string(a.line) + ": " + m.path + ": ";
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error.rfind(prefix, 0), 0u)
      << "expected prefix: " << prefix << "\n got: " << error << "\n text:\n"
      << a.text;
  EXPECT_NE(error.find(m.message), std::string::npos)
      << "expected: " << m.message << "\n got: " << error;
}

INSTANTIATE_TEST_SUITE_P(Keys, MutationTest, ::testing::ValuesIn(kMutations),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- valid scenarios ---------------------------------------------------------------------------

std::string scenario_path(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/scenarios/" + name;
}

// the shipped files set none of the sensor, actuator, plant or fault keys
void expect_new_keys_default(const Scenario& s) {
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

void expect_paper_common(const Scenario& s) {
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

// ---- document-level errors -------------------------------------------------------------------

TEST(DocumentErrors, EmptyAndCommentOnly) {
  for (const std::string text : {"", "   \n\n", "# only a comment\n", "---\n", "~\n"}) {
    const std::string error = error_of(text);
    EXPECT_TRUE(one_line(error)) << error;
    EXPECT_EQ(error.rfind("test.yaml:1: expected a map of scenario keys", 0), 0u) << error;
    EXPECT_NE(error.find("found an empty document"), std::string::npos) << error;
  }
}

TEST(DocumentErrors, NotYaml) {
  const std::string error = error_of("name: test\nrobot: [0.6,\n  0.6\nsurface: {\n");
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error.rfind("test.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("expected valid YAML, found a syntax error"), std::string::npos) << error;

  const std::string tab = error_of("name: test\nrobot:\n  type: x\n bad: [\n");
  EXPECT_NE(tab.find("expected valid YAML"), std::string::npos) << tab;
  EXPECT_EQ(tab.rfind("test.yaml:4: ", 0), 0u) << tab;
}

TEST(DocumentErrors, TopLevelNotAMap) {
  EXPECT_EQ(error_of("- name\n- robot\n"),
            "test.yaml:1: expected a map of scenario keys (name, robot, surface, ...) at the top "
            "level, found a list of 2 items");
  EXPECT_NE(error_of("just a sentence\n").find("at the top level, found 'just a sentence'"),
            std::string::npos);
  EXPECT_NE(error_of("42\n").find("found 42"), std::string::npos);
}

TEST(DocumentErrors, SeveralDocuments) {
  const std::string error = error_of(kBase + "---\nname: again\n");
  EXPECT_EQ(error, fmt::format("test.yaml:{}: expected one YAML document, found a second one",
                               kAfterBase + 1));
}

TEST(DocumentErrors, DuplicateKeys) {
  const std::string nested =
      error_of(replace_once(kBase, "  damping: 0.0\n", "  damping: 0.0\n  stiffness: 2.0e4\n"));
  EXPECT_EQ(nested,
            "test.yaml:18: contact.stiffness: duplicate key, expected each key once in a map "
            "(first at line 16)");
  const std::string top = error_of(kBase + "name: twice\n");
  EXPECT_EQ(top, fmt::format("test.yaml:{}: name: duplicate key, expected each key once in a map "
                             "(first at line 1)",
                             kAfterBase));
  const std::string flow =
      error_of(replace_once(kBase, "from: 0.5", "from: 0.5\n  nested: {a: 1, a: 2}"));
  const int nested_line = line_at(kBase, kBase.find("from: 0.5")) + 1;
  EXPECT_EQ(
      flow.rfind(fmt::format("test.yaml:{}: metrics.nested.a: duplicate key", nested_line), 0), 0u)
      << flow;
  const std::string in_list =
      error_of(replace_once(kBase, "    magnitude: 2.0\n", "    magnitude: 2.0\n    start: 1.0\n"));
  EXPECT_EQ(in_list.rfind("test.yaml:32: disturbances[0].start: duplicate key", 0), 0u) << in_list;
}

TEST(DocumentErrors, NonScalarKey) {
  const std::string error = error_of(replace_once(kBase, "name: test", "? [a, b]\n: 1\nname: t"));
  EXPECT_EQ(error.rfind("test.yaml:1: expected a key name, found a list of 2 items as a key", 0),
            0u)
      << error;
}

TEST(DocumentErrors, DeepNestingAndRecursiveAliases) {
  const std::string deep = "name: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  std::string error = error_of(deep);
  EXPECT_TRUE(one_line(error)) << error.substr(0, 200);
  EXPECT_EQ(error.rfind("test.yaml:1: ", 0), 0u) << error.substr(0, 200);

  error = error_of("name: &a [*a]\n");
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error.rfind("test.yaml:1: ", 0), 0u) << error;

  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  error = error_of(laughs);
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_NE(error.find("expected at most"), std::string::npos) << error;
}

TEST(DocumentErrors, UnknownKeyWithoutCloseMatchHasNoSuggestion) {
  const std::string error = error_of(kBase + "zzzzzz: 1\n");
  EXPECT_EQ(
      error.rfind(
          fmt::format("test.yaml:{}: zzzzzz: unknown key, expected one of name,", kAfterBase), 0),
      0u)
      << error;
  EXPECT_EQ(error.find("did you mean"), std::string::npos) << error;
}

TEST(DocumentErrors, MessageIsOneLineEvenForHostileText) {
  const std::string error = error_of(replace_once(kBase, "name: test", "name: \"a\\nb\""));
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_NE(error.find("control characters"), std::string::npos) << error;
  const std::string key = error_of(kBase + "\"bad\\nkey\": 1\n");
  EXPECT_TRUE(one_line(key)) << key;
  EXPECT_NE(key.find("bad\\nkey: unknown key"), std::string::npos) << key;
}

// ---- file errors -------------------------------------------------------------------------------

TEST(FileErrors, NonexistentPath) {
  const TempDir dir;
  const std::string path = (dir.path() / "nope.yaml").string();
  EXPECT_EQ(file_error_of(path),
            path + ": expected a scenario file, found no such file or directory");
  EXPECT_EQ(file_error_of(""),
            "(empty path): expected a scenario file path, found an empty string");
}

TEST(FileErrors, Directory) {
  const TempDir dir;
  EXPECT_EQ(file_error_of(dir.path().string()),
            dir.path().string() + ": expected a scenario file, found a directory");
}

TEST(FileErrors, EmptyFile) {
  const TempDir dir;
  const std::string path = dir.write("empty.yaml", "");
  const std::string error = file_error_of(path);
  EXPECT_EQ(error.rfind(path + ":1: expected a map of scenario keys", 0), 0u) << error;
}

TEST(FileErrors, TenMegabyteFile) {
  const TempDir dir;
  std::string big = kBase;
  big.reserve(10u << 20);
  while (big.size() < (10u << 20)) big += "# padding padding padding padding padding padding\n";
  const std::string path = dir.write("big.yaml", big);
  const std::string error = file_error_of(path);
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error, path + ": expected a scenario file of at most 1048576 bytes, found " +
                       std::to_string(big.size()) + " bytes");
  EXPECT_NE(error_of(big).find("expected a scenario of at most 1048576 bytes"), std::string::npos);
}

TEST(FileErrors, BinaryGarbage) {
  const TempDir dir;
  std::mt19937 rng(12345);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(rng() & 0xff);
  const std::string path = dir.write("garbage.yaml", garbage);
  const std::string error = file_error_of(path);
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
  EXPECT_NE(error.find("found binary data (byte 0x"), std::string::npos) << error;

  // a nul byte on line 3
  constexpr char kNul[] = "name: test\nrobot:\n  type: \0x\n";
  const std::string nul = error_of(std::string(kNul, sizeof kNul - 1));
  EXPECT_EQ(nul, "test.yaml:3: expected a YAML text file, found binary data (byte 0x00)");
  // invalid utf-8 on line 2
  EXPECT_EQ(error_of("name: test\nrobot: \xff\xfe\n"),
            "test.yaml:2: expected a UTF-8 text file, found binary data (byte 0xff)");
  // valid utf-8 is fine in a name
  EXPECT_EQ(error_of(replace_once(kBase, "name: test", "name: t\xc3\xa9st")), "(no error)");
}

TEST(FileErrors, RandomInputNeverEscapesAsAnotherException) {
  std::mt19937 rng(7);
  const std::string alphabet = "abcxyz019 .:-[]{},&*!|>'\"#%@`?\n\t";
  for (int round = 0; round < 400; ++round) {
    std::string text;
    const std::size_t n = rng() % 200;
    for (std::size_t i = 0; i < n; ++i) {
      text += round % 2 ? static_cast<char>(rng() & 0xff) : alphabet[rng() % alphabet.size()];
    }
    const std::string error = error_of(text);
    ASSERT_TRUE(one_line(error)) << error;
    ASSERT_EQ(error.rfind("test.yaml", 0), 0u) << error;
  }
}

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
                ": plant (from --set): expected at least one of link_lengths, masses, com, "
                "inertias, gravity (the robot keys to change), found an empty map");
  EXPECT_EQ(file_error_of(path, {parse_override("plant.type=planar_2link")}),
            path +
                ": plant.type (from --set): unknown key, expected one of link_lengths, masses, "
                "com, inertias, gravity (the plant always has robot.type)");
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
}  // namespace fuzzyforce
