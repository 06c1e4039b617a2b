// The task supervisor's state machine (sim/supervisor.hpp), fed with observations by hand:
// every transition, every timeout, every safety limit tripping and not tripping just below it.
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzyforce/sim/supervisor.hpp"

namespace fuzzyforce {
namespace {

PhasesSpec phases() {
  PhasesSpec p;
  p.enabled = true;  // the documented defaults: 10 mm/s, 1 N, 4 s; 40 N/s; 0.5 N for 5 ms
  return p;
}

SupervisorObservation at(double t, double fn, double offset = 0.0, double vn = 0.0,
                         double speed = 0.0, double gap = 0.0) {
  return {.t = t, .fn = fn, .offset = offset, .gap = gap, .vn = vn, .speed = speed};
}

constexpr double kFd = 10.0;

// approach from 20 mm to contact at t = 1 s with 2 N measured, 1 mm over the reference
Supervisor in_ramp(const PhasesSpec& p = phases()) {
  Supervisor s(p, {}, kFd);
  s.begin(at(0.0, 0.0, 0.02));
  EXPECT_EQ(s.observe(at(1.0, 2.0, 0.001)), unsigned{kPhaseChanged});
  return s;
}

TEST(Supervisor, ApproachMovesTheReferenceDownAtTheApproachSpeed) {
  Supervisor s(phases(), {}, kFd);
  EXPECT_EQ(s.phase(), Phase::kApproach);
  s.begin(at(0.0, 0.0, 0.02));
  const SupervisorCommand c = s.command(0.5);
  EXPECT_FALSE(c.law);
  EXPECT_FALSE(c.frozen);
  EXPECT_NEAR(c.offset, 0.02 - 0.5 * 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(c.offset_rate, -0.01);
  // below detect_force nothing changes, and the reference continues from where it was
  EXPECT_EQ(s.observe(at(0.5, 0.99)), 0u);
  EXPECT_NEAR(s.command(1.0).offset, 0.02 - 0.01, 1e-15);
  EXPECT_FALSE(s.law_active());
}

TEST(Supervisor, SlowZoneNearTheSurface) {
  PhasesSpec p = phases();
  p.approach.slow_distance = 0.004;
  p.approach.slow_speed = 0.002;
  Supervisor s(p, {}, kFd);
  s.begin(at(0.0, 0.0, 0.02));
  s.observe(at(0.1, 0.0, 0.019, 0.0, 0.0, 0.0041));
  EXPECT_DOUBLE_EQ(s.command(0.2).offset_rate, -0.01);
  s.observe(at(0.2, 0.0, 0.018, 0.0, 0.0, 0.0039));
  EXPECT_DOUBLE_EQ(s.command(0.3).offset_rate, -0.002);
  // continuous at the switch: the offset at 0.2 s is what the fast zone left
  EXPECT_NEAR(s.command(0.2).offset, 0.02 - 0.2 * 0.01, 1e-15);
}

TEST(Supervisor, ContactRampsTheForceAndTheOffsetToZero) {
  Supervisor s = in_ramp();
  EXPECT_EQ(s.phase(), Phase::kRamp);
  EXPECT_TRUE(s.law_active());
  // 2 N -> 10 N at 40 N/s: 0.2 s; the offset 1 mm -> 0 over the same time
  const SupervisorCommand c0 = s.command(1.0);
  EXPECT_TRUE(c0.law);
  EXPECT_DOUBLE_EQ(c0.f_d, 2.0);
  EXPECT_DOUBLE_EQ(c0.offset, 0.001);
  const SupervisorCommand c1 = s.command(1.1);
  EXPECT_NEAR(c1.f_d, 6.0, 1e-12);
  EXPECT_NEAR(c1.offset, 0.0005, 1e-15);
  EXPECT_NEAR(c1.offset_rate, -0.001 / 0.2, 1e-15);
  EXPECT_EQ(s.observe(at(1.19, 9.0)), 0u);
  EXPECT_EQ(s.observe(at(1.2, 10.0)), unsigned{kPhaseChanged});
  EXPECT_EQ(s.phase(), Phase::kTrack);
  const SupervisorCommand c2 = s.command(1.3);
  EXPECT_TRUE(c2.law);
  EXPECT_DOUBLE_EQ(c2.f_d, kFd);
  EXPECT_DOUBLE_EQ(c2.offset, 0.0);
  EXPECT_DOUBLE_EQ(c2.offset_rate, 0.0);
}

TEST(Supervisor, ADetectedForceAboveTheDesiredOneSkipsTheRamp) {
  Supervisor s(phases(), {}, kFd);
  s.begin(at(0.0, 0.0, 0.0));
  s.observe(at(0.01, 14.0));
  EXPECT_EQ(s.phase(), Phase::kRamp);
  EXPECT_DOUBLE_EQ(s.command(0.01).f_d, kFd);
  s.observe(at(0.0101, 12.0));
  EXPECT_EQ(s.phase(), Phase::kTrack);
}

TEST(Supervisor, ApproachTimeoutEndsNoContact) {
  Supervisor s(phases(), {}, kFd);
  s.begin(at(0.0, 0.0, 0.05));
  EXPECT_EQ(s.observe(at(4.0, 0.0)), 0u);  // exactly the timeout: still approaching
  EXPECT_EQ(s.observe(at(4.0001, 0.0)), unsigned{kPhaseChanged});
  EXPECT_EQ(s.phase(), Phase::kHold);
  EXPECT_TRUE(s.command(5.0).frozen);
  EXPECT_EQ(s.status(), "no_contact");
  EXPECT_NE(s.reason().find("phases.approach.timeout"), std::string::npos) << s.reason();
}

TEST(Supervisor, ALossIsBelowDetectBelowForHoldThenBrakeAndReapproach) {
  Supervisor s = in_ramp();
  s.observe(at(1.2, 10.0));
  ASSERT_EQ(s.phase(), Phase::kTrack);
  // a dip shorter than on_loss.hold is no loss (the law's state is saved, then kept running)
  EXPECT_EQ(s.observe(at(2.0, 0.4)), unsigned{kSaveLaw});
  EXPECT_EQ(s.observe(at(2.004, 0.4)), 0u);
  EXPECT_EQ(s.observe(at(2.0045, 0.6)), 0u);
  EXPECT_EQ(s.phase(), Phase::kTrack);
  // 5 ms below: a loss; the saved state goes back
  EXPECT_EQ(s.observe(at(3.0, 0.0)), unsigned{kSaveLaw});
  EXPECT_EQ(s.observe(at(3.005, 0.0, 0.003, 0.2)), unsigned{kPhaseChanged | kRestoreLaw});
  EXPECT_EQ(s.phase(), Phase::kBrake);
  EXPECT_FALSE(s.law_active());
  const SupervisorCommand b = s.command(3.01);
  EXPECT_FALSE(b.law);
  EXPECT_DOUBLE_EQ(b.offset, 0.003);  // held where the loss was seen
  EXPECT_DOUBLE_EQ(b.offset_rate, 0.0);
  // still leaving faster than the approach speed: braking
  EXPECT_EQ(s.observe(at(3.02, 0.0, 0.004, 0.011)), 0u);
  // braked: approach again from here
  EXPECT_EQ(s.observe(at(3.03, 0.0, 0.004, 0.009)), unsigned{kPhaseChanged});
  EXPECT_EQ(s.phase(), Phase::kApproach);
  EXPECT_EQ(s.state().reapproaches, 1);
  EXPECT_NEAR(s.command(3.13).offset, 0.004 - 0.001, 1e-15);
  // and the next contact ramps again
  s.observe(at(3.2, 1.5));
  EXPECT_EQ(s.phase(), Phase::kRamp);
  EXPECT_DOUBLE_EQ(s.command(3.2).f_d, 1.5);
  EXPECT_EQ(s.status(), "ok");
}

TEST(Supervisor, ContactBackWhileBrakingRampsAgain) {
  Supervisor s = in_ramp();
  s.observe(at(1.2, 10.0));
  s.observe(at(2.0, 0.0));
  s.observe(at(2.005, 0.0, 0.001, 0.05));
  ASSERT_EQ(s.phase(), Phase::kBrake);
  s.observe(at(2.01, 3.0, 0.0, 0.05));
  EXPECT_EQ(s.phase(), Phase::kRamp);
  EXPECT_EQ(s.state().reapproaches, 0);
}

TEST(Supervisor, WithoutReapproachTheLawStaysInCharge) {
  PhasesSpec p = phases();
  p.on_loss.reapproach = false;
  Supervisor s = in_ramp(p);
  s.observe(at(1.2, 10.0));
  EXPECT_EQ(s.observe(at(2.0, 0.0)), 0u);
  EXPECT_EQ(s.observe(at(2.1, 0.0)), 0u);
  EXPECT_EQ(s.phase(), Phase::kTrack);
}

TEST(Supervisor, RetractLeavesAlongTheNormalAndHolds) {
  PhasesSpec p = phases();
  p.retract.enabled = true;
  p.retract.at = 3.0;  // speed 0.05, distance 0.02: 0.4 s
  Supervisor s = in_ramp(p);
  s.observe(at(1.2, 10.0));
  EXPECT_EQ(s.observe(at(2.9999, 10.0, -1e-4)), 0u);
  EXPECT_EQ(s.observe(at(3.0, 10.0, -1e-4)), unsigned{kPhaseChanged});
  EXPECT_EQ(s.phase(), Phase::kRetract);
  const SupervisorCommand c = s.command(3.2);
  EXPECT_FALSE(c.law);
  EXPECT_NEAR(c.offset, -1e-4 + 0.2 * 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(c.offset_rate, 0.05);
  EXPECT_NEAR(s.command(3.5).offset, -1e-4 + 0.02, 1e-15);  // capped at the distance
  // the force falling during the retract is no loss
  EXPECT_EQ(s.observe(at(3.1, 0.0, 0.005)), 0u);
  EXPECT_EQ(s.observe(at(3.4, 0.0, 0.0199)), unsigned{kPhaseChanged});
  EXPECT_EQ(s.phase(), Phase::kHold);
  EXPECT_TRUE(s.command(4.0).frozen);
  EXPECT_EQ(s.status(), "ok");
}

struct LimitCase {
  SafetySpec safety;
  SupervisorObservation below, above;
  const char* reason;
};

TEST(Supervisor, EverySafetyLimitTripsAboveAndNotJustBelow) {
  SafetySpec force;
  force.max_force = 11.0;
  SafetySpec speed;
  speed.max_tool_speed = 0.25;
  SafetySpec rate;
  rate.max_force_rate = 2000.0;
  const LimitCase cases[] = {
      {force, at(2.0, 10.999), at(2.134, 11.03), "max_force: 11.03 N > 11 N at t = 2.134 s"},
      {speed, at(2.0, 10.0, 0.0, 0.0, 0.2499), at(2.134, 10.0, 0.0, 0.0, 0.2501),
       "max_tool_speed: 0.2501 m/s > 0.25 m/s at t = 2.134 s"},
      // from 10 N at t = 1.9: 0.1999 N in 0.1 ms is 1999 N/s; 0.3 N in 0.1 ms 3000 N/s
      {rate, at(1.9001, 10.1999), at(1.9002, 10.4999), "max_force_rate: 3000 N/s > 2000 N/s at t = 1.9002 s"},
  };
  for (const LimitCase& c : cases) {
    for (bool with_phases : {false, true}) {
      PhasesSpec p = with_phases ? phases() : PhasesSpec{};
      Supervisor s(p, c.safety, kFd);
      // with phases: in track through a contact; without: the law from the start
      s.begin(at(0.0, 0.0));
      s.observe(at(1.0, 10.0));
      s.observe(at(1.5, 10.0));
      s.observe(at(1.9, 10.0));
      ASSERT_TRUE(s.law_active()) << c.reason;
      EXPECT_EQ(s.observe(c.below), 0u) << c.reason;
      EXPECT_EQ(s.status(), "ok");
      EXPECT_EQ(s.observe(c.above), unsigned{kPhaseChanged}) << c.reason;
      EXPECT_EQ(s.phase(), Phase::kStop);
      EXPECT_EQ(s.status(), "safety_stop");
      EXPECT_TRUE(s.command(c.above.t + 1.0).frozen);
      EXPECT_FALSE(s.command(c.above.t + 1.0).law);
      EXPECT_EQ(s.reason(), c.reason);
      // nothing leaves the stop
      EXPECT_EQ(s.observe(at(c.above.t + 0.1, 0.0)), 0u);
      EXPECT_EQ(s.phase(), Phase::kStop);
    }
  }
}

TEST(Supervisor, SafetyAloneStartsTracking) {
  SafetySpec safety;
  safety.max_force = 30.0;
  Supervisor s(PhasesSpec{}, safety, kFd);
  EXPECT_EQ(s.phase(), Phase::kTrack);
  s.begin(at(0.0, 0.0, 0.02));
  const SupervisorCommand c = s.command(1.0);
  EXPECT_TRUE(c.law);
  EXPECT_DOUBLE_EQ(c.f_d, kFd);
  EXPECT_DOUBLE_EQ(c.offset, 0.0);
  // no phases: a loss is not the supervisor's business
  EXPECT_EQ(s.observe(at(1.0, 0.0)), 0u);
  EXPECT_EQ(s.observe(at(2.0, 0.0)), 0u);
  EXPECT_EQ(s.phase(), Phase::kTrack);
}

}  // namespace
}  // namespace fuzzyforce
