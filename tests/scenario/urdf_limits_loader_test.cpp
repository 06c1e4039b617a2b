// the URDF's joint limits kept by a scenario (issue 25): initial.q_rest and initial.q outside the
// position limits refused at their item naming the joint, its value and its range;
// actuators.torque_limits: urdf taking the effort limits; plant.joint_dynamics; the run's
// max_joint_speed_ratio; and a start inside the workpiece refused before the first step. The
// limits the tests expect are read from the URDF text here, not through urdfdom.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "fuzzyforce/sim/timeseries.hpp"
#include "support/one_joint_arm.hpp"
#include "support/temp_dir.hpp"

namespace fuzzyforce {
namespace {

const std::string kDir = FF_SOURCE_DIR;
const std::string kPanda = kDir + "/scenarios/panda-plane-circle.yaml";
const std::string kPandaUrdf = kDir + "/robots/panda.urdf";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// attribute `attr` of the <limit> of joint `joint` in the URDF text
double limit_attribute(const std::string& urdf, const std::string& joint, const std::string& attr) {
  const std::size_t at = urdf.find("<joint name=\"" + joint + "\"");
  const std::size_t limit = urdf.find("<limit", at);
  const std::size_t key = urdf.find(" " + attr + "=\"", limit);
  EXPECT_TRUE(at != std::string::npos && limit != std::string::npos && key != std::string::npos)
      << joint << " " << attr;
  return std::stod(urdf.substr(key + attr.size() + 3));
}

std::string panda_joint(int i) { return "panda_joint" + std::to_string(i + 1); }

// the one-line error of loading `path` with `sets` (each KEY=VALUE), or "(no error)"; the
// "(from --set)" after a key set so is left out
std::string load_error(const std::string& path, const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  try {
    load_scenario(path, overrides);
  } catch (const ScenarioError& e) {
    std::string what = e.what();
    const std::string mark = " (from --set)";
    for (std::size_t at; (at = what.find(mark)) != std::string::npos;) what.erase(at, mark.size());
    return what;
  }
  return "(no error)";
}

Scenario load(const std::string& path, const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  return load_scenario(path, overrides);
}

// the line of `key:` in the file
int line_of(const std::string& path, const std::string& key) {
  std::istringstream in(read_text(path));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(key + ":") != std::string::npos) return n;
  }
  return 0;
}

