// The general (non-2x2) code paths of the task-space layer and of eq. 7, on a 3-link planar arm
// with the task (x, y, phi) (tests/support/planar_nlink.hpp): a square 3x3 Jacobian, so that
// compute_task_space takes its 3x3 inverse and bounded-dynamic products, and the controller its
// general torque. Every result is compared with a dense Eigen reference written out here.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <string>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/model/robot_model.hpp"
#include "support/planar_nlink.hpp"
#include "support/worst.hpp"

namespace fuzzyforce {
namespace {

using testing::lopsided_nlink;
using testing::PlanarNLink;

constexpr double kRel = 1e-10;

// relative distance of a result from its reference
double rel(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).norm() / want.norm();
}

struct Rng {
  std::mt19937_64 rng{0x3a11c0de};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  double operator()() { return u(rng); }
  Eigen::VectorXd vec(int n, double scale) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = scale * u(rng);
    return v;
  }
};

// a random state of the 3-link arm whose elbow (q_1) keeps |sin q_1| >= 0.2: det J = l_0 l_1
// sin q_1 (the wrist is p_2, the last joint only turns the tool)
void random_state(Rng& r, VectorQ& q, VectorQ& dq) {
  q = VectorQ(r.vec(3, M_PI));
  while (std::abs(std::sin(q[1])) < 0.2) q[1] = M_PI * r();
  dq = VectorQ(r.vec(3, 2.0));
}

TEST(GeneralPath, TaskSpaceOnThreeLinksMatchesADenseReference) {
  const PlanarNLink arm(lopsided_nlink(3));
  RobotData d = make_data(arm);
  TaskSpaceData ts = make_task_space_data(arm);
  Rng r;
  testing::Worst Jinv, Mr, Cr, Gr, det;
  for (int s = 0; s < 500; ++s) {
    VectorQ q, dq;
    random_state(r, q, dq);
    arm.compute(q, dq, d);
    ASSERT_EQ(compute_task_space(d, ts), Status::kOk);
    EXPECT_FALSE(ts.damped);
    // the dense reference: J^-1 from Eigen's partial-pivoting LU, eq. 4 written out
    const Eigen::MatrixXd J = d.J, M = d.M;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
    const Eigen::MatrixXd Ji = lu.inverse();
    const Eigen::MatrixXd Mr_ref = Ji.transpose() * M * Ji;
    const Eigen::VectorXd Cr_ref =
        Ji.transpose() * Eigen::VectorXd(d.c) - Mr_ref * Eigen::VectorXd(d.Jdot_dq);
    const Eigen::VectorXd Gr_ref = Ji.transpose() * Eigen::VectorXd(d.g);
    Jinv.add(rel(ts.Jinv, Ji));
    Mr.add(rel(ts.Mr, Mr_ref));
    Cr.add(rel(ts.Cr_rdot, Cr_ref));
    Gr.add(rel(ts.Gr, Gr_ref));
    const double l0l1_sin = arm.params().l[0] * arm.params().l[1] * std::sin(q[1]);
    det.add(std::abs(ts.det_J - lu.determinant()) / std::abs(l0l1_sin) +
            std::abs(ts.det_J - l0l1_sin) / std::abs(l0l1_sin));
  }
  EXPECT_LT(Jinv.value, kRel) << "J^-1";
  EXPECT_LT(Mr.value, kRel) << "M_r = J^-T M J^-1";
  EXPECT_LT(Cr.value, kRel) << "C_r r_dot = J^-T C dq - M_r Jdot dq";
  EXPECT_LT(Gr.value, kRel) << "G_r = J^-T G";
  EXPECT_LT(det.value, kRel) << "det J (LU and l_0 l_1 sin q_1)";
}

