/// \file surface_test.cpp
/// Circle, line and ellipse surfaces: derivatives against finite differences, closest points
/// against the implicit equations, curvature against closed forms, hand-computed values,
/// degenerate points and argument checks.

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

constexpr std::uint64_t kSeed = 20240517;
constexpr double kPi = std::numbers::pi;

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

VectorX vec(double x, double y) {
  VectorX v(2);
  v << x, y;
  return v;
}
VectorX vec(const Eigen::Vector2d& p) { return vec(p.x(), p.y()); }
Eigen::Vector2d v2(const VectorX& v) { return {v(0), v(1)}; }

SurfaceQuery query(const Surface& s, const Eigen::Vector2d& p) {
  SurfaceQuery q;
  s.query(vec(p), q);
  return q;
}

bool all_finite(const SurfaceQuery& q) {
  return std::isfinite(q.distance) && std::isfinite(q.curvature) && q.closest.allFinite() &&
         q.normal.allFinite() && q.tangents.allFinite() && q.hessian.allFinite();
}

/// Checks shared by every query: sizes, unit normal, tangent = normal rotated by +90 degrees,
/// symmetric rank-one Hessian along the tangent.
void expect_well_formed(const SurfaceQuery& q) {
  ASSERT_EQ(q.closest.size(), 2);
  ASSERT_EQ(q.normal.size(), 2);
  ASSERT_EQ(q.tangents.rows(), 2);
  ASSERT_EQ(q.tangents.cols(), 1);
  ASSERT_EQ(q.hessian.rows(), 2);
  ASSERT_EQ(q.hessian.cols(), 2);
  EXPECT_TRUE(all_finite(q));
  EXPECT_NEAR(q.normal.norm(), 1.0, 1e-14);
  EXPECT_DOUBLE_EQ(q.tangents(0, 0), -q.normal(1));
  EXPECT_DOUBLE_EQ(q.tangents(1, 0), q.normal(0));
  EXPECT_DOUBLE_EQ(q.hessian(0, 1), q.hessian(1, 0));
  const double h = std::max(1.0, q.hessian.norm());
  EXPECT_NEAR((q.hessian * q.normal).norm() / h, 0.0, 1e-14);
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

// (4) curvature against the closed forms
TEST(SurfaceCurvature, CircleIsPlusMinusInverseRadius) {
  for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
    const auto circle = make_circle({-0.3, 0.7}, 0.45, solid);
    std::mt19937_64 rng(kSeed + 3);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < 200; ++i) {
      const SurfaceQuery q = query(*circle, {u(rng), u(rng)});
      EXPECT_DOUBLE_EQ(q.curvature, (solid == Solid::kInside ? 1.0 : -1.0) / 0.45);
    }
  }
}

TEST(SurfaceCurvature, LineIsZero) {
  const auto line = make_line({1.0, 2.0}, {-0.3, 0.4}, Solid::kOutside);
  const SurfaceQuery q = query(*line, {5.0, -7.0});
  EXPECT_EQ(q.curvature, 0.0);
  EXPECT_EQ(q.hessian.norm(), 0.0);
}

TEST(SurfaceCurvature, EllipseMatchesParametricFormula) {
  struct Shape {
    Eigen::Vector2d c, ab;
    double angle;
  };
  const std::vector<Shape> shapes = {{{0.5, -0.25}, {0.6, 0.25}, 0.7},
                                     {{0.0, 0.0}, {0.2, 0.5}, -1.1},
                                     {{1.0, 2.0}, {1.0, 0.01}, 0.3}};
  std::mt19937_64 rng(kSeed + 4);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Shape& s : shapes) {
    const double a = s.ab.x();
    const double b = s.ab.y();
    const double rho_min = std::min(a, b) * std::min(a, b) / std::max(a, b);
    const Eigen::Rotation2Dd rot(s.angle);
    for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
      const double side = solid == Solid::kInside ? 1.0 : -1.0;
      const auto ellipse = make_ellipse(s.c, s.ab, s.angle, solid);
      for (int i = 0; i < 300; ++i) {
        const double t = angle(rng);
        const double st = std::sin(t);
        const double ct = std::cos(t);
        const Eigen::Vector2d on = s.c + rot * Eigen::Vector2d(a * ct, b * st);
        const Eigen::Vector2d n = rot * Eigen::Vector2d(b * ct, a * st).normalized();
        // a small offset along the normal keeps x(t) the closest point on either side
        const Eigen::Vector2d p = on + 0.1 * rho_min * unit(rng) * n;
        const SurfaceQuery q = query(*ellipse, p);
        const double kappa = a * b / std::pow(a * a * st * st + b * b * ct * ct, 1.5);
        EXPECT_NEAR(q.curvature, side * kappa, 1e-10 * kappa) << "t=" << t;
        EXPECT_LE((v2(q.closest) - on).norm(), 1e-12);
        EXPECT_LE((v2(q.normal) - side * n).norm(), 1e-10);
      }
    }
  }
}

