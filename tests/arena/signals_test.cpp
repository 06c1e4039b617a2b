// the arena's signal metrics on synthetic signals with known answers
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzyforce/arena/signals.hpp"

using namespace fuzzyforce::arena;

namespace {
constexpr double kPi = 3.14159265358979323846;

// f(t) = f_dm + a(t) sin(2 pi 5 t) sampled at 1 kHz over [0, 10] s
void oscillation(double f_dm, double (*amp)(double), std::vector<double>& t,
                 std::vector<double>& f) {
  t.clear();
  f.clear();
  for (int k = 0; k <= 10000; ++k) {
    const double s = 1e-3 * k;
    t.push_back(s);
    f.push_back(f_dm + amp(s) * std::sin(2.0 * kPi * 5.0 * s + 0.3));
  }
}
}  // namespace

TEST(ArenaOvershoot, SecondOrderStepResponseHasTheClosedFormOvershoot) {
  // contact at t0 = 0.05 s, then f = f_dm (1 - e^{-zeta w t} (cos w_d t + zeta/sqrt(1-z^2) sin)):
  // overshoot exp(-zeta pi / sqrt(1 - zeta^2)) f_dm
  const double f_dm = 10.0, zeta = 0.3, w = 60.0, t0 = 0.05;
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  std::vector<double> t, f;
  for (int k = 0; k <= 200000; ++k) {
    const double s = 1e-5 * k;
    t.push_back(s);
    if (s < t0) {
      f.push_back(0.0);
    } else {
      const double u = s - t0;
      f.push_back(f_dm * (1.0 - std::exp(-zeta * w * u) *
                                    (std::cos(wd * u) + zeta / std::sqrt(1 - zeta * zeta) *
                                                            std::sin(wd * u))));
    }
  }
  const Overshoot o = first_contact_overshoot(t, f, f_dm, 0.5);
  ASSERT_TRUE(o.contact);
  EXPECT_NEAR(o.t_contact, t0 + 1e-5, 1.5e-5);
  const double expected = f_dm * std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(o.overshoot_N, expected, 1e-6);
  EXPECT_NEAR(o.overshoot_pct, 100.0 * expected / f_dm, 1e-5);
}

TEST(ArenaOvershoot, NoOvershootNoContactAndTheWindow) {
  std::vector<double> t{0, 1, 2, 3}, f{0, 5, 8, 9};
  Overshoot o = first_contact_overshoot(t, f, 10.0, 5.0);
  EXPECT_TRUE(o.contact);
  EXPECT_EQ(o.overshoot_N, 0.0);
  EXPECT_EQ(o.peak_N, 9.0);
  o = first_contact_overshoot(t, {0, 0, 0, 0}, 10.0, 5.0);
  EXPECT_FALSE(o.contact);
  // a later peak outside the window is not the first contact's
  o = first_contact_overshoot(t, {0, 11, 10, 30}, 10.0, 1.0);
  EXPECT_EQ(o.peak_N, 11.0);
  EXPECT_DOUBLE_EQ(o.overshoot_N, 1.0);
}

TEST(ArenaStability, GrowingDecayingAndSteadyOscillations) {
  std::vector<double> t, f;
  // growing e^{0.3 t}: the envelope over the last 2 s is e^{0.3 * 7.5} ~ 9.5x the first's
  oscillation(10.0, [](double s) { return std::exp(0.3 * s); }, t, f);
  Stability s = stability(t, f, 10.0, 0.5, 2.0, 0.5, 2.0, false);
  EXPECT_FALSE(s.stable);
  EXPECT_GT(s.late_N, 2.0 * s.early_N);
  // decaying
  oscillation(10.0, [](double s) { return 3.0 * std::exp(-0.3 * s); }, t, f);
  EXPECT_TRUE(stability(t, f, 10.0, 0.5, 2.0, 0.5, 2.0, false).stable);
  // steady amplitude
  oscillation(10.0, [](double) { return 2.0; }, t, f);
  s = stability(t, f, 10.0, 0.5, 2.0, 0.5, 2.0, false);
  EXPECT_TRUE(s.stable);
  EXPECT_NEAR(s.early_N, 2.0, 1e-3);
  EXPECT_NEAR(s.late_N, 2.0, 1e-3);
  // a fault is never stable
  EXPECT_FALSE(stability(t, f, 10.0, 0.5, 2.0, 0.5, 2.0, true).stable);
  // growth just below and just above the factor: amplitude 1 early, 1.9 / 2.1 late
  oscillation(10.0, [](double s) { return s < 5.0 ? 1.0 : 1.9; }, t, f);
  EXPECT_TRUE(stability(t, f, 10.0, 0.5, 2.0, 0.5, 2.0, false).stable);
  oscillation(10.0, [](double s) { return s < 5.0 ? 1.0 : 2.1; }, t, f);
  EXPECT_FALSE(stability(t, f, 10.0, 0.5, 2.0, 0.5, 2.0, false).stable);
  // tiny signals are judged against the tolerance, not against each other
  oscillation(10.0, [](double s) { return s < 5.0 ? 1e-4 : 0.8; }, t, f);
  EXPECT_TRUE(stability(t, f, 10.0, 0.5, 2.0, 0.5, 2.0, false).stable);
}