// eq. 4 is eq. 1 in other coordinates: for any tau, the joint acceleration of eq. 1 mapped to
// r_ddot = J qdd + Jdot dq satisfies M_r r_ddot + C_r r_dot + G_r = J^-T tau
TEST(GeneralPath, TaskSpaceDynamicsAgreeWithJointSpaceOnThreeLinks) {
  const PlanarNLink arm(lopsided_nlink(3));
  RobotData d = make_data(arm);
  TaskSpaceData ts = make_task_space_data(arm);
  Rng r;
  testing::Worst worst;
  for (int s = 0; s < 500; ++s) {
    VectorQ q, dq;
    random_state(r, q, dq);
    const Eigen::VectorXd tau = r.vec(3, 5.0);
    arm.compute(q, dq, d);
    ASSERT_EQ(compute_task_space(d, ts), Status::kOk);
    const Eigen::MatrixXd M = d.M, J = d.J;
    const Eigen::VectorXd qdd = M.ldlt().solve(tau - Eigen::VectorXd(d.c + d.g));
    const Eigen::VectorXd rdd = J * qdd + Eigen::VectorXd(d.Jdot_dq);
    const Eigen::VectorXd lhs = Eigen::MatrixXd(ts.Mr) * rdd + Eigen::VectorXd(ts.Cr_rdot + ts.Gr);
    const Eigen::VectorXd rhs = J.transpose().partialPivLu().solve(tau);
    worst.add((lhs - rhs).norm() / (1.0 + rhs.norm()));
  }
  EXPECT_LT(worst.value, 1e-9);
}

// below w_min the 3x3 inverse is replaced by J^T (J J^T + mu^2 I)^-1 with
// mu^2 = (1 - (w / w_min)^2) mu_max^2, w = |det J|
TEST(GeneralPath, DampedInverseOnThreeLinksIsTheDenseDampedLeastSquares) {
  const PlanarNLink arm(lopsided_nlink(3));
  RobotData d = make_data(arm);
  TaskSpaceData ts = make_task_space_data(arm);
  const double w_min = 0.1, mu_max = 0.2;
  Rng r;
  testing::Worst worst;
  int damped = 0;
  for (int s = 0; s < 200; ++s) {
    VectorQ q(3), dq(3);
    q << M_PI * r(), 0.1 * r(), M_PI * r();  // |det J| = l_0 l_1 |sin q_1| < 0.0315 < w_min
    dq = VectorQ(r.vec(3, 2.0));
    arm.compute(q, dq, d);
    ASSERT_EQ(compute_task_space(d, ts, w_min, mu_max), Status::kOk);
    ASSERT_TRUE(ts.damped);
    ++damped;
    const Eigen::MatrixXd J = d.J;
    const double w = std::abs(J.partialPivLu().determinant());
    const double mu2 = (1.0 - (w / w_min) * (w / w_min)) * mu_max * mu_max;
    const Eigen::MatrixXd A = J * J.transpose() + mu2 * Eigen::MatrixXd::Identity(3, 3);
    const Eigen::MatrixXd Jinv_ref = J.transpose() * A.partialPivLu().inverse();
    worst.add(rel(ts.Jinv, Jinv_ref));
    const Eigen::MatrixXd Mr_ref = Jinv_ref.transpose() * Eigen::MatrixXd(d.M) * Jinv_ref;
    worst.add(rel(ts.Mr, Mr_ref));
  }
  EXPECT_EQ(damped, 200);
  EXPECT_LT(worst.value, kRel);
}

// a 2-link arm with the task (x, y, phi) has a 3x2 Jacobian: more task rows than joints, no
// inverse of any kind, so no eq. 7 (a redundant arm, fewer rows than joints, is the operational
// space path of operational_space_test.cpp)
TEST(GeneralPath, OverdeterminedTaskIsRefused) {
  const auto model = std::make_shared<const PlanarNLink>(lopsided_nlink(2));
  const PlanarNLink& arm = *model;
  RobotData d = make_data(arm);
  TaskSpaceData ts = make_task_space_data(arm);
  VectorQ q(2), dq(2);
  q << 0.3, 1.1;
  dq << 0.5, -0.2;
  arm.compute(q, dq, d);
  // J M^-1 J^T is 3x3 of rank 2: singular
  EXPECT_EQ(compute_task_space(d, ts), Status::kSingular);
  try {
    ImpedanceController ctrl(model, ForceTargets{10.0, 12.0, 1.0}, 1.2, 15.0, 60.0);
    FAIL() << "accepted a 3x2 Jacobian";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least as many joints as task rows"), std::string::npos)
        << e.what();
  }
}

