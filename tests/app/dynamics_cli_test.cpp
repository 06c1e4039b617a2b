// fuzzyforce dynamics end to end: the JSON of the planar URDF against Planar2Link's closed form,
// the Panda's dimensions and rotation, a scenario as the source of the arm, and one-line errors.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/model/planar_2link.hpp"
#include "support/cli.hpp"

namespace fs = std::filesystem;

namespace fuzzyforce {
namespace {

using Result = testing::CliResult;

// runs `fuzzyforce dynamics ARGS`
Result run(const std::string& args) { return testing::run_cli("dynamics " + args); }

std::string robot(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/robots/" + name;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// the JSON object (JSON is YAML's flow style)
YAML::Node parse(const Result& r) {
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return YAML::Load(r.out);
}

Eigen::MatrixXd matrix(const YAML::Node& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()),
                    rows.size() ? static_cast<Eigen::Index>(rows[0].size()) : 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].size(), static_cast<std::size_t>(m.cols()));
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j].as<double>();
    }
  }
  return m;
}

Eigen::VectorXd vector(const YAML::Node& list) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(list.size()));
  for (std::size_t i = 0; i < list.size(); ++i) v[static_cast<Eigen::Index>(i)] = list[i].as<double>();
  return v;
}

constexpr double kTol = 1e-12;

const char* const kKeys[] = {"dof", "M",  "c", "g", "J", "Jdot_dq", "x", "R", "kinetic_energy",
                             "potential_energy"};

void expect_keys(const YAML::Node& j) {
  ASSERT_TRUE(j.IsMap());
  EXPECT_EQ(j.size(), std::size(kKeys));
  for (const char* key : kKeys) EXPECT_TRUE(j[key]) << key;
}

// the planar URDF at (q, dq) against the closed form with the same numbers (Planar2LinkParams'
// defaults are the paper's, as is robots/planar_2link.urdf), gravity -y
void expect_closed_form(const YAML::Node& j, double q1, double q2, double dq1, double dq2) {
  expect_keys(j);
  const Planar2Link arm(Planar2LinkParams{});
  VectorQ q(2), dq(2);
  q << q1, q2;
  dq << dq1, dq2;
  RobotData d = make_data(arm);
  arm.compute(q, dq, d);
  EXPECT_EQ(j["dof"].as<int>(), 2);
  const Eigen::MatrixXd M = matrix(j["M"]);
  ASSERT_EQ(M.rows(), 2);
  EXPECT_LT((M - Eigen::MatrixXd(d.M)).cwiseAbs().maxCoeff(), kTol) << M;
  EXPECT_LT((vector(j["c"]) - Eigen::VectorXd(d.c)).cwiseAbs().maxCoeff(), kTol);
  EXPECT_LT((vector(j["g"]) - Eigen::VectorXd(d.g)).cwiseAbs().maxCoeff(), kTol);
  const Eigen::MatrixXd J = matrix(j["J"]);
  ASSERT_EQ(J.rows(), 2);
  ASSERT_EQ(J.cols(), 2);
  EXPECT_LT((J - Eigen::MatrixXd(d.J)).cwiseAbs().maxCoeff(), kTol) << J;
  EXPECT_LT((vector(j["Jdot_dq"]) - Eigen::VectorXd(d.Jdot_dq)).cwiseAbs().maxCoeff(), kTol);
  const Eigen::VectorXd x = vector(j["x"]);
  ASSERT_EQ(x.size(), 3);
  EXPECT_NEAR(x[0], d.x[0], kTol);
  EXPECT_NEAR(x[1], d.x[1], kTol);
  EXPECT_NEAR(x[2], 0.0, kTol);
  EXPECT_NEAR(j["kinetic_energy"].as<double>(), arm.kinetic_energy(q, dq), kTol);
  EXPECT_NEAR(j["potential_energy"].as<double>(), arm.potential_energy(q), kTol);
  // the tool turns about z by q1 + q2
  const Eigen::MatrixXd R = matrix(j["R"]);
  Eigen::Vector3d p;
  Eigen::Matrix3d R_closed;
  arm.tool_frame(q, p, R_closed);
  EXPECT_LT((R - Eigen::MatrixXd(R_closed)).cwiseAbs().maxCoeff(), kTol) << R;
}

