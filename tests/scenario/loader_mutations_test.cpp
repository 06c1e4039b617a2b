// scenario loader: every key's failure modes (the table of mutations of kBase; this part: the
// top level, robot, plant, surface, contact; the rest in loader_mutations_{motion,control}_test.cpp)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "scenario/loader_fixture.hpp"

namespace fuzzyforce::loader_test {
namespace {

const Mutation kModelMutations[] = {
    // top level
    {"name_missing", "", "name: test\n", "", "name", "expected a scenario name", kRoot},
    {"name_list", "", "name: test", "name: [a]", "name", "found a list of 1 item"},
    {"name_empty", "", "name: test", "name: ''", "name", "found the string ''"},
    {"name_misspelt", "", "name: test", "nme: test", "nme",
     "unknown key, expected one of name, robot, plant, surface, contact, trajectory, force, "
     "disturbances, controller, sensor, actuators, initial, phases, safety, simulation, output, metrics (did you "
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
     "expected a map with any of engine, link_lengths, masses, com, inertias, gravity, found 5"},
    {"plant_null", "plant", "*", "plant:\n", "plant", "found nothing (null)"},
    {"plant_list", "plant", "*", "plant: [0.1, 0.1]\n", "plant", "found a list of 2 items"},
    {"plant_empty", "plant", "*", "plant: {}\n", "plant",
     "expected at least one of engine, link_lengths, masses, com, inertias, gravity (the robot "
     "keys to change), found an empty map"},
    {"plant_misspelt", "plant", "plant:", "plnat:", "plnat", "(did you mean 'plant'?)"},
    {"plant_type", "plant", "  masses:", "  type: planar_2link\n  masses:", "plant.type",
     "unknown key, expected one of engine, link_lengths, masses, com, inertias, gravity (the "
     "plant always has robot.type)"},
    {"plant_unknown_key", "plant", "  masses:", "  mass: [1, 1]\n  masses:", "plant.mass",
     "unknown key, expected one of engine, link_lengths, masses, com, inertias, gravity (did you "
     "mean 'masses'?)"},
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
};

// the whole table, in its order: model, motion, control
std::vector<Mutation> all_mutations() {
  std::vector<Mutation> all(std::begin(kModelMutations), std::end(kModelMutations));
  for (const auto& part : {motion_mutations(), control_mutations()}) {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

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

INSTANTIATE_TEST_SUITE_P(Keys, MutationTest, ::testing::ValuesIn(all_mutations()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fuzzyforce::loader_test
