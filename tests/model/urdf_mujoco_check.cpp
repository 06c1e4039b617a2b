// Independent check of SerialChain as read_urdf_chain builds it from a URDF, against MuJoCo
// loading the same text with its own URDF importer (mj_loadXML, tests/support/urdf_mujoco.hpp):
// for the three shipped arms (robots/) and 10 random chains (tests/support/random_urdf.hpp), at
// seeded random states:
//   M (mj_fullM of qM after mj_forward), the bias qfrc_bias = C(q, dq) dq + G(q) (MuJoCo's
//   gravity set to ours), the tip's Jacobian (mj_jac at the tool point on the tip body: rows
//   [jacp; jacr], our `pose` task) and the tool point and rotation (xpos, xmat),
// each as |ours - MuJoCo| / (1 + |MuJoCo|). Joints are matched by name (qpos, dof addresses).
//
// MuJoCo diagonalises each URDF inertia tensor when it compiles (mju_eig3 into body_iquat and
// body_inertia), and MuJoCo 2.2.2's Jacobi iteration stops once the next rotation's cosine is
// within 1e-12 of 1 (an angle of 1.4e-6 rad): the tensor it keeps differs from the URDF's by up
// to about 2e-6 of the spread of its principal moments (UrdfMujocoCheck.ImportsTheInertias
// bounds it per body by 4e-6). That is up to ~4e-7 of M and C dq for rotated full tensors, more
// than the 1e-7 one would hope for, so every case is compared twice:
//  - with each body's inertial frame and principal moments set from an exact (Eigen)
//    decomposition of the URDF tensor (mass and centre of mass stay MuJoCo's), everything must
//    agree to 1e-9, as with KDL (it does to ~1e-14);
//  - with MuJoCo's model as imported, the kinematics to 1e-9 and M and C dq + G to 1e-5.
//
// The URDF gets `<mujoco><compiler discardvisual="true" fusestatic="false"/></mujoco>` inside
// <robot>: without it MuJoCo fuses every body without a joint into its parent and the tip link's
// body disappears. MuJoCo takes no damping, armature or friction loss from a URDF without
// <dynamics>; the test checks that and zeroes them anyway.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "support/mujoco_arm.hpp"
#include "support/random_urdf.hpp"
#include "support/urdf_mujoco.hpp"
#include "support/worst.hpp"

