/// \file surface_test.cpp
/// Circle, line and ellipse surfaces, every check run on each of them: derivatives against
/// finite differences, closest points against the implicit equations, the solid side, no
/// allocation, wrong-sized points. Curvature, hand-computed values and scaling are in
/// surface_values_test.cpp; degenerate points and argument checks in surface_degenerate_test.cpp.

#include "fuzzyforce/geometry/surface.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/surface2d.hpp"

// counts every global operator new so a test can check that query() does not allocate; the
// array and nothrow forms forward here by default
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// gcc 12 flags free() in a replacement operator delete as mismatched with new (a false positive:
// the replacement new below uses malloc)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* ptr = std::malloc(size == 0 ? 1 : size)) return ptr;
  throw std::bad_alloc();
}
void operator delete(void* ptr) noexcept { std::free(ptr); }
void operator delete(void* ptr, std::size_t) noexcept { std::free(ptr); }
#pragma GCC diagnostic pop

// the same count for the 3-D surface tests of this binary (allocations.hpp)
namespace fuzzyforce::test {
long allocation_count() noexcept { return g_allocations.load(); }
}  // namespace fuzzyforce::test

namespace fuzzyforce {
namespace {

using namespace surface2d;

enum class Kind { kCircle, kLine, kEllipse };

/// A surface together with the parameters the analytic checks need.
struct Spec {
  std::string name;
  Kind kind;
  Eigen::Vector2d center;  // circle / ellipse centre, a point of the line
  Eigen::Vector2d param;   // circle (R, -), line normal, ellipse semi-axes (a, b)
  double angle = 0.0;      // ellipse rotation
  Solid solid = Solid::kInside;

