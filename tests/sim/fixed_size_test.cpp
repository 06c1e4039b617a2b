// The fixed-size fast paths of the step (core/fixed_size.hpp) against the general code: the
// integrator instantiated for 2 joints against its run-time-size form on random states and a
// nonlinear acceleration, and the paper scenario run with the controller reusing the plant's
// RobotData (ControlInput::model_data) against the same run with a separate, equal plant, where
// the controller evaluates its own model at every stage.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/core/fixed_size.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/integrator.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {
namespace {

// qdd = -sin(q) * k - c dq + t: a pendulum-like field, nonlinear in q, depending on t
struct Field {
  VectorQ qdd = VectorQ::Zero(2);
  Status operator()(double t, const VectorQ& q, const VectorQ& dq) noexcept {
    for (int i = 0; i < 2; ++i) qdd[i] = -(3.0 + i) * std::sin(q[i]) - 0.4 * dq[i] + std::cos(t);
    return Status::kOk;
  }
};

TEST(FixedSize, IntegratorFixedPathIsTheGeneralPath) {
  std::mt19937_64 rng(0x5eed2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const auto type : {IntegratorType::kRk4, IntegratorType::kSemiImplicitEuler}) {
    for (int trial = 0; trial < 500; ++trial) {
      VectorQ q(2), dq(2);
      q << u(rng), u(rng);
      dq << u(rng), u(rng);
      const double t = u(rng), h = 1e-3 * (1.0 + u(rng) / 3.0);
      Field f0, fa, fb;
      f0(t, q, dq);
      VectorQ qa = q, dqa = dq, qb = q, dqb = dq;
      ASSERT_EQ(integrate<2>(type, t, h, f0.qdd, fa, fa.qdd, qa, dqa), Status::kOk);
      ASSERT_EQ(integrate<kAnySize>(type, t, h, f0.qdd, fb, fb.qdd, qb, dqb), Status::kOk);
      ASSERT_EQ(qa.size(), 2);
      ASSERT_EQ(dqa.size(), 2);
      for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(qa[i], qb[i], 1e-13 * (1.0 + std::abs(qb[i])));
        EXPECT_NEAR(dqa[i], dqb[i], 1e-13 * (1.0 + std::abs(dqb[i])));
      }
      // the step moved the state (the comparison is not of two untouched copies)
      EXPECT_NE(qa[0], q[0]);
    }
  }
}

TEST(FixedSize, SizedViewsAndAssign) {
  VectorQ a(2), b;
  a << 1.5, -2.25;
  assign<2>(b, a);
  ASSERT_EQ(b.size(), 2);
  EXPECT_EQ(b[0], 1.5);
  EXPECT_EQ(b[1], -2.25);
  VectorQ c;
  assign<kAnySize>(c, a);
  EXPECT_EQ(c, a);
  MatrixXQ J(2, 2);
  J << 1.0, 2.0, 3.0, 4.0;
  const auto Jf = sized<2, 2>(J);
  static_assert(decltype(Jf)::RowsAtCompileTime == 2 && decltype(Jf)::ColsAtCompileTime == 2);
  EXPECT_EQ((Jf.transpose() * sized<2>(a))[1], 2.0 * 1.5 + 4.0 * -2.25);
}

// every number a step produces, for an exact comparison of two runs
std::vector<double> sample_numbers(const SimSample& s) {
  std::vector<double> v{s.t, s.fn, s.delta, s.ctrl.d_m, s.ctrl.k_m, s.ctrl.s, s.ctrl.f_m};
  for (const auto* x : {&s.q, &s.dq, &s.qdd, &s.tau}) v.insert(v.end(), x->begin(), x->end());
  for (const auto* x : {&s.x, &s.xdot, &s.xddot, &s.force, &s.normal}) {
    v.insert(v.end(), x->begin(), x->end());
  }
  return v;
}

TEST(FixedSize, SharedModelDataIsTheControllersOwnEvaluation) {
  const std::string path = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
  const std::vector<Override> o{{"simulation.duration", "0.5"}, {"metrics.from", "0"}};
  const Scenario shared = load_scenario(path, o);
  ASSERT_FALSE(shared.plant_given);
  // the same arm given again as the plant: a second model object, so nothing is shared
  Scenario separate = shared;
  separate.plant = separate.robot;
  separate.plant_given = true;
  Simulator a(shared), b(separate);
  ASSERT_EQ(a.total_steps(), 5000);
  for (long k = 0; k < a.total_steps(); ++k) {
    ASSERT_EQ(a.step(), Status::kOk);
    ASSERT_EQ(b.step(), Status::kOk);
    ASSERT_EQ(sample_numbers(a.sample()), sample_numbers(b.sample())) << "step " << k;
  }
  // the arm is in contact and pressing (the comparison covers the controller's full law)
  EXPECT_GT(a.sample().fn, 1.0);
}

}  // namespace
}  // namespace fuzzyforce
