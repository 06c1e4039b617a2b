// The operational-space form of eq. 4 and eq. 7 (Khatib) on the shipped 6- and 7-joint arms:
// Lambda, mu, p against their definitions, the null-space projector, and the closed loop of a
// perfect model following the target impedance exactly.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/core/small_cholesky.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"

namespace fuzzyforce {
namespace {

struct Arm {
  const char* file;
  const char* base;
  const char* tip;
};
constexpr Arm kUr5e{"ur5e.urdf", "base_link", "tool0"};
constexpr Arm kPanda{"panda.urdf", "panda_link0", "panda_link8"};

std::shared_ptr<const SerialChain> shipped(const Arm& a, TaskKind task) {
  UrdfChainOptions o;
  o.base = a.base;
  o.tip = a.tip;
  o.task = task;
  return std::make_shared<const SerialChain>(
      read_urdf_chain(std::string(FF_SOURCE_DIR) + "/robots/" + a.file, o));
}

using Rng = std::mt19937_64;
double uniform(Rng& r, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(r); }

// a random state inside the joint limits, away from them
void random_state(const SerialChain& arm, Rng& r, VectorQ& q, VectorQ& dq) {
  const int n = arm.dof();
  q.resize(n);
  dq.resize(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& l = arm.description().joints[static_cast<std::size_t>(i)].limits;
    const double lo = std::max(l.lower, -2.5), hi = std::min(l.upper, 2.5);
    q[i] = uniform(r, lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
    dq[i] = uniform(r, -1.0, 1.0);
  }
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

struct Case {
  Arm arm;
  TaskKind task;
};

class OperationalSpace : public ::testing::TestWithParam<Case> {};

// Lambda = (J M^-1 J^T)^-1, Jbar = M^-1 J^T Lambda, mu = Jbar^T C dq - Lambda Jdot dq,
// p = Jbar^T G, computed here with dense Eigen inverses
TEST_P(OperationalSpace, MatchesItsDefinitions) {
  const auto arm = shipped(GetParam().arm, GetParam().task);
  RobotData d = make_data(*arm);
  TaskSpaceData ts = make_task_space_data(*arm);
  Rng r(41);
  for (int k = 0; k < 20; ++k) {
    VectorQ q, dq;
    random_state(*arm, r, q, dq);
    arm->compute(q, dq, d);
    ASSERT_EQ(compute_task_space(d, ts), Status::kOk);
    ASSERT_TRUE(ts.operational);
    const Eigen::MatrixXd M = d.M, J = d.J;
    const Eigen::MatrixXd Minv = M.inverse();
    const Eigen::MatrixXd Lambda = (J * Minv * J.transpose()).inverse();
    const Eigen::MatrixXd Jbar = Minv * J.transpose() * Lambda;
    const Eigen::VectorXd mu =
        Jbar.transpose() * Eigen::VectorXd(d.c) - Lambda * Eigen::VectorXd(d.Jdot_dq);
    const Eigen::VectorXd p = Jbar.transpose() * Eigen::VectorXd(d.g);
    EXPECT_LT(rel(ts.Mr, Lambda), 1e-10);
    EXPECT_LT(rel(ts.Jbar, Jbar), 1e-10);
    EXPECT_LT(rel(ts.Cr_rdot, mu), 1e-10);
    EXPECT_LT(rel(ts.Gr, p), 1e-10);
    // Jbar is a generalised inverse of J: J Jbar = I
    EXPECT_LT(rel(J * Jbar, Eigen::MatrixXd::Identity(J.rows(), J.rows())), 1e-10);
  }
}

// N^T = I - J^T Jbar^T: a torque through it accelerates no task coordinate (J M^-1 N^T tau = 0)
// and N^T removes exactly the task forces (N^T J^T F = 0)
TEST_P(OperationalSpace, NullSpaceProjectorAnnihilatesTaskForces) {
  const auto arm = shipped(GetParam().arm, GetParam().task);
  if (arm->dof() == arm->task_dim()) GTEST_SKIP() << "square: no null space";
  RobotData d = make_data(*arm);
  TaskSpaceData ts = make_task_space_data(*arm);
  Rng r(43);
  for (int k = 0; k < 20; ++k) {
    VectorQ q, dq;
    random_state(*arm, r, q, dq);
    arm->compute(q, dq, d);
    ASSERT_EQ(compute_task_space(d, ts), Status::kOk);
    VectorQ tau0(arm->dof()), out(arm->dof());
    for (int i = 0; i < arm->dof(); ++i) tau0[i] = uniform(r, -10, 10);
    null_space_torque(d, ts, tau0, out);
    const Eigen::MatrixXd M = d.M, J = d.J;
    const Eigen::VectorXd xdd = J * M.ldlt().solve(Eigen::VectorXd(out));
    EXPECT_LT(xdd.norm(), 1e-10 * (1.0 + tau0.norm()));
    VectorX F(arm->task_dim());
    for (int i = 0; i < F.size(); ++i) F[i] = uniform(r, -10, 10);
    VectorQ tauF = d.J.transpose() * F;
    null_space_torque(d, ts, tauF, out);
    EXPECT_LT(out.norm(), 1e-10 * (1.0 + tauF.norm()));
  }
}

// the closed loop with a perfect model and no contact: the torque of eq. 7 applied to the same
// arm gives the task acceleration the target impedance asks for, x_ddot = a_d + m_m^-1 (d_m e_dot
// + k_m e - f_dm n) on the position rows and alpha_d + k_o e_o + d_o (omega_d - omega) on the
// angular rows of a pose, whatever the null-space torque does
TEST_P(OperationalSpace, PerfectModelFollowsTheTargetImpedance) {
  const auto arm = shipped(GetParam().arm, GetParam().task);
  const int n = arm->dof(), m = arm->task_dim(), p = m == 6 ? 3 : m;
  constexpr double m_m = 1.5, d_m = 30.0, k_m = 200.0, k_o = 400.0, d_o = 40.0;
  ImpedanceController ctrl(arm, ForceTargets{10.0, 12.0, 1.0}, m_m, d_m, k_m);
  std::vector<double> rest(static_cast<std::size_t>(n), 0.3);
  ctrl.set_null_space(20.0, 5.0, rest);
  ctrl.set_orientation(k_o, d_o);
  ControlInput in = make_control_input(*arm);
  ControlOutput out = make_control_output(*arm);
  RobotData d = make_data(*arm);
  Rng r(47);
  for (int k = 0; k < 20; ++k) {
    random_state(*arm, r, in.q, in.dq);
    arm->compute(in.q, in.dq, d);
    for (int i = 0; i < p; ++i) {
      in.x_d[i] = d.x[i] + uniform(r, -0.01, 0.01);
      in.v_d[i] = uniform(r, -0.1, 0.1);
      in.a_d[i] = uniform(r, -1, 1);
      in.normal[i] = uniform(r, -1, 1);
    }
    in.normal.head(p).normalize();
    in.force.setZero();
    Eigen::Vector3d pos;
    Eigen::Matrix3d R;
    arm->tool_frame(in.q, pos, R);
    in.R_d = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * R;
    ASSERT_EQ(ctrl.update(in, out), Status::kOk);
    // the plant: M qdd = tau - C dq - G (no contact)
    const Eigen::MatrixXd M = d.M;
    const Eigen::VectorXd qdd = M.ldlt().solve(Eigen::VectorXd(out.tau - d.c - d.g));
    const Eigen::VectorXd xdd = Eigen::MatrixXd(d.J) * qdd + Eigen::VectorXd(d.Jdot_dq);
    Eigen::VectorXd want(m);
    const Eigen::VectorXd e = in.x_d.head(p) - d.x, e_dot = in.v_d.head(p) - d.xdot.head(p);
    want.head(p) = in.a_d.head(p) + (d_m * e_dot + k_m * e - 10.0 * in.normal.head(p)) / m_m;
    if (m == 6) {
      const Eigen::AngleAxisd err(in.R_d * R.transpose());
      EXPECT_NEAR(out.rot_err, 0.2, 1e-9);
      want.tail(3) = k_o * err.angle() * err.axis() - d_o * d.xdot.tail<3>();
    }
    EXPECT_LT((xdd - want).norm(), 1e-8 * (1.0 + want.norm())) << "state " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(
    ShippedArms, OperationalSpace,
    ::testing::Values(Case{kPanda, TaskKind::kPosition}, Case{kPanda, TaskKind::kPose},
                      Case{kUr5e, TaskKind::kPosition}, Case{kUr5e, TaskKind::kPose}),
    [](const ::testing::TestParamInfo<Case>& i) {
      return std::string(i.param.arm.file == kPanda.file ? "panda" : "ur5e") +
             (i.param.task == TaskKind::kPose ? "_pose" : "_position");
    });

// the simulator hands the controller its own Cholesky factor of M (ControlInput::mass_factor):
// the operational-space form must then give the same numbers, bit for bit, as when it
// factorises M itself; on every arm and task, including a planar task on a 7-joint arm, which
// takes the general (run-time size) instantiation rather than one of the shipped sizes, and
// which must match the definitions as those do
TEST(OperationalSpaceFactor, AGivenFactorOfMGivesTheSameNumbers) {
  for (const Arm& a : {kPanda, kUr5e}) {
    for (const TaskKind task : {TaskKind::kPlanar, TaskKind::kPosition, TaskKind::kPose}) {
      const auto arm = shipped(a, task);
      RobotData d = make_data(*arm);
      TaskSpaceData own = make_task_space_data(*arm), given = make_task_space_data(*arm);
      Rng r(43);
      for (int k = 0; k < 20; ++k) {
        VectorQ q, dq;
        random_state(*arm, r, q, dq);
        arm->compute(q, dq, d);
        MatrixQ L = d.M;
        ASSERT_TRUE(cholesky_in_place(L));
        ASSERT_EQ(compute_task_space(d, own), Status::kOk);
        ASSERT_EQ(compute_task_space(d, given, 0.0, 0.0, &L), Status::kOk);
        EXPECT_TRUE(own.Mr == given.Mr && own.Jbar == given.Jbar &&
                    own.Cr_rdot == given.Cr_rdot && own.Gr == given.Gr &&
                    own.det_J == given.det_J)
            << a.file << " task rows " << d.J.rows() << " state " << k;
        const Eigen::MatrixXd M = d.M, J = d.J;
        const Eigen::MatrixXd Lambda = (J * M.inverse() * J.transpose()).inverse();
        EXPECT_LT(rel(own.Mr, Lambda), 1e-10) << a.file << " task rows " << d.J.rows();
        EXPECT_NEAR(own.det_J, std::sqrt((J * J.transpose()).determinant()),
                    1e-10 * (1.0 + own.det_J));
      }
    }
  }
}

// the redundant arm's null-space torque pulls toward q_rest without touching the task: with the
// task at rest on its reference, a posture away from q_rest gets a torque whose task
// acceleration is zero but whose joint acceleration is not
TEST(OperationalSpaceNullSpace, PullsThePostureWithoutMovingTheTask) {
  const auto arm = shipped(kPanda, TaskKind::kPosition);
  const int n = arm->dof();
  ImpedanceController ctrl(arm, ForceTargets{10.0, 12.0, 1.0}, 1.5, 30.0, 200.0);
  ctrl.set_null_space(20.0, 5.0, std::vector<double>(static_cast<std::size_t>(n), 0.0));
  ControlInput in = make_control_input(*arm);
  ControlOutput out = make_control_output(*arm);
  RobotData d = make_data(*arm);
  in.q = VectorQ::Constant(n, 0.4);
  in.dq = VectorQ::Zero(n);
  arm->compute(in.q, in.dq, d);
  in.x_d = d.x;  // on the reference, no force target
  ASSERT_EQ(ctrl.update(in, out), Status::kOk);
  const Eigen::MatrixXd M = d.M;
  const Eigen::VectorXd qdd = M.ldlt().solve(Eigen::VectorXd(out.tau - d.c - d.g));
  const Eigen::VectorXd xdd = Eigen::MatrixXd(d.J) * qdd + Eigen::VectorXd(d.Jdot_dq);
  EXPECT_LT(xdd.norm(), 1e-9);
  EXPECT_GT(qdd.norm(), 1e-3);
  // and it lowers the distance to q_rest: the joint acceleration points toward it
  EXPECT_LT(qdd.dot(Eigen::VectorXd(in.q)), 0.0);
}

}  // namespace
}  // namespace fuzzyforce