namespace fuzzyforce {
namespace {

// everything with exact inertias, and the kinematics in any case (as for KDL)
constexpr double kTol = 1e-9;
// M and the bias of MuJoCo's model as imported (its inertia round-off, see the header)
constexpr double kImportTol = 1e-5;
// MuJoCo 2.2.2's inertia per body: |I_mujoco - I_urdf| <= kEigTol (largest - smallest moment)
constexpr double kEigTol = 4e-6;
constexpr int kArmStates = 300;
constexpr int kRandomChains = 10;
constexpr int kChainStates = 100;

using ModelPtr = testing::MjModelPtr;
using DataPtr = testing::MjDataPtr;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string robot_file(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/robots/" + name + ".urdf";
}

/// A link's inertial as the URDF gives it, in the link frame: mass, centre of mass and the
/// tensor about it turned by the inertial origin's rotation.
struct LinkInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

std::optional<LinkInertia> urdf_inertia(const urdf::ModelInterface& model,
                                        const std::string& link) {
  const urdf::LinkConstSharedPtr l = model.getLink(link);
  if (!l || !l->inertial) return std::nullopt;
  const urdf::Inertial& in = *l->inertial;
  const Eigen::Quaterniond q(in.origin.rotation.w, in.origin.rotation.x, in.origin.rotation.y,
                             in.origin.rotation.z);
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return LinkInertia{in.mass,
                     {in.origin.position.x, in.origin.position.y, in.origin.position.z},
                     R * I * R.transpose()};
}

/// MuJoCo's inertia of body b, in its body frame.
Eigen::Matrix3d mujoco_inertia(const mjModel& m, int b) {
  const mjtNum* iq = m.body_iquat + 4 * b;
  const Eigen::Matrix3d R = Eigen::Quaterniond(iq[0], iq[1], iq[2], iq[3]).toRotationMatrix();
  const Eigen::Vector3d d(m.body_inertia[3 * b], m.body_inertia[3 * b + 1],
                          m.body_inertia[3 * b + 2]);
  return R * d.asDiagonal() * R.transpose();
}

/// Every body's principal axes and moments from an exact decomposition of its URDF tensor
/// (mass and centre of mass stay MuJoCo's). Returns false when a body is not a URDF link.
bool set_exact_inertias(mjModel& m, const std::string& xml, std::string& error) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) {
    error = "urdfdom cannot parse the text";
    return false;
  }
  for (int b = 1; b < m.nbody; ++b) {
    const char* name = mj_id2name(&m, mjOBJ_BODY, b);
    if (name == nullptr || !model->getLink(name)) {
      error = std::string("body ") + (name ? name : "?") + " is no URDF link";
      return false;
    }
    const std::optional<LinkInertia> in = urdf_inertia(*model, name);
    if (!in) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(in->I);
    Eigen::Matrix3d V = es.eigenvectors();
    if (V.determinant() < 0.0) V.col(0) = -V.col(0);
    const Eigen::Quaterniond q(V);
    mjtNum* iq = m.body_iquat + 4 * b;
    iq[0] = q.w();
    iq[1] = q.x();
    iq[2] = q.y();
    iq[3] = q.z();
    for (int k = 0; k < 3; ++k) m.body_inertia[3 * b + k] = es.eigenvalues()[k];
  }
  return true;
}

struct Case {
  std::string name;
  std::string xml;     ///< what our reader reads
  std::string mj_xml;  ///< what MuJoCo reads (the same text, or a perturbed one)
  std::string base, tip;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  Transform tool;  ///< the tool point in the tip link's frame
};

struct Errors {
  double M = 0.0, bias = 0.0, J = 0.0, x = 0.0, R = 0.0;
  void merge(const Errors& o) {
    M = testing::worst_of(M, o.M);
    bias = testing::worst_of(bias, o.bias);
    J = testing::worst_of(J, o.J);
    x = testing::worst_of(x, o.x);
    R = testing::worst_of(R, o.R);
  }
};

template <class A, class B>
double relative(const A& ours, const B& ref) {
  return (ours - ref).norm() / (1.0 + ref.norm());
}

SerialChain our_chain(const Case& k) {
  UrdfChainOptions opt;
  opt.base = k.base;
  opt.tip = k.tip;
  opt.task = TaskKind::kPose;
  opt.gravity = k.gravity;
  opt.tool = k.tool;
  return SerialChain(parse_urdf_chain(k.xml, k.name, opt));
}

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

enum class Inertias { kAsImported, kExact };