// eq. 7 on the 3-link arm, written out with dense Eigen:
//   tau = J^T [M_r (a_d + (d_m e_dot + k_m e + f - f_dm n) / m_m) + C_r r_dot + G_r - f]
TEST(GeneralPath, ImpedanceControllerOnThreeLinksIsEquationSeven) {
  const auto model = std::make_shared<const PlanarNLink>(lopsided_nlink(3));
  const PlanarNLink& arm = *model;
  const ForceTargets targets{10.0, 12.0, 1.0};
  Rng r;
  ControlInput in = make_control_input(arm);
  ControlOutput out = make_control_output(arm);
  RobotData d = make_data(arm);
  for (const auto& [m_m, d_m, k_m] : {std::array{1.2, 15.0, 60.0}, std::array{0.4, 3.0, 500.0}}) {
    ImpedanceController ctrl(model, targets, m_m, d_m, k_m);
    testing::Worst worst;
    for (int s = 0; s < 300; ++s) {
      random_state(r, in.q, in.dq);
      const double a = M_PI * r();
      in.normal << std::cos(a), std::sin(a), 0.0;  // a planar normal: no moment
      in.force = (10.0 + 5.0 * r()) * in.normal + VectorX(r.vec(3, 1.0));  // and a wrench
      VectorX x;
      arm.forward_kinematics(in.q, x);
      in.x_d = x + VectorX(r.vec(3, 0.01));
      in.v_d = VectorX(r.vec(3, 0.3));
      in.a_d = VectorX(r.vec(3, 1.0));
      ASSERT_EQ(ctrl.update(in, out), Status::kOk);
      ASSERT_EQ(out.tau.size(), 3);

      arm.compute(in.q, in.dq, d);
      const Eigen::MatrixXd J = d.J, M = d.M;
      const Eigen::MatrixXd Ji = J.partialPivLu().inverse();
      const Eigen::MatrixXd Mr = Ji.transpose() * M * Ji;
      const Eigen::VectorXd dq = in.dq;
      const Eigen::VectorXd Cr_rdot =
          Ji.transpose() * Eigen::VectorXd(d.c) - Mr * Eigen::VectorXd(d.Jdot_dq);
      const Eigen::VectorXd Gr = Ji.transpose() * Eigen::VectorXd(d.g);
      const Eigen::VectorXd e = Eigen::VectorXd(in.x_d) - Eigen::VectorXd(x);
      const Eigen::VectorXd e_dot = Eigen::VectorXd(in.v_d) - J * dq;
      const Eigen::VectorXd f = in.force, n = in.normal;
      const Eigen::VectorXd w =
          Eigen::VectorXd(in.a_d) + (d_m * e_dot + k_m * e + f - targets.f_dm * n) / m_m;
      const Eigen::VectorXd tau = J.transpose() * (Mr * w + Cr_rdot + Gr - f);
      worst.add(rel(out.tau, tau));
      EXPECT_EQ(out.d_m, d_m);
      EXPECT_EQ(out.k_m, k_m);
      EXPECT_NEAR(out.f_m, n.dot(f), 1e-14 * f.norm());
      EXPECT_FALSE(out.damped_inverse);
    }
    EXPECT_LT(worst.value, kRel) << "m_m " << m_m << ", d_m " << d_m << ", k_m " << k_m;
  }
}

}  // namespace
}  // namespace fuzzyforce
