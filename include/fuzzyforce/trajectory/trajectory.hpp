#pragma once
/// \file trajectory.hpp
/// Planned end-effector motion r_d(t) with exact first and second derivatives, in a task space
/// of 2 or 3 axes, optionally projected onto the surface.
///
///  - circle (paper eq. 21-22): x_d = c_x - R sin(w t + phase), y_d = c_y + R cos(w t + phase)
///    in the first two axes (further axes hold the centre). With a plane normal n (3-D):
///    @f[ x_d = c + R\,(-\sin\theta\, e_1 + \cos\theta\, e_2), \quad \theta = w t + phase @f]
///    where (e1, e2, n) is right-handed and e1, e2 are the images of x, y under the shortest
///    rotation taking z onto n (for n = -z, the half turn about y: e1 = -x, e2 = y). For n = z
///    this is the planar formula (bit for bit); w > 0 turns counter-clockwise about n.
///  - line: r_d = start + v t;  hold: r_d = point.
///  - raster: lane k (k = 0 .. N-1, N = floor(width / lane_spacing) + 1) runs from
///    origin + k s v along +u (k even) or back along -u (k odd), `length` long, at `speed` V.
///    Lane k ends in a rounded turn of duration T = (15/8) s / V onto lane k+1:
///    @f[ p = p_{end} + \pm T V f(\tau)\, u + s\, q(\tau)\, v,\quad
///        f = \tau - 2\tau^3 + \tau^4,\ q = 10\tau^3 - 15\tau^4 + 6\tau^5,\ \tau = t'/T @f]
///    which matches the lanes' position, velocity and acceleration at both ends (x_d, v_d, a_d
///    continuous across every join), keeps |v_d| <= V (down to 0.886 V in the turn) and |a_d| <=
///    2.0006 V^2 / s (the centripetal acceleration of a semicircle of diameter s); the turns
///    reach 0.586 s beyond the lane ends (u < 0 or u > length). With ramp_time T_a > 0 the
///    raster starts from rest at the origin and stops at rest at the end of the last lane: the
///    path is followed at the rate ds/dt = g(t / T_a), g = 10 tau^3 - 15 tau^4 + 6 tau^5, over
///    the first and last T_a (C2 at t = 0 and at the end; each ramp covers V T_a / 2 of its lane).
///    With T_a = 0 it starts at speed and v_d drops to 0 at the end.
///  - waypoints: straight segments between the points. quintic: each segment rest to rest over
///    its duration, p = P_i + (P_{i+1} - P_i) q(tau) (C2, v_d = a_d = 0 at every waypoint);
///    trapezoidal: each segment rest to rest in least time within max_velocity and
///    max_acceleration (a triangle when it is too short to reach max_velocity; v_d continuous,
///    a_d steps between -amax, 0 and amax).
///
/// Time: raster and waypoints hold their first point at rest before their start (t < 0, or
/// before times[0]) and their last point at rest after end_time().
///
/// Projection (spec.project): the planned point p(t) is mapped onto the surface's closest point
/// c(p) = p + d(p) n(p) (Surface conventions: d > 0 inside the solid, n outward, grad d = -n,
/// H the Hessian of d at p). With P_J = I - n n^T - d H (the Jacobian of c):
/// @f[ x_d = c(p),\quad v_d = P_J \dot p,\quad
///     a_d = P_J \ddot p + 2 (n^T \dot p) H \dot p + (\dot p^T H \dot p) n - d \dot H \dot p @f]
/// exactly; only dH/dt p_dot (third derivatives of d, which the Surface interface does not give)
/// is approximated, by a central difference of two more queries at p +- delta p_dot / |p_dot|,
/// delta = kHessianStep (1e-6 m): its error is O(delta^2) relative, multiplied by d (it vanishes
/// when the planned point is on the surface, and on a plane; the term is skipped when d = 0 or
/// p_dot = 0). The planned path must stay where the closest point is unique (|d| below the
/// local radius of curvature).
///
/// Threads: evaluate() is const but a projected trajectory queries the surface into a member
/// scratch buffer, so one Trajectory serves one thread (one per simulator; copies are
/// independent). The surface is not owned: it must outlive the Trajectory and its copies.

#include <stdexcept>
#include <vector>

#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/geometry/surface.hpp"
#include "fuzzyforce/trajectory/spec.hpp"