// the worst errors over `states` states; NaN (and a failure) when MuJoCo's model is not the
// chain (a load error, other joints, no tip body)
Errors compare(const Case& k, std::uint64_t seed, int states, Inertias inertias) {
  Errors e;
  const auto broken = [&e] {
    e.M = e.bias = e.J = e.x = e.R = std::numeric_limits<double>::quiet_NaN();
    return e;
  };
  std::string error;
  const ModelPtr m = testing::load_urdf(k.mj_xml, false, error);
  if (!m) {
    ADD_FAILURE() << k.name << ": " << error;
    return broken();
  }
  if (inertias == Inertias::kExact && !set_exact_inertias(*m, k.mj_xml, error)) {
    ADD_FAILURE() << k.name << ": " << error;
    return broken();
  }
  const SerialChain arm = our_chain(k);
  const int n = arm.dof();
  if (m->nv != n || m->nq != n) {
    ADD_FAILURE() << k.name << ": MuJoCo has nq " << m->nq << ", nv " << m->nv << ", ours " << n;
    return broken();
  }
  // our joints in MuJoCo's order
  std::vector<int> qadr(static_cast<std::size_t>(n)), vadr(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = arm.description().joints[static_cast<std::size_t>(i)];
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
    if (id < 0 || m->jnt_type[id] != (j.prismatic ? mjJNT_SLIDE : mjJNT_HINGE)) {
      ADD_FAILURE() << k.name << ": joint " << j.name << " not in MuJoCo's model as expected";
      return broken();
    }
    qadr[static_cast<std::size_t>(i)] = m->jnt_qposadr[id];
    vadr[static_cast<std::size_t>(i)] = m->jnt_dofadr[id];
  }
  for (int v = 0; v < m->nv; ++v) {
    EXPECT_EQ(m->dof_damping[v], 0.0) << k.name;
    EXPECT_EQ(m->dof_armature[v], 0.0) << k.name;
    EXPECT_EQ(m->dof_frictionloss[v], 0.0) << k.name;
    m->dof_damping[v] = m->dof_armature[v] = m->dof_frictionloss[v] = 0.0;
  }
  for (int a = 0; a < 3; ++a) m->opt.gravity[a] = k.gravity[a];
  const int tip = mj_name2id(m.get(), mjOBJ_BODY, k.tip.c_str());
  if (tip < 0) {
    ADD_FAILURE() << k.name << ": no body " << k.tip << " in MuJoCo's model";
    return broken();
  }
  DataPtr d(mj_makeData(m.get()));

  RobotData rd = make_data(arm);
  VectorQ q, dq;
  std::mt19937_64 rng(seed);
  std::vector<mjtNum> full(static_cast<std::size_t>(n * n)), jacp(3 * static_cast<std::size_t>(n)),
      jacr(3 * static_cast<std::size_t>(n));
  Eigen::MatrixXd M(n, n), J(6, n);
  Eigen::VectorXd bias(n);
  for (int s = 0; s < states; ++s) {
    random_state(arm, rng, q, dq);
    for (int i = 0; i < n; ++i) {
      d->qpos[qadr[static_cast<std::size_t>(i)]] = q[i];
      d->qvel[vadr[static_cast<std::size_t>(i)]] = dq[i];
    }
    mj_forward(m.get(), d.get());
    mj_fullM(m.get(), full.data(), d->qM);
    const Eigen::Map<const RowMajor> R_tip(d->xmat + 9 * tip, 3, 3);
    const Eigen::Map<const Eigen::Vector3d> p_tip(d->xpos + 3 * tip);
    const Eigen::Vector3d point = p_tip + R_tip * k.tool.t;
    mj_jac(m.get(), d.get(), jacp.data(), jacr.data(), point.data(), tip);
    for (int i = 0; i < n; ++i) {
      const int vi = vadr[static_cast<std::size_t>(i)];
      bias[i] = d->qfrc_bias[vi];
      for (int j = 0; j < n; ++j) {
        M(i, j) = full[static_cast<std::size_t>(vi * n + vadr[static_cast<std::size_t>(j)])];
      }
      for (int r = 0; r < 3; ++r) {
        J(r, i) = jacp[static_cast<std::size_t>(r * n + vi)];
        J(3 + r, i) = jacr[static_cast<std::size_t>(r * n + vi)];
      }
    }
    arm.compute(q, dq, rd);
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    arm.tool_frame(q, p, R);
    const Eigen::Matrix3d R_tool = R_tip * k.tool.R;
    e.M = testing::worst_of(e.M, relative(rd.M, M));
    e.bias = testing::worst_of(e.bias, relative(rd.c + rd.g, bias));
    e.J = testing::worst_of(e.J, relative(rd.J, J));
    e.x = testing::worst_of(e.x, relative(rd.x, point));
    e.x = testing::worst_of(e.x, relative(p, point));
    e.R = testing::worst_of(e.R, relative(R, R_tool));
  }
  return e;
}

