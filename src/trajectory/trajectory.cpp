#include "fuzzyforce/trajectory/trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace fuzzyforce {

namespace {

// width / lane_spacing within this (relative) of an integer counts as that integer
constexpr double kLaneTolerance = 1e-9;
// the turn between lanes takes (15/8) lane_spacing / speed: |v_d| <= speed throughout
constexpr double kTurnTimeFactor = 15.0 / 8.0;

[[noreturn]] void invalid(std::string_view key, std::string_view what) {
  throw std::invalid_argument(fmt::format("trajectory.{}: {}", key, what));
}

VectorX task_vector(const std::vector<double>& v, int dim, const char* key) {
  if (static_cast<int>(v.size()) != dim) {
    invalid(key, fmt::format("expected {} values (one per task axis), got {}", dim, v.size()));
  }
  VectorX out(dim);
  for (int i = 0; i < dim; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

VectorX unit_vector(const std::vector<double>& v, int dim, const char* key) {
  VectorX out = task_vector(v, dim, key);
  const double norm = out.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) invalid(key, "expected a nonzero finite direction");
  return out / norm;
}

void require_positive(double value, const char* key, const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    invalid(key, fmt::format("expected a finite number > 0 ({}), got {}", unit, value));
  }
}

/// rest-to-rest quintic q(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its derivatives in tau:
/// q(0) = 0, q(1) = 1, q' = q'' = 0 at both ends
struct Poly {
  double p, dp, ddp;
};

Poly quintic(double tau) {
  const double t2 = tau * tau, r = 1.0 - tau;
  return {t2 * tau * (10.0 + tau * (-15.0 + 6.0 * tau)), 30.0 * t2 * r * r,
          60.0 * tau * r * (1.0 - 2.0 * tau)};
}

/// the turn's u profile f(tau) = tau - 2 tau^3 + tau^4: f(0) = f(1) = 0, f'(0) = 1, f'(1) = -1,
/// f''(0) = f''(1) = 0 (it leaves a lane at unit speed and enters the next one reversed)
Poly turn_profile(double tau) {
  const double t2 = tau * tau;
  return {tau + t2 * tau * (tau - 2.0), 1.0 + t2 * (4.0 * tau - 6.0), -12.0 * tau * (1.0 - tau)};
}

/// the ramp's integral G(tau) = 2.5 tau^4 - 3 tau^5 + tau^6 of q: G(1) = 1/2
double ramp_integral(double tau) {
  const double t2 = tau * tau;
  return t2 * t2 * (2.5 + tau * (tau - 3.0));
}

/// e1, e2 of the circle's plane: the images of x and y under the shortest rotation taking z
/// onto the unit normal n, so (e1, e2, n) is right-handed; for n = z exactly x and y. Below
/// the equator the rotation's terms n_i n_j / (1 + n_z) are written (1 - n_z) c_i c_j with the
/// unit horizontal direction c (no cancellation near n = -z; at n = -z, c = x).
void plane_basis(const VectorX& n, VectorX& e1, VectorX& e2) {
  double A = 0.0, B = 0.0, C = 0.0;
  if (n[2] >= 0.0) {
    const double k = 1.0 / (1.0 + n[2]);
    A = k * n[0] * n[0];
    B = k * n[0] * n[1];
    C = k * n[1] * n[1];
  } else {
    const double rho = std::hypot(n[0], n[1]);
    const double cx = rho > 0.0 ? n[0] / rho : 1.0, cy = rho > 0.0 ? n[1] / rho : 0.0;
    const double w = 1.0 - n[2];
    A = w * cx * cx;
    B = w * cx * cy;
    C = w * cy * cy;
  }
  e1.resize(3);
  e2.resize(3);
  e1 << 1.0 - A, -B, -n[0];
  e2 << -B, 1.0 - C, -n[1];
}

}  // namespace

Reference make_reference(int dim) {
  Reference r;
  r.x = VectorX::Zero(dim);
  r.v = VectorX::Zero(dim);
  r.a = VectorX::Zero(dim);
  return r;
}

double Trajectory::raster_lanes(double width, double lane_spacing) noexcept {
  return std::floor(width / lane_spacing * (1.0 + kLaneTolerance)) + 1.0;
}

