// SerialChain (Featherstone's algorithms in base coordinates) against closed forms, finite
// differences and its own invariants, on the shipped arms and on seeded random chains
#include "fuzzyforce/model/serial_chain.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/sim/integrator.hpp"
#include "support/worst.hpp"
#include "support/sanitizers.hpp"

namespace fuzzyforce {
namespace {

const std::string kRobots = std::string(FF_SOURCE_DIR) + "/robots/";

struct Arm {
  const char* file;
  const char* base;
  const char* tip;
};
constexpr Arm kArms[] = {{"planar_2link.urdf", "base", "tool"},
                         {"ur5e.urdf", "base_link", "tool0"},
                         {"panda.urdf", "panda_link0", "panda_link8"}};

SerialChain shipped(const Arm& a, TaskKind task, Eigen::Vector3d gravity = {0.0, 0.0, -9.81}) {
  UrdfChainOptions o;
  o.base = a.base;
  o.tip = a.tip;
  o.task = task;
  o.gravity = gravity;
  return SerialChain(read_urdf_chain(kRobots + a.file, o));
}

using Rng = std::mt19937_64;
double uniform(Rng& r, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(r); }

Eigen::Vector3d random_unit(Rng& r) {
  Eigen::Vector3d v(uniform(r, -1, 1), uniform(r, -1, 1), uniform(r, -1, 1));
  return v.norm() < 1e-3 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(v.normalized());
}

Eigen::Matrix3d random_rotation(Rng& r) {
  return Eigen::AngleAxisd(uniform(r, -M_PI, M_PI), random_unit(r)).toRotationMatrix();
}

// a random physical inertia: principal moments satisfying the triangle inequality, turned
Eigen::Matrix3d random_inertia(Rng& r) {
  const double a = uniform(r, 0.01, 0.2), b = uniform(r, 0.01, 0.2);
  const double c = uniform(r, std::abs(a - b) + 1e-3, a + b);
  const Eigen::Matrix3d R = random_rotation(r);
  return R * Eigen::Vector3d(a, b, c).asDiagonal() * R.transpose();
}

// n joints with random axes, offsets and bodies; every third joint prismatic
ChainDescription random_chain(Rng& r, int n, TaskKind task) {
  ChainDescription d;
  for (int i = 0; i < n; ++i) {
    ChainJoint j;
    j.name = "j" + std::to_string(i);
    j.prismatic = i % 3 == 2;
    j.X_tree = {random_rotation(r), Eigen::Vector3d(uniform(r, -0.3, 0.3), uniform(r, -0.3, 0.3),
                                                    uniform(r, 0.05, 0.4))};
    j.axis = random_unit(r);
    j.body = {uniform(r, 0.2, 3.0),
              Eigen::Vector3d(uniform(r, -0.2, 0.2), uniform(r, -0.2, 0.2), uniform(r, -0.2, 0.2)),
              random_inertia(r)};
    d.joints.push_back(j);
  }
  d.tool = {random_rotation(r), Eigen::Vector3d(0.02, -0.05, 0.1)};
  d.gravity = Eigen::Vector3d(0.3, -0.8, -9.7);
  d.task = task;
  return d;
}

VectorQ random_q(Rng& r, int n, double span = 1.5) {
  VectorQ q(n);
  for (int i = 0; i < n; ++i) q[i] = uniform(r, -span, span);
  return q;
}

RobotData computed(const RobotModel& m, const VectorQ& q, const VectorQ& dq) {
  RobotData d = make_data(m);
  m.compute(q, dq, d);
  return d;
}

double rel(const auto& a, const auto& b) { return (a - b).norm() / (1.0 + b.norm()); }

// the paper's arm read from robots/planar_2link.urdf with task planar and gravity -y is the
// closed-form Planar2Link
TEST(SerialChain, PlanarTwoLinkUrdfIsThePapersArm) {
  const SerialChain chain = shipped(kArms[0], TaskKind::kPlanar, {0.0, -9.81, 0.0});
  const Planar2Link paper{Planar2LinkParams{}};
  ASSERT_EQ(chain.dof(), 2);
  ASSERT_EQ(chain.task_dim(), 2);
  Rng r(7);
  testing::Worst worst;
  for (int k = 0; k < 200; ++k) {
    const VectorQ q = random_q(r, 2, 3.0), dq = random_q(r, 2, 2.0);
    const RobotData a = computed(chain, q, dq), b = computed(paper, q, dq);
    for (double e : {rel(a.M, b.M), rel(a.c, b.c), rel(a.g, b.g), rel(a.x, b.x), rel(a.J, b.J),
                     rel(a.xdot, b.xdot), rel(a.Jdot_dq, b.Jdot_dq)}) {
      worst.add(e);
    }
    worst.add(std::abs(chain.kinetic_energy(q, dq) - paper.kinetic_energy(q, dq)));
    worst.add(std::abs(chain.potential_energy(q) - paper.potential_energy(q)));
  }
  EXPECT_LT(worst.value, 1e-12);
}

// Property 1 and the energy: M symmetric positive definite, 1/2 dq^T M dq the kinetic energy
// summed over the bodies; G the gradient of the potential energy (central differences)
TEST(SerialChain, InertiaEnergyAndGravityAgree) {
  Rng r(11);
  for (int n = 1; n <= kMaxDof; ++n) {
    const SerialChain chain(random_chain(r, n, TaskKind::kPose));
    for (int k = 0; k < 20; ++k) {
      const VectorQ q = random_q(r, n), dq = random_q(r, n);
      const RobotData d = computed(chain, q, dq);
      EXPECT_LT((d.M - d.M.transpose()).norm(), 1e-12 * d.M.norm());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(d.M)).eigenvalues().minCoeff(), 0.0);
      EXPECT_NEAR(0.5 * dq.dot(d.M * dq), chain.kinetic_energy(q, dq),
                  1e-12 * (1.0 + chain.kinetic_energy(q, dq)));
      for (int i = 0; i < n; ++i) {
        VectorQ e = VectorQ::Zero(n);
        e[i] = 1e-6;
        const double fd = (chain.potential_energy(q + e) - chain.potential_energy(q - e)) / 2e-6;
        EXPECT_NEAR(d.g[i], fd, 1e-7 * (1.0 + std::abs(fd))) << "n " << n << " joint " << i;
      }
    }
  }
}