void print(const std::string& name, int dof, const Errors& e, Inertias inertias) {
  std::printf("%-30s dof %d  %s  worst rel: M %.2e  C dq + G %.2e  J %.2e  x %.2e  R %.2e\n",
              name.c_str(), dof, inertias == Inertias::kExact ? "exact I " : "imported", e.M,
              e.bias, e.J, e.x, e.R);
}

void expect_match(const Errors& e, const std::string& what, Inertias inertias) {
  const double dyn_tol = inertias == Inertias::kExact ? kTol : kImportTol;
  const std::string how = inertias == Inertias::kExact ? " (exact inertias)" : " (as imported)";
  EXPECT_LT(e.M, dyn_tol) << what << how << ": M(q) vs mj_fullM";
  EXPECT_LT(e.bias, dyn_tol) << what << how << ": C(q, dq) dq + G(q) vs qfrc_bias";
  EXPECT_LT(e.J, kTol) << what << how << ": pose J vs mj_jac at the tool point";
  EXPECT_LT(e.x, kTol) << what << how << ": tool point vs xpos";
  EXPECT_LT(e.R, kTol) << what << how << ": tool rotation vs xmat";
}

constexpr Inertias kBoth[] = {Inertias::kExact, Inertias::kAsImported};

Case shipped(const std::string& name, const std::string& base, const std::string& tip,
             const Eigen::Vector3d& gravity) {
  Case k;
  k.name = name;
  k.xml = k.mj_xml = read_text(robot_file(name));
  k.base = base;
  k.tip = tip;
  k.gravity = gravity;
  return k;
}

void check_shipped(const std::string& name, const std::string& base, const std::string& tip,
                   const Eigen::Vector3d& gravity, std::uint64_t seed) {
  const Eigen::Vector3d tilted(2.1, -3.4, -8.9);
  for (const Inertias inertias : kBoth) {
    Errors all;
    int dof = 0;
    for (const Eigen::Vector3d& g : {gravity, tilted}) {
      const Case k = shipped(name, base, tip, g);
      ASSERT_FALSE(k.xml.empty()) << robot_file(name);
      all.merge(compare(k, seed++, kArmStates, inertias));
      dof = our_chain(k).dof();
    }
    print(name, dof, all, inertias);
    expect_match(all, name, inertias);
  }
}

TEST(UrdfMujocoCheck, Planar2LinkMatchesMujoco) {
  check_shipped("planar_2link", "base", "tool", {0.0, -9.81, 0.0}, 0x3a1c0001);
}

TEST(UrdfMujocoCheck, Ur5eMatchesMujoco) {
  check_shipped("ur5e", "base_link", "tool0", {0.0, 0.0, -9.81}, 0x3a1c0011);
}

TEST(UrdfMujocoCheck, PandaMatchesMujoco) {
  check_shipped("panda", "panda_link0", "panda_link8", {0.0, 0.0, -9.81}, 0x3a1c0021);
}

Case random_case(std::uint64_t seed, testing::RandomUrdf& r) {
  r = testing::random_urdf(seed, {0, seed % 3 == 0});
  Case k;
  k.name = "random " + std::to_string(seed);
  k.xml = k.mj_xml = r.xml;
  k.base = r.base;
  k.tip = r.tip;
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::normal_distribution<double> nd;
  const Eigen::Vector3d g(nd(rng), nd(rng), nd(rng));
  k.gravity = 9.81 * g.normalized();
  return k;
}

