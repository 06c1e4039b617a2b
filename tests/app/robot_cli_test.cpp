// fuzzyforce robot end to end: the card of the shipped planar arm against the paper's numbers
// (two 0.6 m links of 0.1 kg: reach 1.2 m, moving mass 0.2 kg, the tool on the x axis at q = 0)
// and against its URDF's text (names, limits); the Panda's moving mass summed from its text and
// its joint 4, whose range excludes 0; --check on a chain the simulator would refuse; bad input
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <string>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace fuzzyforce {
namespace {

using testing::run_cli;

std::string robot(const std::string& name) { return std::string(FF_SOURCE_DIR) + "/robots/" + name; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// attribute `attr` of the first `tag` after `from` in `text`
double attribute(const std::string& text, const std::string& from, const std::string& tag,
                 const std::string& attr) {
  const std::size_t at = text.find(from);
  const std::size_t element = text.find("<" + tag, at);
  const std::size_t key = text.find(" " + attr + "=\"", element);
  EXPECT_TRUE(at != std::string::npos && element != std::string::npos && key != std::string::npos)
      << from << " " << tag << " " << attr;
  return std::stod(text.substr(key + attr.size() + 3));
}

YAML::Node card(const std::string& args) {
  const testing::CliResult r = run_cli("robot " + args);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return YAML::Load(r.out);
}

TEST(RobotCli, PlanarArmCardHasThePapersNumbers) {
  const std::string file = robot("planar_2link.urdf");
  const YAML::Node c = card(file + " --base base --tip tool");
  const std::string text = read_text(file);
  EXPECT_EQ(c["dof"].as<int>(), 2);
  ASSERT_EQ(c["joints"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const YAML::Node j = c["joints"][static_cast<std::size_t>(i)];
    const std::string name = "joint" + std::to_string(i + 1);
    const std::string at = "<joint name=\"" + name + "\"";
    EXPECT_EQ(j["name"].as<std::string>(), name);
    EXPECT_EQ(j["type"].as<std::string>(), "revolute");
    for (const char* key : {"lower", "upper", "velocity", "effort"}) {
      EXPECT_EQ(j[key].as<double>(), attribute(text, at, "limit", key)) << name << " " << key;
    }
  }
  EXPECT_NEAR(c["mass_kg"].as<double>(), 0.2, 1e-15);
  // the largest distance is the stretched arm, l1 + l2; the samples come within 1e-4 of it
  EXPECT_LE(c["reach_m"].as<double>(), 1.2 + 1e-12);
  EXPECT_GT(c["reach_m"].as<double>(), 1.2 - 1e-4);
  EXPECT_NEAR(c["reach_bound_m"].as<double>(), 1.2, 1e-12);
  const YAML::Node p = c["tip_position_at_zero"];
  EXPECT_NEAR(p[0].as<double>(), 1.2, 1e-12);
  EXPECT_NEAR(p[1].as<double>(), 0.0, 1e-12);
  for (int a = 0; a < 3; ++a) {
    const YAML::Node axis = c["tip_axes_at_zero"][std::string(1, "xyz"[a])];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(axis[k].as<double>(), a == k ? 1.0 : 0.0, 1e-12);
  }
  EXPECT_EQ(c["mimic"].size(), 0u);
  EXPECT_EQ(c["refusals"].size(), 0u);
  ASSERT_EQ(c["warnings"].size(), 1u);  // two joints: no pose task
  EXPECT_NE(c["warnings"][0].as<std::string>().find("2 joints: a pose task"), std::string::npos);
  EXPECT_EQ(run_cli("robot " + file + " --base base --tip tool --check").code, 0);
}

TEST(RobotCli, PandaMassAndTheRangeThatExcludesZero) {
  const std::string file = robot("panda.urdf");
  const YAML::Node c = card(file + " --base panda_link0 --tip panda_link8");
  const std::string text = read_text(file);
  double mass = 0.0;
  for (int i = 1; i <= 7; ++i) {
    mass += attribute(text, "<link name=\"panda_link" + std::to_string(i) + "\"", "mass", "value");
  }
  EXPECT_NEAR(c["mass_kg"].as<double>(), mass, 1e-12);
  EXPECT_EQ(c["dof"].as<int>(), 7);
  // joint 4's range [-3.0718, -0.0698] excludes q = 0
  bool warned = false;
  for (const auto& w : c["warnings"]) {
    warned = warned || w.as<std::string>().find("joint 'panda_joint4': q = 0 is outside its limits "
                                                "[-3.0718, -0.0698]") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  EXPECT_LT(c["reach_m"].as<double>(), c["reach_bound_m"].as<double>());
}

TEST(RobotCli, CheckRefusesAChainWithAMasslessJoint) {
  const testing::TempDir dir;
  // j2's child has no inertial: nothing turns about j2, M is singular
  const std::string file = dir.write("arm.urdf", R"(<robot name="arm">
  <link name="l0"/>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="l1"><inertial><origin xyz="0.2 0 0"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/>
    <axis xyz="0 0 1"/></joint>
  <link name="l2"/>
</robot>
)");
  const testing::CliResult r = run_cli("robot " + file + " --base l0 --tip l2 --check");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("refused: " + file + ": the inertia matrix M(q) is singular (joint 'j2' "
                       "moves no mass or inertia about its axis)"),
            std::string::npos)
      << r.err;
  const YAML::Node c = YAML::Load(r.out);
  EXPECT_EQ(c["joints"][1]["type"].as<std::string>(), "continuous");
  EXPECT_TRUE(c["joints"][1]["lower"].IsNull());
  EXPECT_TRUE(c["joints"][1]["effort"].IsNull());
  // without --check the card is printed and the command succeeds
  EXPECT_EQ(run_cli("robot " + file + " --base l0 --tip l2").code, 0);
}

TEST(RobotCli, BadInputIsOneLineAndExitTwo) {
  const testing::CliResult tip = run_cli("robot " + robot("panda.urdf") + " --base panda_link0 --tip hand");
  EXPECT_EQ(tip.code, 2);
  EXPECT_NE(tip.err.find("--tip: expected one of the URDF's links"), std::string::npos) << tip.err;
  EXPECT_EQ(std::count(tip.err.begin(), tip.err.end(), '\n'), 1) << tip.err;
  EXPECT_EQ(run_cli("robot " + robot("panda.urdf") + " --base panda_link0").code, 2);
  const testing::CliResult scenario = run_cli(
      "robot " + std::string(FF_SOURCE_DIR) + "/scenarios/panda-plane-circle.yaml --base a --tip b");
  EXPECT_EQ(scenario.code, 2);
  EXPECT_NE(scenario.err.find("expected a URDF file"), std::string::npos) << scenario.err;
}

}  // namespace
}  // namespace fuzzyforce