// (5) hand-computed values
void expect_query(const SurfaceQuery& q, double d, const Eigen::Vector2d& closest,
                  const Eigen::Vector2d& normal, double kappa, const Eigen::Matrix2d& hessian) {
  constexpr double kTol = 1e-12;
  EXPECT_NEAR(q.distance, d, kTol);
  EXPECT_NEAR(q.closest(0), closest.x(), kTol);
  EXPECT_NEAR(q.closest(1), closest.y(), kTol);
  EXPECT_NEAR(q.normal(0), normal.x(), kTol);
  EXPECT_NEAR(q.normal(1), normal.y(), kTol);
  EXPECT_NEAR(q.tangents(0, 0), -normal.y(), kTol);
  EXPECT_NEAR(q.tangents(1, 0), normal.x(), kTol);
  EXPECT_NEAR(q.curvature, kappa, kTol);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(q.hessian(i, j), hessian(i, j), 1e-10);
  }
}

Eigen::Matrix2d diag(double x, double y) { return Eigen::Vector2d(x, y).asDiagonal(); }

TEST(SurfaceValues, Circle) {
  const auto disc = make_circle({0.8, -0.4}, 0.3, Solid::kInside);
  // on the top of the disc: t = (-1, 0), H = -(1/R) / (1 - 0) t t^T
  expect_query(query(*disc, {0.8, -0.1}), 0.0, {0.8, -0.1}, {0.0, 1.0}, 1.0 / 0.3,
               diag(-1.0 / 0.3, 0.0));
  // 0.1 right of the disc: r = 0.4, H = -(1/r) t t^T with t = (0, 1)
  expect_query(query(*disc, {1.2, -0.4}), -0.1, {1.1, -0.4}, {1.0, 0.0}, 1.0 / 0.3,
               diag(0.0, -2.5));
  // 0.1 inside, below the centre: n = (0, -1), t = (1, 0), H = -(1/0.2) t t^T
  expect_query(query(*disc, {0.8, -0.6}), 0.1, {0.8, -0.7}, {0.0, -1.0}, 1.0 / 0.3,
               diag(-5.0, 0.0));
  // a hole: at r = 0.1 the tool is 0.2 from the wall, n points back to the centre
  const auto hole = make_circle({0.8, -0.4}, 0.3, Solid::kOutside);
  expect_query(query(*hole, {0.8, -0.3}), -0.2, {0.8, -0.1}, {0.0, -1.0}, -1.0 / 0.3,
               diag(10.0, 0.0));
  // 0.1 into the wall of the hole: r = 0.4, H = +(1/r) t t^T
  expect_query(query(*hole, {0.4, -0.4}), 0.1, {0.5, -0.4}, {1.0, 0.0}, -1.0 / 0.3, diag(0.0, 2.5));
}