TEST(UrdfMujocoCheck, RandomChainsMatchMujoco) {
  for (const Inertias inertias : kBoth) {
    Errors all;
    int prismatic = 0;
    for (std::uint64_t seed = 1; seed <= kRandomChains; ++seed) {
      testing::RandomUrdf r;
      const Case k = random_case(seed, r);
      const Errors e = compare(k, 0x3a1d0000 + seed, kChainStates, inertias);
      print(k.name + " (" + std::to_string(r.prismatic) + " prism.)", r.dof, e, inertias);
      expect_match(e, k.name, inertias);
      all.merge(e);
      prismatic += r.prismatic > 0;
    }
    print("all random chains", 0, all, inertias);
    EXPECT_GE(prismatic, 3);
  }
}

// a tool point off the tip link (mj_jac at that point of the tip body)
TEST(UrdfMujocoCheck, RandomChainsWithAToolMatchMujoco) {
  for (const Inertias inertias : kBoth) {
    Errors all;
    for (std::uint64_t seed = 1; seed <= kRandomChains; ++seed) {
      testing::RandomUrdf r;
      Case k = random_case(seed, r);
      std::mt19937_64 rng(seed + 0x70016);
      std::uniform_real_distribution<double> u(-0.3, 0.3), a(-std::numbers::pi, std::numbers::pi);
      k.tool.R = rpy_rotation(a(rng), a(rng), a(rng));
      k.tool.t = {u(rng), u(rng), u(rng)};
      const Errors e = compare(k, 0x3a1e0000 + seed, kChainStates / 2, inertias);
      print(k.name + " with a tool", r.dof, e, inertias);
      expect_match(e, k.name + " with a tool", inertias);
      all.merge(e);
    }
    print("all, with a tool", 0, all, inertias);
  }
}

// what MuJoCo's importer makes of each link's inertial: the mass and centre of mass exactly, the
// tensor to its eigen-decomposition's round-off (the reason for kImportTol)
TEST(UrdfMujocoCheck, ImportsTheInertias) {
  std::vector<std::string> texts = {read_text(robot_file("planar_2link")),
                                    read_text(robot_file("ur5e")), read_text(robot_file("panda"))};
  for (std::uint64_t seed = 1; seed <= kRandomChains; ++seed) {
    texts.push_back(testing::random_urdf(seed, {0, seed % 3 == 0}).xml);
  }
  double worst_mass = 0.0, worst_com = 0.0, worst_ratio = 0.0, worst_rel = 0.0;
  int bodies = 0;
  for (const std::string& xml : texts) {
    std::string error;
    const ModelPtr m = testing::load_urdf(xml, false, error);
    ASSERT_NE(m, nullptr) << error;
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    ASSERT_NE(model, nullptr);
    for (int b = 1; b < m->nbody; ++b) {
      const std::optional<LinkInertia> in =
          urdf_inertia(*model, mj_id2name(m.get(), mjOBJ_BODY, b));
      if (!in) continue;  // MuJoCo's own guess for a link without an inertial plays no part
      ++bodies;
      const Eigen::Map<const Eigen::Vector3d> ipos(m->body_ipos + 3 * b);
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(in->I);
      const double spread = es.eigenvalues().maxCoeff() - es.eigenvalues().minCoeff();
      const double dI = (mujoco_inertia(*m, b) - in->I).norm();
      worst_mass = testing::worst_of(worst_mass, std::abs(m->body_mass[b] - in->mass) / in->mass);
      worst_com = testing::worst_of(worst_com, (ipos - in->com).norm());
      worst_ratio = testing::worst_of(worst_ratio, dI / (spread + 1e-300));
      worst_rel = testing::worst_of(worst_rel, dI / in->I.norm());
      EXPECT_LE(dI, kEigTol * spread + 1e-14 * in->I.norm())
          << mj_id2name(m.get(), mjOBJ_BODY, b) << " of " << model->getName();
    }
  }
  std::printf(
      "%d bodies: worst mass rel %.2e, centre of mass %.2e m, |dI| %.2e of the moments' "
      "spread, %.2e of |I|\n",
      bodies, worst_mass, worst_com, worst_ratio, worst_rel);
  EXPECT_LE(worst_mass, 1e-15);
  EXPECT_LE(worst_com, 1e-15);
}

