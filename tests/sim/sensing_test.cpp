#include "fuzzyforce/sim/sensing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace fuzzyforce {
namespace {

constexpr double kDt = 1e-3;

// a true force that changes at every step, so a shift by one step is visible (size m <= 3)
VectorX true_force(int m, long k) {
  VectorX f(m);
  for (int i = 0; i < m; ++i) {
    f[i] =
        2.0 + std::sin(0.37 * static_cast<double>(k) + i) + 0.01 * static_cast<double>(k * (i + 1));
  }
  return f;
}

// one boundary sample of the force alone (the joints at rest at zero)
void sample_force(Sensors& s, const VectorW& f) {
  const VectorQ zero = VectorQ::Zero(s.q_noise().size());
  s.sample(f, zero, zero);
}

SensorSpec ideal(int m) {
  SensorSpec s;
  s.force_bias.assign(static_cast<std::size_t>(m), 0.0);
  return s;
}

// a transport delay of d = k dt reports the true force of exactly k steps earlier (0 before the
// first k samples); a delay between steps is rounded to the nearest step
TEST(Sensors, DelayOfWholeStepsShiftsTheTrueForceExactly) {
  for (int m : {2, 3}) {
    for (double steps : {0.0, 1.0, 3.0, 7.0, 2.4, 2.6}) {
      SCOPED_TRACE(::testing::Message() << "wrench " << m << " delay " << steps << " dt");
      SensorSpec spec = ideal(m);
      spec.force_delay = steps * kDt;
      Sensors s(spec, kDt, m, 2, NormalSource::kGeometry, 0.5);
      const long k = std::lround(steps);
      for (long n = 0; n < 40; ++n) {
        sample_force(s, true_force(m, n));
        ASSERT_EQ(s.force().size(), m);
        const VectorX expected = n >= k ? true_force(m, n - k) : VectorX::Zero(m).eval();
        for (int i = 0; i < m; ++i) ASSERT_EQ(s.force()[i], expected[i]) << "sample " << n;
      }
    }
  }
}

// the bias is added exactly, per component; components past the given bias get none, and extra
// bias values are ignored
TEST(Sensors, BiasAddsExactly) {
  for (int m : {2, 3}) {
    SCOPED_TRACE(::testing::Message() << "wrench " << m);
    SensorSpec spec = ideal(m);
    spec.force_bias = {0.75, -1.5, 0.125, 9.0};
    if (m == 2) spec.force_bias = {0.75};  // the second component is unbiased
    Sensors s(spec, kDt, m, 2, NormalSource::kGeometry, 0.5);
    for (long n = 0; n < 20; ++n) {
      const VectorX f = true_force(m, n);
      sample_force(s, f);
      for (int i = 0; i < m; ++i) {
        const double b = i < static_cast<int>(spec.force_bias.size()) ? spec.force_bias[i] : 0.0;
        ASSERT_EQ(s.force()[i], f[i] + b) << "sample " << n << " component " << i;
      }
    }
  }
}

// the first-order low-pass y_n = y_(n-1) + alpha (u_n - y_(n-1)), alpha = dt / (tau_f + dt),
// tau_f = 1 / (2 pi f_c): the response to a unit step is 1 - (1 - alpha)^n after n samples
TEST(Sensors, LowPassStepResponseIsTheDiscreteClosedForm) {
  for (double fc : {5.0, 30.0, 200.0}) {
    SCOPED_TRACE(::testing::Message() << "f_c " << fc);
    SensorSpec spec = ideal(3);
    spec.force_cutoff = fc;
    Sensors s(spec, kDt, 3, 2, NormalSource::kGeometry, 0.5);
    const double tau_f = 1.0 / (2.0 * std::numbers::pi * fc);
    const double alpha = kDt / (tau_f + kDt);
    VectorX step(3);
    step << 1.0, -2.0, 0.5;
    for (int n = 1; n <= 400; ++n) {
      sample_force(s, step);
      const double g = 1.0 - std::pow(1.0 - alpha, n);
      for (int i = 0; i < 3; ++i) ASSERT_NEAR(s.force()[i], g * step[i], 1e-13) << "sample " << n;
    }
  }
}

// the order of the pipeline, delay then bias then low-pass: with a delay of k steps the filter
// sees the bias b from the first sample and the force step k samples later,
//   y_n = b (1 - (1 - alpha)^n) + u (1 - (1 - alpha)^(n - k))
TEST(Sensors, DelayBiasAndLowPassComposeInOrder) {
  const int k = 4;
  const double b = 0.3, u = 2.0, fc = 25.0;
  SensorSpec spec = ideal(2);
  spec.force_delay = k * kDt;
  spec.force_bias = {b, 0.0};
  spec.force_cutoff = fc;
  Sensors s(spec, kDt, 2, 2, NormalSource::kGeometry, 0.5);
  const double alpha = kDt / (1.0 / (2.0 * std::numbers::pi * fc) + kDt);
  VectorX f(2);
  f << u, 0.0;
  for (int n = 1; n <= 200; ++n) {
    sample_force(s, f);
    double y = b * (1.0 - std::pow(1.0 - alpha, n));
    if (n > k) y += u * (1.0 - std::pow(1.0 - alpha, n - k));
    ASSERT_NEAR(s.force()[0], y, 1e-13) << "sample " << n;
    ASSERT_EQ(s.force()[1], 0.0);
  }
}

// white Gaussian noise: over N samples the mean of each component is 0 and its standard
// deviation force_noise (5 standard errors: sigma / sqrt(N) for the mean, sigma / sqrt(2 N) for
// the deviation), components uncorrelated; the joint noise likewise
TEST(Sensors, NoiseHasZeroMeanAndTheConfiguredDeviation) {
  const int m = 3, dof = 2, n_samples = 20000;
  SensorSpec spec = ideal(m);
  spec.force_noise = 0.5;
  spec.position_noise = 1e-3;
  spec.velocity_noise = 2e-2;
  spec.seed = 12345;
  Sensors s(spec, kDt, m, dof, NormalSource::kGeometry, 0.5);
  const VectorX f = true_force(m, 3);
  std::vector<double> sum(m + 2 * dof, 0.0), sum2(m + 2 * dof, 0.0);
  double cross01 = 0.0;
  for (int n = 0; n < n_samples; ++n) {
    sample_force(s, f);
    std::vector<double> e(m + 2 * dof);
    for (int i = 0; i < m; ++i) e[i] = s.force()[i] - f[i];
    for (int j = 0; j < dof; ++j) {
      e[m + j] = s.q_noise()[j];
      e[m + dof + j] = s.dq_noise()[j];
    }
    for (std::size_t i = 0; i < e.size(); ++i) {
      sum[i] += e[i];
      sum2[i] += e[i] * e[i];
    }
    cross01 += e[0] * e[1];
  }
  const double N = n_samples;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double sigma = i < static_cast<std::size_t>(m)         ? spec.force_noise
                         : i < static_cast<std::size_t>(m + dof) ? spec.position_noise
                                                                 : spec.velocity_noise;
    SCOPED_TRACE(::testing::Message() << "channel " << i << " sigma " << sigma);
    const double mean = sum[i] / N;
    const double sd = std::sqrt(sum2[i] / N - mean * mean);
    EXPECT_LT(std::abs(mean), 5.0 * sigma / std::sqrt(N));
    EXPECT_LT(std::abs(sd - sigma), 5.0 * sigma / std::sqrt(2.0 * N));
  }
  const double corr = cross01 / N / (spec.force_noise * spec.force_noise);
  EXPECT_LT(std::abs(corr), 5.0 / std::sqrt(N));
}

