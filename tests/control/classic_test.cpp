// The classic controllers' laws against a hand computation (fixed-size Eigen, explicit inverses,
// the law typed again from docs/controllers.md), their state contract (update is a function of
// state and input; advance integrates the last update's signals; save/load round trip;
// anti-windup clamps) and their configure-time checks.
#include "fuzzyforce/control/classic.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <string>

#include "fuzzyforce/control/factory.hpp"
#include "support/control_fixture.hpp"

namespace fuzzyforce {
namespace {

using testing::ControlFixture;

// the task-space quantities of the paper's arm at the fixture's input, independently
struct Hand {
  Eigen::Matrix2d J, Mr;
  Eigen::Vector2d Cr_rdot, Gr, r, rdot, e, e_dot, f, n, t, a_d;
  double f_n = 0.0, v_n = 0.0;

  explicit Hand(const ControlFixture& fx) {
    auto d = make_data(fx.arm);
    fx.arm.compute(fx.in.q, fx.in.dq, d);
    J = d.J;
    const Eigen::Matrix2d M = d.M;
    const Eigen::Matrix2d Jinv = J.inverse();
    Mr = Jinv.transpose() * M * Jinv;
    Cr_rdot = Jinv.transpose() * Eigen::Vector2d(d.c) - Mr * Eigen::Vector2d(d.Jdot_dq);
    Gr = Jinv.transpose() * Eigen::Vector2d(d.g);
    r = d.x;
    rdot = J * Eigen::Vector2d(fx.in.dq);
    e = Eigen::Vector2d(fx.in.x_d) - r;
    e_dot = Eigen::Vector2d(fx.in.v_d) - rdot;
    f = fx.in.force;
    n = fx.in.normal;
    t = Eigen::Vector2d(-n[1], n[0]);  // the planar tangent
    a_d = fx.in.a_d;
    f_n = n.dot(f);
    v_n = n.dot(rdot);
  }
  // tau = J^T [M_r w + C_r r_dot + G_r - f_sub]
  Eigen::Vector2d torque(const Eigen::Vector2d& w, const Eigen::Vector2d& f_sub) const {
    return J.transpose() * (Mr * w + Cr_rdot + Gr - f_sub);
  }
};

void expect_torque(const ControlOutput& out, const Eigen::Vector2d& ref) {
  EXPECT_NEAR((Eigen::Vector2d(out.tau) - ref).norm(), 0.0, 1e-10 * (1.0 + ref.norm()));
}

// advance once with a known signal: the state moves by the law's derivative times dt
TEST(ForcePi, TorqueIsTheLawAndTheIntegralAdvancesWithTheLastForceError) {
  ControlFixture fx;
  const ClassicSpec::ForceGains g{0.4, 12.0, 80.0, 50.0};
  const ClassicSpec::Pd motion{900.0, 55.0};
  ForcePiController c(fx.model, fx.targets, g, motion);
  c.activate();
  double phi = 0.0;
  for (int i = 0; i < 200; ++i) {
    fx.randomise();
    ASSERT_EQ(c.update(fx.in, fx.out), Status::kOk);
    const Hand h(fx);
    const double e_f = fx.targets.f_dm - h.f_n;
    const double f_cmd = fx.targets.f_dm + g.kp * e_f + phi;
    const Eigen::Vector2d pd = motion.stiffness * h.e + motion.damping * h.e_dot;
    const Eigen::Vector2d f_sub = (f_cmd + g.damping * h.v_n) * h.n - h.t * h.t.dot(pd);
    expect_torque(fx.out, h.torque(h.a_d, f_sub));
    EXPECT_EQ(fx.out.d_m, g.damping);
    EXPECT_EQ(fx.out.f_m, fx.in.normal.dot(fx.in.force));
    const double dt = 1e-3 * (1 + i % 3);
    c.advance(dt);
    phi = std::clamp(phi + g.ki * e_f * dt, -g.integral_limit, g.integral_limit);
    EXPECT_NEAR(c.integral(), phi, 1e-12 * (1.0 + std::abs(phi)));
  }
}

TEST(ImpedanceForceTracking, IsEquationSevenTowardTheAdaptedReference) {
  ControlFixture fx;
  const double m_m = 1.2, d_m = 15.0, k_m = 60.0, rate = 0.02, max_offset = 0.004;
  ImpedanceForceTrackingController c(fx.model, fx.targets, m_m, d_m, k_m, rate, max_offset);
  c.activate();
  double delta = 0.0;
  bool clamped = false;
  for (int i = 0; i < 200; ++i) {
    fx.randomise();
    fx.in.force = (i % 2 == 0 ? 2.0 : 14.0) * fx.in.normal;  // runs the offset into its clamps
    ASSERT_EQ(c.update(fx.in, fx.out), Status::kOk);
    const Hand h(fx);
    const Eigen::Vector2d e = h.e - delta * h.n;
    const Eigen::Vector2d w =
        h.a_d + (d_m * h.e_dot + k_m * e + h.f - fx.targets.f_dm * h.n) / m_m;
    expect_torque(fx.out, h.torque(w, h.f));
    EXPECT_EQ(fx.out.d_m, d_m);
    EXPECT_EQ(fx.out.k_m, k_m);
    const double dt = 0.01;
    c.advance(dt);
    const double next = delta + rate * (fx.targets.f_dm - h.f_n) * dt;
    clamped = clamped || std::abs(next) > max_offset;
    delta = std::clamp(next, -max_offset, max_offset);
    EXPECT_NEAR(c.offset(), delta, 1e-15);
  }
  EXPECT_TRUE(clamped);
}

TEST(Admittance, InnerLoopIsAPdTowardTheAdmittanceReferenceWithoutForceFeedforward) {
  ControlFixture fx;
  const ClassicSpec::Admittance an{2.0, 150.0, 300.0}, at{0.5, 40.0, 800.0};
  AdmittanceController c(fx.model, fx.targets, an, at, 0.05, 8.0, 0.8);
  c.activate();
  Eigen::Vector2d delta = Eigen::Vector2d::Zero(), delta_dot = Eigen::Vector2d::Zero();
  for (int i = 0; i < 100; ++i) {
    fx.randomise();
    fx.in.force += 0.5 * Eigen::Vector2d(-fx.in.normal[1], fx.in.normal[0]);  // some friction
    ASSERT_EQ(c.update(fx.in, fx.out), Status::kOk);
    const Hand h(fx);
    const double kp = c.inner_kp(), kd = c.inner_kd();
    const Eigen::Vector2d w = kp * (h.e + delta) + kd * (h.e_dot + delta_dot);
    expect_torque(fx.out, h.torque(w, Eigen::Vector2d::Zero()));
    // M Delta'' + D Delta' + K Delta = force - f_d, per direction
    const Eigen::Vector2d F = h.f - fx.targets.f_dm * h.n;
    const double acc_n =
        (h.n.dot(F) - an.damping * h.n.dot(delta_dot) - an.stiffness * h.n.dot(delta)) / an.mass;
    const double acc_t =
        (h.t.dot(F) - at.damping * h.t.dot(delta_dot) - at.stiffness * h.t.dot(delta)) / at.mass;
    const double dt = 1e-3;
    c.advance(dt);
    delta_dot += dt * (acc_n * h.n + acc_t * h.t);
    delta += dt * delta_dot;
    EXPECT_NEAR((c.offset().head<2>() - delta).norm(), 0.0, 1e-13);
    EXPECT_NEAR((c.offset_rate().head<2>() - delta_dot).norm(), 0.0, 1e-11);
  }
  EXPECT_GT(delta.norm(), 1e-5);  // the admittance moved
}

TEST(Admittance, GainsGiveTheStatedMinus3dBBandwidth) {
  // |H(j w_b)| = 1/sqrt(2) for H = (K_d s + K_p) / (s^2 + K_d s + K_p), by complex arithmetic
  ControlFixture fx;
  for (double zeta : {0.5, 0.7071, 1.0, 1.5}) {
    for (double hz : {2.0, 10.0, 40.0}) {
      AdmittanceController c(fx.model, fx.targets, {}, {}, 0.05, hz, zeta);
      const std::complex<double> s(0.0, 2.0 * std::numbers::pi * hz);
      const std::complex<double> H =
          (c.inner_kd() * s + c.inner_kp()) / (s * s + c.inner_kd() * s + c.inner_kp());
      EXPECT_NEAR(std::abs(H), 1.0 / std::sqrt(2.0), 1e-12) << zeta << " " << hz;
      EXPECT_NEAR(c.inner_kd() * c.inner_kd() / (4.0 * c.inner_kp()), zeta * zeta, 1e-12);
    }
  }
}

TEST(Admittance, OffsetIsClampedPerDirectionAndItsOutwardRateRemoved) {
  ControlFixture fx;
  const ClassicSpec::Admittance an{1.0, 0.0, 0.0}, at{1.0, 0.0, 0.0};
  AdmittanceController c(fx.model, fx.targets, an, at, 0.01, 10.0, 1.0);
  c.activate();
  fx.randomise();
  fx.in.force = 30.0 * fx.in.normal;  // 20 N beyond the target: the reference runs off along n
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(c.update(fx.in, fx.out), Status::kOk);
    c.advance(1e-3);
  }
  const Eigen::Vector2d n = fx.in.normal;
  EXPECT_NEAR(n.dot(c.offset().head<2>()), 0.01, 1e-15);
  EXPECT_LE(n.dot(c.offset_rate().head<2>()), 1e-12);
}

TEST(Hybrid, PositionOnTheTangentDampingAndFeedforwardThroughLambdaForceCommandDirectly) {
  ControlFixture fx;
  const ClassicSpec::ForceGains g{0.3, 15.0, 90.0, 2.0};
  const ClassicSpec::Pd pos{350.0, 35.0};
  HybridController c(fx.model, fx.targets, g, pos);
  c.activate();
  double phi = 0.0;
  bool clamped = false;
  for (int i = 0; i < 200; ++i) {
    fx.randomise();
    ASSERT_EQ(c.update(fx.in, fx.out), Status::kOk);
    const Hand h(fx);
    const Eigen::Vector2d pd = pos.stiffness * h.e + pos.damping * h.e_dot;
    const Eigen::Vector2d w = h.a_d + h.t * h.t.dot(pd) - g.damping * h.v_n * h.n;
    const double e_f = fx.targets.f_dm - h.f_n;
    const Eigen::Vector2d f_sub = (fx.targets.f_dm + g.kp * e_f + phi) * h.n;
    expect_torque(fx.out, h.torque(w, f_sub));
    EXPECT_NEAR(fx.out.d_m, g.damping * h.n.dot(h.Mr * h.n), 1e-9 * fx.out.d_m);
    c.advance(0.02);
    const double next = phi + g.ki * e_f * 0.02;
    clamped = clamped || std::abs(next) > g.integral_limit;
    phi = std::clamp(next, -g.integral_limit, g.integral_limit);
    EXPECT_NEAR(c.integral(), phi, 1e-12);
  }
  EXPECT_TRUE(clamped);
}

TEST(Parallel, PdOnEveryAxisTowardAReferenceTheForcePiMovesAlongTheNormal) {
  ControlFixture fx;
  const ClassicSpec::ForceGains g{2e-3, 5e-3, 0.0, 0.05};
  const ClassicSpec::Pd pos{500.0, 45.0};
  ParallelController c(fx.model, fx.targets, g, pos);
  c.activate();
  double psi = 0.0;
  for (int i = 0; i < 200; ++i) {
    fx.randomise();
    ASSERT_EQ(c.update(fx.in, fx.out), Status::kOk);
    const Hand h(fx);
    const double e_f = fx.targets.f_dm - h.f_n;
    const double x_f = g.kp * e_f + psi;
    const Eigen::Vector2d w = h.a_d + pos.stiffness * (h.e - x_f * h.n) + pos.damping * h.e_dot;
    expect_torque(fx.out, h.torque(w, h.f));
    c.advance(1e-3);
    psi = std::clamp(psi + g.ki * e_f * 1e-3, -g.integral_limit, g.integral_limit);
    EXPECT_NEAR(c.integral(), psi, 1e-15);
  }
}

// every classic type through the factory: update is a function of (state, input), advance
// moves the state only, save/load restore it exactly, activate resets it
class ClassicContract : public ::testing::TestWithParam<ControllerType> {};

ControllerSpec classic_spec(ControllerType t) {
  ControllerSpec spec;
  spec.type = t;
  spec.inertia = 1.2;
  spec.damping = 15.0;
  spec.stiffness = 60.0;
  return spec;
}

TEST_P(ClassicContract, UpdateIsPureAdvanceMovesTheStateSaveLoadRestoresIt) {
  ControlFixture fx;
  auto c = make_controller(classic_spec(GetParam()), fx.model, fx.targets);
  c->activate();
  fx.randomise();
  fx.in.force = 4.0 * fx.in.normal;  // a force error, so every state moves
  ControlOutput a = make_control_output(fx.arm), b = make_control_output(fx.arm);
  ASSERT_EQ(c->update(fx.in, a), Status::kOk);
  ASSERT_EQ(c->update(fx.in, b), Status::kOk);
  EXPECT_EQ(a.tau, b.tau) << "update changed the state";
  const ControlOutput first = a;
  // another input in between must not change what the state does (signals are the last ones)
  ControllerState saved;
  c->save(saved);
  c->advance(0.01);
  ASSERT_EQ(c->update(fx.in, a), Status::kOk);
  EXPECT_NE(a.tau, first.tau) << "advance did not move the state";
  const ControlOutput after = a;
  c->load(saved);
  ASSERT_EQ(c->update(fx.in, b), Status::kOk);
  EXPECT_EQ(b.tau, first.tau) << "load did not restore the state";
  c->load(saved);
  c->advance(0.01);
  ASSERT_EQ(c->update(fx.in, b), Status::kOk);
  EXPECT_EQ(b.tau, after.tau) << "a restored snapshot advanced differently";
  c->activate();
  ASSERT_EQ(c->update(fx.in, b), Status::kOk);
  EXPECT_EQ(b.tau, first.tau) << "activate did not reset the state";
  EXPECT_EQ(c->type_name(), to_string(GetParam()));
}

TEST_P(ClassicContract, NonFiniteInputAndSingularPoseGiveAStatusAndZeroTorque) {
  ControlFixture fx;
  ControllerSpec spec = classic_spec(GetParam());
  spec.singular_threshold = 0.0;  // no damped inverse: a singular pose is a status
  auto c = make_controller(spec, fx.model, fx.targets);
  fx.randomise();
  fx.in.force[1] = std::nan("");
  EXPECT_EQ(c->update(fx.in, fx.out), Status::kNonFinite);
  EXPECT_EQ(fx.out.tau.norm(), 0.0);
  fx.randomise();
  fx.in.q[1] = 0.0;
  EXPECT_EQ(c->update(fx.in, fx.out), Status::kSingular);
  EXPECT_EQ(fx.out.tau.norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    EveryClassicType, ClassicContract,
    ::testing::Values(ControllerType::kForcePi, ControllerType::kImpedanceForceTracking,
                      ControllerType::kAdmittance, ControllerType::kHybrid,
                      ControllerType::kParallel),
    [](const auto& info) { return std::string(to_string(info.param)); });

// configure-time checks name the key
std::string error_of(const ControllerSpec& spec) {
  ControlFixture fx;
  try {
    make_controller(spec, fx.model, fx.targets);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ClassicConfigure, BadParametersThrowNamingTheKey) {
  ControllerSpec s = classic_spec(ControllerType::kForcePi);
  s.classic.force_pi.ki = -1.0;
  EXPECT_EQ(error_of(s).rfind("controller.force_gains.ki: expected a finite number >= 0", 0), 0u)
      << error_of(s);
  s = classic_spec(ControllerType::kForcePi);
  s.classic.force_pi_motion.damping = std::nan("");
  EXPECT_EQ(error_of(s).rfind("controller.motion.damping:", 0), 0u) << error_of(s);
  s = classic_spec(ControllerType::kImpedanceForceTracking);
  s.stiffness = 0.0;
  EXPECT_EQ(error_of(s).rfind("controller.stiffness (k_m): expected a finite number > 0", 0), 0u);
  s = classic_spec(ControllerType::kImpedanceForceTracking);
  s.classic.adaptation_max_offset = 0.0;
  EXPECT_EQ(error_of(s).rfind("controller.adaptation.max_offset:", 0), 0u) << error_of(s);
  s = classic_spec(ControllerType::kAdmittance);
  s.classic.admittance_normal.mass = 0.0;
  EXPECT_EQ(error_of(s).rfind("controller.admittance.normal.mass:", 0), 0u) << error_of(s);
  s = classic_spec(ControllerType::kAdmittance);
  s.classic.inner_bandwidth = -1.0;
  EXPECT_EQ(error_of(s).rfind("controller.inner_loop.bandwidth:", 0), 0u) << error_of(s);
  s = classic_spec(ControllerType::kHybrid);
  s.classic.hybrid.integral_limit = 0.0;
  EXPECT_EQ(error_of(s).rfind("controller.force_gains.integral_limit:", 0), 0u) << error_of(s);
  s = classic_spec(ControllerType::kParallel);
  s.classic.parallel_position.stiffness = -400.0;
  EXPECT_EQ(error_of(s).rfind("controller.position.stiffness:", 0), 0u) << error_of(s);
}

}  // namespace
}  // namespace fuzzyforce