namespace fuzzyforce {

/// Position, velocity and acceleration of the reference at one instant (task_dim each).
struct Reference {
  VectorX x;  ///< r_d, m
  VectorX v;  ///< dr_d/dt, m/s
  VectorX a;  ///< d^2 r_d/dt^2, m/s^2
};

class Trajectory {
 public:
  /// Spatial step of the difference quotient of dH/dt in the projection's a_d, m.
  static constexpr double kHessianStep = 1e-6;
  /// raster: the most lanes a raster may have.
  static constexpr double kMaxLanes = 1e6;
  /// raster: u and v count as parallel when the sine of their angle is below this.
  static constexpr double kParallelSine = 1e-6;
  /// raster: the number of lanes, floor(width / lane_spacing) + 1, where a width within 1e-9
  /// (relative) of a multiple of lane_spacing counts as that multiple (may exceed kMaxLanes).
  static double raster_lanes(double width, double lane_spacing) noexcept;

  /// \param[in] spec the planned path (validated here: sizes, signs, limits).
  /// \param[in] dim the task dimension (2 or 3).
  /// \param[in] surface the surface a projected trajectory (spec.project) lands on, of dimension
  /// dim; not owned. Ignored (may be nullptr) when spec.project is false.
  /// Throws std::invalid_argument naming the key (trajectory.<key>) when a point or direction of
  /// `spec` has another size than dim, a value is out of its range, or the surface is missing or
  /// of another dimension.
  Trajectory(const TrajectorySpec& spec, int dim, const Surface* surface = nullptr);
  /// Fill `ref` (sized by make_reference(dim())) at time t (s). noexcept, no heap.
  void evaluate(double t, Reference& ref) const noexcept;
  const TrajectorySpec& spec() const noexcept { return spec_; }
  int dim() const noexcept { return dim_; }
  /// When the planned motion ends (s): the raster's stop or the last waypoint's arrival, after
  /// which the reference holds at rest; +inf for circle and line, 0 for hold.
  double end_time() const noexcept { return end_time_; }
  /// Whether evaluate() projects onto the surface.
  bool projected() const noexcept { return surface_ != nullptr; }

 private:
  /// one waypoint segment: from + unit direction * s(t - t0), s from the time law
  struct Segment {
    double t0 = 0.0;        ///< start time, s
    double duration = 0.0;  ///< s
    double distance = 0.0;  ///< |P_{i+1} - P_i|, m
    double t_acc = 0.0;     ///< trapezoidal: acceleration phase, s
    double v_peak = 0.0;    ///< trapezoidal: cruise speed, m/s
    VectorX from, delta;    ///< P_i and P_{i+1} - P_i, m
  };

  /// construction of the raster's lanes and turns, and of the waypoints' segments
  void plan_raster(const TrajectorySpec& spec, int dim);
  void plan_waypoints(const TrajectorySpec& spec, int dim);
  void planned(double t, Reference& ref) const noexcept;
  void circle(double t, Reference& ref) const noexcept;
  /// the raster at its own time sigma (at full speed from sigma = 0): x, dx/dsigma, d2x/dsigma2
  void raster_nominal(double sigma, Reference& ref) const noexcept;
  void raster(double t, Reference& ref) const noexcept;
  void waypoints(double t, Reference& ref) const noexcept;
  void project(Reference& ref) const noexcept;

  TrajectorySpec spec_;
  int dim_;
  double end_time_ = 0.0;
  const Surface* surface_ = nullptr;
  // circle, line, hold
  VectorX center_, e1_, e2_, start_, velocity_, point_;
  bool planar_circle_ = true;
  // raster: unit u, v; N lanes of lane_time_, turns of turn_time_, nominal end sigma_end_
  VectorX origin_, u_, v_;
  int lanes_ = 0;
  double lane_time_ = 0.0, turn_time_ = 0.0, sigma_end_ = 0.0;
  // waypoints: segments in time order, their start times (for the search)
  std::vector<Segment> segments_;
  std::vector<double> starts_;
  VectorX first_, last_;
  // projection scratch: the queries at p and at p +- delta (one Trajectory per thread)
  mutable SurfaceQuery sq_, sq_plus_, sq_minus_;
};

/// A Reference sized for a task of dimension `dim` (2: planar).
Reference make_reference(int dim = 2);

}  // namespace fuzzyforce