  std::unique_ptr<Surface> make() const { return make_with(solid); }
  std::unique_ptr<Surface> make_with(Solid s) const {
    switch (kind) {
      case Kind::kCircle:
        return make_circle(center, param.x(), s);
      case Kind::kLine:
        return make_line(center, param, s);
      case Kind::kEllipse:
        return make_ellipse(center, param, angle, s);
    }
    return nullptr;
  }
  double side() const { return solid == Solid::kInside ? 1.0 : -1.0; }
  /// Semi-axes (R, R) for a circle, (1, 1) for a line.
  double a() const { return kind == Kind::kLine ? 1.0 : param.x(); }
  double b() const { return kind == Kind::kLine ? 1.0 : kind == Kind::kEllipse ? param.y() : a(); }
  /// Smallest length scale: the smallest radius of curvature, or 1 for a line.
  double min_length() const {
    if (kind == Kind::kLine) return 1.0;
    const double lo = std::min(a(), b());
    return lo * lo / std::max(a(), b());
  }
  /// Coordinates of x in the ellipse's own frame (axes a along x, b along y).
  Eigen::Vector2d local(const Eigen::Vector2d& x) const {
    const Eigen::Vector2d v = x - center;
    return {std::cos(angle) * v.x() + std::sin(angle) * v.y(),
            -std::sin(angle) * v.x() + std::cos(angle) * v.y()};
  }
  Eigen::Vector2d world(const Eigen::Vector2d& u) const {
    return center + Eigen::Vector2d(std::cos(angle) * u.x() - std::sin(angle) * u.y(),
                                    std::sin(angle) * u.x() + std::cos(angle) * u.y());
  }
  /// Residual of the implicit equation, scaled to be dimensionless.
  double residual(const Eigen::Vector2d& x) const {
    switch (kind) {
      case Kind::kCircle:
        return ((x - center).norm() - param.x()) / param.x();
      case Kind::kLine:
        return param.normalized().dot(x - center) / (1.0 + x.norm());
      case Kind::kEllipse: {
        const Eigen::Vector2d u = local(x);
        return (u.x() / a()) * (u.x() / a()) + (u.y() / b()) * (u.y() / b()) - 1.0;
      }
    }
    return 0.0;
  }
  /// True if x is strictly inside the closed curve / on the non-normal side of the line.
  bool in_disc(const Eigen::Vector2d& x) const { return residual(x) < 0.0; }
  /// A random point: a tight box, a wide box or a thin shell around the curve.
  Eigen::Vector2d sample(std::mt19937_64& rng, int family) const {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    if (kind == Kind::kLine) {
      const Eigen::Vector2d n = param.normalized();
      const Eigen::Vector2d t(-n.y(), n.x());
      return center + 3.0 * unit(rng) * t + (family == 2 ? 0.01 : 2.0) * unit(rng) * n;
    }
    const double big = std::max(a(), b());
    switch (family) {
      case 0:
        return world({1.5 * a() * unit(rng), 1.5 * b() * unit(rng)});
      case 1:
        return world({2.0 * big * unit(rng), 2.0 * big * unit(rng)});
      default: {
        const double t = kPi * unit(rng);
        const Eigen::Vector2d on(a() * std::cos(t), b() * std::sin(t));
        const Eigen::Vector2d n =
            Eigen::Vector2d(b() * std::cos(t), a() * std::sin(t)).normalized();
        return world(on + 0.5 * min_length() * unit(rng) * n);
      }
    }
  }
  /// Inside the ellipse close to its medial segment (where the closest point jumps).
  bool near_medial_axis(const Eigen::Vector2d& x, double margin) const {
    if (kind != Kind::kEllipse) return false;
    Eigen::Vector2d u = local(x);
    double major = a();
    double minor = b();
    if (b() > a()) {
      u = Eigen::Vector2d(u.y(), -u.x());
      std::swap(major, minor);
    }
    const double end = (major * major - minor * minor) / major;
    return std::abs(u.y()) < margin && std::abs(u.x()) < end + margin;
  }
};

std::vector<Spec> all_specs() {
  std::vector<Spec> base = {
      {"circle_small", Kind::kCircle, {0.8, -0.4}, {0.3, 0.0}},
      {"circle_large", Kind::kCircle, {-2.0, 5.0}, {2.5, 0.0}},
      {"line", Kind::kLine, {0.3, -0.2}, {1.0, 2.0}},
      {"line_axis", Kind::kLine, {0.0, 1.0}, {0.0, 3.0}},
      {"ellipse", Kind::kEllipse, {0.5, -0.25}, {0.6, 0.25}, 0.7},
      {"ellipse_tall", Kind::kEllipse, {0.0, 0.0}, {0.2, 0.5}, -1.1},
      {"ellipse_round", Kind::kEllipse, {0.1, 0.2}, {0.4, 0.4}, 0.3},
      {"ellipse_near_round", Kind::kEllipse, {0.1, 0.2}, {0.4, 0.4 * (1.0 - 1e-9)}, 0.3},
      {"ellipse_flat", Kind::kEllipse, {1.0, 2.0}, {1.0, 0.01}, 0.3},
      {"ellipse_thin_tall", Kind::kEllipse, {-0.5, 0.0}, {0.005, 0.5}, 2.0},
  };
  std::vector<Spec> out;
  for (const Spec& s : base) {
    Spec in = s;
    in.name += "_in";
    in.solid = Solid::kInside;
    out.push_back(in);
    Spec ex = s;
    ex.name += "_out";
    ex.solid = Solid::kOutside;
    out.push_back(ex);
  }
  return out;
}

class SurfaceSpecTest : public ::testing::TestWithParam<Spec> {};

// (1) and (2): grad d = -n and hessian = d(grad d)/dp by central differences
TEST_P(SurfaceSpecTest, DerivativesMatchFiniteDifferences) {
  const Spec& spec = GetParam();
  const auto surface = spec.make();
  std::mt19937_64 rng(kSeed);
  int checked = 0;
  for (int i = 0; i < 3000 && checked < 600; ++i) {
    const Eigen::Vector2d p = spec.sample(rng, i % 3);
    const SurfaceQuery q = query(*surface, p);
    const double focal = 1.0 - q.curvature * q.distance;
    // off the surface and away from centres of curvature and the ellipse's medial segment
    if (std::abs(q.distance) < 1e-6 * spec.min_length() || focal < 0.05) continue;
    if (spec.near_medial_axis(p, 0.02 * std::min(spec.a(), spec.b()))) continue;
    ++checked;
    // step well inside the region where d is smooth: 1e-4 of the distance to the centre of
    // curvature and of the smallest semi-axis
    double rho = q.curvature == 0.0 ? 1.0 : focal / std::abs(q.curvature);
    rho = std::min(rho, std::min(spec.a(), spec.b()));
    const double h = 1e-4 * rho;
    Eigen::Matrix2d fd_hessian;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e(k) = h;
      const SurfaceQuery qp = query(*surface, p + e);
      const SurfaceQuery qm = query(*surface, p - e);
      const double fd_grad = (qp.distance - qm.distance) / (2.0 * h);
      EXPECT_NEAR(fd_grad, -q.normal(k), 1e-6) << spec.name << " p=" << p.transpose() << " k=" << k;
      fd_hessian.col(k) = (-v2(qp.normal) + v2(qm.normal)) / (2.0 * h);
    }
    const Eigen::Matrix2d hessian = q.hessian;
    const double tol = 1e-5 * hessian.norm() + 1e-9;
    EXPECT_LE((fd_hessian - hessian).norm(), tol) << spec.name << " p=" << p.transpose() << "\nH=\n"
                                                  << hessian << "\nfd=\n"
                                                  << fd_hessian;
  }
  EXPECT_GE(checked, 300) << spec.name;
}

// (3): the closest point is on the curve, p - closest = -d n, and it is the global minimum
TEST_P(SurfaceSpecTest, ClosestPointOnCurveAlongNormal) {
  const Spec& spec = GetParam();
  const auto surface = spec.make();
  std::mt19937_64 rng(kSeed + 1);
  // dense samples of the curve: no sample may be closer than the returned closest point
  std::vector<Eigen::Vector2d> curve;
  if (spec.kind != Kind::kLine) {
    constexpr int kSamples = 20000;
    for (int k = 0; k < kSamples; ++k) {
      const double t = 2.0 * kPi * k / kSamples;
      curve.push_back(spec.world({spec.a() * std::cos(t), spec.b() * std::sin(t)}));
    }
  }
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 600; ++i) points.push_back(spec.sample(rng, i % 3));
  // axes, centre, near the centre, far away
  for (const double f : {0.0, 1e-300, 1e-12, 0.3, 0.999, 1.0, 1.001, 3.0, 1e6}) {
    points.push_back(spec.world({f * spec.a(), 0.0}));
    points.push_back(spec.world({0.0, -f * spec.b()}));
    points.push_back(spec.world({-f * spec.a(), f * 1e-9}));
  }
  for (const Eigen::Vector2d& p : points) {
    SCOPED_TRACE(spec.name + " p=(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")");
    const SurfaceQuery q = query(*surface, p);
    expect_well_formed(q);
    const Eigen::Vector2d x = v2(q.closest);
    const Eigen::Vector2d n = v2(q.normal);
    const double scale = 1.0 + p.norm();
    EXPECT_NEAR(spec.residual(x), 0.0, 1e-12);
    EXPECT_NEAR((p - x).norm(), std::abs(q.distance), 1e-12 * scale);
    const Eigen::Vector2d r = p - x;
    EXPECT_NEAR(r.x() * n.y() - r.y() * n.x(), 0.0, 1e-12 * scale);  // parallel to n
    EXPECT_LE((r + q.distance * n).norm(), 1e-12 * scale);           // and p = x - d n
    // positive inside the solid
    if (std::abs(spec.residual(p)) > 1e-9) {
      EXPECT_EQ(q.distance > 0.0, spec.in_disc(p) == (spec.solid == Solid::kInside));
    }
    if (!curve.empty() && p.norm() < 100.0) {
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& c : curve) best = std::min(best, (p - c).norm());
      EXPECT_LE(std::abs(q.distance), best + 1e-12);
    }
  }
}