// RNEA against CRBA: c from the Christoffel symbols of M (central differences),
// c_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) dq_j dq_k; and C dq = c with dM/dt - 2C skew
// (Property 2, dM/dt = sum_k dM/dq_k dq_k)
TEST(SerialChain, CoriolisFromChristoffelAndPropertyTwo) {
  Rng r(13);
  for (int n = 1; n <= kMaxDof; ++n) {
    const SerialChain chain(random_chain(r, n, TaskKind::kPosition));
    for (int k = 0; k < 10; ++k) {
      const VectorQ q = random_q(r, n), dq = random_q(r, n);
      const RobotData d = computed(chain, q, dq);
      std::vector<MatrixQ> dM(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        VectorQ e = VectorQ::Zero(n);
        e[i] = 1e-6;
        dM[static_cast<std::size_t>(i)] =
            (computed(chain, q + e, dq).M - computed(chain, q - e, dq).M) / 2e-6;
      }
      VectorQ c = VectorQ::Zero(n);
      MatrixQ Mdot = MatrixQ::Zero(n, n);
      for (int i = 0; i < n; ++i) {
        Mdot += dM[static_cast<std::size_t>(i)] * dq[i];
        for (int j = 0; j < n; ++j) {
          for (int l = 0; l < n; ++l) {
            c[i] += (dM[static_cast<std::size_t>(l)](i, j) - 0.5 * dM[static_cast<std::size_t>(i)](j, l)) *
                    dq[j] * dq[l];
          }
        }
      }
      EXPECT_LT(rel(d.c, c), 1e-7) << "n " << n;
      MatrixQ C;
      chain.coriolis_matrix(q, dq, C);
      EXPECT_LT(rel(VectorQ(C * dq), d.c), 1e-12) << "n " << n;
      const MatrixQ N = Mdot - 2.0 * C;
      EXPECT_LT((N + N.transpose()).norm(), 1e-6 * (1.0 + Mdot.norm())) << "n " << n;
    }
  }
}

