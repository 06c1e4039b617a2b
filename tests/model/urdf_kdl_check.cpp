// Independent check of SerialChain as read_urdf_chain builds it from a URDF, against Orocos KDL
// loading the same text through kdl_parser (a chain from tree.getChain(base, tip)): for the
// three shipped arms (robots/), four vendors' files as published (tests/data/vendors/) and 20
// random chains (tests/support/random_urdf.hpp: full
// inertias on rotated inertial frames, fixed joints with massive links, prismatic and
// continuous joints, a fixed tip link at an offset), at seeded random states (q, dq):
//   M (ChainDynParam::JntToMass), C dq (JntToCoriolis), G (JntToGravity, the same gravity),
//   J (ChainJntToJacSolver: [v; w] of the tip frame's origin in base coordinates, our `pose`
//   task with the tool at the tip link), dJ/dt dq (ChainJntToJacDotSolver, hybrid), the tip
//   position and rotation (ChainFkSolverPos_recursive),
// each as |ours - KDL| / (1 + |KDL|) (Euclidean or Frobenius norm) below 1e-9. The `position`
// and `planar` tasks must give the top 3 and 2 rows of the `pose` task. The random chains are
// checked once more with a random tool transform and payload (a fixed KDL segment at the tool
// carrying the payload's inertia), and as sub-chains between two inner links. KDL ignores an
// inertia on the root link and takes a segment's inertia in the segment's own (tip) frame;
// kdl_parser does that conversion.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "support/random_urdf.hpp"
#include "support/urdf_kdl.hpp"
#include "support/worst.hpp"

