/// \file surface.cpp
/// Circle, line and ellipse constraint surfaces (see surface.hpp for the sign conventions).
///
/// Degenerate points (all deterministic, all finite):
///  - circle centre: every point of the circle is closest; the query returns the one in the +x
///    direction, closest = c + R (1, 0);
///  - ellipse medial segment (the part of the major axis strictly inside the centres of curvature
///    of the two vertices, |u| < (a^2 - b^2) / a in the major-axis frame): the two closest points
///    are mirror images; the query returns the one on the +minor-axis side of the major-axis frame
///    (the frame whose x axis is the major axis at angle `angle`, or `angle` + pi/2 when b > a).
///    The ellipse centre is on that segment, so it gets the +minor-axis vertex; a circular ellipse
///    (a == b) gets the +major-axis point at its centre;
///  - Hessian at a centre of curvature (1 - kappa d -> 0: the circle centre, the ends of the
///    ellipse medial segment): the factor 1 - kappa d is clamped to kMinFocalFactor, so |H| is at
///    most |kappa| / kMinFocalFactor instead of infinite.

#include "fuzzyforce/geometry/surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string_view>

namespace fuzzyforce {
namespace {

/// Floor on 1 - kappa d in the Hessian: the Hessian of a point at 1e-6 of the radius of curvature
/// from the centre of curvature.
constexpr double kMinFocalFactor = 1e-6;
/// Iteration cap of the ellipse root solve: the safeguarded Newton takes 1 to 3 iterations on
/// average and at most 17 in millions of stress queries (plain bisection would need up to 1100).
constexpr int kMaxEllipseIterations = 64;
/// Largest accepted ratio of the ellipse semi-axes; beyond it the ellipse is a segment and
/// (a / b)^2 heads for overflow.
constexpr double kMaxAspectRatio = 1e12;

// ---- argument checks ---------------------------------------------------------------------------

void require_finite(std::string_view where, std::string_view what, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(fmt::format(
        "{}: {} must be finite (expected a finite number, got {})", where, what, value));
  }
}

void require_finite(std::string_view where, std::string_view what, const Eigen::Vector2d& v) {
  if (!v.allFinite()) {
    throw std::invalid_argument(
        fmt::format("{}: {} must be finite (expected finite components, got ({}, {}))", where, what,
                    v.x(), v.y()));
  }
}

void require_positive(std::string_view where, std::string_view what, double value) {
  require_finite(where, what, value);
  if (!(value > 0.0)) {
    throw std::invalid_argument(
        fmt::format("{}: {} must be > 0 (expected a positive number, got {})", where, what, value));
  }
}

void require_solid(std::string_view where, Solid solid) {
  if (solid != Solid::kInside && solid != Solid::kOutside) {
    throw std::invalid_argument(
        fmt::format("{}: solid must be Solid::kInside or Solid::kOutside (got enum value {})",
                    where, static_cast<int>(solid)));
  }
}

// ---- shared helpers ----------------------------------------------------------------------------

/// Fills the fields every surface computes the same way from the outward normal and curvature:
/// the tangent basis = one column, the normal rotated by +90 degrees, H = -kappa / (1 - kappa d) t t^T with the factor
/// clamped (`focal` is 1 - kappa d, possibly computed more accurately by the caller).
void fill_frame(double nx, double ny, double kappa, double focal, SurfaceQuery& out) noexcept {
  out.normal.resize(2);
  out.normal << nx, ny;
  out.tangents.resize(2, 1);
  out.tangents << -ny, nx;
  out.curvature = kappa;
  const double scale = -kappa / std::max(focal, kMinFocalFactor);
  out.hessian.resize(2, 2);
  out.hessian(0, 0) = scale * ny * ny;
  out.hessian(0, 1) = -scale * nx * ny;
  out.hessian(1, 0) = -scale * nx * ny;
  out.hessian(1, 1) = scale * nx * nx;
}

/// Wrong-sized point (a precondition violation): report NaN everywhere so a caller's finiteness
/// check catches it, instead of reading past the vector.
void fill_invalid(SurfaceQuery& out) noexcept {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  out.distance = kNan;
  out.closest.setConstant(2, kNan);
  out.normal.setConstant(2, kNan);
  out.tangents.setConstant(2, 1, kNan);
  out.curvature = kNan;
  out.hessian.setConstant(2, 2, kNan);
}

}  // namespace

SurfaceQuery make_surface_query(int dim) {
  SurfaceQuery q;
  q.closest = VectorX::Zero(dim);
  q.normal = VectorX::Zero(dim);
  q.tangents = MatrixXT::Zero(dim, dim - 1);
  q.hessian = MatrixX::Zero(dim, dim);
  q.smooth_normal = VectorX::Zero(dim);
  return q;
}