// flipping the solid flips d, n, t, kappa and H and keeps the closest point
TEST_P(SurfaceSpecTest, SolidSideFlipsSigns) {
  const Spec& spec = GetParam();
  const auto in = spec.make_with(Solid::kInside);
  const auto out = spec.make_with(Solid::kOutside);
  std::mt19937_64 rng(kSeed + 2);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d p = spec.sample(rng, i % 3);
    const SurfaceQuery qi = query(*in, p);
    const SurfaceQuery qo = query(*out, p);
    EXPECT_EQ(qo.distance, -qi.distance);
    EXPECT_EQ(qo.curvature, -qi.curvature);
    EXPECT_EQ(v2(qo.closest), v2(qi.closest));
    EXPECT_EQ(v2(qo.normal), v2(-qi.normal));
    EXPECT_EQ(v2(qo.tangents.col(0)), v2(-qi.tangents.col(0)));
    EXPECT_LE((qo.hessian + qi.hessian).norm(), 1e-15 * qi.hessian.norm());
  }
}

TEST_P(SurfaceSpecTest, NameAndDimension) {
  const auto surface = GetParam().make();
  EXPECT_EQ(surface->dim(), 2);
  const std::string expected = GetParam().kind == Kind::kCircle ? "circle"
                               : GetParam().kind == Kind::kLine ? "line"
                                                                : "ellipse";
  EXPECT_EQ(surface->type_name(), expected);
}

TEST_P(SurfaceSpecTest, QueryDoesNotAllocateOrThrow) {
  const auto surface = GetParam().make();
  SurfaceQuery q;
  const VectorX p = vec(0.123, -0.456);
  static_assert(noexcept(surface->query(p, q)));
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) surface->query(p, q);
  EXPECT_EQ(g_allocations.load(), before);
}

TEST_P(SurfaceSpecTest, WrongSizedPointGivesNan) {
  const auto surface = GetParam().make();
  SurfaceQuery q;
  VectorX p(3);
  p << 0.1, 0.2, 0.3;
  surface->query(p, q);
  EXPECT_TRUE(std::isnan(q.distance));
  EXPECT_TRUE(q.closest.hasNaN());
  EXPECT_TRUE(q.hessian.hasNaN());
}

INSTANTIATE_TEST_SUITE_P(AllSurfaces, SurfaceSpecTest, ::testing::ValuesIn(all_specs()),
                         [](const ::testing::TestParamInfo<Spec>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace fuzzyforce
