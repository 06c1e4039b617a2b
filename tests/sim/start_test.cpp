// the start of a run (sim/start.hpp): the approach axis robot.tool.approach_axis (its rotation,
// its meaning: approach_axis a equals the tool frame turned so that its z axis is a; its
// suggestion when only another axis reaches) and the residual the workspace check reports
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "fuzzyforce/sim/start.hpp"
#include "support/temp_dir.hpp"

namespace fuzzyforce {
namespace {

const std::string kDir = FF_SOURCE_DIR;

Scenario load(const std::string& path, const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  return load_scenario(path, overrides);
}

std::string build_error(const Scenario& sc) {
  try {
    Simulator sim(sc);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Start, ApproachRotationTakesEachAxisOntoZ) {
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(),  Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitX(),
                                  -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
  ASSERT_EQ(approach_axes().size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const Eigen::Matrix3d Q = approach_rotation(approach_axes()[i]);
    EXPECT_EQ(Q * axes[i], Eigen::Vector3d::UnitZ()) << approach_axes()[i];
    EXPECT_EQ(Q.determinant(), 1.0) << approach_axes()[i];
    EXPECT_EQ((Q * Q.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0);
  }
  EXPECT_EQ(approach_rotation("z"), Eigen::Matrix3d::Identity());
}

// approach_axis: x on the tool frame R is the run with approach_axis z on the tool frame R Q^T
// (rpy [0, pi/2, 0]: Ry(pi/2) = Q^T for x), whose z axis is R's x axis: the same target frame of
// the flange, the same orientation error, so the same run (to the rounding of cos(pi/2))
TEST(Start, ApproachAxisIsTheToolFrameTurned) {
  const std::string file = kDir + "/scenarios/panda-plane-circle.yaml";
  const std::vector<std::string> base{"simulation.duration=0.3", "metrics.from=0"};
  std::vector<std::string> a = base, b = base;
  a.push_back("robot.tool={xyz: [0.0, 0.0, 0.1], approach_axis: x}");
  b.push_back("robot.tool={xyz: [0.0, 0.0, 0.1], rpy: [0.0, 1.5707963267948966, 0.0]}");
  const Scenario sa = load(file, a), sb = load(file, b);
  EXPECT_EQ(sa.robot.approach_axis, "x");
  const Simulator sim_a(sa), sim_b(sb);
  const VectorQ qa = sim_a.sample().q, qb = sim_b.sample().q;
  EXPECT_LT((qa - qb).norm(), 1e-9);
  // the flange is turned from the approach z start: the tool's x axis now points into the part
  const Simulator sim_z(load(file, base));
  EXPECT_GT((qa - sim_z.sample().q).norm(), 0.1);
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  sim_a.plant().tool_frame(qa, p, R);
  const Eigen::Vector3d inward(-0.17364817766693033, 0.0, -0.984807753012208);
  EXPECT_NEAR(R.col(0).dot(inward), 1.0, 1e-9);
  const Metrics ma = run_scenario(sa), mb = run_scenario(sb);
  ASSERT_TRUE(ma.ok && mb.ok) << ma.failure << mb.failure;
  const auto va = ma.numeric(), vb = mb.numeric();
  for (std::size_t i = 0; i < va.size(); ++i) {
    if (va[i].first == "wall_time_s") continue;
    EXPECT_NEAR(va[i].second, vb[i].second, 1e-6 * (1.0 + std::abs(vb[i].second))) << va[i].first;
  }
}

TEST(Start, ApproachAxisIsForAPoseTaskOfTheRobot) {
  const std::string planar = kDir + "/scenarios/huang2003-urdf.yaml";
  std::string what;
  try {
    load(planar, {"robot.tool={approach_axis: x}"});
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("robot.tool.approach_axis (from --set): expected no approach_axis: only a pose task "
                      "holds a tool axis along the normal, found approach_axis: x with "
                      "robot.task: planar"),
            std::string::npos)
      << what;
  what.clear();
  try {
    load(kDir + "/scenarios/panda-plane-circle.yaml", {"robot.tool={approach_axis: w}"});
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("robot.tool.approach_axis (from --set): expected one of x, y, z, -x, -y, -z"),
            std::string::npos)
      << what;
}

// a gantry of three prismatic joints (x, y, z) carrying three revolute joints about z: six
// joints (as many as a pose task's rows), but the tool frame is always Rz(q4 + q5 + q6), so its
// z axis can never point down into the part below the plane z = 0, while its -z axis always does
std::string gantry_urdf() {
  std::string s = "<robot name=\"gantry\">\n  <link name=\"base\"/>\n";
  const char* axes[] = {"1 0 0", "0 1 0", "0 0 1", "0 0 1", "0 0 1", "0 0 1"};
  for (int i = 0; i < 6; ++i) {
    s += fmt::format(
        "  <joint name=\"j{0}\" type=\"{1}\"><parent link=\"{2}\"/><child link=\"l{0}\"/>"
        "<origin xyz=\"{3} 0 0\"/><axis xyz=\"{4}\"/>"
        "<limit lower=\"-1\" upper=\"1\" effort=\"100\" velocity=\"1\"/></joint>\n"
        "  <link name=\"l{0}\"><inertial><origin xyz=\"0.05 0 0\"/><mass value=\"1\"/>"
        "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
        "</inertial></link>\n",
        i + 1, i < 3 ? "prismatic" : "revolute", i == 0 ? std::string("base") : fmt::format("l{}", i),
        i < 3 ? "0" : "0.1", axes[i]);
  }
  return s + "</robot>\n";
}

TEST(Start, AStartOutOfReachSaysWhichApproachAxisReaches) {
  const testing::TempDir dir;
  dir.write("gantry.urdf", gantry_urdf());
  std::ifstream in(kDir + "/scenarios/panda-plane-circle.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string path = dir.write("scenario.yaml", ss.str());
  const std::vector<std::string> sets{
      "robot.file=gantry.urdf",      "robot.base=base",
      "robot.tip=l6",                "robot.tool={xyz: [0.1, 0.0, 0.0]}",
      "surface.point=[0.5, 0, 0]",   "surface.normal=[0, 0, 1]",
      "trajectory.center=[0.5, 0, 0]", "trajectory.normal=[0, 0, 1]",
      "initial.q_rest=[0.2, 0, 0, 0, 0, 0]"};
  const std::string what = build_error(load(path, sets));
  EXPECT_NE(what.find("initial.at: the reference at t = 0, "), std::string::npos) << what;
  EXPECT_NE(what.find("is out of reach of the arm with the tool along the surface normal: the best "
                      "of 33 starts"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("and 180 deg"), std::string::npos) << what;  // z up, the normal down
  EXPECT_NE(what.find("set robot.tool.approach_axis: -z"), std::string::npos) << what;
  // with it the start is found (whatever the run makes of so singular an arm afterwards)
  std::vector<std::string> minus_z = sets;
  minus_z.push_back("robot.tool={xyz: [0.1, 0.0, 0.0], approach_axis: -z}");
  const std::string again = build_error(load(path, minus_z));
  EXPECT_EQ(again.find("out of reach"), std::string::npos) << again;
}

// the planar arm of huang2003-urdf reaches 1.2 m; a circle around (1.5, 0) of radius 0.1 starts at
// (1.5, 0.1), sqrt(1.5^2 + 0.1^2) - 1.2 = 0.30333 m beyond its reach (the stretched arm, inside
// its +-pi joint ranges, is the nearest posture)
TEST(Start, TheWorkspaceCheckGivesTheResidual) {
  const Scenario sc = load(kDir + "/scenarios/huang2003-urdf.yaml",
                           {"trajectory.center=[1.5, 0.0]", "trajectory.radius=0.1",
                            "surface.center=[1.5, 0.0]", "surface.radius=0.1"});
  const std::string what = build_error(sc);
  const double residual = std::hypot(1.5, 0.1) - 1.2;
  EXPECT_NE(what.find(fmt::format("trajectory: the reference leaves the arm's workspace at t = 0 s, "
                                  "point (1.5, 0.1) m: the best of 33 starts (initial.q_rest, then "
                                  "postures spread over the joint ranges) comes within {:.3g} mm, "
                                  "no joint at a limit; move or shrink the reference",
                                  1e3 * residual)),
            std::string::npos)
      << what;
}

}  // namespace
}  // namespace fuzzyforce