Trajectory::Trajectory(const TrajectorySpec& spec, int dim, const Surface* surface)
    : spec_(spec), dim_(dim) {
  if (dim < 2 || dim > kMaxSpace) {
    throw std::invalid_argument("trajectory: expected a task of 2 to " + std::to_string(kMaxSpace) +
                                " axes, got " + std::to_string(dim));
  }
  switch (spec.type) {
    case TrajectoryType::kCircle:
      center_ = task_vector(spec.center, dim, "center");
      planar_circle_ = spec.normal.empty();
      if (!planar_circle_) {
        if (dim != 3) {
          invalid("normal", fmt::format("expected no normal in a task of {} axes (a planar "
                                        "circle lies in the task's plane)",
                                        dim));
        }
        plane_basis(unit_vector(spec.normal, dim, "normal"), e1_, e2_);
      }
      end_time_ = std::numeric_limits<double>::infinity();
      break;
    case TrajectoryType::kLine:
      start_ = task_vector(spec.start, dim, "start");
      velocity_ = task_vector(spec.velocity, dim, "velocity");
      end_time_ = std::numeric_limits<double>::infinity();
      break;
    case TrajectoryType::kHold:
      point_ = task_vector(spec.point, dim, "point");
      break;
    case TrajectoryType::kRaster:
      plan_raster(spec, dim);
      break;
    case TrajectoryType::kWaypoints:
      plan_waypoints(spec, dim);
      break;
  }
  if (spec.project) {
    if (surface == nullptr) {
      invalid("project", "true needs the surface the reference is projected onto (none given)");
    }
    if (surface->dim() != dim) {
      invalid("project", fmt::format("expected a surface of {} axes like the task, got the {}-D "
                                     "surface {}",
                                     dim, surface->dim(), surface->type_name()));
    }
    surface_ = surface;
    sq_ = make_surface_query(dim);
    sq_plus_ = make_surface_query(dim);
    sq_minus_ = make_surface_query(dim);
  }
}

void Trajectory::plan_raster(const TrajectorySpec& spec, int dim) {
  origin_ = task_vector(spec.origin, dim, "origin");
  u_ = unit_vector(spec.u, dim, "u");
  // v keeps its side of u, made perpendicular to it
  const VectorX v = unit_vector(spec.v, dim, "v");
  const VectorX v_perp = v - v.dot(u_) * u_;
  if (!(v_perp.norm() >= kParallelSine)) invalid("v", "expected a direction not parallel to u");
  v_ = v_perp.normalized();
  require_positive(spec.length, "length", "m");
  require_positive(spec.lane_spacing, "lane_spacing", "m");
  require_positive(spec.speed, "speed", "m/s");
  if (!(spec.width >= 0.0) || !std::isfinite(spec.width)) {
    invalid("width", fmt::format("expected a finite number >= 0 (m), got {}", spec.width));
  }
  const double lanes = raster_lanes(spec.width, spec.lane_spacing);
  if (!(lanes <= kMaxLanes)) {
    invalid("lane_spacing",
            fmt::format("expected at most {} lanes over the width, got {}", kMaxLanes, lanes));
  }
  lanes_ = static_cast<int>(lanes);
  lane_time_ = spec.length / spec.speed;
  turn_time_ = kTurnTimeFactor * spec.lane_spacing / spec.speed;
  sigma_end_ = lanes_ * lane_time_ + (lanes_ - 1) * turn_time_;
  if (!(spec.ramp_time >= 0.0) || !(spec.ramp_time <= lane_time_)) {
    invalid("ramp_time", fmt::format("expected a number in [0, length / speed] = [0, {}] (s), "
                                     "got {}",
                                     lane_time_, spec.ramp_time));
  }
  end_time_ = sigma_end_ + spec.ramp_time;
}

