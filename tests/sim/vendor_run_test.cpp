// vendors' arm descriptions as published (tests/data/vendors/*/SOURCE.md) on the shipped plane
// scenario (panda-plane-circle: a circle of 0.1 m on a plane tilted 10 degrees, 10 N): each runs
// and keeps contact after the start (metrics from 0.5 s). The iiwa 14 to its iiwa_link_ee, whose
// z axis is across the flange, is refused with the axis that works, and runs with it; the Gen3
// runs from Kinova's home posture with its own effort limits (9 N m wrists), where a single IK
// try from that posture lost the reference at t = 0.578 s before the multi-start search.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {
namespace {

const std::string kDir = FF_SOURCE_DIR;

Scenario plane(const std::string& urdf, const std::vector<std::string>& sets) {
  std::vector<Override> overrides{parse_override("robot.file=" + kDir + "/tests/data/vendors/" + urdf),
                                  parse_override("simulation.duration=1.5")};
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  return load_scenario(kDir + "/scenarios/panda-plane-circle.yaml", overrides);
}

void expect_contact_kept(const Scenario& sc, const std::string& name) {
  const Metrics m = run_scenario(sc);
  ASSERT_TRUE(m.ok) << name << ": " << m.failure;
  EXPECT_EQ(m.contact_lost_s, 0.0) << name;
  EXPECT_EQ(m.separations, 0) << name;
  EXPECT_GT(m.min_normal_force_N, 5.0) << name;  // f_dm = 10 N
  EXPECT_LT(m.max_normal_force_N, 12.0) << name;  // f_max
  EXPECT_GT(m.max_joint_speed_ratio, 0.0) << name;
  EXPECT_LT(m.max_joint_speed_ratio, 1.0) << name;
}

TEST(VendorRun, ExampleRobotDataPanda) {
  expect_contact_kept(plane("panda/panda.urdf", {"robot.base=panda_link0", "robot.tip=panda_link8",
                                                 "actuators.torque_limits=urdf"}),
                      "panda");
}

TEST(VendorRun, ExampleRobotDataUr5) {
  expect_contact_kept(plane("ur5/ur5_robot.urdf",
                            {"robot.base=base_link", "robot.tip=tool0",
                             "initial.q_rest=[0, -1.57, 1.57, -1.57, -1.57, 0]",
                             "actuators.torque_limits=urdf"}),
                      "ur5");
}

TEST(VendorRun, Iiwa14ToItsEeLinkSaysWhichApproachAxisAndRunsWithIt) {
  const std::vector<std::string> base{"robot.base=iiwa_link_0", "robot.tip=iiwa_link_ee",
                                      "initial.q_rest=[0, 0.5, 0, -1.2, 0, 0.9, 0]"};
  std::string what;
  try {
    Simulator sim(plane("iiwa14/iiwa14.urdf", base));
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("initial.at: the reference at t = 0, (0.5, 0.1, 0.3) m, is out of reach of "
                      "the arm with the tool along the surface normal"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("set robot.tool.approach_axis: x"), std::string::npos) << what;
  // iiwa_link_ee's x axis is the flange's: the 10 cm tool along it
  std::vector<std::string> sets = base;
  sets.push_back("robot.tool={xyz: [0.1, 0, 0], approach_axis: x}");
  sets.push_back("actuators.torque_limits=urdf");
  expect_contact_kept(plane("iiwa14/iiwa14.urdf", sets), "iiwa14");
}

TEST(VendorRun, Gen3FromKinovasHomePostureWithItsEffortLimits) {
  // the "home" group state of ros_kortex's kortex_move_it_config gen3.srdf.xacro (7 DoF)
  const Scenario sc = plane("gen3/gen3.urdf", {"robot.base=base_link", "robot.tip=end_effector_link",
                                               "initial.q_rest=[0, 0.26, 3.14, -2.27, 0, 0.96, 1.57]",
                                               "actuators.torque_limits=urdf"});
  ASSERT_EQ(sc.actuators.torque_limits, (std::vector<double>{39, 39, 39, 39, 9, 9, 9}));
  expect_contact_kept(sc, "gen3");
}

}  // namespace
}  // namespace fuzzyforce
