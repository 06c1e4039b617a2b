// raster: lane positions (coverage), the rounded turns (C2 joins, speed and acceleration bounds),
// the start-up and stopping ramps, the hold after the end, and finite differences everywhere
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "trajectory/check.hpp"

namespace fuzzyforce {
namespace {

using testing::at;

// a tilted rectangle in 3-D; v is not perpendicular to u as given (the planner makes it so)
TrajectorySpec raster3(double ramp_time) {
  TrajectorySpec s;
  s.type = TrajectoryType::kRaster;
  s.origin = {0.35, -0.15, 0.2};
  s.u = {2.0, 0.0, 0.5};
  s.v = {0.3, 1.0, 0.0};
  s.length = 0.3;
  s.width = 0.1;
  s.lane_spacing = 0.02;
  s.speed = 0.05;
  s.ramp_time = ramp_time;
  return s;
}

TrajectorySpec raster2() {
  TrajectorySpec s;
  s.type = TrajectoryType::kRaster;
  s.origin = {0.6, -0.3};
  s.u = {0.0, 1.0};
  s.v = {-1.0, 0.0};
  s.length = 0.2;
  s.width = 0.045;  // lanes at 0, 0.02, 0.04: three
  s.lane_spacing = 0.02;
  s.speed = 0.1;
  return s;
}

struct Frame {
  VectorX o, u, v;
};

// the rectangle's frame as documented: u normalised, v made perpendicular to u and normalised
Frame frame_of(const TrajectorySpec& s) {
  const int n = static_cast<int>(s.origin.size());
  Frame f{VectorX(n), VectorX(n), VectorX(n)};
  for (int i = 0; i < n; ++i) {
    f.o[i] = s.origin[static_cast<std::size_t>(i)];
    f.u[i] = s.u[static_cast<std::size_t>(i)];
    f.v[i] = s.v[static_cast<std::size_t>(i)];
  }
  f.u.normalize();
  f.v = (f.v - f.v.dot(f.u) * f.u).normalized();
  return f;
}

using Schedule = testing::RasterSchedule;
Schedule schedule_of(const TrajectorySpec& s) { return testing::raster_schedule(s); }

// every lane at its offset k s along v, covering u in [0, length] in alternating directions
TEST(Raster, LanesCoverTheRectangle) {
  for (const TrajectorySpec& s : {raster3(0.0), raster3(2.0), raster2()}) {
    SCOPED_TRACE(::testing::Message() << s.origin.size() << "-D, ramp " << s.ramp_time);
    const Trajectory tr(s, static_cast<int>(s.origin.size()));
    const Frame f = frame_of(s);
    const Schedule sc = schedule_of(s);
    EXPECT_NEAR(tr.end_time(), sc.end, 1e-12);
    EXPECT_LE((sc.lanes - 1) * s.lane_spacing, s.width + 1e-12);
    EXPECT_GT(sc.lanes * s.lane_spacing, s.width);  // no room for another lane
    for (int k = 0; k < sc.lanes; ++k) {
      SCOPED_TRACE(::testing::Message() << "lane " << k);
      // sample the straight part away from the ramps: u = along, v = k s, speed V along +-u
      const double t0 = std::max(sc.lane_start(k), s.ramp_time),
                   t1 = std::min(sc.lane_end(k), sc.end - s.ramp_time);
      for (double t : testing::instants(t0, t1, 7)) {
        const Reference r = at(tr, t);
        const VectorX rel = r.x - f.o;
        EXPECT_NEAR(rel.dot(f.v), k * s.lane_spacing, 1e-13);
        EXPECT_NEAR((rel - rel.dot(f.u) * f.u - rel.dot(f.v) * f.v).norm(), 0.0, 1e-13);
        const double along = (t - sc.lane_start(k)) * s.speed;
        EXPECT_NEAR(rel.dot(f.u), k % 2 == 0 ? along : s.length - along, 1e-12);
        EXPECT_LT((r.v - (k % 2 == 0 ? 1.0 : -1.0) * s.speed * f.u).norm(), 1e-14);
        EXPECT_LT(r.a.norm(), 1e-14);
      }
      // the lane's ends (without ramps the whole lane is at speed)
      if (s.ramp_time == 0.0) {
        const Reference a = at(tr, sc.lane_start(k)), b = at(tr, sc.lane_end(k));
        const double ua = (a.x - f.o).dot(f.u), ub = (b.x - f.o).dot(f.u);
        EXPECT_NEAR(ua, k % 2 == 0 ? 0.0 : s.length, 1e-12);
        EXPECT_NEAR(ub, k % 2 == 0 ? s.length : 0.0, 1e-12);
      }
    }
    // at rest at the end of the last lane afterwards; at rest at the origin before the start
    const int last = sc.lanes - 1;
    for (double t : {sc.end, sc.end + 1.0, 1e6}) {
      const Reference r = at(tr, t);
      const VectorX expect =
          f.o + (last % 2 == 0 ? s.length : 0.0) * f.u + last * s.lane_spacing * f.v;
      EXPECT_LT((r.x - expect).norm(), 1e-12) << "t " << t;
      EXPECT_EQ(r.v.norm(), 0.0);
      EXPECT_EQ(r.a.norm(), 0.0);
    }
    const Reference before = at(tr, -0.5);
    EXPECT_LT((before.x - f.o).norm(), 1e-15);
    EXPECT_EQ(before.v.norm(), 0.0);
  }
}

// the turns: within the speed along the lanes, at most the centripetal acceleration of a
// semicircle of diameter lane_spacing (2.0006 V^2 / s), at least 0.886 V, inside the band
// u in [-0.586 s, length + 0.586 s] and v between the two lanes
TEST(Raster, TurnsAreBounded) {
  const TrajectorySpec s = raster3(0.0);
  const Trajectory tr(s, 3);
  const Frame f = frame_of(s);
  const Schedule sc = schedule_of(s);
  const double V = s.speed, sp = s.lane_spacing;
  double v_max = 0.0, v_min = 1e9, a_max = 0.0, beyond = 0.0;
  for (int k = 0; k + 1 < sc.lanes; ++k) {
    for (double t : testing::instants(sc.lane_end(k), sc.lane_start(k + 1), 4001)) {
      const Reference r = at(tr, t);
      v_max = std::max(v_max, r.v.norm());
      v_min = std::min(v_min, r.v.norm());
      a_max = std::max(a_max, r.a.norm());
      const VectorX rel = r.x - f.o;
      const double u = rel.dot(f.u), w = rel.dot(f.v);
      beyond = std::max(beyond, k % 2 == 0 ? u - s.length : -u);
      EXPECT_GE(w, k * sp - 1e-15);
      EXPECT_LE(w, (k + 1) * sp + 1e-15);
    }
  }
  EXPECT_LE(v_max, V * (1.0 + 1e-12));
  EXPECT_GE(v_min, 0.886 * V);
  EXPECT_LE(a_max, 2.0006 * V * V / sp);
  EXPECT_GE(a_max, 1.99 * V * V / sp);  // the bound is tight
  EXPECT_LE(beyond, 0.586 * sp);
  EXPECT_GE(beyond, 0.585 * sp);
}

// x, v and a are continuous at every lane/turn join and at the ramps' ends (C2)
TEST(Raster, JoinsAreC2) {
  for (double ramp : {0.0, 2.0}) {
    const TrajectorySpec s = raster3(ramp);
    const Trajectory tr(s, 3);
    const Schedule sc = schedule_of(s);
    std::vector<double> joins;
    for (int k = 0; k + 1 < sc.lanes; ++k) {
      joins.push_back(sc.lane_end(k));
      joins.push_back(sc.lane_start(k + 1));
    }
    if (ramp > 0.0) {
      joins.push_back(ramp);
      joins.push_back(sc.end - ramp);
      joins.push_back(sc.end);
      joins.push_back(0.0);
    }
    // a Lipschitz bound on each over 2 eps: |a| < 0.3, |jerk| < 0.2 here
    const double eps = 1e-9;
    for (double t : joins) testing::expect_continuous(tr, t, eps, 2e-10, 1e-9, 1e-8);
  }
}

// finite differences over lanes, across turns, at the joins' neighbourhoods and in the ramps
TEST(Raster, DerivativesAreThoseOfThePosition) {
  for (const TrajectorySpec& s : {raster3(0.0), raster3(2.0), raster2()}) {
    SCOPED_TRACE(::testing::Message() << s.origin.size() << "-D, ramp " << s.ramp_time);
    const Trajectory tr(s, static_cast<int>(s.origin.size()));
    const Schedule sc = schedule_of(s);
    const double h = 1e-5;
    std::vector<double> joins, times;
    for (int k = 0; k + 1 < sc.lanes; ++k) {
      joins.push_back(sc.lane_end(k));
      joins.push_back(sc.lane_start(k + 1));
    }
    // the jerk steps at the lane/turn joins (a_d is continuous, not smooth): no difference
    // quotient straddles one; close to each join on both sides instead
    for (double t : testing::instants(0.0, sc.end, 997)) {
      if (std::none_of(joins.begin(), joins.end(),
                       [&](double j) { return std::abs(t - j) < 2 * h; })) {
        times.push_back(t);
      }
    }
    for (double j : joins) {
      times.push_back(j - 3 * h);
      times.push_back(j + 3 * h);
    }
    // error bounds h^2 |x'''| / 6 + eps |x| / h for v and h^2 |x''''| / 6 for a: the turn's jerk
    // s q'''/T^3 and snap s q''''/T^4 reach 23 m/s^3 and 364 m/s^4 in the planar raster (4e-10
    // and 6e-9)
    testing::expect_fd(tr, times, h, 1e-9, 1e-8);
  }
}

// without ramps the raster starts at speed and stops dead (documented), with them it starts and
// stops at rest with zero acceleration, and covers V T_a / 2 in each ramp
TEST(Raster, RampsStartAndStopAtRest) {
  const TrajectorySpec s = raster3(2.0);
  const Trajectory tr(s, 3);
  const Frame f = frame_of(s);
  const Schedule sc = schedule_of(s);
  const Reference r0 = at(tr, 0.0), r1 = at(tr, s.ramp_time), re = at(tr, sc.end);
  EXPECT_LT((r0.x - f.o).norm(), 1e-15);
  EXPECT_EQ(r0.v.norm(), 0.0);
  EXPECT_EQ(r0.a.norm(), 0.0);
  EXPECT_NEAR((r1.x - f.o).dot(f.u), 0.5 * s.speed * s.ramp_time, 1e-13);
  EXPECT_LT((r1.v - s.speed * f.u).norm(), 1e-14);
  EXPECT_LT(r1.a.norm(), 1e-14);
  EXPECT_LT(re.v.norm(), 1e-14);
  EXPECT_LT(re.a.norm(), 1e-14);
  // during a ramp the speed grows monotonically along u and never exceeds V
  double last = -1.0;
  for (double t : testing::instants(0.0, s.ramp_time, 200)) {
    const Reference r = at(tr, t);
    EXPECT_GT(r.v.dot(f.u), last);
    EXPECT_LE(r.v.norm(), s.speed);
    last = r.v.dot(f.u);
  }
  const TrajectorySpec dead = raster3(0.0);
  const Trajectory td(dead, 3);
  EXPECT_NEAR(at(td, 0.0).v.norm(), dead.speed, 1e-15);
  EXPECT_NEAR(at(td, td.end_time() - 1e-9).v.norm(), dead.speed, 1e-12);
  EXPECT_EQ(at(td, td.end_time()).v.norm(), 0.0);
}

// a single lane (width 0), and a width that is a multiple of the spacing up to rounding
TEST(Raster, LaneCount) {
  TrajectorySpec s = raster3(0.0);
  s.width = 0.0;
  EXPECT_NEAR(Trajectory(s, 3).end_time(), s.length / s.speed, 1e-15);
  EXPECT_EQ(0.3 / 0.1, 2.9999999999999996);  // in doubles; still 4 lanes
  EXPECT_EQ(Trajectory::raster_lanes(0.3, 0.1), 4.0);
  EXPECT_EQ(Trajectory::raster_lanes(0.2999, 0.1), 3.0);
  EXPECT_EQ(Trajectory::raster_lanes(0.0999, 0.1), 1.0);
}

TEST(Raster, BadValuesThrowNamingTheKey) {
  struct Case {
    const char* key;
    void (*edit)(TrajectorySpec&);
  };
  const Case cases[] = {
      {"trajectory.origin",
       [](TrajectorySpec& s) {
         s.origin = {0.0, 0.0};
       }},
      {"trajectory.u",
       [](TrajectorySpec& s) {
         s.u = {0.0, 0.0, 0.0};
       }},
      {"trajectory.v",
       [](TrajectorySpec& s) {
         s.v = {4.0, 0.0, 1.0};
       }},  // parallel to u
      {"trajectory.v", [](TrajectorySpec& s) { s.v = {1.0}; }},
      {"trajectory.length", [](TrajectorySpec& s) { s.length = 0.0; }},
      {"trajectory.width", [](TrajectorySpec& s) { s.width = -0.1; }},
      {"trajectory.lane_spacing", [](TrajectorySpec& s) { s.lane_spacing = -1.0; }},
      {"trajectory.lane_spacing", [](TrajectorySpec& s) { s.lane_spacing = 1e-9; }},  // 1e8 lanes
      {"trajectory.speed", [](TrajectorySpec& s) { s.speed = std::nan(""); }},
      {"trajectory.ramp_time", [](TrajectorySpec& s) { s.ramp_time = 6.5; }},  // > length / speed
      {"trajectory.ramp_time", [](TrajectorySpec& s) { s.ramp_time = -1.0; }},
  };
  for (const Case& c : cases) {
    TrajectorySpec s = raster3(0.0);
    c.edit(s);
    try {
      Trajectory tr(s, 3);
      ADD_FAILURE() << c.key << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fuzzyforce
