/// \file surface3d.cpp
/// Plane, sphere and cylinder surfaces of a 3-D task, and the helpers every 3-D surface shares
/// (frame3d.hpp). Conventions and degenerate points: surface3d.hpp.

#include "fuzzyforce/geometry/surface3d.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "frame3d.hpp"

namespace fuzzyforce {

namespace geometry_detail {

namespace {
/// Below this 1 + n^T pole the smallest rotation is ill-conditioned (n is within 1.4e-5 rad of
/// -pole): the pole frame's x axis, projected, is taken instead.
constexpr double kAntipodal = 1e-10;
}  // namespace

void tangent_frame(const Eigen::Vector3d& n, double pole, Eigen::Vector3d& t1,
                   Eigen::Vector3d& t2) noexcept {
  const double s = pole > 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d e1(1.0, 0.0, 0.0);
  const double c = s * n.z();  // u^T n with u = s z
  if (1.0 + c > kAntipodal) {
    // R e1 = c e1 + w x e1 + w (w^T e1) / (1 + c), w = u x n: Rodrigues' formula for the rotation
    // by the angle between u and n about w
    const Eigen::Vector3d w(-s * n.y(), s * n.x(), 0.0);
    t1 = c * e1 + w.cross(e1) + w * (w.x() / (1.0 + c));
  } else {
    t1 = e1;
  }
  // one Gram-Schmidt pass restores orthonormality lost to rounding
  t1 -= t1.dot(n) * n;
  t1 /= std::hypot(t1.x(), t1.y(), t1.z());
  t2 = n.cross(t1);
}

void fill_frame(const Eigen::Vector3d& n, const Eigen::Vector3d& t1, const Eigen::Vector3d& t2,
                SurfaceQuery& out) noexcept {
  out.normal.resize(3);
  out.normal = n;
  out.tangents.resize(3, 2);
  out.tangents.col(0) = t1;
  out.tangents.col(1) = t2;
  out.curvature = 0.0;
  out.hessian.setZero(3, 3);
}

void fill_curvature(double l11, double l12, double l22, double d, SurfaceQuery& out) noexcept {
  const double mean = 0.5 * (l11 + l22);
  const double half_diff = 0.5 * (l11 - l22);
  const double r = std::hypot(half_diff, l12);
  const double k1 = mean + r;
  const double k2 = mean - r;
  // the direction of k1 in the tangent basis is at theta, tan 2 theta = 2 l12 / (l11 - l22)
  const double theta = 0.5 * std::atan2(l12, half_diff);
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const Eigen::Vector3d t1 = out.tangents.col(0);
  const Eigen::Vector3d t2 = out.tangents.col(1);
  const Eigen::Vector3d u1 = c * t1 + s * t2;
  const Eigen::Vector3d u2 = -s * t1 + c * t2;
  const double h1 = -k1 / std::max(1.0 - k1 * d, kMinFocalFactor3);
  const double h2 = -k2 / std::max(1.0 - k2 * d, kMinFocalFactor3);
  out.curvature = mean;
  out.hessian.resize(3, 3);
  out.hessian = h1 * u1 * u1.transpose() + h2 * u2 * u2.transpose();
}

void fill_invalid3(SurfaceQuery& out) noexcept {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  out.distance = kNan;
  out.closest.setConstant(3, kNan);
  out.normal.setConstant(3, kNan);
  out.tangents.setConstant(3, 2, kNan);
  out.curvature = kNan;
  out.hessian.setConstant(3, 3, kNan);
}

void require_finite3(std::string_view where, std::string_view what, const Eigen::Vector3d& v) {
  if (!v.allFinite()) {
    throw SpecError(std::string(where),
                    fmt::format("{} must be finite (expected finite components, got ({}, {}, {}))",
                                what, v.x(), v.y(), v.z()));
  }
}

void require_positive3(std::string_view where, std::string_view what, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw SpecError(std::string(where),
                    fmt::format("{} must be > 0 (expected a positive finite number, got {})", what,
                                value));
  }
}

Eigen::Vector3d require_direction3(std::string_view where, std::string_view what,
                                   const Eigen::Vector3d& v) {
  require_finite3(where, what, v);
  const double length = std::hypot(v.x(), v.y(), v.z());
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw SpecError(
        std::string(where),
        fmt::format("{} must be nonzero (expected a nonzero finite vector, got ({}, {}, {}))",
                    what, v.x(), v.y(), v.z()));
  }
  return v / length;
}