const std::string kPlanarArgs =
    robot("planar_2link.urdf") + " --base base --tip tool --task planar --gravity 0,-9.81,0";

TEST(DynamicsCli, PlanarUrdfMatchesTheClosedForm) {
  for (const auto& [q1, q2, dq1, dq2] : std::vector<std::array<double, 4>>{
           {0.3, 1.1, 0.7, -0.4}, {1.2, -0.8, -1.5, 2.0}, {0.0, 0.0, 0.0, 0.0}, {2.5, 3.0, 1.0, 1.0}}) {
    SCOPED_TRACE(::testing::Message() << q1 << " " << q2 << " " << dq1 << " " << dq2);
    const Result r = run(kPlanarArgs + " --q " + std::to_string(q1) + "," + std::to_string(q2) +
                         " --dq " + std::to_string(dq1) + "," + std::to_string(dq2));
    // std::to_string rounds to 6 decimals: compare at the values the command was given
    expect_closed_form(parse(r), std::stod(std::to_string(q1)), std::stod(std::to_string(q2)),
                       std::stod(std::to_string(dq1)), std::stod(std::to_string(dq2)));
  }
}

// a list that starts with a minus, both as --q=... and as a separate word
TEST(DynamicsCli, NegativeListsParse) {
  expect_closed_form(parse(run(kPlanarArgs + " --q=-0.1,0.2 --dq=-0.5,-0.25")), -0.1, 0.2, -0.5,
                     -0.25);
  expect_closed_form(parse(run(kPlanarArgs + " --q -0.1,0.2 --dq -0.5,-0.25")), -0.1, 0.2, -0.5,
                     -0.25);
  // spaces and a leading plus inside one argument
  expect_closed_form(parse(run(kPlanarArgs + " '--q=+0.25, -1e-1'")), 0.25, -0.1, 0.0, 0.0);
}

TEST(DynamicsCli, NumbersAreShortestRoundTrip) {
  const Result r = run(kPlanarArgs + " --q 0,0");
  ASSERT_EQ(r.code, 0) << r.err;
  // M(1,1) = m2 lc2^2 + I2 = 0.309, printed as such
  EXPECT_NE(r.out.find("0.309]]"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0.30900000"), std::string::npos) << r.out;
}

TEST(DynamicsCli, DefaultGravityIsMinusZAndDefaultTaskIsPose) {
  const YAML::Node j = parse(run(robot("planar_2link.urdf") + " --base base --tip tool --q 0.4,0.3"));
  expect_keys(j);
  // the arm moves in the horizontal plane: no gravity torque, no potential energy
  EXPECT_LT(vector(j["g"]).cwiseAbs().maxCoeff(), kTol);
  EXPECT_NEAR(j["potential_energy"].as<double>(), 0.0, kTol);
  const Eigen::MatrixXd J = matrix(j["J"]);
  EXPECT_EQ(J.rows(), 6);
  EXPECT_EQ(J.cols(), 2);
  EXPECT_EQ(j["Jdot_dq"].size(), 6u);
  // the angular rows: both joints turn about z
  EXPECT_LT((J.bottomRows(3) - (Eigen::MatrixXd(3, 2) << 0, 0, 0, 0, 1, 1).finished())
                .cwiseAbs()
                .maxCoeff(),
            kTol);
}

TEST(DynamicsCli, PandaPose) {
  const std::string ready = "0,-0.7853981633974483,0,-2.356194490192345,0,1.5707963267948966,"
                            "0.7853981633974483";
  const YAML::Node j = parse(run(robot("panda.urdf") + " --base panda_link0 --tip panda_link8 "
                                 "--task pose --q " + ready + " --dq 0.1,0.2,0.3,0.4,0.5,0.6,0.7"));
  expect_keys(j);
  EXPECT_EQ(j["dof"].as<int>(), 7);
  const Eigen::MatrixXd M = matrix(j["M"]);
  ASSERT_EQ(M.rows(), 7);
  ASSERT_EQ(M.cols(), 7);
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), kTol);
  EXPECT_EQ(j["c"].size(), 7u);
  EXPECT_EQ(j["g"].size(), 7u);
  const Eigen::MatrixXd J = matrix(j["J"]);
  EXPECT_EQ(J.rows(), 6);
  EXPECT_EQ(J.cols(), 7);
  EXPECT_EQ(j["Jdot_dq"].size(), 6u);
  const Eigen::MatrixXd R = matrix(j["R"]);
  ASSERT_EQ(R.rows(), 3);
  ASSERT_EQ(R.cols(), 3);
  EXPECT_LT((R.transpose() * R - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  // robots/README.md: the flange at the ready pose
  const Eigen::VectorXd x = vector(j["x"]);
  ASSERT_EQ(x.size(), 3);
  EXPECT_LT((x - Eigen::Vector3d(0.3069, 0.0, 0.5903)).norm(), 1e-4) << x.transpose();
  // kinetic energy = 1/2 dq^T M dq
  Eigen::VectorXd dq(7);
  dq << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7;
  EXPECT_NEAR(j["kinetic_energy"].as<double>(), 0.5 * dq.dot(M * dq), 1e-12);
}

// a folder with a scenario whose robot is a URDF given relative to it; removed at the end
class Folder {
 public:
  Folder() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("ff_dynamics_cli_" + std::to_string(rd()));
    fs::create_directories(path_ / "arms");
    fs::copy_file(robot("planar_2link.urdf"), path_ / "arms" / "planar_2link.urdf");
    fs::copy_file(robot("panda.urdf"), path_ / "arms" / "panda.urdf");
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }

 private:
  fs::path path_;
};

const char* const kUrdfScenario = R"(name: dynamics
robot:
  type: urdf
  file: arms/planar_2link.urdf
  base: base
  tip: tool
  task: planar
  gravity: [0, -9.81, 0]
surface: {type: circle, center: [0.8, -0.4], radius: 0.3, solid: inside}
contact: {model: kelvin_voigt, stiffness: 1.0e4}
trajectory: {type: circle, center: [0.8, -0.4], radius: 0.3, angular_velocity: 1.0}
force: {desired: 10.0, max: 12.0, min: 1.0}
controller: {type: impedance, inertia: 1.2, damping: 15.0, stiffness: 60.0}
simulation: {duration: 1.0, dt: 1.0e-4}
)";

