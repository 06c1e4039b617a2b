// waypoints: the quintic's boundary conditions and peak speed, the trapezoidal law's limits and
// least times, continuity at the waypoints, finite differences inside the segments
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "trajectory/check.hpp"

namespace fuzzyforce {
namespace {

using testing::at;

const std::vector<std::vector<double>> kPoints3{
    {0.4, 0.0, 0.3}, {0.5, 0.1, 0.3}, {0.5, 0.1, 0.3}, {0.45, 0.25, 0.2}, {0.3, 0.2, 0.25}};

VectorX point(const std::vector<double>& p) {
  VectorX out(static_cast<int>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) out[static_cast<int>(i)] = p[i];
  return out;
}

TrajectorySpec quintic(std::vector<double> durations) {
  TrajectorySpec s;
  s.type = TrajectoryType::kWaypoints;
  s.points = kPoints3;
  s.time_law = TimeLaw::kQuintic;
  s.durations = std::move(durations);
  return s;
}

TrajectorySpec trapezoidal(double vmax, double amax) {
  TrajectorySpec s;
  s.type = TrajectoryType::kWaypoints;
  s.points = kPoints3;
  s.time_law = TimeLaw::kTrapezoidal;
  s.max_velocity = vmax;
  s.max_acceleration = amax;
  return s;
}

// the least rest-to-rest time over distance D: D / v + v / a when v is reached, else 2 sqrt(D / a)
double least_time(double D, double v, double a) {
  return D >= v * v / a ? D / v + v / a : 2.0 * std::sqrt(D / a);
}

std::vector<double> arrival_times(const TrajectorySpec& s) {
  std::vector<double> t{s.times.empty() ? 0.0 : s.times[0]};
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
    const double D = (point(s.points[i + 1]) - point(s.points[i])).norm();
    if (!s.times.empty()) {
      t.push_back(s.times[i + 1]);
    } else if (s.time_law == TimeLaw::kQuintic) {
      t.push_back(t.back() + s.durations[i]);
    } else {
      t.push_back(t.back() + least_time(D, s.max_velocity, s.max_acceleration));
    }
  }
  return t;
}

// at each waypoint: there, at rest, no acceleration (quintic), at the given times; the hold
// before and after; the peak speed 15 D / (8 T) at mid-segment and the peak acceleration
// 10 D / (sqrt(3) T^2) at tau = 1/2 -+ sqrt(3)/6
TEST(Waypoints, QuinticBoundaryConditionsAndPeaks) {
  const TrajectorySpec s = quintic({1.0, 0.5, 2.0, 1.5});
  const Trajectory tr(s, 3);
  const std::vector<double> t = arrival_times(s);
  EXPECT_NEAR(tr.end_time(), 5.0, 1e-15);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "waypoint " << i);
    for (double d : {0.0, 1e-300}) {
      const Reference r = at(tr, t[i] + d);
      EXPECT_LT((r.x - point(s.points[i])).norm(), 1e-15);
      EXPECT_LT(r.v.norm(), 1e-15);
      EXPECT_LT(r.a.norm(), 1e-15);
    }
  }
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
    const double T = t[i + 1] - t[i];
    const double D = (point(s.points[i + 1]) - point(s.points[i])).norm();
    EXPECT_NEAR(at(tr, t[i] + 0.5 * T).v.norm(), 15.0 * D / (8.0 * T), 1e-14);
    const double tau = 0.5 - std::sqrt(3.0) / 6.0;
    EXPECT_NEAR(at(tr, t[i] + tau * T).a.norm(), 10.0 * D / (std::sqrt(3.0) * T * T), 1e-13);
    // the motion stays on the segment
    for (double tt : testing::instants(t[i], t[i + 1], 50)) {
      const VectorX rel = at(tr, tt).x - point(s.points[i]);
      const VectorX seg = point(s.points[i + 1]) - point(s.points[i]);
      if (D > 0.0) EXPECT_LT((rel - rel.dot(seg) / (D * D) * seg).norm(), 1e-15);
    }
  }
  for (double tt : {-1.0, 5.0, 9.0}) {
    const Reference r = at(tr, tt);
    EXPECT_EQ(r.x, point(tt < 0 ? s.points.front() : s.points.back()));
    EXPECT_EQ(r.v.norm(), 0.0);
    EXPECT_EQ(r.a.norm(), 0.0);
  }
}