namespace {

// ---- circle ------------------------------------------------------------------------------------

/// Circle of centre c and radius R; d = R - |p - c| for a solid disc.
class Circle final : public Surface {
 public:
  Circle(const Eigen::Vector2d& center, double radius, Solid solid)
      : center_(center), radius_(radius), side_(solid == Solid::kInside ? 1.0 : -1.0) {}

  int dim() const noexcept override { return 2; }
  const char* type_name() const noexcept override { return "circle"; }

  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    if (p.size() != 2) {
      fill_invalid(out);
      return;
    }
    const double dx = p(0) - center_.x();
    const double dy = p(1) - center_.y();
    const double r = std::hypot(dx, dy);
    // radial unit vector; at the centre it is undefined, pick +x (documented above)
    double ex = 1.0;
    double ey = 0.0;
    if (r > 0.0) {
      ex = dx / r;
      ey = dy / r;
    }
    out.distance = side_ * (radius_ - r);
    out.closest.resize(2);
    out.closest << center_.x() + radius_ * ex, center_.y() + radius_ * ey;
    // 1 - kappa d = r / R on both sides; computed directly it has no cancellation near the centre
    fill_frame(side_ * ex, side_ * ey, side_ / radius_, r / radius_, out);
  }

 private:
  Eigen::Vector2d center_;
  double radius_;
  double side_;  // +1 for a solid disc, -1 for a hole
};

// ---- line --------------------------------------------------------------------------------------

/// Straight line through `point` with unit outward normal n; d = -n^T (p - point).
class Line final : public Surface {
 public:
  Line(const Eigen::Vector2d& point, const Eigen::Vector2d& unit_normal)
      : point_(point), normal_(unit_normal) {}

  int dim() const noexcept override { return 2; }
  const char* type_name() const noexcept override { return "line"; }

  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    if (p.size() != 2) {
      fill_invalid(out);
      return;
    }
    const double d = -(normal_.x() * (p(0) - point_.x()) + normal_.y() * (p(1) - point_.y()));
    out.distance = d;
    // p = closest - d n
    out.closest.resize(2);
    out.closest << p(0) + d * normal_.x(), p(1) + d * normal_.y();
    fill_frame(normal_.x(), normal_.y(), 0.0, 1.0, out);
  }

 private:
  Eigen::Vector2d point_;
  Eigen::Vector2d normal_;  // outward unit normal, already flipped for Solid::kOutside
};

// ---- ellipse -----------------------------------------------------------------------------------

/// Closest point of the first-quadrant point (y0, y1) >= 0 on x0^2/e0^2 + x1^2/e1^2 = 1 with
/// e0 >= e1 > 0 (Eberly, "Distance from a point to an ellipse, an ellipsoid, or a
/// hyperellipsoid"). The closest point is x_i = y_i e_i^2 / (t + e_i^2) with t the root of
/// F(t) = sum (e_i y_i / (t + e_i^2))^2 - 1. With u = t / e1^2 + 1 (Eberly's s + 1) this is
/// f(u) = (r0 z0 / (u + r0 - 1))^2 + (z1 / u)^2 - 1, r0 = (e0/e1)^2, z_i = y_i / e_i: convex and
/// decreasing on u > 0, bracketed by [z1, |(r0 z0, z1)|] outside and [z1, 1] inside. Solving in u
/// rather than s keeps full relative precision when the root is near u = 0 (points close to the
/// major axis), where x1 = y1 / u.
class Ellipse final : public Surface {
 public:
  /// (cos, sin) is the unit direction of the major axis.
  Ellipse(const Eigen::Vector2d& center, double e0, double e1, double cos, double sin, Solid solid)
      : center_(center),
        e0_(e0),
        e1_(e1),
        cos_(cos),
        sin_(sin),
        r0_((e0 / e1) * (e0 / e1)),
        r0_minus_1_(((e0 - e1) / e1) * ((e0 + e1) / e1)),
        medial_end_((e0 - e1) * ((e0 + e1) / e0)),
        side_(solid == Solid::kInside ? 1.0 : -1.0) {}

  int dim() const noexcept override { return 2; }
  const char* type_name() const noexcept override { return "ellipse"; }

  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    if (p.size() != 2) {
      fill_invalid(out);
      return;
    }
    // major-axis frame; a point on an axis goes to the + side (the deterministic choice)
    const double dx = p(0) - center_.x();
    const double dy = p(1) - center_.y();
    const double ux = cos_ * dx + sin_ * dy;
    const double uy = -sin_ * dx + cos_ * dy;
    const double sx = ux < 0.0 ? -1.0 : 1.0;
    const double sy = uy < 0.0 ? -1.0 : 1.0;
    const double y0 = std::abs(ux);
    const double y1 = std::abs(uy);

