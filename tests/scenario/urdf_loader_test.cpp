// scenario robot type urdf: the shipped arms through a scenario in a folder of its own (file
// relative to it), plant overrides, initial.q_rest, and every new key's one-line errors
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

// a folder with the scenario and, under arms/, copies of the shipped URDFs and a few bad files;
// removed at the end of the test
class Folder {
 public:
  Folder() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("ff_urdf_loader_" + std::to_string(rd()));
    fs::create_directories(path_ / "arms" / "a_folder.urdf");
    for (const char* arm : {"planar_2link.urdf", "ur5e.urdf", "panda.urdf"}) {
      fs::copy_file(fs::path(FF_SOURCE_DIR) / "robots" / arm, path_ / "arms" / arm);
    }
    write("arms/not_urdf.urdf", "this is not a robot description\n");
    write("arms/eight.urdf", chain_urdf(8));
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  Folder(const Folder&) = delete;
  Folder& operator=(const Folder&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string dir() const { return path_.string(); }
  std::string scenario() const { return (path_ / "scenario.yaml").string(); }

  // a straight chain of n joints about z, 0.1 m apart, each link 1 kg; joint `fixed` (1-based,
  // 0: none) is fixed, the others revolute
  static std::string chain_urdf(int n, int fixed = 0) {
    std::string s = "<robot name=\"chain\">\n  <link name=\"l0\"/>\n";
    for (int i = 1; i <= n; ++i) {
      s += fmt::format(
          "  <joint name=\"j{0}\" type=\"{2}\"><parent link=\"l{1}\"/><child link=\"l{0}\"/>"
          "<origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/>"
          "<limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"1\"/></joint>\n"
          "  <link name=\"l{0}\"><inertial><mass value=\"1\"/>"
          "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
          "</inertial></link>\n",
          i, i - 1, i == fixed ? "fixed" : "revolute");
    }
    return s + "</robot>\n";
  }

 private:
  fs::path path_;
};

struct Arm {
  const char* file;
  const char* base;
  const char* tip;
  int dof;
  Eigen::Vector3d tip_at_zero;  // robots/README.md
  double tolerance;
};

const Arm kPlanar{"planar_2link.urdf", "base", "tool", 2, {1.2, 0.0, 0.0}, 1e-12};
const Arm kUr5e{"ur5e.urdf", "base_link", "tool0", 6, {-0.8172, -0.2329, 0.0628}, 1e-4};
const Arm kPanda{"panda.urdf", "panda_link0", "panda_link8", 7, {0.088, 0.0, 0.926}, 1e-12};

// a rest posture inside every shipped arm's joint limits: 0.1 rad, but -0.1 at the fourth joint
// (the Panda's joint 4 ranges over [-3.0718, -0.0698])
std::vector<double> rest_values(int n) {
  std::vector<double> q(static_cast<std::size_t>(n), 0.1);
  if (n > 3) q[3] = -0.1;
  return q;
}

std::string rest_list(int n) {
  std::string s = "[";
  for (double v : rest_values(n)) s += fmt::format("{}{}", s.size() > 1 ? ", " : "", v);
  return s + "]";
}

// one key a line (robot on lines 2-10), so that the expected lines are easy to count
std::string scenario_text(const Arm& arm, const std::string& task = "planar") {
  return fmt::format(R"(name: urdf test
robot:
  type: urdf
  file: arms/{}
  base: {}
  tip: {}
  task: {}
  tool: {{xyz: [0, 0, 0], rpy: [0, 0, 0]}}
  payload: {{mass: 0.5, com: [0, 0, 0.01], inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]}}
  gravity: [0, -9.81, 0]
surface:
  type: circle
  center: [0.8, -0.4]
  radius: 0.3
  solid: inside
contact:
  model: kelvin_voigt
  stiffness: 1.0e4
trajectory:
  type: circle
  center: [0.8, -0.4]
  radius: 0.3
  angular_velocity: 1.0
force: {{desired: 10.0, max: 12.0, min: 1.0}}
controller: {{type: impedance, inertia: 1.2, damping: 15.0, stiffness: 60.0}}
initial:
  at: reference
  q_rest: {}
simulation: {{duration: 1.0, dt: 1.0e-4}}
)",
                     arm.file, arm.base, arm.tip, task, rest_list(arm.dof));
}