// a seed fixes the stream: the same seed gives the same measurements bit for bit, another seed
// other ones
TEST(Sensors, SameSeedSameStream) {
  SensorSpec spec = ideal(3);
  spec.force_noise = 0.2;
  spec.position_noise = 1e-3;
  spec.velocity_noise = 1e-2;
  spec.seed = 77;
  SensorSpec other = spec;
  other.seed = 78;
  Sensors a(spec, kDt, 3, 2, NormalSource::kGeometry, 0.5);
  Sensors b(spec, kDt, 3, 2, NormalSource::kGeometry, 0.5);
  Sensors c(other, kDt, 3, 2, NormalSource::kGeometry, 0.5);
  int differ = 0;
  for (long n = 0; n < 200; ++n) {
    const VectorX f = true_force(3, n);
    sample_force(a, f);
    sample_force(b, f);
    sample_force(c, f);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(a.force()[i], b.force()[i]);
    for (int j = 0; j < 2; ++j) {
      ASSERT_EQ(a.q_noise()[j], b.q_noise()[j]);
      ASSERT_EQ(a.dq_noise()[j], b.dq_noise()[j]);
    }
    differ += a.force()[0] != c.force()[0];
  }
  EXPECT_EQ(differ, 200);
}

// the measured-force normal (paper Remark 2): the unit vector of the measured force once
// |f| >= normal_min_force, the last estimate (at first the geometric normal) below it; with the
// geometric source the estimate is never touched
TEST(Sensors, MeasuredForceNormalIsTheUnitForceAboveTheThreshold) {
  for (int m : {2, 3}) {
    SCOPED_TRACE(::testing::Message() << "task " << m);
    Sensors s(ideal(m), kDt, m, 2, NormalSource::kMeasuredForce, 0.5);
    Sensors geo(ideal(m), kDt, m, 2, NormalSource::kGeometry, 0.5);
    VectorX n0 = VectorX::Zero(m);
    n0[1] = 1.0;
    const VectorQ z = VectorQ::Zero(2);
    s.reset(n0, z, z);
    geo.reset(n0, z, z);
    auto force = [m](double a, double b, double c) {
      VectorX f(m);
      f[0] = a;
      f[1] = b;
      if (m == 3) f[2] = c;
      return f;
    };
    auto expect_normal = [&](const VectorX& n) {
      ASSERT_EQ(s.normal_estimate().size(), m);
      for (int i = 0; i < m; ++i) EXPECT_NEAR(s.normal_estimate()[i], n[i], 1e-15) << i;
      for (int i = 0; i < m; ++i) EXPECT_EQ(geo.normal_estimate()[i], n0[i]) << i;
    };
    // below the threshold: the geometric start is kept
    const VectorX weak = force(0.3, -0.2, 0.1);
    sample_force(s, weak);
    sample_force(geo, weak);
    expect_normal(n0);
    // above it: 3-4(-12) triangles
    const VectorX strong = m == 2 ? force(3.0, 4.0, 0.0) : force(3.0, 4.0, 12.0);
    sample_force(s, strong);
    sample_force(geo, strong);
    expect_normal(strong / strong.norm());
    // at exactly the threshold the estimate follows
    const VectorX edge = force(0.0, -0.5, 0.0);
    sample_force(s, edge);
    sample_force(geo, edge);
    expect_normal(force(0.0, -1.0, 0.0));
    // a weak force again (noise around 0 when out of contact): the last estimate stays
    sample_force(s, weak);
    sample_force(geo, weak);
    expect_normal(force(0.0, -1.0, 0.0));
    sample_force(s, VectorX::Zero(m));
    sample_force(geo, VectorX::Zero(m));
    expect_normal(force(0.0, -1.0, 0.0));
  }
}