// the Jacobian: linear rows from central differences of the tool point, angular rows from
// those of the tool rotation (dR/dq_k R^T = [w_k]x), dJ/dt dq from differences of J dq along dq
TEST(SerialChain, JacobianAndItsRateFromFiniteDifferences) {
  Rng r(17);
  for (int n = 1; n <= kMaxDof; ++n) {
    const SerialChain chain(random_chain(r, n, TaskKind::kPose));
    for (int k = 0; k < 10; ++k) {
      const VectorQ q = random_q(r, n), dq = random_q(r, n);
      const RobotData d = computed(chain, q, dq);
      ASSERT_EQ(d.J.rows(), 6);
      const Transform X = chain.tool_pose(q);
      EXPECT_LT((d.x - VectorX(X.t)).norm(), 1e-14);
      for (int j = 0; j < n; ++j) {
        VectorQ e = VectorQ::Zero(n);
        e[j] = 1e-6;
        const Transform P = chain.tool_pose(q + e), M = chain.tool_pose(q - e);
        const Eigen::Vector3d v = (P.t - M.t) / 2e-6;
        const Eigen::Matrix3d W = (P.R - M.R) / 2e-6 * X.R.transpose();
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
        EXPECT_LT((d.J.block<3, 1>(0, j) - v).norm(), 1e-7 * (1.0 + v.norm()));
        EXPECT_LT((d.J.block<3, 1>(3, j) - w).norm(), 1e-7 * (1.0 + w.norm()));
      }
      const double h = 1e-6;
      const VectorX Jdq_p = computed(chain, VectorQ(q + h * dq), dq).J * dq;
      const VectorX Jdq_m = computed(chain, VectorQ(q - h * dq), dq).J * dq;
      EXPECT_LT(rel(d.Jdot_dq, VectorX((Jdq_p - Jdq_m) / (2 * h))), 1e-6) << "n " << n;
      EXPECT_LT(rel(d.xdot, VectorX(d.J * dq)), 1e-13);
    }
  }
}