TEST(SurfaceValues, Line) {
  // the floor y = 1, solid below; the normal's length does not matter
  const auto floor = make_line({0.0, 1.0}, {0.0, 2.0}, Solid::kInside);
  expect_query(query(*floor, {3.0, 1.5}), -0.5, {3.0, 1.0}, {0.0, 1.0}, 0.0, diag(0.0, 0.0));
  expect_query(query(*floor, {-2.0, 0.75}), 0.25, {-2.0, 1.0}, {0.0, 1.0}, 0.0, diag(0.0, 0.0));
  // the same line as a ceiling: solid above, outward normal -normal
  const auto ceiling = make_line({0.0, 1.0}, {0.0, 2.0}, Solid::kOutside);
  expect_query(query(*ceiling, {3.0, 1.5}), 0.5, {3.0, 1.0}, {0.0, -1.0}, 0.0, diag(0.0, 0.0));
  // a 3-4-5 slope through the origin
  const auto slope = make_line({0.0, 0.0}, {3.0, 4.0}, Solid::kInside);
  expect_query(query(*slope, {3.0, 4.0}), -5.0, {0.0, 0.0}, {0.6, 0.8}, 0.0, diag(0.0, 0.0));
}

TEST(SurfaceValues, Ellipse) {
  const auto e = make_ellipse({0.0, 0.0}, {2.0, 1.0}, 0.0, Solid::kInside);
  // past the major vertex: kappa = a / b^2 = 2, H = -2 / (1 + 2 * 1) t t^T, t = (0, 1)
  expect_query(query(*e, {3.0, 0.0}), -1.0, {2.0, 0.0}, {1.0, 0.0}, 2.0, diag(0.0, -2.0 / 3.0));
  // inside below the minor vertex: kappa = b / a^2 = 1/4, H = -(1/4) / (1 - 1/8) t t^T
  expect_query(query(*e, {0.0, 0.5}), 0.5, {0.0, 1.0}, {0.0, 1.0}, 0.25, diag(-2.0 / 7.0, 0.0));
  // on the medial segment at x = 0.5: closest x0 = a * (a x / (a^2 - b^2)) = 2/3,
  // y0 = b sqrt(1 - 1/9), d^2 = (1/6)^2 + 8/9 = 33/36
  const SurfaceQuery q = query(*e, {0.5, 0.0});
  EXPECT_NEAR(q.closest(0), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(q.closest(1), std::sqrt(8.0) / 3.0, 1e-15);
  EXPECT_NEAR(q.distance, std::sqrt(33.0) / 6.0, 1e-15);
  // a rotated ellipse: major axis along +y, centre (1, 1)
  const auto r = make_ellipse({1.0, 1.0}, {2.0, 1.0}, kPi / 2.0, Solid::kOutside);
  const SurfaceQuery qr = query(*r, {1.0, 4.0});
  EXPECT_NEAR(qr.distance, 1.0, 1e-12);
  EXPECT_NEAR(qr.closest(0), 1.0, 1e-12);
  EXPECT_NEAR(qr.closest(1), 3.0, 1e-12);
  EXPECT_NEAR(qr.normal(0), 0.0, 1e-12);
  EXPECT_NEAR(qr.normal(1), -1.0, 1e-12);
  EXPECT_NEAR(qr.curvature, -2.0, 1e-12);
}

// (6) degenerate points: deterministic, documented, finite
TEST(SurfaceDegenerate, CircleCentrePicksPlusX) {
  for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
    const double side = solid == Solid::kInside ? 1.0 : -1.0;
    const auto circle = make_circle({0.8, -0.4}, 0.3, solid);
    const SurfaceQuery q = query(*circle, {0.8, -0.4});
    expect_well_formed(q);
    EXPECT_DOUBLE_EQ(q.distance, side * 0.3);
    EXPECT_DOUBLE_EQ(q.closest(0), 1.1);
    EXPECT_DOUBLE_EQ(q.closest(1), -0.4);
    EXPECT_EQ(q.normal(0), side);
    EXPECT_EQ(q.normal(1), 0.0);
    // 1 - kappa d = 0 is clamped to 1e-6: |H| = (1/R) 1e6 along t = (0, side)
    EXPECT_NEAR(q.hessian(1, 1), -side / 0.3 * 1e6, 1e-3);
    EXPECT_EQ(q.hessian(0, 0), 0.0);
    // tiny offsets from the centre stay finite and give the radial direction (centred at the
    // origin so the offset is not absorbed by the centre's coordinates)
    const auto at_origin = make_circle({0.0, 0.0}, 0.3, solid);
    for (const double eps : {1e-300, 5e-324, 1e-12}) {
      const SurfaceQuery qe = query(*at_origin, {0.0, eps});
      expect_well_formed(qe);
      EXPECT_NEAR(qe.normal(1), side, 1e-15);
      EXPECT_NEAR(qe.distance, side * (0.3 - eps), 1e-16);
    }
  }
}