namespace fuzzyforce {
namespace {

constexpr double kTol = 1e-9;
constexpr int kArmStates = 2000;
constexpr int kRandomChains = 20;
constexpr int kChainStates = 1000;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// a shipped arm by its name (robots/NAME.urdf), or a file by its path in the source tree (the
// vendors' descriptions under tests/data/vendors/)
std::string robot_file(const std::string& name) {
  if (name.find('/') != std::string::npos) return std::string(FF_SOURCE_DIR) + "/" + name;
  return std::string(FF_SOURCE_DIR) + "/robots/" + name + ".urdf";
}

/// One URDF chain and how to drive it.
struct Case {
  std::string name;
  std::string xml;      ///< what our reader reads
  std::string kdl_xml;  ///< what kdl_parser reads (the same text, or a perturbed one)
  std::string base, tip;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  std::optional<Transform> tool;       ///< none: the tip link's frame (KDL's tip)
  std::optional<BodyInertia> payload;  ///< only with a tool
};

/// The worst relative errors over the states of one case.
struct Errors {
  double M = 0.0, c = 0.0, g = 0.0, J = 0.0, Jdot_dq = 0.0, x = 0.0, R = 0.0;
  double rows = 0.0;  ///< position and planar tasks against the pose task's rows (absolute)
  void merge(const Errors& o) {
    M = testing::worst_of(M, o.M);
    c = testing::worst_of(c, o.c);
    g = testing::worst_of(g, o.g);
    J = testing::worst_of(J, o.J);
    Jdot_dq = testing::worst_of(Jdot_dq, o.Jdot_dq);
    x = testing::worst_of(x, o.x);
    R = testing::worst_of(R, o.R);
    rows = testing::worst_of(rows, o.rows);
  }
};

template <class A, class B>
double relative(const A& ours, const B& ref) {
  return (ours - ref).norm() / (1.0 + ref.norm());
}

SerialChain our_chain(const Case& k, TaskKind task) {
  UrdfChainOptions opt;
  opt.base = k.base;
  opt.tip = k.tip;
  opt.task = task;
  opt.gravity = k.gravity;
  if (k.tool) opt.tool = *k.tool;
  opt.payload = k.payload;
  return SerialChain(parse_urdf_chain(k.xml, k.name, opt));
}

// q within the joint limits (+-pi or +-0.5 m where there are none), dq in +-5 per second
void random_state(const SerialChain& arm, std::mt19937_64& rng, VectorQ& q, VectorQ& dq) {
  const int n = arm.dof();
  q.resize(n);
  dq.resize(n);
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = arm.description().joints[static_cast<std::size_t>(i)];
    const double fallback = j.prismatic ? 0.5 : std::numbers::pi;
    const double lo = std::isfinite(j.limits.lower) ? j.limits.lower : -fallback;
    const double hi = std::isfinite(j.limits.upper) ? j.limits.upper : fallback;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    dq[i] = std::uniform_real_distribution<double>(-5.0, 5.0)(rng);
  }
}

Errors compare(const Case& k, std::uint64_t seed, int states) {
  KDL::Chain chain;
  std::string error;
  EXPECT_TRUE(testing::kdl_urdf_chain(k.kdl_xml, k.base, k.tip, k.tool, k.payload, chain, error))
      << k.name << ": " << error;
  const SerialChain pose = our_chain(k, TaskKind::kPose);
  const SerialChain position = our_chain(k, TaskKind::kPosition);
  const SerialChain planar = our_chain(k, TaskKind::kPlanar);
  const int n = pose.dof();
  EXPECT_EQ(static_cast<int>(chain.getNrOfJoints()), n) << k.name;
  if (static_cast<int>(chain.getNrOfJoints()) != n) return {};

  const auto un = static_cast<unsigned>(n);
  KDL::ChainDynParam dyn(chain, KDL::Vector(k.gravity.x(), k.gravity.y(), k.gravity.z()));
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::ChainJntToJacDotSolver jac_dot_solver(chain);
  jac_dot_solver.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::JntArray kq(un), kdq(un), coriolis(un), gravity(un);
  KDL::JntSpaceInertiaMatrix mass(un);
  KDL::Jacobian jac(un);
  KDL::Twist jac_dot_dq;
  KDL::Frame tip;

  RobotData rd = make_data(pose), rd3 = make_data(position), rd2 = make_data(planar);
  VectorQ q, dq;
  std::mt19937_64 rng(seed);
  Errors e;
  for (int s = 0; s < states; ++s) {
    random_state(pose, rng, q, dq);
    kq.data = q;
    kdq.data = dq;
    EXPECT_GE(dyn.JntToMass(kq, mass), 0);
    EXPECT_GE(dyn.JntToCoriolis(kq, kdq, coriolis), 0);
    EXPECT_GE(dyn.JntToGravity(kq, gravity), 0);
    EXPECT_GE(jac_solver.JntToJac(kq, jac), 0);
    EXPECT_GE(jac_dot_solver.JntToJacDot(KDL::JntArrayVel(kq, kdq), jac_dot_dq), 0);
    EXPECT_GE(fk.JntToCart(kq, tip), 0);
    pose.compute(q, dq, rd);
    position.compute(q, dq, rd3);
    planar.compute(q, dq, rd2);
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    pose.tool_frame(q, p, R);

    Eigen::Matrix<double, 6, 1> jdq;
    jdq << jac_dot_dq.vel.x(), jac_dot_dq.vel.y(), jac_dot_dq.vel.z(), jac_dot_dq.rot.x(),
        jac_dot_dq.rot.y(), jac_dot_dq.rot.z();
    const Eigen::Vector3d kp(tip.p.x(), tip.p.y(), tip.p.z());
    Eigen::Matrix3d kR;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) kR(r, c) = tip.M(r, c);
    }
    e.M = testing::worst_of(e.M, relative(rd.M, mass.data));
    e.c = testing::worst_of(e.c, relative(rd.c, coriolis.data));
    e.g = testing::worst_of(e.g, relative(rd.g, gravity.data));
    e.J = testing::worst_of(e.J, relative(rd.J, jac.data));
    e.Jdot_dq = testing::worst_of(e.Jdot_dq, relative(rd.Jdot_dq, jdq));
    e.x = testing::worst_of(e.x, relative(rd.x, kp));
    e.x = testing::worst_of(e.x, relative(p, kp));
    e.R = testing::worst_of(e.R, relative(R, kR));

    // the smaller tasks are the pose task's top rows; the dynamics do not depend on the task
    double rows = 0.0;
    rows = testing::worst_of(rows, (rd3.J - rd.J.topRows(3)).cwiseAbs().maxCoeff());
    rows = testing::worst_of(rows, (rd2.J - rd.J.topRows(2)).cwiseAbs().maxCoeff());
    rows = testing::worst_of(rows, (rd3.Jdot_dq - rd.Jdot_dq.head(3)).cwiseAbs().maxCoeff());
    rows = testing::worst_of(rows, (rd2.Jdot_dq - rd.Jdot_dq.head(2)).cwiseAbs().maxCoeff());
    rows = testing::worst_of(rows, (rd3.xdot - rd.xdot.head(3)).cwiseAbs().maxCoeff());
    rows = testing::worst_of(rows, (rd2.xdot - rd.xdot.head(2)).cwiseAbs().maxCoeff());
    rows = testing::worst_of(rows, (rd3.x - rd.x).cwiseAbs().maxCoeff());
    rows = testing::worst_of(rows, (rd2.x - rd.x.head(2)).cwiseAbs().maxCoeff());
    for (const RobotData* other : {&rd3, &rd2}) {
      rows = testing::worst_of(rows, (other->M - rd.M).cwiseAbs().maxCoeff());
      rows = testing::worst_of(rows, (other->c - rd.c).cwiseAbs().maxCoeff());
      rows = testing::worst_of(rows, (other->g - rd.g).cwiseAbs().maxCoeff());
    }
    e.rows = testing::worst_of(e.rows, rows);
    if (rd3.J.rows() != 3 || rd2.J.rows() != 2 || rd.J.rows() != 6 || rd3.x.size() != 3 ||
        rd2.x.size() != 2) {
      ADD_FAILURE() << k.name << ": task sizes " << rd.J.rows() << ", " << rd3.J.rows() << ", "
                    << rd2.J.rows();
      e.rows = std::numeric_limits<double>::quiet_NaN();
    }
  }
  return e;
}

