// The classic laws on the shipped 6- and 7-joint arms, position and pose tasks: with a perfect
// model, the torque each law computes gives the plant (M qdd = tau - C dq - G + J^T f) the task
// acceleration x_ddot = w + Lambda^-1 (f - f_sub), with w and f_sub the law's own (typed again
// here from docs/controllers.md) and Lambda from dense inverses, whatever the null space does.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <string>

#include "fuzzyforce/control/classic.hpp"
#include "fuzzyforce/control/factory.hpp"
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
double uniform(Rng& r, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(r);
}

struct Case {
  Arm arm;
  TaskKind task;
  ControllerType type;
};

class ClassicOperationalSpace : public ::testing::TestWithParam<Case> {};

TEST_P(ClassicOperationalSpace, PerfectModelGetsTheLawsTaskAcceleration) {
  const Case c = GetParam();
  const auto arm = shipped(c.arm, c.task);
  const int n = arm->dof(), m = arm->task_dim(), p = m == 6 ? 3 : m;
  const double f_dm = 10.0, k_o = 400.0, d_o = 40.0;
  ControllerSpec spec;
  spec.type = c.type;
  spec.inertia = 1.5;
  spec.damping = 30.0;
  spec.stiffness = 200.0;
  spec.singular_threshold = 0.0;  // the plain inverse, as the dense Lambda here
  ClassicSpec& g = spec.classic;
  const auto ctrl = make_controller(spec, arm, ForceTargets{f_dm, 12.0, 1.0},
                                    std::vector<double>(static_cast<std::size_t>(n), 0.3));
  ctrl->activate();
  ControlInput in = make_control_input(*arm);
  ControlOutput out = make_control_output(*arm);
  RobotData d = make_data(*arm);
  Rng r(53);
  for (int k = 0; k < 20; ++k) {
    for (int i = 0; i < n; ++i) {
      const JointLimits& l = arm->description().joints[static_cast<std::size_t>(i)].limits;
      const double lo = std::max(l.lower, -2.5), hi = std::min(l.upper, 2.5);
      in.q[i] = uniform(r, lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
      in.dq[i] = uniform(r, -1.0, 1.0);
    }
    arm->compute(in.q, in.dq, d);
    in.normal.setZero();
    for (int i = 0; i < p; ++i) {
      in.x_d[i] = d.x[i] + uniform(r, -0.01, 0.01);
      in.v_d[i] = uniform(r, -0.1, 0.1);
      in.a_d[i] = uniform(r, -1, 1);
      in.normal[i] = uniform(r, -1, 1);
    }
    in.normal.head(p).normalize();
    in.force.setZero();
    in.force.head(p) = uniform(r, 0.0, 20.0) * in.normal.head(p);
    in.force[0] += uniform(r, -1, 1);  // some friction
    if (m == 6) {
      for (int i = 3; i < 6; ++i) in.force[i] = uniform(r, -0.5, 0.5);  // a measured moment
    }
    Eigen::Vector3d pos;
    Eigen::Matrix3d R;
    arm->tool_frame(in.q, pos, R);
    in.R_d = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * R;
    ASSERT_EQ(ctrl->update(in, out), Status::kOk);
    // the plant with the contact force f on the position rows (and the moment on a pose's)
    const Eigen::MatrixXd M = d.M, J = d.J;
    const Eigen::VectorXd f = in.force;
    const Eigen::VectorXd qdd =
        M.ldlt().solve(Eigen::VectorXd(out.tau - d.c - d.g) + J.transpose() * f);
    const Eigen::VectorXd xdd = J * qdd + Eigen::VectorXd(d.Jdot_dq);
    const Eigen::MatrixXd Linv = J * M.inverse() * J.transpose();
    // the law's w and f_sub
    const Eigen::VectorXd nn = in.normal.head(p), e = in.x_d.head(p) - d.x,
                          e_dot = in.v_d.head(p) - d.xdot.head(p), a_d = in.a_d.head(p);
    const Eigen::MatrixXd T = Eigen::MatrixXd::Identity(p, p) - nn * nn.transpose();
    const double f_n = nn.dot(f.head(p)), e_f = f_dm - f_n, v_n = nn.dot(d.xdot.head(p));
    Eigen::VectorXd w = Eigen::VectorXd::Zero(m), f_sub = Eigen::VectorXd::Zero(m);
    bool cancels_moment = true;
    switch (c.type) {
      case ControllerType::kForcePi:
        w.head(p) = a_d;
        f_sub.head(p) = (f_dm + g.force_pi.kp * e_f + g.force_pi.damping * v_n) * nn -
                        T * (g.force_pi_motion.stiffness * e + g.force_pi_motion.damping * e_dot);
        break;
      case ControllerType::kImpedanceForceTracking:
        w.head(p) = a_d + (spec.damping * e_dot + spec.stiffness * e + f.head(p) - f_dm * nn) /
                              spec.inertia;
        f_sub = f;
        break;
      case ControllerType::kAdmittance: {
        const auto& a = dynamic_cast<const AdmittanceController&>(*ctrl);
        w.head(p) = a.inner_kp() * e + a.inner_kd() * e_dot;  // Delta = 0 (activated)
        cancels_moment = false;
        break;
      }
      case ControllerType::kHybrid:
        w.head(p) = a_d + T * (g.hybrid_position.stiffness * e + g.hybrid_position.damping * e_dot) -
                    g.hybrid.damping * v_n * nn;
        f_sub.head(p) = (f_dm + g.hybrid.kp * e_f) * nn;
        break;
      case ControllerType::kParallel:
        w.head(p) = a_d + g.parallel_position.stiffness * (e - g.parallel.kp * e_f * nn) +
                    g.parallel_position.damping * e_dot;
        f_sub = f;
        break;
      default:
        FAIL();
    }
    if (m == 6) {
      const Eigen::AngleAxisd err(in.R_d * R.transpose());
      w.tail(3) = k_o * err.angle() * err.axis() - d_o * d.xdot.tail<3>();
      f_sub.tail(3) = cancels_moment ? Eigen::VectorXd(f.tail(3)) : Eigen::VectorXd::Zero(3);
    }
    const Eigen::VectorXd want = w + Linv * (f - f_sub);
    EXPECT_LT((xdd - want).norm(), 1e-8 * (1.0 + want.norm())) << "state " << k;
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const Arm& a : {kPanda, kUr5e}) {
    for (TaskKind t : {TaskKind::kPosition, TaskKind::kPose}) {
      for (ControllerType type :
           {ControllerType::kForcePi, ControllerType::kImpedanceForceTracking,
            ControllerType::kAdmittance, ControllerType::kHybrid, ControllerType::kParallel}) {
        cases.push_back({a, t, type});
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(ShippedArms, ClassicOperationalSpace, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return std::string(i.param.arm.file == kPanda.file ? "panda" : "ur5e") +
                                  (i.param.task == TaskKind::kPose ? "_pose_" : "_position_") +
                                  std::string(to_string(i.param.type));
                         });

}  // namespace
}  // namespace fuzzyforce