void Trajectory::plan_waypoints(const TrajectorySpec& spec, int dim) {
  const std::size_t n = spec.points.size();
  if (n < 2) invalid("points", fmt::format("expected at least 2 points, got {}", n));
  std::vector<VectorX> p;
  for (std::size_t i = 0; i < n; ++i) {
    p.push_back(task_vector(spec.points[i], dim, fmt::format("points[{}]", i).c_str()));
  }
  first_ = p.front();
  last_ = p.back();
  // the start time of each point (quintic: given; trapezoidal: from the limits)
  std::vector<double> t(n, 0.0);
  if (spec.time_law == TimeLaw::kQuintic) {
    if (spec.durations.empty() == spec.times.empty()) {
      invalid("durations",
              "expected either durations (one per segment) or times (one per "
              "point) with time_law quintic");
    }
    if (!spec.durations.empty()) {
      if (spec.durations.size() != n - 1) {
        invalid("durations", fmt::format("expected {} values (one per segment), got {}", n - 1,
                                         spec.durations.size()));
      }
      for (std::size_t i = 0; i + 1 < n; ++i) {
        require_positive(spec.durations[i], "durations", "s");
        t[i + 1] = t[i] + spec.durations[i];
      }
    } else {
      if (spec.times.size() != n) {
        invalid("times",
                fmt::format("expected {} values (one per point), got {}", n, spec.times.size()));
      }
      t = spec.times;
      if (!(t[0] >= 0.0) || !std::isfinite(t[0])) {
        invalid("times", fmt::format("expected times[0] >= 0 (s), got {}", t[0]));
      }
      for (std::size_t i = 0; i + 1 < n; ++i) {
        if (!(t[i + 1] > t[i]) || !std::isfinite(t[i + 1])) {
          invalid("times", fmt::format("expected increasing times, got times[{}] = {} after {}",
                                       i + 1, t[i + 1], t[i]));
        }
      }
    }
  } else {
    if (!spec.durations.empty() || !spec.times.empty()) {
      invalid(spec.durations.empty() ? "times" : "durations",
              "expected no durations or times with time_law trapezoidal (its segments take "
              "the least time within max_velocity and max_acceleration)");
    }
    require_positive(spec.max_velocity, "max_velocity", "m/s");
    require_positive(spec.max_acceleration, "max_acceleration", "m/s^2");
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Segment s;
    s.from = p[i];
    s.delta = p[i + 1] - p[i];
    s.distance = s.delta.norm();
    s.t0 = t[i];
    if (spec.time_law == TimeLaw::kQuintic) {
      s.duration = t[i + 1] - t[i];
    } else {
      // accelerate to v_peak (max_velocity, or less when the segment is too short), cruise,
      // brake: D = a t_acc^2 + v_peak t_cruise
      const double a = spec.max_acceleration;
      s.t_acc = std::min(spec.max_velocity / a, std::sqrt(s.distance / a));
      s.v_peak = a * s.t_acc;
      const double cruise =
          s.v_peak > 0.0 ? std::max(0.0, (s.distance - a * s.t_acc * s.t_acc) / s.v_peak) : 0.0;
      s.duration = 2.0 * s.t_acc + cruise;
      t[i + 1] = t[i] + s.duration;
    }
    starts_.push_back(s.t0);
    segments_.push_back(s);
  }
  end_time_ = segments_.back().t0 + segments_.back().duration;
}

void Trajectory::evaluate(double t, Reference& ref) const noexcept {
  planned(t, ref);
  if (surface_ != nullptr) project(ref);
}

void Trajectory::planned(double t, Reference& ref) const noexcept {
  switch (spec_.type) {
    case TrajectoryType::kCircle:
      circle(t, ref);
      break;
    case TrajectoryType::kLine:
      ref.x = start_ + velocity_ * t;
      ref.v = velocity_;
      ref.a.setZero();
      break;
    case TrajectoryType::kHold:
      ref.x = point_;
      ref.v.setZero();
      ref.a.setZero();
      break;
    case TrajectoryType::kRaster:
      raster(t, ref);
      break;
    case TrajectoryType::kWaypoints:
      waypoints(t, ref);
      break;
  }
}

void Trajectory::circle(double t, Reference& ref) const noexcept {
  const double R = spec_.radius, w = spec_.angular_velocity;
  const double th = w * t + spec_.phase;
  const double s = std::sin(th), c = std::cos(th);
  if (planar_circle_) {
    // eq. 21-22 in the first two axes, at rest at the centre in the others
    ref.x[0] = center_[0] - R * s;
    ref.x[1] = center_[1] + R * c;
    ref.v[0] = -R * w * c;
    ref.v[1] = -R * w * s;
    ref.a[0] = R * w * w * s;
    ref.a[1] = -R * w * w * c;
    for (int i = 2; i < dim_; ++i) {
      ref.x[i] = center_[i];
      ref.v[i] = ref.a[i] = 0.0;
    }
    return;
  }
  // the same in the plane (e1, e2): for n = z the products below are those above
  const double Rw = R * w, Rww = Rw * w;
  for (int i = 0; i < 3; ++i) {
    ref.x[i] = center_[i] + R * (-s * e1_[i] + c * e2_[i]);
    ref.v[i] = Rw * (-c * e1_[i] - s * e2_[i]);
    ref.a[i] = Rww * (s * e1_[i] - c * e2_[i]);
  }
}

void Trajectory::raster_nominal(double sigma, Reference& ref) const noexcept {
  const double L = spec_.length, s = spec_.lane_spacing, V = spec_.speed;
  const double period = lane_time_ + turn_time_;
  sigma = std::clamp(sigma, 0.0, sigma_end_);
  int k = static_cast<int>(std::floor(sigma / period));
  k = std::clamp(k, 0, lanes_ - 1);
  double r = sigma - k * period;
  const double dir = k % 2 == 0 ? 1.0 : -1.0;
  if (r <= lane_time_ || k == lanes_ - 1) {
    // lane k: along +u from u = 0 (k even) or along -u from u = length (k odd)
    r = std::min(r, lane_time_);
    const double along = k % 2 == 0 ? V * r : L - V * r;
    ref.x = origin_ + along * u_ + (k * s) * v_;
    ref.v = (dir * V) * u_;
    ref.a.setZero();
    return;
  }
  // turn k onto lane k + 1, beyond u = length (k even) or before u = 0 (k odd)
  const double T = turn_time_, tau = (r - lane_time_) / T;
  const Poly f = turn_profile(tau), q = quintic(tau);
  const double end = k % 2 == 0 ? L : 0.0;
  ref.x = origin_ + (end + dir * T * V * f.p) * u_ + (k * s + s * q.p) * v_;
  ref.v = (dir * V * f.dp) * u_ + (s / T * q.dp) * v_;
  ref.a = (dir * V / T * f.ddp) * u_ + (s / (T * T) * q.ddp) * v_;
}