void print(const std::string& name, int dof, const Errors& e) {
  std::printf(
      "%-28s dof %d  worst rel: M %.2e  C dq %.2e  G %.2e  J %.2e  Jdot dq %.2e  x %.2e  R %.2e"
      "  (rows %.1e)\n",
      name.c_str(), dof, e.M, e.c, e.g, e.J, e.Jdot_dq, e.x, e.R, e.rows);
}

void expect_match(const Errors& e, const std::string& what) {
  EXPECT_LT(e.M, kTol) << what << ": M(q) vs ChainDynParam::JntToMass";
  EXPECT_LT(e.c, kTol) << what << ": C(q, dq) dq vs JntToCoriolis";
  EXPECT_LT(e.g, kTol) << what << ": G(q) vs JntToGravity";
  EXPECT_LT(e.J, kTol) << what << ": pose J vs ChainJntToJacSolver";
  EXPECT_LT(e.Jdot_dq, kTol) << what << ": pose Jdot dq vs ChainJntToJacDotSolver (hybrid)";
  EXPECT_LT(e.x, kTol) << what << ": tool point vs ChainFkSolverPos_recursive";
  EXPECT_LT(e.R, kTol) << what << ": tool rotation vs ChainFkSolverPos_recursive";
  EXPECT_LE(e.rows, 1e-14) << what << ": position / planar tasks vs the pose task's rows";
}

Case shipped(const std::string& name, const std::string& base, const std::string& tip,
             const Eigen::Vector3d& gravity) {
  Case k;
  k.name = name;
  k.xml = k.kdl_xml = read_text(robot_file(name));
  k.base = base;
  k.tip = tip;
  k.gravity = gravity;
  return k;
}

void check_shipped(const std::string& name, const std::string& base, const std::string& tip,
                   const Eigen::Vector3d& gravity, std::uint64_t seed) {
  Errors all;
  int dof = 0;
  // the arm's own gravity, then a tilted one that exercises every component of G
  const Eigen::Vector3d tilted(2.1, -3.4, -8.9);
  for (const Eigen::Vector3d& g : {gravity, tilted}) {
    const Case k = shipped(name, base, tip, g);
    ASSERT_FALSE(k.xml.empty()) << robot_file(name);
    const Errors e = compare(k, seed++, kArmStates);
    dof = our_chain(k, TaskKind::kPose).dof();
    all.merge(e);
  }
  print(name, dof, all);
  expect_match(all, name);
}

TEST(UrdfKdlCheck, Planar2LinkMatchesKdl) {
  check_shipped("planar_2link", "base", "tool", {0.0, -9.81, 0.0}, 0x4bd10001);
}

TEST(UrdfKdlCheck, Ur5eMatchesKdl) {
  check_shipped("ur5e", "base_link", "tool0", {0.0, 0.0, -9.81}, 0x4bd10011);
}

TEST(UrdfKdlCheck, PandaMatchesKdl) {
  check_shipped("panda", "panda_link0", "panda_link8", {0.0, 0.0, -9.81}, 0x4bd10021);
}

// vendors' descriptions as they publish them (tests/data/vendors/*/SOURCE.md): example-robot-data's
// Panda and UR5, iiwa_stack's iiwa 14 to its rotated iiwa_link_ee, Kinova's Gen3 (4 continuous
// joints)
TEST(UrdfKdlCheck, VendorPandaMatchesKdl) {
  check_shipped("tests/data/vendors/panda/panda.urdf", "panda_link0", "panda_link8",
                {0.0, 0.0, -9.81}, 0x4bd10031);
}

