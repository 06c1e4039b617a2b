// The limit-cycle detector (sim/limit_cycle.hpp) on signals with known answers: sustained
// periodic oscillations and repeated separations are flagged; noise, decaying rings, slow
// drifts and a pulse's own ringing are not.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "fuzzyforce/sim/limit_cycle.hpp"

namespace fuzzyforce {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 1e-4;

// f(t) sampled at kDt on [0, t_end]; separations where f crosses 0 downward; disturbed(t)
LimitCycle detect(double t_end, const std::function<double(double)>& f,
                  const std::function<bool(double)>& disturbed = [](double) { return false; }) {
  LimitCycleDetector d(10.0);
  bool contact = true;
  const long n = std::lround(t_end / kDt);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kDt;
    const double fn = f(t);
    d.add(t, fn, contact && fn <= 0.0, disturbed(t));
    contact = fn > 0.0;
  }
  return d.finish();
}

TEST(LimitCycle, ASustainedSinusoidIsOneWithItsAmplitudeAndPeriod) {
  for (const double hz : {5.0, 20.0, 150.0, 400.0}) {
    const LimitCycle lc = detect(3.0, [&](double t) { return 10.0 + 2.0 * std::sin(2 * kPi * hz * t); });
    EXPECT_TRUE(lc.limit_cycle) << hz << " Hz";
    EXPECT_NEAR(lc.amplitude_N, 2.0, 0.02) << hz;
    // the alternations are timed to a quarter of a 1 ms bin
    EXPECT_NEAR(lc.period_s, 1.0 / hz, 0.5e-3) << hz;
    EXPECT_NEAR(lc.span_s, 3.0, 2e-3);
    EXPECT_EQ(lc.t_s, 0.0);
    EXPECT_EQ(lc.separations, 0);
  }
}

// (noise that drives the force below 0 twice is repeated separations: that counts)
TEST(LimitCycle, NoiseThatKeepsContactIsNot) {
  for (const double sigma : {0.05, 0.5, 2.0}) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, sigma);
    const LimitCycle lc = detect(3.0, [&](double) { return 10.0 + noise(rng); });
    EXPECT_FALSE(lc.limit_cycle) << sigma << " N noise: period " << lc.period_s;
  }
}

TEST(LimitCycle, AnOscillationUnderNoiseStillIs) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  const LimitCycle lc =
      detect(3.0, [&](double t) { return 10.0 + 2.0 * std::sin(2 * kPi * 40.0 * t) + noise(rng); });
  EXPECT_TRUE(lc.limit_cycle);
  EXPECT_NEAR(lc.period_s, 0.025, 1e-3);
}

TEST(LimitCycle, ADecayingRingASlowDriftAndASmallRippleAreNot) {
  // a ring that starts at 1.5 s, inside a segment, and halves in 0.14 s
  EXPECT_FALSE(detect(3.0, [](double t) {
                 return t < 1.5 ? 10.0
                                : 10.0 + 5.0 * std::exp(-5.0 * (t - 1.5)) * std::sin(2 * kPi * 30.0 * t);
               }).limit_cycle);
  // the same oscillation, undamped from 1.5 s on: judged in the next segment
  const LimitCycle onset = detect(3.0, [](double t) {
    return t < 1.5 ? 10.0 : 10.0 + 5.0 * std::sin(2 * kPi * 30.0 * t);
  });
  EXPECT_TRUE(onset.limit_cycle);
  EXPECT_NEAR(onset.t_s, 2.0, 2e-3);
  // a force error following the pose along a path (0.5 Hz): one alternation a second
  EXPECT_FALSE(detect(3.0, [](double t) { return 10.0 + 3.0 * std::sin(2 * kPi * 0.5 * t); }).limit_cycle);
  // periodic but below 10 % of f_dm peak to peak (0.8 N of 10 N)
  EXPECT_FALSE(detect(3.0, [](double t) { return 10.0 + 0.4 * std::sin(2 * kPi * 50.0 * t); }).limit_cycle);
  EXPECT_TRUE(detect(3.0, [](double t) { return 10.0 + 0.6 * std::sin(2 * kPi * 50.0 * t); }).limit_cycle);
}

TEST(LimitCycle, RepeatedSeparationsAreOneAndASingleLossIsNot) {
  // two short openings within a second, steady contact between them
  const auto bounces = [](double t) {
    return (std::abs(t - 2.3) < 0.005 || std::abs(t - 2.7) < 0.005) ? -1.0 : 10.0;
  };
  const LimitCycle two = detect(3.0, bounces);
  EXPECT_TRUE(two.limit_cycle);
  EXPECT_EQ(two.separations, 2);
  // contact lost for good at t = 2.5: one separation
  const LimitCycle lost = detect(3.0, [](double t) { return t < 2.5 ? 10.0 : 0.0; });
  EXPECT_FALSE(lost.limit_cycle);
  EXPECT_EQ(lost.separations, 1);
}

TEST(LimitCycle, APulsesOwnRingingIsLeftOut) {
  // ringing from 2.0 s to 2.6 s, steady after; the disturbance acts from 2.0 s to 2.1 s
  const auto ring = [](double t) {
    return t >= 2.0 && t < 2.6 ? 10.0 + 3.0 * std::sin(2 * kPi * 25.0 * t) : 10.0;
  };
  const auto pulse = [](double t) { return t >= 2.0 && t < 2.1; };
  const LimitCycle with_pulse = detect(3.0, ring, pulse);
  EXPECT_FALSE(with_pulse.limit_cycle);
  EXPECT_NEAR(with_pulse.span_s, 3.0 - (2.1 + LimitCycleDetector::kSettle - 2.0), 2e-3);
  // the same ringing without a disturbance to explain it: the later half still swings fully
  EXPECT_TRUE(detect(3.0, ring).limit_cycle);
}

TEST(LimitCycle, AnEmptyOrShortRunJudgesSeparationsOnly) {
  EXPECT_FALSE(LimitCycleDetector(10.0).finish().limit_cycle);
  const LimitCycle shortrun = detect(0.1, [](double t) { return 10.0 + 2.0 * std::sin(2 * kPi * 100.0 * t); });
  EXPECT_FALSE(shortrun.limit_cycle);
  EXPECT_LT(shortrun.span_s, LimitCycleDetector::kMinSpan);
}

}  // namespace
}  // namespace fuzzyforce
