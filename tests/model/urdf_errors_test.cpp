// a user's URDF refused with the real reason, one line naming the file, the element and what was
// expected: urdfdom's own words for what it refuses, unexpanded xacro, the joints between base and
// tip (too many, a mimic joint), a link's mass and inertia; and every shipped URDF still loads
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

const std::string kLimit = R"(<limit lower="-3" upper="3" effort="10" velocity="1"/>)";
const std::string kInertia = R"(<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>)";

// l0 -j1-> l1 -j2-> l2 -f3 (fixed)-> l3: two revolute joints about z, 1 kg links
struct Chain {
  std::string j1_limit = kLimit;
  std::string j2_extra;  // inside joint j2 (a <mimic>)
  std::string l1_mass = "1";
  std::string l1_inertia = kInertia;
  std::string extra;  // before </robot>
  std::string head = R"(<robot name="arm">)";

  std::string text() const {
    return head + R"(
  <link name="l0"/>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/>)" +
           j1_limit + R"(</joint>
  <link name="l1"><inertial><mass value=")" + l1_mass + R"("/>)" + l1_inertia + R"(</inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/>)" + kLimit + j2_extra + R"(</joint>
  <link name="l2"><inertial><mass value="1"/>)" + kInertia + R"(</inertial></link>
  <joint name="f3" type="fixed"><parent link="l2"/><child link="l3"/><origin xyz="0.1 0 0"/></joint>
  <link name="l3"/>
)" + extra + "</robot>\n";
  }
};

UrdfChainOptions options(const std::string& tip = "l3") {
  UrdfChainOptions o;
  o.base = "l0";
  o.tip = tip;
  return o;
}

// the one line parse_urdf_chain throws for `xml` named "arm.urdf"
std::string refusal(const std::string& xml, const std::string& source = "arm.urdf",
                    const UrdfChainOptions& o = options()) {
  try {
    parse_urdf_chain(xml, source, o);
  } catch (const SpecError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind(source + ": ", 0), 0u) << "names the file: " << what;
    return what;
  }
  ADD_FAILURE() << "not refused: " << xml;
  return {};
}

TEST(UrdfErrors, TheTemplateChainLoads) {
  const ChainDescription d = parse_urdf_chain(Chain{}.text(), "arm.urdf", options());
  ASSERT_EQ(d.joints.size(), 2u);
  EXPECT_EQ(d.joints[0].name, "j1");
  EXPECT_EQ(d.joints[1].body.mass, 1.0);  // l3 massless, merged into l2
  EXPECT_NO_THROW(SerialChain{d});
}

// ---- urdfdom's reasons (urdfdom 3.0.1's words, as it logs them through console_bridge) ----------

TEST(UrdfErrors, TwoRootLinksInUrdfdomsWords) {
  Chain c;
  c.extra = R"(  <link name="stray"/>)" "\n";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: expected a URDF robot description, found text urdfdom cannot parse "
            "(urdfdom: Failed to find root link: Two root links found: [l0] and [stray])");
}

TEST(UrdfErrors, RevoluteJointWithoutLimit) {
  Chain c;
  c.j1_limit = "";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: expected a URDF robot description, found text urdfdom cannot parse "
            "(urdfdom: Joint [j1] is of type REVOLUTE but it does not specify limits; joint xml is "
            "not initialized correctly)");
}

TEST(UrdfErrors, LimitWithoutEffort) {
  Chain c;
  c.j1_limit = R"(<limit lower="-3" upper="3" velocity="1"/>)";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: expected a URDF robot description, found text urdfdom cannot parse "
            "(urdfdom: joint limit: no effort; Could not parse limit element for joint [j1]; joint "
            "xml is not initialized correctly)");
}

TEST(UrdfErrors, NotXmlAtAll) {
  EXPECT_EQ(refusal("this is not a robot description\n"),
            "arm.urdf: expected a URDF robot description, found text urdfdom cannot parse "
            "(urdfdom: Error document empty.)");
}