void require_solid3(std::string_view where, Solid solid) {
  if (solid != Solid::kInside && solid != Solid::kOutside) {
    throw SpecError(std::string(where),
                    fmt::format("solid must be Solid::kInside or Solid::kOutside (got enum value {})",
                                static_cast<int>(solid)));
  }
}

}  // namespace geometry_detail

namespace {

using geometry_detail::fill_frame;
using geometry_detail::fill_invalid3;
using geometry_detail::kMinFocalFactor3;
using geometry_detail::tangent_frame;

double norm3(const Eigen::Vector3d& v) noexcept { return std::hypot(v.x(), v.y(), v.z()); }

/// A point whose distance from the cylinder's axis is below this fraction of its distance from
/// the axis point is on the axis (its radial part is rounding noise).
constexpr double kOnAxis = 8.0 * std::numeric_limits<double>::epsilon();

// ---- plane -------------------------------------------------------------------------------------

/// Plane through `point` with unit outward normal n; d = -n^T (p - point).
class Plane final : public Surface {
 public:
  Plane(const Eigen::Vector3d& point, const Eigen::Vector3d& unit_normal)
      : point_(point), normal_(unit_normal) {
    tangent_frame(normal_, normal_.z() >= 0.0 ? 1.0 : -1.0, t1_, t2_);
  }

  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "plane"; }

  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    if (p.size() != 3) {
      fill_invalid3(out);
      return;
    }
    const Eigen::Vector3d x = p.head<3>();
    const double d = -normal_.dot(x - point_);
    out.distance = d;
    // p = closest - d n
    out.closest.resize(3);
    out.closest = x + d * normal_;
    fill_frame(normal_, t1_, t2_, out);
  }

 private:
  Eigen::Vector3d point_;
  Eigen::Vector3d normal_;  // outward unit normal, already flipped for Solid::kOutside
  Eigen::Vector3d t1_, t2_;
};

// ---- sphere ------------------------------------------------------------------------------------

/// Sphere of centre c and radius R; d = R - |p - c| for a solid ball.
class Sphere final : public Surface {
 public:
  Sphere(const Eigen::Vector3d& center, double radius, Solid solid)
      : center_(center), radius_(radius), side_(solid == Solid::kInside ? 1.0 : -1.0) {}

  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "sphere"; }

  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    if (p.size() != 3) {
      fill_invalid3(out);
      return;
    }
    const Eigen::Vector3d v = p.head<3>() - center_;
    const double r = norm3(v);
    // radial unit vector; at the centre it is undefined, pick +x (documented)
    const Eigen::Vector3d e = r > 0.0 ? Eigen::Vector3d(v / r) : Eigen::Vector3d::UnitX();
    out.distance = side_ * (radius_ - r);
    out.closest.resize(3);
    out.closest = center_ + radius_ * e;
    const Eigen::Vector3d n = side_ * e;
    Eigen::Vector3d t1, t2;
    tangent_frame(n, 1.0, t1, t2);
    fill_frame(n, t1, t2, out);
    // k = side / R in every tangent direction, 1 - k d = r / R on both sides (no cancellation)
    out.curvature = side_ / radius_;
    const double scale = -(side_ / radius_) / std::max(r / radius_, kMinFocalFactor3);
    out.hessian = scale * (Eigen::Matrix3d::Identity() - e * e.transpose());
  }

 private:
  Eigen::Vector3d center_;
  double radius_;
  double side_;  // +1 for a solid ball, -1 for a cavity
};

