// The sampled joint signals (sensor.encoder_counts, velocity_delay) in the closed loop: what the
// controller is given at each control instant is, to the bit, the plant's own state at the
// boundaries the sensor pipeline says (the delayed velocity; the encoder's quantised position
// and its difference over one control period).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/paper_scenario.hpp"

namespace fuzzyforce {
namespace {

// a law that records what it is given and pushes with a constant torque (the arm moves)
class Spy final : public Controller {
 public:
  struct Seen {
    double t;
    VectorQ q, dq;
  };
  explicit Spy(std::vector<Seen>* seen) : seen_(seen) {}
  Status update(const ControlInput& in, ControlOutput& out) noexcept override {
    seen_->push_back({in.t, in.q, in.dq});  // the test's own law may allocate
    out.tau = VectorQ::Zero(in.q.size());
    out.tau[0] = 0.8;
    out.tau[1] = -0.4;
    out.d_m = out.k_m = out.s = out.f_m = 0.0;
    return Status::kOk;
  }
  const char* type_name() const noexcept override { return "spy"; }
  GainRange gain_range() const noexcept override { return {0.0, 0.0, 1e9, 1e9}; }

 private:
  std::vector<Seen>* seen_;
};

constexpr double kDt = 1e-4;
constexpr long kPeriod = 10;  // control every 1 ms

struct Trace {
  std::vector<Spy::Seen> seen;        // what the controller was given
  std::vector<VectorQ> q, dq;         // the plant's state at every step boundary, from k = 0
};

Trace run(const SensorSpec& sensor, long steps) {
  Scenario sc = testing::paper_scenario(ContactModelType::kKelvinVoigt, steps * kDt);
  sc.simulation.control_period = kPeriod * kDt;
  sc.sensor = sensor;
  sc.disturbances.clear();
  Trace tr;
  tr.seen.reserve(static_cast<std::size_t>(steps / kPeriod + 2));
  Simulator sim(sc, std::make_unique<Spy>(&tr.seen));
  tr.q.push_back(sim.sample().q);
  tr.dq.push_back(sim.sample().dq);
  for (long k = 0; k < steps; ++k) {
    EXPECT_EQ(sim.step(), Status::kOk) << sim.failure();
    tr.q.push_back(sim.sample().q);
    tr.dq.push_back(sim.sample().dq);
  }
  return tr;
}

long step_of(double t) { return std::lround(t / kDt); }

TEST(JointSensing, TheControllerGetsTheVelocityOfExactlyTheDelayEarlier) {
  SensorSpec s;
  s.velocity_delay = 2e-3;  // 20 steps
  const Trace tr = run(s, 600);
  ASSERT_GE(tr.seen.size(), 50U);
  int checked = 0;
  for (const auto& seen : tr.seen) {
    const long k = step_of(seen.t);
    if (k == 0) continue;  // the start's evaluation
    const long from = std::max(0L, k - 20);
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(seen.dq[i], tr.dq[static_cast<std::size_t>(from)][i]) << "t " << seen.t;
      ASSERT_EQ(seen.q[i], tr.q[static_cast<std::size_t>(k)][i]) << "t " << seen.t;  // not delayed
    }
    ++checked;
  }
  EXPECT_GE(checked, 55);
  // the arm moved: the delayed velocity differs from the current one
  EXPECT_NE(tr.dq[400][0], tr.dq[380][0]);
}

TEST(JointSensing, TheEncoderQuantisesAndDifferencesOverTheControlPeriod) {
  SensorSpec s;
  s.encoder_counts = 1u << 16;
  const double res = 2.0 * M_PI / 65536.0;
  const Trace tr = run(s, 600);
  int checked = 0;
  double largest_error = 0.0;
  for (const auto& seen : tr.seen) {
    const long k = step_of(seen.t);
    if (k < kPeriod) continue;
    for (int i = 0; i < 2; ++i) {
      const double now = res * std::round(tr.q[static_cast<std::size_t>(k)][i] / res);
      const double before = res * std::round(tr.q[static_cast<std::size_t>(k - kPeriod)][i] / res);
      ASSERT_EQ(seen.q[i], now) << "t " << seen.t;
      ASSERT_NEAR(seen.dq[i], (now - before) / (kPeriod * kDt), 1e-9) << "t " << seen.t;
      largest_error = std::max(largest_error, std::abs(seen.dq[i] - tr.dq[static_cast<std::size_t>(k)][i]));
    }
    ++checked;
  }
  EXPECT_GE(checked, 55);
  // the velocity's quantisation error is visible (a count per period is 0.096 rad/s) but bounded
  // by it plus the change of the velocity over half a period
  EXPECT_GT(largest_error, 0.0);
  EXPECT_LT(largest_error, 1.0);
}

}  // namespace
}  // namespace fuzzyforce