// the capture is for the call only: a good file after a bad one loads, and a bad one after a good
// one has its own reason, not the earlier one's
TEST(UrdfErrors, EachParseHasItsOwnReason) {
  Chain c;
  c.j1_limit = "";
  const std::string first = refusal(c.text());
  EXPECT_NO_THROW(parse_urdf_chain(Chain{}.text(), "arm.urdf", options()));
  c = Chain{};
  c.extra = R"(  <link name="stray"/>)" "\n";
  const std::string second = refusal(c.text());
  EXPECT_EQ(second.find("does not specify limits"), std::string::npos) << second;
  EXPECT_NE(first.find("does not specify limits"), std::string::npos) << first;
}

// a loop of joints (the fuzzer's find: urdfdom refuses it but leaks the links it linked up) is
// refused before urdfdom reads it, naming the joints around the loop
TEST(UrdfErrors, ALoopOfJointsIsRefusedNamingIt) {
  Chain c;
  c.extra = R"(  <joint name="back" type="fixed"><parent link="l3"/><child link="l0"/></joint>)" "\n";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: expected a URDF robot description (its links a tree), found joints that "
            "close a loop: back (l3 -> l0), f3 (l2 -> l3), j2 (l1 -> l2), j1 (l0 -> l1)");
  // a loop in a comment is none
  c.extra = "  <!-- " + c.extra + " -->\n";
  EXPECT_NO_THROW(parse_urdf_chain(c.text(), "arm.urdf", options()));
  // a joint from a link to itself (the fuzzer's second find), and a link with two parent joints
  c.extra = R"(  <joint name="self" type="fixed"><parent link="l2"/><child link="l2"/></joint>)" "\n";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: expected a URDF robot description (its links a tree), found joints that "
            "close a loop: self (l2 -> l2)");
  c.extra = R"(  <link name="side"/><joint name="again" type="fixed"><parent link="side"/><child link="l2"/></joint>)" "\n";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: expected a URDF robot description (its links a tree), found link l2 the "
            "child of two joints, j2 and again");
}

// ---- xacro ---------------------------------------------------------------------------------------

TEST(UrdfErrors, XacroFileByItsName) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("ff_urdf_errors_" + std::to_string(rd()));
  fs::create_directories(dir);
  const std::string file = (dir / "arm.urdf.xacro").string();
  std::ofstream(file) << Chain{}.text();  // even valid URDF inside: the name says xacro
  std::string what;
  try {
    read_urdf_chain(file, options());
  } catch (const SpecError& e) {
    what = e.what();
  }
  fs::remove_all(dir);
  EXPECT_EQ(what, file + ": expected a URDF robot description (run `xacro " + file + " > " +
                      (dir / "arm.urdf").string() +
                      "` first), found unexpanded xacro (a file name ending in .xacro)");
}

TEST(UrdfErrors, XacroElementsInARobot) {
  // urdfdom itself would read this one, skipping what it does not know
  Chain c;
  c.head = R"(<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">)";
  c.extra = R"(  <xacro:property name="reach" value="0.1"/>)" "\n";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: expected a URDF robot description (run `xacro arm.urdf > "
            "arm.expanded.urdf` first), found unexpanded xacro (a <xacro:property> element)");
  c.extra = "";
  EXPECT_EQ(refusal(c.text(), "robot.xacro"),
            "robot.xacro: expected a URDF robot description (run `xacro robot.xacro > "
            "robot.urdf` first), found unexpanded xacro (a file name ending in .xacro)");
  // the namespace alone is no sign: xacro's own output keeps it on <robot> (vendors' expanded
  // URDFs, e.g. example-robot-data's panda.urdf, start <robot name="panda" xmlns:xacro=...>)
  EXPECT_NO_THROW(parse_urdf_chain(c.text(), "arm.urdf", options()));
  // a comment that mentions xacro (as xacro's own output does) is no sign
  c.head = "<!-- generated by xacro from arm.urdf.xacro; do not edit <xacro:macro> -->\n"
           R"(<robot name="arm">)";
  EXPECT_NO_THROW(parse_urdf_chain(c.text(), "arm.urdf", options()));
}