// every comparison can fail: MuJoCo reads the Panda with joint 4's origin moved by 0.1 mm
TEST(UrdfMujocoCheck, DetectsAMovedJoint) {
  Case k = shipped("panda", "panda_link0", "panda_link8", {0.0, 0.0, -9.81});
  const std::string from = "<origin xyz=\"0.0825 0 0\" rpy=\"1.5707963267948966 0 0\"/>";
  const auto at = k.mj_xml.find(from);
  ASSERT_NE(at, std::string::npos);
  k.mj_xml.replace(at, from.size(), "<origin xyz=\"0.0826 0 0\" rpy=\"1.5707963267948966 0 0\"/>");
  const Errors e = compare(k, 0x3a1f0001, 20, Inertias::kExact);
  print("panda, MuJoCo's joint 4 moved", 7, e, Inertias::kExact);
  EXPECT_GT(e.M, 10 * kTol);
  EXPECT_GT(e.bias, 10 * kTol);
  EXPECT_GT(e.J, 10 * kTol);
  EXPECT_GT(e.x, 10 * kTol);
  EXPECT_LE(e.R, kTol);  // a translation only
}

// a wrong mass is seen by the dynamics but not by the kinematics
TEST(UrdfMujocoCheck, DetectsAWrongMass) {
  Case k = shipped("ur5e", "base_link", "tool0", {0.0, 0.0, -9.81});
  const std::string from = "<mass value=\"2.846\"/>";
  const auto at = k.mj_xml.find(from);
  ASSERT_NE(at, std::string::npos);
  k.mj_xml.replace(at, from.size(), "<mass value=\"2.847\"/>");
  const Errors e = compare(k, 0x3a1f0002, 20, Inertias::kExact);
  print("ur5e, MuJoCo's forearm mass +1 g", 6, e, Inertias::kExact);
  EXPECT_GT(e.M, 10 * kTol);
  EXPECT_GT(e.bias, 10 * kTol);
  EXPECT_LE(e.J, kTol);
  EXPECT_LE(e.x, kTol);
}

