// `unidirectional` (control/unidirectional.hpp): its law against a computation of its own with
// fixed-size Eigen and explicit inverses, the closed loop of a perfect model on the planar and
// the shipped 3-D arms (the task acceleration is the law's target), the integral's state
// contract (update pure, advance moves it, save/load restore it, no wind-up), the damping's
// cap by the control period and the scaling of the normal effort under torque limits.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/control/unidirectional.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "support/control_fixture.hpp"

namespace fuzzyforce {
namespace {

using testing::ControlFixture;

struct Hand {
  Eigen::Vector2d tau;       // the whole torque
  Eigen::Vector2d tau_rest;  // without the normal effort
  Eigen::Vector2d tau_u;     // the push's torque
  Eigen::Vector2d tau_d;     // the normal damping's torque
  double u;                  // the push
};

// the law of unidirectional.hpp for the planar fixture, with the integral I and the damping
// rate beta_cap (inf: no cap), from the model's M, c, g, J, Jdot dq and nothing of the controller
Hand hand_law(const ControlFixture& fx, const UnidirectionalSpec& p, double I, double beta_cap) {
  auto d = make_data(fx.arm);
  fx.arm.compute(fx.in.q, fx.in.dq, d);
  const Eigen::Matrix2d J = d.J, M = d.M;
  const Eigen::Matrix2d Jinv = J.inverse();
  const Eigen::Matrix2d Lambda = Jinv.transpose() * M * Jinv;
  const Eigen::Vector2d mu =
      Jinv.transpose() * Eigen::Vector2d(d.c) - Lambda * Eigen::Vector2d(d.Jdot_dq);
  const Eigen::Vector2d pg = Jinv.transpose() * Eigen::Vector2d(d.g);
  const Eigen::Vector2d n = fx.in.normal, rdot = J * Eigen::Vector2d(fx.in.dq);
  const Eigen::Vector2d e = Eigen::Vector2d(fx.in.x_d) - Eigen::Vector2d(d.x);
  const Eigen::Vector2d e_dot = Eigen::Vector2d(fx.in.v_d) - rdot;
  const double f_m = n.dot(Eigen::Vector2d(fx.in.force));
  Hand h{};
  const double raw = fx.targets.f_dm + p.force_gain * (fx.targets.f_dm - f_m) +
                     p.floor_gain * std::max(0.0, p.floor_force - f_m) + I;
  h.u = std::min(std::max(raw, p.push_min), p.push_max);
  const Eigen::Matrix2d P = Eigen::Matrix2d::Identity() - n * n.transpose();
  const Eigen::Vector2d a =
      Eigen::Vector2d(fx.in.a_d) + P * (p.tangent_stiffness * e + p.tangent_damping * e_dot);
  h.tau_rest = J.transpose() * (Lambda * a + mu + pg);
  const double v_n = n.dot(rdot);
  const double beta = std::min(v_n > 0.0 ? p.normal_damping : p.approach_damping, beta_cap);
  h.tau_u = J.transpose() * (-h.u * n);
  h.tau_d = J.transpose() * (-beta * v_n * Lambda * n);
  h.tau = h.tau_rest + h.tau_u + h.tau_d;
  return h;
}

constexpr double kNoCap = std::numeric_limits<double>::infinity();

double rel(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

// forces across the floor and both push bounds, normal velocities of both signs
TEST(UnidirectionalController, TorqueIsTheLawComputedByHand) {
  ControlFixture fx;
  UnidirectionalSpec p;
  p.force_gain = 0.3;  // a proportional term too, so that every term of u is exercised
  p.push_min = -8.0;
  p.push_max = 30.0;
  UnidirectionalController ctrl(fx.model, fx.targets, p);
  ctrl.activate();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int off = 0, into = 0, floor = 0, at_max = 0, at_min = 0;
  for (int k = 0; k < 200; ++k) {
    fx.randomise();
    fx.in.force = (30.0 * u(rng) + 10.0) * Eigen::Vector2d(fx.in.normal);  // -20 .. 40 N
    if (k % 10 == 0) fx.in.force *= 3.0;                                 // beyond the bounds
    const double I = 5.0 * u(rng);
    ControllerState st;
    st.values[0] = I;
    ctrl.load(st);
    ASSERT_EQ(ctrl.update(fx.in, fx.out), Status::kOk);
    const Hand h = hand_law(fx, p, I, kNoCap);
    EXPECT_LT(rel(fx.out.tau, h.tau), 1e-10) << "state " << k;
    EXPECT_DOUBLE_EQ(fx.out.strengths[0], h.u);
    EXPECT_DOUBLE_EQ(fx.out.strengths[1], I);
    const double f_m = Eigen::Vector2d(fx.in.normal).dot(Eigen::Vector2d(fx.in.force));
    EXPECT_DOUBLE_EQ(fx.out.f_m, f_m);
    auto d = make_data(fx.arm);
    fx.arm.compute(fx.in.q, fx.in.dq, d);
    const double v_n = Eigen::Vector2d(fx.in.normal).dot(Eigen::Vector2d(d.xdot));
    (v_n > 0.0 ? off : into) += 1;
    floor += f_m < p.floor_force;
    at_max += h.u == p.push_max;
    at_min += h.u == p.push_min;
  }
  EXPECT_GT(off, 20);
  EXPECT_GT(into, 20);
  EXPECT_GT(floor, 20);
  EXPECT_GT(at_max, 2);
  EXPECT_GT(at_min, 2);
}

// the defaults of UnidirectionalSpec are the documented ones, and the factory builds them
TEST(UnidirectionalController, FactoryBuildsTheDefaults) {
  ControlFixture fx;
  ControllerSpec spec;
  spec.type = ControllerType::kUnidirectional;  // no controller.inertia: the law has none
  const auto c = make_controller(spec, fx.model, fx.targets);
  ASSERT_STREQ(c->type_name(), "unidirectional");
  const auto& u = dynamic_cast<const UnidirectionalController&>(*c);
  EXPECT_EQ(u.params().force_gain, 0.0);
  EXPECT_EQ(u.params().integral_rate, 20.0);
  EXPECT_EQ(u.params().normal_damping, 1200.0);
  EXPECT_EQ(u.params().approach_damping, 100.0);
  EXPECT_EQ(u.params().floor_force, 5.0);
  EXPECT_EQ(u.params().floor_gain, 2.0);
  EXPECT_EQ(c->gain_range().d_max, 1200.0);
  EXPECT_EQ(c->gain_range().k_max, 400.0);
  // its gains are per unit mass: the unit inertia, which it reports itself (the dt checks ask it)
  EXPECT_EQ(c->gain_range().mass, 1.0);
  EXPECT_EQ(c->gain_range().normal_inertia, 1.0);
  EXPECT_EQ(c->strength_names(),
            (std::vector<std::string>{"push", "integral", "push_scale", "damping_scale"}));
}

// update() is a function of (state, input); advance(dt) integrates dI/dt = K_i (f_dm - f_m)
// with the last update's error, bounded by I_max, held while u is clamped against the error,
// and below f_min only back up to 0; save/load restore the state exactly
TEST(UnidirectionalController, IntegralFollowsTheStateContract) {
  ControlFixture fx;
  UnidirectionalSpec p;
  p.integral_rate = 50.0;
  p.integral_limit = 3.0;
  p.push_max = 15.0;
  UnidirectionalController ctrl(fx.model, fx.targets, p);
  ctrl.activate();
  fx.randomise();
  const Eigen::Vector2d n = fx.in.normal;
  const auto at = [&](double f_m) {
    fx.in.force = f_m * n;
    EXPECT_EQ(ctrl.update(fx.in, fx.out), Status::kOk);
  };
  // pure: two updates at one instant give the same torque
  at(9.0);
  const VectorQ first = fx.out.tau;
  at(9.0);
  EXPECT_EQ(fx.out.tau, first);
  EXPECT_EQ(ctrl.integral(), 0.0);
  // advance with the last update's error: 1 N for 10 ms at 50 1/s is 0.5 N
  ctrl.advance(0.01);
  EXPECT_NEAR(ctrl.integral(), 0.5, 1e-15);
  // bounded by I_max
  for (int i = 0; i < 10; ++i) ctrl.advance(0.01);
  EXPECT_EQ(ctrl.integral(), 3.0);
  // save, move, load: the same torque as before the move
  ControllerState saved;
  ctrl.save(saved);
  at(11.0);
  const VectorQ before = fx.out.tau;
  ctrl.advance(0.02);  // -1 N for 20 ms: down by 1 N
  EXPECT_NEAR(ctrl.integral(), 2.0, 1e-15);
  ctrl.load(saved);
  at(11.0);
  EXPECT_EQ(fx.out.tau, before);
  // u clamped at u_max (10 + 2 (5 - 2) + 0 = 16 > 15) with a positive error: no wind-up
  ControllerState st;
  st.values[0] = 0.0;
  ctrl.load(st);
  at(2.0);
  EXPECT_EQ(fx.out.strengths[0], 15.0);
  ctrl.advance(0.01);
  EXPECT_EQ(ctrl.integral(), 0.0);
  // free again (f_m = 12: u = 10), the negative error moves it down
  at(12.0);
  ctrl.advance(0.01);
  EXPECT_NEAR(ctrl.integral(), -1.0, 1e-15);
  // below f_min (contact nearly lost; u_max out of the way): from -1 N it climbs back to 0, no
  // higher
  p.push_max = 100.0;
  UnidirectionalController lost(fx.model, fx.targets, p);
  st.values[0] = -1.0;
  lost.load(st);
  fx.in.force = 0.5 * fx.targets.f_min * n;
  ASSERT_EQ(lost.update(fx.in, fx.out), Status::kOk);
  lost.advance(0.001);  // 50 * 9.5 * 0.001 = 0.475 N up
  EXPECT_NEAR(lost.integral(), -0.525, 1e-12);
  lost.advance(0.01);
  EXPECT_EQ(lost.integral(), 0.0);
  lost.advance(0.01);
  EXPECT_EQ(lost.integral(), 0.0);
  // activate resets it
  st.values[0] = 2.5;
  ctrl.load(st);
  ctrl.activate();
  EXPECT_EQ(ctrl.integral(), 0.0);
}

// a damping held over a control period T is capped at beta T = 1.5
TEST(UnidirectionalController, DampingIsCappedByTheControlPeriod) {
  ControlFixture fx;
  const UnidirectionalSpec p;  // beta_out 1200 1/s, beta_in 100 1/s
  UnidirectionalController ctrl(fx.model, fx.targets, p);
  ctrl.activate();
  int checked = 0;
  for (int k = 0; k < 50; ++k) {
    fx.randomise();
    for (double T : {1e-3, 2e-3, 5e-3}) {
      ctrl.activate();
      ctrl.advance(T);  // after activate the last error is 0: only the period moves
      ASSERT_EQ(ctrl.update(fx.in, fx.out), Status::kOk);
      const Hand h = hand_law(fx, p, 0.0, 1.5 / T);
      EXPECT_LT(rel(fx.out.tau, h.tau), 1e-10) << "T " << T;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 150);
}

// the largest s in [0, 1] with |tau + s add| inside the limits on every joint
double fit(const Eigen::Vector2d& tau, const Eigen::Vector2d& add, const std::vector<double>& lim) {
  double s = 1.0;
  for (int i = 0; i < 2; ++i) {
    const double L = lim[static_cast<std::size_t>(i)];
    if (add[i] > 0.0) s = std::min(s, (L - tau[i]) / add[i]);
    if (add[i] < 0.0) s = std::min(s, (-L - tau[i]) / add[i]);
  }
  return std::clamp(s, 0.0, 1.0);
}

// with torque limits the push and then the damping are scaled by the largest s_u, then s_d, in
// [0, 1] that keep every joint inside its limit, and the rest of the torque is left as it is
TEST(UnidirectionalController, TorqueLimitsScaleThePushThenTheDamping) {
  ControlFixture fx;
  UnidirectionalSpec p;
  UnidirectionalController ctrl(fx.model, fx.targets, p);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int push_scaled = 0, damping_scaled = 0;
  for (int k = 0; k < 300; ++k) {
    fx.randomise();
    const Hand h = hand_law(fx, p, 0.0, kNoCap);
    // limits between the rest torque and the full torque of each joint (or well above)
    std::vector<double> lim(2);
    for (int i = 0; i < 2; ++i) {
      const double lo = std::abs(h.tau_rest[i]) + 1e-3;
      const double hi = std::abs(h.tau_rest[i]) + std::abs(h.tau_u[i]) + std::abs(h.tau_d[i]);
      lim[static_cast<std::size_t>(i)] = lo + u(rng) * std::max(hi - lo, 1.0);
    }
    ctrl.set_torque_limits(lim);
    ctrl.activate();
    ASSERT_EQ(ctrl.update(fx.in, fx.out), Status::kOk);
    const double s_u = fit(h.tau_rest, h.tau_u, lim);
    const double s_d = fit(h.tau_rest + s_u * h.tau_u, h.tau_d, lim);
    EXPECT_LT(rel(fx.out.tau, h.tau_rest + s_u * h.tau_u + s_d * h.tau_d), 1e-10) << "state " << k;
    EXPECT_NEAR(fx.out.strengths[2], s_u, 1e-12);
    EXPECT_NEAR(fx.out.strengths[3], s_d, 1e-12);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(fx.out.tau[i]), lim[static_cast<std::size_t>(i)] * (1.0 + 1e-12));
    }
    push_scaled += s_u < 1.0;
    damping_scaled += s_u == 1.0 && s_d < 1.0;
    // a scaled effort holds the integral (a torque is at its limit)
    if (s_u < 1.0 || s_d < 1.0) {
      ctrl.advance(0.01);
      EXPECT_EQ(ctrl.integral(), 0.0);
    }
  }
  EXPECT_GT(push_scaled, 30);
  EXPECT_GT(damping_scaled, 30);
  EXPECT_THROW(ctrl.set_torque_limits({10.0}), std::invalid_argument);
  EXPECT_THROW(ctrl.set_torque_limits({10.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(ctrl.set_torque_limits({10.0, std::nan("")}), std::invalid_argument);
}

TEST(UnidirectionalController, ConfigureRejectsBadParameters) {
  ControlFixture fx;
  const auto bad = [&](auto edit, const char* key) {
    UnidirectionalSpec p;
    edit(p);
    try {
      UnidirectionalController c(fx.model, fx.targets, p);
      ADD_FAILURE() << key << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("controller.") + key), std::string::npos)
          << e.what();
    }
  };
  bad([](UnidirectionalSpec& p) { p.force_gain = -0.1; }, "force_gain");
  bad([](UnidirectionalSpec& p) { p.integral_rate = std::nan(""); }, "integral_rate");
  bad([](UnidirectionalSpec& p) { p.integral_limit = -1.0; }, "integral_limit");
  bad([](UnidirectionalSpec& p) { p.normal_damping = -1.0; }, "normal_damping");
  bad([](UnidirectionalSpec& p) { p.approach_damping = INFINITY; }, "approach_damping");
  bad([](UnidirectionalSpec& p) { p.push_max = p.push_min; }, "push_max");
  bad([](UnidirectionalSpec& p) { p.push_min = -INFINITY; }, "push_min");
  bad([](UnidirectionalSpec& p) { p.floor_force = -1.0; }, "floor_force");
  bad([](UnidirectionalSpec& p) { p.floor_gain = -1.0; }, "floor_gain");
  bad([](UnidirectionalSpec& p) { p.tangent_stiffness = -1.0; }, "tangent_stiffness");
  bad([](UnidirectionalSpec& p) { p.tangent_damping = -1.0; }, "tangent_damping");
}

TEST(UnidirectionalController, NonFiniteInputOrSingularPoseGiveAStatusAndZeroTorque) {
  ControlFixture fx;
  UnidirectionalController ctrl(fx.model, fx.targets, UnidirectionalSpec{});
  ctrl.set_singularity_handling(0.0, 0.0);
  fx.randomise();
  fx.in.force[0] = std::nan("");
  EXPECT_EQ(ctrl.update(fx.in, fx.out), Status::kNonFinite);
  EXPECT_EQ(fx.out.tau, VectorQ::Zero(2));
  fx.randomise();
  fx.in.q[1] = 0.0;  // stretched
  EXPECT_EQ(ctrl.update(fx.in, fx.out), Status::kSingular);
  EXPECT_EQ(fx.out.tau, VectorQ::Zero(2));
}

// the closed loop with a perfect model and no contact force: the torque applied to the same arm
// gives x_ddot = a - beta(v_n) v_n n - Lambda^-1 n u on the position rows (a the path's target)
// and the orientation impedance on a pose's angular rows, whatever the null space does
struct ArmCase {
  const char* file;
  const char* base;
  const char* tip;
  TaskKind task;
};

// a readable test parameter (the default prints the bytes)
void PrintTo(const ArmCase& c, std::ostream* os) { *os << c.file << '/' << static_cast<int>(c.task); }

class UnidirectionalClosedLoop : public ::testing::TestWithParam<ArmCase> {};

TEST_P(UnidirectionalClosedLoop, PerfectModelGivesTheTargetAcceleration) {
  const ArmCase c = GetParam();
  UrdfChainOptions o;
  o.base = c.base;
  o.tip = c.tip;
  o.task = c.task;
  const auto arm = std::make_shared<const SerialChain>(
      read_urdf_chain(std::string(FF_SOURCE_DIR) + "/robots/" + c.file, o));
  const int dof = arm->dof(), m = arm->task_dim(), rows = m == 6 ? 3 : m;
  constexpr double k_o = 400.0, d_o = 40.0;
  UnidirectionalSpec p;
  p.force_gain = 0.2;
  const ForceTargets targets{10.0, 12.0, 1.0};
  UnidirectionalController ctrl(arm, targets, p);
  ctrl.set_null_space(20.0, 5.0, std::vector<double>(static_cast<std::size_t>(dof), 0.3));
  ctrl.set_orientation(k_o, d_o);
  ControlInput in = make_control_input(*arm);
  ControlOutput out = make_control_output(*arm);
  RobotData d = make_data(*arm);
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 30; ++k) {
    for (int i = 0; i < dof; ++i) {
      const JointLimits& l = arm->description().joints[static_cast<std::size_t>(i)].limits;
      const double lo = std::max(l.lower, -2.5), hi = std::min(l.upper, 2.5);
      in.q[i] = 0.5 * (lo + hi) + 0.4 * (hi - lo) * u(rng);
      in.dq[i] = u(rng);
    }
    arm->compute(in.q, in.dq, d);
    in.normal.setZero();
    for (int i = 0; i < rows; ++i) {
      in.x_d[i] = d.x[i] + 0.01 * u(rng);
      in.v_d[i] = 0.1 * u(rng);
      in.a_d[i] = u(rng);
      in.normal[i] = u(rng);
    }
    in.normal.head(rows).normalize();
    in.force = (10.0 + 5.0 * u(rng)) * in.normal;
    Eigen::Vector3d pos;
    Eigen::Matrix3d R;
    arm->tool_frame(in.q, pos, R);
    in.R_d = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * R;
    if (ctrl.update(in, out) != Status::kOk) continue;  // a pose too close to a singularity
    ++checked;
    // the plant: M qdd = tau - C dq - G (no contact force)
    const Eigen::MatrixXd M = d.M, J = d.J;
    const Eigen::VectorXd qdd = M.ldlt().solve(Eigen::VectorXd(out.tau - d.c - d.g));
    const Eigen::VectorXd xdd = J * qdd + Eigen::VectorXd(d.Jdot_dq);
    const Eigen::MatrixXd W = J * M.inverse() * J.transpose();  // Lambda^-1
    const Eigen::VectorXd n = in.normal;
    const Eigen::VectorXd np = n.head(rows);
    const Eigen::VectorXd e = in.x_d.head(rows) - d.x, e_dot = in.v_d.head(rows) - d.xdot.head(rows);
    const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(rows, rows) - np * np.transpose();
    const double f_m = np.dot(in.force.head(rows));
    const double push = std::clamp(targets.f_dm + p.force_gain * (targets.f_dm - f_m) +
                                       p.floor_gain * std::max(0.0, p.floor_force - f_m),
                                   p.push_min, p.push_max);
    const double v_n = np.dot(d.xdot.head(rows));
    const double beta = v_n > 0.0 ? p.normal_damping : p.approach_damping;
    Eigen::VectorXd want = Eigen::VectorXd::Zero(m);
    want.head(rows) = in.a_d.head(rows) + P * (p.tangent_stiffness * e + p.tangent_damping * e_dot) -
                      beta * v_n * np;
    if (m == 6) {
      const Eigen::AngleAxisd err(in.R_d * R.transpose());
      want.tail(3) = k_o * err.angle() * err.axis() - d_o * d.xdot.tail<3>();
    }
    want -= W * n * push;
    EXPECT_LT((xdd - want).norm(), 1e-8 * (1.0 + want.norm())) << "state " << k;
    EXPECT_NEAR(out.strengths[0], push, 1e-12);
  }
  EXPECT_GE(checked, 25);
}

INSTANTIATE_TEST_SUITE_P(
    ShippedArms, UnidirectionalClosedLoop,
    ::testing::Values(ArmCase{"planar_2link.urdf", "base", "tool", TaskKind::kPlanar},
                      ArmCase{"panda.urdf", "panda_link0", "panda_link8", TaskKind::kPosition},
                      ArmCase{"panda.urdf", "panda_link0", "panda_link8", TaskKind::kPose},
                      ArmCase{"ur5e.urdf", "base_link", "tool0", TaskKind::kPosition},
                      ArmCase{"ur5e.urdf", "base_link", "tool0", TaskKind::kPose}),
    [](const ::testing::TestParamInfo<ArmCase>& i) {
      const std::string arm = std::string(i.param.file).substr(0, std::string(i.param.file).find('.'));
      const char* task = i.param.task == TaskKind::kPose       ? "_pose"
                         : i.param.task == TaskKind::kPosition ? "_position"
                                                               : "_planar";
      return arm + task;
    });

}  // namespace
}  // namespace fuzzyforce