void Trajectory::raster(double t, Reference& ref) const noexcept {
  // the raster's own time sigma(t): at rest before 0 and after the end, ramps of ramp_time at
  // both ends (dsigma/dt = q(t / T_a), sigma = T_a G(t / T_a)), full speed between
  const double Ta = spec_.ramp_time;
  double sigma = 0.0, rate = 0.0, rate_dot = 0.0;
  if (t < 0.0) {
    sigma = 0.0;
  } else if (t >= end_time_) {
    sigma = sigma_end_;
  } else if (t < Ta) {
    const double tau = t / Ta;
    sigma = Ta * ramp_integral(tau);
    const Poly g = quintic(tau);
    rate = g.p;
    rate_dot = g.dp / Ta;
  } else if (t > end_time_ - Ta) {
    const double tau = (end_time_ - t) / Ta;
    sigma = sigma_end_ - Ta * ramp_integral(tau);
    const Poly g = quintic(tau);
    rate = g.p;
    rate_dot = -g.dp / Ta;
  } else {
    sigma = t - 0.5 * Ta;
    rate = 1.0;
  }
  raster_nominal(sigma, ref);
  // chain rule: v = x' sigma_dot, a = x'' sigma_dot^2 + x' sigma_ddot
  ref.a = ref.a * (rate * rate) + ref.v * rate_dot;
  ref.v *= rate;
}

void Trajectory::waypoints(double t, Reference& ref) const noexcept {
  if (!(t >= starts_.front()) || t >= end_time_) {
    ref.x = t >= end_time_ ? last_ : first_;
    ref.v.setZero();
    ref.a.setZero();
    return;
  }
  // the last segment that starts at or before t (a zero-length one is never chosen)
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
  const Segment& seg = segments_[static_cast<std::size_t>(it - starts_.begin()) - 1];
  const double tau = t - seg.t0;
  if (spec_.time_law == TimeLaw::kQuintic) {
    const double T = seg.duration;
    const Poly q = quintic(tau / T);
    ref.x = seg.from + q.p * seg.delta;
    ref.v = (q.dp / T) * seg.delta;
    ref.a = (q.ddp / (T * T)) * seg.delta;
    return;
  }
  // trapezoidal: s(tau) along the segment, D = seg.distance > 0 here (duration > 0)
  const double a = spec_.max_acceleration, ta = seg.t_acc, vp = seg.v_peak;
  double s = 0.0, sd = 0.0, sdd = 0.0;
  if (tau < ta) {
    s = 0.5 * a * tau * tau;
    sd = a * tau;
    sdd = a;
  } else if (tau < seg.duration - ta) {
    s = 0.5 * a * ta * ta + vp * (tau - ta);
    sd = vp;
  } else {
    const double r = seg.duration - tau;
    s = seg.distance - 0.5 * a * r * r;
    sd = a * r;
    sdd = -a;
  }
  const double D = seg.distance;
  ref.x = seg.from + (s / D) * seg.delta;
  ref.v = (sd / D) * seg.delta;
  ref.a = (sdd / D) * seg.delta;
}

void Trajectory::project(Reference& ref) const noexcept {
  // the planned p, p_dot, p_ddot; c(p) = p + d n with Jacobian P_J = I - n n^T - d H
  const VectorX p = ref.x, pd = ref.v, pdd = ref.a;
  surface_->query(p, sq_);
  const double d = sq_.distance;
  const VectorX& n = sq_.normal;
  const MatrixX& H = sq_.hessian;
  MatrixX PJ = -d * H - n * n.transpose();
  PJ.diagonal().array() += 1.0;
  const VectorX Hpd = H * pd;
  ref.x = sq_.closest;
  ref.v = PJ * pd;
  ref.a = PJ * pdd + (2.0 * n.dot(pd)) * Hpd + pd.dot(Hpd) * n;
  // - d dH/dt p_dot, dH/dt = dH/dp [p_dot] by a central difference along p_dot
  const double speed = pd.norm();
  if (d != 0.0 && speed > 0.0) {
    const double h = kHessianStep / speed;
    const VectorX plus = p + h * pd, minus = p - h * pd;
    surface_->query(plus, sq_plus_);
    surface_->query(minus, sq_minus_);
    ref.a -= (d / (2.0 * h)) * ((sq_plus_.hessian - sq_minus_.hessian) * pd);
  }
}

}  // namespace fuzzyforce