TEST(UrdfLimitsLoader, QRestOutsideAJointRangeIsRefusedAtItsItem) {
  const std::string urdf = read_text(kPandaUrdf);
  const double lo = limit_attribute(urdf, "panda_joint4", "lower");
  const double hi = limit_attribute(urdf, "panda_joint4", "upper");
  // the iiwa's joint 4 of the issue: a posture just past the Panda's range
  const std::string what =
      load_error(kPanda, {fmt::format("initial.q_rest=[0, -0.3, 0, {}, 0, 1.9, 0.785]", lo - 0.1)});
  EXPECT_NE(what.find("initial.q_rest[3]: expected a value within joint 'panda_joint4''s limits [" +
                      fmt::format("{}, {}", lo, hi) + "] rad (its <limit> in '"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find(fmt::format("found {}", lo - 0.1)), std::string::npos) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  // the bounds themselves are inside
  EXPECT_EQ(load_error(kPanda, {fmt::format("initial.q_rest=[0, -0.3, 0, {}, 0, 1.9, 0.785]", lo)}),
            "(no error)");
  EXPECT_EQ(load_error(kPanda, {fmt::format("initial.q_rest=[0, -0.3, 0, {}, 0, 1.9, 0.785]", hi)}),
            "(no error)");
  // in a file: the line of the list
  const testing::TempDir dir;
  std::string text = read_text(kPanda);
  text.replace(text.find("../robots/panda.urdf"), 20, kPandaUrdf);
  text.replace(text.find("-2.2, 0.0, 1.9"), 4, "-3.2");
  const std::string path = dir.write("scenario.yaml", text);
  EXPECT_EQ(load_error(path, {}).rfind(fmt::format("{}:{}: initial.q_rest[3]: expected a value "
                                                   "within joint 'panda_joint4''s limits",
                                                   path, line_of(path, "q_rest")),
                                       0),
            0u)
      << load_error(path, {});
}

TEST(UrdfLimitsLoader, EveryJointOfAnExplicitStartIsChecked) {
  const std::string urdf = read_text(kPandaUrdf);
  const std::vector<double> inside{0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785};
  for (int i = 0; i < 7; ++i) {
    std::vector<double> q = inside;
    q[static_cast<std::size_t>(i)] = limit_attribute(urdf, panda_joint(i), "upper") + 0.01;
    const std::string what =
        load_error(kPanda, {fmt::format("initial={{q: [{}]}}", fmt::join(q, ", "))});
    EXPECT_NE(what.find(fmt::format("initial.q[{}]: expected a value within joint '{}''s limits", i,
                                    panda_joint(i))),
              std::string::npos)
        << what;
  }
}

TEST(UrdfLimitsLoader, TorqueLimitsUrdfAreTheEffortLimits) {
  const std::string urdf = read_text(kPandaUrdf);
  const Scenario sc = load(kPanda, {"actuators.torque_limits=urdf"});
  ASSERT_EQ(sc.actuators.torque_limits.size(), 7u);
  EXPECT_TRUE(sc.actuators.from_urdf);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(sc.actuators.torque_limits[static_cast<std::size_t>(i)],
              limit_attribute(urdf, panda_joint(i), "effort"))
        << i;
  }
  // a list stays valid
  const Scenario listed = load(kPanda, {"actuators.torque_limits=[1, 2, 3, 4, 5, 6, 7]"});
  EXPECT_EQ(listed.actuators.torque_limits[6], 7.0);
  EXPECT_FALSE(listed.actuators.from_urdf);
  // another word, and urdf on the planar arm, are this key's errors
  const std::string word = load_error(kPanda, {"actuators.torque_limits=effort"});
  EXPECT_NE(word.find("actuators.torque_limits: expected a list of 7 numbers > 0 (N m), or urdf"),
            std::string::npos)
      << word;
  const std::string planar =
      load_error(kDir + "/scenarios/huang2003-fuzzy.yaml", {"actuators.torque_limits=urdf"});
  EXPECT_NE(planar.find("actuators.torque_limits: expected a list of 2 numbers > 0 (N m), or urdf "
                        "(the effort limits of a URDF arm's joints), found urdf, for an arm of "
                        "robot.type planar_2link"),
            std::string::npos)
      << planar;
}

// a scenario on a one-joint URDF written here
std::string one_joint_scenario(const testing::TempDir& dir, const std::string& joint) {
  dir.write("arm.urdf",
            testing::one_joint_urdf(joint, R"(  <joint name="tip" type="fixed"><parent link="arm"/>)"
                                           R"(<child link="tool"/><origin xyz="0.5 0 0"/></joint>)"
                                           "\n  <link name=\"tool\"/>\n"));
  std::string s = read_text(kDir + "/scenarios/huang2003-urdf.yaml");
  s.replace(s.find("../robots/planar_2link.urdf"), 27, "arm.urdf");
  return dir.write("scenario.yaml", s);
}

TEST(UrdfLimitsLoader, TorqueLimitsUrdfNamesAJointWithoutEffort) {
  const testing::TempDir dir;
  // a continuous joint may come without <limit>: no effort to take
  const std::string path = one_joint_scenario(dir, R"(type="continuous">)");
  const std::string what =
      load_error(path, {"robot.tip=tool", "actuators.torque_limits=urdf", "initial.q_rest=[0]"});
  EXPECT_NE(what.find("actuators.torque_limits: expected a list of 1 number > 0 (N m), or urdf "
                      "(the effort limits of a URDF arm's joints), found urdf, and joint 'spin' "
                      "has no effort limit in '"),
            std::string::npos)
      << what;
}