TEST(UrdfKdlCheck, VendorUr5MatchesKdl) {
  check_shipped("tests/data/vendors/ur5/ur5_robot.urdf", "base_link", "tool0", {0.0, 0.0, -9.81},
                0x4bd10041);
}

TEST(UrdfKdlCheck, VendorIiwa14MatchesKdl) {
  check_shipped("tests/data/vendors/iiwa14/iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee",
                {0.0, 0.0, -9.81}, 0x4bd10051);
}

TEST(UrdfKdlCheck, VendorGen3MatchesKdl) {
  check_shipped("tests/data/vendors/gen3/gen3.urdf", "base_link", "end_effector_link",
                {0.0, 0.0, -9.81}, 0x4bd10061);
}

Eigen::Vector3d random_gravity(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Eigen::Vector3d g(n(rng), n(rng), n(rng));
  return 9.81 * g.normalized();
}

Case random_case(std::uint64_t seed, testing::RandomUrdf& r) {
  r = testing::random_urdf(seed, {0, seed % 3 == 0});
  Case k;
  k.name = "random " + std::to_string(seed);
  k.xml = k.kdl_xml = r.xml;
  k.base = r.base;
  k.tip = r.tip;
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  k.gravity = random_gravity(rng);
  return k;
}

// the generator covers what it promises over the seeds the checks use, and kdl_parser and our
// reader see the same number of moving joints and segments
TEST(UrdfKdlCheck, RandomChainsCoverTheCases) {
  int prismatic = 0, continuous = 0, massive_fixed = 0, on_base = 0, root = 0, tip = 0,
      default_axes = 0, min_dof = 99, max_dof = 0;
  for (std::uint64_t seed = 1; seed <= kRandomChains; ++seed) {
    testing::RandomUrdf r;
    const Case k = random_case(seed, r);
    prismatic += r.prismatic > 0;
    continuous += r.continuous > 0;
    massive_fixed += r.massive_fixed > 0;
    on_base += r.fixed_on_base > 0;
    root += r.root_inertial;
    tip += r.tip_inertial;
    default_axes += r.default_axes > 0;
    min_dof = std::min(min_dof, r.dof);
    max_dof = std::max(max_dof, r.dof);
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromString(r.xml, tree)) << k.name;
    KDL::Chain chain;
    ASSERT_TRUE(tree.getChain(r.base, r.tip, chain)) << k.name;
    EXPECT_EQ(static_cast<int>(chain.getNrOfJoints()), r.dof) << k.name;
    EXPECT_EQ(static_cast<int>(chain.getNrOfSegments()), r.segments) << k.name;
    const SerialChain arm = our_chain(k, TaskKind::kPose);
    ASSERT_EQ(arm.dof(), r.dof) << k.name;
    for (int i = 0; i < r.dof; ++i) {
      EXPECT_EQ(arm.description().joints[static_cast<std::size_t>(i)].name,
                r.joint_names[static_cast<std::size_t>(i)]);
    }
  }
  std::printf(
      "%d chains, dof %d..%d; with a prismatic joint %d, continuous %d, massive fixed links %d, "
      "fixed links on the base %d, a root inertial %d, a massive tip %d, a default axis %d\n",
      kRandomChains, min_dof, max_dof, prismatic, continuous, massive_fixed, on_base, root, tip,
      default_axes);
  EXPECT_EQ(min_dof, 2);
  EXPECT_EQ(max_dof, 7);
  EXPECT_GE(prismatic, kRandomChains / 3);
  EXPECT_GE(continuous, 1);
  EXPECT_GE(massive_fixed, kRandomChains / 2);
  EXPECT_GE(on_base, 1);
  EXPECT_GE(root, 1);
  EXPECT_GE(tip, 1);
  EXPECT_GE(default_axes, 1);
}

TEST(UrdfKdlCheck, RandomChainsMatchKdl) {
  Errors all;
  for (std::uint64_t seed = 1; seed <= kRandomChains; ++seed) {
    testing::RandomUrdf r;
    const Case k = random_case(seed, r);
    const Errors e = compare(k, 0x4bd20000 + seed, kChainStates);
    print(k.name + " (" + std::to_string(r.prismatic) + " prism.)", r.dof, e);
    expect_match(e, k.name);
    all.merge(e);
  }
  print("all random chains", 0, all);
}