// everything a sensor run produces at one sample
struct Reading {
  VectorW force;
  VectorX normal;
  VectorQ q_noise, dq_noise, q_measured, dq_measured;
};

// the joints move (q_i = 0.01 (i + 1) k^1.5 / 100, its derivative as dq), so the encoder's
// differences and the velocity line change at every sample
VectorQ moving_q(int dof, long k) {
  VectorQ q(dof);
  for (int i = 0; i < dof; ++i) q[i] = 1e-4 * (i + 1) * std::pow(static_cast<double>(k), 1.5);
  return q;
}

std::vector<Reading> run(Sensors& s, int m, long from, long n) {
  std::vector<Reading> out;
  const int dof = static_cast<int>(s.q_noise().size());
  for (long k = from; k < from + n; ++k) {
    s.sample(true_force(m, k), moving_q(dof, k), moving_q(dof, k) / kDt);
    out.push_back({s.force(), s.normal_estimate(), s.q_noise(), s.dq_noise(), s.q_measured(),
                   s.dq_measured()});
  }
  return out;
}

void expect_bit_identical(const std::vector<Reading>& a, const std::vector<Reading>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "sample " << k << " after the restore");
    ASSERT_EQ(a[k].force.size(), b[k].force.size());
    for (Eigen::Index i = 0; i < a[k].force.size(); ++i) ASSERT_EQ(a[k].force[i], b[k].force[i]);
    for (Eigen::Index i = 0; i < a[k].normal.size(); ++i) ASSERT_EQ(a[k].normal[i], b[k].normal[i]);
    for (Eigen::Index i = 0; i < a[k].q_noise.size(); ++i) {
      ASSERT_EQ(a[k].q_noise[i], b[k].q_noise[i]);
      ASSERT_EQ(a[k].dq_noise[i], b[k].dq_noise[i]);
      ASSERT_EQ(a[k].q_measured[i], b[k].q_measured[i]);
      ASSERT_EQ(a[k].dq_measured[i], b[k].dq_measured[i]);
    }
  }
}