TEST(SurfaceDegenerate, EllipseCentrePicksPlusMinorVertex) {
  for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
    const double side = solid == Solid::kInside ? 1.0 : -1.0;
    // a > b: the +b vertex of the ellipse's own frame
    const auto wide = make_ellipse({0.0, 0.0}, {2.0, 1.0}, 0.0, solid);
    SurfaceQuery q = query(*wide, {0.0, 0.0});
    expect_well_formed(q);
    EXPECT_DOUBLE_EQ(q.distance, side * 1.0);
    EXPECT_EQ(v2(q.closest), Eigen::Vector2d(0.0, 1.0));
    EXPECT_EQ(v2(q.normal), Eigen::Vector2d(0.0, side));
    // b > a: the major-axis frame is turned by +90 degrees, its +minor side is world -x
    const auto tall = make_ellipse({0.0, 0.0}, {1.0, 2.0}, 0.0, solid);
    q = query(*tall, {0.0, 0.0});
    expect_well_formed(q);
    EXPECT_DOUBLE_EQ(q.distance, side * 1.0);
    EXPECT_EQ(v2(q.closest), Eigen::Vector2d(-1.0, 0.0));
    // a == b: the +major vertex, (cos angle, sin angle) * a
    const auto round = make_ellipse({1.0, 1.0}, {0.5, 0.5}, 0.25, solid);
    q = query(*round, {1.0, 1.0});
    expect_well_formed(q);
    EXPECT_NEAR(q.closest(0), 1.0 + 0.5 * std::cos(0.25), 1e-15);
    EXPECT_NEAR(q.closest(1), 1.0 + 0.5 * std::sin(0.25), 1e-15);
    EXPECT_DOUBLE_EQ(q.distance, side * 0.5);
  }
}

TEST(SurfaceDegenerate, EllipseMedialSegmentIsContinuousFromPlusSide) {
  for (const Eigen::Vector2d& ab : {Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(1.0, 0.01)}) {
    const double a = ab.x();
    const double b = ab.y();
    const double end = (a * a - b * b) / a;
    const auto e = make_ellipse({0.0, 0.0}, ab, 0.0, Solid::kInside);
    std::mt19937_64 rng(kSeed + 5);
    std::uniform_real_distribution<double> along(-end, end);
    for (int i = 0; i < 200; ++i) {
      const double x = along(rng);
      const SurfaceQuery on = query(*e, {x, 0.0});
      const SurfaceQuery above = query(*e, {x, 1e-14 * b});
      const SurfaceQuery below = query(*e, {x, -1e-14 * b});
      expect_well_formed(on);
      EXPECT_GT(on.closest(1), 0.0);
      EXPECT_EQ(v2(on.closest), v2(query(*e, {x, 0.0}).closest));  // deterministic
      // the + side is the limit from above; from below the mirror image
      EXPECT_LE((v2(above.closest) - v2(on.closest)).norm(), 1e-12);
      EXPECT_LE((v2(below.closest) - Eigen::Vector2d(on.closest(0), -on.closest(1))).norm(), 1e-12);
      EXPECT_NEAR(above.distance, on.distance, 1e-12);
    }
  }
}

TEST(SurfaceDegenerate, EllipseCentreOfCurvatureOfVertexIsFinite) {
  // at ((a^2 - b^2) / a, 0) the vertex (a, 0) is closest and 1 - kappa d = 0
  for (const Eigen::Vector2d& ab : {Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(1.0, 0.01)}) {
    const double a = ab.x();
    const double b = ab.y();
    const auto e = make_ellipse({0.0, 0.0}, ab, 0.0, Solid::kInside);
    const SurfaceQuery q = query(*e, {(a * a - b * b) / a, 0.0});
    expect_well_formed(q);
    EXPECT_NEAR(q.closest(0), a, 1e-15);
    EXPECT_NEAR(q.distance, b * b / a, 1e-15);
    EXPECT_NEAR(q.curvature, a / (b * b), 1e-9 * a / (b * b));
    EXPECT_LT(q.hessian(1, 1), 0.0);
    EXPECT_LE(std::abs(q.hessian(1, 1)), q.curvature / 1e-6 * (1.0 + 1e-9));
    // just inside the evolute: finite, and the Hessian grows but stays bounded by the clamp
    for (const double dy : {1e-9, 1e-6, 1e-3}) {
      const SurfaceQuery qe = query(*e, {(a * a - b * b) / a, dy * b});
      expect_well_formed(qe);
      EXPECT_LE(qe.hessian.norm(), std::abs(qe.curvature) / 1e-6 * (1.0 + 1e-9));
    }
  }
}