constexpr int kInitialLine = 28;  // `q_rest:` in scenario_text

std::string error_of(const Folder& folder, const std::string& text,
                     const std::vector<Override>& overrides = {}) {
  folder.write("scenario.yaml", text);
  try {
    load_scenario(folder.scenario(), overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception type) ") + e.what();
  }
  return "(no error)";
}

std::string replace_once(std::string text, const std::string& find, const std::string& with) {
  const std::size_t pos = text.find(find);
  EXPECT_NE(pos, std::string::npos) << find;
  if (pos != std::string::npos) text.replace(pos, find.size(), with);
  return text;
}

// ---- the shipped arms --------------------------------------------------------------------------

class ShippedArm : public ::testing::TestWithParam<Arm> {};

TEST_P(ShippedArm, LoadsThroughAScenarioAndBuilds) {
  const Arm& arm = GetParam();
  const Folder folder;
  for (const char* task : {"planar", "position", "pose"}) {
    SCOPED_TRACE(task);
    folder.write("scenario.yaml", scenario_text(arm, task));
    const Scenario s = load_scenario(folder.scenario());
    EXPECT_EQ(s.robot.type, "urdf");
    EXPECT_EQ(s.robot.file, (fs::path(folder.dir()) / "arms" / arm.file).string());
    EXPECT_EQ(s.robot.base, arm.base);
    EXPECT_EQ(s.robot.tip, arm.tip);
    EXPECT_EQ(s.robot.gravity, (std::vector<double>{0.0, -9.81, 0.0}));
    ASSERT_TRUE(s.robot.payload.has_value());
    EXPECT_EQ(s.robot.payload->mass, 0.5);
    EXPECT_EQ(s.robot.payload->com, (std::vector<double>{0.0, 0.0, 0.01}));
    EXPECT_EQ(s.initial.q_rest, rest_values(arm.dof));
    EXPECT_FALSE(s.plant_given);
    EXPECT_EQ(s.plant.file, s.robot.file);

    const auto model = make_robot(s.robot);
    EXPECT_EQ(model->dof(), arm.dof);
    EXPECT_EQ(model->task_dim(), std::string(task) == "planar" ? 2 : std::string(task) == "position" ? 3 : 6);
    EXPECT_STREQ(model->type_name(), "urdf");
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    model->tool_frame(VectorQ::Zero(arm.dof), p, R);
    EXPECT_LT((p - arm.tip_at_zero).norm(), arm.tolerance) << p.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ShippedArm, ::testing::Values(kPlanar, kUr5e, kPanda),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

TEST(UrdfLoader, OptionalKeysTakeTheirDefaults) {
  const Folder folder;
  std::string text = scenario_text(kPanda, "pose");
  text = replace_once(text, "  tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n", "");
  text = replace_once(text,
                      "  payload: {mass: 0.5, com: [0, 0, 0.01], inertia: [1.0e-3, 1.0e-3, "
                      "1.0e-3, 0, 0, 0]}\n",
                      "");
  text = replace_once(text, "  gravity: [0, -9.81, 0]\n", "");
  text = replace_once(text, "  q_rest: [0.1, 0.1, 0.1, -0.1, 0.1, 0.1, 0.1]\n", "");
  folder.write("scenario.yaml", text);
  const Scenario s = load_scenario(folder.scenario());
  EXPECT_EQ(s.robot.task, TaskKind::kPose);
  EXPECT_EQ(s.robot.tool_xyz, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(s.robot.tool_rpy, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_FALSE(s.robot.payload.has_value());
  EXPECT_EQ(s.robot.gravity, urdf_default_gravity());
  EXPECT_TRUE(s.initial.q_rest.empty());
}

// the tool and a point-mass payload reach the model: 0.1 m further along the flange's z, 2 kg
TEST(UrdfLoader, ToolAndPayloadReachTheModel) {
  const Folder folder;
  std::string text = scenario_text(kPanda, "pose");
  text = replace_once(text, "xyz: [0, 0, 0]", "xyz: [0, 0, 0.1]");
  text = replace_once(text, "payload: {mass: 0.5, com: [0, 0, 0.01], inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]}",
                      "payload: {mass: 2}");
  folder.write("scenario.yaml", text);
  const Scenario s = load_scenario(folder.scenario());
  EXPECT_EQ(s.robot.payload->inertia, std::vector<double>(6, 0.0));
  const auto with = make_robot(s.robot);
  RobotSpec bare = s.robot;
  bare.tool_xyz = {0.0, 0.0, 0.0};
  bare.payload.reset();
  const auto without = make_robot(bare);
  const VectorQ q = VectorQ::Zero(7);
  Eigen::Vector3d p0, p1;
  Eigen::Matrix3d R0, R1;
  without->tool_frame(q, p0, R0);
  with->tool_frame(q, p1, R1);
  EXPECT_LT((p1 - (p0 + R0 * Eigen::Vector3d(0, 0, 0.1))).norm(), 1e-12);
  // the potential energy grows by m g h of the payload (gravity -y here)
  EXPECT_NEAR(with->potential_energy(q) - without->potential_energy(q), 2.0 * 9.81 * p1.y(), 1e-9);
}

TEST(UrdfLoader, AbsoluteFileAndSetOverrides) {
  const Folder folder;
  const std::string abs = (fs::path(folder.dir()) / "arms" / "ur5e.urdf").string();
  std::string text = scenario_text(kPlanar);
  folder.write("scenario.yaml", text);
  const Scenario s = load_scenario(
      folder.scenario(),
      {parse_override("robot.file=" + abs), parse_override("robot.base=base_link"),
       parse_override("robot.tip=tool0"), parse_override("robot.task=position"),
       parse_override("initial.q_rest=[0, 0, 0, 0, 0, 0]")});
  EXPECT_EQ(s.robot.file, abs);
  EXPECT_EQ(make_robot(s.robot)->dof(), 6);
  // a relative file from --set is relative to the scenario's folder too
  const Scenario t = load_scenario(folder.scenario(), {parse_override("robot.file=arms/../arms/planar_2link.urdf")});
  EXPECT_EQ(t.robot.file, (fs::path(folder.dir()) / "arms" / "planar_2link.urdf").string());
}

TEST(UrdfLoader, PlantOverridesFileToolPayloadGravity) {
  const Folder folder;
  folder.write("arms/panda_copy.urdf", [] {
    std::ifstream in(fs::path(FF_SOURCE_DIR) / "robots" / "panda.urdf");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  const std::string text = scenario_text(kPanda, "pose") +
                           "plant:\n  file: arms/panda_copy.urdf\n  tool: {xyz: [0, 0, 0.05]}\n"
                           "  payload: {mass: 0.6}\n  gravity: [0, 0, -9.8]\n";
  folder.write("scenario.yaml", text);
  const Scenario s = load_scenario(folder.scenario());
  EXPECT_TRUE(s.plant_given);
  EXPECT_EQ(s.plant.file, (fs::path(folder.dir()) / "arms" / "panda_copy.urdf").string());
  EXPECT_EQ(s.plant.base, s.robot.base);
  EXPECT_EQ(s.plant.tip, s.robot.tip);
  EXPECT_EQ(s.plant.task, s.robot.task);
  EXPECT_EQ(s.plant.tool_xyz, (std::vector<double>{0.0, 0.0, 0.05}));
  EXPECT_EQ(s.plant.tool_rpy, s.robot.tool_rpy);
  // the payload keys the plant leaves out are robot's
  EXPECT_EQ(s.plant.payload->mass, 0.6);
  EXPECT_EQ(s.plant.payload->com, s.robot.payload->com);
  EXPECT_EQ(s.plant.payload->inertia, s.robot.payload->inertia);
  EXPECT_EQ(s.plant.gravity, (std::vector<double>{0.0, 0.0, -9.8}));
  EXPECT_EQ(make_robot(s.plant)->dof(), 7);
}

// planar_2link is unchanged: no urdf key, two-value gravity, q_rest of two values
TEST(UrdfLoader, Planar2LinkKeepsItsKeysAndTakesQRest) {
  const Folder folder;
  const std::string text = replace_once(
      scenario_text(kPlanar),
      "  type: urdf\n  file: arms/planar_2link.urdf\n  base: base\n  tip: tool\n  task: planar\n"
      "  tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "  payload: {mass: 0.5, com: [0, 0, 0.01], inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]}\n"
      "  gravity: [0, -9.81, 0]\n",
      "  type: planar_2link\n  link_lengths: [0.6, 0.6]\n  masses: [0.1, 0.1]\n  com: [0.3, 0.3]\n"
      "  inertias: [0.3, 0.3]\n");
  folder.write("scenario.yaml", text);
  const Scenario s = load_scenario(folder.scenario());
  EXPECT_EQ(s.robot.type, "planar_2link");
  EXPECT_EQ(s.robot.gravity, (std::vector<double>{0.0, -9.81}));
  EXPECT_EQ(s.initial.q_rest, (std::vector<double>{0.1, 0.1}));
  const int plant_line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_EQ(error_of(folder, text + "plant: {file: arms/panda.urdf}\n"),
            fmt::format("{}:{}: plant.file: unknown key, expected one of engine, link_lengths, "
                        "masses, com, inertias, gravity",
                        folder.scenario(), plant_line));
  EXPECT_EQ(error_of(folder, replace_once(text, "  inertias: [0.3, 0.3]\n",
                                          "  inertias: [0.3, 0.3]\n  base: base\n")),
            folder.scenario() + ":8: robot.base: unknown key, expected one of type, link_lengths, "
                                "masses, com, inertias, gravity ('base' applies to type urdf, not "
                                "planar_2link)");
}

// ---- bad input: one line, FILE:LINE: key: expected ..., found ... --------------------------------

struct Bad {
  const char* name;
  const char* find;     // replaced in scenario_text(kPlanar)
  const char* replace;  // "" deletes; {dir} is the folder
  int line;
  const char* message;  // the whole line after "SCENARIO:LINE: "; {dir} is the folder
  const Arm* arm = &kPlanar;
};

const Bad kBad[] = {
    // file
    {"file_missing", "  file: arms/planar_2link.urdf\n", "", 3,
     "robot.file: expected a URDF file path (relative to the scenario file's folder), found "
     "nothing (missing key)"},
    {"file_no_such", "arms/planar_2link.urdf", "arms/nope.urdf", 4,
     "robot.file: expected a URDF file, found no such file '{dir}/arms/nope.urdf'"},
    {"file_folder", "arms/planar_2link.urdf", "arms/a_folder.urdf", 4,
     "robot.file: expected a URDF file, found a directory '{dir}/arms/a_folder.urdf'"},
    {"file_device", "arms/planar_2link.urdf", "/dev/zero", 4,
     "robot.file: expected a URDF file, found '/dev/zero', which is not a regular file"},
    {"file_not_urdf", "arms/planar_2link.urdf", "arms/not_urdf.urdf", 4,
     "robot.file: expected a URDF robot description, found text urdfdom cannot parse (urdfdom: "
     "Error document empty.) in '{dir}/arms/not_urdf.urdf'"},
    {"file_list", "arms/planar_2link.urdf", "[a, b]", 4,
     "robot.file: expected a URDF file path (relative to the scenario file's folder), found a list "
     "of 2 items"},
    {"too_many_joints", "  file: arms/planar_2link.urdf\n  base: base\n  tip: tool\n",
     "  file: arms/eight.urdf\n  base: l0\n  tip: l8\n", 6,
     "robot.tip: expected at most 7 moving joints from base to tip, found 8 (j1, j2, j3, j4, j5, "
     "j6, j7, j8)"},
    // base and tip
    {"base_missing", "  base: base\n", "", 3,
     "robot.base: expected the name of the URDF link the chain starts from, found nothing "
     "(missing key)"},
    {"base_unknown", "base: base", "base: bse", 5,
     "robot.base: expected one of the URDF's links (base, link1, link2, tool), found 'bse'"},
    {"tip_unknown", "tip: tool", "tip: tol", 6,
     "robot.tip: expected one of the URDF's links (base, link1, link2, tool), found 'tol'"},
    {"base_not_ancestor", "  base: base\n  tip: tool\n", "  base: link2\n  tip: link1\n", 5,
     "robot.base: expected an ancestor of robot.tip 'link1', found 'link2' (the tip's root is "
     "'base')"},
    {"base_is_tip", "  base: base\n  tip: tool\n", "  base: tool\n  tip: tool\n", 6,
     "robot.tip: expected at least one moving joint between 'tool' and 'tool', found none"},
    // task
    {"task_missing", "  task: planar\n", "", 3,
     "robot.task: expected one of planar, position, pose, found nothing (missing key)"},
    {"task_unknown", "task: planar", "task: poze", 7,
     "robot.task: expected one of planar, position, pose, found 'poze' (did you mean 'pose'?)"},
    // tool
    {"tool_scalar", "tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}", "tool: 0.1", 8,
     "robot.tool: expected a map with xyz (m) and rpy (rad), the tool frame in the tip link's "
     "frame, and approach_axis (x, y, z, -x, -y, -z), found 0.1"},
    {"tool_xyz_short", "xyz: [0, 0, 0]", "xyz: [0, 0]", 8,
     "robot.tool.xyz: expected a list of 3 numbers (m), found a list of 2 items"},
    {"tool_rpy_string", "rpy: [0, 0, 0]", "rpy: [0, 0, up]", 8,
     "robot.tool.rpy[2]: expected a number (rad), found 'up'"},
    {"tool_unknown_key", "rpy: [0, 0, 0]", "rpi: [0, 0, 0]", 8,
     "robot.tool.rpi: unknown key, expected one of xyz, rpy, approach_axis (did you mean 'rpy'?)"},
    // payload
    {"payload_mass_missing", "mass: 0.5, ", "", 9,
     "robot.payload.mass: expected a number > 0 (kg), found nothing (missing key)"},
    {"payload_mass_negative", "mass: 0.5", "mass: -0.5", 9,
     "robot.payload.mass: expected a number > 0 (kg), found -0.5"},
    {"payload_mass_zero", "mass: 0.5", "mass: 0", 9,
     "robot.payload.mass: expected a number > 0 (kg), found 0"},
    {"payload_com_long", "com: [0, 0, 0.01]", "com: [0, 0, 0.01, 0]", 9,
     "robot.payload.com: expected a list of 3 numbers (m), found a list of 4 items"},
    {"payload_inertia_short", "inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]",
     "inertia: [1.0e-3, 1.0e-3, 1.0e-3]", 9,
     "robot.payload.inertia: expected a list of 6 numbers (kg m^2), found a list of 3 items"},
    {"payload_inertia_not_definite", "inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]",
     "inertia: [1.0e-3, 1.0e-3, -1.0e-3, 0, 0, 0]", 9,
     "robot.payload.inertia: expected a rigid body's inertia tensor [ixx, iyy, izz, ixy, ixz, "
     "iyz] about the payload's centre of mass (kg m^2): positive definite, each principal moment "
     "at most the sum of the other two (leave the key out for a point mass), found principal "
     "moments (-0.001, 0.001, 0.001)"},
    {"payload_inertia_zero", "inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]",
     "inertia: [0, 0, 0, 0, 0, 0]", 9,
     "robot.payload.inertia: expected a rigid body's inertia tensor [ixx, iyy, izz, ixy, ixz, "
     "iyz] about the payload's centre of mass (kg m^2): positive definite, each principal moment "
     "at most the sum of the other two (leave the key out for a point mass), found principal "
     "moments (0, 0, 0)"},
    {"payload_inertia_triangle", "inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]",
     "inertia: [1.0e-3, 1.0e-3, 3.0e-3, 0, 0, 0]", 9,
     "robot.payload.inertia: expected a rigid body's inertia tensor [ixx, iyy, izz, ixy, ixz, "
     "iyz] about the payload's centre of mass (kg m^2): positive definite, each principal moment "
     "at most the sum of the other two (leave the key out for a point mass), found principal "
     "moments (0.001, 0.001, 0.003)"},
    {"payload_unknown_key", "com: [0, 0, 0.01]", "centre: [0, 0, 0.01]", 9,
     "robot.payload.centre: unknown key, expected one of mass, com, inertia"},
    // gravity
    {"gravity_short", "gravity: [0, -9.81, 0]", "gravity: [0, -9.81]", 10,
     "robot.gravity: expected a list of 3 numbers (m/s^2), found a list of 2 items"},
    {"gravity_nan", "gravity: [0, -9.81, 0]", "gravity: [0, .nan, 0]", 10,
     "robot.gravity[1]: expected a finite number (m/s^2), found .nan"},
    // keys
    {"planar_key_on_urdf", "  task: planar\n", "  task: planar\n  link_lengths: [0.6, 0.6]\n", 8,
     "robot.link_lengths: unknown key, expected one of type, file, base, tip, task, tool, "
     "payload, gravity ('link_lengths' applies to type planar_2link, not urdf)"},
    {"misspelt_key", "base: base", "bsae: base", 5,
     "robot.bsae: unknown key, expected one of type, file, base, tip, task, tool, payload, "
     "gravity (did you mean 'base'?)"},
    {"type_missing_urdf_keys", "  type: urdf\n", "  typ: urdf\n", 3,
     "robot.typ: unknown key, expected one of type, file, base, tip, task, tool, payload, "
     "gravity (did you mean 'type'?)"},
    {"type_unknown", "type: urdf", "type: urfd", 3,
     "robot.type: expected one of planar_2link, urdf, found 'urfd' (did you mean 'urdf'?)"},
    // initial.q_rest
    {"q_rest_long", "q_rest: [0.1, 0.1]", "q_rest: [0.1, 0.1, 0.1]", kInitialLine,
     "initial.q_rest: expected a list of 2 numbers (rad), found a list of 3 items"},
    {"q_rest_string", "q_rest: [0.1, 0.1]", "q_rest: [0.1, rest]", kInitialLine,
     "initial.q_rest[1]: expected a number (rad), found 'rest'"},
    {"q_rest_with_q", "  at: reference\n", "  q: [0, 0]\n", kInitialLine,
     "initial.q_rest: expected either at: reference (with elbow, velocity) or an explicit q (with "
     "dq), found q_rest together with q"},
    {"q_rest_misspelt", "q_rest:", "q_rst:", kInitialLine,
     "initial.q_rst: unknown key, expected one of at, standoff, elbow, velocity, q_rest, q, dq (did you mean "
     "'q_rest'?)"},
    {"q_rest_panda_short", "q_rest: [0.1, 0.1, 0.1, -0.1, 0.1, 0.1, 0.1]", "q_rest: [0, 0]",
     kInitialLine, "initial.q_rest: expected a list of 7 numbers (rad), found a list of 2 items",
     &kPanda},
};

std::string with_dir(std::string s, const std::string& dir) {
  for (std::size_t pos = s.find("{dir}"); pos != std::string::npos; pos = s.find("{dir}")) {
    s.replace(pos, 5, dir);
  }
  return s;
}

class BadUrdfKey : public ::testing::TestWithParam<Bad> {};

TEST_P(BadUrdfKey, IsOneLineAtTheKey) {
  const Bad& b = GetParam();
  const Folder folder;
  const std::string base = scenario_text(*b.arm);
  ASSERT_NE(base.find(b.find), std::string::npos) << b.find;
  const std::string text = replace_once(base, b.find, with_dir(b.replace, folder.dir()));
  const std::string error = error_of(folder, text);
  EXPECT_EQ(error,
            fmt::format("{}:{}: {}", folder.scenario(), b.line, with_dir(b.message, folder.dir())));
}

INSTANTIATE_TEST_SUITE_P(Keys, BadUrdfKey, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- trajectory.orientation (a pose task's) -----------------------------------------------------

// `{mode: normal}` (the default) or `{mode: fixed, rpy}`; only with a pose task; every problem one
// line at its key (the map is on line 24, after angular_velocity)
TEST(UrdfLoader, TrajectoryOrientation) {
  const Folder folder;
  const auto with = [&](const std::string& task, const std::string& orientation) {
    return replace_once(scenario_text(kPanda, task), "  angular_velocity: 1.0\n",
                        "  angular_velocity: 1.0\n  orientation: " + orientation + "\n");
  };
  folder.write("scenario.yaml", with("pose", "{mode: fixed, rpy: [3.14159, 0, 0.5]}"));
  Scenario s = load_scenario(folder.scenario());
  EXPECT_EQ(s.trajectory.orientation.mode, OrientationMode::kFixed);
  EXPECT_EQ(s.trajectory.orientation.rpy, (std::vector<double>{3.14159, 0.0, 0.5}));
  folder.write("scenario.yaml", with("pose", "{mode: normal}"));
  s = load_scenario(folder.scenario());
  EXPECT_EQ(s.trajectory.orientation.mode, OrientationMode::kNormal);
  folder.write("scenario.yaml", scenario_text(kPanda, "pose"));
  EXPECT_EQ(load_scenario(folder.scenario()).trajectory.orientation.mode, OrientationMode::kNormal);

  const std::string at = folder.scenario() + ":24: trajectory.orientation";
  EXPECT_EQ(error_of(folder, with("position", "{mode: fixed, rpy: [0, 0, 0]}")),
            at + ": expected orientation only with robot.task: pose (no other task holds the "
                 "tool's orientation), found it with robot.task: position");
  EXPECT_EQ(error_of(folder, with("pose", "fixed")),
            at + ": expected a map with mode (normal or fixed) and, for fixed, rpy (rad), found "
                 "'fixed'");
  EXPECT_EQ(error_of(folder, with("pose", "{rpy: [0, 0, 0]}")),
            at + ".mode: expected one of normal, fixed, found nothing (missing key)");
  EXPECT_EQ(error_of(folder, with("pose", "{mode: fixd}")),
            at + ".mode: expected one of normal, fixed, found 'fixd' (did you mean 'fixed'?)");
  EXPECT_EQ(error_of(folder, with("pose", "{mode: fixed}")),
            at + ".rpy: expected a list of 3 numbers (rad), found nothing (missing key)");
  EXPECT_EQ(error_of(folder, with("pose", "{mode: fixed, rpy: [0, 0]}")),
            at + ".rpy: expected a list of 3 numbers (rad), found a list of 2 items");
  EXPECT_EQ(error_of(folder, with("pose", "{mode: normal, rpy: [0, 0, 0]}")),
            at + ".rpy: expected rpy only with mode fixed (set trajectory.orientation.mode: "
                 "fixed), found it with mode normal");
  EXPECT_EQ(error_of(folder, with("pose", "{mode: fixed, rpy: [0, 0, 0], axis: z}")),
            at + ".axis: unknown key, expected one of mode, rpy");
}

// ---- plant of a urdf robot ------------------------------------------------------------------------

TEST(UrdfLoader, PlantErrors) {
  const Folder folder;
  const std::string text = scenario_text(kPanda, "pose");
  const int plant_line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  const std::string src = folder.scenario() + ":" + std::to_string(plant_line + 1) + ": ";
  const std::string keys = "engine, file, tool, payload, gravity, joint_dynamics";
  EXPECT_EQ(error_of(folder, text + "plant:\n  base: panda_link1\n"),
            src + "plant.base: unknown key, expected one of " + keys +
                " (the plant always has robot.type, robot.base, robot.tip and robot.task)");
  EXPECT_EQ(error_of(folder, text + "plant:\n  masses: [1, 1]\n"),
            src + "plant.masses: unknown key, expected one of " + keys);
  EXPECT_EQ(error_of(folder, text + "plant: {}\n"),
            folder.scenario() + ":" + std::to_string(plant_line) +
                ": plant: expected at least one of " + keys +
                " (the robot keys to change), found an empty map");
  EXPECT_EQ(error_of(folder, text + "plant:\n  file: arms/nope.urdf\n"),
            src + "plant.file: expected a URDF file, found no such file '" + folder.dir() +
                "/arms/nope.urdf'");
  // another arm: the robot's links are not in it
  EXPECT_EQ(error_of(folder, text + "plant:\n  file: arms/planar_2link.urdf\n"),
            src + "plant.file: robot.base (the plant's, taken from robot): expected one of the "
                  "URDF's links (base, link1, link2, tool), found 'panda_link0'");
  // the same links, another number of moving joints (joint 2 fixed)
  folder.write("arms/chain3.urdf", Folder::chain_urdf(3));
  folder.write("arms/chain3_fixed.urdf", Folder::chain_urdf(3, 2));
  std::string chain = replace_once(text, "arms/panda.urdf", "arms/chain3.urdf");
  chain = replace_once(chain, "base: panda_link0", "base: l0");
  chain = replace_once(chain, "tip: panda_link8", "tip: l3");
  chain = replace_once(chain, "q_rest: [0.1, 0.1, 0.1, -0.1, 0.1, 0.1, 0.1]", "q_rest: [0, 0, 0]");
  EXPECT_EQ(error_of(folder, chain + "plant:\n  file: arms/chain3_fixed.urdf\n"),
            src + "plant.file: expected a URDF whose chain robot.base -> robot.tip ('l0' -> 'l3') "
                  "has 3 moving joints like robot.file's, found 2 in '" +
                folder.dir() + "/arms/chain3_fixed.urdf'");
  EXPECT_EQ(error_of(folder, chain + "plant:\n  file: arms/chain3_fixed.urdf\n"),
            error_of(folder, chain + "plant:\n  file: arms/../arms/chain3_fixed.urdf\n"));
  EXPECT_EQ(error_of(folder, text + "plant:\n  payload: {mass: -1}\n"),
            src + "plant.payload.mass: expected a number > 0 (kg), found -1");
  EXPECT_EQ(error_of(folder, text + "plant:\n  gravity: [0, 0]\n"),
            src + "plant.gravity: expected a list of 3 numbers (m/s^2), found a list of 2 items");
}

// a robot without payload: a plant's payload needs its mass
TEST(UrdfLoader, PlantPayloadWithoutRobotPayloadNeedsAMass) {
  const Folder folder;
  std::string text = replace_once(
      scenario_text(kPanda, "pose"),
      "  payload: {mass: 0.5, com: [0, 0, 0.01], inertia: [1.0e-3, 1.0e-3, 1.0e-3, 0, 0, 0]}\n",
      "");
  const int plant_line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_EQ(error_of(folder, text + "plant:\n  payload: {com: [0, 0, 0.1]}\n"),
            folder.scenario() + ":" + std::to_string(plant_line + 1) +
                ": plant.payload.mass: expected a number > 0 (kg), found nothing (missing key)");
}

}  // namespace
}  // namespace fuzzyforce