// ---- the joints between base and tip -------------------------------------------------------------

// base l0, `n` revolute joints j1..jn, a fixed joint f after every third link; joint `mimic`
// (0: none) a mimic of the joint before it
std::string long_chain(int n, int mimic = 0) {
  std::string s = "<robot name=\"long\">\n  <link name=\"l0\"/>\n";
  std::string parent = "l0";
  for (int i = 1; i <= n; ++i) {
    s += "  <joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/>" +
         kLimit;
    if (i == mimic) s += "<mimic joint=\"j" + std::to_string(i - 1) + "\" multiplier=\"-1\" offset=\"0.5\"/>";
    s += "</joint>\n  <link name=\"l" + std::to_string(i) + "\"><inertial><mass value=\"1\"/>" + kInertia +
         "</inertial></link>\n";
    parent = "l" + std::to_string(i);
    if (i % 3 == 0) {
      s += "  <joint name=\"f" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"m" + std::to_string(i) + "\"/></joint>\n  <link name=\"m" +
           std::to_string(i) + "\"/>\n";
      parent = "m" + std::to_string(i);
    }
  }
  return s + "</robot>\n";
}

TEST(UrdfErrors, TooManyJointsAreCountedAndNamed) {
  EXPECT_EQ(refusal(long_chain(8), "long.urdf", options("l8")),
            "long.urdf: robot.tip: expected at most 7 moving joints from base to tip, found 8 (j1, "
            "j2, j3, j4, j5, j6, j7, j8; fixed, not counted: f3, f6)");
  EXPECT_EQ(refusal(long_chain(9, 5), "long.urdf", options("m9")),
            "long.urdf: robot.tip: expected at most 7 moving joints from base to tip, found 9 (j1, "
            "j2, j3, j4, j5, j6, j7, j8, j9; mimic: j5 of j4; fixed, not counted: f3, f6, f9)");
  // seven, through two fixed joints, is a chain
  const ChainDescription d = parse_urdf_chain(long_chain(7), "long.urdf", options("l7"));
  EXPECT_EQ(d.joints.size(), 7u);
}

TEST(UrdfErrors, AChainThroughAMimicJointIsRefused) {
  Chain c;
  c.j2_extra = R"(<mimic joint="j1" multiplier="2" offset="0.1"/>)";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: robot: joint 'j2' on the path from base to tip: expected an independent "
            "joint, found a mimic of joint 'j1' (q = 2 q_j1 + 0.1), which fuzzyforce does not "
            "follow: end the chain before it");
  // a chain that ends before it is fine: the mimic joint is off the path
  const ChainDescription d = parse_urdf_chain(c.text(), "arm.urdf", options("l1"));
  EXPECT_EQ(d.joints.size(), 1u);
}

// ---- mass and inertia ------------------------------------------------------------------------------

TEST(UrdfErrors, NegativeMassNamesTheLink) {
  Chain c;
  c.l1_mass = "-1";
  EXPECT_EQ(refusal(c.text()), "arm.urdf: robot: link 'l1': expected a mass >= 0 (kg), found -1");
  // massless links and a massless point at the tip stay accepted, as before
  c.l1_mass = "0";
  c.l1_inertia = R"(<inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/>)";
  EXPECT_NO_THROW(SerialChain{parse_urdf_chain(c.text(), "arm.urdf", options())});
}

TEST(UrdfErrors, InertiaNotPositiveSemidefiniteNamesTheLink) {
  Chain c;
  // about z: a negative principal moment
  c.l1_inertia = R"(<inertia ixx="0.01" iyy="0.01" izz="-0.01" ixy="0" ixz="0" iyz="0"/>)";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: robot: link 'l1': expected an inertia tensor about the centre of mass with "
            "principal moments >= 0, each at most the sum of the other two (kg m^2), found "
            "principal moments (-0.01, 0.01, 0.01): not positive semidefinite");
  // every diagonal entry positive, but an off-diagonal one too large: eigenvalues 0.03, 0.01, -0.01
  c.l1_inertia = R"(<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0.02" ixz="0" iyz="0"/>)";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: robot: link 'l1': expected an inertia tensor about the centre of mass with "
            "principal moments >= 0, each at most the sum of the other two (kg m^2), found "
            "principal moments (-0.01, 0.01, 0.03): not positive semidefinite");
}