// ---- cylinder ----------------------------------------------------------------------------------

/// Infinite cylinder of radius R about the line point + s a; d = R - r for a solid rod.
class Cylinder final : public Surface {
 public:
  Cylinder(const Eigen::Vector3d& point, const Eigen::Vector3d& unit_axis, double radius,
           Solid solid)
      : point_(point),
        axis_(unit_axis),
        radius_(radius),
        side_(solid == Solid::kInside ? 1.0 : -1.0) {
    // the radial direction on the axis itself (documented in surface3d.hpp)
    const Eigen::Vector3d ref =
        std::abs(axis_.x()) > 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d u = ref - ref.dot(axis_) * axis_;
    on_axis_ = u / norm3(u);
  }

  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "cylinder"; }

  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    if (p.size() != 3) {
      fill_invalid3(out);
      return;
    }
    const Eigen::Vector3d v = p.head<3>() - point_;
    const double along = axis_.dot(v);
    // the radial part, projected twice so that it is orthogonal to the axis to rounding
    Eigen::Vector3d radial = v - along * axis_;
    radial -= axis_.dot(radial) * axis_;
    double r = norm3(radial);
    // within rounding of the axis the radial direction is noise: the documented one instead
    if (!(r > kOnAxis * norm3(v))) r = 0.0;
    const Eigen::Vector3d e = r > 0.0 ? Eigen::Vector3d(radial / r) : on_axis_;
    out.distance = side_ * (radius_ - r);
    out.closest.resize(3);
    out.closest = point_ + along * axis_ + radius_ * e;
    const Eigen::Vector3d n = side_ * e;
    // around the axis, then along it: (a x n) x a = n
    fill_frame(n, axis_.cross(n), axis_, out);
    out.curvature = 0.5 * side_ / radius_;
    const Eigen::Vector3d around = axis_.cross(e);
    const double scale = -(side_ / radius_) / std::max(r / radius_, kMinFocalFactor3);
    out.hessian = scale * around * around.transpose();
  }

 private:
  Eigen::Vector3d point_;
  Eigen::Vector3d axis_;
  double radius_;
  double side_;  // +1 for a solid rod, -1 for a bore
  Eigen::Vector3d on_axis_;
};

}  // namespace

std::unique_ptr<Surface> make_plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                    Solid solid) {
  constexpr std::string_view kWhere = "make_plane";
  geometry_detail::require_finite3(kWhere, "point", point);
  const Eigen::Vector3d unit = geometry_detail::require_direction3(kWhere, "normal", normal);
  geometry_detail::require_solid3(kWhere, solid);
  return std::make_unique<Plane>(point, solid == Solid::kInside ? unit : Eigen::Vector3d(-unit));
}

std::unique_ptr<Surface> make_sphere(const Eigen::Vector3d& center, double radius, Solid solid) {
  constexpr std::string_view kWhere = "make_sphere";
  geometry_detail::require_finite3(kWhere, "center", center);
  geometry_detail::require_positive3(kWhere, "radius", radius);
  geometry_detail::require_solid3(kWhere, solid);
  return std::make_unique<Sphere>(center, radius, solid);
}

std::unique_ptr<Surface> make_cylinder(const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                                       double radius, Solid solid) {
  constexpr std::string_view kWhere = "make_cylinder";
  geometry_detail::require_finite3(kWhere, "point", point);
  const Eigen::Vector3d unit = geometry_detail::require_direction3(kWhere, "axis", axis);
  geometry_detail::require_positive3(kWhere, "radius", radius);
  geometry_detail::require_solid3(kWhere, solid);
  return std::make_unique<Cylinder>(point, unit, radius, solid);
}

}  // namespace fuzzyforce