TEST(DynamicsCli, ScenarioGivesTheArmAndItsGravity) {
  const Folder folder;
  const std::string sc = folder.write("scenario.yaml", kUrdfScenario);
  expect_closed_form(parse(run(sc + " --q 0.5,-0.3 --dq 1,2")), 0.5, -0.3, 1.0, 2.0);
  // --task and --gravity override the scenario's
  const YAML::Node pose = parse(run(sc + " --q 0.5,-0.3 --task pose --gravity 0,0,-9.81"));
  EXPECT_EQ(pose["J"].size(), 6u);
  EXPECT_LT(vector(pose["g"]).cwiseAbs().maxCoeff(), kTol);
  // --base and --tip too: the other arm in the same file is not there, but link2 is a tip
  const YAML::Node one = parse(run(sc + " --q 0.5 --tip link1"));
  EXPECT_EQ(one["dof"].as<int>(), 1);
  // the planar_2link scenarios: the closed form itself
  const std::string paper = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml";
  const YAML::Node closed = parse(run(paper + " --q 0.5,-0.3 --dq 1,2"));
  EXPECT_EQ(closed["dof"].as<int>(), 2);
  EXPECT_EQ(closed["J"].size(), 2u);
}

// every error: exit code 2, nothing on stdout, one line "error: ..." on stderr
struct Bad {
  const char* name;
  std::string args;
  std::string message;  // the whole stderr line without "error: " and the newline
};