TEST(UrdfErrors, InertiaViolatingTheTriangleInequalityNamesTheLink) {
  Chain c;
  // positive definite, but Ixx + Iyy < Izz: no mass distribution has these moments
  c.l1_inertia = R"(<inertia ixx="0.01" iyy="0.01" izz="0.03" ixy="0" ixz="0" iyz="0"/>)";
  EXPECT_EQ(refusal(c.text()),
            "arm.urdf: robot: link 'l1': expected an inertia tensor about the centre of mass with "
            "principal moments >= 0, each at most the sum of the other two (kg m^2), found "
            "principal moments (0.01, 0.01, 0.03): 0.03 > 0.01 + 0.01 (no rigid body has them)");
  // the limit cases pass: a flat plate (Izz = Ixx + Iyy), a thin rod (one moment 0)
  c.l1_inertia = R"(<inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/>)";
  EXPECT_NO_THROW(SerialChain{parse_urdf_chain(c.text(), "arm.urdf", options())});
  c.l1_inertia = R"(<inertia ixx="0" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/>)";
  EXPECT_NO_THROW(SerialChain{parse_urdf_chain(c.text(), "arm.urdf", options())});
  // the moments are the tensor's eigenvalues, whatever frame it is written in: the flat plate
  // turned 45 degrees about x (Iyy = Izz = 0.025, Iyz = 0.005) still passes
  c.l1_inertia = R"(<inertia ixx="0.01" iyy="0.025" izz="0.025" ixy="0" ixz="0" iyz="0.005"/>)";
  EXPECT_NO_THROW(SerialChain{parse_urdf_chain(c.text(), "arm.urdf", options())});
}

// a bad link merged through a fixed joint (l3) is named as itself, not as the body it joins
TEST(UrdfErrors, AMergedLinkIsNamedAsItself) {
  std::string text = Chain{}.text();
  text.replace(text.find(R"(<link name="l3"/>)"), 17,
               R"(<link name="l3"><inertial><mass value="-0.5"/>)" + kInertia + "</inertial></link>");
  EXPECT_EQ(refusal(text), "arm.urdf: robot: link 'l3': expected a mass >= 0 (kg), found -0.5");
}

// ---- every shipped URDF still loads ------------------------------------------------------------

struct Shipped {
  const char* file;
  const char* base;
  const char* tip;
  int dof;
};

TEST(UrdfErrors, EveryShippedUrdfLoads) {
  const Shipped shipped[] = {{"robots/planar_2link.urdf", "base", "tool", 2},
                             {"robots/ur5e.urdf", "base_link", "tool0", 6},
                             {"robots/panda.urdf", "panda_link0", "panda_link8", 7}};
  // the list is every .urdf under robots/
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(fs::path(FF_SOURCE_DIR) / "robots")) {
    if (e.path().extension() == ".urdf") found.push_back("robots/" + e.path().filename().string());
  }
  EXPECT_EQ(found.size(), std::size(shipped));
  for (const Shipped& s : shipped) {
    EXPECT_NE(std::find(found.begin(), found.end(), s.file), found.end()) << s.file;
    UrdfChainOptions o;
    o.base = s.base;
    o.tip = s.tip;
    const std::string path = (fs::path(FF_SOURCE_DIR) / s.file).string();
    ChainDescription d;
    ASSERT_NO_THROW(d = read_urdf_chain(path, o)) << s.file;
    EXPECT_EQ(static_cast<int>(d.joints.size()), s.dof) << s.file;
    EXPECT_NO_THROW(SerialChain{d}) << s.file;
  }
}

}  // namespace
}  // namespace fuzzyforce