// times (absolute, possibly after a wait at the first point) give the same motion as durations
TEST(Waypoints, TimesEqualDurations) {
  const TrajectorySpec d = quintic({1.0, 0.5, 2.0, 1.5});
  TrajectorySpec t = quintic({});
  t.times = {0.75, 1.75, 2.25, 4.25, 5.75};
  const Trajectory td(d, 3), tt(t, 3);
  EXPECT_NEAR(tt.end_time(), 5.75, 1e-15);
  for (double time : testing::instants(0.0, 5.0, 333)) {
    const Reference a = at(td, time), b = at(tt, time + 0.75);
    EXPECT_LT((a.x - b.x).norm(), 1e-14);
    EXPECT_LT((a.v - b.v).norm(), 1e-13);
    EXPECT_LT((a.a - b.a).norm(), 1e-12);
  }
  const Reference wait = at(tt, 0.5);
  EXPECT_EQ(wait.x, point(t.points.front()));
  EXPECT_EQ(wait.v.norm(), 0.0);
}

// |v| <= max_velocity and |a| <= max_acceleration, each reached where the segment allows it,
// the least time per segment, and rest at each waypoint
TEST(Waypoints, TrapezoidalRespectsItsLimitsInLeastTime) {
  // 0.1 m/s, 0.2 m/s^2: cruise needs D >= 0.05 m; the segments are 0.14, 0, 0.19, 0.16 m long;
  // 0.4 m/s: every segment a triangle
  for (const auto& [vmax, amax] : {std::pair{0.1, 0.2}, std::pair{0.4, 0.2}}) {
    SCOPED_TRACE(::testing::Message() << "vmax " << vmax << " amax " << amax);
    const TrajectorySpec s = trapezoidal(vmax, amax);
    const Trajectory tr(s, 3);
    const std::vector<double> t = arrival_times(s);
    EXPECT_NEAR(tr.end_time(), t.back(), 1e-14);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const Reference r = at(tr, t[i]);
      EXPECT_LT((r.x - point(s.points[i])).norm(), 1e-15) << "waypoint " << i;
      EXPECT_LT(r.v.norm(), 1e-15) << "waypoint " << i;
    }
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
      const double D = (point(s.points[i + 1]) - point(s.points[i])).norm();
      if (D == 0.0) {
        EXPECT_EQ(t[i + 1], t[i]);
        continue;
      }
      double v_peak = 0.0, a_peak = 0.0;
      for (double tt : testing::instants(t[i], t[i + 1], 2001)) {
        const Reference r = at(tr, tt);
        v_peak = std::max(v_peak, r.v.norm());
        a_peak = std::max(a_peak, r.a.norm());
      }
      EXPECT_LE(v_peak, vmax * (1.0 + 1e-12));
      EXPECT_LE(a_peak, amax * (1.0 + 1e-12));
      EXPECT_NEAR(a_peak, amax, 1e-12);
      // the cruise speed, or the triangle's peak sqrt(D a)
      const double expect_peak = std::min(vmax, std::sqrt(D * amax));
      EXPECT_NEAR(v_peak, expect_peak, 2e-3 * expect_peak);
    }
  }
}

// continuity at every waypoint (C2 for quintic, C1 for trapezoidal, whose acceleration steps
// at the phase switches only by at most 2 amax)
TEST(Waypoints, ContinuousAtTheWaypoints) {
  const TrajectorySpec q = quintic({1.0, 0.5, 2.0, 1.5}), p = trapezoidal(0.1, 0.2);
  const Trajectory tq(q, 3), tp(p, 3);
  const double eps = 1e-9;
  for (double t : arrival_times(q)) testing::expect_continuous(tq, t, eps, 1e-10, 1e-9, 1e-8);
  for (double t : arrival_times(p)) testing::expect_continuous(tp, t, eps, 1e-10, 1e-9, 0.4 + 1e-9);
}