// the benchmarks' MuJoCo model (tests/support/urdf_mujoco.hpp): the URDF with static bodies
// fused and a site at a tool, rebuilt through MJCF, computes what MuJoCo's import of the URDF
// computes (M, qfrc_bias, and mj_jacSite equal to mj_jac at the tool point), and the site sits
// at our tool point; a site put at another point is seen
TEST(UrdfMujocoCheck, ToolSiteModelIsTheImportedUrdf) {
  struct Arm {
    std::string name, base, tip;
  };
  for (const Arm& a :
       {Arm{"ur5e", "base_link", "tool0"}, Arm{"panda", "panda_link0", "panda_link8"}}) {
    const std::string xml = read_text(robot_file(a.name));
    UrdfChainOptions opt;
    opt.base = a.base;
    opt.tip = a.tip;
    opt.task = TaskKind::kPose;
    opt.tool.R = rpy_rotation(0.3, -1.1, 2.0);
    opt.tool.t = {0.02, -0.05, 0.12};
    const SerialChain arm(parse_urdf_chain(xml, a.name, opt));
    const int n = arm.dof();
    const std::string last = arm.description().joints.back().name;
    std::string error;
    const ModelPtr imported = testing::load_urdf(xml, true, error);
    ASSERT_NE(imported, nullptr) << error;
    const ModelPtr sited =
        testing::load_urdf_with_site(xml, last, arm.description().tool, "tool", error);
    ASSERT_NE(sited, nullptr) << error;
    Transform off = arm.description().tool;
    off.t.x() += 1e-4;
    const ModelPtr moved = testing::load_urdf_with_site(xml, last, off, "tool", error);
    ASSERT_NE(moved, nullptr) << error;
    ASSERT_EQ(imported->nv, n);
    ASSERT_EQ(sited->nbody, imported->nbody);
    const int site = mj_name2id(sited.get(), mjOBJ_SITE, "tool");
    ASSERT_GE(site, 0);
    const int body = imported->jnt_bodyid[mj_name2id(imported.get(), mjOBJ_JOINT, last.c_str())];
    DataPtr di(mj_makeData(imported.get())), ds(mj_makeData(sited.get())),
        dm(mj_makeData(moved.get()));
    std::mt19937_64 rng(0x3a1f0003);
    VectorQ q, dq;
    RobotData rd = make_data(arm);
    double worst_m = 0.0, worst_bias = 0.0, worst_jac = 0.0, worst_x = 0.0, moved_jac = 0.0;
    const auto un = static_cast<std::size_t>(n);
    std::vector<mjtNum> Mi(un * un), Ms(un * un), jpi(3 * un), jri(3 * un), jps(3 * un),
        jrs(3 * un);
    for (int s = 0; s < 50; ++s) {
      random_state(arm, rng, q, dq);
      for (mjData* d : {di.get(), ds.get(), dm.get()}) {
        // the chain's joints are MuJoCo's, in order (the URDF's order, nothing else moves)
        for (int i = 0; i < n; ++i) {
          d->qpos[i] = q[i];
          d->qvel[i] = dq[i];
        }
      }
      mj_forward(imported.get(), di.get());
      mj_forward(sited.get(), ds.get());
      mj_forward(moved.get(), dm.get());
      mj_fullM(imported.get(), Mi.data(), di->qM);
      mj_fullM(sited.get(), Ms.data(), ds->qM);
      const Eigen::Map<const RowMajor> R_b(di->xmat + 9 * body, 3, 3);
      const Eigen::Vector3d point =
          Eigen::Map<const Eigen::Vector3d>(di->xpos + 3 * body) + R_b * arm.description().tool.t;
      mj_jac(imported.get(), di.get(), jpi.data(), jri.data(), point.data(), body);
      mj_jacSite(sited.get(), ds.get(), jps.data(), jrs.data(), site);
      for (std::size_t k = 0; k < un * un; ++k) {
        worst_m = std::max(worst_m, std::abs(Mi[k] - Ms[k]));
      }
      for (int i = 0; i < n; ++i) {
        worst_bias = std::max(worst_bias, std::abs(di->qfrc_bias[i] - ds->qfrc_bias[i]));
      }
      for (std::size_t k = 0; k < 3 * un; ++k) {
        worst_jac = std::max({worst_jac, std::abs(jpi[k] - jps[k]), std::abs(jri[k] - jrs[k])});
      }
      arm.compute(q, dq, rd);
      const Eigen::Map<const Eigen::Vector3d> site_x(ds->site_xpos + 3 * site);
      worst_x = std::max(worst_x, (site_x - Eigen::Vector3d(rd.x)).norm());
      mj_jacSite(moved.get(), dm.get(), jps.data(), jrs.data(), site);
      for (std::size_t k = 0; k < 3 * un; ++k) {
        moved_jac = std::max(moved_jac, std::abs(jpi[k] - jps[k]));
      }
    }
    std::printf(
        "%s with a tool site: |dM| %.1e, |d bias| %.1e, |d jac| %.1e, site vs ours %.1e m,"
        " a site moved 0.1 mm: |d jac| %.1e\n",
        a.name.c_str(), worst_m, worst_bias, worst_jac, worst_x, moved_jac);
    EXPECT_LE(worst_m, 1e-14) << a.name;
    EXPECT_LE(worst_bias, 1e-12) << a.name;
    EXPECT_LE(worst_jac, 1e-14) << a.name;
    EXPECT_LE(worst_x, 1e-12) << a.name;
    EXPECT_GT(moved_jac, 1e-5) << a.name;
  }
}

}  // namespace
}  // namespace fuzzyforce