TEST(SurfaceDegenerate, ExtremePointsStayFinite) {
  const std::vector<std::shared_ptr<Surface>> surfaces = {
      make_circle({0.0, 0.0}, 1.0, Solid::kInside),
      make_line({0.0, 0.0}, {1.0, 1.0}, Solid::kOutside),
      make_ellipse({0.0, 0.0}, {1.0, 0.01}, 0.0, Solid::kInside),
      make_ellipse({0.0, 0.0}, {0.01, 1.0}, 0.4, Solid::kOutside),
  };
  for (const auto& s : surfaces) {
    for (const Eigen::Vector2d& p :
         {Eigen::Vector2d(1e12, -1e12), Eigen::Vector2d(1e-300, 0.0), Eigen::Vector2d(0.0, 1e-300),
          Eigen::Vector2d(1e-8, 1e-300), Eigen::Vector2d(-1e6, 3.0)}) {
      SCOPED_TRACE(std::string(s->type_name()) + " p=(" + std::to_string(p.x()) + ", " +
                   std::to_string(p.y()) + ")");
      const SurfaceQuery q = query(*s, p);
      expect_well_formed(q);
    }
  }
}

// scaling the geometry and the point by s scales d by s, kappa and H by 1/s and keeps n: checks
// that tiny and huge surfaces neither underflow nor overflow
TEST(SurfaceScale, ResultsScaleWithTheGeometry) {
  const Eigen::Vector2d p(0.37, -0.21);
  for (const double s : {1e-150, 1e-8, 1e8, 1e150}) {
    for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
      const std::vector<std::pair<std::unique_ptr<Surface>, std::unique_ptr<Surface>>> pairs = [&] {
        std::vector<std::pair<std::unique_ptr<Surface>, std::unique_ptr<Surface>>> v;
        v.emplace_back(make_circle({0.1, 0.2}, 0.3, solid),
                       make_circle({0.1 * s, 0.2 * s}, 0.3 * s, solid));
        v.emplace_back(make_ellipse({0.1, 0.2}, {0.6, 0.25}, 0.7, solid),
                       make_ellipse({0.1 * s, 0.2 * s}, {0.6 * s, 0.25 * s}, 0.7, solid));
        v.emplace_back(make_ellipse({0.0, 0.0}, {1.0, 0.01}, -0.2, solid),
                       make_ellipse({0.0, 0.0}, {1.0 * s, 0.01 * s}, -0.2, solid));
        return v;
      }();
      for (const auto& [unit, scaled] : pairs) {
        SCOPED_TRACE(std::string(unit->type_name()) + " s=" + std::to_string(s));
        const SurfaceQuery q1 = query(*unit, p);
        const SurfaceQuery qs = query(*scaled, s * p);
        expect_well_formed(qs);
        EXPECT_NEAR(qs.distance / s, q1.distance, 1e-13);
        EXPECT_LE((v2(qs.closest) / s - v2(q1.closest)).norm(), 1e-13);
        EXPECT_LE((v2(qs.normal) - v2(q1.normal)).norm(), 1e-13);
        EXPECT_NEAR(qs.curvature * s, q1.curvature, 1e-12 * std::abs(q1.curvature));
        EXPECT_LE((Eigen::Matrix2d(qs.hessian) * s - Eigen::Matrix2d(q1.hessian)).norm(),
                  1e-12 * q1.hessian.norm());
      }
    }
  }
}