    double x0 = 0.0;
    double x1 = 0.0;
    closest_in_quadrant(y0, y1, x0, x1);

    // outward normal of the disc = normalised implicit gradient (x0 / e0^2, x1 / e1^2); every
    // product below is grouped so tiny or huge semi-axes neither underflow nor overflow
    const double gx = (x0 / e0_) / e0_;
    const double gy = (x1 / e1_) / e1_;
    const double gn = std::hypot(gx, gy);
    const double nx = gx / gn;
    const double ny = gy / gn;
    // signed distance of the disc as n^T (x - y): smooth across the curve, no sign test needed
    const double d_disc = nx * (x0 - y0) + ny * (x1 - y1);
    // kappa = a b / (a^2 sin^2 t + b^2 cos^2 t)^(3/2) = e0 e1 / w^3, w = e0 e1 |grad|
    const double w = std::hypot((x0 / e0_) * e1_, (x1 / e1_) * e0_);
    const double kappa_disc = (e0_ / w) * (e1_ / w) / w;

    const double lnx = sx * nx;
    const double lny = sy * ny;
    const double lcx = sx * x0;
    const double lcy = sy * x1;
    out.distance = side_ * d_disc;
    out.closest.resize(2);
    out.closest << center_.x() + cos_ * lcx - sin_ * lcy, center_.y() + sin_ * lcx + cos_ * lcy;
    // 1 - kappa d is the same for both solids (both signs flip)
    fill_frame(side_ * (cos_ * lnx - sin_ * lny), side_ * (sin_ * lnx + cos_ * lny),
               side_ * kappa_disc, 1.0 - kappa_disc * d_disc, out);
  }

 private:
  void closest_in_quadrant(double y0, double y1, double& x0, double& x1) const noexcept {
    // z1 rather than y1 decides: a denormal y1 can give z1 == 0, which is on the axis
    const double z1 = y1 / e1_;
    if (z1 > 0.0) {
      const double z0 = y0 / e0_;
      const double g = z0 * z0 + z1 * z1 - 1.0;
      if (g == 0.0) {
        x0 = y0;
        x1 = y1;
        return;
      }
      const double n0 = r0_ * z0;
      const double u = root(n0, z1, g);
      // x_i = e_i q_i, the q_i the root solve drove onto the unit circle
      x0 = e0_ * (n0 / (u + r0_minus_1_));
      x1 = e1_ * (z1 / u);
      return;
    }
    // on the major axis: inside the medial segment the closest point leaves the axis
    if (y0 < medial_end_) {
      const double c = y0 / medial_end_;  // x0 / e0
      x0 = e0_ * c;
      x1 = e1_ * std::sqrt(std::max(0.0, 1.0 - c * c));
    } else {
      x0 = e0_;
      x1 = 0.0;
    }
  }

  /// Root u of f(u) = (n0 / (u + r0 - 1))^2 + (z1 / u)^2 - 1 > -1, convex and decreasing on u > 0.
  /// With q0 = n0 / (u + r0 - 1), q1 = z1 / u it is also the root of h(u) = 1 / |(q0, q1)| - 1, a
  /// weighted power mean of exponent -2 of two affine functions of u, hence concave and
  /// increasing. A Newton step lands at or left of the root from anywhere, on f (convex) as on h
  /// (concave), so every evaluation raises the lower bound to the better of the two steps: h is
  /// nearly linear far from the ellipse and near its axes, f near the curve. Evaluations above
  /// the root lower the upper bound. When the bracket still spans more than a factor kWide and
  /// the Newton step did not shrink to half the previous one (Newton crawls near the cusps of
  /// the evolute, where the root can be 1e100 times z1), the bracket's geometric midpoint is
  /// evaluated instead (bisection in log space). Every start candidate is at
  /// least z1 and n0 - (r0 - 1), so each |q_i| <= 1 and nothing overflows. Stops when f (the
  /// implicit residual of the closest point) is zero to rounding, the bracket is a few ulps wide
  /// or the step no longer moves u.
  double root(double n0, double z1, double g) const noexcept {
    constexpr double kWide = 4.0;
    constexpr double kPinned = 8.0 * std::numeric_limits<double>::epsilon();
    constexpr double kResidual = 2.0 * std::numeric_limits<double>::epsilon();
    double lo = std::max(z1, n0 - r0_minus_1_);
    double hi = g < 0.0 ? 1.0 : std::hypot(n0, z1);
    bool hi_evaluated = false;
    double u = lo;
    double last_step = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kMaxEllipseIterations; ++i) {
      const double a = u + r0_minus_1_;
      const double q0 = n0 / a;
      const double q1 = z1 / u;
      const double m = std::hypot(q0, q1);  // sqrt(f + 1)
      if (m > 1.0) {
        lo = std::max(lo, u);
      } else if (m < 1.0) {
        hi = std::min(hi, u);
        hi_evaluated = true;
      } else {
        return u;
      }
      // f' = -2 (q0^2 / a + q1^2 / u); h' = (q0^2 / a + q1^2 / u) / m^3, written with q_i / m <= 1
      const double f = (m - 1.0) * (m + 1.0);
      // f is the implicit residual of the closest point: zero to its own rounding error is done
      if (std::abs(f) <= kResidual) return u;
      const double df = -2.0 * (q0 * q0 / a + q1 * q1 / u);
      const double w0 = q0 / m;
      const double w1 = q1 / m;
      const double dh = (w0 * w0 / a + w1 * w1 / u) / m;
      const double newton = std::max(u - f / df, u - (1.0 / m - 1.0) / dh);
      // a lower bound in exact arithmetic; backed off by a few ulps of the step's rounding error
      const double bound = newton - kPinned * std::max(u, newton);
      if (bound > lo && bound < hi) lo = bound;
      if (!(lo < hi) || hi - lo <= kPinned * hi) return std::clamp(newton, lo, hi);
      double next = newton;
      if (newton >= hi && !hi_evaluated) {
        next = hi;  // the root can sit on the initial bound itself (it does for a circle)
      } else if (hi > kWide * lo && std::abs(newton - u) > 0.5 * last_step) {
        next = std::sqrt(lo) * std::sqrt(hi);  // newton is crawling: split in log space
      } else if (!(newton >= lo && newton < hi)) {
        next = lo + 0.5 * (hi - lo);
      }
      if (next == u) return u;
      last_step = std::abs(next - u);
      u = next;
    }
    return u;
  }

  Eigen::Vector2d center_;
  double e0_;  // semi-major axis
  double e1_;  // semi-minor axis
  double cos_;
  double sin_;  // direction of the major axis
  double r0_;
  double r0_minus_1_;  // (e0^2 - e1^2) / e1^2 without cancellation
  double medial_end_;  // (e0^2 - e1^2) / e0: centre of curvature of the major vertex
  double side_;        // +1 for a solid ellipse, -1 for a hole
};

}  // namespace

