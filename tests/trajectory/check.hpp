#pragma once
// shared checks of the trajectory tests: the reference at t, and its derivatives against
// central differences of the position and of the velocity

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fuzzyforce/trajectory/trajectory.hpp"

namespace fuzzyforce::testing {

inline Reference at(const Trajectory& tr, double t) {
  Reference r = make_reference(tr.dim());
  tr.evaluate(t, r);
  return r;
}

/// v_d against (x(t+h) - x(t-h)) / 2h and a_d against (v(t+h) - v(t-h)) / 2h at each t, within
/// tol_v and tol_a (absolute, per axis); returns the worst errors seen
struct FdErrors {
  double v = 0.0, a = 0.0;
};

inline FdErrors expect_fd(const Trajectory& tr, const std::vector<double>& times, double h,
                          double tol_v, double tol_a) {
  FdErrors worst;
  for (double t : times) {
    SCOPED_TRACE(::testing::Message() << "t " << t);
    const Reference r = at(tr, t), p = at(tr, t + h), m = at(tr, t - h);
    for (int i = 0; i < tr.dim(); ++i) {
      const double ev = std::abs(r.v[i] - (p.x[i] - m.x[i]) / (2.0 * h));
      const double ea = std::abs(r.a[i] - (p.v[i] - m.v[i]) / (2.0 * h));
      EXPECT_LE(ev, tol_v) << "v axis " << i << ": " << r.v[i];
      EXPECT_LE(ea, tol_a) << "a axis " << i << ": " << r.a[i];
      worst.v = std::max(worst.v, ev);
      worst.a = std::max(worst.a, ea);
    }
  }
  return worst;
}

/// n evenly spaced instants in [t0, t1]
inline std::vector<double> instants(double t0, double t1, int n) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(t0 + (t1 - t0) * (i + 0.5) / n);
  return out;
}

/// x, v and a just before and after t differ by at most tol (eps apart)
inline void expect_continuous(const Trajectory& tr, double t, double eps, double tol_x,
                              double tol_v, double tol_a) {
  SCOPED_TRACE(::testing::Message() << "join at t " << t);
  const Reference before = at(tr, t - eps), after = at(tr, t + eps);
  EXPECT_LE((before.x - after.x).norm(), tol_x);
  EXPECT_LE((before.v - after.v).norm(), tol_v);
  EXPECT_LE((before.a - after.a).norm(), tol_a);
}

/// the raster's documented schedule: lanes of length / speed, turns of (15/8) spacing / speed,
/// shifted by half the ramp time after the start-up ramp
struct RasterSchedule {
  int lanes = 0;
  double lane = 0.0, turn = 0.0, shift = 0.0, end = 0.0;
  double lane_start(int k) const { return shift + k * (lane + turn); }
  double lane_end(int k) const { return lane_start(k) + lane; }
  /// the lane/turn joins, where the jerk steps
  std::vector<double> joins() const {
    std::vector<double> out;
    for (int k = 0; k + 1 < lanes; ++k) {
      out.push_back(lane_end(k));
      out.push_back(lane_start(k + 1));
    }
    return out;
  }
};

inline RasterSchedule raster_schedule(const TrajectorySpec& s) {
  RasterSchedule out;
  out.lanes = static_cast<int>(std::floor(s.width / s.lane_spacing + 1e-9)) + 1;
  out.lane = s.length / s.speed;
  out.turn = 15.0 / 8.0 * s.lane_spacing / s.speed;
  out.shift = 0.5 * s.ramp_time;
  out.end = out.lanes * out.lane + (out.lanes - 1) * out.turn + s.ramp_time;
  return out;
}

/// the instants of `times` no difference quotient of step h around which straddles a switch
inline std::vector<double> away_from(const std::vector<double>& times,
                                     const std::vector<double>& switches, double h) {
  std::vector<double> out;
  for (double t : times) {
    bool near = false;
    for (double s : switches) near = near || std::abs(t - s) < 2 * h;
    if (!near) out.push_back(t);
  }
  return out;
}

}  // namespace fuzzyforce::testing