TEST(SurfaceScale, VeryThinEllipsesStayAccurate) {
  std::mt19937_64 rng(kSeed + 6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const double ratio : {1e4, 1e8, 1e12}) {
    const Eigen::Vector2d ab(1.0, 1.0 / ratio);
    const auto e = make_ellipse({0.0, 0.0}, ab, 0.0, Solid::kInside);
    for (int i = 0; i < 2000; ++i) {
      // boxes of the ellipse's size and of its width, and points near the sharp vertices
      Eigen::Vector2d p(1.5 * unit(rng), 1.5 * ab.y() * unit(rng));
      if (i % 3 == 1) p = Eigen::Vector2d(2.0 * unit(rng), 2.0 * unit(rng));
      if (i % 3 == 2)
        p = Eigen::Vector2d(std::copysign(1.0, unit(rng)) + 1e-6 * unit(rng), 1e-6 * unit(rng));
      const SurfaceQuery q = query(*e, p);
      expect_well_formed(q);
      const double cx = q.closest(0);
      const double cy = q.closest(1) * ratio;
      EXPECT_NEAR(cx * cx + cy * cy - 1.0, 0.0, 1e-12)
          << "ratio " << ratio << " p " << p.transpose();
      EXPECT_NEAR((p - v2(q.closest)).norm(), std::abs(q.distance), 1e-12 * (1.0 + p.norm()));
    }
  }
}

// (7) argument checks
TEST(SurfaceFactories, RejectBadArguments) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d o(0.0, 0.0);
  for (const double r : {0.0, -1.0, kNan, kInf, -0.0}) {
    EXPECT_THROW(make_circle(o, r, Solid::kInside), std::invalid_argument) << r;
  }
  EXPECT_THROW(make_circle({kNan, 0.0}, 1.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_circle({0.0, kInf}, 1.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_circle(o, 1.0, static_cast<Solid>(7)), std::invalid_argument);

  EXPECT_THROW(make_line(o, {0.0, 0.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line(o, {kNan, 1.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line(o, {kInf, 1.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line({kInf, 0.0}, {0.0, 1.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line(o, {0.0, 1.0}, static_cast<Solid>(-1)), std::invalid_argument);

  for (const Eigen::Vector2d& ab :
       {Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(-1.0, 1.0),
        Eigen::Vector2d(1.0, kNan), Eigen::Vector2d(kInf, 1.0)}) {
    EXPECT_THROW(make_ellipse(o, ab, 0.0, Solid::kInside), std::invalid_argument) << ab;
  }
  EXPECT_THROW(make_ellipse({kNan, 0.0}, {1.0, 1.0}, 0.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_ellipse(o, {1.0, 1.0}, kInf, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_ellipse(o, {1.0, 1.0}, 0.0, static_cast<Solid>(2)), std::invalid_argument);

  // a needle: the semi-axis ratio is limited to 1e12
  EXPECT_THROW(make_ellipse(o, {1.0, 1e-13}, 0.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_ellipse(o, {1e-300, 1.0}, 0.0, Solid::kInside), std::invalid_argument);
  EXPECT_NO_THROW(make_ellipse(o, {1.0, 1e-12}, 0.0, Solid::kInside));

  // good arguments still work, including a tiny but positive normal
  EXPECT_NO_THROW(make_line(o, {1e-200, 0.0}, Solid::kInside));
  EXPECT_NO_THROW(make_ellipse(o, {1e-3, 10.0}, -7.0, Solid::kOutside));
}

TEST(SurfaceFactories, MessagesSayExpectedAndGot) {
  try {
    make_circle({0.0, 0.0}, -2.5, Solid::kInside);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("make_circle"), std::string::npos) << what;
    EXPECT_NE(what.find("radius"), std::string::npos) << what;
    EXPECT_NE(what.find("expected"), std::string::npos) << what;
    EXPECT_NE(what.find("got -2.5"), std::string::npos) << what;
  }
  try {
    make_line({0.0, 0.0}, {0.0, 0.0}, Solid::kInside);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nonzero"), std::string::npos) << e.what();
  }
  try {
    make_ellipse({0.0, 0.0}, {1.0, 0.0}, 0.0, Solid::kInside);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("semi-axis b"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fuzzyforce