TEST(UrdfLimitsLoader, JointDynamicsNeedADynamicsElement) {
  // robots/panda.urdf has none
  const std::string what = load_error(kPanda, {"plant.joint_dynamics=urdf"});
  EXPECT_NE(what.find("plant.joint_dynamics: expected none, or urdf with <dynamics damping "
                      "friction> on a joint of the chain"),
            std::string::npos)
      << what;
  EXPECT_EQ(load_error(kPanda, {"plant.joint_dynamics=none"}), "(no error)");
  const testing::TempDir dir;
  const std::string path = one_joint_scenario(
      dir, R"(type="continuous"><dynamics damping="0.3" friction="0.1"/>)");
  const Scenario sc = load(path, {"robot.tip=tool", "initial.q_rest=[0]", "plant.joint_dynamics=urdf"});
  EXPECT_TRUE(sc.plant.joint_dynamics);
  EXPECT_FALSE(sc.robot.joint_dynamics);  // the controller's model never has them
}

// the metric is the largest |dq_i| / velocity_i over every step; with a sample every step, the
// recorded rows hold every step's dq
TEST(UrdfLimitsLoader, MaxJointSpeedRatioIsTheLargestRecordedRatio) {
  const std::string file = kDir + "/scenarios/huang2003-urdf.yaml";
  const Scenario sc = load(file, {"simulation.duration=0.3", "metrics.from=0", "output.sample_period=1.0e-4"});
  TimeseriesTable table;
  RunOptions opt;
  opt.table = &table;
  const Metrics m = run_scenario(sc, opt);
  ASSERT_TRUE(m.ok) << m.failure;
  const std::string urdf = read_text(kDir + "/robots/planar_2link.urdf");
  const double v[2] = {limit_attribute(urdf, "joint1", "velocity"),
                       limit_attribute(urdf, "joint2", "velocity")};
  double want = 0.0;
  for (int j = 0; j < 2; ++j) {
    const std::string name = "dq" + std::to_string(j + 1);
    std::size_t col = 0;
    while (col < table.columns.size() && table.columns[col] != name) ++col;
    ASSERT_LT(col, table.columns.size()) << name;
    for (std::size_t r = 0; r < table.rows(); ++r) {
      want = std::max(want, std::abs(table.values[r * table.columns.size() + col]) / v[j]);
    }
  }
  EXPECT_GT(want, 0.0);
  EXPECT_DOUBLE_EQ(m.max_joint_speed_ratio, want);
  EXPECT_NE(m.to_json().find("\"max_joint_speed_ratio\": "), std::string::npos);
  // the planar_2link arm has no velocity limits
  const Metrics planar = run_scenario(
      load(kDir + "/scenarios/huang2003-fuzzy.yaml", {"simulation.duration=0.05", "metrics.from=0"}));
  EXPECT_EQ(planar.max_joint_speed_ratio, 0.0);
}

TEST(UrdfLimitsLoader, AStartDeepInsideThePartIsRefusedBeforeTheFirstStep) {
  // the plane moved 0.2 m along its normal's z: the reference circle (and so the start at it)
  // lies n . (0.2 e_z) below it
  const double nz = 0.984807753012208;
  const Scenario sc = load(kPanda, {"surface.point=[0.5, 0.0, 0.5]"});
  std::string what;
  try {
    Simulator sim(sc);
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find(fmt::format("initial: the tool starts {:.4g} mm inside the workpiece at t = 0, "
                                  "deeper than simulation.max_penetration = 50 mm allows",
                                  1e3 * 0.2 * nz)),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("trajectory.project: true"), std::string::npos) << what;
  // within the bound the start stands (a compliant contact takes it): 1 cm in
  const Scenario shallow = load(kPanda, {fmt::format("surface.point=[0.5, 0.0, {}]", 0.3 + 0.01 / nz)});
  EXPECT_NO_THROW(Simulator{shallow});
}

}  // namespace
}  // namespace fuzzyforce