std::vector<Bad> bad_cases() {
  const std::string planar = robot("planar_2link.urdf");
  const std::string panda = robot("panda.urdf");
  const std::string paper = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml";
  return {
      {"q_short", panda + " --base panda_link0 --tip panda_link8 --q 0,0",
       "--q: expected 7 comma-separated numbers (rad or m, one per joint), found 2 numbers"},
      {"q_long", planar + " --base base --tip tool --q 0,0,0",
       "--q: expected 2 comma-separated numbers (rad or m, one per joint), found 3 numbers"},
      {"q_word", planar + " --base base --tip tool --q 0,abc",
       "--q: expected 2 comma-separated numbers (rad or m, one per joint), found 'abc' (item 2), "
       "not a finite number"},
      {"q_empty_item", planar + " --base base --tip tool --q 0,,1",
       "--q: expected 2 comma-separated numbers (rad or m, one per joint), found '' (item 2), not "
       "a finite number"},
      {"q_inf", planar + " --base base --tip tool --q=inf,0",
       "--q: expected 2 comma-separated numbers (rad or m, one per joint), found 'inf' (item 1), "
       "not a finite number"},
      {"q_trailing_text", planar + " --base base --tip tool --q 0.1x,0",
       "--q: expected 2 comma-separated numbers (rad or m, one per joint), found '0.1x' (item 1), "
       "not a finite number"},
      {"dq_short", planar + " --base base --tip tool --q 0,0 --dq 1",
       "--dq: expected 2 comma-separated numbers (rad/s or m/s, one per joint), found 1 number"},
      {"gravity_short", planar + " --base base --tip tool --q 0,0 --gravity 0,-9.81",
       "--gravity: expected 3 comma-separated numbers (m/s^2: gx, gy, gz in the base frame), found "
       "2 numbers"},
      {"gravity_planar_scenario", paper + " --q 0,0 --gravity 0,0,-9.81",
       "--gravity: expected 2 comma-separated numbers (m/s^2: gx, gy in the plane), found 3 "
       "numbers"},
      {"unknown_base", planar + " --base bse --tip tool --q 0,0",
       planar + ": --base: expected one of the URDF's links (base, link1, link2, tool), found "
                "'bse'"},
      {"unknown_tip", panda + " --base panda_link0 --tip panda_hand --q 0",
       panda + ": --tip: expected one of the URDF's links (panda_link0, panda_link1, panda_link2, "
               "panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_link8), "
               "found 'panda_hand'"},
      {"base_not_ancestor", planar + " --base link2 --tip link1 --q 0",
       planar + ": --base: expected an ancestor of --tip 'link1', found 'link2' (the tip's root "
                "is 'base')"},
      {"base_missing", planar + " --tip tool --q 0,0",
       planar + ": --base: expected the link the chain starts from (required with a URDF file), "
                "found nothing"},
      {"tip_missing", planar + " --base base --q 0,0",
       planar + ": --tip: expected the link the tool is attached to (required with a URDF file), "
                "found nothing"},
      {"task_unknown", planar + " --base base --tip tool --task poze --q 0,0",
       "--task: expected one of planar, position, pose, found 'poze' (did you mean 'pose'?)"},
      {"no_such_file", "/nonexistent/arm.urdf --q 0",
       "/nonexistent/arm.urdf: expected a URDF or scenario file, found no readable file"},
      {"base_on_planar_scenario", paper + " --q 0,0 --base base",
       paper + ": --base: expected a scenario whose robot is of type urdf, found robot.type "
               "planar_2link"},
      {"q_missing", planar + " --base base --tip tool", "--q is required"},
  };
}

TEST(DynamicsCli, BadInputIsOneLineAndExitCode2) {
  for (const Bad& b : bad_cases()) {
    SCOPED_TRACE(b.name);
    const Result r = run(b.args);
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err, "error: " + b.message + "\n");
  }
}

TEST(DynamicsCli, NotAUrdfNamedLikeOne) {
  const Folder folder;
  const std::string file = folder.write("broken.urdf", "<robot name=\"x\"><link name=\"a\">\n");
  const Result r = run(file + " --base a --tip a --q 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: " + file +
                       ": expected a URDF robot description, found text urdfdom cannot parse (urdfdom: "
                       "Error reading end tag.)\n");
  // a file that does not start with '<' is read as a scenario
  const std::string text = folder.write("notes.txt", "a: [1, 2\n");
  const Result t = run(text + " --q 0");
  EXPECT_EQ(t.code, 2);
  EXPECT_TRUE(t.out.empty()) << t.out;
  EXPECT_EQ(count_lines(t.err), 1) << t.err;
  EXPECT_EQ(t.err.rfind("error: " + text + ":", 0), 0u) << t.err;
}

}  // namespace
}  // namespace fuzzyforce