// the planar and position tasks are the row subsets of the pose task
// a joint whose axis is reversed, driven by -q and -dq, is the same motion: every joint-space
// quantity of that joint changes sign (M's row and column off the diagonal, C dq, G, J's
// column), nothing else changes; axes along +-x, +-y, +-z (the constructor turns each joint
// frame so that its axis is z: the identity, a half turn and quarter turns)
TEST(SerialChain, AReversedAxisIsTheJointDrivenBackwards) {
  Rng r(0x5e7a0007);
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  double worst = 0.0;
  for (const Eigen::Vector3d& axis : axes) {
    for (int k = 0; k < 7; ++k) {
      ChainDescription d = random_chain(r, 7, TaskKind::kPose);
      d.joints[static_cast<std::size_t>(k)].axis = axis;
      ChainDescription flipped = d;
      flipped.joints[static_cast<std::size_t>(k)].axis = -axis;
      const SerialChain a(d), b(flipped);
      VectorQ q = random_q(r, 7), dq = random_q(r, 7, 3.0);
      const RobotData da = computed(a, q, dq);
      q[k] = -q[k];
      dq[k] = -dq[k];
      const RobotData db = computed(b, q, dq);
      VectorQ sign = VectorQ::Ones(7);
      sign[k] = -1.0;
      const MatrixQ M = sign.asDiagonal() * da.M * sign.asDiagonal();
      worst = testing::worst_of(worst, rel(db.M, M));
      worst = testing::worst_of(worst, rel(db.c, VectorQ(sign.asDiagonal() * da.c)));
      worst = testing::worst_of(worst, rel(db.g, VectorQ(sign.asDiagonal() * da.g)));
      worst = testing::worst_of(worst, rel(db.J, MatrixXQ(da.J * sign.asDiagonal())));
      worst = testing::worst_of(worst, rel(db.Jdot_dq, da.Jdot_dq));
      worst = testing::worst_of(worst, rel(db.x, da.x));
      worst = testing::worst_of(worst, rel(db.xdot, da.xdot));
    }
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(SerialChain, TaskKindsAreRowSubsets) {
  Rng r(19);
  ChainDescription base = random_chain(r, 5, TaskKind::kPose);
  const SerialChain pose(base);
  base.task = TaskKind::kPosition;
  const SerialChain position(base);
  base.task = TaskKind::kPlanar;
  const SerialChain planar(base);
  const VectorQ q = random_q(r, 5), dq = random_q(r, 5);
  const RobotData a = computed(pose, q, dq), b = computed(position, q, dq),
                  c = computed(planar, q, dq);
  EXPECT_EQ(b.J, a.J.topRows(3));
  EXPECT_EQ(c.J, a.J.topRows(2));
  EXPECT_EQ(b.Jdot_dq, a.Jdot_dq.head(3));
  EXPECT_EQ(c.x, a.x.head(2));
  EXPECT_EQ(b.M, a.M);
}

// a passive arm (zero torque, gravity on) keeps its energy: RK4 with dt = 1e-4 over 10 s
TEST(SerialChain, PassiveArmsKeepTheirEnergy) {
  for (const Arm& a : kArms) {
    const SerialChain chain = shipped(a, TaskKind::kPose);
    const int n = chain.dof();
    VectorQ q(n), dq = VectorQ::Zero(n);
    for (int i = 0; i < n; ++i) q[i] = 0.3 + 0.1 * i;
    RobotData d = make_data(chain);
    VectorQ qdd(n);
    auto accel = [&](double, const VectorQ& qs, const VectorQ& dqs) noexcept {
      chain.compute(qs, dqs, d);
      qdd = d.M.llt().solve(VectorQ(-d.c - d.g));
      return Status::kOk;
    };
    const double e0 = chain.kinetic_energy(q, dq) + chain.potential_energy(q);
    double drift = 0.0;
    // 10 s of RK4 at 1e-4 s; 1 s under the sanitizers (tests/support/sanitizers.hpp)
    const int steps = test::kUnderSanitizers ? 10000 : 100000;
    for (int k = 0; k < steps; ++k) {
      accel(0.0, q, dq);
      const VectorQ qdd0 = qdd;
      ASSERT_EQ(integrate(IntegratorType::kRk4, 0.0, 1e-4, qdd0, accel, qdd, q, dq), Status::kOk);
      drift = testing::worst_of(drift, std::abs(chain.kinetic_energy(q, dq) +
                                                chain.potential_energy(q) - e0));
    }
    EXPECT_LT(drift, 1e-6) << a.file;
  }
}

// compute() gives the tool frame's rotation with the dynamics: RobotData::R is tool_frame's R at
// the same q, on every shipped arm and task, and for the paper's closed-form arm
TEST(SerialChain, ComputeGivesTheToolRotation) {
  Rng r(37);
  for (const Arm& a : kArms) {
    for (TaskKind task : {TaskKind::kPosition, TaskKind::kPose}) {
      const SerialChain chain = shipped(a, task);
      const int n = chain.dof();
      RobotData d = make_data(chain);
      for (int k = 0; k < 10; ++k) {
        VectorQ q(n), dq(n);
        for (int i = 0; i < n; ++i) {
          q[i] = uniform(r, -1.5, 1.5);
          dq[i] = uniform(r, -1.0, 1.0);
        }
        chain.compute(q, dq, d);
        Eigen::Vector3d p;
        Eigen::Matrix3d R;
        chain.tool_frame(q, p, R);
        EXPECT_LT((d.R - R).norm(), 1e-14) << a.file;
      }
    }
  }
  const Planar2Link arm(Planar2LinkParams{});
  RobotData d = make_data(arm);
  VectorQ q(2), dq(2);
  q << 0.4, -1.1;
  dq << 0.3, 0.2;
  arm.compute(q, dq, d);
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  arm.tool_frame(q, p, R);
  EXPECT_LT((d.R - R).norm(), 1e-14);
}

// inverse kinematics: FK(IK(x)) = x over random reachable points (FK of random joint values
// inside the limits), from the rest posture; a point out of reach is refused
TEST(SerialChain, InverseKinematicsRoundTrip) {
  for (const Arm& a : {kArms[1], kArms[2]}) {
    const SerialChain chain = shipped(a, TaskKind::kPosition);
    const int n = chain.dof();
    Rng r(23);
    int solved = 0;
    for (int k = 0; k < 30; ++k) {
      VectorQ target(n), rest(n);
      for (int i = 0; i < n; ++i) {
        const JointLimits& l = chain.description().joints[static_cast<std::size_t>(i)].limits;
        const double lo = std::max(l.lower, -2.5), hi = std::min(l.upper, 2.5);
        target[i] = uniform(r, lo, hi);
        rest[i] = 0.5 * (lo + hi);
      }
      VectorX x;
      chain.forward_kinematics(target, x);
      // start near the target's branch: IK is local (damped least squares)
      VectorQ q = rest + 0.3 * (target - rest);
      if (!chain.inverse_kinematics(x, true, q)) continue;
      ++solved;
      VectorX back;
      chain.forward_kinematics(q, back);
      EXPECT_LT((back - x).norm(), 1e-10) << a.file;
    }
    EXPECT_GE(solved, 25) << a.file;
    VectorQ q = VectorQ::Zero(n);
    VectorX far(3);
    far << 5.0, 0.0, 0.5;
    EXPECT_FALSE(chain.inverse_kinematics(far, true, q)) << a.file;
  }
}

// the rest-posture pull for redundant tasks (UR5e and Panda with a 3-row position task): the
// solution reaches x, is no farther from the rest posture than the plain solution from the same
// start, and is a stationary point of |q - rest|^2 on the self-motion manifold: the null-space
// component of q - rest vanishes wherever no joint is at its limit
TEST(SerialChain, InverseKinematicsPullsTowardRest) {
  for (const Arm& a : {kArms[1], kArms[2]}) {
    const SerialChain chain = shipped(a, TaskKind::kPosition);
    const int n = chain.dof();
    Rng r(31);
    int checked = 0, stationary = 0;
    for (int k = 0; k < 20; ++k) {
      VectorQ target(n), rest(n);
      for (int i = 0; i < n; ++i) {
        const JointLimits& l = chain.description().joints[static_cast<std::size_t>(i)].limits;
        const double lo = std::max(l.lower, -2.5), hi = std::min(l.upper, 2.5);
        target[i] = uniform(r, lo, hi);
        rest[i] = 0.5 * (lo + hi) + 0.2 * (target[i] - 0.5 * (lo + hi));
      }
      VectorX x;
      chain.forward_kinematics(target, x);
      const VectorQ seed = rest + 0.5 * (target - rest);
      VectorQ plain = seed, pulled = seed;
      if (!chain.inverse_kinematics(x, true, plain)) continue;
      ASSERT_TRUE(chain.inverse_kinematics_rest(x, true, rest, pulled)) << a.file;
      ++checked;
      VectorX back;
      chain.forward_kinematics(pulled, back);
      EXPECT_LT((back - x).norm(), 1e-10) << a.file;
      EXPECT_LE((pulled - rest).norm(), (plain - rest).norm() + 1e-12) << a.file;
      bool at_limit = false;
      for (int i = 0; i < n; ++i) {
        const JointLimits& l = chain.description().joints[static_cast<std::size_t>(i)].limits;
        at_limit = at_limit || pulled[i] <= l.lower + 1e-9 || pulled[i] >= l.upper - 1e-9;
      }
      if (at_limit) continue;
      RobotData d;
      chain.compute(pulled, VectorQ::Zero(n), d);
      const Eigen::MatrixXd J = d.J.topRows(3);
      const Eigen::MatrixXd N =
          Eigen::MatrixXd::Identity(n, n) - J.completeOrthogonalDecomposition().pseudoInverse() * J;
      const Eigen::VectorXd offset = pulled - rest;
      EXPECT_LT((N * offset).norm(), 1e-5 * std::max(1.0, offset.norm())) << a.file << " case " << k;
      ++stationary;
    }
    EXPECT_GE(checked, 15) << a.file;
    EXPECT_GE(stationary, 10) << a.file;
  }
}

// bad descriptions are refused with a message naming the joint
TEST(SerialChain, RefusesNonPhysicalBodies) {
  Rng r(29);
  ChainDescription d = random_chain(r, 3, TaskKind::kPosition);
  d.joints[1].body.mass = -1.0;
  EXPECT_THROW(SerialChain{d}, std::invalid_argument);
  d = random_chain(r, 3, TaskKind::kPosition);
  d.joints[2].body.I_com(0, 0) = -1.0;
  EXPECT_THROW(SerialChain{d}, std::invalid_argument);
  d = random_chain(r, 3, TaskKind::kPosition);
  d.joints[0].axis.setZero();
  EXPECT_THROW(SerialChain{d}, std::invalid_argument);
  d.joints.clear();
  EXPECT_THROW(SerialChain{d}, std::invalid_argument);
}

}  // namespace
}  // namespace fuzzyforce