std::unique_ptr<Surface> make_circle(const Eigen::Vector2d& center, double radius, Solid solid) {
  constexpr std::string_view kWhere = "make_circle";
  require_finite(kWhere, "center", center);
  require_positive(kWhere, "radius", radius);
  require_solid(kWhere, solid);
  return std::make_unique<Circle>(center, radius, solid);
}

std::unique_ptr<Surface> make_line(const Eigen::Vector2d& point, const Eigen::Vector2d& normal,
                                   Solid solid) {
  constexpr std::string_view kWhere = "make_line";
  require_finite(kWhere, "point", point);
  require_finite(kWhere, "normal", normal);
  require_solid(kWhere, solid);
  const double length = std::hypot(normal.x(), normal.y());
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument(fmt::format(
        "make_line: normal must be nonzero (expected a nonzero finite vector, got ({}, {}))",
        normal.x(), normal.y()));
  }
  const Eigen::Vector2d unit = normal / length;
  return std::make_unique<Line>(point, solid == Solid::kInside ? unit : Eigen::Vector2d(-unit));
}

std::unique_ptr<Surface> make_ellipse(const Eigen::Vector2d& center,
                                      const Eigen::Vector2d& semi_axes, double angle, Solid solid) {
  constexpr std::string_view kWhere = "make_ellipse";
  require_finite(kWhere, "center", center);
  require_positive(kWhere, "semi-axis a", semi_axes.x());
  require_positive(kWhere, "semi-axis b", semi_axes.y());
  const double ratio =
      std::max(semi_axes.x(), semi_axes.y()) / std::min(semi_axes.x(), semi_axes.y());
  if (!(ratio <= kMaxAspectRatio)) {
    throw std::invalid_argument(fmt::format(
        "make_ellipse: semi-axis ratio must be <= {} (expected a non-degenerate ellipse, got "
        "a = {}, b = {})",
        kMaxAspectRatio, semi_axes.x(), semi_axes.y()));
  }
  require_finite(kWhere, "angle", angle);
  require_solid(kWhere, solid);
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  // the solver wants e0 >= e1: an (a, b) ellipse at angle is a (b, a) ellipse at angle + pi/2,
  // whose axis direction (-sin, cos) is taken exactly rather than through cos(angle + pi/2)
  if (semi_axes.x() >= semi_axes.y()) {
    return std::make_unique<Ellipse>(center, semi_axes.x(), semi_axes.y(), c, s, solid);
  }
  return std::make_unique<Ellipse>(center, semi_axes.y(), semi_axes.x(), -s, c, solid);
}

}  // namespace fuzzyforce
