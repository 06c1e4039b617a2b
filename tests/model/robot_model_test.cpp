#include "fuzzyforce/model/robot_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "fuzzyforce/model/planar_2link.hpp"

namespace fuzzyforce {
namespace {

TEST(TaskSpace, PropertyOneMrIsSymmetricPositiveDefiniteAwayFromSingularities) {
  const Planar2Link arm{Planar2LinkParams{}};
  auto d = make_data(arm);
  auto ts = make_task_space_data(arm);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    VectorQ q(2), dq(2);
    q << u(rng), u(rng);
    dq << u(rng), u(rng);
    if (std::abs(std::sin(q[1])) < 0.05) continue;  // near the stretched/folded singularity
    arm.compute(q, dq, d);
    ASSERT_EQ(compute_task_space(d, ts), Status::kOk);
    const Eigen::Matrix2d Mr = ts.Mr;
    EXPECT_NEAR((Mr - Mr.transpose()).norm(), 0.0, 1e-10 * Mr.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Mr);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

// eq. 4 must be the same dynamics as eq. 1: for any tau, the qdd of eq. 1 mapped to
// r_ddot = J qdd + Jdot dq satisfies M_r r_ddot + C_r r_dot + G_r = J^-T tau
TEST(TaskSpace, TaskSpaceDynamicsAgreeWithJointSpace) {
  Planar2LinkParams p;
  p.m = {1.0, 0.5};
  p.gravity = {0.3, -9.81};
  const Planar2Link arm{p};
  auto d = make_data(arm);
  auto ts = make_task_space_data(arm);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 500; ++i) {
    VectorQ q(2), dq(2);
    q << u(rng), 0.3 + std::abs(u(rng));
    dq << u(rng), u(rng);
    const Eigen::Vector2d tau(u(rng), u(rng));
    arm.compute(q, dq, d);
    ASSERT_EQ(compute_task_space(d, ts), Status::kOk);
    const Eigen::Matrix2d M = d.M;
    const Eigen::Vector2d qdd = M.ldlt().solve(tau - Eigen::Vector2d(d.c + d.g));
    const Eigen::Vector2d rdd = Eigen::Matrix2d(d.J) * qdd + Eigen::Vector2d(d.Jdot_dq);
    const Eigen::Vector2d lhs = Eigen::Matrix2d(ts.Mr) * rdd + Eigen::Vector2d(ts.Cr_rdot + ts.Gr);
    const Eigen::Vector2d rhs = Eigen::Matrix2d(ts.Jinv).transpose() * tau;
    EXPECT_NEAR((lhs - rhs).norm(), 0.0, 1e-9 * (1.0 + rhs.norm()));
  }
}

TEST(TaskSpace, SingularJacobianIsReportedNotInverted) {
  const Planar2Link arm{Planar2LinkParams{}};
  auto d = make_data(arm);
  auto ts = make_task_space_data(arm);
  VectorQ q(2), dq(2);
  q << 0.4, 0.0;  // stretched: det J = l1 l2 sin q2 = 0
  dq << 0.0, 0.0;
  arm.compute(q, dq, d);
  EXPECT_EQ(compute_task_space(d, ts), Status::kSingular);
}

}  // namespace
}  // namespace fuzzyforce