// every imperfection at once, so each piece of state (delay ring, filter, normal, generator)
// matters
SensorSpec everything(int m) {
  SensorSpec spec;
  spec.force_noise = 0.3;
  spec.force_bias.assign(static_cast<std::size_t>(m), 0.2);
  spec.force_cutoff = 40.0;
  spec.force_delay = 5 * kDt;
  spec.position_noise = 1e-3;
  spec.velocity_noise = 1e-2;
  spec.seed = 4242;
  // realism II: drift, range, an encoder differenced over 3 steps, a velocity delay and filter
  spec.force_bias_drift.assign(static_cast<std::size_t>(m), 0.5);
  spec.force_range = 2.9;
  spec.encoder_counts = 1u << 14;
  spec.velocity_delay = 2 * kDt;
  spec.velocity_cutoff = 60.0;
  return spec;
}

// restore() of a saved state and delay line continues bit for bit, into a fresh sensor of the
// same configuration and into the same sensor after it ran on
void check_restore_continues(int m, int dof) {
  const SensorSpec spec = everything(m);
  Sensors a(spec, kDt, m, dof, NormalSource::kMeasuredForce, 0.5, 3);
  VectorX n0 = VectorX::Zero(m);
  n0[0] = 1.0;
  a.reset(n0, moving_q(dof, 0), moving_q(dof, 0));
  run(a, m, 0, 13);
  const Sensors::State saved = a.state();
  const std::vector<VectorW> line = a.delay_line();
  const std::vector<VectorQ> joints = a.joint_lines();
  const std::vector<Reading> reference = run(a, m, 13, 30);

  Sensors b(spec, kDt, m, dof, NormalSource::kMeasuredForce, 0.5, 3);
  b.restore(saved, line, joints);
  expect_bit_identical(reference, run(b, m, 13, 30));
  a.restore(saved, line, joints);
  expect_bit_identical(reference, run(a, m, 13, 30));
}

// restore() continues bit for bit for the planar task the simulator runs (a 2-component force)
// with 1 to 3 joints. These draw an even number of Gaussian values per sample (2 + 2 dof); for
// an odd number: see RestoreContinuesBitIdenticallyWithAnOddNumberOfDraws below
TEST(Sensors, RestoreContinuesBitIdentically) {
  for (auto [m, dof] : {std::pair{2, 2}, std::pair{2, 3}, std::pair{2, 1}}) {
    SCOPED_TRACE(::testing::Message() << "wrench " << m << " dof " << dof);
    check_restore_continues(m, dof);
  }
}