using testing::away_from;

// finite differences inside the segments, away from the waypoints (the quintic's jerk steps
// there) and the trapezoid's phase switches; error bound h^2 |x'''| / 6 with the quintic's jerk
// 60 D / T^3 up to 8.5 m/s^3 here (1.4e-10)
TEST(Waypoints, DerivativesAreThoseOfThePosition) {
  const TrajectorySpec q = quintic({1.0, 0.5, 2.0, 1.5});
  testing::expect_fd(Trajectory(q, 3),
                     away_from(testing::instants(-0.5, 5.5, 601), arrival_times(q), 1e-5), 1e-5,
                     1e-9, 1e-8);
  const TrajectorySpec p = trapezoidal(0.1, 0.2);
  const Trajectory tp(p, 3);
  // the switches: every waypoint and, per segment, the ends of the acceleration phases
  std::vector<double> switches;
  const std::vector<double> t = arrival_times(p);
  for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
    const double D = (point(p.points[i + 1]) - point(p.points[i])).norm();
    const double ta =
        std::min(p.max_velocity / p.max_acceleration, std::sqrt(D / p.max_acceleration));
    for (double s : {t[i], t[i] + ta, t[i + 1] - ta, t[i + 1]}) switches.push_back(s);
  }
  const double h = 1e-5;
  testing::expect_fd(tp, away_from(testing::instants(-0.5, t.back() + 0.5, 601), switches, h), h,
                     1e-9, 1e-8);
}

// a planar task: the same law in 2 axes
TEST(Waypoints, Planar) {
  TrajectorySpec s;
  s.type = TrajectoryType::kWaypoints;
  s.points = {{0.8, -0.1}, {0.9, -0.2}, {0.7, -0.3}};
  s.durations = {1.0, 2.0};
  const Trajectory tr(s, 2);
  EXPECT_LT((at(tr, 1.0).x - point(s.points[1])).norm(), 1e-15);
  testing::expect_fd(tr, away_from(testing::instants(0.0, 3.0, 101), {0.0, 1.0, 3.0}, 1e-5), 1e-5,
                     1e-9, 1e-8);
}

TEST(Waypoints, BadValuesThrowNamingTheKey) {
  struct Case {
    const char* key;
    TrajectorySpec spec;
  };
  std::vector<Case> cases;
  TrajectorySpec s = quintic({1.0, 0.5, 2.0, 1.5});
  s.points = {{0.1, 0.2, 0.3}};
  cases.push_back({"trajectory.points", s});
  s = quintic({1.0, 0.5, 2.0, 1.5});
  s.points[2] = {0.1, 0.2};
  cases.push_back({"trajectory.points[2]", s});
  cases.push_back({"trajectory.durations", quintic({1.0, 0.5, 2.0})});
  cases.push_back({"trajectory.durations", quintic({1.0, 0.0, 2.0, 1.0})});
  cases.push_back({"trajectory.durations", quintic({})});  // neither durations nor times
  s = quintic({});
  s.times = {0.0, 1.0, 1.0, 2.0, 3.0};
  cases.push_back({"trajectory.times", s});
  s.times = {-1.0, 1.0, 1.5, 2.0, 3.0};
  cases.push_back({"trajectory.times", s});
  s.times = {0.0, 1.0, 2.0};
  cases.push_back({"trajectory.times", s});
  cases.push_back({"trajectory.max_velocity", trapezoidal(0.0, 1.0)});
  cases.push_back({"trajectory.max_acceleration", trapezoidal(1.0, -1.0)});
  s = trapezoidal(0.1, 0.2);
  s.durations = {1.0, 1.0, 1.0, 1.0};
  cases.push_back({"trajectory.durations", s});
  for (const Case& c : cases) {
    try {
      Trajectory tr(c.spec, 3);
      ADD_FAILURE() << c.key << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fuzzyforce