// a chain from a link past the first moving joint to one before the last: what lies before the
// base (moving joints included) is fixed, what lies past the tip is not part of the chain
TEST(UrdfKdlCheck, RandomSubChainsMatchKdl) {
  Errors all;
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= kRandomChains; ++seed) {
    testing::RandomUrdf r;
    Case k = random_case(seed, r);
    if (r.dof < 3) continue;
    // joint "jointK" moves "link<K+1>"
    auto child = [](const std::string& joint) {
      return "link" + std::to_string(std::stoi(joint.substr(5)) + 1);
    };
    k.base = child(r.joint_names.front());
    k.tip = child(r.joint_names[static_cast<std::size_t>(r.dof - 2)]);
    k.name += " " + k.base + ".." + k.tip;
    const Errors e = compare(k, 0x4bd50000 + seed, kChainStates / 2);
    ASSERT_EQ(our_chain(k, TaskKind::kPose).dof(), r.dof - 2) << k.name;
    print(k.name, r.dof - 2, e);
    expect_match(e, k.name);
    all.merge(e);
    ++checked;
  }
  print("all sub-chains", 0, all);
  EXPECT_GE(checked, kRandomChains / 2);
}

// a random tool transform and payload: KDL gets one more fixed segment, at the tool, carrying
// the payload's inertia in the tool frame
TEST(UrdfKdlCheck, RandomChainsWithToolAndPayloadMatchKdl) {
  Errors all;
  for (std::uint64_t seed = 1; seed <= kRandomChains; ++seed) {
    testing::RandomUrdf r;
    Case k = random_case(seed, r);
    std::mt19937_64 rng(seed + 0x70016);
    std::uniform_real_distribution<double> u(-0.3, 0.3), a(-std::numbers::pi, std::numbers::pi);
    Transform tool;
    tool.R = rpy_rotation(a(rng), a(rng), a(rng));
    tool.t = {u(rng), u(rng), u(rng)};
    k.tool = tool;
    BodyInertia payload;
    payload.mass = std::uniform_real_distribution<double>(0.2, 2.0)(rng);
    payload.com = {u(rng), u(rng), u(rng)};
    const Eigen::Matrix3d Rp = rpy_rotation(a(rng), a(rng), a(rng));
    payload.I_com = Rp * Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal() * Rp.transpose();
    k.payload = payload;
    const Errors e = compare(k, 0x4bd30000 + seed, kChainStates / 2);
    print(k.name + " tool+payload", r.dof, e);
    expect_match(e, k.name + " with a tool and a payload");
    all.merge(e);
  }
  print("all, tool+payload", 0, all);
}

// every comparison can fail: KDL reads the Panda with joint 4's origin moved by 1 um
TEST(UrdfKdlCheck, DetectsAMovedJoint) {
  Case k = shipped("panda", "panda_link0", "panda_link8", {0.0, 0.0, -9.81});
  const std::string from = "<origin xyz=\"0.0825 0 0\" rpy=\"1.5707963267948966 0 0\"/>";
  const auto at = k.kdl_xml.find(from);
  ASSERT_NE(at, std::string::npos);
  k.kdl_xml.replace(at, from.size(),
                    "<origin xyz=\"0.082501 0 0\" rpy=\"1.5707963267948966 0 0\"/>");
  const Errors e = compare(k, 0x4bd40001, 20);
  print("panda, KDL's joint 4 moved", 7, e);
  EXPECT_GT(e.M, 10 * kTol);
  EXPECT_GT(e.c, 10 * kTol);
  EXPECT_GT(e.g, 10 * kTol);
  EXPECT_GT(e.J, 10 * kTol);
  EXPECT_GT(e.Jdot_dq, 10 * kTol);
  EXPECT_GT(e.x, 10 * kTol);
  EXPECT_LE(e.R, kTol);  // a translation only
}

// and a wrong inertia is seen by the dynamics but not by the kinematics
TEST(UrdfKdlCheck, DetectsAWrongInertia) {
  Case k = shipped("ur5e", "base_link", "tool0", {0.0, 0.0, -9.81});
  const std::string from = "<mass value=\"2.846\"/>";
  const auto at = k.kdl_xml.find(from);
  ASSERT_NE(at, std::string::npos);
  k.kdl_xml.replace(at, from.size(), "<mass value=\"2.847\"/>");
  const Errors e = compare(k, 0x4bd40002, 20);
  print("ur5e, KDL's forearm mass +1 g", 6, e);
  EXPECT_GT(e.M, 10 * kTol);
  EXPECT_GT(e.c, 10 * kTol);
  EXPECT_GT(e.g, 10 * kTol);
  EXPECT_LE(e.J, kTol);
  EXPECT_LE(e.x, kTol);
}

}  // namespace
}  // namespace fuzzyforce