// a 6-component wrench sensor is sized at construction: a zero wrench of 6, a 3-D normal
// estimate (its force part) and a delay line of 6-component entries
TEST(Sensors, SixComponentWrenchIsSizedAtConstruction) {
  SensorSpec spec = ideal(6);
  spec.force_delay = 3 * kDt;
  Sensors s(spec, kDt, 6, 3, NormalSource::kMeasuredForce, 0.5);
  ASSERT_EQ(s.force().size(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s.force()[i], 0.0);
  EXPECT_EQ(s.normal_estimate().size(), 3);
  EXPECT_EQ(s.q_noise().size(), 3);
  ASSERT_EQ(s.delay_line().size(), 4u);
  for (const VectorW& w : s.delay_line()) EXPECT_EQ(w.size(), 6);
}

// restore() is bit-identical also when a sample draws an odd number of Gaussian values
// (wrench + 2 dof odd, e.g. a 3-component force with 2 or 3 joints). std::normal_distribution
// (libstdc++'s polar method) makes its values in pairs and caches the second, so the distribution
// must be part of the saved state (it was not, at first: the stream shifted after a restore).
TEST(Sensors, RestoreContinuesBitIdenticallyWithAnOddNumberOfDraws) {
  for (auto [m, dof] : {std::pair{3, 3}, std::pair{3, 2}}) {
    SCOPED_TRACE(::testing::Message() << "wrench " << m << " dof " << dof);
    check_restore_continues(m, dof);
  }
}

// the type of sample()'s argument, for the check below
template <class T>
struct SampleArgument;
template <class C, class A, class Q>
struct SampleArgument<void (C::*)(const A&, const Q&, const Q&) noexcept> {
  using type = A;
};

// a wrench of up to kMaxWrench components can be sampled: the sensor is configured for up to
// kMaxWrench = 6 components, and sample() must take that many (it once took a 3-vector). Checked
// on the signature.
TEST(Sensors, SampleTakesAWrenchOfUpToKMaxWrenchComponents) {
  using Argument = SampleArgument<decltype(&Sensors::sample)>::type;
  EXPECT_GE(static_cast<int>(Argument::MaxRowsAtCompileTime), kMaxWrench)
      << "Sensors::sample(f_true) holds at most " << Argument::MaxRowsAtCompileTime
      << " components; a sensor of wrench_size " << kMaxWrench << " cannot be fed its wrench";
}

// Realism II, each against its closed form

// an encoder of N counts reports the nearest multiple of 2 pi / N, and its velocity is the
// difference of two such readings one control period (P steps) apart, divided by P dt
TEST(Sensors, EncoderQuantisesAndDifferencesOverTheControlPeriod) {
  SensorSpec spec = ideal(2);
  spec.encoder_counts = 4096;
  const long period = 4;
  Sensors s(spec, kDt, 2, 2, NormalSource::kGeometry, 0.5, period);
  const double res = 2.0 * M_PI / 4096.0;
  const double w = 0.8;  // rad/s: a ramp, q = 0.3 + w t on joint 1, -w t on joint 2
  auto q_at = [&](long k) {
    VectorQ q(2);
    q << 0.3 + w * k * kDt, -w * k * kDt;
    return q;
  };
  const VectorQ dq0 = VectorQ::Constant(2, 5.0);  // not what an encoder reports at rest
  s.reset(VectorX::Zero(2), q_at(0), dq0);
  EXPECT_EQ(s.dq_measured()[0], 0.0);  // the held start position differences to zero
  EXPECT_EQ(s.q_measured()[0], res * std::round(0.3 / res));
  for (long k = 1; k <= 40; ++k) {
    const VectorQ q = q_at(k);
    s.sample(VectorW::Zero(2), q, VectorQ::Constant(2, w));
    for (int i = 0; i < 2; ++i) {
      const double now = res * std::round(q[i] / res);
      const double before = res * std::round(q_at(std::max(0L, k - period))[i] / res);
      ASSERT_EQ(s.q_measured()[i], now) << "k " << k;
      ASSERT_NEAR(s.dq_measured()[i], (now - before) / (period * kDt), 1e-12) << "k " << k;
      ASSERT_LE(std::abs(s.q_measured()[i] - q[i]), 0.5 * res + 1e-15);
    }
  }
  // over a whole period the differenced velocity is the ramp's within one count per period
  EXPECT_NEAR(s.dq_measured()[0], w, res / (period * kDt));
}

// a velocity delay of n steps reports the true velocity of exactly n samples earlier (the start
// velocity before that)
TEST(Sensors, VelocityDelayShiftsTheTrueVelocityByWholeSteps) {
  SensorSpec spec = ideal(2);
  spec.velocity_delay = 3 * kDt;
  Sensors s(spec, kDt, 2, 2, NormalSource::kGeometry, 0.5);
  auto dq_at = [](long k) {
    VectorQ v(2);
    v << std::sin(0.3 * k), 0.1 * k;
    return v;
  };
  const VectorQ q = VectorQ::Zero(2);
  s.reset(VectorX::Zero(2), q, dq_at(0));
  for (long k = 1; k <= 20; ++k) {
    s.sample(VectorW::Zero(2), q, dq_at(k));
    const VectorQ want = dq_at(std::max(0L, k - 3));
    ASSERT_EQ(s.dq_measured()[0], want[0]) << "k " << k;
    ASSERT_EQ(s.dq_measured()[1], want[1]) << "k " << k;
  }
}

// the velocity's first-order low-pass: the step response of y += a (u - y), a = dt / (tau + dt)
TEST(Sensors, VelocityLowPassStepResponseIsTheDiscreteClosedForm) {
  SensorSpec spec = ideal(2);
  spec.velocity_cutoff = 20.0;
  Sensors s(spec, kDt, 2, 1, NormalSource::kGeometry, 0.5);
  const double tau = 1.0 / (2.0 * M_PI * 20.0), a = kDt / (tau + kDt);
  s.reset(VectorX::Zero(2), VectorQ::Zero(1), VectorQ::Zero(1));
  for (long k = 1; k <= 100; ++k) {
    s.sample(VectorW::Zero(2), VectorQ::Zero(1), VectorQ::Constant(1, 2.0));
    ASSERT_NEAR(s.dq_measured()[0], 2.0 * (1.0 - std::pow(1.0 - a, static_cast<double>(k))),
                1e-12)
        << "k " << k;
  }
}

// the range clips every component at +-force_range (noise included); inside it changes nothing
TEST(Sensors, RangeSaturatesEachComponent) {
  SensorSpec spec = ideal(3);
  spec.force_range = 5.0;
  Sensors s(spec, kDt, 3, 2, NormalSource::kGeometry, 0.5);
  VectorW f(3);
  f << 7.5, -4.0, -12.0;
  sample_force(s, f);
  EXPECT_EQ(s.force()[0], 5.0);
  EXPECT_EQ(s.force()[1], -4.0);
  EXPECT_EQ(s.force()[2], -5.0);
}

// the bias drifts linearly: at the k-th sample the offset is bias + drift k dt
TEST(Sensors, BiasDriftGrowsLinearlyWithTime) {
  SensorSpec spec = ideal(2);
  spec.force_bias = {0.5, 0.0};
  spec.force_bias_drift = {0.2, -0.1};
  Sensors s(spec, kDt, 2, 2, NormalSource::kGeometry, 0.5);
  VectorW f(2);
  f << 10.0, 1.0;
  for (long k = 1; k <= 500; ++k) {
    sample_force(s, f);
    const double t = static_cast<double>(k) * kDt;
    ASSERT_NEAR(s.force()[0], 10.0 + 0.5 + 0.2 * t, 1e-12) << "k " << k;
    ASSERT_NEAR(s.force()[1], 1.0 - 0.1 * t, 1e-12) << "k " << k;
  }
  EXPECT_NEAR(s.force()[0], 10.6, 1e-12);  // after 0.5 s: 0.1 N of drift
}

}  // namespace
}  // namespace fuzzyforce
